"""Multi-agent replay buffer: per-agent rewards and per-agent sub-policy tags on top of SB3's buffer."""

from __future__ import annotations

from typing import Any, ClassVar, NamedTuple

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.vec_env import VecNormalize


class MultiAgentReplayBufferSamples(NamedTuple):
    """A minibatch of joint transitions.

    :param observations: joint observations ``[batch, obs_dim]``
    :param actions: each agent's discrete action ``[batch, n_agents]`` (long)
    :param next_observations: joint next observations ``[batch, obs_dim]``
    :param dones: episode terminations (not time-limit truncations) ``[batch, 1]``
    :param rewards: each agent's reward ``[batch, n_agents]``
    :param sub_policies: the sub-policy each agent ran in the transition's episode ``[batch, n_agents]`` (long)
    """

    observations: th.Tensor
    actions: th.Tensor
    next_observations: th.Tensor
    dones: th.Tensor
    rewards: th.Tensor
    sub_policies: th.Tensor


class MultiAgentReplayBuffer(ReplayBuffer):
    """Replay buffer D of MADDPG (Algorithm 1) that also holds the ensemble buffers D_i^k of eq. (7).

    On top of SB3's ``ReplayBuffer`` it stores, per transition, every agent's reward (read from
    ``info["agent_rewards"]``) and the index of the sub-policy every agent was running. The buffer
    D_i^k of sub-policy k of agent i is the set of transitions tagged k for agent i: one storage holds
    all of them, so a joint transition is stored once however many agents and sub-policies there are.

    ``add`` takes SB3's arguments, the action being the joint action (one column per agent); it tags
    every agent sub-policy 0, and :meth:`tag_sub_policies` then tags the transitions just added with
    the sub-policies that ran (what :class:`~sb3_maddpg.maddpg.MADDPG` does after every step).

    :param buffer_size: max number of transitions
    :param observation_space: the joint (flat Box) observation space
    :param action_space: the joint MultiDiscrete action space, one entry per agent
    :param device: PyTorch device of the sampled tensors
    :param n_envs: number of parallel environments
    :param optimize_memory_usage: see SB3's ``ReplayBuffer``
    :param handle_timeout_termination: see SB3's ``ReplayBuffer``: time-limit truncations do not cut the bootstrap
    :param shared_reward: train every agent on the team reward (the env's reward) instead of ``info["agent_rewards"]``
    """

    agent_rewards: np.ndarray
    sub_policies: np.ndarray
    # Arrays with one row per stored step (SB3's and ours)
    PER_STEP: ClassVar[tuple[str, ...]] = (
        *("observations", "next_observations", "actions", "rewards", "dones", "timeouts"),
        *("agent_rewards", "sub_policies"),
    )

    def __getstate__(self) -> dict[str, Any]:
        """Pickle (``save_replay_buffer``, checkpoints) only the rows filled so far: a buffer a tenth full saves a tenth."""
        state = self.__dict__.copy()
        if not self.full:
            # One row more than pos: with optimize_memory_usage the last next observation lies there.
            rows = min(self.pos + 1, self.buffer_size)
            for name in self.PER_STEP:
                if isinstance(state.get(name), np.ndarray):
                    state[name] = state[name][:rows]
            state["_stored_rows"] = rows
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        """Unpickle, with the arrays of a partly filled buffer grown back to ``buffer_size`` rows."""
        rows = state.pop("_stored_rows", None)
        self.__dict__.update(state)
        if rows is not None:  # back to the full allocation, the unfilled rows zero as a new buffer's
            for name in self.PER_STEP:
                stored = getattr(self, name, None)
                if isinstance(stored, np.ndarray):
                    whole = np.zeros((self.buffer_size, *stored.shape[1:]), dtype=stored.dtype)
                    whole[:rows] = stored
                    setattr(self, name, whole)

    def __init__(
        self,
        buffer_size: int,
        observation_space: spaces.Space,
        action_space: spaces.Space,
        device: th.device | str = "auto",
        n_envs: int = 1,
        optimize_memory_usage: bool = False,
        handle_timeout_termination: bool = True,
        shared_reward: bool = False,
    ) -> None:
        if not isinstance(action_space, spaces.MultiDiscrete) or action_space.nvec.ndim != 1:
            raise ValueError(f"MultiAgentReplayBuffer needs a 1-D MultiDiscrete action space, got {action_space}")
        super().__init__(
            buffer_size, observation_space, action_space, device, n_envs, optimize_memory_usage, handle_timeout_termination
        )
        self.n_agents = len(action_space.nvec)
        self.shared_reward = shared_reward
        self.agent_rewards = np.zeros((self.buffer_size, self.n_envs, self.n_agents), dtype=np.float32)
        self.sub_policies = np.zeros((self.buffer_size, self.n_envs, self.n_agents), dtype=np.int16)

    def add(
        self,
        obs: np.ndarray,
        next_obs: np.ndarray,
        action: np.ndarray,
        reward: np.ndarray,
        done: np.ndarray,
        infos: list[dict[str, Any]],
    ) -> None:
        """Store one joint transition per env.

        :param obs: joint observations ``[n_envs, obs_dim]``
        :param next_obs: joint next observations ``[n_envs, obs_dim]``
        :param action: joint actions ``[n_envs, n_agents]``
        :param reward: team rewards ``[n_envs]``
        :param done: episode ends ``[n_envs]``
        :param infos: the env infos; ``info["agent_rewards"]`` holds the per-agent rewards
        """
        action = np.asarray(action).reshape(self.n_envs, -1)
        if action.shape[1] != self.n_agents:
            raise ValueError(
                f"expected {self.n_agents} actions (one per agent), got {action.shape[1]}: "
                "tag the sub-policies with tag_sub_policies() after add()"
            )
        self.sub_policies[self.pos] = 0
        self.agent_rewards[self.pos] = self._agent_rewards(np.asarray(reward), infos)
        super().add(obs, next_obs, action, reward, done, infos)

    def tag_sub_policies(self, sub_policies: np.ndarray) -> None:
        """Tag the transitions of the last :meth:`add` with the sub-policy every agent ran in their episode.

        :param sub_policies: ``[n_envs, n_agents]`` sub-policy indices
        """
        self.sub_policies[(self.pos - 1) % self.buffer_size] = sub_policies

    def _agent_rewards(self, reward: np.ndarray, infos: list[dict[str, Any]]) -> np.ndarray:
        if self.shared_reward:
            return np.repeat(reward.reshape(self.n_envs, 1), self.n_agents, axis=1)
        if any("agent_rewards" not in info for info in infos):
            raise ValueError(
                'the env\'s info has no "agent_rewards" (the per-agent rewards): return them from step(), '
                "or pass shared_reward=True to train every agent on the team reward"
            )
        rewards = np.stack([np.asarray(info["agent_rewards"], dtype=np.float32).reshape(-1) for info in infos])
        if rewards.shape[1] != self.n_agents:
            raise ValueError(f'info["agent_rewards"] has {rewards.shape[1]} values but the env has {self.n_agents} agents')
        return rewards

    def sub_policy_counts(self, n_sub_policies: int) -> np.ndarray:
        """Size of every ensemble buffer D_i^k.

        :param n_sub_policies: K, the number of sub-policies per agent
        :return: ``[n_agents, n_sub_policies]`` transition counts
        """
        tags = self.sub_policies[: self.size()].reshape(-1, self.n_agents)
        return np.stack([np.bincount(tags[:, i], minlength=n_sub_policies) for i in range(self.n_agents)])

    def _get_samples(self, batch_inds: np.ndarray, env: VecNormalize | None = None) -> MultiAgentReplayBufferSamples:  # type: ignore[override]
        env_inds = np.random.randint(0, high=self.n_envs, size=(len(batch_inds),))
        if self.optimize_memory_usage:
            next_obs = self.observations[(batch_inds + 1) % self.buffer_size, env_inds, :]
        else:
            next_obs = self.next_observations[batch_inds, env_inds, :]
        dones = self.dones[batch_inds, env_inds] * (1 - self.timeouts[batch_inds, env_inds])
        return MultiAgentReplayBufferSamples(
            observations=self.to_torch(self._normalize_obs(self.observations[batch_inds, env_inds, :], env)).float(),
            actions=self.to_torch(self.actions[batch_inds, env_inds, :]).long(),
            next_observations=self.to_torch(self._normalize_obs(next_obs, env)).float(),
            dones=self.to_torch(dones.reshape(-1, 1)),
            rewards=self.to_torch(self._normalize_reward(self.agent_rewards[batch_inds, env_inds, :], env)),
            sub_policies=self.to_torch(self.sub_policies[batch_inds, env_inds, :]).long(),
        )
