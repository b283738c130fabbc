"""Tests of the scenario generators (real SUMO binaries, no mocks)."""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import sumolib
import yaml

from sb3_maddpg.envs import generate as gen

ENVS = Path(__file__).resolve().parents[1] / "envs"
SHIPPED = {"paper-standin": ENVS / "paper-standin", "tiny": ENVS / "tiny"}
FILES = (gen.NET_FILE, gen.ROUTE_FILE, gen.CONFIG_FILE, gen.PARAMS_FILE)


def _params(name: str) -> dict:
    return yaml.safe_load((SHIPPED[name] / gen.PARAMS_FILE).read_text(encoding="utf-8"))


def _green_phases(tls: sumolib.net.TLS) -> int:
    (program,) = tls.getPrograms().values()
    return sum(1 for p in program.getPhases() if "y" not in p.state and ("G" in p.state or "g" in p.state))


def _controlled_lanes(tls: sumolib.net.TLS) -> int:
    return len({conn[0].getID() for conn in tls.getConnections()})


def _arms(tls: sumolib.net.TLS) -> int:
    return len({conn[0].getEdge().getID() for conn in tls.getConnections()})


def _vehicles(routes: Path) -> list[ET.Element]:
    return list(ET.parse(routes).getroot().iter("vehicle"))


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_regenerate_is_identical_to_shipped(name: str, tmp_path: Path) -> None:
    params = _params(name)
    if params["sumo_version"] != gen.sumo_version():
        pytest.skip(f"shipped files were built with SUMO {params['sumo_version']}, installed is {gen.sumo_version()}")
    files = gen.generate(name, tmp_path / name, seed=params["seed"])
    assert {p.name for p in files.values()} == set(FILES)
    for fname in FILES:
        shipped = (SHIPPED[name] / fname).read_bytes()
        assert (tmp_path / name / fname).read_bytes() == shipped, f"{name}/{fname} differs from the shipped file"
        assert len(shipped) < 1_000_000
        assert b"generated on" not in shipped  # no date header


def test_other_seed_changes_files(tmp_path: Path) -> None:
    files = gen.generate_tiny(tmp_path, seed=1)
    assert files["routes"].read_bytes() != (SHIPPED["tiny"] / gen.ROUTE_FILE).read_bytes()


def test_paper_standin_network_is_heterogeneous() -> None:
    net = sumolib.net.readNet(str(SHIPPED["paper-standin"] / gen.NET_FILE), withPrograms=True)
    tls = net.getTrafficLights()
    assert len(tls) >= 6
    assert all(_green_phases(t) >= 2 for t in tls)
    assert len({_controlled_lanes(t) for t in tls}) > 1
    assert {_arms(t) for t in tls} == {3, 4}
    # every signalized junction is its own traffic light
    assert sorted(t.getID() for t in tls) == sorted(_params("paper-standin")["network"]["tls"])
    # unequal link lengths between intersections
    inner = [e.getLength() for e in net.getEdges() if e.getFromNode().getType() == e.getToNode().getType() == "traffic_light"]
    assert max(inner) - min(inner) > 50.0


def test_tiny_network() -> None:
    net = sumolib.net.readNet(str(SHIPPED["tiny"] / gen.NET_FILE), withPrograms=True)
    tls = net.getTrafficLights()
    assert len(tls) == 4
    assert all(_arms(t) == 4 and _green_phases(t) >= 2 for t in tls)


def test_paper_standin_demand_has_pm_peak() -> None:
    departs = [float(v.get("depart")) for v in _vehicles(SHIPPED["paper-standin"] / gen.ROUTE_FILE)]
    assert departs == sorted(departs)
    assert 0.0 <= min(departs) and max(departs) < 3600.0
    peak = sum(d < 1800.0 for d in departs)
    recovery = sum(d >= 1800.0 for d in departs)
    assert peak > recovery > 0


def test_tiny_demand_within_five_minutes() -> None:
    departs = [float(v.get("depart")) for v in _vehicles(SHIPPED["tiny"] / gen.ROUTE_FILE)]
    assert len(departs) > 50 and max(departs) < 300.0


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_vtype_has_paper_limits(name: str) -> None:
    root = ET.parse(SHIPPED[name] / gen.ROUTE_FILE).getroot()
    (vtype,) = root.iter("vType")
    assert float(vtype.get("maxSpeed")) == pytest.approx(60 * 0.44704, abs=0.01)
    assert float(vtype.get("accel")) == pytest.approx(3.3 * 0.3048, abs=0.001)
    assert float(vtype.get("decel")) == pytest.approx(15 * 0.3048, abs=0.001)
    assert {v.get("type") for v in root.iter("vehicle")} == {vtype.get("id")}


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_fixed_time_sumo_run_completes_most_trips(name: str, tmp_path: Path) -> None:
    tripinfo = tmp_path / "tripinfo.xml"
    cmd = [gen.sumo_binary("sumo"), "-c", str(SHIPPED[name] / gen.CONFIG_FILE), "--time-to-teleport", "-1"]
    cmd += ["--no-step-log", "--tripinfo-output", str(tripinfo)]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert "Error" not in proc.stderr
    completed = len(list(ET.parse(tripinfo).getroot().iter("tripinfo")))
    loaded = len(_vehicles(SHIPPED[name] / gen.ROUTE_FILE))
    assert completed >= (0.9 if name == "paper-standin" else 0.5) * loaded
