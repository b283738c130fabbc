"""The scenario catalogue and the checks that SUMO input files get before SUMO sees them.

The catalogue is ``envs/scenarios.yml`` in the repository (installed as ``sb3_maddpg/scenarios``):
the RESCO networks are read from the files the installed sumo-rl package ships (located without
importing sumo_rl, whose import needs SUMO_HOME), the generated ones from their folders beside it.
"""

from __future__ import annotations

import difflib
import functools
import importlib.util
import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from sb3_maddpg.common.utils import data_dir
from sb3_maddpg.envs.errors import ScenarioError

# How long past the demand's last departure an episode may run (to let the network empty).
MAX_CLEARANCE_S = 3 * 3600
# Decision interval, yellow time and minimum green (s) of the two presets; scenarios may override.
PRESETS: dict[str, dict[str, int]] = {
    "paper": {"delta_time": 1, "yellow_time": 4, "min_green": 5},
    "resco": {"delta_time": 10, "yellow_time": 3, "min_green": 5},
}


@dataclass(frozen=True)
class Scenario:
    """A catalogue entry: a network, its demand and its time window.

    :param name: the scenario's name (``sb3_maddpg/<name>-v0`` is its gymnasium id)
    :param net_file: the SUMO network
    :param route_files: the demand
    :param begin: start of the episode (s of simulation time)
    :param end: end of the episode (s)
    :param preset: the default preset (``"paper"`` or ``"resco"``)
    :param description: one line for listings
    :param preset_overrides: per preset, settings that differ on this network (e.g. arterial4x4)
    """

    name: str
    net_file: Path
    route_files: tuple[Path, ...]
    begin: int
    end: int
    preset: str
    description: str = ""
    preset_overrides: dict[str, dict[str, Any]] = field(default_factory=dict)

    def env_kwargs(self, preset: str | None = None) -> dict[str, Any]:
        """Keyword arguments of TrafficSignalEnv for this scenario under a preset.

        :param preset: ``"paper"``, ``"resco"``, or None for the scenario's own default
        """
        preset = preset or self.preset
        return {
            "net_file": str(self.net_file),
            "route_file": [str(p) for p in self.route_files],
            "begin": self.begin,
            "end": self.end,
            "name": self.name,
            **preset_settings(preset),
            **self.preset_overrides.get(preset, {}),
        }

    def settings(self, preset: str | None = None) -> dict[str, Any]:
        """The env settings of :meth:`env_kwargs` without the files, and the preset (see :func:`catalogue_settings`).

        :param preset: ``"paper"``, ``"resco"``, or None for the scenario's own default
        """
        settings = {k: v for k, v in self.env_kwargs(preset).items() if k not in ("net_file", "route_file", "name")}
        return {"preset": preset or self.preset, **settings}


def catalogue_settings(name: str | None, preset: str | None = None) -> dict[str, Any]:
    """The env settings the catalogue gives a scenario under a preset, without its files: what a run
    relies on when its env_kwargs leave them out (train records them, so that a later change of the
    catalogue's defaults does not change how a saved model is evaluated).

    :param name: the catalogue scenario, or None (your own files: {})
    :param preset: ``"paper"``, ``"resco"``, or None for the scenario's own default
    """
    return get_scenario(name).settings(preset) if name is not None else {}


def trained_settings(
    env_kwargs: dict[str, Any],
    recorded: dict[str, Any] | None,
    trained_on: str | None,
    scenario: str | None,
    preset: str | None,
) -> dict[str, Any]:
    """The env settings to play a trained policy under: its run's env_kwargs over the catalogue settings
    the run recorded, which apply only on the scenario it was trained on and under its own preset.

    :param env_kwargs: the run's env_kwargs
    :param recorded: the run's :func:`catalogue_settings` (None for runs that did not record them)
    :param trained_on: the scenario the run trained on
    :param scenario: the scenario it is played on
    :param preset: the preset asked for at play time, if any
    """
    recorded = recorded or {}
    if scenario != trained_on or (preset is not None and preset != recorded.get("preset")):
        return dict(env_kwargs)
    return {**recorded, **env_kwargs}


def preset_settings(preset: str) -> dict[str, int]:
    """delta_time, yellow_time and min_green of a preset.

    :param preset: ``"paper"`` or ``"resco"``
    """
    if preset not in PRESETS:
        raise ScenarioError(f"unknown preset {preset!r}: use one of {', '.join(PRESETS)}")
    return dict(PRESETS[preset])


def _sumo_rl_nets() -> Path:
    spec = importlib.util.find_spec("sumo_rl")
    if spec is None or not spec.submodule_search_locations:
        raise ScenarioError("the RESCO networks come from the sumo-rl package, which is not installed: pip install sumo-rl")
    return Path(next(iter(spec.submodule_search_locations))) / "nets"


@functools.cache
def catalogue() -> dict[str, Scenario]:
    """All scenarios of the catalogue, by name."""
    root = data_dir("scenarios", "envs")
    entries = yaml.safe_load((root / "scenarios.yml").read_text())
    scenarios = {}
    for name, entry in entries.items():
        folder_spec = entry["folder"]
        if folder_spec.startswith("sumo-rl:"):
            folder = _sumo_rl_nets() / folder_spec.removeprefix("sumo-rl:")
        else:
            folder = root / folder_spec
        scenarios[name] = Scenario(
            name=name,
            net_file=folder / entry["net"],
            route_files=tuple(folder / r for r in entry["routes"]),
            begin=int(entry["begin"]),
            end=int(entry["end"]),
            preset=entry["preset"],
            description=entry.get("description", ""),
            preset_overrides=entry.get("presets", {}),
        )
    return scenarios


def get_scenario(name: str) -> Scenario:
    """Look up a scenario by name, with a suggestion when the name is misspelled.

    :param name: the scenario's name
    """
    scenarios = catalogue()
    if name not in scenarios:
        close = difflib.get_close_matches(name, scenarios, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ScenarioError(
            f"unknown scenario {name!r}{hint}; `sb3-maddpg scenarios` lists them: {', '.join(sorted(scenarios))}"
        )
    return scenarios[name]


def _parse_xml(path: Path, what: str) -> ET.Element:
    if not path.is_file():
        raise ScenarioError(f"{what} {path} does not exist or is not a file")
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ScenarioError(f"{what} {path} is not valid XML ({exc}): fix or regenerate the file") from None
    except OSError as exc:
        raise ScenarioError(f"{what} {path} cannot be read: {exc.strerror}") from None


def _time(value: str | None) -> float | None:
    try:
        return float(value) if value is not None else None
    except ValueError:  # "triggered", "now", ... : not a planned time
        return None


@functools.cache
def _read_demand(path: Path, mtime: float) -> tuple[tuple[tuple[str, str, float, float], ...], frozenset[str]]:
    """(tag, id, first, last planned departure) of each vehicle, trip, flow or person of a route file,
    and the edges its routes, trips and flows name."""
    root = _parse_xml(path, "route file")
    spans, edges = [], set()
    for el in root.iter():
        if el.tag in ("vehicle", "trip", "person", "personFlow", "container"):
            t = _time(el.get("depart"))
            if t is not None:
                spans.append((el.tag, el.get("id", ""), t, t))
        elif el.tag == "flow":
            begin, end = _time(el.get("begin", "0")), _time(el.get("end"))
            if begin is not None:
                spans.append((el.tag, el.get("id", ""), begin, end if end is not None else math.inf))
        if el.tag == "route":
            edges.update(el.get("edges", "").split())
        elif el.tag in ("vehicle", "trip", "flow"):
            edges.update(e for e in (el.get("from"), el.get("to"), *el.get("via", "").split()) if e)
    return tuple(spans), frozenset(edges)


def _departures(path: Path, mtime: float) -> tuple[tuple[str, str, float, float], ...]:
    return _read_demand(path, mtime)[0]


def route_departures(route_files: Sequence[Path]) -> list[tuple[str, str, float, float]]:
    """(tag, id, first, last planned departure) of everything in the route files (parsed once per file version).

    :param route_files: the demand files
    """
    return [s for p in route_files for s in _departures(p, p.stat().st_mtime if p.is_file() else 0.0)]


def planned_vehicles(route_files: Sequence[Path], begin: float, end: float) -> dict[str, float]:
    """Planned departure of every vehicle and trip due in [begin, end) (flows are not expanded).

    :param route_files: the demand files
    :param begin: start of the window (s)
    :param end: end of the window (s)
    """
    return {vid: t for tag, vid, t, _ in route_departures(route_files) if tag in ("vehicle", "trip") and begin <= t < end}


Route = tuple[str, ...] | str  # a route's edges, or the id of a route (or route distribution) named elsewhere


def _route_of(el: ET.Element) -> Route | None:
    """The route of a vehicle or trip element: its ``route=`` reference, its own ``<route>`` (a
    ``<routeDistribution>``'s first), or its ``from``/``via``/``to`` edges (a trip's route is SUMO's
    to choose: only these are known)."""
    if el.get("route"):
        return el.get("route")
    child = el.find("route")
    if child is None and (dist := el.find("routeDistribution")) is not None:
        child = dist.find("route")
    if child is not None:
        return child.get("refId") or tuple(child.get("edges", "").split())
    edges = (el.get("from"), *el.get("via", "").split(), el.get("to"))
    return tuple(e for e in edges if e) or None


@functools.cache
def _read_routes(path: Path, mtime: float) -> tuple[dict[str, Route], dict[str, Route]]:
    """The named routes (a distribution by its first route) and the route of each vehicle and trip of a route file."""
    root = _parse_xml(path, "route file")
    named: dict[str, Route] = {}
    vehicles: dict[str, Route] = {}
    for el in root:
        if el.tag == "route" and el.get("id"):
            named[el.get("id")] = tuple(el.get("edges", "").split())
        elif el.tag == "routeDistribution" and el.get("id") and (first := el.find("route")) is not None:
            named[el.get("id")] = first.get("refId") or tuple(first.get("edges", "").split())
            named.update({r.get("id"): tuple(r.get("edges", "").split()) for r in el.iter("route") if r.get("id")})
        elif el.tag in ("vehicle", "trip") and (route := _route_of(el)) is not None:
            vehicles[el.get("id", "")] = route
    return named, vehicles


def planned_routes(route_files: Sequence[Path]) -> dict[str, tuple[str, ...]]:
    """The edges of every vehicle and trip of the route files, as planned (flows are not expanded; a trip
    has only its from/via/to edges, SUMO routes it when it enters).

    :param route_files: the demand files
    """
    named: dict[str, Route] = {}
    vehicles: dict[str, Route] = {}
    for path in route_files:
        file_named, file_vehicles = _read_routes(path, path.stat().st_mtime if path.is_file() else 0.0)
        named.update(file_named)  # a route may be defined in another file than the vehicles that use it
        vehicles.update(file_vehicles)
    resolved = {}
    for vid, route in vehicles.items():
        for _ in range(3):  # a reference, to a distribution, to a route of it
            route = named.get(route, ()) if isinstance(route, str) else route
        resolved[vid] = route if isinstance(route, tuple) else ()
    return resolved


def check_sumo_files(net_file: Path, route_files: Sequence[Path], begin: float, end: float) -> None:
    """Check the network and demand before SUMO reads them.

    libsumo crashes the whole process on a malformed network file (segmentation fault) and says
    only "Process Error" on a missing one, so both are checked here first.

    :param net_file: the network
    :param route_files: the demand files
    :param begin: start of the episode (s)
    :param end: end of the episode (s)
    """
    if not end > begin:
        raise ScenarioError(f"the time window is empty: end={end} must be after begin={begin}")
    root = _parse_xml(net_file, "network file")
    if root.tag != "net":
        raise ScenarioError(f"network file {net_file} has root element <{root.tag}>, not <net>: is it a SUMO .net.xml?")
    if root.find("tlLogic") is None:
        raise ScenarioError(
            f"network {net_file} has no traffic lights (no <tlLogic>): nothing to control; build it with "
            "netconvert --tls.guess or pick a network with signals"
        )
    _check_demand_fits(root, net_file, route_files)
    departures = route_departures(route_files)
    last_departure = max((last for _, _, _, last in departures), default=begin)
    if end > max(last_departure, begin) + MAX_CLEARANCE_S:
        raise ScenarioError(
            f"end={end:.0f} s is more than {MAX_CLEARANCE_S // 3600} h past the demand's last departure "
            f"({last_departure:g} s): the episode would simulate an empty network for hours; choose an end "
            f"up to {max(last_departure, begin) + MAX_CLEARANCE_S:g}"
        )
    if not any(first < end and last >= begin for _, _, first, last in departures):
        files = ", ".join(str(p) for p in route_files)
        raise ScenarioError(
            f"no vehicle departs between begin={begin:g} and end={end:g} s in {files}: choose the time window of the "
            "demand (e.g. the Cologne networks run 25200-28800)"
        )


def _check_demand_fits(net: ET.Element, net_file: Path, route_files: Sequence[Path]) -> None:
    """Refuse a route file most of whose edges the network lacks: the demand of another network.

    A few unknown edges are left to SUMO, which rejects those vehicles with its own message.
    """
    known = {e.get("id") for e in net.iter("edge") if e.get("function") != "internal"}
    for path in route_files:
        edges = _read_demand(path, path.stat().st_mtime if path.is_file() else 0.0)[1]
        unknown = sorted(edges - known)
        if unknown and 2 * len(unknown) >= len(edges):
            shown = ", ".join(map(repr, unknown[:3])) + (", ..." if len(unknown) > 3 else "")
            raise ScenarioError(
                f"route file {path} names {len(unknown)} of its {len(edges)} edges that network {net_file} lacks "
                f"({shown}): is it the demand of another network?"
            )


def _sumocfg_value(root: ET.Element, *names: str) -> str | None:
    for name in names:
        el = root.find(f".//{name}")
        if el is not None and el.get("value"):
            return el.get("value")
    return None


def sumocfg_additionals(path: Path) -> tuple[Path, ...]:
    """The additional files (signal programs, detectors, further traffic, ...) a .sumocfg loads.

    :param path: the .sumocfg file
    """
    files = _sumocfg_value(_parse_xml(path, "SUMO configuration"), "additional-files", "a") or ""
    return tuple((path.parent / p.strip()).resolve() for p in files.split(",") if p.strip())


def read_sumocfg(path: Path) -> tuple[Path, tuple[Path, ...], float | None, float | None]:
    """The network, route files, begin and end named by a .sumocfg file.

    :param path: the .sumocfg file
    """
    root = _parse_xml(path, "SUMO configuration")

    def value(*names: str) -> str | None:
        return _sumocfg_value(root, *names)

    net = value("net-file", "n")
    if net is None:
        raise ScenarioError(f"SUMO configuration {path} names no <net-file>")
    routes = value("route-files", "r") or ""
    resolve = lambda p: (path.parent / p.strip()).resolve()  # noqa: E731 - paths are relative to the config
    return (
        resolve(net),
        tuple(resolve(r) for r in routes.split(",") if r.strip()),
        _time(value("begin", "b")),
        _time(value("end", "e")),
    )
