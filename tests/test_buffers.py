"""The multi-agent replay buffer: per-agent rewards, sub-policy tags, several envs."""

import numpy as np
import pytest
from gymnasium import spaces

from sb3_maddpg.common.buffers import MultiAgentReplayBuffer

OBS = spaces.Box(0, 1, (5,))
ACT = spaces.MultiDiscrete([2, 3])


def _add(buffer: MultiAgentReplayBuffer, step: int, n_envs: int = 1, with_tags: bool = True, truncated: bool = False) -> None:
    obs = np.full((n_envs, 5), step, dtype=np.float32)
    actions = np.array([[step % 2, step % 3]] * n_envs)
    tags = np.array([[step % 4, (step + 1) % 4]] * n_envs)
    infos = [
        {"agent_rewards": np.array([step, -step], dtype=np.float32) + e, "TimeLimit.truncated": truncated}
        for e in range(n_envs)
    ]
    action = np.concatenate([actions, tags], axis=1) if with_tags else actions
    buffer.add(obs, obs + 1, action, np.full(n_envs, 2.0 * step), np.full(n_envs, truncated), infos)


@pytest.mark.parametrize("n_envs", [1, 3])
def test_stores_and_samples_agent_rewards_and_tags(n_envs):
    buffer = MultiAgentReplayBuffer(50, OBS, ACT, device="cpu", n_envs=n_envs)
    for step in range(10):
        _add(buffer, step, n_envs)
    data = buffer.sample(64)
    step = data.observations[:, 0].long()
    assert data.actions.shape == data.rewards.shape == data.sub_policies.shape == (64, 2)
    assert (data.actions[:, 0] == step % 2).all() and (data.actions[:, 1] == step % 3).all()
    assert (data.sub_policies[:, 0] == step % 4).all() and (data.sub_policies[:, 1] == (step + 1) % 4).all()
    env = data.rewards[:, 0] - step  # agent rewards of env e are (step + e, -step + e)
    assert ((data.rewards[:, 1] + step) == env).all() and (env < n_envs).all()
    assert (data.next_observations == data.observations + 1).all()
    counts = buffer.sub_policy_counts(4)
    assert counts.shape == (2, 4) and (counts.sum(axis=1) == 10 * n_envs).all()


def test_shared_reward_and_default_tags():
    buffer = MultiAgentReplayBuffer(10, OBS, ACT, device="cpu", shared_reward=True)
    _add(buffer, 3, with_tags=False)
    data = buffer.sample(4)
    assert (data.rewards == 6.0).all() and (data.sub_policies == 0).all()


def test_truncation_is_not_termination():
    buffer = MultiAgentReplayBuffer(10, OBS, ACT, device="cpu")
    _add(buffer, 1, truncated=True)
    assert (buffer.sample(4).dones == 0).all()


def test_bad_inputs():
    with pytest.raises(ValueError, match="MultiDiscrete"):
        MultiAgentReplayBuffer(10, OBS, spaces.Discrete(3))
    buffer = MultiAgentReplayBuffer(10, OBS, ACT, device="cpu")
    obs = np.zeros((1, 5), dtype=np.float32)
    with pytest.raises(ValueError, match="shared_reward=True"):
        buffer.add(obs, obs, np.zeros((1, 2)), np.zeros(1), np.zeros(1), [{}])
    with pytest.raises(ValueError, match="3 values but the env has 2 agents"):
        buffer.add(obs, obs, np.zeros((1, 2)), np.zeros(1), np.zeros(1), [{"agent_rewards": np.zeros(3)}])
    with pytest.raises(ValueError, match="expected 2 actions"):
        buffer.add(obs, obs, np.zeros((1, 3)), np.zeros(1), np.zeros(1), [{"agent_rewards": np.zeros(2)}])
