"""The VecEnv a training runs on: ``n_envs`` simulations of its network."""

from __future__ import annotations

import warnings
from typing import Any

from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecEnv

from sb3_maddpg.algos import algo_spec
from sb3_maddpg.common.threads import usable_cores
from sb3_maddpg.common.wrappers import EpisodeSeeds
from sb3_maddpg.envs.joint_env import make_env
from sb3_maddpg.envs.network import Network


def make_training_venv(algo: str, network: Network, settings: dict[str, Any], n_envs: int, seed: int | None) -> VecEnv:
    """The training VecEnv: ``n_envs`` simulations, each SUMO in its own process when n_envs > 1.

    The joint envs draw their episode seeds through :class:`~sb3_maddpg.common.wrappers.EpisodeSeeds`,
    so that checkpoints can save where each env's seed stream is. Algorithms with a VecEnv of their
    own (:attr:`~sb3_maddpg.algos.AlgoSpec.own_vec_env`) build it from the same arguments.

    :param algo: the algorithm (decides the env: joint envs with its wrapper, or its own VecEnv)
    :param network: the network, demand and lights to play
    :param settings: env settings: :func:`sb3_maddpg.make_env`'s arguments beside the network
    :param n_envs: number of parallel simulations
    :param seed: base seed (env i gets seed + i); None: no seed (a resumed run restores the envs' seed streams)
    """
    spec = algo_spec(algo)
    cores = usable_cores()
    if n_envs > cores:
        warnings.warn(
            f"n_envs {n_envs} runs more simulations than this machine's {cores} cores: they take turns, and the run is "
            f"slower than with n_envs {cores}",
            stacklevel=2,
        )
    if spec.own_vec_env is not None:
        return spec.own_vec_env(network, settings, n_envs, seed)
    # The env is built here, so that bad input (also a joint action space too large for DQN) fails in this
    # process with a clear message; SUMO starts only at its first reset. More than one: each worker
    # process gets a copy of it.
    env = spec.wrap_env(EpisodeSeeds(make_env(network, **settings), settings.get("sumo_seed")))
    if n_envs > 1:
        try:
            # spawn, not SB3's forkserver: this process's one fork server is the validations' pool's, with its
            # modules preloaded (common.processes.share_fork_server); a worker imports as much either way
            venv: VecEnv = SubprocVecEnv([lambda: Monitor(env)] * n_envs, start_method="spawn")
        finally:
            env.close()
    else:
        venv = DummyVecEnv([lambda: Monitor(env)])
    if seed is not None:
        venv.seed(seed)
    return venv
