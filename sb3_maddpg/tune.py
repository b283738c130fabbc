"""Hyperparameter search for MADDPG with Optuna: ``sb3-maddpg tune``.

Each trial is a real training (:func:`sb3_maddpg.training.train`, into ``OUT/trials/NNN``) of an
entry sampled by :func:`sample_maddpg_params` over the base entry (``configs/maddpg.yml``'s for the
scenario, or ``-c``/``--config-key``'s), scored by its best validation delay (``delay_mean``, s/veh)
on held-out SUMO seeds: the entry's ``validation`` seeds, never the evaluation seeds 0, 1, 2 (an
entry without ``validation`` gets :data:`DEFAULT_VALIDATION_SEEDS`). Every validation is reported
to the trial; a gridlocked one (NaN, or above ``gridlock_delay``) or one the median pruner rejects
stops the training there and the trial is recorded as pruned. The study lives in ``OUT/study.log``
(an Optuna journal file, which ``--jobs N`` worker processes share; libsumo runs one simulation per
process) or in ``--storage URL`` (e.g. ``sqlite:///study.db``), which lets several machines work on
one study. ``OUT/best.yml`` holds the best trial's entry, ready for ``sb3-maddpg train -c``.
"""

from __future__ import annotations

import concurrent.futures
import copy
import math
import multiprocessing
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from sb3_maddpg import config as cfg
from sb3_maddpg.algos import default_config_file
from sb3_maddpg.common.threads import pin_threads
from sb3_maddpg.common.utils import write_atomic
from sb3_maddpg.envs.errors import SimulationError
from sb3_maddpg.envs.network import Network
from sb3_maddpg.run_folder import check_out
from sb3_maddpg.validation import CSV, read_rows

EVALUATION_SEEDS = (0, 1, 2)  # compare's and the docs' evaluation seeds: a search never scores on them
DEFAULT_VALIDATION_SEEDS = [1000, 1001]  # as the shipped entries validate
GRIDLOCK_DELAY = 600.0  # s/veh: a validation above it is a gridlocked network, and its trial is pruned
NET_ARCHS = {"small": [64, 64], "medium": [128, 128], "big": [256, 256]}
STUDY_FILE = "study.log"
BEST_FILE = "best.yml"
MISSING = "sb3-maddpg tune needs Optuna: pip install 'sb3-maddpg[tune]'"


def _optuna() -> Any:
    try:
        import optuna
    except ImportError:
        raise ImportError(MISSING) from None
    return optuna


def sample_maddpg_params(trial: Any) -> dict[str, Any]:
    """MADDPG hyperparameters for one trial, as a YAML entry of configs/maddpg.yml holds them (grouped
    settings as dicts, ``policy_kwargs`` a dict; a ``lin_`` learning rate decays linearly to 0).

    :param trial: an Optuna trial (a ``FixedTrial`` replays a trial's ``params``)
    """
    learning_rate = trial.suggest_float("learning_rate", 1e-4, 3e-3, log=True)
    exploration: dict[str, Any] = {
        "rollout_actions": trial.suggest_categorical("rollout_actions", ["sample", "greedy"]),
        "noise_std": trial.suggest_categorical("noise_std", [0.0, 0.01, 0.05, 0.1]),
    }
    initial_eps = trial.suggest_categorical("initial_eps", [0.0, 0.5, 1.0])
    if initial_eps > 0:  # random actions fall to final_eps over a fraction of the run (SB3 DQN's schedule)
        exploration |= {
            "initial_eps": initial_eps,
            "fraction": trial.suggest_categorical("eps_fraction", [0.2, 0.5, 0.8]),
            "final_eps": trial.suggest_categorical("final_eps", [0.0, 0.05]),
        }
    else:  # no random actions: the base entry's schedule must not come back through the merge
        exploration |= {"initial_eps": 0.0, "final_eps": 0.0, "fraction": 0.0}
    return {
        "learning_rate": f"lin_{learning_rate:.3g}" if trial.suggest_categorical("lr_decay", [True, False]) else learning_rate,
        "batch_size": trial.suggest_categorical("batch_size", [64, 128, 256, 512]),
        "gamma": trial.suggest_categorical("gamma", [0.9, 0.95, 0.98, 0.99]),
        "tau": trial.suggest_categorical("tau", [0.005, 0.01, 0.02, 0.05]),
        "max_grad_norm": trial.suggest_categorical("max_grad_norm", [0.5, 1.0, 5.0]),
        "exploration": exploration,
        "actor_update": {"gradient": trial.suggest_categorical("actor_gradient", ["gumbel", "expected"])},
        "critic_update": {"loss": trial.suggest_categorical("critic_loss", ["mse", "huber"])},
        "policy_kwargs": {
            "net_arch": NET_ARCHS[trial.suggest_categorical("net_arch", list(NET_ARCHS))],
            "critic_input": trial.suggest_categorical("critic_input", ["joint", "neighbours"]),
            "own_action_head": trial.suggest_categorical("own_action_head", [False, True]),
        },
    }


def zoo_sampler(trial: Any, n_actions: int, n_envs: int, additional_args: dict[str, Any]) -> dict[str, Any]:
    """rl-zoo3's sampler signature (``HYPERPARAMS_SAMPLER["maddpg"]``): MADDPG's constructor arguments of
    :func:`sample_maddpg_params` (schedules built; rl-zoo3 passes them to the model as they are).

    :param trial: the Optuna trial
    :param n_actions: rl-zoo3's action count for DDPG/TD3 noise (unused: MADDPG's actions are discrete)
    :param n_envs: parallel envs (unused)
    :param additional_args: rl-zoo3's HER settings (unused)
    """
    return cfg.constructor_kwargs(sample_maddpg_params(trial))


def zoo_converter(params: dict[str, Any]) -> dict[str, Any]:
    """rl-zoo3's ``HYPERPARAMS_CONVERTER["maddpg"]``: a stored trial's ``params`` to its hyperparameters.

    :param params: ``trial.params``
    """
    return cfg.constructor_kwargs(sample_maddpg_params(_optuna().trial.FixedTrial(params)))


def merge_entry(base: Mapping[str, Any], sampled: Mapping[str, Any]) -> dict[str, Any]:
    """``sampled`` over ``base``: the grouped settings, ``policy_kwargs`` and ``env_kwargs`` merged key by key.

    :param base: a resolved entry (:func:`sb3_maddpg.config.resolve`)
    :param sampled: :func:`sample_maddpg_params`'s entry
    """
    entry = copy.deepcopy(dict(base))
    for key, value in sampled.items():
        merged = isinstance(value, Mapping) and isinstance(entry.get(key), Mapping)
        entry[key] = {**entry[key], **value} if merged else copy.deepcopy(value)
    return entry


def _expression(value: Any) -> str:
    """A Python expression of a ``policy_kwargs`` value, as rl-zoo's YAML writes them."""
    if isinstance(value, dict):
        return "dict(" + ", ".join(f"{k}={_expression(v)}" for k, v in value.items()) + ")"
    if isinstance(value, type) and value.__module__.startswith("torch.nn"):
        return f"nn.{value.__name__}"
    return repr(value)


def yaml_entry(entry: Mapping[str, Any]) -> dict[str, Any]:
    """A resolved entry as the YAML file holds it (``policy_kwargs`` as a ``dict(...)`` expression).

    :param entry: the entry
    """
    out = copy.deepcopy(dict(entry))
    if isinstance(out.get("policy_kwargs"), dict):
        out["policy_kwargs"] = _expression(out["policy_kwargs"])
    return out


@dataclass
class Search:
    """What every trial of one study trains: the base entry, the network, the budget and the seed.

    :param network: the network the trials train on
    :param base: the resolved base entry, its ``n_timesteps`` and ``validation`` set
    :param key: the entry's name in the trials' and in best.yml's files (the scenario's, else ``default``)
    :param out: the search's folder
    :param seed: every trial's training seed
    :param gridlock_delay: a validation delay above it prunes the trial (s/veh)
    """

    network: Network
    base: dict[str, Any]
    key: str
    out: Path
    seed: int = 0
    gridlock_delay: float = GRIDLOCK_DELAY

    def objective(self, trial: Any) -> float:
        """Train the trial's entry and return its best validation delay (s/veh); pruned trials raise TrialPruned.

        :param trial: the Optuna trial
        """
        from sb3_maddpg.training import train

        optuna = _optuna()
        entry = merge_entry(self.base, sample_maddpg_params(trial))
        trial.set_user_attr("entry", yaml_entry(entry))
        folder = self.out / "trials" / f"{trial.number:03d}"
        trial.set_user_attr("folder", str(folder))
        config_file = folder.with_suffix(".yml")  # beside the run: a run folder holds only what train writes
        config_file.parent.mkdir(parents=True, exist_ok=True)
        config_file.write_text(yaml.safe_dump({self.key: yaml_entry(entry)}, sort_keys=False))
        pruned: list[str] = []
        best = math.inf

        def proceed(decisions: int, delay: float) -> bool:
            nonlocal best
            if not math.isfinite(delay) or delay > self.gridlock_delay:
                pruned.append(f"gridlocked validation at {decisions} decisions ({delay:.1f} s/veh)")
                return False
            best = min(best, delay)
            trial.report(best, decisions)
            # the final validation scores a finished training: the median pruner judges only those before it
            if decisions < self.base["n_timesteps"] and trial.should_prune():
                pruned.append(f"pruned at {decisions} decisions ({delay:.2f} s/veh)")
                return False
            return True

        try:
            # overwrite: the trial's number is the study's, so a folder of that number is an earlier,
            # abandoned study's
            train(
                "maddpg",
                self.network,
                folder,
                config_file=config_file,
                config_key=self.key,
                seed=self.seed,
                overwrite=True,
                progress_bar=False,
                on_validation=proceed,
            )
        except FloatingPointError as exc:  # the weights turned NaN: these hyperparameters diverge
            trial.set_user_attr("pruned", " ".join(str(exc).split()))
            raise optuna.TrialPruned(str(exc)) from None
        if pruned:
            trial.set_user_attr("pruned", pruned[0])
            raise optuna.TrialPruned(pruned[0])
        delays = [float(row["delay_mean"]) for row in read_rows(folder / CSV)]
        finite = [d for d in delays if math.isfinite(d)]
        if not finite:
            trial.set_user_attr("pruned", "no validation scored")
            raise optuna.TrialPruned("no validation scored")
        return min(finite)


def open_storage(storage: str | None, out: Path) -> Any:
    """The Optuna storage: ``OUT/study.log`` (a journal file) by default, a ``.log`` path as a journal
    file too (as rl-zoo3 reads one), else an Optuna RDB URL; a ValueError in one line when it cannot be opened.

    :param storage: the ``--storage`` URL, or None
    :param out: the search's folder
    """
    optuna = _optuna()
    from optuna.storages import journal

    if storage is None or storage.endswith(".log"):
        path = out / STUDY_FILE if storage is None else Path(storage)
        path.parent.mkdir(parents=True, exist_ok=True)
        # the open(2) lock: the symlink lock's default does not work on every file system
        lock = journal.JournalFileOpenLock(str(path))
        return optuna.storages.JournalStorage(journal.JournalFileBackend(str(path), lock_obj=lock))
    try:
        return optuna.storages.RDBStorage(storage)
    except Exception as exc:  # SQLAlchemy's errors for a bad URL, a missing driver or an unreachable server
        problem = f"{type(exc).__name__}: {exc}"
        raise ValueError(f"--storage {storage!r} cannot be opened as an Optuna storage ({problem})") from None


def _study(search: Search, storage: str | None, study_name: str, sampler_seed: int) -> Any:
    optuna = _optuna()
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    sampler = optuna.samplers.TPESampler(seed=sampler_seed, n_startup_trials=5)
    pruner = optuna.pruners.MedianPruner(n_startup_trials=3, n_warmup_steps=0)
    return optuna.create_study(
        storage=open_storage(storage, search.out),
        study_name=study_name,
        direction="minimize",
        sampler=sampler,
        pruner=pruner,
        load_if_exists=True,
    )


def _work(
    search: Search,
    storage: str | None,
    study_name: str,
    trials: int,
    worker: int,
    threads: int | None = None,
    say: Callable[[str], None] = print,
) -> None:
    """One worker: run the study's trials until it holds ``trials`` (each worker its own sampler seed;
    ``threads``: torch's threads, 1 in each of several workers, as compare's training processes), saying
    how each one ended."""
    optuna = _optuna()
    if threads is not None:
        pin_threads(threads)
    study = _study(search, storage, study_name, search.seed * 1000 + worker)
    if len(study.trials) >= trials:
        return
    # Every trial counts, running and failed ones too: a study whose trials keep failing still ends.
    stop = optuna.study.MaxTrialsCallback(trials, states=None)

    def finished(study: Any, trial: Any) -> None:
        say(trial_line(trial))

    # A trial whose SUMO fails is recorded as failed and the study goes on.
    study.optimize(search.objective, callbacks=[stop, finished], catch=(SimulationError,), gc_after_trial=True)


def trial_line(trial: Any) -> str:
    """How a trial ended, in one line.

    :param trial: a finished (frozen) Optuna trial
    """
    state = trial.state.name.lower()
    result = f"{trial.value:.2f} s/veh" if trial.value is not None else trial.user_attrs.get("pruned", state)
    return f"trial {trial.number:03d} ({trial.user_attrs.get('folder', '?')}): {state}, {result}"


def _settings(search: Search) -> dict[str, Any]:
    """What a study's trials must share: a worker that joins it with others is refused."""
    return {
        "network": search.network.label,
        "key": search.key,
        "seed": search.seed,
        "base": yaml.safe_dump(yaml_entry(search.base), sort_keys=True),
    }


def tune(
    network: str | Network,
    out: str | Path,
    *,
    trials: int,
    jobs: int = 1,
    storage: str | None = None,
    study_name: str | None = None,
    config_file: str | Path | None = None,
    config_key: str | None = None,
    env_kwargs: dict[str, Any] | None = None,
    timesteps: int | None = None,
    seed: int = 0,
    gridlock_delay: float = GRIDLOCK_DELAY,
    announce: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Search MADDPG's hyperparameters on a network; write ``OUT/best.yml`` and return the best trial.

    :param network: a catalogue scenario's name or a :class:`~sb3_maddpg.envs.network.Network`
    :param out: the search's folder (``study.log``, ``trials/NNN``, ``best.yml``)
    :param trials: the study's trials in all (a study resumed or shared with other machines counts its earlier ones)
    :param jobs: trials at once, each in a worker process of its own
    :param storage: an Optuna storage URL (``sqlite:///study.db``, ``postgresql://...``) or a journal
        ``.log`` file; None: ``OUT/study.log``
    :param study_name: the study's name in the storage (default ``maddpg-<network>``)
    :param config_file: the base hyperparameter YAML (default ``configs/maddpg.yml``)
    :param config_key: its entry to search from (default: the scenario's, else ``default``)
    :param env_kwargs: env settings over the entry's (``begin``, ``end``, ``preset``)
    :param timesteps: every trial's budget (network decisions; default: the entry's ``n_timesteps``)
    :param seed: every trial's training seed, and the samplers'
    :param gridlock_delay: a validation delay above it (s/veh) prunes the trial
    :param announce: called with one line about the search's validation and one per finished trial (the
        workers of ``jobs`` > 1 print theirs)
    :return: ``value`` (the best validation delay), ``trial``, ``folder``, ``best_file``, ``key`` and ``counts``
        (trials by state)
    """
    from sb3_maddpg.maddpg import MADDPG
    from sb3_maddpg.model_builder import run_hyperparams

    optuna = _optuna()
    for name, value in (("--trials", trials), ("--jobs", jobs)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ValueError(f"{name} must be a whole number >= 1, got {value!r}")
    cfg.check_seed(seed)
    out = check_out(out)
    say = announce or (lambda line: None)
    net = Network.of(network)
    config_file = Path(config_file) if config_file else default_config_file("maddpg")
    base, where = run_hyperparams(config_file, config_key, net, MADDPG, env_kwargs)
    base["n_timesteps"] = cfg.check_timesteps(timesteps if timesteps is not None else base.get("n_timesteps", 10_000))
    base["validation"] = _validation(base, where, say)
    key = net.scenario or "default"
    search = Search(net, base, key, out, seed, gridlock_delay)
    name = study_name or f"maddpg-{net.label}"
    study = _study(search, storage, name, seed)  # a bad storage fails here, before any worker starts
    settings = _settings(search)
    if study.user_attrs.get("settings", settings) != settings:
        raise ValueError(
            f"study {name!r} in {storage or out / STUDY_FILE} searches other settings (network, entry, budget or seed): "
            "give another --study or --out"
        )
    study.set_user_attr("settings", settings)
    jobs = min(jobs, trials)
    if jobs == 1:
        _work(search, storage, name, trials, 0, say=say)
    else:
        # spawn: a fresh interpreter per worker (libsumo holds one simulation per process; no forked torch threads)
        context = multiprocessing.get_context("spawn")
        with concurrent.futures.ProcessPoolExecutor(jobs, mp_context=context) as pool:
            futures = [pool.submit(_work, search, storage, name, trials, worker, 1) for worker in range(jobs)]
            for future in futures:
                future.result()
    study = _study(search, storage, name, seed)
    counts = {state.name.lower(): n for state in optuna.trial.TrialState if (n := sum(t.state == state for t in study.trials))}
    if not counts.get("complete"):
        raise ValueError(f"no trial of study {name!r} finished ({counts}): none to write into {out / BEST_FILE}")
    best = study.best_trial
    best_file = out / BEST_FILE
    header = (
        f"# sb3-maddpg tune: the best of {len(study.trials)} trials of study {name!r} (trial {best.number}, "
        f"{best.user_attrs['folder']}),\n# validation delay {best.value:.2f} s/veh on seeds "
        f"{', '.join(map(str, base['validation']['seeds']))} after up to {base['n_timesteps']} decisions.\n"
    )
    text = header + yaml.safe_dump({key: best.user_attrs["entry"]}, sort_keys=False)
    write_atomic(best_file, lambda path: path.write_text(text))  # a kill mid-write keeps the previous best.yml
    return {
        "value": best.value,
        "trial": best.number,
        "folder": best.user_attrs["folder"],
        "best_file": best_file,
        "key": key,
        "counts": counts,
    }


def _validation(base: Mapping[str, Any], where: str, say: Callable[[str], None]) -> dict[str, Any]:
    """The search's validation: the entry's, else :data:`DEFAULT_VALIDATION_SEEDS` over the second half of
    the budget; a ConfigError where it would score on the evaluation seeds or never run."""
    n_timesteps = base["n_timesteps"]
    validation = base.get("validation")
    if validation is None:
        validation = {"seeds": DEFAULT_VALIDATION_SEEDS, "start": n_timesteps // 2, "every": max(1, n_timesteps // 8)}
        say(
            f"{where} has no validation: the trials validate on seeds {', '.join(map(str, DEFAULT_VALIDATION_SEEDS))} "
            f"(apart from the evaluation seeds {', '.join(map(str, EVALUATION_SEEDS))}) from decision "
            f"{validation['start']} every {validation['every']} decisions"
        )
    settings = cfg.ValidationSettings.from_config(validation, where)
    shared = sorted(set(settings.seeds) & set(EVALUATION_SEEDS))
    if shared:
        raise cfg.ConfigError(
            f"{where}: validation.seeds {list(settings.seeds)} include the evaluation seeds {shared}: "
            "a search must score on held-out seeds (e.g. 1000, 1001)"
        )
    if settings.start > n_timesteps:
        raise cfg.ConfigError(
            f"{where}: validation.start {settings.start} is past the trials' budget of {n_timesteps} decisions: "
            "no trial would be scored: give --timesteps above it, or an entry (-c FILE) whose validation starts earlier"
        )
    return dict(validation)
