"""Compare controllers on one network: the paper's table and Fig. 6(a)-(d).

``compare(network, controllers, out_dir)`` trains every registered learner it is given
with the same budget, evaluates every controller (learners and the rule-based ``fixed``,
``max-pressure``, ``random``) on the same seeds, and writes into ``out_dir``::

    compare.json                     the settings (network and its files' SHA-256, controllers, seeds, budget,
                                     env settings, versions)
    models/<algo>/seed<S>/           train()'s output: model.zip, config.yml, learning_curve.csv, tensorboard/
    models/<algo>/seed<S>/diverged.json   only when that training diverged (NaN)
    evals/<controller>/seed<S>.json  evaluate()'s result (metrics, emissions, per-minute series, per-light figures)
    results.csv                      the table: mean and sample std over seeds (the emissions after the other columns)
    results_long.csv                 every seed's value: scenario, controller, seed, metric, value, status
    results.md                       the table: mean [95% bootstrap confidence interval] over seeds
    fig6a_training.png, fig6b_queue.png, fig6c_delay.png, fig6d_flow.png
    per_light_delay.png              each light's delay under fixed-time and the best learner, and that
                                     learner's worst approach per light

Rules of the comparison:

- **Seeds**: the learner trained with seed S is evaluated with seed S; rule-based controllers are
  evaluated on the same seeds.
- **Budget**: every learner trains for the same number of timesteps (network decisions, as
  ``train`` counts them for every algorithm): ``timesteps``, or else the ``n_timesteps`` of the
  MADDPG configuration of the scenario (``configs/maddpg.yml``); each learner's own
  ``n_timesteps`` is ignored.
- **Entries**: every learner trains with its ``configs/<algo>.yml`` entry for the scenario (``default``
  updated by the scenario's entry), or with the entry ``config_key`` names (``--config-key default``: the
  one default, no scenario entry), recorded in compare.json; a resumed folder keeps its entry.
- **Environment settings**: every controller runs under the same ``env_kwargs``: those of the MADDPG
  configuration of the scenario (its ``default`` entry updated by the scenario's entry, as
  ``sb3-maddpg train`` resolves it without ``--config-key``; your own files get the ``default``
  entry), updated by the ``env_kwargs`` given (``--begin``, ``--end``, ``--preset``). A learner whose own configuration
  asks for other settings is refused before anything runs (a ``ConfigError``): it would train on
  one problem and be scored on another, or not fit the evaluation env at all.
- **Found runs**: every trained run the comparison reuses (a ``model.zip`` in its folder) must be the
  training it would do: its ``config.yml`` must record the same network, learner, seed, env settings
  (catalogue defaults changed since included), budget (``n_timesteps``) and resolved hyperparameters
  (``configs/<algo>.yml``'s entry, as ``train`` resolves it). Otherwise it is refused before anything
  runs, a ``ConfigError`` naming its folder and each differing setting with both values; with
  ``retrain_mismatched`` (``--retrain-mismatched``) it is trained again, replaced as ``train --overwrite``
  replaces a run (the old run stays as it is until the new one has saved its model; nothing else is
  removed), and its evaluations are redone. A model without the ``config.yml`` of its training is refused.
- **Resume**: a training is done once its ``model.zip`` exists (``train`` writes it atomically,
  last) or its ``diverged.json`` does; an evaluation once its JSON exists and is newer than the
  model. A second call with the same ``out_dir`` redoes nothing that is done (and needs no network
  arguments: compare.json names the network, its files checked against their SHA-256); a folder
  holding a comparison with another network, budget or env settings is refused (and so are found runs
  that do not match, above).
- **Best models**: with ``load_best`` (rl-zoo's ``--load-best``), a learner whose configuration
  validates (a ``validation`` entry, :mod:`sb3_maddpg.validation`) is evaluated by the run's
  ``best_model.zip``, the policy of lowest delay on held-out seeds (or a later one within a standard
  error); the others by ``model.zip``, the final policy. Each evaluation records the model file it
  played; switching re-evaluates.
- **Per light**: the heat-map sets fixed-time against the learner of lowest mean delay (without a
  learner that finished, the other controller of lowest mean delay), over the seeds of the table.
  Evaluations from before emissions and per-light figures were recorded are reused as they are: their
  emission cells show a dash and they are left out of the heat-map (delete them to evaluate again).
- **Divergence**: a training that raises ``FloatingPointError`` or a NaN ``ValueError``, or that
  ends with non-finite weights, is recorded in ``diverged.json`` and not evaluated; an evaluation
  whose table metrics are NaN counts as diverged too. Such seeds are left out of the mean and the
  row's status says ``diverged`` (the row is kept; results_long.csv keeps their seeds, ``diverged``).
- **Parallel runs** (``jobs``, ``ray``: :mod:`~sb3_maddpg.compare.parallel`): the same trainings and
  evaluations as separate tasks, each in a fresh worker process, with the same results; a task that
  fails (raises, or its worker dies) is a seed left out as a diverged one is, its row's status ``failed
  on seed S``, and nothing of it is kept: the next call runs it again.
- **Statistics**: over the seeds that count, the mean, the sample std (ddof 1) and a 95% percentile
  bootstrap confidence interval of the mean (:func:`~sb3_maddpg.compare.statistics.bootstrap_ci`:
  10,000 resamples of the seeds, numpy seed 0, so the same evaluations give the same interval). With
  one seed the interval is the value itself, and results.md shows it as ``n/a``.

The package, by concern: :mod:`~sb3_maddpg.compare.folder` (where the files are, reading them back),
:mod:`~sb3_maddpg.compare.settings` (the settings and the checks of a resumed folder),
:mod:`~sb3_maddpg.compare.tasks` (one training, one evaluation, each done once; divergence),
:mod:`~sb3_maddpg.compare.statistics` (mean, std, bootstrap interval),
:mod:`~sb3_maddpg.compare.table` (results.csv, results_long.csv and results.md),
:mod:`~sb3_maddpg.compare.progress` (the progress bar), :mod:`~sb3_maddpg.compare.parallel` (the tasks
on a pool: ``--jobs``, ``--ray``), :mod:`~sb3_maddpg.compare.pools` (the local and Ray pools) and
:mod:`~sb3_maddpg.compare.comparison` (:func:`compare`, which runs them in order).
"""

from sb3_maddpg.compare.comparison import compare
from sb3_maddpg.compare.folder import COMPARE_JSON, ComparisonFolder, folder_network, read_learning_curve, read_settings
from sb3_maddpg.compare.progress import ProgressBar
from sb3_maddpg.compare.settings import (
    SETTINGS_KEYS,
    default_controllers,
    learner_config,
    parse_controllers,
    parse_seeds,
    resolve_settings,
)
from sb3_maddpg.compare.statistics import bootstrap_ci
from sb3_maddpg.compare.table import (
    CSV_FIELDS,
    EMISSION_METRICS,
    LONG_FIELDS,
    METRICS,
    best_controller,
    format_cell,
    format_interval,
    is_failed,
    is_scored,
    long_rows,
    summarize,
    table_markdown,
    write_long_table,
    write_table,
)
from sb3_maddpg.compare.tasks import evaluate_controller, train_learner

__all__ = [
    "COMPARE_JSON",
    "CSV_FIELDS",
    "EMISSION_METRICS",
    "LONG_FIELDS",
    "METRICS",
    "SETTINGS_KEYS",
    "ComparisonFolder",
    "ProgressBar",
    "best_controller",
    "bootstrap_ci",
    "compare",
    "default_controllers",
    "evaluate_controller",
    "folder_network",
    "format_cell",
    "format_interval",
    "is_failed",
    "is_scored",
    "learner_config",
    "long_rows",
    "parse_controllers",
    "parse_seeds",
    "read_learning_curve",
    "read_settings",
    "resolve_settings",
    "summarize",
    "table_markdown",
    "train_learner",
    "write_long_table",
    "write_table",
]
