"""The traffic environments on real SUMO: API conformance, spaces, observations, bad input."""

from __future__ import annotations

import re
from pathlib import Path

import gymnasium as gym
import libsumo
import numpy as np
import pytest
from conftest import (
    COLOGNE8_BEGIN,
    COLOGNE8_SHORT,
    TINY_CFG,
    TINY_NET,
    TINY_ROUTES,
    netgenerate,
    rejected_mid_run_files,
    replace_once,
    run_episode,
    sumo_children,
    tiny_files,
)
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test, parallel_seed_test

from sb3_maddpg.envs import ScenarioError, SimulationError, catalogue, get_scenario, make_env, make_parallel_env
from sb3_maddpg.envs.joint_env import JointTrafficEnv
from sb3_maddpg.envs.observations import OBSERVATIONS, WAIT_SCALE_S, observed_out_lanes
from sb3_maddpg.envs.signals import VEHICLE_SPACE_M

pytestmark = pytest.mark.usefixtures("no_sumo_left")

# -- API conformance ------------------------------------------------------------------------------


@pytest.mark.parametrize("observation", OBSERVATIONS)
def test_joint_env_passes_gymnasium_check_env(observation: str) -> None:
    env = gym.make("sb3_maddpg/tiny-v0", observation=observation)
    try:
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()


@pytest.mark.parametrize("observation", OBSERVATIONS)
def test_parallel_env_passes_pettingzoo_api_test(open_parallel, observation: str) -> None:
    env = open_parallel("tiny", preset="paper", observation=observation)
    parallel_api_test(env, num_cycles=400)  # more cycles than the 300 decisions: the episode ends inside


def test_parallel_env_passes_pettingzoo_seed_test() -> None:
    # The seed test runs two envs at once: only the traci backend (one SUMO subprocess each) allows that.
    envs = []

    def env_fn():
        envs.append(make_parallel_env("tiny", preset="paper", backend="traci", end=30))
        return envs[-1]

    try:
        parallel_seed_test(env_fn, num_cycles=40)
    finally:
        for env in envs:
            env.close()


# -- spaces, layout, episode ----------------------------------------------------------------------


def test_tiny_spaces_layout_and_episode(tiny_env) -> None:
    pe = tiny_env.parallel_env
    layout = tiny_env.agent_layout
    assert pe.possible_agents == ["A0", "A1", "B0", "B1"]
    assert layout.agent_ids == tuple(pe.possible_agents)
    assert isinstance(tiny_env.action_space, gym.spaces.MultiDiscrete)
    assert tiny_env.action_space.nvec.tolist() == [s.n_phases for s in pe.signals] == [2, 2, 2, 2]
    assert list(layout.n_actions) == [pe.action_space(a).n for a in pe.possible_agents]
    stop = 0
    for agent, sl in zip(pe.possible_agents, layout.obs_slices):
        assert sl.start == stop and sl.stop - sl.start == pe.observation_space(agent).shape[0]
        stop = sl.stop
    assert stop == tiny_env.observation_space.shape[0]
    layout.check_spaces(tiny_env.observation_space, tiny_env.action_space)

    tiny_env.action_space.seed(3)
    obs, info = tiny_env.reset(seed=3)
    assert obs in tiny_env.observation_space and info["sim_time"] == 0.0
    steps, done = 0, False
    while not done:
        obs, reward, terminated, truncated, info = tiny_env.step(tiny_env.action_space.sample())
        steps += 1
        assert obs in tiny_env.observation_space
        assert info["agent_rewards"].shape == (4,)
        assert reward == pytest.approx(info["agent_rewards"].sum())
        assert info["sim_time"] == steps * pe.delta_time
        assert not terminated  # the episode ends by its time limit
        done = truncated
    assert steps == 300 and pe.sim_time == pe.end == 300
    with pytest.raises(SimulationError, match="episode is over"):
        tiny_env.step(np.zeros(4, dtype=int))


def test_joint_env_is_the_parallel_env_concatenated(open_env, open_parallel) -> None:
    """Same seed and actions: the joint obs is the agents' obs in layout order, the reward their sum."""
    rng = np.random.default_rng(0)
    actions = rng.integers(2, size=(80, 4))
    par = open_parallel("tiny", preset="paper")  # 1 s decisions: 80 of them
    par_obs, _ = par.reset(seed=5)
    par_history = [(par_obs, None)]
    for a in actions:
        par_obs, rewards, terms, truncs, infos = par.step(dict(zip(par.possible_agents, a.tolist())))
        assert set(rewards) == set(terms) == set(truncs) == set(infos) == set(par.possible_agents)
        for agent, o in par_obs.items():
            assert o in par.observation_space(agent)
        par_history.append((par_obs, rewards))
    par.close()

    joint = open_env("tiny", preset="paper")
    obs, _ = joint.reset(seed=5)
    layout = joint.agent_layout
    for step, (expected_obs, expected_rewards) in enumerate(par_history):
        if step:
            obs, reward, _, _, info = joint.step(actions[step - 1])
            per_agent = [expected_rewards[a] for a in layout.agent_ids]
            np.testing.assert_allclose(info["agent_rewards"], per_agent)
            assert reward == pytest.approx(sum(per_agent))
        for agent, sl in zip(layout.agent_ids, layout.obs_slices):
            np.testing.assert_array_equal(obs[sl], expected_obs[agent])


def test_same_seed_same_episode_other_seed_other_episode(tiny_env) -> None:
    def trajectory(seed: int) -> np.ndarray:
        return np.array([obs for obs, _, _ in run_episode(tiny_env, lambda o: np.ones(4, dtype=int), seed=seed)])

    first, again, other = trajectory(1), trajectory(1), trajectory(2)
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first, other)


def test_fixed_sumo_seed_repeats_every_episode(open_env) -> None:
    env = open_env("tiny", sumo_seed=11)
    episodes = [np.array([o for o, _, _ in run_episode(env, lambda o: np.zeros(4, dtype=int), seed=None)]) for _ in range(2)]
    assert env.parallel_env.episode_seed == 11
    np.testing.assert_array_equal(*episodes)


def test_sumocfg_gives_the_scenario(open_env) -> None:
    env = open_env(sumocfg=TINY_CFG)
    pe = env.parallel_env
    assert (pe.begin, pe.end, pe.name) == (0, 300, "tiny/scenario")  # the config's folder and name
    assert pe.possible_agents == ["A0", "A1", "B0", "B1"]
    env.reset(seed=0)
    _, _, _, truncated, _ = env.step(np.zeros(4, dtype=int))
    assert pe.sim_time == 1.0 and not truncated


def test_delta_time_below_yellow_time_is_allowed(open_env) -> None:
    env = open_env("tiny", delta_time=2, yellow_time=5, min_green=0)
    env.reset(seed=0)
    for _ in range(10):
        obs, *_ = env.step(np.ones(4, dtype=int))
        assert obs in env.observation_space
    assert env.parallel_env.phases.tolist() == [1, 1, 1, 1]  # the yellow (spanning three decisions) ended


# -- observations against SUMO ------------------------------------------------------------------


def _lane_state(lane: str) -> tuple[float, float, float, float]:
    """(front vehicle's waiting time, vehicles, halting, capacity) of a lane, read from libsumo."""
    ids = libsumo.lane.getLastStepVehicleIDs(lane)
    if len(ids) > 1:  # SUMO lists the front vehicle last
        positions = [libsumo.vehicle.getLanePosition(v) for v in ids]
        assert positions[-1] == max(positions)
    front_wait = libsumo.vehicle.getWaitingTime(ids[-1]) if ids else 0.0
    capacity = max(libsumo.lane.getLength(lane) / VEHICLE_SPACE_M, 1.0)
    return front_wait, libsumo.lane.getLastStepVehicleNumber(lane), libsumo.lane.getLastStepHaltingNumber(lane), capacity


def _alternating(steps: int) -> list[np.ndarray]:
    # Hold each phase for 40 s so queues build up on the red approaches.
    return [np.full(4, (t // 40) % 2) for t in range(steps)]


def test_paper_observation_matches_hand_computation(open_env) -> None:
    env = open_env("tiny", preset="paper", observation="paper")  # 1 s decisions
    pe = env.parallel_env
    env.reset(seed=0)
    checked_waits = 0
    for action in _alternating(150):
        obs, *_ = env.step(action)
        expected = []
        for s in pe.signals:
            lanes = [_lane_state(lane) for lane in s.in_lanes]
            waits = sum(w for w, _, _, _ in lanes)
            checked_waits += waits > 0
            expected += [waits / (300.0 * len(lanes)), sum(v for _, v, _, _ in lanes) / sum(c for *_, c in lanes)]
        np.testing.assert_allclose(obs, np.clip(expected, 0, 1), rtol=1e-6, atol=1e-7)
    assert checked_waits > 50  # the check covered queued lanes, not only empty ones


@pytest.mark.parametrize("observation", ["lanes", "lanes+out"])
def test_lanes_observation_matches_hand_computation(open_env, observation: str) -> None:
    env = open_env("tiny", preset="paper", observation=observation)  # 1 s decisions
    pe = env.parallel_env
    env.reset(seed=0)
    # Follow each light's green from the states SUMO shows: the phase one-hot is the last green
    # shown, and the agent may switch once no yellow runs and that green has lasted min_green.
    last_green = {s.tls_id: s.green_states[0] for s in pe.signals}
    green_since = dict.fromkeys(last_green, 0.0)
    flags, seen_out = [], 0.0
    for action in _alternating(120):
        obs, _, _, _, info = env.step(action)
        now = info["sim_time"]
        for s, sl in zip(pe.signals, env.agent_layout.obs_slices):
            state = libsumo.trafficlight.getRedYellowGreenState(s.tls_id)
            if state in s.green_states and state != last_green[s.tls_id]:
                last_green[s.tls_id], green_since[s.tls_id] = state, now
            can_switch = state in s.green_states and now - green_since[s.tls_id] >= pe.min_green
            flags.append(can_switch)
            lanes = np.array([_lane_state(lane) for lane in s.in_lanes])
            out = np.array([_lane_state(lane) for lane in s.out_lanes]) if observation == "lanes+out" else np.zeros((0, 4))
            expected = np.concatenate(
                [
                    lanes[:, 0] / WAIT_SCALE_S,
                    lanes[:, 1] / lanes[:, 3],
                    lanes[:, 2] / lanes[:, 3],
                    out[:, 1] / out[:, 3],
                    out[:, 2] / out[:, 3],
                    np.eye(s.n_phases)[s.green_states.index(last_green[s.tls_id])],
                    [float(can_switch)],
                ]
            )
            np.testing.assert_allclose(obs[sl], np.clip(expected, 0, 1), rtol=1e-6, atol=1e-7)
            seen_out += out[:, 1].sum()
    assert 0 < sum(flags) < len(flags)  # both flag values were checked
    assert observation == "lanes" or seen_out > 0  # outgoing lanes carried traffic


def _play(open_env, scenario: str, observation: str, steps: int, **kwargs) -> tuple[list[np.ndarray], JointTrafficEnv]:
    env = open_env(scenario, observation=observation, **kwargs)
    env.reset(seed=3)
    history = [env.step(np.arange(len(env.action_space.nvec)) % env.action_space.nvec)[0] for _ in range(steps)]
    env.close()
    return history, env


def test_short_roads_into_the_next_light_are_read_only_where_there_are_some(open_env) -> None:
    # ingolstadt21's two pairs of lights 12.1 and 15.3 m apart are its only roads under 4 vehicles between lights
    window = {"end": catalogue()["ingolstadt21"].begin + 200}
    short, env = _play(open_env, "ingolstadt21", "lanes+short-out", 12, **window)
    full, full_env = _play(open_env, "ingolstadt21", "lanes+out", 12, **window)
    signals = env.parallel_env.signals
    read = {s.tls_id: [s.out_lanes[k] for k in ks] for s, ks in zip(signals, observed_out_lanes("lanes+short-out", signals))}
    assert {tls: sorted({lane.rsplit("_", 1)[0] for lane in lanes}) for tls, lanes in read.items() if lanes} == {
        "243641585": ["-174800513"],
        "gneJ257": ["174800513"],
        "30503246": ["-136436466"],
        "30624898": ["136436466"],
    }
    for s, sl, full_sl in zip(signals, env.agent_layout.obs_slices, full_env.agent_layout.obs_slices):
        n_in, kept = 3 * len(s.in_lanes), [s.out_lanes.index(lane) for lane in read[s.tls_id]]
        n_out = len(s.out_lanes)
        columns = [*range(n_in), *(n_in + k for k in kept), *(n_in + n_out + k for k in kept)]
        columns += range(n_in + 2 * n_out, full_sl.stop - full_sl.start)  # the phase and the flag
        for a, b in zip(short, full):
            np.testing.assert_array_equal(a[sl], b[full_sl][columns])
    lanes, _ = _play(open_env, "cologne8", "lanes", 12, **COLOGNE8_SHORT)
    same, _ = _play(open_env, "cologne8", "lanes+short-out", 12, **COLOGNE8_SHORT)
    np.testing.assert_array_equal(np.array(lanes), np.array(same))  # no short road between its lights


# -- a heterogeneous real network ---------------------------------------------------------------


def test_cologne8_heterogeneous_agents(open_env) -> None:
    env = open_env("cologne8", **COLOGNE8_SHORT)
    pe = env.parallel_env
    assert len(pe.possible_agents) == 8
    n_phases = [s.n_phases for s in pe.signals]
    assert len(set(n_phases)) > 1 and min(n_phases) >= 2
    assert env.action_space.nvec.tolist() == n_phases
    sizes = env.agent_layout.obs_sizes
    assert len(set(sizes)) > 1
    assert list(sizes) == [3 * len(s.in_lanes) + s.n_phases + 1 for s in pe.signals]
    assert (pe.delta_time, pe.yellow_time) == (10, 3)  # the RESCO preset
    env.action_space.seed(0)
    history = run_episode(env, lambda o: env.action_space.sample(), seed=0)
    assert len(history) == 30 and pe.sim_time == COLOGNE8_BEGIN + 300
    for obs, reward, info in history:
        assert obs in env.observation_space
        assert reward == pytest.approx(info["agent_rewards"].sum())
    assert sum(h[1] for h in history) < 0  # real traffic queued somewhere


def test_cologne8_paper_observation_has_two_values_per_agent(open_env) -> None:
    env = open_env("cologne8", observation="paper", **COLOGNE8_SHORT)
    assert env.agent_layout.obs_sizes == (2,) * 8 and env.observation_space.shape == (16,)


# -- one libsumo simulation per process ---------------------------------------------------------


def test_second_libsumo_env_is_refused_and_the_first_keeps_running(open_env) -> None:
    first = open_env("tiny", preset="paper")  # 1 s decisions
    first.reset(seed=0)
    first.step(np.zeros(4, dtype=int))
    second = open_env("tiny", preset="paper", end=211)  # new settings, built while libsumo runs: probed by a SUMO subprocess
    assert second.parallel_env.possible_agents == first.parallel_env.possible_agents
    with pytest.raises(SimulationError, match=r"libsumo already runs tiny .*backend='traci'"):
        second.reset(seed=0)
    for _ in range(4):
        obs, *_ = first.step(np.ones(4, dtype=int))
        assert obs in first.observation_space
    assert first.parallel_env.sim_time == 5.0
    first.close()
    second.reset(seed=0)  # now it may run
    second.step(np.zeros(4, dtype=int))
    assert second.parallel_env.sim_time == 1.0


def test_two_traci_envs_run_side_by_side(open_env) -> None:
    a, b = open_env("tiny", preset="paper", backend="traci", end=20), open_env("tiny", preset="paper", backend="traci", end=20)
    a.reset(seed=4)
    b.reset(seed=4)
    assert len(sumo_children()) >= 2
    for _ in range(20):
        obs_a, ra, *_ = a.step(np.zeros(4, dtype=int))
        obs_b, rb, *_ = b.step(np.zeros(4, dtype=int))
        np.testing.assert_array_equal(obs_a, obs_b)
        assert ra == rb


def test_step_before_reset_is_a_clear_error(open_env) -> None:
    env = open_env("tiny")
    with pytest.raises(SimulationError, match=r"call reset\(\)"):
        env.step(np.zeros(4, dtype=int))


# -- bad input ------------------------------------------------------------------------------------


def _one_green_phase(net: str) -> str:
    # Light A0 keeps one green phase: the other green and its yellow become all red.
    block = net[net.index('<tlLogic id="A0"') :]
    block = block[: block.index("</tlLogic>")]
    edited = block.replace('state="rrrGGgrrrGGg"', 'state="rrrrrrrrrrrr"', 1).replace(
        'state="rrryyyrrryyy"', 'state="rrrrrrrrrrrr"', 1
    )
    return replace_once(net, block, edited)


BAD_FILES = {
    "missing net file": (lambda net, routes: (net.with_name("nope.net.xml"), routes), ScenarioError, "does not exist"),
    "missing route file": (lambda net, routes: (net, routes.with_name("nope.rou.xml")), ScenarioError, "does not exist"),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_missing_files(tmp_path: Path, case: str) -> None:
    edit, error, match = BAD_FILES[case]
    net, routes = edit(*tiny_files(tmp_path))
    with pytest.raises(error, match=match):
        make_env(net_file=net, route_file=routes)


@pytest.mark.parametrize(
    "edit, match",
    [
        (lambda t: t[: len(t) // 2], "is not valid XML"),  # truncated: libsumo would segfault on it
        (lambda t: t.replace("<net ", "<network ", 1).replace("</net>", "</network>"), "not <net>"),
        (lambda t: "", "is not valid XML"),
    ],
    ids=["truncated", "wrong-root", "empty"],
)
def test_malformed_network_is_refused_before_sumo(tmp_path: Path, edit, match: str) -> None:
    net, routes = tiny_files(tmp_path, net_edit=edit)
    with pytest.raises(ScenarioError, match=match):
        make_env(net_file=net, route_file=routes)


def test_malformed_route_file(tmp_path: Path) -> None:
    net, routes = tiny_files(tmp_path, route_edit=lambda t: t.replace("</routes>", ""))
    with pytest.raises(ScenarioError, match=r"route file .* is not valid XML"):
        make_env(net_file=net, route_file=routes)


def test_route_over_unknown_edge_at_start(tmp_path: Path) -> None:
    net, routes = tiny_files(
        tmp_path, route_edit=lambda t: replace_once(t, 'edges="bottom0A0 A0B0 B0bottom1"', 'edges="bottom0A0 NOPE"')
    )
    with pytest.raises(SimulationError, match="The edge 'NOPE' within the route 'bottom0_to_bottom1' is not known"):
        make_env(net_file=net, route_file=routes)


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_route_over_unknown_edge_during_the_episode(tmp_path: Path, backend: str) -> None:
    """A vehicle loaded late (SUMO reads routes ahead in steps) fails mid-episode: a clear error, SUMO closed."""
    net, routes = rejected_mid_run_files(tmp_path)
    env = make_env(net_file=net, route_file=routes, backend=backend)
    try:
        env.reset(seed=0)
        with pytest.raises(SimulationError, match=r"SUMO failed at t=\d+ s: .*The edge 'NOPE'.* is not known"):
            for _ in range(300):
                env.step(np.zeros(4, dtype=int))
        with pytest.raises(SimulationError, match="not running"):  # SUMO was closed after the failure
            env.step(np.zeros(4, dtype=int))
        env.reset(seed=0)  # a new episode can start (libsumo: the failed simulation released the process's slot)
        assert env.parallel_env.sim_time == 0.0
    finally:
        env.close()
    assert not sumo_children()


def test_network_without_traffic_lights(tmp_path: Path) -> None:
    net = netgenerate(tmp_path)  # no --tls.guess: priority junctions only
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><vehicle id="v" depart="0"><route edges="A0A1 A1B1"/></vehicle></routes>')
    with pytest.raises(ScenarioError, match="has no traffic lights"):
        make_env(net_file=net, route_file=routes)


def test_light_with_one_green_phase(tmp_path: Path) -> None:
    net, routes = tiny_files(tmp_path, net_edit=_one_green_phase)
    with pytest.raises(ScenarioError, match=r"traffic light 'A0' has 1 green phase\(s\)"):
        make_env(net_file=net, route_file=routes)


@pytest.mark.parametrize(
    "window, match",
    [
        ({"begin": 5000, "end": 5300}, "no vehicle departs between begin=5000 and end=5300"),
        ({"begin": 100, "end": 100}, "time window is empty"),
        ({"begin": 200, "end": 100}, "time window is empty"),
        ({"begin": -5}, "begin=-5 is invalid"),
    ],
)
def test_bad_time_window(window: dict, match: str) -> None:
    with pytest.raises(ScenarioError, match=match):
        make_env("tiny", **window)


def test_unknown_scenario_suggests_the_right_name() -> None:
    with pytest.raises(ScenarioError, match=r"unknown scenario 'cologne9' \(did you mean 'cologne8'\?\)"):
        make_env("cologne9")
    with pytest.raises(ScenarioError, match="sb3-maddpg scenarios") as info:
        get_scenario("zzzz")
    assert "did you mean" not in str(info.value) and all(name in str(info.value) for name in catalogue())


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        ({"delta_time": 0}, ScenarioError, "delta_time=0 is invalid"),
        ({"delta_time": 1.5}, ScenarioError, "delta_time=1.5 is invalid"),
        ({"delta_time": True}, ScenarioError, "delta_time=True is invalid"),
        ({"yellow_time": -1}, ScenarioError, "yellow_time=-1 is invalid"),
        ({"min_green": -2}, ScenarioError, "min_green=-2 is invalid"),
        ({"delta_time": float("inf")}, ScenarioError, "delta_time=inf is invalid"),
        ({"delta_time": float("nan")}, ScenarioError, "delta_time=nan is invalid"),
        ({"time_to_teleport": 1.5}, ScenarioError, "time_to_teleport=1.5 is invalid"),
        ({"time_to_teleport": -2}, ScenarioError, "time_to_teleport=-2 is invalid"),
        ({"gridlock_cutoff": 0}, ScenarioError, "gridlock_cutoff=0 is invalid"),
        ({"detection_range": -1}, ScenarioError, "detection_range=-1 is invalid"),
        ({"detection_range": "200"}, ScenarioError, "detection_range='200' is invalid"),
        ({"detection_range": float("nan")}, ScenarioError, "detection_range=nan is invalid"),
        ({"gridlock_cutoff": "60"}, ScenarioError, "gridlock_cutoff='60' is invalid"),
        ({"on_sim_error": "ignore"}, ScenarioError, "unknown on_sim_error 'ignore': use one of 'raise', 'restart'"),
        ({"observation": "pixels"}, ScenarioError, "unknown observation 'pixels'"),
        ({"reward": "speed"}, ScenarioError, "unknown reward 'speed'"),
        ({"signal_control": "manual"}, ScenarioError, "unknown signal_control 'manual'"),
        ({"render_mode": "rgb"}, ScenarioError, "unsupported render_mode 'rgb'"),
        ({"preset": "fast"}, ScenarioError, "unknown preset 'fast'"),
        ({"backend": "sumo"}, ValueError, "unknown backend 'sumo'"),
        ({"net_file": TINY_NET}, ValueError, "give one network"),
    ],
)
def test_bad_settings(kwargs: dict, error: type, match: str) -> None:
    with pytest.raises(error, match=match):
        make_env("tiny", **kwargs)


def test_missing_or_conflicting_inputs() -> None:
    with pytest.raises(ScenarioError, match="needs its demand"):
        make_env(net_file=TINY_NET)
    with pytest.raises(ScenarioError, match="give one network"):
        make_env(sumocfg=TINY_CFG, net_file=TINY_NET, route_file=TINY_ROUTES)


def test_sumo_gui_runs_through_traci_where_a_display_exists(open_env, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DISPLAY", ":0")  # only checked for: no window opens before reset()
    env = open_env("tiny", render_mode="human")
    assert env.parallel_env.backend == "traci"  # chosen for it: libsumo has no GUI


@pytest.mark.parametrize(
    "action, match",
    [
        ([0, 0, 2, 0], re.escape("action 2 for traffic light 'B0' is out of range: it has 2 green phases (0-1)")),
        ([0, -1, 0, 0], "action -1 for traffic light 'A1' is out of range"),
        ([0, 0, 0], "expected 4 actions"),
        ([0, 0.5, 0, 0], "whole green-phase indices"),
    ],
)
def test_bad_action_is_refused_and_the_episode_goes_on(tiny_env, action: list, match: str) -> None:
    tiny_env.reset(seed=0)
    with pytest.raises(ValueError, match=match):
        tiny_env.step(np.array(action))
    tiny_env.step(np.zeros(4, dtype=int))
    assert tiny_env.parallel_env.sim_time == 1.0


def test_parallel_env_missing_action(open_parallel) -> None:
    env = open_parallel("tiny")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"actions are missing for agent.* B1"):
        env.step({"A0": 0, "A1": 0, "B0": 0})


@pytest.mark.parametrize("failure", ["unknown edge at start", "one green phase", "unknown edge mid-episode"])
def test_no_sumo_process_is_left_after_failures(tmp_path: Path, failure: str) -> None:
    before = sumo_children()
    if failure == "unknown edge at start":
        net, routes = tiny_files(tmp_path, route_edit=lambda t: t.replace("A0B0 B0bottom1", "A0B0 NOPE", 1))
        with pytest.raises(SimulationError, match="NOPE"):
            make_env(net_file=net, route_file=routes, backend="traci")
    elif failure == "one green phase":
        net, routes = tiny_files(tmp_path, net_edit=_one_green_phase)
        with pytest.raises(ScenarioError, match="green phase"):
            make_env(net_file=net, route_file=routes, backend="traci")
    else:
        net, routes = rejected_mid_run_files(tmp_path)
        env = make_env(net_file=net, route_file=routes, backend="traci")
        env.reset(seed=0)
        assert len(sumo_children() - before) == 1
        with pytest.raises(SimulationError):
            for _ in range(300):
                env.step(np.zeros(4, dtype=int))
    assert sumo_children() == before
