"""A small cooperative game with a known optimum, for testing multi-agent algorithms without SUMO."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from sb3_maddpg.common.agent_layout import AgentLayout


class CueMatchingEnv(gym.Env):
    """N agents, each sees a private cue and must answer it; the team earns a bonus when all do.

    Every step, agent i gets a random cue ``c_i`` among its ``n_actions[i]`` actions, observed as a
    one-hot vector followed by ``n_distractors[i]`` uniform noise values (so agents can have different
    observation sizes). Agent i's reward is ``1[a_i == c_i] + bonus * 1[all agents match] / N``; the
    env's reward is the team sum. The optimum (every agent answering its cue) earns ``N + bonus`` per
    step, a uniformly random team ``sum_i 1/n_i + bonus / prod_i n_i``. The team bonus makes each
    agent's reward depend on everyone's action, which a centralized critic sees and a local one does not.

    It follows the joint-env contract of the traffic envs: flat Box observation, MultiDiscrete action,
    ``info["agent_rewards"]`` and an ``agent_layout``.

    :param n_agents: number of agents
    :param n_actions: actions per agent (an int for all, or one per agent)
    :param n_distractors: noise observations per agent (an int for all, or one per agent)
    :param episode_length: steps per episode (then truncated)
    :param bonus: team bonus when every agent matches its cue
    :param neighbours: per agent, the indices of its neighbours (for neighbourhood critics); None: not given
    :param neighbour_slots: per agent, the input slot of each neighbour (for a shared neighbourhood
        critic); None: their order
    """

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(
        self,
        n_agents: int = 3,
        n_actions: int | Sequence[int] = 3,
        n_distractors: int | Sequence[int] = 0,
        episode_length: int = 10,
        bonus: float = 1.0,
        neighbours: Sequence[Sequence[int]] | None = None,
        neighbour_slots: Sequence[Sequence[int]] | None = None,
    ) -> None:
        self.n_actions = self._per_agent(n_actions, n_agents, "n_actions")
        self.n_distractors = self._per_agent(n_distractors, n_agents, "n_distractors")
        self.episode_length = episode_length
        self.bonus = bonus
        obs_sizes = [a + d for a, d in zip(self.n_actions, self.n_distractors)]
        near = None if neighbours is None else tuple(tuple(int(j) for j in n) for n in neighbours)
        slots = None if neighbour_slots is None else tuple(tuple(int(k) for k in n) for n in neighbour_slots)
        ids = [f"agent_{i}" for i in range(n_agents)]
        self.agent_layout = AgentLayout.from_sizes(ids, obs_sizes, list(self.n_actions), near, slots)
        self.observation_space = gym.spaces.Box(0.0, 1.0, shape=(sum(obs_sizes),), dtype=np.float32)
        self.action_space = gym.spaces.MultiDiscrete(list(self.n_actions))
        self._cues = np.zeros(n_agents, dtype=np.int64)
        self._t = 0

    @staticmethod
    def _per_agent(value: int | Sequence[int], n_agents: int, name: str) -> tuple[int, ...]:
        values = (value,) * n_agents if isinstance(value, int | np.integer) else tuple(value)
        if len(values) != n_agents:
            raise ValueError(f"{name} needs one value per agent ({n_agents}), got {len(values)}")
        return tuple(int(v) for v in values)

    @property
    def optimal_return(self) -> float:
        """Episode return of the optimal team."""
        return (len(self.n_actions) + self.bonus) * self.episode_length

    def _observe(self) -> np.ndarray:
        self._cues = np.array([self.np_random.integers(n) for n in self.n_actions])
        parts = []
        for cue, n, d in zip(self._cues, self.n_actions, self.n_distractors):
            parts += [np.eye(n, dtype=np.float32)[cue], self.np_random.random(d, dtype=np.float32)]
        return np.concatenate(parts)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        self._t = 0
        return self._observe(), {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        match = (np.asarray(action).reshape(-1) == self._cues).astype(np.float32)
        agent_rewards = match + self.bonus * float(match.all()) / len(match)
        self._t += 1
        return (
            self._observe(),
            float(agent_rewards.sum()),
            False,
            self._t >= self.episode_length,
            {"agent_rewards": agent_rewards},
        )
