"""Training VecEnvs of the parameter-shared baselines: one SB3 "env" per intersection, through SuperSuit.

The PettingZoo :class:`~sb3_maddpg.envs.TrafficSignalEnv` is padded to common observation and
action spaces (SuperSuit's ``pad_observations_v0`` / ``pad_action_space_v0``), turned into a vector
env with one entry per agent (``pettingzoo_env_to_vec_env_v1``) and copied ``n_envs`` times
(``concat_vec_envs_v1``, one process per copy: libsumo runs one simulation per process).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
import supersuit as ss
from gymnasium import spaces
from pettingzoo import ParallelEnv
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvStepReturn
from supersuit.vector.sb3_vector_wrapper import SB3VecEnvWrapper

from sb3_maddpg.envs.joint_env import make_parallel_env
from sb3_maddpg.envs.network import Network


def phase_scores_v0(env: ParallelEnv) -> ParallelEnv:
    """Replace each agent's Discrete(n) phase choice by n continuous scores in [-1, 1]; the argmax is the phase.

    :param env: a PettingZoo env with Discrete action spaces
    """
    return ss.action_lambda_v1(
        env,
        lambda scores, space: int(np.argmax(scores)),
        lambda space: spaces.Box(-1.0, 1.0, (int(space.n),), dtype=np.float32),
    )


def shared_parallel_env(env: ParallelEnv, phase_scores: bool = False) -> ParallelEnv:
    """The traffic env with every agent in the same padded spaces, as one shared policy needs.

    Observations are zero-padded at the end to the largest one. Discrete actions are padded to
    the most phases: SuperSuit maps a padded choice to phase 0 (a deterministic valid phase; the
    evaluation predictor masks padded Q-values instead). Phase scores are padded with entries that
    are dropped before the argmax, so they never select anything.

    :param env: the per-intersection env
    :param phase_scores: continuous phase scores (DDPG) instead of a Discrete phase (DQN)
    """
    if phase_scores:
        env = phase_scores_v0(env)
    return ss.pad_observations_v0(ss.pad_action_space_v0(env))


class SeededSB3VecEnv(SB3VecEnvWrapper):
    """SuperSuit's SB3 adapter plus what SB3 2.9 needs from it.

    ``seed()`` (SB3 calls it for ``seed=``; SuperSuit's ConcatVecEnv has none) keeps the seed for
    the next reset, and a time-limit end is marked ``TimeLimit.truncated`` (as DummyVecEnv does) so
    that the replay buffer bootstraps through it, as it does for MADDPG on the joint env.
    """

    _seed: int | None = None

    def seed(self, seed: int | None = None) -> list[int | None]:
        """Seed the next reset: copy i of the network gets ``seed + i``.

        :param seed: the base seed
        """
        self._seed = seed
        return [None] * self.num_envs

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        # SuperSuit's vec envs have no get_attr; SB3 reads render_mode through it.
        if attr_name == "render_mode":
            return [self.render_mode] * self.num_envs
        raise AttributeError(f"the agents' envs of a SuperSuit vec env do not expose {attr_name!r}")

    def reset(self) -> np.ndarray:
        observations, self.reset_infos = self.venv.reset(seed=self._seed)
        self._seed = None
        return observations

    def step_wait(self) -> VecEnvStepReturn:
        observations, rewards, terminations, truncations, infos = self.venv.step_wait()
        for info, terminated, truncated in zip(infos, terminations, truncations):
            info["TimeLimit.truncated"] = bool(truncated and not terminated)
        return observations, rewards, np.logical_or(terminations, truncations), infos


class TeamVecMonitor(VecEnvWrapper):
    """Monitor of a vec env whose entries are the agents of whole networks.

    Adds Monitor's ``info["episode"]`` (``r``: the team reward, summed over the network's agents;
    ``l``: decisions; ``t``: seconds) to the first agent's info when a network's episode ends, so
    that SB3's logs and the learning curve get one row per network episode, comparable with MADDPG's.

    :param venv: the vec env, ``n_agents`` consecutive entries per network copy
    :param n_agents: agents per network
    """

    def __init__(self, venv: VecEnv, n_agents: int) -> None:
        super().__init__(venv)
        if venv.num_envs % n_agents:
            raise ValueError(f"{venv.num_envs} vec env entries are not whole networks of {n_agents} agents")
        self.n_agents = n_agents
        self.n_copies = venv.num_envs // n_agents
        self._start = time.time()
        self._returns = np.zeros(self.n_copies)
        self._lengths = np.zeros(self.n_copies, dtype=int)

    def reset(self) -> np.ndarray:
        self._returns[:] = 0.0
        self._lengths[:] = 0
        return self.venv.reset()

    def step_wait(self) -> VecEnvStepReturn:
        observations, rewards, dones, infos = self.venv.step_wait()
        self._returns += rewards.reshape(self.n_copies, self.n_agents).sum(axis=1)
        self._lengths += 1
        # A network's agents all end their episode at the same decision.
        for copy in np.flatnonzero(dones.reshape(self.n_copies, self.n_agents).all(axis=1)):
            infos[copy * self.n_agents]["episode"] = {
                "r": float(self._returns[copy]),
                "l": int(self._lengths[copy]),
                "t": round(time.time() - self._start, 6),
            }
            self._returns[copy] = 0.0
            self._lengths[copy] = 0
        return observations, rewards, dones, infos


def make_shared_vec_env(
    network: str | Network | None, env_kwargs: dict[str, Any], n_envs: int, seed: int, phase_scores: bool = False
) -> VecEnv:
    """The SB3 VecEnv of ``n_envs`` copies of a network, one entry per intersection.

    :param network: a catalogue scenario or a :class:`~sb3_maddpg.envs.network.Network`; None:
        ``env_kwargs`` name the network's files
    :param env_kwargs: arguments of :func:`sb3_maddpg.envs.make_parallel_env` (the same as the joint env's)
    :param n_envs: copies of the network, each in its own process when n_envs > 1
    :param seed: base seed (copy i gets seed + i)
    :param phase_scores: continuous phase scores (DDPG) instead of a Discrete phase (DQN)
    """
    env = shared_parallel_env(make_parallel_env(network, **env_kwargs), phase_scores)
    n_agents = len(env.possible_agents)
    vec = ss.pettingzoo_env_to_vec_env_v1(env)
    # concat_vec_envs copies the (not yet started) env; n_envs > 1 runs each copy in a process of its own.
    vec = ss.concat_vec_envs_v1(vec, n_envs, num_cpus=n_envs if n_envs > 1 else 0, base_class="gymnasium")
    venv = TeamVecMonitor(SeededSB3VecEnv(vec), n_agents)
    venv.seed(seed)
    return venv
