"""Properties drawn by hypothesis: rewards stay finite, observations stay in their spaces, bad actions fail.

Rewards are checked on the vectorised RewardFunction alone (no SUMO); observations on a few random
decisions of every catalogue scenario under both observation kinds; actions on the tiny scenario.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from sb3_maddpg.envs import ScenarioError, catalogue, make_env
from sb3_maddpg.envs.observations import OBSERVATIONS, LaneReadings, observed_out_lanes
from sb3_maddpg.envs.rewards import PAPER_DEFAULTS, REWARDS, RewardFunction

# No example database in the repository: a failure prints its falsifying example instead.
SETTINGS = settings(deadline=None, database=None)

# -- rewards (no SUMO) ---------------------------------------------------------------------------

# Weights up to 1e6 on readings up to 1e5 s of waiting keep every product far from float overflow.
weight = st.floats(0.0, 1e6, allow_nan=False)


@st.composite
def lane_layouts(draw: st.DrawFn) -> tuple[int, list[np.ndarray], list[np.ndarray], list[np.ndarray]]:
    """(lane count, per agent: incoming lane indices, outgoing lane indices, priority mask)."""
    n_lanes = draw(st.integers(1, 12))
    n_agents = draw(st.integers(1, 4))
    lanes = st.lists(st.integers(0, n_lanes - 1), min_size=1, max_size=6, unique=True).map(np.array)
    in_lanes = [draw(lanes) for _ in range(n_agents)]
    out_lanes = [draw(lanes) for _ in range(n_agents)]
    priority = [draw(hnp.arrays(bool, len(idx))) for idx in in_lanes]
    return n_lanes, in_lanes, out_lanes, priority


@st.composite
def readings(draw: st.DrawFn, n_lanes: int) -> LaneReadings:
    """Lane readings SUMO could give: halting vehicles are some of the vehicles, waiting times >= 0."""
    vehicles = draw(hnp.arrays(np.float64, n_lanes, elements=st.integers(0, 500)))
    halting = np.floor(vehicles * draw(hnp.arrays(np.float64, n_lanes, elements=st.floats(0, 1))))
    waiting = draw(hnp.arrays(np.float64, n_lanes, elements=st.floats(0, 1e5)))
    first_wait = np.minimum(waiting, draw(hnp.arrays(np.float64, n_lanes, elements=st.floats(0, 1e4))))
    co2 = draw(hnp.arrays(np.float64, n_lanes, elements=st.floats(0, 1e6)))  # mg/s of the lane's vehicles
    return LaneReadings(vehicles, halting, waiting, first_wait, co2)


@settings(SETTINGS, max_examples=150)
@given(data=st.data(), layout=lane_layouts(), a1=weight, b1=weight, b2=st.floats(0.0, 0.5), scale=st.floats(1e-6, 1e6))
def test_rewards_are_finite_and_match_the_formula(data, layout, a1: float, b1: float, b2: float, scale: float) -> None:
    n_lanes, in_lanes, out_lanes, priority = layout
    weights = {"a1": a1, "b1": b1, "a2": 1.0 - b2, "b2": b2}
    before, after = data.draw(readings(n_lanes)), data.draw(readings(n_lanes))
    for kind in REWARDS:
        reward_fn = RewardFunction(kind, in_lanes, out_lanes, priority, weights, scale)
        reward_fn.reset(before)
        r = reward_fn(after)
        assert r.shape == (len(in_lanes),) and np.all(np.isfinite(r))
        if kind == "paper":
            for i, (idx, p) in enumerate(zip(in_lanes, priority)):
                lane_w = np.where(p, weights["a2"], weights["b2"])
                queue, wait = (lane_w * after.halting[idx]).sum(), (lane_w * after.waiting[idx]).sum()
                assert r[i] == pytest.approx(-scale * (a1 * queue + b1 * wait), rel=1e-9, abs=1e-9)
            assert np.all(r <= 0)
        elif kind == "queue":
            assert np.all(r <= 0)
        elif kind == "diff-waiting-time":
            expected = [(before.waiting[idx].sum() - after.waiting[idx].sum()) / 100 * scale for idx in in_lanes]
            np.testing.assert_allclose(r, expected, rtol=1e-9, atol=1e-9)
        elif kind == "co2":
            expected = [-after.co2[idx].sum() / 1000 * scale for idx in in_lanes]  # g/s
            np.testing.assert_allclose(r, expected, rtol=1e-9, atol=1e-9)


def _reward(weights: dict, scale: float = 1.0) -> RewardFunction:
    lanes = [np.array([0, 1])]
    return RewardFunction("paper", lanes, lanes, [np.array([True, False])], weights, scale)


bad_number = st.one_of(
    st.floats(max_value=-1e-300, allow_nan=False),  # negative, -inf included
    st.sampled_from([math.nan, math.inf, "1", None, True, [1.0]]),
)


@settings(SETTINGS, max_examples=60)
@given(name=st.sampled_from(sorted(PAPER_DEFAULTS)), value=bad_number)
def test_invalid_reward_weight_is_a_clear_error(name: str, value: object) -> None:
    with pytest.raises(ScenarioError, match=rf"reward weight {name}=.* is invalid: .* finite and >= 0"):
        _reward({name: value})


@settings(SETTINGS, max_examples=40)
@given(name=st.text(min_size=1, max_size=8).filter(lambda s: s not in PAPER_DEFAULTS))
def test_unknown_reward_weight_is_a_clear_error(name: str) -> None:
    with pytest.raises(ScenarioError, match=r"unknown reward weight\(s\) .*: the paper reward takes a1, b1, a2, b2"):
        _reward({name: 1.0})


@settings(SETTINGS, max_examples=60)
@given(a2=st.floats(0, 1), b2=st.floats(0, 1))
def test_lane_weights_must_favour_priority_lanes_and_sum_to_one(a2: float, b2: float) -> None:
    valid = a2 >= b2 and math.isclose(a2 + b2, 1.0, abs_tol=1e-9)
    if valid:
        _reward({"a2": a2, "b2": b2})
    else:
        with pytest.raises(ScenarioError, match=r"a2=.* < b2=.*a2 >= b2|a2 \+ b2 = .*requires a2 \+ b2 = 1"):
            _reward({"a2": a2, "b2": b2})


@settings(SETTINGS, max_examples=40)
@given(scale=st.one_of(st.floats(max_value=0.0), st.sampled_from([math.nan, math.inf, "2", True])))
def test_invalid_reward_scale_is_a_clear_error(scale: object) -> None:
    with pytest.raises(ScenarioError, match=r"reward_scale=.* is invalid"):
        _reward({}, scale)


def test_numpy_weights_are_accepted() -> None:
    fn = _reward({"a1": np.float32(2.0), "b1": np.int64(0), "a2": np.float64(0.5), "b2": 0.5})
    zeros = np.zeros(2)
    assert fn(LaneReadings(np.ones(2), np.ones(2), zeros, zeros)).tolist() == [-2.0]


# -- observations of every catalogue scenario ------------------------------------------------------


def _check_lanes_structure(obs: np.ndarray, env) -> None:
    """Per agent: the phase one-hot has exactly one 1 and the may-switch flag is 0 or 1."""
    pe = env.parallel_env
    for s, sl, out in zip(pe.signals, env.agent_layout.obs_slices, observed_out_lanes(pe.observation_kind, pe.signals)):
        part = obs[sl]
        phase, flag = part[3 * len(s.in_lanes) + 2 * len(out) : -1], part[-1]
        assert phase.sum() == 1 and set(np.unique(phase)) <= {0.0, 1.0} and flag in (0.0, 1.0)


@pytest.mark.usefixtures("no_sumo_left")
@pytest.mark.parametrize("observation", OBSERVATIONS)
@pytest.mark.parametrize("scenario", sorted(catalogue()))
@settings(SETTINGS, max_examples=4, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data(), seed=st.integers(0, 2**31 - 2), delta_time=st.sampled_from([1, 5, 10]), steps=st.integers(1, 30))
def test_observations_stay_in_their_space(
    data, scenario: str, observation: str, seed: int, delta_time: int, steps: int
) -> None:
    begin = catalogue()[scenario].begin
    env = make_env(scenario, observation=observation, delta_time=delta_time, end=begin + 600)
    try:
        action = st.tuples(*[st.integers(0, n - 1) for n in env.action_space.nvec.tolist()]).map(np.array)
        obs, _ = env.reset(seed=seed)
        assert obs in env.observation_space
        for _ in range(steps):
            obs, *_ = env.step(data.draw(action))
            assert obs in env.observation_space
            for agent, sl in zip(env.agent_layout.agent_ids, env.agent_layout.obs_slices):
                assert obs[sl] in env.parallel_env.observation_space(agent)
            if observation != "paper":
                _check_lanes_structure(obs, env)
    finally:
        env.close()


# -- actions ---------------------------------------------------------------------------------------

N_PHASES = 2  # every light of the tiny scenario
valid_phase = st.integers(0, N_PHASES - 1)


@st.composite
def out_of_range_actions(draw: st.DrawFn) -> np.ndarray:
    """Four integer phases, at least one negative or >= the light's number of phases."""
    action = draw(hnp.arrays(np.int64, 4, elements=valid_phase))
    bad = draw(st.one_of(st.integers(-(2**62), -1), st.integers(N_PHASES, 2**62)))
    action[draw(st.integers(0, 3))] = bad
    return action


@st.composite
def non_integer_actions(draw: st.DrawFn) -> np.ndarray:
    """Four phases as floats, at least one not a whole number (a fraction, NaN or infinity)."""
    action = draw(hnp.arrays(np.float64, 4, elements=valid_phase.map(float)))
    fraction = st.floats(allow_nan=True, allow_infinity=True).filter(lambda x: not math.isfinite(x) or x != int(x))
    action[draw(st.integers(0, 3))] = draw(fraction)
    return action


wrong_length = st.integers(0, 9).filter(lambda n: n != 4).flatmap(lambda n: hnp.arrays(np.int64, n, elements=valid_phase))
other_types = st.one_of(hnp.arrays(bool, 4), st.just(np.array(["0", "1", "0", "1"])), st.just(np.array([0, None, 0, 0])))


@pytest.mark.usefixtures("no_sumo_left")
def test_invalid_actions_are_errors_never_clipped(tiny_env) -> None:
    tiny_env.reset(seed=0)

    @settings(SETTINGS, max_examples=120)
    @given(
        case=st.one_of(
            out_of_range_actions().map(lambda a: (a, "is out of range")),
            non_integer_actions().map(lambda a: (a, "whole green-phase indices")),
            wrong_length.map(lambda a: (a, "expected 4 actions")),
            other_types.map(lambda a: (a, "whole green-phase indices")),
        )
    )
    def bad_action_fails(case: tuple[np.ndarray, str]) -> None:
        action, message = case
        before = tiny_env.parallel_env.sim_time
        with pytest.raises(ValueError, match=message):
            tiny_env.step(action)
        assert tiny_env.parallel_env.sim_time == before  # refused before any simulation

    @settings(SETTINGS, max_examples=30)
    @given(action=hnp.arrays(st.sampled_from([np.int64, np.uint8, np.float32]), 4, elements=valid_phase))
    def valid_action_runs(action: np.ndarray) -> None:
        assume(tiny_env.parallel_env.agents)  # the episode (300 decisions) may not end here
        before = tiny_env.parallel_env.sim_time
        tiny_env.step(action)
        assert tiny_env.parallel_env.sim_time == before + 1

    bad_action_fails()
    valid_action_runs()
