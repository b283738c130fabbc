"""Rewards against hand computations from SUMO's lane measurements (read through libsumo)."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest
from conftest import COLOGNE8_SHORT

from sb3_maddpg.envs import ScenarioError, make_env
from sb3_maddpg.envs.rewards import check_paper_weights, lane_priorities

pytestmark = pytest.mark.usefixtures("no_sumo_left")

STEPS = 150  # one-second decisions: the tests ask for the paper preset


def _policy(t: int) -> np.ndarray:
    # Hold each phase for 40 s (one light out of step) so queues and waiting times build up.
    return np.array([(t // 40) % 2, (t // 40) % 2, (t // 40 + 1) % 2, (t // 25) % 2])


def _lanes(lanes, getter) -> np.ndarray:
    return np.array([getter(lane) for lane in lanes], dtype=float)


def _rewards_and_hand(env, hand) -> tuple[np.ndarray, np.ndarray]:
    """The env's per-agent rewards of every step, and ``hand(signal, t)`` for each agent after each step."""
    env.reset(seed=0)
    got, expected = [], []
    for t in range(STEPS):
        _, reward, _, _, info = env.step(_policy(t))
        assert reward == pytest.approx(info["agent_rewards"].sum())
        got.append(info["agent_rewards"])
        expected.append([hand(s, t) for s in env.parallel_env.signals])
    return np.array(got), np.array(expected)


def _paper_by_hand(weights: dict, priority: dict[str, set[str]], scale: float = 1.0):
    def hand(s, t) -> float:
        w = np.array([weights["a2"] if lane in priority.get(s.tls_id, ()) else weights["b2"] for lane in s.in_lanes])
        q = _lanes(s.in_lanes, libsumo.lane.getLastStepHaltingNumber)
        wait = _lanes(s.in_lanes, libsumo.lane.getWaitingTime)
        return scale * (-weights["a1"] * (w @ q) - weights["b1"] * (w @ wait))

    return hand


def test_paper_reward_with_priority_lanes(open_env) -> None:
    weights = {"a1": 1.0, "b1": 0.01, "a2": 0.8, "b2": 0.2}
    # For A0: one priority approach named by its lane id, one by its edge id.
    env = open_env(
        "tiny", preset="paper", reward="paper", reward_weights=weights, priority_lanes={"A0": ["A1A0_0", "bottom0A0"]}
    )
    with_priority = _paper_by_hand(weights, {"A0": {"A1A0_0", "bottom0A0_0"}})
    without = _paper_by_hand(weights, {})
    ignoring_priority = []

    def hand(s, t) -> float:
        ignoring_priority.append(without(s, t))
        return with_priority(s, t)

    got, expected = _rewards_and_hand(env, hand)
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-12)
    ignoring_priority = np.reshape(ignoring_priority, got.shape)
    # The priority approaches carried queues: A0's reward differs from the one without them, the others' not.
    assert not np.allclose(got[:, 0], ignoring_priority[:, 0])
    np.testing.assert_allclose(got[:, 1:], ignoring_priority[:, 1:], rtol=1e-9, atol=1e-12)


def test_paper_reward_priority_changes_only_that_light(open_env) -> None:
    plain = open_env("tiny", preset="paper", reward_weights={"a2": 0.8, "b2": 0.2})
    got_plain, _ = _rewards_and_hand(plain, lambda s, t: 0.0)
    plain.close()
    prio = open_env(
        "tiny", preset="paper", reward_weights={"a2": 0.8, "b2": 0.2}, priority_lanes={"B1": "A1B1"}
    )  # one edge, as a str
    got_prio, _ = _rewards_and_hand(prio, lambda s, t: 0.0)
    np.testing.assert_allclose(got_prio[:, :3], got_plain[:, :3])
    assert not np.allclose(got_prio[:, 3], got_plain[:, 3])


def test_paper_reward_defaults_and_scale(open_env) -> None:
    defaults = {"a1": 1.0, "b1": 0.01, "a2": 0.5, "b2": 0.5}
    env = open_env("tiny", preset="paper", reward_scale=0.1)
    got, expected = _rewards_and_hand(env, _paper_by_hand(defaults, {}, scale=0.1))
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-12)
    assert got.min() < 0


def test_queue_reward(open_env) -> None:
    env = open_env("tiny", preset="paper", reward="queue", reward_scale=2.0)
    got, expected = _rewards_and_hand(env, lambda s, t: -2.0 * _lanes(s.in_lanes, libsumo.lane.getLastStepHaltingNumber).sum())
    np.testing.assert_allclose(got, expected)
    assert got.min() <= -4


def test_pressure_reward(open_env) -> None:
    env = open_env("tiny", preset="paper", reward="pressure")

    def hand(s, t) -> float:
        vehicles = libsumo.lane.getLastStepVehicleNumber
        return _lanes(s.out_lanes, vehicles).sum() - _lanes(s.in_lanes, vehicles).sum()

    got, expected = _rewards_and_hand(env, hand)
    np.testing.assert_allclose(got, expected)
    assert got.min() < 0 < got.max()


def test_diff_waiting_time_reward(open_env) -> None:
    env = open_env("tiny", preset="paper", reward="diff-waiting-time", reward_scale=3.0)
    last: dict[str, float] = {}

    def hand(s, t) -> float:
        wait = _lanes(s.in_lanes, libsumo.lane.getWaitingTime).sum()
        before = last.get(s.tls_id, 0.0)  # no vehicle waits at t=0
        last[s.tls_id] = wait
        return 3.0 * (before - wait) / 100.0

    got, expected = _rewards_and_hand(env, hand)
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-12)
    assert got.min() < 0 < got.max()
    # Over the episode the differences telescope to minus the final waiting time.
    final = np.array([last[s.tls_id] for s in env.parallel_env.signals])
    np.testing.assert_allclose(got.sum(axis=0), -3.0 * final / 100.0, atol=1e-9)


def test_priority_edge_means_all_its_lanes_on_cologne8(open_env) -> None:
    signals = open_env("cologne8", **COLOGNE8_SHORT).parallel_env.signals
    s = next(s for s in signals if s.tls_id == "247379907")
    lanes = list(s.in_lanes)
    by_edge = lane_priorities(signals, {"247379907": ["186623965#15"]})
    by_lane = lane_priorities(signals, {"247379907": ["186623965#15_1"]})
    i = signals.index(s)
    assert [lanes[k] for k in np.flatnonzero(by_edge[i])] == ["186623965#15_0", "186623965#15_1"]
    assert [lanes[k] for k in np.flatnonzero(by_lane[i])] == ["186623965#15_1"]
    assert all(not m.any() for j, m in enumerate(by_edge) if j != i)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"reward_weights": {"a2": 0.3, "b2": 0.7}}, "a2=0.3 < b2=0.7"),
        ({"reward_weights": {"a2": 0.6, "b2": 0.6}}, r"a2 \+ b2 = 1.2: the paper requires a2 \+ b2 = 1"),
        ({"reward_weights": {"a2": 0.7}}, r"a2 \+ b2 = 1.2"),  # b2 keeps its default 0.5
        ({"reward_weights": {"a1": -1.0}}, "reward weight a1=-1.0 is invalid"),
        ({"reward_weights": {"b1": -0.01}}, "reward weight b1=-0.01 is invalid"),
        ({"reward_weights": {"a1": math.nan}}, "reward weight a1=nan is invalid"),
        ({"reward_weights": {"b1": "0.1"}}, "reward weight b1='0.1' is invalid"),
        ({"reward_weights": {"a3": 1.0, "c": 2}}, r"unknown reward weight\(s\) 'a3', 'c'"),
        ({"reward_scale": 0}, "reward_scale=0 is invalid"),
        ({"reward_scale": -1.0}, "reward_scale=-1.0 is invalid"),
        ({"reward_scale": math.inf}, "reward_scale=inf is invalid"),
        (
            {"priority_lanes": {"A0": ["nope_0"]}},
            "priority lane 'nope_0' is not an incoming lane or edge of traffic light 'A0'",
        ),
        ({"priority_lanes": {"A0": ["A0A1_0"]}}, "'A0A1_0' is not an incoming lane"),  # A0's outgoing lane
        ({"priority_lanes": {"Z9": ["A1A0_0"]}}, "priority_lanes names traffic light 'Z9'"),
    ],
)
def test_bad_reward_settings(kwargs: dict, match: str) -> None:
    with pytest.raises(ScenarioError, match=match):
        make_env("tiny", **kwargs)


def test_valid_paper_weights_pass() -> None:
    check_paper_weights(a1=1.0, b1=0.0, a2=1.0, b2=0.0)
    check_paper_weights(a1=0.0, b1=2.0, a2=0.5, b2=0.5)
    check_paper_weights(a1=1, b1=0, a2=0.7, b2=0.3)


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_co2_reward_adds_up_every_second_of_the_decision(open_env, backend: str) -> None:
    def rewards(delta_time: int, steps: int) -> np.ndarray:
        # Under the network's own programs the traffic does not depend on the decision interval.
        env = open_env("tiny", reward="co2", delta_time=delta_time, signal_control="program", backend=backend)
        env.reset(seed=0)
        actions = np.zeros(env.action_space.shape, dtype=int)
        played = np.array([env.step(actions)[4]["agent_rewards"] for _ in range(steps)])
        env.close()  # libsumo: one simulation at a time
        return played

    per_decision, per_second = rewards(5, 20), rewards(1, 100)
    np.testing.assert_allclose(per_decision, per_second.reshape(20, 5, -1).sum(axis=1), rtol=1e-9)
    assert per_decision.sum() < 0  # the vehicles on the incoming lanes emit: grams of CO2, negated
