"""Compare controllers on one network: the paper's table and Fig. 6(a)-(d).

``compare(network, controllers, out_dir)`` trains every learner of ``training.ALGOS`` it is given
with the same budget, evaluates every controller (learners and the rule-based ``fixed``,
``max-pressure``, ``random``) on the same seeds, and writes into ``out_dir``::

    compare.json                     the settings (network and its files' SHA-256, controllers, seeds, budget,
                                     env settings, versions)
    models/<algo>/seed<S>/           train()'s output: model.zip, config.yml, learning_curve.csv, tensorboard/
    models/<algo>/seed<S>/diverged.json   only when that training diverged (NaN)
    evals/<controller>/seed<S>.json  evaluate()'s result (metrics and per-minute series)
    results.csv, results.md          the table: mean ± std over seeds
    fig6a_training.png, fig6b_queue.png, fig6c_delay.png, fig6d_flow.png

Rules of the comparison:

- **Seeds**: the learner trained with seed S is evaluated with seed S; rule-based controllers are
  evaluated on the same seeds.
- **Budget**: every learner trains for the same number of timesteps (network decisions, as
  ``train`` counts them for every algorithm): ``timesteps``, or else the ``n_timesteps`` of the
  MADDPG configuration of the scenario (``configs/maddpg.yml``); each learner's own
  ``n_timesteps`` is ignored.
- **Environment settings**: every controller runs under the same ``env_kwargs``: those of the MADDPG
  configuration of the scenario (its ``default`` entry updated by the scenario's entry, as
  ``sb3-maddpg train`` resolves it without ``--config-key``; your own files get the ``default``
  entry), updated by the ``env_kwargs`` given (``--begin``, ``--end``, ``--preset``). A learner whose own configuration
  asks for other settings is refused before anything runs (a ``ConfigError``): it would train on
  one problem and be scored on another, or not fit the evaluation env at all. So is a trained run
  (resumed) whose ``config.yml`` records other settings, e.g. catalogue defaults changed since.
- **Resume**: a training is done once its ``model.zip`` exists (``train`` writes it atomically,
  last) or its ``diverged.json`` does; an evaluation once its JSON exists and is newer than the
  model. A second call with the same ``out_dir`` redoes nothing that is done (and needs no network
  arguments: compare.json names the network, its files checked against their SHA-256); a folder
  holding a comparison with another network, budget or env settings is refused, and so is a trained
  run there that recorded another network.
- **Best models**: with ``load_best`` (rl-zoo's ``--load-best``), a learner whose configuration
  validates (a ``validation`` entry, :mod:`sb3_maddpg.validation`) is evaluated by the run's
  ``best_model.zip``, the policy of lowest delay on held-out seeds; the others by ``model.zip``, the
  final policy. Each evaluation records the model file it played; switching re-evaluates.
- **Divergence**: a training that raises ``FloatingPointError`` or a NaN ``ValueError``, or that
  ends with non-finite weights, is recorded in ``diverged.json`` and not evaluated; an evaluation
  whose table metrics are NaN counts as diverged too. Such seeds are left out of the mean and the
  row's status says ``diverged`` (the row is kept).
"""

from __future__ import annotations

import csv
import io
import json
import math
import re
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from sb3_maddpg import config as cfg
from sb3_maddpg import plotting, training
from sb3_maddpg.common.utils import write_json_atomic, write_text_atomic
from sb3_maddpg.divergence import non_finite_parameters
from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.joint_env import make_parallel_env
from sb3_maddpg.envs.network import Network
from sb3_maddpg.envs.scenarios import catalogue_settings
from sb3_maddpg.evaluation import evaluate
from sb3_maddpg.evaluation.runner import controller_names
from sb3_maddpg.runs import load_run_config, versions
from sb3_maddpg.validation import BEST_MODEL

# (evaluate()'s key, results.csv prefix, results.md header, number format)
METRICS = (
    ("queue_mean", "queue", "average queue (veh/lane)", ".2f"),
    ("delay_mean", "delay", "average delay (s/veh)", ".2f"),
    ("trips_completed", "trips_completed", "trips completed", ".1f"),
    ("duration_mean", "duration", "trip time (s)", ".1f"),
    ("waiting_mean", "waiting", "waiting time (s)", ".1f"),
)
CSV_FIELDS = ("controller", "n_seeds", *(f"{p}_{s}" for _, p, _, _ in METRICS for s in ("mean", "std")), "status")
# compare.json entries that must match for a folder's results to be reused.
SETTINGS_KEYS = ("timesteps", "env_kwargs")
COMPARE_JSON = "compare.json"


@dataclass(frozen=True)
class Layout:
    """Where a comparison keeps its files.

    :param root: the comparison's folder
    """

    root: Path

    def run_dir(self, algo: str, seed: int) -> Path:
        return self.root / "models" / algo / f"seed{seed}"

    def model(self, algo: str, seed: int) -> Path:
        return self.run_dir(algo, seed) / "model.zip"

    def policy(self, algo: str, seed: int, load_best: bool) -> Path:
        """The model to evaluate: the run's ``best_model.zip`` with ``load_best`` where it validated, else ``model.zip``.

        :param algo: the learner
        :param seed: its training seed
        :param load_best: prefer the validated best model
        """
        best = self.run_dir(algo, seed) / BEST_MODEL
        return best if load_best and best.is_file() else self.model(algo, seed)

    def diverged(self, algo: str, seed: int) -> Path:
        return self.run_dir(algo, seed) / "diverged.json"

    def evaluation(self, controller: str, seed: int) -> Path:
        return self.root / "evals" / controller / f"seed{seed}.json"


def default_controllers() -> list[str]:
    """fixed, max-pressure and every registered learner."""
    return ["fixed", "max-pressure", *training.ALGOS]


def parse_controllers(value: str | Sequence[str] | None) -> list[str]:
    """The controllers of a comparison, in order, without repeats.

    :param value: comma-separated names (``"fixed,max-pressure,maddpg"``), a sequence of names, or
        None for :func:`default_controllers`
    """
    if value is None:
        return default_controllers()
    names = [n.strip() for n in value.split(",")] if isinstance(value, str) else [str(n).strip() for n in value]
    names = list(dict.fromkeys(n for n in names if n))
    valid = [*controller_names(), *training.ALGOS]
    unknown = [n for n in names if n not in valid]
    if unknown or not names:
        what = f"unknown controller(s) {', '.join(map(repr, unknown))}" if unknown else "no controller given"
        raise cfg.ConfigError(f"--algos: {what}; use a comma-separated list of {', '.join(valid)}")
    return names


def parse_seeds(value: str | Sequence[int]) -> list[int]:
    """The evaluation (and training) seeds, in order, without repeats.

    :param value: comma-separated integers (``"0,1,2"``) or a sequence of them
    """
    parts = value.split(",") if isinstance(value, str) else list(value)
    try:
        seeds = [int(str(p).strip()) for p in parts if str(p).strip()]
    except ValueError:
        raise cfg.ConfigError(f"--seeds must be comma-separated integers, e.g. 0,1,2; got {value!r}") from None
    if not seeds or min(seeds) < 0 or max(seeds) > cfg.MAX_SEED:
        raise cfg.ConfigError(f"--seeds must be one or more integers from 0 to {cfg.MAX_SEED}, got {value!r}")
    return list(dict.fromkeys(seeds))


def learner_config(algo: str, scenario: str | None) -> dict[str, Any]:
    """A learner's hyperparameters for a scenario, resolved as ``train`` does without ``config_key``.

    :param algo: a name of ``training.ALGOS``
    :param scenario: the catalogue scenario, or None for your own files (the ``default`` entry)
    """
    path = training.default_config_file(algo)
    algo_class = training.algo_spec(algo).load_class()
    return cfg.resolve(cfg.load_file(path), scenario or "default", algo_class, source=str(path))


def resolve_settings(
    network: str | Network,
    controllers: Sequence[str],
    seeds: Sequence[int],
    timesteps: int | None,
    env_kwargs: Mapping[str, Any] | None = None,
) -> dict:
    """The settings of a comparison; refuses learners whose configuration wants other env settings.

    :param network: a catalogue scenario's name or a :class:`~sb3_maddpg.envs.network.Network`
    :param controllers: from :func:`parse_controllers`
    :param seeds: from :func:`parse_seeds`
    :param timesteps: the training budget of every learner (default: MADDPG's ``n_timesteps``)
    :param env_kwargs: env settings over the configuration's (``begin``, ``end``, ``preset``, ...)
    """
    network = Network.of(network)
    scenario = network.scenario
    reference = learner_config("maddpg", scenario)
    overrides = dict(env_kwargs or {})
    cfg.check_env_settings(overrides, "env settings")
    env_kwargs = {**reference["env_kwargs"], **overrides}
    budget = int(timesteps if timesteps is not None else reference.get("n_timesteps", 10_000))
    budget = cfg.check_timesteps(budget)
    for algo in (c for c in controllers if c in training.ALGOS):
        own = {**learner_config(algo, scenario)["env_kwargs"], **overrides}
        if own != env_kwargs:
            raise cfg.ConfigError(
                f"configs/{algo}.yml asks for env settings {own} on {network.label}, but the comparison runs every "
                f"controller under configs/maddpg.yml's {env_kwargs}: make the two entries' env_kwargs agree"
            )
    source = f"configs/maddpg.yml [{scenario or 'default'}]" + (" and the command line" if overrides else "")
    return {
        "scenario": network.label,
        "network": network.record(),
        "controllers": list(controllers),
        "learners": [c for c in controllers if c in training.ALGOS],
        "seeds": list(seeds),
        "timesteps": budget,
        "env_kwargs": env_kwargs,
        "env_overrides": overrides,
        "env_kwargs_source": source,
        "seed_rule": "a learner trained with seed S is evaluated with seed S; rule-based controllers on the same seeds",
    }


def read_settings(out_dir: str | Path) -> dict[str, Any] | None:
    """The compare.json of a comparison folder, or None if it has none.

    :param out_dir: the comparison's folder
    """
    path = Path(out_dir) / COMPARE_JSON
    if not path.is_file():
        return None
    return _read_mapping(path, "the settings of a comparison", "restore it, or use another --out")


def folder_network(out_dir: str | Path) -> tuple[Network, dict[str, Any]]:
    """The network of the comparison in a folder (to resume it without naming it again), its files
    checked, and the comparison's settings (compare.json).

    :param out_dir: the comparison's folder
    """
    settings = read_settings(out_dir)
    if settings is None:
        raise cfg.ConfigError(
            f"{out_dir} holds no comparison to resume (no {COMPARE_JSON}): name the network with --scenario, "
            "--net-file/--route-file or --sumocfg"
        )
    if settings.get("network") is not None:
        return Network.from_record(settings["network"], str(Path(out_dir) / COMPARE_JSON)), settings
    return Network.of(settings.get("scenario")), settings


def _record_name(record: Any) -> str:
    """A network record's name, for messages (a damaged record has none)."""
    return record.get("name") if isinstance(record, Mapping) else "a damaged record"


def _check_resumable(layout: Layout, settings: Mapping[str, Any]) -> None:
    previous = read_settings(layout.root)
    if previous is None:
        return
    # The network by its files' SHA-256 and its lights (its name may differ: other folder, other id order),
    # or by name for folders from before networks were recorded.
    keys = SETTINGS_KEYS if "network" in previous else ("scenario", *SETTINGS_KEYS)
    changed = [f"{k}: {previous.get(k)!r} there, {settings[k]!r} now" for k in keys if previous.get(k) != settings[k]]
    if "network" in previous and Network.digests(previous["network"]) != Network.digests(settings["network"]):
        changed.append(
            f"the network: {_record_name(previous['network'])!r} there (other files or lights), {settings['scenario']!r} now"
        )
    if changed:
        raise cfg.ConfigError(
            f"{layout.root} holds a comparison with other settings ({'; '.join(changed)}): use another --out or those settings"
        )


def _check_trained_settings(layout: Layout, settings: Mapping[str, Any]) -> None:
    """Refuse trained learners whose runs recorded other env settings than the comparison's.

    A run records its env_kwargs and the catalogue settings it relied on (``scenario_settings``); a
    later change of either (the config's entry, the package's scenario defaults) would have the
    rule-based controllers play another problem than the one the models learned.

    :param layout: the comparison's files
    :param settings: from :func:`resolve_settings`
    """
    scenario, env_kwargs = settings["network"]["scenario"], settings["env_kwargs"]
    now = {**catalogue_settings(scenario, env_kwargs.get("preset")), **env_kwargs}
    for algo in settings["learners"]:
        for seed in settings["seeds"]:
            run = load_run_config(layout.model(algo, seed))
            if run is None or not layout.model(algo, seed).is_file():
                continue
            recorded = run.get("network")
            if recorded is not None and Network.digests(recorded) != Network.digests(settings["network"]):
                raise cfg.ConfigError(
                    f"{layout.run_dir(algo, seed)} was trained on another network, demand or lights "
                    f"({_record_name(recorded)!r}, not "
                    f"{settings['scenario']!r}): move that run away (compare retrains it) or use another --out"
                )
            own = run["hyperparams"].get("env_kwargs", {})
            trained = {**(run.get("scenario_settings") or now), **own}  # runs before the record: its env_kwargs only
            changed = [
                f"{k}={trained.get(k)!r} there, {now.get(k)!r} now"
                for k in sorted({*trained, *now})
                if trained.get(k) != now.get(k)
            ]
            if changed:
                raise cfg.ConfigError(
                    f"{layout.run_dir(algo, seed)} was trained under other env settings ({'; '.join(changed)}): "
                    "move that run away (compare retrains it) or use another --out"
                )


def _is_nan_error(exc: BaseException) -> bool:
    if isinstance(exc, (cfg.ConfigError, ScenarioError)):  # bad input, not divergence
        return False
    return isinstance(exc, FloatingPointError) or re.search(r"\bnan\b", str(exc), re.IGNORECASE) is not None


def _has_finite_weights(model_path: Path, algo: str) -> bool:
    return not non_finite_parameters(training.algo_spec(algo).load_class().load(model_path, device="cpu"))


def train_learner(
    layout: Layout, algo: str, settings: Mapping[str, Any], seed: int, progress_bar: bool, network: Network
) -> bool:
    """Train one learner on one seed unless done; return False if this training diverged.

    :param layout: the comparison's files
    :param algo: a name of ``training.ALGOS``
    :param settings: from :func:`resolve_settings`
    :param seed: the training seed
    :param progress_bar: show SB3's progress bar
    :param network: the comparison's network
    """
    marker = layout.diverged(algo, seed)
    if marker.is_file():
        return False
    model = layout.model(algo, seed)
    if model.is_file():
        return True
    error = None
    try:
        training.train(
            algo,
            network,
            layout.run_dir(algo, seed),
            env_kwargs=settings.get("env_overrides"),
            timesteps=settings["timesteps"],
            seed=seed,
            progress_bar=progress_bar,
        )
    except (FloatingPointError, ValueError) as exc:
        if not _is_nan_error(exc):
            raise
        error = f"{type(exc).__name__}: {' '.join(str(exc).split())[:500]}"
    if error is None and not _has_finite_weights(model, algo):
        error = "the trained model has non-finite (NaN or infinite) weights"
    if error is None:
        return True
    model.unlink(missing_ok=True)  # a diverged model must not pass for a finished one
    write_json_atomic(marker, {"algo": algo, "seed": seed, "error": error})
    return False


def evaluate_controller(
    layout: Layout, controller: str, settings: Mapping[str, Any], seed: int, network: Network
) -> dict[str, Any] | None:
    """Evaluate one controller on one seed unless done; None for a learner whose training diverged.

    :param layout: the comparison's files
    :param controller: a rule-based controller's name or a learner's
    :param settings: from :func:`resolve_settings`
    :param seed: the evaluation seed (a learner's model of the same training seed is used)
    :param network: the comparison's network
    """
    path = layout.evaluation(controller, seed)
    learner = controller in training.ALGOS
    if learner and layout.diverged(controller, seed).is_file():
        return None
    model = layout.policy(controller, seed, settings.get("load_best", False)) if learner else None
    # A model retrained after its evaluation (e.g. its folder was replaced), or another model file of
    # the run (load_best switched), makes that evaluation stale.
    if path.is_file() and (model is None or path.stat().st_mtime >= model.stat().st_mtime):
        done = _read_mapping(path, "an evaluation's result", "delete it, and compare evaluates it again")
        if model is None or Path(done.get("model") or "").name == model.name:
            return done
    target = str(model) if model is not None else controller
    result = evaluate(target, network, seed=seed, env_kwargs=settings["env_kwargs"])
    result = {**result, "controller": controller, "model": str(model) if model is not None else None}
    write_json_atomic(path, result)
    return json.loads(path.read_text())  # what a resumed run reads: NaN as null


def _read_mapping(path: Path, what: str, remedy: str) -> dict[str, Any]:
    """A JSON object of the comparison's folder; a ConfigError naming the file, and the remedy, if it is damaged."""
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise cfg.ConfigError(f"{path} is damaged ({' '.join(str(exc).split())}): {remedy}") from None
    if not isinstance(data, dict):
        raise cfg.ConfigError(f"{path} is not {what}: {remedy}")
    return data


def _finite(value: Any) -> float:
    return float(value) if isinstance(value, (int, float)) and math.isfinite(value) else math.nan


def summarize(results: Mapping[str, Mapping[int, Mapping[str, Any] | None]]) -> list[dict[str, Any]]:
    """The rows of the table: mean and std over the seeds that did not diverge.

    A seed counts as diverged when its result is None (the training diverged) or any table metric
    is missing or NaN. std is the sample standard deviation (0 for a single seed).

    :param results: controller -> seed -> evaluate()'s result (as read back from JSON) or None
    """
    rows = []
    for controller, per_seed in results.items():
        good = {
            s: r for s, r in per_seed.items() if r is not None and all(math.isfinite(_finite(r.get(k))) for k, *_ in METRICS)
        }
        bad = [s for s in per_seed if s not in good]
        row: dict[str, Any] = {"controller": controller, "n_seeds": len(good)}
        for key, prefix, _, _ in METRICS:
            values = np.array([_finite(r[key]) for r in good.values()])
            row[f"{prefix}_mean"] = float(values.mean()) if len(values) else math.nan
            row[f"{prefix}_std"] = float(values.std(ddof=1)) if len(values) > 1 else (0.0 if len(values) else math.nan)
        if not bad:
            row["status"] = "ok"
        elif not good:
            row["status"] = "diverged"
        else:
            row["status"] = f"diverged on seed{'s' if len(bad) > 1 else ''} {', '.join(map(str, bad))}"
        rows.append(row)
    return rows


def _csv_value(value: Any) -> Any:
    return "" if isinstance(value, float) and math.isnan(value) else (f"{value:.6g}" if isinstance(value, float) else value)


def format_cell(row: Mapping[str, Any], prefix: str, fmt: str) -> str:
    """``mean ± std`` of one metric of a table row, or ``diverged`` when no seed gave a value.

    :param row: from :func:`summarize`
    :param prefix: the metric's results.csv prefix (``queue``, ``delay``, ...)
    :param fmt: the number format
    """
    mean, std = row[f"{prefix}_mean"], row[f"{prefix}_std"]
    return "diverged" if math.isnan(mean) else f"{mean:{fmt}} ± {std:{fmt}}"


def table_markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    """The table as Markdown: one row per controller, each metric as ``mean ± std``.

    :param rows: from :func:`summarize`
    """
    header = ["controller", *(title for _, _, title, _ in METRICS), "seeds", "status"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        cells = [row["controller"], *(format_cell(row, prefix, fmt) for _, prefix, _, fmt in METRICS)]
        cells += [str(row["n_seeds"]), row["status"]]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _models_played(layout: Layout, settings: Mapping[str, Any]) -> str:
    """Which model file of each learner's runs was evaluated, as a sentence."""
    if not settings.get("load_best"):
        return "Each learner is evaluated by its final model (model.zip). "
    best = {
        algo: [seed for seed in settings["seeds"] if layout.policy(algo, seed, True).name == BEST_MODEL]
        for algo in settings["learners"]
    }
    chosen = [f"{a} (seeds {', '.join(map(str, s))})" for a, s in best.items() if s]
    if not chosen:
        return "Each learner is evaluated by its final model (model.zip). "
    return f"Validated best models (best_model.zip) are evaluated for {'; '.join(chosen)}, final models for the rest. "


def write_table(layout: Layout, rows: Sequence[Mapping[str, Any]], settings: Mapping[str, Any]) -> tuple[Path, Path]:
    """Write results.csv and results.md; return their paths.

    :param layout: the comparison's files
    :param rows: from :func:`summarize`
    :param settings: from :func:`resolve_settings`
    """
    buf = io.StringIO()  # written in one piece, atomically
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(CSV_FIELDS)
    writer.writerows([_csv_value(row[f]) for f in CSV_FIELDS] for row in rows)
    csv_path = write_text_atomic(layout.root / "results.csv", buf.getvalue())
    seeds = ", ".join(map(str, settings["seeds"]))
    learners = ", ".join(settings["learners"]) or "none"
    env = ", ".join(f"{k}={v}" for k, v in settings["env_kwargs"].items()) or "the scenario's defaults"
    rule = settings["seed_rule"]
    md = (
        f"# Comparison on {settings['scenario']}\n\n"
        f"Mean ± std (sample) over seeds {seeds}. {rule[0].upper()}{rule[1:]}. "
        f"Learners ({learners}) trained for {settings['timesteps']} timesteps each. {_models_played(layout, settings)}"
        f"Every controller runs under the same env settings: {env} ({settings['env_kwargs_source']}).\n\n"
        + table_markdown(rows)
        + "\naverage queue: halting vehicles per controlled incoming lane, over every second; average delay: "
        "tripinfo timeLoss + departDelay per vehicle, unfinished trips and vehicles that never entered included; "
        "trips completed: vehicles arrived in the episode; trip time and waiting time: tripinfo duration and "
        "waitingTime of the vehicles that entered. `diverged`: the training produced NaN, or the metrics are NaN; "
        "those seeds are left out of the mean (column `seeds`).\n"
    )
    return csv_path, write_text_atomic(layout.root / "results.md", md)


def read_learning_curve(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(episode numbers, episode team rewards) of a training's learning_curve.csv (empty if missing).

    :param path: the CSV file
    """
    if not path.is_file():
        return np.zeros(0), np.zeros(0)
    with path.open(newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("reward")]
    return np.array([int(r["episode"]) for r in rows]), np.array([float(r["reward"]) for r in rows])


class _Plan:
    """The overall progress bar (trainings + evaluations); paused while SB3 draws its own."""

    def __init__(self, total: int, enabled: bool, console: Console | None) -> None:
        self.progress = Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            console=console,
            disable=not enabled,
        )
        self.task = self.progress.add_task("compare", total=total)

    def step(self, description: str) -> None:
        self.progress.update(self.task, description=description)

    def done(self) -> None:
        self.progress.advance(self.task)

    @contextmanager
    def paused(self) -> Iterator[None]:
        # rich allows one live display at a time, and SB3's progress bar is one.
        self.progress.stop()
        try:
            yield
        finally:
            self.progress.start()


def compare(
    network: str | Network | None,
    controllers: str | Sequence[str] | None,
    out_dir: str | Path,
    *,
    env_kwargs: Mapping[str, Any] | None = None,
    seeds: str | Sequence[int] | None = None,
    timesteps: int | None = None,
    load_best: bool = False,
    progress: bool = True,
    console: Console | None = None,
) -> dict[str, Any]:
    """Train, evaluate and tabulate a comparison (see the module docstring); resumable.

    Returns the settings, the table's rows and the written files.

    :param network: a catalogue scenario's name or a :class:`~sb3_maddpg.envs.network.Network`; None
        resumes the comparison in ``out_dir`` on its recorded network, with its recorded env settings,
        controllers, seeds and budget wherever they are not given
    :param controllers: rule-based controllers and learners (``"fixed,max-pressure,maddpg"`` or a list;
        None: :func:`default_controllers`)
    :param out_dir: the comparison's folder (created, or resumed)
    :param env_kwargs: env settings over the MADDPG configuration's (``begin``, ``end``, ``preset``, ...)
    :param seeds: training and evaluation seeds (default: 0, 1, 2)
    :param timesteps: every learner's training budget (default: MADDPG's ``n_timesteps`` for the scenario)
    :param load_best: evaluate the ``best_model.zip`` of learners that validate (see the module docstring)
    :param progress: show the overall progress bar and SB3's per training
    :param console: where the progress bar is drawn (default: rich's)
    """
    if network is None:  # resume: what is not given is the comparison's
        network, previous = folder_network(out_dir)
        env_kwargs = previous.get("env_overrides") if env_kwargs is None else env_kwargs
        controllers = previous.get("controllers") if controllers is None else controllers
        seeds = previous.get("seeds") if seeds is None else seeds
        timesteps = previous.get("timesteps") if timesteps is None else timesteps
    names, seed_list = parse_controllers(controllers), parse_seeds((0, 1, 2) if seeds is None else seeds)
    network = Network.of(network)
    settings = {**resolve_settings(network, names, seed_list, timesteps, env_kwargs), "load_best": load_best}
    make_parallel_env(network, **settings["env_kwargs"]).close()  # bad files or lights fail before anything is written
    layout = Layout(Path(out_dir))
    _check_resumable(layout, settings)
    _check_trained_settings(layout, settings)
    write_json_atomic(layout.root / COMPARE_JSON, {**settings, "versions": versions()})

    learners = settings["learners"]
    plan = _Plan(len(learners) * len(seed_list) + len(names) * len(seed_list), progress, console)
    results: dict[str, dict[int, dict[str, Any] | None]] = {n: {} for n in names}
    with plan.progress:
        for algo in learners:
            for seed in seed_list:
                plan.step(f"train {algo} (seed {seed})")
                fresh = not layout.model(algo, seed).is_file() and not layout.diverged(algo, seed).is_file()
                with plan.paused() if (fresh and progress) else nullcontext():
                    train_learner(layout, algo, settings, seed, progress, network)
                plan.done()
        for name in names:
            for seed in seed_list:
                plan.step(f"evaluate {name} (seed {seed})")
                results[name][seed] = evaluate_controller(layout, name, settings, seed, network)
                plan.done()

    rows = summarize(results)
    csv_path, md_path = write_table(layout, rows, settings)
    curves = {a: [read_learning_curve(layout.run_dir(a, s) / "learning_curve.csv") for s in seed_list] for a in learners}
    series = {n: [r["series"] for r in per_seed.values() if r and r.get("series")] for n, per_seed in results.items()}
    figures = plotting.plot_comparison(layout.root, curves, series, scenario=network.label, controllers=names)
    return {"settings": settings, "rows": rows, "files": {"csv": csv_path, "md": md_path, **figures}}
