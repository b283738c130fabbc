"""A new run's hyperparameters (from its YAML entry) and the model built from them, checked before anything runs."""

from __future__ import annotations

import inspect
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.vec_env import VecEnv

from sb3_maddpg import config
from sb3_maddpg.envs import Network, episode_decisions


def default_value(algo_class: type[BaseAlgorithm], name: str) -> Any:
    """The default of one of the algorithm's constructor arguments.

    :param algo_class: the SB3 algorithm class
    :param name: the argument
    """
    return inspect.signature(algo_class.__init__).parameters[name].default


def _memory_limit() -> int | None:
    """Bytes of memory and swap (Linux's MemTotal + SwapTotal): what one allocation can never exceed; None where unknown."""
    try:
        sizes = dict(line.split(":", 1) for line in Path("/proc/meminfo").read_text().splitlines() if ":" in line)
        return sum(int(sizes[key].split()[0]) * 1024 for key in ("MemTotal", "SwapTotal"))
    except (OSError, ValueError, KeyError, IndexError):
        return None


def check_buffer_memory(buffer_size: int, venv: VecEnv, where: str) -> None:
    """Refuse a replay buffer larger than the machine's memory and swap, before SB3 allocates it (a
    MemoryError otherwise): float32 observations and next observations, actions and rewards. (SB3's
    buffer is mapped lazily: one within them is allocated, and only the rows a run fills cost memory.)

    :param buffer_size: the replay buffer's transitions
    :param venv: the training VecEnv (its spaces size a transition)
    :param where: the hyperparameters' file and entry, for the message
    """
    per_transition = 4 * (2 * int(np.prod(venv.observation_space.shape)) + int(np.prod(venv.action_space.shape or (1,))) + 8)
    needed, limit = int(buffer_size) * per_transition, _memory_limit()
    if limit is not None and needed > limit:
        raise config.ConfigError(
            f"{where}: buffer_size {buffer_size} needs about {needed / 2**30:.1f} GiB for this network's observations, "
            f"more than this machine's {limit / 2**30:.1f} GiB of memory and swap: lower buffer_size"
        )


def build_model(
    algo_class: type[BaseAlgorithm], hyperparams: dict[str, Any], venv: VecEnv, seed: int, verbose: int, out: Path, where: str
) -> BaseAlgorithm:
    """A new run's model; a ConfigError naming the entry when the algorithm cannot be built from it
    (what the range checks cannot see, e.g. ``activation_fn=5``).

    :param algo_class: the SB3 algorithm class
    :param hyperparams: the run's resolved hyperparameters (:func:`run_hyperparams`)
    :param venv: the training VecEnv
    :param seed: the run's seed
    :param verbose: SB3 verbosity
    :param out: the run's folder (TensorBoard logs go to ``tensorboard/`` in it)
    :param where: the hyperparameters' file and entry, for messages
    """
    try:
        return algo_class(
            hyperparams.get("policy", "MlpPolicy"),
            venv,
            seed=seed,
            verbose=verbose,
            tensorboard_log=str(out / "tensorboard"),
            **config.constructor_kwargs(hyperparams),
        )
    except (TypeError, ValueError, RuntimeError, AttributeError) as exc:
        if isinstance(exc, config.ConfigError):
            raise
        raise config.ConfigError(
            f"{where}: the model cannot be built from these hyperparameters ({type(exc).__name__}: {exc})"
        ) from None


def run_hyperparams(
    config_file: Path,
    config_key: str | None,
    network: str | Network,
    algo_class: type[BaseAlgorithm],
    env_kwargs: dict[str, Any] | None,
) -> tuple[dict[str, Any], str]:
    """A new run's resolved hyperparameters (the entry ``config_key``, else the network's scenario's, else
    ``default``; ``env_kwargs`` over the entry's; a budget or validation schedule in episodes counted in the
    network's decisions) and where they come from, for messages.

    :param config_file: the hyperparameter YAML
    :param config_key: the entry asked for, if any
    :param network: what the run trains on: a catalogue scenario (its entry applies by default) or a
        :class:`~sb3_maddpg.envs.network.Network`
    :param algo_class: the SB3 algorithm class
    :param env_kwargs: env settings over the entry's (the command line's ``--begin``, ``--end``, ``--preset``)
    """
    network = Network.of(network)
    data = config.load_file(config_file)
    if config_key is not None:
        config.check_key(data, config_key, str(config_file))
    entry = config_key or network.scenario or "default"
    hyperparams = config.resolve(data, entry, algo_class, source=str(config_file))
    config.check_env_settings(env_kwargs or {}, "env settings")
    hyperparams["env_kwargs"] = {**hyperparams["env_kwargs"], **(env_kwargs or {})}
    where = f"{config_file} [{entry}]"
    hyperparams = config.budgets_in_decisions(hyperparams, episode_decisions(network, **hyperparams["env_kwargs"]), where)
    return hyperparams, where
