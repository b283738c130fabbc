"""Training runs: a network, an algorithm and its YAML hyperparameters in, a saved model out.

``train(...)`` writes into its output folder (:mod:`sb3_maddpg.run_folder` says which folders it may
write into): ``model.zip``, ``config.yml`` (the resolved hyperparameters, the environment settings,
the network and its files' SHA-256, the seed and the package versions, :mod:`sb3_maddpg.runs`), the per-episode
``learning_curve.csv``, TensorBoard logs under ``tensorboard/``, with a ``validation`` entry
``validation.csv`` and ``best_model.zip`` (see :mod:`sb3_maddpg.validation`) and, while it trains with
``checkpoint_every``, resumable checkpoints under ``checkpoint/`` (see :mod:`sb3_maddpg.checkpoint`).
"""

from __future__ import annotations

import csv
import inspect
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback, CallbackList
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecEnv

from sb3_maddpg import config as cfg
from sb3_maddpg.checkpoint import (
    Checkpoint,
    CheckpointCallback,
    CheckpointError,
    EpisodeSeeds,
    RestoreRandomState,
    latest_checkpoint,
    write_atomic,
)
from sb3_maddpg.common.utils import copy_atomic, data_dir
from sb3_maddpg.divergence import CHECK_EVERY, StopOnDivergence, check_finite
from sb3_maddpg.envs.joint_env import make_env
from sb3_maddpg.envs.network import Network
from sb3_maddpg.envs.scenarios import catalogue_settings, trained_settings
from sb3_maddpg.run_folder import RunFolder
from sb3_maddpg.runs import load_run_config, run_network, versions, write_run_config
from sb3_maddpg.validation import FILES as VALIDATION_FILES
from sb3_maddpg.validation import ValidationCallback, ValidationSettings


@dataclass(frozen=True)
class AlgoSpec:
    """How to train one algorithm on the traffic envs, and how to play a trained model on the joint env.

    :param load_class: returns the SB3 algorithm class (imported lazily)
    :param wrap_env: turns the joint env into what the algorithm trains on (identity by default)
    :param make_vec_env: builds the training VecEnv, ``(scenario, env_kwargs, n_envs, seed) -> VecEnv``;
        None: ``n_envs`` joint envs, each wrapped by ``wrap_env`` and a Monitor
    :param load_predictor: ``(model_path, joint_env) -> predictor`` whose ``predict`` gives one phase per
        agent for a joint observation; None: ``load_class().load`` on ``wrap_env(joint_env)``
    """

    load_class: Callable[[], type[BaseAlgorithm]]
    wrap_env: Callable[[gym.Env], gym.Env] = lambda env: env
    make_vec_env: Callable[[str | None, dict[str, Any], int, int], VecEnv] | None = None
    load_predictor: Callable[[Path, gym.Env], Any] | None = None

    def predictor(self, path: Path, env: gym.Env) -> Any:
        """A trained model of this algorithm, ready to play the joint env.

        :param path: the model's .zip
        :param env: the joint env it will control
        """
        if self.load_predictor is not None:
            return self.load_predictor(path, env)
        return self.load_class().load(path, env=self.wrap_env(env), device="cpu")


def _maddpg() -> type[BaseAlgorithm]:
    from sb3_maddpg.maddpg import MADDPG

    return MADDPG


def _dqn() -> type[BaseAlgorithm]:
    from stable_baselines3 import DQN

    return DQN


def _ddpg() -> type[BaseAlgorithm]:
    from sb3_maddpg.baselines import PhaseDDPG

    return PhaseDDPG


def _joint_discrete(env: gym.Env) -> gym.Env:
    from sb3_maddpg.baselines import JointDiscreteAction

    return JointDiscreteAction(env)


def _load_joint_dqn(path: Path, env: gym.Env) -> Any:
    from sb3_maddpg.baselines import load_joint_dqn

    return load_joint_dqn(path, env)


def _shared_vec_env(phase_scores: bool) -> Callable[[str, dict[str, Any], int, int], VecEnv]:
    def make(scenario: str | None, env_kwargs: dict[str, Any], n_envs: int, seed: int) -> VecEnv:
        from sb3_maddpg.baselines import make_shared_vec_env

        return make_shared_vec_env(scenario, env_kwargs, n_envs, seed, phase_scores=phase_scores)

    return make


def _load_shared(load_class: Callable[[], type[BaseAlgorithm]]) -> Callable[[Path, gym.Env], Any]:
    def load(path: Path, env: gym.Env) -> Any:
        from sb3_maddpg.baselines import load_shared_model

        return load_shared_model(load_class(), path, env)

    return load


ALGOS: dict[str, AlgoSpec] = {
    "maddpg": AlgoSpec(_maddpg),
    # The paper's centralized DQN: one Discrete action over every joint phase choice.
    "dqn": AlgoSpec(_dqn, wrap_env=_joint_discrete, load_predictor=_load_joint_dqn),
    # One DQN / DDPG shared by all intersections (SuperSuit), each agent acting on its own observation.
    "idqn": AlgoSpec(_dqn, make_vec_env=_shared_vec_env(phase_scores=False), load_predictor=_load_shared(_dqn)),
    "ddpg": AlgoSpec(_ddpg, make_vec_env=_shared_vec_env(phase_scores=True), load_predictor=_load_shared(_ddpg)),
}


def algo_spec(name: str) -> AlgoSpec:
    """The training recipe of an algorithm.

    :param name: the algorithm's name (``maddpg``, ...)
    """
    if name not in ALGOS:
        raise cfg.ConfigError(f"unknown algorithm {name!r}: use one of {', '.join(ALGOS)}")
    return ALGOS[name]


def default_config_file(algo: str) -> Path:
    """``configs/<algo>.yml`` of the package.

    :param algo: the algorithm's name
    """
    return data_dir("configs", "configs") / f"{algo}.yml"


class LearningCurveCallback(BaseCallback):
    """Appends one CSV row per finished training episode (Monitor's episode statistics plus the traffic's health).

    ``timesteps`` counts network decisions (summed over parallel simulations) for every algorithm.
    ``teleports``, ``gridlock`` (1: the episode was cut off because the network deadlocked) and
    ``sim_error`` (SUMO's message when it crashed and the episode was cut short) come from the
    episode's last ``info`` (the first agent's, for the shared baselines); TensorBoard gets them as
    ``traffic/teleports``, ``traffic/gridlocks`` and ``traffic/sim_errors``, per episode, averaged
    over each log interval.

    :param path: the CSV file
    :param steps_per_decision: SB3 timesteps per network decision (one per agent for the shared baselines)
    :param episodes: episodes the CSV already holds (a resumed run appends after them)
    :param elapsed: training seconds before this run (a resumed run's ``time_s`` goes on from there)
    """

    FIELDS = ("episode", "timesteps", "reward", "length", "time_s", "teleports", "gridlock", "sim_error")

    def __init__(self, path: Path, steps_per_decision: int = 1, episodes: int = 0, elapsed: float = 0.0) -> None:
        super().__init__()
        self.path = path
        self.steps_per_decision = steps_per_decision
        self.episodes = episodes
        self._elapsed_before = elapsed
        self._start = time.time()

    @property
    def elapsed(self) -> float:
        """Training seconds so far."""
        return self._elapsed_before + time.time() - self._start

    def _on_training_start(self) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = self.path.open("a" if self.episodes else "w", newline="")
        self._writer = csv.writer(self._file)
        if not self.episodes:
            self._writer.writerow(self.FIELDS)
        self._start = time.time()

    def _on_step(self) -> bool:
        for info in self.locals.get("infos", []):
            episode = info.get("episode")
            if episode is not None:
                self.episodes += 1
                teleports, gridlock = int(info.get("teleports", 0)), bool(info.get("gridlock", False))
                error = " ".join(str(info.get("sim_error", "")).split())
                self._writer.writerow(
                    [
                        self.episodes,
                        self.num_timesteps // self.steps_per_decision,
                        f"{episode['r']:.6g}",
                        episode["l"],
                        f"{self.elapsed:.2f}",
                        teleports,
                        int(gridlock),
                        error,
                    ]
                )
                self._file.flush()
                self.logger.record_mean("traffic/teleports", teleports)
                self.logger.record_mean("traffic/gridlocks", int(gridlock))
                self.logger.record_mean("traffic/sim_errors", int(bool(error)))
        return True

    def _on_training_end(self) -> None:
        self.close()

    def close(self) -> None:
        """Close the CSV (SB3 skips ``_on_training_end`` when learning raises)."""
        file = getattr(self, "_file", None)
        if file is not None and not file.closed:
            file.close()


def make_vec_env(algo: str, scenario: str | None, env_kwargs: dict[str, Any], n_envs: int, seed: int | None) -> VecEnv:
    """The training VecEnv: ``n_envs`` simulations, each SUMO in its own process when n_envs > 1.

    Joint envs draw their episode seeds through :class:`~sb3_maddpg.checkpoint.EpisodeSeeds`, so
    that checkpoints can save where each env's seed stream is.

    :param algo: the algorithm (decides the env: joint envs with its wrapper, or its own VecEnv)
    :param scenario: the catalogue scenario, or None (``env_kwargs`` name the files)
    :param env_kwargs: arguments of :func:`sb3_maddpg.make_env` (with the network's files)
    :param n_envs: number of parallel simulations
    :param seed: base seed (env i gets seed + i); None: no seed (a resumed run restores the envs' seed streams)
    """
    spec = algo_spec(algo)
    wrap = spec.wrap_env

    def factory() -> gym.Env:
        return Monitor(wrap(EpisodeSeeds(make_env(scenario, **env_kwargs), env_kwargs.get("sumo_seed"))))

    # Build one env here first so that bad input (also a joint action space too large for DQN) fails
    # in this process, before any simulation starts, with a clear message.
    probe = make_env(scenario, **env_kwargs)
    try:
        wrap(probe)
    finally:
        probe.close()
    if spec.make_vec_env is not None:
        return spec.make_vec_env(scenario, env_kwargs, n_envs, seed)
    venv: VecEnv = SubprocVecEnv([factory] * n_envs) if n_envs > 1 else DummyVecEnv([factory])
    if seed is not None:
        venv.seed(seed)
    return venv


def _default(algo_class: type[BaseAlgorithm], name: str) -> Any:
    return inspect.signature(algo_class.__init__).parameters[name].default


def _memory_limit() -> int | None:
    """Bytes of memory and swap (Linux's MemTotal + SwapTotal): what one allocation can never exceed; None where unknown."""
    try:
        sizes = dict(line.split(":", 1) for line in Path("/proc/meminfo").read_text().splitlines() if ":" in line)
        return sum(int(sizes[key].split()[0]) * 1024 for key in ("MemTotal", "SwapTotal"))
    except (OSError, ValueError, KeyError, IndexError):
        return None


def _check_buffer_memory(buffer_size: int, venv: VecEnv, where: str) -> None:
    """Refuse a replay buffer larger than the machine's memory and swap, before SB3 allocates it (a
    MemoryError otherwise): float32 observations and next observations, actions and rewards. (SB3's
    buffer is mapped lazily: one within them is allocated, and only the rows a run fills cost memory.)"""
    per_transition = 4 * (2 * int(np.prod(venv.observation_space.shape)) + int(np.prod(venv.action_space.shape or (1,))) + 8)
    needed, limit = int(buffer_size) * per_transition, _memory_limit()
    if limit is not None and needed > limit:
        raise cfg.ConfigError(
            f"{where}: buffer_size {buffer_size} needs about {needed / 2**30:.1f} GiB for this network's observations, "
            f"more than this machine's {limit / 2**30:.1f} GiB of memory and swap: lower buffer_size"
        )


def _build_model(
    algo_class: type[BaseAlgorithm], hyperparams: dict[str, Any], venv: VecEnv, seed: int, verbose: int, out: Path, where: str
) -> BaseAlgorithm:
    """A new run's model; a ConfigError naming the entry when the algorithm cannot be built from it
    (what the range checks cannot see, e.g. ``activation_fn=5``)."""
    try:
        return algo_class(
            hyperparams.get("policy", "MlpPolicy"),
            venv,
            seed=seed,
            verbose=verbose,
            tensorboard_log=str(out / "tensorboard"),
            **cfg.constructor_kwargs(hyperparams),
        )
    except (TypeError, ValueError, RuntimeError, AttributeError) as exc:
        if isinstance(exc, cfg.ConfigError):
            raise
        raise cfg.ConfigError(
            f"{where}: the model cannot be built from these hyperparameters ({type(exc).__name__}: {exc})"
        ) from None


def _hyperparams(
    config_file: Path, config_key: str | None, scenario: str | None, algo_class: type[BaseAlgorithm], env_kwargs: Any
) -> tuple[dict[str, Any], str]:
    """A new run's resolved hyperparameters (the entry ``config_key``, else the scenario's, else
    ``default``; ``env_kwargs`` over the entry's) and where they come from, for messages."""
    data = cfg.load_file(config_file)
    if config_key is not None:
        cfg.check_key(data, config_key, str(config_file))
    entry = config_key or scenario or "default"
    hyperparams = cfg.resolve(data, entry, algo_class, source=str(config_file))
    cfg.check_env_settings(env_kwargs or {}, "env settings")
    hyperparams["env_kwargs"] = {**hyperparams["env_kwargs"], **(env_kwargs or {})}
    return hyperparams, f"{config_file} [{entry}]"


def train(
    algo: str,
    network: str | Network | None,
    out_dir: str | Path,
    *,
    env_kwargs: dict[str, Any] | None = None,
    config_file: str | Path | None = None,
    config_key: str | None = None,
    timesteps: int | None = None,
    seed: int = 0,
    checkpoint_every: int | None = None,
    resume: bool = False,
    overwrite: bool = False,
    progress_bar: bool = True,
    verbose: int = 0,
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

    :param algo: ``maddpg``, or a baseline: ``dqn`` (centralized), ``idqn``, ``ddpg`` (shared by the intersections)
    :param network: a catalogue scenario's name or a :class:`~sb3_maddpg.envs.network.Network`
        (your files, a scenario with other demand, a subset of the lights); None with ``resume``
    :param out_dir: the output folder
    :param env_kwargs: env settings over the entry's ``env_kwargs`` (``begin``, ``end``, ``preset``, ...);
        recorded with them
    :param config_file: the hyperparameter YAML (default: ``configs/<algo>.yml``)
    :param config_key: the entry to use (default: the scenario's, else ``default``)
    :param timesteps: override of the entry's ``n_timesteps`` (network decisions, summed over parallel simulations)
    :param seed: the run's seed
    :param checkpoint_every: save a checkpoint every this many network decisions (None: none; a
        resumed run keeps its run's unless given); the checkpoints are removed when the run finishes
    :param resume: continue the interrupted run in ``out_dir`` instead of starting one
    :param overwrite: replace a finished run in ``out_dir``, once this one has saved its model (see
        :mod:`sb3_maddpg.run_folder`); without it, a finished run there is refused
    :param progress_bar: show a progress bar
    :param verbose: SB3 verbosity
    """
    spec = algo_spec(algo)
    algo_class = spec.load_class()
    cfg.check_seed(seed)
    folder = RunFolder(out_dir, overwrite=overwrite, resume=resume)  # the folder's rules, checked before anything runs
    out = folder.work  # the run's folder, or its stage while it overwrites a finished run
    checkpoints = out / "checkpoint"
    checkpoint: Checkpoint | None = None
    if resume:
        if isinstance(network, Network) or env_kwargs:
            raise CheckpointError(f"a resumed run plays the network and env settings of {out / 'config.yml'}: leave them out")
        given = {"config_file": config_file, "config_key": config_key, "n_timesteps": timesteps}
        run = resumable_run(out, algo=algo, scenario=network, seed=seed, **given)
        net, where = run_network(run, out / "config.yml"), str(out / "config.yml")
        checkpoint = latest_checkpoint(checkpoints)
        if checkpoint is None:
            raise CheckpointError(
                f"{out} has no complete checkpoint to resume from (runs keep them in {checkpoints} while they train "
                "with --checkpoint-every, and remove them when they finish): train it again without --resume"
            )
        hyperparams, n_timesteps = run["hyperparams"], int(run["n_timesteps"])
        if checkpoint_every is None:
            checkpoint_every = run.get("checkpoint_every")
    else:
        net = Network.of(network)
        config_file = Path(config_file) if config_file else default_config_file(algo)
        hyperparams, where = _hyperparams(config_file, config_key, net.scenario, algo_class, env_kwargs)
        n_timesteps = cfg.check_timesteps(timesteps if timesteps is not None else hyperparams.get("n_timesteps", 10_000))
    validation = hyperparams.get("validation")
    if validation is not None:
        validation = ValidationSettings.from_config(validation, where)
    if checkpoint_every is not None and checkpoint_every < 1:
        raise cfg.ConfigError(f"checkpoint_every must be >= 1 network decisions, got {checkpoint_every}")
    scenario, settings, n_envs = net.scenario, hyperparams["env_kwargs"], hyperparams.get("n_envs", 1)
    if checkpoint is not None:  # the catalogue's defaults the run started under, if they changed since
        settings = trained_settings(settings, run.get("scenario_settings"), run["scenario"], scenario, None)
    env_kwargs = {**settings, **net.env_kwargs()}  # what every env of the run is built from
    venv = make_vec_env(algo, scenario, env_kwargs, n_envs, seed if checkpoint is None else checkpoint.env_seed(seed))
    # SB3 counts a timestep per VecEnv entry: one per network on the joint env, one per agent for the
    # shared baselines; n_timesteps counts network decisions, so every algorithm gets the same simulation budget.
    per_decision = venv.num_envs // n_envs
    curve_path = out / "learning_curve.csv"
    if checkpoint is None:
        curve = LearningCurveCallback(curve_path, per_decision)
    else:
        curve = LearningCurveCallback(curve_path, per_decision, checkpoint.episodes, checkpoint.state["elapsed"])
    try:
        _check_buffer_memory(hyperparams.get("buffer_size", _default(algo_class, "buffer_size")), venv, where)
        with folder.locked():  # after the env: bad input leaves no run folder
            learning = False
            try:
                callbacks: list[BaseCallback] = [curve]
                if checkpoint is None:
                    out.mkdir(parents=True, exist_ok=True)
                    folder.clear_unfinished()  # an earlier unfinished run's checkpoints and best model are not this run's
                    model = _build_model(algo_class, hyperparams, venv, seed, verbose, out, where)
                    resolved = {
                        "algo": algo,
                        "scenario": scenario,
                        "seed": seed,
                        "n_timesteps": n_timesteps,
                        "config_file": str(config_file),
                        "config_key": config_key,
                        "checkpoint_every": checkpoint_every,
                        "hyperparams": {k: v for k, v in hyperparams.items() if k != "policy_kwargs"},
                        "policy_kwargs": repr(hyperparams.get("policy_kwargs", {})),
                        # the catalogue's defaults this run trained under: evaluation keeps them if they change later
                        "scenario_settings": catalogue_settings(scenario, settings.get("preset")),
                        "network": net.record(),
                        "versions": versions(),
                    }
                    write_run_config(out, resolved)
                else:
                    folder.remove_temporaries()  # validations the kill interrupted
                    checkpoint.restore_envs(venv)
                    model = checkpoint.load_model(algo_class, venv, verbose=verbose, tensorboard_log=str(out / "tensorboard"))
                    # The curve as it was at the checkpoint: rows of episodes finished after it are dropped.
                    copy_atomic(checkpoint.folder / "learning_curve.csv", curve_path)
                    checkpoint.restore_extras(out, VALIDATION_FILES)
                    callbacks.append(RestoreRandomState(checkpoint.state))
                if validation is not None:
                    callbacks.append(ValidationCallback(validation, out, scenario, env_kwargs, per_decision, verbose))
                kept = f"its checkpoints from before are kept in {checkpoints}" if checkpoint_every else "no model was saved"
                callbacks.append(StopOnDivergence(CHECK_EVERY * per_decision, kept))
                if checkpoint_every is not None:
                    extras = [out / name for name in VALIDATION_FILES]
                    callbacks.append(CheckpointCallback(checkpoints, checkpoint_every, curve, extras))
                learning = True
            finally:
                if not learning and checkpoint is None:
                    folder.abandon()  # a start that failed leaves nothing half-written
            model.learn(
                n_timesteps * per_decision - model.num_timesteps,
                callback=CallbackList(callbacks),
                progress_bar=progress_bar,
                reset_num_timesteps=checkpoint is None,
            )
            check_finite(model, kept)
            write_atomic(out / "model.zip", model.save)  # an interrupted save never leaves half a model
            shutil.rmtree(checkpoints, ignore_errors=True)  # the run is complete: nothing is left to resume
            folder.promote()  # an overwrite replaces the finished run only now
    finally:
        venv.close()
        curve.close()
    return folder.out / "model.zip"


def resumable_run(out_dir: str | Path, **expected: Any) -> dict[str, Any]:
    """The settings (``config.yml``) of the run in ``out_dir`` (or of its interrupted overwrite), for
    :func:`train` to resume it.

    :param out_dir: the run's folder
    :param expected: settings the caller asks for (``algo=``, ``seed=``, ...; None: any): a
        :class:`~sb3_maddpg.checkpoint.CheckpointError` unless the run has them
    """
    out = Path(out_dir)
    run = load_run_config(RunFolder(out, resume=True).work / "model.zip")
    if run is None:
        raise CheckpointError(
            f"{out} has no config.yml of a `sb3-maddpg train` run: nothing to resume; "
            f"start one with `sb3-maddpg train --scenario NAME --out {out}`"
        )
    for key, value in expected.items():
        if value is None:
            continue
        same = Path(value).resolve() == Path(run[key]).resolve() if key == "config_file" else run.get(key) == value
        if not same:
            raise CheckpointError(
                f"the run in {out} has {key} {run.get(key)!r}, not {value!r}: resume it without that setting "
                "(its config.yml has the run's), or train into another folder"
            )
    return run
