"""A scenario folder from an OpenStreetMap extract: ``sb3-maddpg import-osm MAP.osm --out DIR``.

SUMO's own tools build it, from the ``eclipse-sumo`` wheel (no SUMO_HOME to set):

- ``DIR/network.net.xml``: ``netconvert`` with the settings of SUMO's OSM guide for signal control
  (:data:`NETCONVERT_OPTIONS`): the junctions OSM tags ``highway=traffic_signals`` get a light, signals
  mapped a few metres before a crossing are moved onto it (``--tls.guess-signals``), the lights of one
  junction cluster are joined into one (``--junctions.join``, ``--tls.join``), lights at junctions
  without conflicting streams are dropped (``--tls.discard-simple``), every light gets a static
  program (what the fixed-time baseline plays), and only roads for cars are kept.
- ``DIR/demand.rou.xml``: ``randomTrips.py`` trips between the map's edges, mostly from its fringe
  (``--fringe-factor``), one every ``period`` seconds from ``begin`` to ``end``, routed and checked by
  duarouter (``--validate``); the same seed gives the same demand.
- ``DIR/scenario.sumocfg``: names both files and the window, for ``--sumocfg DIR/scenario.sumocfg``.

Files are built in a temporary folder inside DIR and moved into place only when all three exist, so a
failed import leaves nothing half-written; files of an earlier import are replaced only with ``overwrite``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import sumo

from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.generate import strip_header
from sb3_maddpg.envs.sumo import sumo_binary

NET, DEMAND, CONFIG = "network.net.xml", "demand.rou.xml", "scenario.sumocfg"
NETCONVERT_OPTIONS = (
    "--geometry.remove",  # merge edges that only change shape (fewer, longer lanes)
    "--ramps.guess",
    "--junctions.join",  # one junction per intersection drawn as several nodes
    "--tls.guess-signals",  # signals drawn on the approaches, not the junction node
    "--tls.discard-simple",
    "--tls.join",  # one light per junction cluster
    "--tls.default-type",
    "static",
    "--keep-edges.by-vclass",
    "passenger",
    "--remove-edges.isolated",
    "--no-turnarounds",
)
TIMEOUT_S = 600


def _run(cmd: list[str], what: str, source: Path) -> None:
    data = Path(sumo.SUMO_HOME) / "data"
    env = dict(os.environ, SUMO_HOME=str(sumo.SUMO_HOME), PROJ_DATA=str(data / "proj"), PROJ_LIB=str(data / "proj"))
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise ScenarioError(f"{what} took over {TIMEOUT_S} s on {source}: cut the map to a smaller extract") from None
    if proc.returncode != 0:
        errors = [line.strip() for line in (proc.stderr + proc.stdout).splitlines() if "rror" in line]
        text = " ".join(" ".join(errors[:2] or (proc.stderr.strip().splitlines() or ["no message"])[-1:]).split())
        raise ScenarioError(f"{what} rejected {source}: {text}")


def _check_osm(path: Path) -> None:
    if not path.is_file():
        raise ScenarioError(f"OpenStreetMap file {path} does not exist or is not a file")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ScenarioError(f"OpenStreetMap file {path} is not valid XML ({exc}): export the extract again") from None
    if root.tag != "osm":
        raise ScenarioError(f"{path} has root element <{root.tag}>, not <osm>: is it an OpenStreetMap (.osm) extract?")
    if root.find("way") is None:
        raise ScenarioError(f"OpenStreetMap file {path} has no ways (streets): export an extract that holds roads")


def _write_sumocfg(path: Path, begin: float, end: float) -> None:
    root = ET.Element("configuration")
    inputs = ET.SubElement(root, "input")
    ET.SubElement(inputs, "net-file", value=NET)
    ET.SubElement(inputs, "route-files", value=DEMAND)
    time = ET.SubElement(root, "time")
    ET.SubElement(time, "begin", value=f"{begin:g}")
    ET.SubElement(time, "end", value=f"{end:g}")
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)


def import_osm(
    osm_file: str | Path,
    out_dir: str | Path,
    *,
    seed: int = 0,
    period: float = 2.0,
    begin: float = 0.0,
    end: float = 3600.0,
    overwrite: bool = False,
) -> dict[str, Any]:
    """Build a scenario folder (network, demand, .sumocfg) from an OpenStreetMap extract; return what it holds.

    :param osm_file: the ``.osm`` extract (e.g. exported from openstreetmap.org)
    :param out_dir: the scenario folder (created)
    :param seed: seed of the random demand
    :param period: seconds between two departures (the demand's intensity)
    :param begin: first departure and episode start (s)
    :param end: last departure and episode end (s)
    :param overwrite: replace the files of an earlier import in ``out_dir``
    """
    source, out = Path(osm_file).expanduser().resolve(), Path(out_dir).expanduser()
    if not (isinstance(period, (int, float)) and period > 0):
        raise ScenarioError(f"--period must be > 0 seconds between departures, got {period!r}")
    if not end > begin >= 0:
        raise ScenarioError(f"the demand's window is empty or negative: end={end:g} must be after begin={begin:g} >= 0")
    if not isinstance(seed, int) or seed < 0:
        raise ScenarioError(f"--seed must be an integer >= 0, got {seed!r}")
    if out.exists() and not out.is_dir():
        raise ScenarioError(f"--out {out} is a file: give a folder")
    taken = [name for name in (NET, DEMAND, CONFIG) if (out / name).exists()]
    if taken and not overwrite:
        raise ScenarioError(f"{out} already holds {', '.join(taken)} of an earlier import: use another --out, or --overwrite")
    _check_osm(source)
    created = not out.exists()
    out.mkdir(parents=True, exist_ok=True)
    try:
        lights, vehicles = _build(source, out, seed, period, begin, end)
    except BaseException:
        if created and not any(out.iterdir()):
            out.rmdir()  # a failed import leaves no folder it made
        raise
    return {"net": out / NET, "routes": out / DEMAND, "config": out / CONFIG, "lights": lights, "vehicles": vehicles}


def _build(source: Path, out: Path, seed: int, period: float, begin: float, end: float) -> tuple[list[str], int]:
    with tempfile.TemporaryDirectory(prefix=".import-osm-", dir=out) as tmp:
        work = Path(tmp)
        netconvert = [sumo_binary("netconvert"), "--osm-files", str(source), "-o", str(work / NET), *NETCONVERT_OPTIONS]
        _run([*netconvert, "--no-warnings"], "netconvert", source)
        strip_header(work / NET)  # the same map gives byte-identical files (a run records their SHA-256)
        lights = ET.parse(work / NET).getroot().findall("tlLogic")
        if not lights:
            raise ScenarioError(
                f"{source} has no signalized junction (no node tagged highway=traffic_signals that netconvert kept): "
                "nothing to control; export an extract with traffic lights"
            )
        random_trips = Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"
        trips = [sys.executable, str(random_trips), "-n", str(work / NET), "-o", str(work / "trips.xml")]
        trips += ["-r", str(work / DEMAND), "--seed", str(seed), "--period", f"{period:g}"]
        trips += ["-b", f"{begin:g}", "-e", f"{end:g}", "--validate", "--fringe-factor", "10", "--vehicle-class", "passenger"]
        trips += ["--prefix", "veh", "--remove-loops"]
        _run(trips, "randomTrips.py", source)
        strip_header(work / DEMAND, count=2)
        vehicles = len(ET.parse(work / DEMAND).getroot().findall("vehicle"))
        if vehicles == 0:
            raise ScenarioError(f"randomTrips.py found no route through {source}'s network: is it connected?")
        _write_sumocfg(work / CONFIG, begin, end)
        for name in (NET, DEMAND, CONFIG):
            shutil.move(work / name, out / name)  # same file system: a rename
    return sorted(tl.get("id") for tl in lights), vehicles
