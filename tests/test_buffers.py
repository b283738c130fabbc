"""The multi-agent replay buffer: per-agent rewards, sub-policy tags, several envs."""

import pickle

import numpy as np
import pytest
import torch as th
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


@pytest.mark.parametrize("optimize", [False, True])
@pytest.mark.parametrize("steps", [0, 40, 1200])
def test_pickle_keeps_the_filled_rows_and_restores_the_buffer(optimize, steps):
    """save_replay_buffer and checkpoints pickle the buffer: a partly filled one saves only its rows."""
    kwargs = dict(optimize_memory_usage=True, handle_timeout_termination=False) if optimize else {}
    buffer = MultiAgentReplayBuffer(1000, OBS, ACT, device="cpu", n_envs=2, **kwargs)
    for step in range(steps):
        _add(buffer, step, n_envs=2)
    copy = pickle.loads(pickle.dumps(buffer))
    for name in MultiAgentReplayBuffer.PER_STEP:
        if getattr(buffer, name, None) is not None:  # optimize_memory_usage keeps no next_observations
            assert np.array_equal(getattr(copy, name), getattr(buffer, name)), name
    assert (copy.pos, copy.full) == (buffer.pos, buffer.full)
    full_size = len(pickle.dumps({n: getattr(buffer, n, None) for n in MultiAgentReplayBuffer.PER_STEP}))
    assert (len(pickle.dumps(buffer)) < full_size / 5) == (steps < 1000)  # 40 rows: 4%; 1200 steps fill it
    if steps:
        np.random.seed(0)
        expected = buffer.sample(16)
        np.random.seed(0)
        for mine, theirs in zip(copy.sample(16), expected):
            assert th.equal(mine, theirs)
    _add(copy, steps, n_envs=2)  # and it goes on filling
    assert copy.pos == (steps + 1) % 1000
