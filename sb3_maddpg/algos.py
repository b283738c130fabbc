"""The algorithm registry: what ``sb3-maddpg train``, ``evaluate`` and ``compare`` know of each learner.

Each :class:`AlgoSpec` says how to train an algorithm on the traffic envs and how to play a trained
model of it on the joint env; :data:`ALGOS` names them. The algorithm classes (torch, SB3) are
imported only when a spec asks for them, so that reading the registry stays fast.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from sb3_maddpg.common.checks import ConfigError
from sb3_maddpg.common.utils import data_dir

if TYPE_CHECKING:
    import gymnasium as gym
    from stable_baselines3.common.base_class import BaseAlgorithm
    from stable_baselines3.common.vec_env import VecEnv

    from sb3_maddpg.envs.network import Network


def _same_env(env: gym.Env) -> gym.Env:
    return env


@dataclass(frozen=True)
class AlgoSpec:
    """How to train one algorithm on the traffic envs, and how to play a trained model on the joint env.

    :param load_class: returns the SB3 algorithm class (imported lazily)
    :param wrap_env: turns the joint env into what the algorithm trains on (identity by default)
    :param own_vec_env: builds the algorithm's own training VecEnv, ``(network, settings, n_envs, seed) -> VecEnv``;
        None: it trains on ``n_envs`` joint envs, each wrapped by ``wrap_env``
        (:func:`sb3_maddpg.training_env.make_training_venv`)
    :param load_predictor: ``(model_path, joint_env) -> predictor`` whose ``predict`` gives one phase per
        agent for a joint observation; None: ``load_class().load`` on ``wrap_env(joint_env)``
    :param any_thread_count: its update gives the same bits on any torch thread count (a test says so), so
        that a training may change its count as it goes (one thread less while a validation plays beside it)
    """

    load_class: Callable[[], type[BaseAlgorithm]]
    wrap_env: Callable[[gym.Env], gym.Env] = _same_env
    own_vec_env: Callable[[Network, dict[str, Any], int, int], VecEnv] | None = None
    load_predictor: Callable[[Path, gym.Env], Any] | None = None
    any_thread_count: bool = False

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


def _shared_vec_env(phase_scores: bool) -> Callable[[Network, dict[str, Any], int, int], VecEnv]:
    def make(network: Network, settings: dict[str, Any], n_envs: int, seed: int) -> VecEnv:
        from sb3_maddpg.baselines import make_shared_vec_env

        return make_shared_vec_env(network, settings, n_envs, seed, phase_scores=phase_scores)

    return make


def _load_shared(load_class: Callable[[], type[BaseAlgorithm]]) -> Callable[[Path, gym.Env], Any]:
    def load(path: Path, env: gym.Env) -> Any:
        from sb3_maddpg.baselines import load_shared_model

        return load_shared_model(load_class(), path, env)

    return load


ALGOS: dict[str, AlgoSpec] = {
    "maddpg": AlgoSpec(_maddpg, any_thread_count=True),  # tests/test_maddpg_update.py
    # The paper's centralized DQN: one Discrete action over every joint phase choice.
    "dqn": AlgoSpec(_dqn, wrap_env=_joint_discrete, load_predictor=_load_joint_dqn),
    # One DQN / DDPG shared by all intersections (SuperSuit), each agent acting on its own observation.
    "idqn": AlgoSpec(_dqn, own_vec_env=_shared_vec_env(phase_scores=False), load_predictor=_load_shared(_dqn)),
    "ddpg": AlgoSpec(_ddpg, own_vec_env=_shared_vec_env(phase_scores=True), load_predictor=_load_shared(_ddpg)),
}


def algo_spec(name: str) -> AlgoSpec:
    """The training recipe of an algorithm.

    :param name: the algorithm's name (``maddpg``, ...)
    """
    if name not in ALGOS:
        raise ConfigError(f"unknown algorithm {name!r}: use one of {', '.join(ALGOS)}")
    return ALGOS[name]


def default_config_file(algo: str) -> Path:
    """``configs/<algo>.yml`` of the package.

    :param algo: the algorithm's name
    """
    return data_dir("configs", "configs") / f"{algo}.yml"
