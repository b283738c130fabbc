"""Playing a parameter-shared per-intersection model (IDQN, DDPG) on the joint env."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3 import DQN
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from sb3_maddpg.common.agent_layout import AgentLayout, get_agent_layout


class SharedAgentPredictor:
    """One model shared by all intersections, playing the joint env as the runner does MADDPG.

    Each agent's slice of the joint observation is zero-padded to the model's observation size, as
    SuperSuit padded it in training; all agents go through the model as one batch. Each agent then
    takes the argmax over its own phases of the model's scores (DQN's Q-values, DDPG's phase
    scores): padded phases are masked, so an agent never picks a phase its light does not have. It
    always plays the greedy policy, the one evaluated (``deterministic`` is accepted for SB3's signature).

    :param model: a DQN (Discrete actions) or DDPG (phase scores) trained on the padded per-agent spaces
    :param layout: the joint env's agent layout
    """

    def __init__(self, model: OffPolicyAlgorithm, layout: AgentLayout) -> None:
        self.model = model
        self.layout = layout
        space = model.action_space
        n_scores = int(space.n) if isinstance(space, spaces.Discrete) else int(np.prod(space.shape))
        self.obs_size = int(np.prod(model.observation_space.shape))
        # Training padded every agent to the largest observation and the most phases of its network.
        if (self.obs_size, n_scores) != (max(layout.obs_sizes), max(layout.n_actions)):
            raise ValueError(
                f"the model sees {self.obs_size} observation values and scores {n_scores} phases per agent, but this "
                f"network's agents have up to {max(layout.obs_sizes)} values and {max(layout.n_actions)} phases: "
                "it was trained on another network"
            )
        self.valid = np.arange(n_scores) < np.array(layout.n_actions)[:, None]  # (agents, scores)

    def agent_observations(self, observation: np.ndarray) -> np.ndarray:
        """Each agent's observation, zero-padded: shape (..., agents, model's observation size).

        :param observation: a joint observation, or a batch of them
        """
        observation = np.asarray(observation, dtype=np.float32)
        padded = np.zeros((*observation.shape[:-1], self.layout.n_agents, self.obs_size), dtype=np.float32)
        for i, sl in enumerate(self.layout.obs_slices):
            padded[..., i, : sl.stop - sl.start] = observation[..., sl]
        return padded

    def scores(self, agent_obs: np.ndarray) -> np.ndarray:
        """The model's score of every (padded) phase for a batch of agent observations.

        :param agent_obs: shape (n, model's observation size)
        """
        if isinstance(self.model, DQN):
            with th.no_grad():
                return self.model.q_net(self.model.policy.obs_to_tensor(agent_obs)[0]).cpu().numpy()
        return self.model.predict(agent_obs, deterministic=True)[0]

    def predict(
        self, observation: np.ndarray, state: Any = None, episode_start: Any = None, deterministic: bool = True
    ) -> tuple[np.ndarray, Any]:
        """One phase per agent for a joint observation (or a batch of them).

        :param observation: the joint observation
        :param state: unused (no recurrent state)
        :param episode_start: unused
        :param deterministic: unused: always the greedy policy
        """
        agent_obs = self.agent_observations(observation)
        scores = self.scores(agent_obs.reshape(-1, self.obs_size)).reshape(*agent_obs.shape[:-1], -1)
        return np.where(self.valid, scores, -np.inf).argmax(axis=-1), state


def load_shared_model(algo_class: type[OffPolicyAlgorithm], path: str | Path, env: gym.Env) -> SharedAgentPredictor:
    """Load a parameter-shared model for a joint env.

    :param algo_class: the model's class (DQN, PhaseDDPG)
    :param path: the model's .zip
    :param env: the joint env it will control
    """
    return SharedAgentPredictor(algo_class.load(path, device="cpu"), get_agent_layout(env))
