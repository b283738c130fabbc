"""Generators for the SUMO road-network scenarios shipped in the top-level ``envs/`` catalogue.

Two scenarios are built with SUMO's own tools (``netconvert`` / ``netgenerate`` from the ``eclipse-sumo`` wheel):

* ``paper-standin``: a stand-in for the (non-public) Montgomery County network of the paper. Eight signalized
  intersections with unequal geometry: an arterial with two lanes per direction (three at one approach), a two-lane
  cross street and single-lane side streets, four 4-arm and four 3-arm (T) intersections, link lengths from about
  250 m to 420 m. One hour of demand: a PM peak in the first 30 minutes and a lower congestion-recovery demand in the
  last 30 minutes.
* ``tiny``: a 2x2 grid of four signalized 4-arm intersections with 5 minutes of queue-building demand, for fast tests.

Every vehicle uses the paper's vehicle limits (max speed 60 mph, accel 3.3 ft/s^2, decel 15 ft/s^2); yellow phases
last 4 s. The output is reproducible: the same seed gives byte-identical files (the date/configuration header
comment SUMO writes is stripped). Run as::

    python -m sb3_maddpg.envs.generate paper-standin --out envs/paper-standin --seed 0
    python -m sb3_maddpg.envs.generate tiny --out envs/tiny --seed 0
"""

from __future__ import annotations

import argparse
import bisect
import math
import os
import random
import re
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import sumo
import sumolib
import yaml

from sb3_maddpg.envs.sumo import sumo_binary

# --- paper constants (imperial units from the paper, converted to SI) -----------------------------------------------
MPH = 0.44704  # m/s per mile/h
FT = 0.3048  # m per foot
PAPER_MAX_SPEED = round(60 * MPH, 2)  # 26.82 m/s
PAPER_ACCEL = round(3.3 * FT, 3)  # 1.006 m/s^2
PAPER_DECEL = round(15 * FT, 3)  # 4.572 m/s^2
YELLOW_TIME = 4  # s
LEFT_GREEN_TIME = 10  # s, protected left-turn phases netconvert builds for multi-lane approaches
VTYPE_ID = "paper_car"

SCENARIOS = ("paper-standin", "tiny")
NET_FILE = "net.net.xml"
ROUTE_FILE = "routes.rou.xml"
PARAMS_FILE = "params.yml"
CONFIG_FILE = "scenario.sumocfg"

_HEADER_RE = re.compile(r"<!-- generated on .*?-->\n*", re.DOTALL)

# --- paper stand-in geometry -----------------------------------------------------------------------------------------
# Signalized intersections (id -> x, y in metres). Irregular spacing on purpose so that link lengths differ.
_STANDIN_TLS: dict[str, tuple[float, float]] = {
    "A": (0.0, 0.0),
    "B": (310.0, 25.0),
    "C": (640.0, -15.0),
    "D": (1020.0, 5.0),
    "E": (1290.0, 35.0),
    "F": (290.0, 440.0),
    "G": (665.0, 405.0),
    "H": (1265.0, 470.0),
}
# Fringe (origin/destination) nodes: id -> (x, y, demand weight).
_STANDIN_FRINGE: dict[str, tuple[float, float, float]] = {
    "wA": (-380.0, 10.0, 3.0),
    "nA": (-20.0, 300.0, 1.0),
    "sA": (15.0, -330.0, 1.0),
    "sC": (655.0, -360.0, 2.0),
    "sD": (1000.0, -280.0, 1.0),
    "eE": (1680.0, 50.0, 3.0),
    "sE": (1310.0, -300.0, 1.0),
    "wF": (-60.0, 470.0, 1.0),
    "nG": (640.0, 760.0, 2.0),
    "nH": (1280.0, 800.0, 1.0),
}
# Road classes: (lanes, speed m/s, priority).
_ROAD_CLASSES: dict[str, tuple[int, float, int]] = {
    "arterial": (2, round(45 * MPH, 2), 3),
    "collector": (2, round(40 * MPH, 2), 2),
    "local": (1, round(35 * MPH, 2), 1),
}
# Undirected links (u, v, road class); each becomes one edge per direction.
_STANDIN_LINKS: tuple[tuple[str, str, str], ...] = (
    ("wA", "A", "arterial"),
    ("A", "B", "arterial"),
    ("B", "C", "arterial"),
    ("C", "D", "arterial"),
    ("D", "E", "arterial"),
    ("E", "eE", "arterial"),
    ("sC", "C", "collector"),
    ("C", "G", "collector"),
    ("G", "nG", "collector"),
    ("nA", "A", "local"),
    ("sA", "A", "local"),
    ("B", "F", "local"),
    ("wF", "F", "local"),
    ("F", "G", "local"),
    ("G", "H", "local"),
    ("sD", "D", "local"),
    ("sE", "E", "local"),
    ("E", "H", "local"),
    ("H", "nH", "local"),
)
# Directed edges with a lane count different from their road class (extra approach lanes).
_STANDIN_LANE_OVERRIDES: dict[str, int] = {"wA_A": 3, "eE_E": 3, "sC_C": 3, "B_C": 3, "D_C": 3}

STANDIN_DEFAULTS: dict[str, Any] = {
    "peak_veh_per_hour": 2300.0,  # 0-1800 s, PM peak
    "recovery_veh_per_hour": 1100.0,  # 1800-3600 s, congestion recovery
    "period_s": 1800.0,
    "green_time_s": 31,
}
TINY_DEFAULTS: dict[str, Any] = {
    "grid_number": 2,
    "grid_length_m": 150.0,
    "attach_length_m": 150.0,
    "veh_per_hour": 1500.0,
    "end_s": 300.0,
    "green_time_s": 31,
}


# --- SUMO helpers ----------------------------------------------------------------------------------------------------
def sumo_version() -> str:
    """Version string of the SUMO installation used to build the networks (e.g. ``1.28.0``)."""
    out = subprocess.run([sumo_binary("netconvert"), "--version"], capture_output=True, text=True, check=True).stdout
    match = re.search(r"(\d+\.\d+\.\d+)", out)
    return match.group(1) if match else "unknown"


def _run(cmd: Sequence[str]) -> None:
    env = dict(os.environ, SUMO_HOME=str(sumo.SUMO_HOME))
    proc = subprocess.run(list(cmd), capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")


def strip_header(path: Path, count: int = 1) -> None:
    """Remove SUMO's ``<!-- generated on DATE ... -->`` headers (date and absolute paths) for reproducible files.

    :param path: the file SUMO's tool wrote
    :param count: how many headers to remove (randomTrips' route file has its own and duarouter's)
    """
    text = path.read_text(encoding="utf-8")
    path.write_text(_HEADER_RE.sub("", text, count=count), encoding="utf-8")


def _netbuild_options(green_time: int) -> list[str]:
    return [
        "--no-turnarounds",
        "--tls.default-type",
        "static",
        "--tls.yellow.time",
        str(YELLOW_TIME),
        "--tls.green.time",
        str(green_time),
        "--tls.left-green.time",
        str(LEFT_GREEN_TIME),
        "--no-warnings",
    ]


# --- demand ----------------------------------------------------------------------------------------------------------
def _fringe_edges(net: Any) -> tuple[list[Any], list[Any]]:
    """Source edges (leaving a dead-end node) and sink edges (entering one), sorted by id."""
    sources, sinks = [], []
    for edge in net.getEdges():
        if edge.getFunction() == "internal":
            continue
        if edge.getFromNode().getType() == "dead_end":
            sources.append(edge)
        if edge.getToNode().getType() == "dead_end":
            sinks.append(edge)
    return sorted(sources, key=lambda e: e.getID()), sorted(sinks, key=lambda e: e.getID())


def _od_routes(net_path: Path, weights: dict[str, float] | None = None) -> list[tuple[str, list[str], float]]:
    """All origin-destination routes between fringe nodes, with their demand weights.

    :param net_path: SUMO network file.
    :param weights: demand weight per fringe node id (default 1 for every fringe node).
    :return: ``(route_id, edge ids, weight)`` sorted by route id; routes are the fastest paths in the empty network.
    """
    net = sumolib.net.readNet(str(net_path))
    sources, sinks = _fringe_edges(net)
    routes = []
    for src in sources:
        o = src.getFromNode().getID()
        for dst in sinks:
            d = dst.getToNode().getID()
            if o == d:
                continue
            path, _cost = net.getFastestPath(src, dst, vClass="passenger")
            if not path:
                continue
            w = (weights or {}).get(o, 1.0) * (weights or {}).get(d, 1.0)
            routes.append((f"{o}_to_{d}", [e.getID() for e in path], w))
    return sorted(routes, key=lambda r: r[0])


def _departures(rng: random.Random, periods: Sequence[tuple[float, float, float]]) -> list[float]:
    """Poisson departure times (rounded to 0.1 s) for piecewise-constant rates.

    :param rng: random generator.
    :param periods: ``(begin_s, end_s, vehicles_per_hour)`` triples.
    """
    times: list[float] = []
    for begin, end, rate in periods:
        lam = rate / 3600.0
        t = begin
        while True:
            t += -math.log(1.0 - rng.random()) / lam
            if t >= end:
                break
            times.append(round(t, 1))
    return sorted(times)


def write_routes(
    path: Path,
    routes: Sequence[tuple[str, list[str], float]],
    periods: Sequence[tuple[float, float, float]],
    seed: int,
) -> int:
    """Write a route file with the paper's vType, one ``<route>`` per OD pair and Poisson-distributed vehicles.

    :param path: output ``.rou.xml`` file.
    :param routes: ``(route_id, edge ids, weight)``; each vehicle picks a route with probability proportional to weight.
    :param periods: ``(begin_s, end_s, vehicles_per_hour)`` demand periods.
    :param seed: seed of the departure times and route choices.
    :return: the number of vehicles written.
    """
    rng = random.Random(seed)
    cum: list[float] = []
    total = 0.0
    for _rid, _edges, w in routes:
        total += w
        cum.append(total)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">',
        f"    <!-- paper vehicle limits: 60 mph, accel 3.3 ft/s^2, decel 15 ft/s^2; seed {seed} -->",
        f'    <vType id="{VTYPE_ID}" vClass="passenger" maxSpeed="{PAPER_MAX_SPEED}" accel="{PAPER_ACCEL}" '
        f'decel="{PAPER_DECEL}" length="5.0" minGap="2.5" sigma="0.5"/>',
    ]
    lines += [f'    <route id="{rid}" edges="{" ".join(edges)}"/>' for rid, edges, _w in routes]
    departs = _departures(rng, periods)
    for i, t in enumerate(departs):
        rid = routes[min(bisect.bisect_right(cum, rng.random() * total), len(routes) - 1)][0]
        lines.append(
            f'    <vehicle id="v{i}" type="{VTYPE_ID}" route="{rid}" depart="{t:.1f}" departLane="best" departSpeed="max"/>'
        )
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return len(departs)


def _write_sumocfg(path: Path, end: float) -> None:
    path.write_text(
        "\n".join(
            [
                '<?xml version="1.0" encoding="UTF-8"?>',
                "<configuration>",
                "    <input>",
                f'        <net-file value="{NET_FILE}"/>',
                f'        <route-files value="{ROUTE_FILE}"/>',
                "    </input>",
                "    <time>",
                '        <begin value="0"/>',
                f'        <end value="{end:g}"/>',
                '        <step-length value="1"/>',
                "    </time>",
                "</configuration>",
                "",
            ]
        ),
        encoding="utf-8",
    )


def _write_params(path: Path, params: dict[str, Any]) -> None:
    path.write_text(yaml.safe_dump(params, sort_keys=False, default_flow_style=False), encoding="utf-8")


def _result(out: Path) -> dict[str, Path]:
    return {
        "net": out / NET_FILE,
        "routes": out / ROUTE_FILE,
        "config": out / CONFIG_FILE,
        "params": out / PARAMS_FILE,
    }


# --- paper stand-in --------------------------------------------------------------------------------------------------
def _write_plain_standin(nod: Path, edg: Path, rng: random.Random, jitter: float) -> None:
    """Write the nodes/edges plain XML of the stand-in network, node positions jittered by up to ``jitter`` metres."""

    def pos(x: float, y: float) -> tuple[float, float]:
        return x + rng.uniform(-jitter, jitter), y + rng.uniform(-jitter, jitter)

    node_lines = ["<nodes>"]
    for nid, (x, y) in _STANDIN_TLS.items():
        px, py = pos(x, y)
        node_lines.append(f'    <node id="{nid}" x="{px:.2f}" y="{py:.2f}" type="traffic_light" tl="{nid}"/>')
    for nid, (x, y, _w) in _STANDIN_FRINGE.items():
        px, py = pos(x, y)
        node_lines.append(f'    <node id="{nid}" x="{px:.2f}" y="{py:.2f}" type="priority"/>')
    node_lines.append("</nodes>")
    nod.write_text("\n".join(node_lines) + "\n", encoding="utf-8")

    edge_lines = ["<edges>"]
    for u, v, cls in _STANDIN_LINKS:
        lanes, speed, prio = _ROAD_CLASSES[cls]
        for a, b in ((u, v), (v, u)):
            eid = f"{a}_{b}"
            n = _STANDIN_LANE_OVERRIDES.get(eid, lanes)
            edge_lines.append(
                f'    <edge id="{eid}" from="{a}" to="{b}" numLanes="{n}" speed="{speed}" priority="{prio}" type="{cls}"/>'
            )
    edge_lines.append("</edges>")
    edg.write_text("\n".join(edge_lines) + "\n", encoding="utf-8")


def generate_paper_standin(
    out_dir: str | os.PathLike[str],
    seed: int = 0,
    peak_veh_per_hour: float = STANDIN_DEFAULTS["peak_veh_per_hour"],
    recovery_veh_per_hour: float = STANDIN_DEFAULTS["recovery_veh_per_hour"],
) -> dict[str, Path]:
    """Generate the paper stand-in scenario (8 heterogeneous signalized intersections, 1 h of PM-peak demand).

    :param out_dir: output folder (created if missing); existing scenario files are overwritten.
    :param seed: seed of the node-position jitter and of the demand; the same seed gives byte-identical files.
    :param peak_veh_per_hour: network-wide vehicle generation rate in 0-1800 s (PM peak).
    :param recovery_veh_per_hour: network-wide vehicle generation rate in 1800-3600 s (congestion recovery).
    :return: paths of the written files, keys ``net``, ``routes``, ``config`` and ``params``.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = _result(out)
    rng = random.Random(seed)
    jitter = 15.0
    period = STANDIN_DEFAULTS["period_s"]
    green = STANDIN_DEFAULTS["green_time_s"]
    with tempfile.TemporaryDirectory() as tmp:
        nod, edg = Path(tmp) / "standin.nod.xml", Path(tmp) / "standin.edg.xml"
        _write_plain_standin(nod, edg, rng, jitter)
        _run(
            [
                sumo_binary("netconvert"),
                "--node-files",
                str(nod),
                "--edge-files",
                str(edg),
                "--output-file",
                str(files["net"]),
                "--seed",
                str(seed),
                *_netbuild_options(green),
            ]
        )
    strip_header(files["net"])
    weights = {nid: w for nid, (_x, _y, w) in _STANDIN_FRINGE.items()}
    routes = _od_routes(files["net"], weights)
    periods = [(0.0, period, peak_veh_per_hour), (period, 2 * period, recovery_veh_per_hour)]
    n_veh = write_routes(files["routes"], routes, periods, seed=seed + 1)
    _write_sumocfg(files["config"], 2 * period)
    _write_params(
        files["params"],
        {
            "scenario": "paper-standin",
            "generator": "sb3_maddpg.envs.generate.generate_paper_standin",
            "seed": seed,
            "sumo_version": sumo_version(),
            "network": {
                "tls": list(_STANDIN_TLS),
                "node_jitter_m": jitter,
                "road_classes": {k: {"lanes": v[0], "speed_mps": v[1], "priority": v[2]} for k, v in _ROAD_CLASSES.items()},
                "lane_overrides": dict(_STANDIN_LANE_OVERRIDES),
                "tls_green_time_s": green,
                "tls_yellow_time_s": YELLOW_TIME,
                "tls_left_green_time_s": LEFT_GREEN_TIME,
            },
            "demand": {
                "begin_s": 0.0,
                "end_s": 2 * period,
                "periods": [{"begin_s": b, "end_s": e, "veh_per_hour": r} for b, e, r in periods],
                "fringe_weights": weights,
                "n_routes": len(routes),
                "n_vehicles": n_veh,
            },
            "vtype": _vtype_params(),
        },
    )
    return files


def _vtype_params() -> dict[str, Any]:
    return {"id": VTYPE_ID, "max_speed_mps": PAPER_MAX_SPEED, "accel_mps2": PAPER_ACCEL, "decel_mps2": PAPER_DECEL}


# --- tiny ------------------------------------------------------------------------------------------------------------
def generate_tiny(
    out_dir: str | os.PathLike[str],
    seed: int = 0,
    veh_per_hour: float = TINY_DEFAULTS["veh_per_hour"],
) -> dict[str, Path]:
    """Generate the tiny test scenario: 2x2 grid of signalized 4-arm intersections, 300 s of demand.

    :param out_dir: output folder (created if missing); existing scenario files are overwritten.
    :param seed: seed of netgenerate and of the demand; the same seed gives byte-identical files.
    :param veh_per_hour: network-wide vehicle generation rate in 0-300 s.
    :return: paths of the written files, keys ``net``, ``routes``, ``config`` and ``params``.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = _result(out)
    p = TINY_DEFAULTS
    n = p["grid_number"]
    tls_ids = [f"{chr(ord('A') + i)}{j}" for i in range(n) for j in range(n)]  # netgenerate's grid node names
    _run(
        [
            sumo_binary("netgenerate"),
            "--grid",
            "--grid.number",
            str(n),
            "--grid.length",
            str(p["grid_length_m"]),
            "--grid.attach-length",
            str(p["attach_length_m"]),
            "--tls.set",
            ",".join(tls_ids),
            "--seed",
            str(seed),
            "--output-file",
            str(files["net"]),
            *_netbuild_options(p["green_time_s"]),
        ]
    )
    strip_header(files["net"])
    routes = _od_routes(files["net"])
    periods = [(0.0, p["end_s"], veh_per_hour)]
    n_veh = write_routes(files["routes"], routes, periods, seed=seed + 1)
    _write_sumocfg(files["config"], p["end_s"])
    _write_params(
        files["params"],
        {
            "scenario": "tiny",
            "generator": "sb3_maddpg.envs.generate.generate_tiny",
            "seed": seed,
            "sumo_version": sumo_version(),
            "network": {
                "grid_number": n,
                "grid_length_m": p["grid_length_m"],
                "attach_length_m": p["attach_length_m"],
                "tls": tls_ids,
                "tls_green_time_s": p["green_time_s"],
                "tls_yellow_time_s": YELLOW_TIME,
            },
            "demand": {
                "begin_s": 0.0,
                "end_s": p["end_s"],
                "periods": [{"begin_s": b, "end_s": e, "veh_per_hour": r} for b, e, r in periods],
                "n_routes": len(routes),
                "n_vehicles": n_veh,
            },
            "vtype": _vtype_params(),
        },
    )
    return files


GENERATORS = {"paper-standin": generate_paper_standin, "tiny": generate_tiny}


def generate(name: str, out_dir: str | os.PathLike[str], seed: int = 0) -> dict[str, Path]:
    """Generate a scenario by name.

    :param name: ``"paper-standin"`` or ``"tiny"``.
    :param out_dir: output folder.
    :param seed: generator seed.
    :return: paths of the written files.
    """
    if name not in GENERATORS:
        raise ValueError(f"unknown scenario {name!r}; choose from {SCENARIOS}")
    return GENERATORS[name](out_dir, seed=seed)


def main(argv: Sequence[str] | None = None) -> None:
    """Command line entry point: ``python -m sb3_maddpg.envs.generate [paper-standin|tiny] --out DIR --seed S``.

    :param argv: arguments (default ``sys.argv[1:]``).
    """
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenario", choices=SCENARIOS)
    parser.add_argument("--out", default=None, help="output folder (default: envs/<scenario>)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    out = args.out if args.out is not None else os.path.join("envs", args.scenario)
    for key, path in generate(args.scenario, out, seed=args.seed).items():
        print(f"{key}: {path}")


if __name__ == "__main__":
    main()
