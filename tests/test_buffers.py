"""The multi-agent replay buffer: per-agent rewards, sub-policy tags, several envs."""

import pickle
from pathlib import Path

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
    buffer.add(obs, obs + 1, actions, np.full(n_envs, 2.0 * step), np.full(n_envs, truncated), infos)
    if with_tags:
        buffer.tag_sub_policies(tags)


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
    with pytest.raises(ValueError, match=r"expected 2 actions \(one per agent\), got 4: tag the sub-policies"):
        buffer.add(obs, obs, np.zeros((1, 4)), np.zeros(1), np.zeros(1), [{"agent_rewards": np.zeros(2)}])


def test_tags_go_to_the_last_added_row_also_when_the_buffer_wraps():
    buffer = MultiAgentReplayBuffer(3, OBS, ACT, device="cpu")
    for step in range(4):  # the fourth step overwrites row 0
        _add(buffer, step)
    assert buffer.full and buffer.pos == 1
    np.testing.assert_array_equal(buffer.sub_policies[:, 0], [[3, 0], [1, 2], [2, 3]])
    _add(buffer, 4, with_tags=False)  # untagged: sub-policy 0
    np.testing.assert_array_equal(buffer.sub_policies[1, 0], [0, 0])


def test_a_buffer_pickled_by_0_1_0_samples_and_fills_on():
    """tests/data/replay_buffer-0.1.0.pkl: pickled by sb3-maddpg 0.1.0 (commit ebe5879) as checkpoints save it,
    three steps of 2 envs in 4 rows, the tags then passed in the action columns (now tag_sub_policies)."""
    with open(Path(__file__).parent / "data" / "replay_buffer-0.1.0.pkl", "rb") as f:
        buffer = pickle.load(f)
    assert isinstance(buffer, MultiAgentReplayBuffer) and buffer.pos == 3 and buffer.actions.shape == (4, 2, 2)
    data = buffer.sample(32)
    step = data.observations[:, 0].long()
    assert (data.actions[:, 1] == step % 3).all() and (data.sub_policies[:, 1] == (step + 1) % 4).all()
    _add(buffer, 3, n_envs=2)
    np.testing.assert_array_equal(buffer.sub_policies[3], [[3, 0], [3, 0]])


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
