"""Centralized DQN, as in the paper: one agent picks every intersection's phase through one Discrete action."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3 import DQN

from sb3_maddpg.common.agent_layout import get_agent_layout

# Above this, the Q-network's output layer (one unit per joint action) stops being a sensible model.
MAX_JOINT_ACTIONS = 65_536


class JointDiscreteAction(gym.ActionWrapper):
    """Maps one Discrete action onto the joint env's MultiDiscrete phases (one per agent).

    Index ``k`` is the mixed-radix number of the phases, first agent most significant (NumPy's C
    order): with phases per agent (2, 3), index 4 is phases (1, 1).

    :param env: a joint env (MultiDiscrete action, ``agent_layout``)
    :param max_actions: the largest joint action space accepted
    """

    def __init__(self, env: gym.Env, max_actions: int = MAX_JOINT_ACTIONS) -> None:
        super().__init__(env)
        self.nvec = tuple(get_agent_layout(env).n_actions)
        n_joint = math.prod(self.nvec)
        if n_joint > max_actions:
            raise ValueError(
                f"centralized DQN needs one Q-value per joint phase choice, and the {len(self.nvec)} traffic lights "
                f"here have {n_joint:,} (above {max_actions:,}): use --algo idqn (DQN shared across intersections)"
            )
        self.action_space = gym.spaces.Discrete(n_joint)

    def action(self, action: int | np.integer | np.ndarray) -> np.ndarray:
        """The phases of a joint action index.

        :param action: an index in ``[0, prod(n_i))``
        """
        return np.array(np.unravel_index(int(action), self.nvec), dtype=np.int64)

    def reverse_action(self, action: np.ndarray) -> int:
        """The joint action index of one phase per agent.

        :param action: the phases, agent order
        """
        return int(np.ravel_multi_index(tuple(np.asarray(action, dtype=np.int64)), self.nvec))


class JointDQNPredictor:
    """A centralized DQN playing the joint env: its Discrete choice decoded into one phase per agent.

    :param model: the trained DQN
    :param wrapper: the joint env wrapped by :class:`JointDiscreteAction` (the decoder)
    """

    def __init__(self, model: DQN, wrapper: JointDiscreteAction) -> None:
        self.model = model
        self.wrapper = wrapper

    def predict(
        self, observation: np.ndarray, state: Any = None, episode_start: Any = None, deterministic: bool = True
    ) -> tuple[np.ndarray, Any]:
        """One phase per agent for a joint observation (a batch of them gives a batch of phase vectors).

        :param observation: the joint observation
        :param state: unused (no recurrent state)
        :param episode_start: unused
        :param deterministic: greedy actions (else DQN's epsilon-greedy)
        """
        index, state = self.model.predict(observation, state, episode_start, deterministic)
        if np.ndim(index) == 0:
            return self.wrapper.action(index), state
        return np.stack([self.wrapper.action(i) for i in index]), state


def load_joint_dqn(path: str | Path, env: gym.Env) -> JointDQNPredictor:
    """Load a centralized DQN for a joint env (a model of another network is refused by SB3's space check).

    :param path: the model's .zip
    :param env: the joint env it will control
    """
    wrapper = JointDiscreteAction(env)
    return JointDQNPredictor(DQN.load(path, env=wrapper, device="cpu"), wrapper)
