"""Per-intersection figures of an episode: delay, queue and throughput per light and per approach.

An approach is an incoming edge of a light (the edge of lanes it controls). Its time lost and
throughput come from SUMO's own edge statistics over the episode (``--edgedata-output``: one
interval from begin to end), its queues from the env's per-second recording of the lanes it
controls (the network's ``queue_mean`` reads the same). The time a vehicle waits to enter the
network (its entry wait: tripinfo ``departDelay``, or end - planned departure for one that never
entered, as the network's ``delay_mean`` counts it) is on no edge: it is charged to the first
approach on the vehicle's route (SUMO's route: vehroute output, or the pending vehicle's), where the
queue that holds it back starts; a route that crosses no approach is charged nowhere.

- ``vehicles``: vehicles that drove onto the approach (edgeData ``entered + departed``) and the
  charged ones that did not (``held``), veh;
- ``delay_mean``: (time lost on the approach, edgeData ``timeLoss``, + the entry wait charged to it)
  per vehicle of ``vehicles``, s/veh: time lost per vehicle served, waiting to enter included;
- ``entry_delay``: the part of ``delay_mean`` spent waiting to enter (the entry wait per vehicle), s/veh;
- ``held``: charged vehicles that had not reached the approach when the episode ended: still
  outside the network, or on the edges before it (one crossing the junction into it at the end is
  in neither count), veh;
- ``queue_mean``: halting vehicles (speed < 0.1 m/s) on its controlled lanes, averaged over the
  episode's seconds, veh;
- ``queue_max``: the most halting vehicles on them in any second, veh;
- ``throughput``: vehicles that left the approach, through the junction (edgeData ``left``), veh.

A light's figures sum (queues, throughput, held) or pool (delays: its approaches' time lost and entry
wait over their vehicles) its approaches'; ``worst_approach`` names the one with the highest
``delay_mean``, where starvation shows.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Collection, Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

EDGE_FIELDS = ("timeLoss", "entered", "departed", "left")
ID_WIDTH = 32  # the table's widest light or approach id


def lane_edge(lane: str) -> str:
    """The edge of a SUMO lane id (``edge_index``).

    :param lane: a lane id
    """
    return lane.rsplit("_", 1)[0]


def _parse(path: Path, what: str) -> ET.Element:
    try:
        return ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ValueError(f"SUMO's {what} {path} could not be read ({exc}): did the simulation end early?") from None


def read_edge_data(path: Path) -> dict[str, dict[str, float]]:
    """Edge id -> the summed ``EDGE_FIELDS`` of every interval of an edgeData output.

    :param path: a ``--edgedata-output`` file
    """
    edges: dict[str, dict[str, float]] = {}
    for edge in _parse(path, "edge statistics").iter("edge"):
        totals = edges.setdefault(edge.get("id"), dict.fromkeys(EDGE_FIELDS, 0.0))
        for field in EDGE_FIELDS:
            totals[field] += float(edge.get(field, 0.0))
    return edges


class EntryWait(NamedTuple):
    """A vehicle's wait to enter the network, and the route it waited for.

    :param wait: s: tripinfo ``departDelay``, or (end - planned departure) for a vehicle that never entered
    :param route: its edges, from its departure edge on
    :param reached: how many of them it had driven onto when the episode ended (0: it never entered)
    """

    wait: float
    route: tuple[str, ...]
    reached: int = 0


def read_entry_waits(tripinfo: Path, vehroutes: Path) -> dict[str, EntryWait]:
    """The entry wait and route of every vehicle that entered the network.

    :param tripinfo: a tripinfo output (``departDelay``; ``departLane``, the edge its route starts on)
    :param vehroutes: a vehroute output (``--vehroute-output.last-route``, unfinished trips included, with
        ``--vehroute-output.exit-times``: how far an unfinished trip got)
    """
    routes = {}
    for vehicle in _parse(vehroutes, "routes").iter("vehicle"):
        route = [*vehicle.iter("route")][-1]  # the one it drove: without last-route, replaced ones come first
        edges = route.get("edges", "").split()
        exits = [float(t) for t in route.get("exitTimes", "").split()]
        # it drove onto every edge up to the first it had not left (-1)
        routes[vehicle.get("id")] = (edges, next((i + 1 for i, t in enumerate(exits) if t < 0), len(edges)))
    waits = {}
    for trip in _parse(tripinfo, "tripinfo").iter("tripinfo"):
        depart_edge = lane_edge(trip.get("departLane", ""))
        edges, reached = routes.get(trip.get("id"), ([depart_edge], 1))
        start = edges.index(depart_edge) if depart_edge in edges else 0  # a vehicle may depart past its route's start
        waits[trip.get("id")] = EntryWait(float(trip.get("departDelay", 0.0)), tuple(edges[start:]), max(reached - start, 1))
    return waits


def charge_entry_waits(entry_waits: Mapping[str, EntryWait], approaches: Collection[str]) -> dict[str, dict[str, float]]:
    """Approach -> the entry wait charged to it (``wait``, s) and how many of the charged vehicles had not
    reached it by the end (``held``): each vehicle's wait goes to the first approach on its route.

    :param entry_waits: vehicle id -> its :class:`EntryWait`
    :param approaches: the approaches of all lights
    """
    charges: dict[str, dict[str, float]] = {}
    for entry in entry_waits.values():
        first = next((i for i, edge in enumerate(entry.route) if edge in approaches), None)
        if first is None:
            continue
        charge = charges.setdefault(entry.route[first], {"wait": 0.0, "held": 0})
        charge["wait"] += entry.wait
        charge["held"] += entry.reached <= first
    return charges


NO_CHARGE = {"wait": 0.0, "held": 0}


def _figures(data: Mapping[str, float], charge: Mapping[str, float], queue: np.ndarray) -> dict[str, Any]:
    vehicles = data["entered"] + data["departed"] + charge["held"]
    return {
        "delay_mean": (data["timeLoss"] + charge["wait"]) / vehicles if vehicles else math.nan,
        "entry_delay": charge["wait"] / vehicles if vehicles else math.nan,
        "vehicles": int(vehicles),
        "held": int(charge["held"]),
        "queue_mean": float(queue.mean()) if len(queue) else math.nan,
        "queue_max": float(queue.max()) if len(queue) else math.nan,
        "throughput": int(data["left"]),
    }


def per_light_metrics(
    lights: Mapping[str, Sequence[str]],
    edge_data: Mapping[str, Mapping[str, float]],
    lanes: Sequence[str],
    lane_queues: np.ndarray,
    entry_waits: Mapping[str, EntryWait] | None = None,
    other_approaches: Collection[str] = (),
) -> dict[str, Any]:
    """Each light's figures and its approaches' (see the module docstring).

    :param lights: traffic light id -> the incoming lanes it controls
    :param edge_data: edge id -> summed edge statistics (:func:`read_edge_data`)
    :param lanes: the lanes of ``lane_queues``' columns
    :param lane_queues: ``[seconds, lanes]`` halting vehicles of each lane, every simulation second
    :param entry_waits: vehicle id -> its wait to enter and route, for every vehicle of the episode (None: no
        entry wait is charged)
    :param other_approaches: the approaches of the network's other lights (not among ``lights``, e.g. with
        ``tls_ids``): a vehicle whose first approach is one of theirs queued at their light, not at these
    """
    column = {lane: i for i, lane in enumerate(lanes)}
    queues = np.asarray(lane_queues, dtype=np.float64).reshape(-1, len(lanes))
    approaches = {lane_edge(lane) for in_lanes in lights.values() for lane in in_lanes} | set(other_approaches)
    charges = charge_entry_waits(entry_waits or {}, approaches)  # what lands on other lights' approaches is not reported
    empty = dict.fromkeys(EDGE_FIELDS, 0.0)
    report: dict[str, Any] = {}
    for tls, in_lanes in lights.items():
        by_edge: dict[str, list[int]] = {}
        for lane in dict.fromkeys(in_lanes):
            by_edge.setdefault(lane_edge(lane), []).append(column[lane])
        approaches = {}
        for edge, cols in by_edge.items():
            approaches[edge] = _figures(edge_data.get(edge, empty), charges.get(edge, NO_CHARGE), queues[:, cols].sum(axis=1))
        pooled = {f: sum(edge_data.get(edge, empty)[f] for edge in by_edge) for f in EDGE_FIELDS}
        charged = {f: sum(charges.get(edge, NO_CHARGE)[f] for edge in by_edge) for f in NO_CHARGE}
        delays = {edge: a["delay_mean"] for edge, a in approaches.items() if not math.isnan(a["delay_mean"])}
        report[tls] = {
            **_figures(pooled, charged, queues[:, [c for cols in by_edge.values() for c in cols]].sum(axis=1)),
            "worst_approach": max(delays, key=delays.get) if delays else None,
            "approaches": approaches,
        }
    return report


def per_light_table(per_light: Mapping[str, Any]) -> str:
    """A plain-text table of the lights, worst delay first, with each light's worst-served approach.

    ``entry`` is the part of the delay spent waiting to enter the network, ``held`` the vehicles
    the light's approaches had not served by the end (see the module docstring). Ids longer than
    ``ID_WIDTH`` (SUMO's joined clusters) are cut, keeping their start.

    :param per_light: the ``per_light`` entry of an evaluation's result
    """
    rows = sorted(per_light.items(), key=lambda item: -_sortable(item[1]["delay_mean"]))
    width = max([5, *(min(len(tls), ID_WIDTH) for tls in per_light)])
    header = (
        f"{'light':<{width}} {'delay s/veh':>11} {'entry':>7} {'queue veh':>9} {'max queue':>9} {'through':>8} {'held':>5}"
        "  worst approach (delay, entry)"
    )
    lines = [header, "-" * len(header)]
    for tls, light in rows:
        worst = light["worst_approach"]
        approach = light["approaches"].get(worst, {})
        worst_text = f"{_cut(worst)} ({approach['delay_mean']:.1f}, {approach['entry_delay']:.1f})" if worst else "-"
        lines.append(
            f"{_cut(tls):<{width}} {light['delay_mean']:>11.2f} {light['entry_delay']:>7.2f} {light['queue_mean']:>9.2f} "
            f"{light['queue_max']:>9.0f} {light['throughput']:>8d} {light['held']:>5d}  {worst_text}"
        )
    return "\n".join(lines)


def _cut(name: str) -> str:
    return name if len(name) <= ID_WIDTH else name[: ID_WIDTH - 3] + "..."


def _sortable(value: float) -> float:
    return -math.inf if math.isnan(value) else value
