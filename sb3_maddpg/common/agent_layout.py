"""How a joint (centralized) environment splits into agents.

The layout is the contract between the traffic environments and the multi-agent algorithms:
MADDPG and the baselines read it to know which slice of the joint observation belongs to which
agent and how many discrete actions (phases) each agent has. It knows nothing about traffic.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np


@dataclass(frozen=True)
class AgentLayout:
    """Agent ids, observation slices and action counts of a joint environment.

    :param agent_ids: the agents, in the order their observations are concatenated
    :param obs_slices: for each agent, the slice of the joint observation vector it observes
    :param n_actions: for each agent, the number of its discrete actions
    :param neighbours: for each agent, the indices of the agents it interacts with (e.g. the lights
        it feeds or is fed by), or None if the env does not say; not part of equality, so that models
        saved before this field existed still match their env
    :param neighbour_slots: for each agent, the input slot of each of its neighbours (in the order of
        ``neighbours``; e.g. the compass direction it lies in), so that a critic shared by all agents
        reads the same kind of neighbour in the same place; None: the neighbours' order. Not part of
        equality either
    """

    agent_ids: tuple[str, ...]
    obs_slices: tuple[slice, ...]
    n_actions: tuple[int, ...]
    neighbours: tuple[tuple[int, ...], ...] | None = field(default=None, compare=False)
    neighbour_slots: tuple[tuple[int, ...], ...] | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        if not (len(self.agent_ids) == len(self.obs_slices) == len(self.n_actions)):
            raise ValueError("AgentLayout: agent_ids, obs_slices and n_actions must have the same length")
        if len(self.agent_ids) == 0:
            raise ValueError("AgentLayout: at least one agent is needed")
        if any(n < 1 for n in self.n_actions):
            raise ValueError(f"AgentLayout: every agent needs at least one action, got {self.n_actions}")
        n = len(self.agent_ids)
        if self.neighbours is not None and (
            len(self.neighbours) != n
            or any(not 0 <= j < n or j == i for i, near in enumerate(self.neighbours) for j in near)
            or any(len(set(near)) != len(near) for near in self.neighbours)
        ):
            raise ValueError(
                f"AgentLayout: neighbours must list, per agent, other agents' indices (each once), got {self.neighbours}"
            )
        slots = self.neighbour_slots
        if slots is not None and (
            self.neighbours is None
            or [len(s) for s in slots] != [len(near) for near in self.neighbours]
            or any(k < 0 for s in slots for k in s)
            or any(len(set(s)) != len(s) for s in slots)
        ):
            raise ValueError(
                "AgentLayout: neighbour_slots must give each neighbour of each agent its own slot (a distinct "
                f"index >= 0, in the order of neighbours), got {slots} for the neighbours {self.neighbours}"
            )

    def slots_of(self, agent: int) -> tuple[int, ...]:
        """The input slot of each of ``agent``'s neighbours: ``neighbour_slots``, or 0, 1, ... in their order.

        :param agent: the agent's index
        """
        if self.neighbour_slots is not None:
            return self.neighbour_slots[agent]
        return tuple(range(len(self.neighbours[agent]))) if self.neighbours is not None else ()

    @classmethod
    def from_sizes(
        cls,
        agent_ids: list[str] | tuple[str, ...],
        obs_sizes: list[int],
        n_actions: list[int],
        neighbours: tuple[tuple[int, ...], ...] | None = None,
        neighbour_slots: tuple[tuple[int, ...], ...] | None = None,
    ) -> AgentLayout:
        """Build a layout whose agents' observations are concatenated back to back.

        :param agent_ids: the agents, in order
        :param obs_sizes: the observation size of each agent
        :param n_actions: the number of discrete actions of each agent
        :param neighbours: per agent, the indices of its neighbours (None: unknown)
        :param neighbour_slots: per agent, the input slot of each neighbour (None: their order)
        """
        bounds = np.concatenate([[0], np.cumsum(obs_sizes)]).astype(int)
        slices = tuple(slice(int(a), int(b)) for a, b in itertools.pairwise(bounds))
        return cls(tuple(agent_ids), slices, tuple(int(n) for n in n_actions), neighbours, neighbour_slots)

    @property
    def n_agents(self) -> int:
        """Number of agents."""
        return len(self.agent_ids)

    @property
    def obs_sizes(self) -> tuple[int, ...]:
        """Observation size of each agent."""
        return tuple(s.stop - s.start for s in self.obs_slices)

    @property
    def obs_dim(self) -> int:
        """Size of the joint observation vector."""
        return max(s.stop for s in self.obs_slices)

    def check_spaces(self, observation_space: gym.Space, action_space: gym.Space) -> None:
        """Raise a clear error if the joint spaces do not match this layout.

        :param observation_space: the joint env's observation space (a flat Box)
        :param action_space: the joint env's action space (MultiDiscrete, one entry per agent)
        """
        if not isinstance(observation_space, gym.spaces.Box) or len(observation_space.shape) != 1:
            raise ValueError(f"the joint observation space must be a flat Box, got {observation_space}")
        if observation_space.shape[0] != self.obs_dim:
            raise ValueError(
                f"the agent layout covers {self.obs_dim} observation values but the observation space has "
                f"{observation_space.shape[0]}"
            )
        if not isinstance(action_space, gym.spaces.MultiDiscrete) or action_space.nvec.ndim != 1:
            raise ValueError(f"the joint action space must be a 1-D MultiDiscrete, got {action_space}")
        if tuple(int(n) for n in action_space.nvec) != self.n_actions:
            raise ValueError(
                f"the agent layout has action counts {self.n_actions} but the action space has {tuple(action_space.nvec)}"
            )


def get_agent_layout(env: gym.Env | object) -> AgentLayout:
    """Return the agent layout of a gymnasium env or an SB3 VecEnv.

    :param env: a joint env exposing ``agent_layout`` (possibly wrapped), or a VecEnv of such envs
    """
    layout = None
    if hasattr(env, "get_attr") and hasattr(env, "num_envs"):  # SB3 VecEnv
        try:
            layout = env.get_attr("agent_layout")[0]
        except AttributeError:
            layout = None
    elif hasattr(env, "get_wrapper_attr"):
        try:
            layout = env.get_wrapper_attr("agent_layout")
        except AttributeError:
            layout = None
    else:
        layout = getattr(env, "agent_layout", None)
    if not isinstance(layout, AgentLayout):
        raise ValueError(
            f"{type(env).__name__} has no agent layout: a multi-agent algorithm needs an env with an "
            "`agent_layout` attribute (sb3_maddpg.common.agent_layout.AgentLayout), such as sb3_maddpg.make_env(...)"
        )
    return layout
