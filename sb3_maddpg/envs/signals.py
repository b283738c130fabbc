"""The structure of a signalized intersection, read from SUMO: green phases, lanes, movements.

The agent's action is "which green phase next" among the feasible green phases of the light's
own program, in no fixed order (the paper's phase-switch action). A change goes through a yellow
state built from the two green states.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence, Set
from dataclasses import dataclass
from typing import Any

import numpy as np

from sb3_maddpg.envs.errors import ScenarioError

# Space a queued vehicle takes on a lane: SUMO's default passenger car length (5 m) plus min gap (2.5 m).
VEHICLE_SPACE_M = 7.5


def is_green(state: str) -> bool:
    """Whether a signal state string is a green phase (some green, no yellow or red-yellow)."""
    return any(c in "Gg" for c in state) and not any(c in "yYu" for c in state)


def yellow_state(from_state: str, to_state: str) -> str:
    """The yellow state between two green states: links that lose green show yellow.

    :param from_state: the green state being left
    :param to_state: the green state that follows
    """
    return "".join("y" if a in "Gg" and b in "rs" else a for a, b in zip(from_state, to_state))


@dataclass(frozen=True)
class TrafficLight:
    """What an agent controls: one traffic light's green phases, lanes and movements.

    :param tls_id: SUMO's traffic light id
    :param green_states: the feasible green phases (signal state strings), the agent's actions
    :param in_lanes: incoming lanes controlled by the light, in link order
    :param out_lanes: outgoing lanes of its links
    :param lane_capacity: vehicles that fit on each incoming lane (length / 7.5 m)
    :param movements: for each green phase, (incoming lane index, outgoing lane index) pairs with green
    :param out_lane_capacity: vehicles that fit on each outgoing lane
    """

    tls_id: str
    green_states: tuple[str, ...]
    in_lanes: tuple[str, ...]
    out_lanes: tuple[str, ...]
    lane_capacity: np.ndarray
    movements: tuple[tuple[tuple[int, int], ...], ...]
    out_lane_capacity: np.ndarray | None = None

    @property
    def n_phases(self) -> int:
        """Number of green phases (actions)."""
        return len(self.green_states)

    @classmethod
    def from_sumo(cls, api: Any, tls_id: str) -> TrafficLight:
        """Read a traffic light's structure from a running simulation.

        :param api: the libsumo module or a traci connection
        :param tls_id: the traffic light
        """
        program = api.trafficlight.getProgram(tls_id)
        logics = [lg for lg in api.trafficlight.getAllProgramLogics(tls_id) if lg.programID == program]
        phases = logics[0].phases if logics else []
        greens = tuple(dict.fromkeys(p.state for p in phases if is_green(p.state)))
        if len(greens) < 2:
            raise ScenarioError(
                f"traffic light {tls_id!r} has {len(greens)} green phase(s) in program {program!r}; an agent needs at "
                "least 2 to choose from: give it a real signal program or leave it out of the network's lights"
            )
        links = api.trafficlight.getControlledLinks(tls_id)
        if any(len(s) != len(links) for s in greens):
            raise ScenarioError(
                f"traffic light {tls_id!r}: its phases have {len(greens[0])} signals but it controls {len(links)} links"
            )
        in_lanes = tuple(dict.fromkeys(link[0] for group in links for link in group))
        out_lanes = tuple(dict.fromkeys(link[1] for group in links for link in group))
        in_index = {lane: i for i, lane in enumerate(in_lanes)}
        out_index = {lane: i for i, lane in enumerate(out_lanes)}
        movements = tuple(
            tuple(
                dict.fromkeys(
                    (in_index[link[0]], out_index[link[1]])
                    for signal, group in zip(state, links)
                    if signal in "Gg"
                    for link in group
                )
            )
            for state in greens
        )
        return cls(tls_id, greens, in_lanes, out_lanes, lane_capacity(api, in_lanes), movements, lane_capacity(api, out_lanes))


def lane_capacity(api: Any, lanes: Sequence[str], read: Mapping[str, Sequence[str]] | None = None) -> np.ndarray:
    """The vehicles that fit on each lane (length / 7.5 m, at least 1), or on all the lanes read for it.

    :param api: a started simulation's API (libsumo or a traci connection)
    :param lanes: the lanes
    :param read: lane -> the lanes read for it (:func:`approach_lanes`); None: each lane alone
    """
    members = [read[lane] if read is not None else (lane,) for lane in lanes]
    lengths = [sum(api.lane.getLength(x) for x in found) for found in members]
    return np.array([max(length / VEHICLE_SPACE_M, 1.0) for length in lengths], dtype=np.float32)


def neighbour_lights(api: Any, lights: tuple[TrafficLight, ...], max_hops: int = 3) -> tuple[tuple[int, ...], ...]:
    """For each light, the lights it feeds or is fed by: traffic leaving one reaches the other's
    incoming lanes within ``max_hops`` lanes, through junctions without a light of their own.

    :param api: a started simulation's API (libsumo or a traci connection)
    :param lights: the lights, in agent order
    :param max_hops: lanes followed downstream from a light's outgoing lanes
    :return: per light, the indices of its neighbours (sorted; itself excluded)
    """
    owners: dict[str, set[int]] = {}
    for j, light in enumerate(lights):
        for lane in light.in_lanes:
            owners.setdefault(lane, set()).add(j)
    near: list[set[int]] = [set() for _ in lights]
    for i, light in enumerate(lights):
        frontier, seen = set(light.out_lanes), set(light.out_lanes)
        for hop in range(max_hops):
            following: set[str] = set()
            for lane in frontier:
                if lane in owners:  # a light's incoming lane: the search stops there
                    near[i] |= owners[lane] - {i}
                elif hop < max_hops - 1:
                    following |= {link[0] for link in api.lane.getLinks(lane)} - seen
            seen |= following
            frontier = following
    for i, found in enumerate(near):  # feeding works both ways for the critics
        for j in found:
            near[j].add(i)
    return tuple(tuple(sorted(found)) for found in near)


def neighbour_directions(
    api: Any, lights: tuple[TrafficLight, ...], neighbours: tuple[tuple[int, ...], ...]
) -> tuple[tuple[int, ...], ...]:
    """The compass slot of each light's neighbours (:func:`compass_slots`), a light's position being
    the mean end point of its incoming lanes (where they meet the junction).

    :param api: a started simulation's API (libsumo or a traci connection)
    :param lights: the lights, in agent order
    :param neighbours: per light, the indices of its neighbours (:func:`neighbour_lights`)
    :return: per light, one slot per neighbour, in the order of ``neighbours``
    """
    positions = np.array([np.mean([api.lane.getShape(lane)[-1] for lane in light.in_lanes], axis=0) for light in lights])
    return compass_slots(positions, neighbours)


def compass_slots(positions: np.ndarray, neighbours: tuple[tuple[int, ...], ...]) -> tuple[tuple[int, ...], ...]:
    """Slot 0, 1, 2 or 3 for a neighbour north, east, south or west of a point (the quarter its bearing falls in).

    Of two neighbours in one quarter, the one nearer the quarter's axis keeps it and the other takes
    the next free slot from 4 on, so every neighbour has its own slot. A critic shared by all lights
    then reads, for instance, the light to the north in the same inputs on every intersection of a grid.

    :param positions: ``[n, 2]`` x (east) and y (north) of every point
    :param neighbours: per point, the indices of its neighbours
    :return: per point, one slot per neighbour, in the order of ``neighbours``
    """
    slots = []
    for i, near in enumerate(neighbours):
        dx, dy = (positions[list(near)] - positions[i]).T.reshape(2, -1)
        bearing = np.degrees(np.arctan2(dx, dy)) % 360.0  # 0 north (+y), 90 east
        quarter = ((bearing + 45.0) % 360.0 // 90.0).astype(int)
        off_axis = np.abs((bearing - 90.0 * quarter + 180.0) % 360.0 - 180.0)
        slot, taken, extra = [0] * len(near), set(), 4
        for k in np.argsort(off_axis, kind="stable"):
            if quarter[k] in taken:
                slot[k], extra = extra, extra + 1
            else:
                slot[k] = int(quarter[k])
                taken.add(slot[k])
        slots.append(tuple(slot))
    return tuple(slots)


def extend_lane(
    lane: str, reach: float, length: Mapping[str, float], nexts: Mapping[str, Sequence[str]], stop: Set[str]
) -> tuple[str, ...]:
    """A lane and the lanes that continue it, one way, until ``reach`` metres are covered.

    From ``lane``, follow ``nexts`` (the lanes before it, or after it) while the distance covered,
    counted from the far end of ``lane``, is short of ``reach``; never go on from a lane in ``stop``
    (a lane with a signalized link: the next light's approach ends there), ``lane`` included.

    :param lane: where to start
    :param reach: metres to cover (``lane``'s own length included)
    :param length: every lane's length (m)
    :param nexts: per lane, the lanes to go on to
    :param stop: lanes not to go on from
    :return: ``lane`` first, then the lanes reached (breadth first, each once)
    """
    covered, order = {lane: length[lane]}, [lane]
    for current in order:  # grows while it is read: a breadth-first walk
        if covered[current] >= reach or current in stop:
            continue
        for nxt in nexts.get(current, ()):
            if nxt not in covered:
                covered[nxt] = covered[current] + length[nxt]
                order.append(nxt)
    return tuple(order)


def approach_lanes(api: Any, lights: tuple[TrafficLight, ...], reach: float) -> dict[str, tuple[str, ...]]:
    """The lanes each light reads for each of its lanes: an incoming lane with the lanes upstream of
    it, an outgoing lane with the lanes downstream, through junctions without a light, until
    ``reach`` metres from the junction are covered (:func:`extend_lane`).

    Short lanes are common on real networks (ingolstadt21: half of the lights' incoming lanes are
    under 24 m, some 1 m): a queue that backs up beyond one stays invisible to the light otherwise.

    :param api: a started simulation's API (libsumo or a traci connection)
    :param lights: the lights
    :param reach: metres (0: every lane alone)
    :return: each incoming and outgoing lane of the lights -> the lanes read for it, itself first
    """
    ins = {lane for light in lights for lane in light.in_lanes}
    outs = {lane for light in lights for lane in light.out_lanes}
    if reach <= 0:
        return {lane: (lane,) for lane in (*ins, *outs)}
    signalized = {  # incoming lanes of every light, agents or not: their links are signalized
        link[0] for tls in api.trafficlight.getIDList() for group in api.trafficlight.getControlledLinks(tls) for link in group
    }
    lanes = [lane for lane in api.lane.getIDList() if not lane.startswith(":")]  # ":...": inside junctions
    length = {lane: float(api.lane.getLength(lane)) for lane in lanes}
    # A turnaround joins the opposite direction, whose vehicles never reach the light: it is not followed.
    after = {lane: [link[0] for link in api.lane.getLinks(lane) if link[0] in length and link[6] != "t"] for lane in lanes}
    # Upstream, a lane with a signalized link is another light's approach: the walk never enters it.
    before: dict[str, list[str]] = {}
    for lane, targets in after.items():
        for target in targets:
            if lane not in signalized:
                before.setdefault(target, []).append(lane)
    read = {lane: extend_lane(lane, reach, length, before, set()) for lane in ins}
    for lane in outs:  # downstream, the next light's incoming lane counts, what lies past its light does not
        found = extend_lane(lane, reach, length, after, signalized)
        read[lane] = tuple(dict.fromkeys((*read.get(lane, ()), *found)))
    return read
