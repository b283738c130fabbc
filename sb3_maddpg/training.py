"""Training runs: a network, an algorithm and its YAML hyperparameters in, a saved model out.

``train(...)`` writes into its output folder (:mod:`sb3_maddpg.run_folder` says which folders it may
write into): ``model.zip``, ``config.yml`` (the resolved hyperparameters, the environment settings,
the network and its files' SHA-256, the seed and the package versions, :mod:`sb3_maddpg.runs`), the per-episode
``learning_curve.csv`` (:mod:`sb3_maddpg.learning_curve`), TensorBoard logs under ``tensorboard/``, with a
``validation`` entry ``validation.csv`` and ``best_model.zip`` (see :mod:`sb3_maddpg.validation`) and, while it
trains with ``checkpoint_every``, resumable checkpoints under ``checkpoint/`` (see :mod:`sb3_maddpg.checkpoint`).
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback, CallbackList

from sb3_maddpg import config as cfg
from sb3_maddpg.algos import algo_spec, default_config_file
from sb3_maddpg.checkpoint import (
    Checkpoint,
    CheckpointError,
    RestoreRandomState,
    ResumableCheckpointCallback,
    latest_checkpoint,
)
from sb3_maddpg.common.checks import check_seed, device_problem
from sb3_maddpg.common.memory import reuse_freed_memory
from sb3_maddpg.common.threads import apply_threads, check_threads, given_threads
from sb3_maddpg.common.utils import copy_atomic, write_atomic
from sb3_maddpg.divergence import CHECK_EVERY, StopOnDivergence, check_finite
from sb3_maddpg.envs.network import Network
from sb3_maddpg.envs.scenarios import trained_settings
from sb3_maddpg.learning_curve import LearningCurveCallback
from sb3_maddpg.model_builder import build_model, check_buffer_memory, default_value, run_hyperparams
from sb3_maddpg.run_folder import RunFolder
from sb3_maddpg.runs import load_run_config, run_network, versions, write_run_config
from sb3_maddpg.training_env import make_training_venv
from sb3_maddpg.validation import FILES as VALIDATION_FILES
from sb3_maddpg.validation import ValidationCallback


@dataclass
class _Start:
    """What a training starts from: a new run's settings, or an interrupted run's and its checkpoint."""

    network: Network
    hyperparams: dict[str, Any]
    settings: dict[str, Any]  # the env settings every env of the run is built with
    n_timesteps: int
    where: str  # where the hyperparameters come from, for messages
    checkpoint_every: int | None
    config_file: Path | None = None  # a new run's hyperparameter file
    checkpoint: Checkpoint | None = None  # a resumed run's
    device: str | None = None  # a resumed run's device, as its config.yml records it
    threads: int | None = None  # the run's torch threads: a resumed run's, as recorded; a new run's once chosen


def train(
    algo: str | None,
    network: str | Network | None,
    out_dir: str | Path,
    *,
    env_kwargs: dict[str, Any] | None = None,
    config_file: str | Path | None = None,
    config_key: str | None = None,
    timesteps: int | None = None,
    seed: int | None = None,
    checkpoint_every: int | None = None,
    resume: bool = False,
    overwrite: bool = False,
    progress_bar: bool = True,
    verbose: int = 0,
    announce: Callable[[str], None] | None = None,
    on_validation: Callable[[int, float], bool] | None = None,
    threads: int | str | None = "auto",
    device: str | None = None,
    inline_validation: bool = False,
) -> Path:
    """Train an algorithm on a network and save everything into ``out_dir``; return the model's path.

    With ``resume``, an interrupted run continues from the last complete checkpoint in
    ``out_dir/checkpoint/``: model, replay buffer, counters and random generators as they were, the
    learning curve cut back to the checkpoint's episodes, until the run's total ``n_timesteps``. The
    settings are the run's (``config.yml`` and the saved model; the hyperparameter file is not read
    again) and so is the network (``config.yml``'s record, its files checked against their SHA-256);
    ``algo``, a scenario name, ``seed`` and any of ``config_file``, ``config_key``, ``timesteps``
    given must match them. The episode interrupted by the kill is lost: each env
    starts it again from its beginning (same SUMO seed for MADDPG and DQN, whose resumed run then
    retraces the uninterrupted one when the checkpoint fell on an episode end; a new seed for the
    shared baselines, whose SuperSuit envs do not expose their seed streams).

    Like ``MADDPG.learn()``, it sets glibc's mmap and trim thresholds for the whole process
    (:mod:`sb3_maddpg.common.memory`; ``SB3_MADDPG_KEEP_ALLOCATOR=1`` leaves the allocator alone).

    :param algo: ``maddpg``, or a baseline: ``dqn`` (centralized), ``idqn``, ``ddpg`` (shared by the
        intersections); None: ``maddpg``, or with ``resume`` the run's
    :param network: a catalogue scenario's name or a :class:`~sb3_maddpg.envs.network.Network`
        (your files, a scenario with other demand, a subset of the lights); None with ``resume``
    :param out_dir: the output folder
    :param env_kwargs: env settings over the entry's ``env_kwargs`` (``begin``, ``end``, ``preset``, ...);
        recorded with them
    :param config_file: the hyperparameter YAML (default: ``configs/<algo>.yml``)
    :param config_key: the entry to use (default: the scenario's, else ``default``)
    :param timesteps: override of the entry's ``n_timesteps`` (network decisions, summed over parallel simulations)
    :param seed: the run's seed; None: 0, or with ``resume`` the run's
    :param checkpoint_every: save a checkpoint every this many network decisions (None: none; a
        resumed run keeps its run's unless given); the checkpoints are removed when the run finishes
    :param resume: continue the interrupted run in ``out_dir`` instead of starting one
    :param overwrite: replace a finished run in ``out_dir``, once this one has saved its model (see
        :mod:`sb3_maddpg.run_folder`); without it, a finished run there is refused
    :param progress_bar: show a progress bar
    :param verbose: SB3 verbosity
    :param announce: called with one line saying what the training does (network, hyperparameters'
        entry, budget, folder) before it starts, and one after each validation with its delay; the
        CLI prints them
    :param on_validation: with a ``validation`` entry, called after each validation with the network
        decisions so far and the mean delay; False ends the training there (its model is saved as a
        finished run's): how ``sb3-maddpg tune`` prunes a trial
    :param threads: torch's intra-op threads: ``"auto"``, the cores other work leaves free when the run starts, one
        less while a validation plays beside it (for the whole run for the learners whose update depends on the
        count: :mod:`sb3_maddpg.common.threads`; ``OMP_NUM_THREADS`` wins), a
        count, or None to leave torch's setting as it is. The count is recorded in ``config.yml``; a resumed run
        takes it again unless given one
    :param device: where the networks live: ``cpu``, ``cuda``, ``cuda:N`` or ``auto`` (CUDA when there is one),
        recorded in ``config.yml`` beside the hyperparameters (a resources setting: compare's found runs are
        not matched on it); None: the entry's ``device``, else ``auto``; a resumed run's own
    :param inline_validation: play the ``validation`` episodes in the training process (through traci) instead
        of in a process of their own while the training goes on (the same scores). That process is forked
        from a server process, which imports the calling script's ``__main__`` module as
        :mod:`multiprocessing` does: a script that trains at import time needs ``if __name__ == "__main__":``
        (as SB3's ``SubprocVecEnv`` does)
    """
    # A resumed run's config.yml is read once, here: it names the algorithm and seed when they are not given.
    folder = RunFolder(out_dir, overwrite=overwrite, resume=True) if resume else None
    run = _saved_run(folder.work, Path(out_dir)) if folder is not None else None
    algo = algo if algo is not None else run["algo"] if run is not None else "maddpg"
    seed = seed if seed is not None else run["seed"] if run is not None else 0
    algo_class = algo_spec(algo).load_class()
    check_seed(seed)
    problem = device_problem(device) if device is not None else None
    if problem:
        raise cfg.ConfigError(f"device must be {problem}, got {device!r}")
    check_threads(threads)
    if folder is None:
        folder = RunFolder(out_dir, overwrite=overwrite)  # the folder's rules, checked before anything runs
    out = folder.work  # the run's folder, or its stage while it overwrites a finished run
    checkpoints = out / "checkpoint"
    if run is not None:
        if isinstance(network, Network) or env_kwargs:
            raise CheckpointError(f"a resumed run plays the network and env settings of {out / 'config.yml'}: leave them out")
        given = {"config_file": config_file, "config_key": config_key, "n_timesteps": timesteps}
        start = _resumed(run, out, checkpoint_every, algo=algo, scenario=network, seed=seed, **given)
    else:
        start = _new(algo, algo_class, network, env_kwargs, config_file, config_key, timesteps, checkpoint_every)
    checkpoint, hyperparams, net, checkpoint_every = start.checkpoint, start.hyperparams, start.network, start.checkpoint_every
    validation = hyperparams.get("validation")
    if validation is not None:
        validation = cfg.ValidationSettings.from_config(validation, start.where)
    if checkpoint_every is not None and checkpoint_every < 1:
        raise cfg.ConfigError(f"checkpoint_every must be >= 1 network decisions, got {checkpoint_every}")
    n_envs = hyperparams.get("n_envs", 1)
    beside = validation is not None and not inline_validation and on_validation is None
    cores, shared = _apply_threads(threads, start, validation if beside else None, algo_spec(algo).any_thread_count)
    if announce is not None:
        done = f", from its checkpoint at {checkpoint.step} decisions" if checkpoint is not None else ""
        checks = f", validated on seeds {', '.join(map(str, validation.seeds))}" if validation is not None else ""
        if validation is not None and validation.start > start.n_timesteps:
            checks = f", no validation (validation.start {validation.start} is past the budget)"
        on = f"torch on {start.threads} thread{'s' if start.threads > 1 else ''}"
        announce(
            f"training {algo} (seed {seed}) on {net.label} with {start.where}: {start.n_timesteps} decisions{done}{checks}, "
            f"{on}, into {folder.out}"
        )
    venv = make_training_venv(algo, net, start.settings, n_envs, seed if checkpoint is None else checkpoint.env_seed(seed))
    # SB3 counts a timestep per VecEnv entry: one per network on the joint env, one per agent for the
    # shared baselines; n_timesteps counts network decisions, so every algorithm gets the same simulation budget.
    per_decision = venv.num_envs // n_envs
    curve_path = out / "learning_curve.csv"
    if checkpoint is None:
        curve = LearningCurveCallback(curve_path, per_decision, env_id=net.label)
    else:
        curve = LearningCurveCallback(curve_path, per_decision, checkpoint.episodes, checkpoint.state["elapsed"], net.label)
    validator: ValidationCallback | None = None
    model: BaseAlgorithm | None = None
    reuse_freed_memory()  # every learner's updates (MADDPG's learn() sets it as well)
    try:
        check_buffer_memory(hyperparams.get("buffer_size", default_value(algo_class, "buffer_size")), venv, start.where)
        with folder.locked():  # after the env: bad input leaves no run folder
            learning = False
            try:
                callbacks: list[BaseCallback] = [curve]
                if checkpoint is None:
                    out.mkdir(parents=True, exist_ok=True)
                    folder.clear_unfinished()  # an earlier unfinished run's checkpoints and best model are not this run's
                    on = {**hyperparams, "device": device} if device is not None else hyperparams
                    model = build_model(algo_class, on, venv, seed, verbose, out, start.where)
                    write_run_config(out, _record(algo, seed, config_key, start, device))
                else:
                    folder.remove_temporaries()  # validations the kill interrupted
                    checkpoint.restore_envs(venv)
                    # the device asked for, else the run's own (recorded, or its entry's)
                    where = device or start.device or hyperparams.get("device", "auto")
                    logs = str(out / "tensorboard")
                    model = checkpoint.load_model(algo_class, venv, verbose=verbose, tensorboard_log=logs, device=where)
                    # The curve as it was at the checkpoint: rows of episodes finished after it are dropped.
                    copy_atomic(checkpoint.folder / "learning_curve.csv", curve_path)
                    checkpoint.restore_extras(out, VALIDATION_FILES)
                    callbacks.append(RestoreRandomState(checkpoint.state))
                if validation is not None:
                    given = (validation, out, net, start.settings, per_decision, verbose, announce)
                    validator = ValidationCallback(
                        *given, proceed=on_validation, inline=inline_validation, processes=cores, threads=shared
                    )
                    callbacks.append(validator)
                kept = f"its checkpoints from before are kept in {checkpoints}" if checkpoint_every else "no model was saved"
                callbacks.append(StopOnDivergence(CHECK_EVERY * per_decision, kept))
                if checkpoint_every is not None:
                    extras = [out / name for name in VALIDATION_FILES]
                    wait = validator.wait if validator is not None else None
                    callbacks.append(ResumableCheckpointCallback(checkpoints, checkpoint_every, curve, extras, wait))
                learning = True
            finally:
                if not learning and checkpoint is None:
                    folder.abandon()  # a start that failed leaves nothing half-written
            model.learn(
                start.n_timesteps * per_decision - model.num_timesteps,
                callback=CallbackList(callbacks),
                progress_bar=progress_bar,
                reset_num_timesteps=checkpoint is None,
            )
            check_finite(model, kept)
            write_atomic(out / "model.zip", model.save)  # an interrupted save never leaves half a model
            shutil.rmtree(checkpoints, ignore_errors=True)  # the run is complete: nothing is left to resume
            folder.promote()  # an overwrite replaces the finished run only now
    finally:
        try:
            if validator is not None:
                validator.close()  # an interrupted run's validations under way stop
        finally:
            venv.close()
            curve.close()
            _close_logger(model)
    return folder.out / "model.zip"


def _close_logger(model: BaseAlgorithm | None) -> None:
    """Close the run's SB3 logger (set by ``learn``): its TensorBoard writer keeps a thread and an open file
    otherwise, one more for every training of the process."""
    logger = getattr(model, "_logger", None)
    if logger is not None:
        logger.close()


def _apply_threads(
    threads: int | str | None, start: _Start, beside: cfg.ValidationSettings | None, any_count: bool
) -> tuple[int, int | None]:
    """Set the run's torch threads (``start.threads``); return the cores its validations may use while the
    training waits for them, and the count they share with it (one thread less while one plays beside the
    training: :class:`~sb3_maddpg.validation.ValidationCallback`'s ``threads``), or None.

    Torch's threads spin while one waits for its core (cologne8 on 2 cores, two threads: 2.3-2.9 s an episode,
    9-10 s while a validation played beside them), so a training leaves a core to the validations that play
    beside it: only while one plays where the learner's update is the same on any count, for the whole run
    otherwise. A count given (``--threads``, ``OMP_NUM_THREADS``: a worker's share) is the run's whole share,
    and a resumed run keeps the count it started on.

    :param threads: the ``threads`` setting of :func:`train`
    :param start: the run's start (a resumed run's recorded count)
    :param beside: the validation settings when the validations play beside the training, else None
    :param any_count: the learner's update gives the same bits on any thread count
    """
    chosen = threads == "auto" and given_threads() is None
    recorded = threads == "auto" and start.threads is not None
    cores = start.threads = apply_threads(start.threads if recorded else threads)
    if beside is None or not chosen:
        return cores, None
    if any_count:
        return cores, cores
    if not recorded and beside.start <= start.n_timesteps:
        start.threads = apply_threads(max(1, cores - 1))
    return cores, None


def _new(
    algo: str,
    algo_class: type[BaseAlgorithm],
    network: str | Network | None,
    env_kwargs: dict[str, Any] | None,
    config_file: str | Path | None,
    config_key: str | None,
    timesteps: int | None,
    checkpoint_every: int | None,
) -> _Start:
    """A new run's start: its network, and its hyperparameters from its YAML entry."""
    net = Network.of(network)
    config_file = Path(config_file) if config_file else default_config_file(algo)
    hyperparams, where = run_hyperparams(config_file, config_key, net, algo_class, env_kwargs)
    n_timesteps = cfg.check_timesteps(timesteps if timesteps is not None else hyperparams.get("n_timesteps", 10_000))
    return _Start(net, hyperparams, hyperparams["env_kwargs"], n_timesteps, where, checkpoint_every, config_file)


def _resumed(run: dict[str, Any], out: Path, checkpoint_every: int | None, **expected: Any) -> _Start:
    """An interrupted run's start: the settings of its config.yml (``run``), which must have ``expected``'s,
    and its last checkpoint."""
    _check_run(run, out, expected)
    where = out / "config.yml"
    net = run_network(run, where)
    checkpoint = latest_checkpoint(out / "checkpoint")
    if checkpoint is None:
        raise CheckpointError(
            f"{out} has no complete checkpoint to resume from (runs keep them in {out / 'checkpoint'} while they train "
            "with --checkpoint-every, and remove them when they finish): train it again without --resume"
        )
    hyperparams = run["hyperparams"]
    # The catalogue's defaults the run started under, if they changed since.
    settings = trained_settings(hyperparams["env_kwargs"], run.get("scenario_settings"), run["scenario"], net.scenario, None)
    every = run.get("checkpoint_every") if checkpoint_every is None else checkpoint_every
    recorded = {"device": run.get("device"), "threads": run.get("threads")}
    return _Start(net, hyperparams, settings, int(run["n_timesteps"]), str(where), every, checkpoint=checkpoint, **recorded)


def _record(algo: str, seed: int, config_key: str | None, start: _Start, device: str | None) -> dict[str, Any]:
    """A new run's ``config.yml``."""
    hyperparams, net = start.hyperparams, start.network
    return {
        "threads": start.threads,  # a resumed run takes the same count again
        **({"device": str(device)} if device is not None else {}),
        "algo": algo,
        "scenario": net.scenario,
        "seed": seed,
        "n_timesteps": start.n_timesteps,
        "config_file": str(start.config_file),
        "config_key": config_key,
        "checkpoint_every": start.checkpoint_every,
        "hyperparams": {k: v for k, v in hyperparams.items() if k != "policy_kwargs"},
        "policy_kwargs": repr(hyperparams.get("policy_kwargs", {})),
        # the catalogue's defaults this run trained under: evaluation keeps them if they change later
        "scenario_settings": net.entry.settings(start.settings.get("preset")) if net.entry is not None else {},
        "network": net.record(),
        "versions": versions(),
    }


def _saved_run(work: Path, out: Path) -> dict[str, Any]:
    """The config.yml of the run to resume in its working folder ``work`` (of the run folder ``out``)."""
    run = load_run_config(work / "model.zip")
    if run is None:
        raise CheckpointError(
            f"{out} has no config.yml of a `sb3-maddpg train` run: nothing to resume; "
            f"start one with `sb3-maddpg train --scenario NAME --out {out}`"
        )
    return run


def _check_run(run: dict[str, Any], out: Path, expected: dict[str, Any]) -> None:
    """A CheckpointError unless the run has the settings ``expected`` gives (None: any)."""
    for key, value in expected.items():
        if value is None:
            continue
        same = Path(value).resolve() == Path(run[key]).resolve() if key == "config_file" else run.get(key) == value
        if not same:
            raise CheckpointError(
                f"the run in {out} has {key} {run.get(key)!r}, not {value!r}: resume it without that setting "
                "(its config.yml has the run's), or train into another folder"
            )
