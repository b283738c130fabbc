"""Signal structure and timing: green phases, yellow changes, minimum green, fixed-time programs.

The light's state during every simulation second is written by SUMO itself (a SaveTLSStates
timed event), so the yellow's duration is measured by SUMO, not by the env.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import libsumo
import numpy as np
import pytest

from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.signals import VEHICLE_SPACE_M, is_green, yellow_state

pytestmark = pytest.mark.usefixtures("no_sumo_left")

G0, G1 = "GGgrrrGGgrrr", "rrrGGgrrrGGg"  # the tiny network's two green phases
Y01, Y10 = "yyyrrryyyrrr", "rrryyyrrryyy"


def _state_recorder(tmp_path: Path, tls_id: str = "A0") -> tuple[list[str], Path]:
    """SUMO options that write ``tls_id``'s state of every simulation second, and the output file."""
    out, add = tmp_path / "tls-states.xml", tmp_path / "tls.add.xml"
    add.write_text(f'<additional><timedEvent type="SaveTLSStates" source="{tls_id}" dest="{out}"/></additional>')
    return ["--additional-files", str(add)], out


def _states(out: Path) -> dict[int, str]:
    """Simulation second -> state shown during that second, from a SaveTLSStates output."""
    return {round(float(e.get("time"))): e.get("state") for e in ET.parse(out).getroot().iter("tlsState")}


def _expected(spans: list[tuple[int, int, str]]) -> dict[int, str]:
    return {t: state for begin, end, state in spans for t in range(begin, end)}


def test_is_green_and_yellow_state() -> None:
    assert is_green(G0) and is_green("rrrgrr") and is_green("GrrrGs")
    assert not is_green(Y01) and not is_green("rrrrrr") and not is_green("GGGyrr") and not is_green("GGuurr")
    assert yellow_state(G0, G1) == Y01 and yellow_state(G1, G0) == Y10
    # Links that stay green keep their green; red links that turn green wait in red.
    assert yellow_state("GGgrr", "GrrGG") == "Gyyrr"
    assert yellow_state("Ggrs", "rrGG") == "yyrs"


def test_tiny_signal_layout_matches_sumo(tiny_env) -> None:
    pe = tiny_env.parallel_env
    tiny_env.reset(seed=0)
    for s in pe.signals:
        assert s.green_states == (G0, G1) and s.n_phases == 2
        assert set(s.in_lanes) == set(libsumo.trafficlight.getControlledLanes(s.tls_id)) and len(s.in_lanes) == 4
        links = [link for group in libsumo.trafficlight.getControlledLinks(s.tls_id) for link in group]
        assert set(s.out_lanes) == {link[1] for link in links}
        expected_capacity = [libsumo.lane.getLength(lane) / VEHICLE_SPACE_M for lane in s.in_lanes]
        np.testing.assert_allclose(s.lane_capacity, expected_capacity, rtol=1e-6)
        for phase, moves in zip(s.green_states, s.movements):
            green_links = {
                (link[0], link[1])
                for c, group in zip(phase, libsumo.trafficlight.getControlledLinks(s.tls_id))
                if c in "Gg"
                for link in group
            }
            assert {(s.in_lanes[i], s.out_lanes[o]) for i, o in moves} == green_links
        assert {i for moves in s.movements for i, _ in moves} == set(range(len(s.in_lanes)))


def test_paper_preset_yellow_and_min_green(open_env, tmp_path: Path) -> None:
    """1 s decisions, 4 s yellow, 5 s min green: the yellow spans four decisions."""
    args, out = _state_recorder(tmp_path)
    env = open_env("tiny", preset="paper", sumo_args=args)
    pe = env.parallel_env
    assert (pe.delta_time, pe.yellow_time, pe.min_green) == (1, 4, 5)
    env.reset(seed=0)
    phases, after_step = [], []
    # Ask for phase 1 from the start (ignored until the first green has lasted 5 s, at t=5), then for
    # phase 0 from t=6 (ignored during the yellow, then until the new green has lasted 5 s, at t=14).
    for t in range(25):
        env.step(np.full(4, 1 if t < 6 else 0))
        phases.append(pe.phases.tolist())
        after_step.append({libsumo.trafficlight.getRedYellowGreenState(a) for a in pe.possible_agents})
    env.close()  # SUMO writes the states file
    assert _states(out) == _expected([(0, 5, G0), (5, 9, Y01), (9, 14, G1), (14, 18, Y10), (18, 25, G0)])
    # After the step ending at t the light shows what it shows during second t, except that a yellow
    # starts with the next step (at t=5 and t=14), when the agent's new choice is applied.
    assert after_step == [{G0}] * 5 + [{Y01}] * 3 + [{G1}] * 6 + [{Y10}] * 3 + [{G0}] * 8
    # The phase index changes when the new green starts, not when the yellow does.
    assert phases == [[0] * 4] * 8 + [[1] * 4] * 9 + [[0] * 4] * 8


def test_resco_preset_serves_the_yellow_inside_the_step(open_env, tmp_path: Path) -> None:
    """10 s decisions, 3 s yellow: after the step the new green is already on."""
    args, out = _state_recorder(tmp_path)
    env = open_env("tiny", preset="resco", sumo_args=args)
    pe = env.parallel_env
    assert (pe.delta_time, pe.yellow_time, pe.min_green) == (10, 3, 5)
    env.reset(seed=0)
    env.step(np.ones(4, dtype=int))  # t=0: the first green has not lasted 5 s yet: ignored
    assert pe.sim_time == 10 and pe.phases.tolist() == [0] * 4
    assert libsumo.trafficlight.getRedYellowGreenState("A0") == G0
    env.step(np.ones(4, dtype=int))  # t=10: yellow 10-13, then phase 1
    assert pe.sim_time == 20 and pe.phases.tolist() == [1] * 4
    assert all(libsumo.trafficlight.getRedYellowGreenState(t) == G1 for t in pe.possible_agents)
    env.step(np.zeros(4, dtype=int))  # t=20: green since 13 lasted 7 s: yellow 20-23, phase 0
    env.close()
    assert _states(out) == _expected([(0, 10, G0), (10, 13, Y01), (13, 20, G1), (20, 23, Y10), (23, 30, G0)])


def test_no_yellow_switches_at_once(open_env, tmp_path: Path) -> None:
    args, out = _state_recorder(tmp_path)
    env = open_env("tiny", preset="paper", yellow_time=0, min_green=3, sumo_args=args)
    env.reset(seed=0)
    for _ in range(8):
        env.step(np.ones(4, dtype=int))
    env.close()
    assert _states(out) == _expected([(0, 3, G0), (3, 8, G1)])


def test_min_green_zero_switches_at_the_first_decision(open_env, tmp_path: Path) -> None:
    args, out = _state_recorder(tmp_path)
    env = open_env("tiny", preset="paper", min_green=0, sumo_args=args)
    env.reset(seed=0)
    for t in range(10):
        env.step(np.full(4, 1 if t < 4 else 0))  # back to 0 from t=4: allowed as soon as the yellow ended
    env.close()
    assert _states(out) == _expected([(0, 4, Y01), (4, 8, Y10), (8, 10, G0)])


def test_max_green_forces_the_next_green(open_env, tmp_path: Path) -> None:
    args, out = _state_recorder(tmp_path)
    env = open_env("tiny", preset="paper", max_green=6, sumo_args=args)  # 1 s decisions, 4 s yellow, 5 s min green
    env.reset(seed=0)
    for _ in range(14):
        env.step(np.zeros(4, dtype=int))  # always ask for green 0
    env.close()
    # green 0 is held for 6 s, then the next green is forced; green 1 keeps its minimum green
    assert _states(out) == _expected([(0, 6, G0), (6, 10, Y01), (10, 14, G1)])


def test_max_green_below_min_green_is_refused(open_env) -> None:
    with pytest.raises(ScenarioError, match="max_green=4 is invalid: it must be a whole number of seconds >= 5"):
        open_env("tiny", max_green=4)


def test_lanes_observation_flags_when_a_switch_is_allowed(open_env) -> None:
    env = open_env("tiny", preset="paper")  # 1 s decisions
    env.reset(seed=0)
    flag = env.agent_layout.obs_slices[0].stop - 1
    one_hot = slice(flag - 2, flag)
    seen = []
    for _ in range(12):
        obs, *_ = env.step(np.ones(4, dtype=int))
        seen.append((obs[flag], tuple(obs[one_hot])))
    # t=1..4: green 0 too young; 5: allowed (the step at 5 starts the yellow); 6-8: yellow; 9-13: green 1 too young
    assert [s[0] for s in seen[:4]] == [0.0] * 4 and seen[4][0] == 1.0
    assert [s[0] for s in seen[5:12]] == [0.0] * 7
    assert [s[1] for s in seen] == [(1.0, 0.0)] * 8 + [(0.0, 1.0)] * 4


def test_fixed_time_program_runs_and_ignores_actions(open_env, tmp_path: Path) -> None:
    args, out = _state_recorder(tmp_path)
    env = open_env("tiny", preset="paper", signal_control="program", sumo_args=args)
    pe = env.parallel_env
    env.reset(seed=0)
    phases = []
    for t in range(80):
        env.step(np.full(4, t % 2))
        phases.append(int(pe.phases[0]))
        state = libsumo.trafficlight.getRedYellowGreenState("A0")
        if state in (G0, G1):
            assert phases[-1] == (G0, G1).index(state)
    env.close()
    # The network's own program: 31 s green, 4 s yellow, 31 s green, 4 s yellow.
    assert _states(out) == _expected([(0, 31, G0), (31, 35, Y01), (35, 66, G1), (66, 70, Y10), (70, 80, G0)])
    # SUMO switches a program's phase inside the step, so a new green shows one step later; during a
    # yellow the phase stays the last green.
    assert phases == [0] * 35 + [1] * 35 + [0] * 10


@pytest.mark.parametrize("preset", ["paper", "resco"])
def test_cologne8_yellow_is_built_from_the_two_greens(open_env, preset: str) -> None:
    env = open_env("cologne8", preset=preset, end=25200 + 60)
    pe = env.parallel_env
    env.reset(seed=0)
    target = np.array([s.n_phases - 1 for s in pe.signals])
    seen_yellow = set()
    while pe.sim_time < pe.end:
        before = pe.phases
        env.step(target)
        for i, s in enumerate(pe.signals):
            state = libsumo.trafficlight.getRedYellowGreenState(s.tls_id)
            if state not in s.green_states:
                assert state == yellow_state(s.green_states[before[i]], s.green_states[target[i]])
                seen_yellow.add(s.tls_id)
            else:
                assert state == s.green_states[pe.phases[i]]
    assert pe.phases.tolist() == target.tolist()
    if preset == "paper":
        assert seen_yellow == set(pe.possible_agents)  # yellows outlast 1 s decisions


def test_recording_queues_every_second_does_not_change_the_episode(open_env, tmp_path: Path) -> None:
    """With 10 s decisions, record_queues steps SUMO one second at a time: same signals, same traffic."""
    runs = []
    for record in (False, True):
        (tmp_path / str(record)).mkdir()
        args, out = _state_recorder(tmp_path / str(record))
        env = open_env("tiny", preset="resco", record_queues=record, sumo_args=args)
        env.reset(seed=2)
        obs = [env.step(np.full(4, t % 2))[0] for t in range(12)]
        history = list(env.parallel_env.queue_history)
        env.close()
        runs.append((np.array(obs), _states(out), history))
    (obs_a, states_a, history_a), (obs_b, states_b, history_b) = runs
    np.testing.assert_array_equal(obs_a, obs_b)
    assert states_a == states_b and Y01 in states_a.values() and Y10 in states_a.values()
    assert history_a == [] and len(history_b) == 120


def test_neighbours_are_the_lights_one_road_away_on_grid4x4(open_env) -> None:
    """On the grid every road joins two lights: sumolib's edges give the neighbours the env found through SUMO's lanes."""
    import sumolib

    from sb3_maddpg.envs.scenarios import get_scenario

    env = open_env("grid4x4")
    layout = env.agent_layout
    net = sumolib.net.readNet(str(get_scenario("grid4x4").net_file))
    index = {tls: i for i, tls in enumerate(layout.agent_ids)}
    expected = [set() for _ in index]
    for edge in net.getEdges():
        a, b = edge.getFromNode().getID(), edge.getToNode().getID()
        if a in index and b in index:
            expected[index[a]].add(index[b])
            expected[index[b]].add(index[a])
    assert [set(n) for n in layout.neighbours] == expected
    assert sorted(len(n) for n in layout.neighbours) == [2] * 4 + [3] * 8 + [4] * 4  # corners, sides, inside
    # each neighbour's slot is its compass direction from the junction: 0 north, 1 east, 2 south, 3 west
    for i, (near, slots) in enumerate(zip(layout.neighbours, layout.neighbour_slots)):
        x, y = net.getNode(layout.agent_ids[i]).getCoord()
        for j, slot in zip(near, slots):
            dx, dy = np.subtract(net.getNode(layout.agent_ids[j]).getCoord(), (x, y))
            assert slot == ((0 if dy > 0 else 2) if abs(dy) > abs(dx) else (1 if dx > 0 else 3))


def test_compass_slots_give_each_neighbour_its_own_slot() -> None:
    from sb3_maddpg.envs.signals import compass_slots

    positions = np.array([[0, 0], [0, 10], [10, 0], [0, -10], [-10, 0], [3, 10], [10, 1]])
    # north, east, south, west; nothing to place
    assert compass_slots(positions, ((1, 2, 3, 4), ())) == ((0, 1, 2, 3), ())
    # two lights to the north and two to the east: the one nearer each axis keeps it, the others take 4 and 5
    assert compass_slots(positions, ((5, 1, 6, 2),)) == ((5, 0, 4, 1),)


def test_extend_lane_walks_until_the_reach() -> None:
    from sb3_maddpg.envs.signals import extend_lane

    # a <- b <- c and b <- d (upstream walks); lengths in metres; x <-> y is a loop
    length = {"a": 10.0, "b": 20.0, "c": 50.0, "d": 5.0, "x": 1.0, "y": 1.0}
    before = {"a": ["b"], "b": ["c", "d"], "x": ["y"], "y": ["x"]}
    assert extend_lane("a", 5.0, length, before, set()) == ("a",)  # long enough alone
    assert extend_lane("a", 25.0, length, before, set()) == ("a", "b")  # 30 m covered after b
    assert extend_lane("a", 35.0, length, before, set()) == ("a", "b", "c", "d")
    assert extend_lane("a", 35.0, length, before, {"b"}) == ("a", "b")  # b is entered but not gone on from
    assert extend_lane("a", 35.0, length, before, {"a"}) == ("a",)  # nor from the start
    assert extend_lane("x", 100.0, length, before, set()) == ("x", "y")  # each lane once


@pytest.mark.parametrize("reach", [0.0, 200.0])
def test_detection_range_reads_the_lanes_before_short_ones(open_parallel, reach: float) -> None:
    """cologne8 has incoming lanes down to 13 m: with a 200 m range each is read together with the
    lanes upstream of it (sumolib's connections), never past another light, and its readings are
    SUMO's sums over those lanes."""
    import sumolib

    from sb3_maddpg.envs.scenarios import get_scenario

    env = open_parallel("cologne8", detection_range=reach)
    net = sumolib.net.readNet(str(get_scenario("cologne8").net_file))
    signalized = {conn[0].getID() for tls in net.getTrafficLights() for conn in tls.getConnections()}  # lanes a light controls
    in_lanes = [lane for s in env.signals for lane in s.in_lanes]
    extended = 0
    for lane in in_lanes:
        read = env.lanes_read[lane]
        assert read[0] == lane
        if reach == 0 or net.getLane(lane).getLength() >= reach:
            assert read == (lane,)
            continue
        extended += len(read) > 1
        for x in read[1:]:  # each lane read feeds one read before it, and no other light controls it
            assert x not in signalized
            assert any(c.getToLane().getID() in read and c.getDirection() != "t" for c in net.getLane(x).getOutgoing())
    assert extended >= (4 if reach else 0)
    for s in env.signals:  # an approach holds the vehicles of all its lanes
        lengths = [sum(net.getLane(x).getLength() for x in env.lanes_read[lane]) for lane in s.in_lanes]
        np.testing.assert_allclose(s.lane_capacity, np.maximum(np.array(lengths) / VEHICLE_SPACE_M, 1.0), rtol=1e-5)
    env.reset(seed=0)
    for _ in range(30):
        env.step({a: 0 for a in env.agents})
    readings = env.last_readings
    for i, lane in enumerate(env.lanes):
        members = env.lanes_read[lane]
        assert readings.vehicles[i] == sum(libsumo.lane.getLastStepVehicleNumber(x) for x in members)
        assert readings.halting[i] == sum(libsumo.lane.getLastStepHaltingNumber(x) for x in members)
    assert readings.vehicles.sum() > 0


def test_ingolstadt_lights_see_past_their_short_lanes(open_parallel) -> None:
    """gneJ143's first incoming lane is 0.9 m long: its queue stands on the edge before it, which the
    light reads by the scenario's default (200 m under the resco preset)."""
    env = open_parallel("ingolstadt21")
    assert env.detection_range == 200
    (gne_j143,) = [s for s in env.signals if s.tls_id == "gneJ143"]
    assert gne_j143.in_lanes[0] == "10425609#1_1"
    assert env.lanes_read["10425609#1_1"][:2] == ("10425609#1_1", "10425609#0_1")
    assert gne_j143.lane_capacity[0] > 5
    env.close()
    alone = open_parallel("ingolstadt21", preset="paper")
    assert alone.detection_range == 0 and all(read == (lane,) for lane, read in alone.lanes_read.items())
