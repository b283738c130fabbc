"""Network: which network, demand and lights an env runs, named once and passed down.

A network is named in one of three ways, everywhere (``make_env``, ``train``, ``evaluate``,
``compare`` and the CLI's ``--scenario`` / ``--net-file --route-file`` / ``--sumocfg``):

- a catalogue scenario (``Network("cologne8")``), optionally with other demand
  (``Network("cologne8", route_files=["tomorrow.rou.xml"])``: the scenario's preset, window and
  detection range kept, the demand replaced);
- your own files (``Network(net_file="my.net.xml", route_files=["my.rou.xml"])``);
- your ``.sumocfg`` (``Network(sumocfg="my.sumocfg")``; a ``route_files`` given beside it replaces its demand).

``tls_ids`` makes only those lights agents; the others run their own programs. A run records its
network (:meth:`Network.record`: the names above plus every file's path and SHA-256), so that a
later ``evaluate``, ``--resume`` or ``compare`` plays it again without file arguments and refuses a
file that has changed since (:meth:`Network.from_record`).
"""

from __future__ import annotations

import dataclasses
import hashlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.scenarios import Scenario, get_scenario, read_sumocfg, sumocfg_additionals

# make_env's arguments that name the network (the rest are env settings).
NETWORK_KEYS = ("net_file", "route_file", "sumocfg", "tls_ids")


def sha256(path: Path) -> str:
    """The SHA-256 of a file's bytes, as hex.

    :param path: the file
    """
    digest = hashlib.sha256()
    with path.open("rb") as file:
        for block in iter(lambda: file.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _paths(value: str | Path | Sequence[str | Path] | None) -> tuple[Path, ...]:
    if value is None:
        return ()
    if not isinstance(value, (str, Path, list, tuple)) or not all(isinstance(p, (str, Path)) for p in _items(value)):
        raise ScenarioError(f"route files must be paths (a string, or a list of them), got {value!r}")
    items = value.split(",") if isinstance(value, str) else [value] if isinstance(value, Path) else list(value)
    return tuple(Path(str(p).strip()).expanduser().resolve() for p in items if str(p).strip())


def _items(value: Any) -> list[Any]:
    return list(value) if isinstance(value, (list, tuple)) else [value]


def parse_tls_ids(value: str | Sequence[str] | None) -> tuple[str, ...] | None:
    """Traffic light ids from ``"A,B"`` or a sequence, sorted, without repeats; None: every light.

    :param value: the ids
    """
    if value is None:
        return None
    items = value.split(",") if isinstance(value, str) else list(value) if isinstance(value, (list, tuple)) else None
    if items is None or not all(isinstance(i, str) for i in items):
        raise ScenarioError(f"tls_ids must be traffic light ids (strings), got {value!r}")
    ids = tuple(sorted({i.strip() for i in items if i.strip()}))
    if not ids:
        raise ScenarioError(f"--tls {value!r} names no traffic light: give ids like A0,B1 (or leave it out for every light)")
    return ids


@dataclass(frozen=True)
class Network:
    """A network, its demand and the lights that are agents (see the module docstring).

    :param scenario: a catalogue scenario (``sb3-maddpg scenarios`` lists them)
    :param net_file: your network (.net.xml), with ``route_files``
    :param route_files: your demand; beside ``scenario`` or ``sumocfg``, it replaces theirs
    :param sumocfg: your SUMO configuration, naming network, demand and window
    :param tls_ids: the lights that are agents (default: all of them)
    """

    scenario: str | None = None
    net_file: Path | None = None
    route_files: tuple[Path, ...] = ()
    sumocfg: Path | None = None
    tls_ids: tuple[str, ...] | None = None
    #: the catalogue entry of ``scenario``, looked up once, when the Network is made (None for your files)
    entry: Scenario | None = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        for name in ("net_file", "sumocfg"):
            value = getattr(self, name)
            if value is not None and not isinstance(value, (str, Path)):
                raise ScenarioError(f"{name} must be a path, got {value!r}")
            object.__setattr__(self, name, Path(value).expanduser().resolve() if value else None)
        object.__setattr__(self, "route_files", _paths(self.route_files))
        object.__setattr__(self, "tls_ids", parse_tls_ids(self.tls_ids))
        named = [n for n, v in (("a scenario", self.scenario), ("net_file", self.net_file), ("sumocfg", self.sumocfg)) if v]
        if len(named) > 1:
            raise ScenarioError(
                f"give one network: {' and '.join(named)} were both given (a scenario or a sumocfg takes route_file "
                "alone to replace its demand)"
            )
        if not named:
            hint = "" if not self.route_files else " (route_file alone replaces the demand of a named network)"
            raise ScenarioError(f"give a scenario name, or your own net_file and route_file, or a sumocfg{hint}")
        if self.net_file is not None and not self.route_files:
            raise ScenarioError(f"net_file {self.net_file} needs its demand: give route_file too")
        if self.scenario is not None:
            object.__setattr__(self, "entry", get_scenario(self.scenario))  # an unknown name fails here, with a suggestion

    @classmethod
    def of(cls, value: str | Network | None, **files: Any) -> Network:
        """A Network from a scenario name or a Network, with file arguments as ``make_env`` takes them.

        :param value: a scenario name, a Network, or None (then ``files`` name the network)
        :param files: ``net_file``, ``route_file`` (or ``route_files``), ``sumocfg``, ``tls_ids``
        """
        routes = files.pop("route_file", None)
        routes = files.pop("route_files", None) if routes is None else routes
        if isinstance(value, Network):
            if files.get("net_file") or files.get("sumocfg"):
                raise ScenarioError("give either a Network or net_file/sumocfg, not both")
            network = value.with_demand(routes) if routes else value
            return network.with_tls(files["tls_ids"]) if files.get("tls_ids") is not None else network
        return cls(scenario=value, route_files=routes, **files)

    # -- derived networks -------------------------------------------------------------------------

    def with_demand(self, route_files: str | Path | Sequence[str | Path] | None) -> Network:
        """The same network and lights with other demand (None or empty: this one).

        :param route_files: the demand to play
        """
        routes = _paths(route_files)
        return dataclasses.replace(self, route_files=routes) if routes else self

    def with_tls(self, tls_ids: str | Sequence[str] | None) -> Network:
        """The same network and demand with other lights as agents (None: all).

        :param tls_ids: the agents' traffic light ids
        """
        return dataclasses.replace(self, tls_ids=parse_tls_ids(tls_ids))

    # -- what an env is built from ----------------------------------------------------------------

    @property
    def label(self) -> str:
        """The network's name in results and messages: the scenario, else the file's stem; with its demand if replaced."""
        if self.scenario is not None:
            base = self.scenario
        elif self.sumocfg is not None:  # with its folder: import-osm names every config scenario.sumocfg
            base = f"{self.sumocfg.parent.name}/{self.sumocfg.name.removesuffix('.sumocfg')}"
        else:
            base = self.net_file.name.removesuffix(".xml").removesuffix(".net")
        if self.route_files and self.net_file is None:
            base += f" (demand {', '.join(f'{p.parent.name}/{p.name}' for p in self.route_files)})"
        if self.tls_ids is not None:
            base += f" (lights {', '.join(self.tls_ids)})"
        return base

    def env_kwargs(self) -> dict[str, Any]:
        """The network's arguments of :func:`~sb3_maddpg.envs.make_env` beside ``scenario`` (:data:`NETWORK_KEYS`)."""
        kwargs: dict[str, Any] = {}
        if self.net_file is not None:
            kwargs["net_file"] = str(self.net_file)
        if self.sumocfg is not None:
            kwargs["sumocfg"] = str(self.sumocfg)
        if self.route_files:
            kwargs["route_file"] = [str(p) for p in self.route_files]
        if self.tls_ids is not None:
            kwargs["tls_ids"] = list(self.tls_ids)
        return kwargs

    def files(self) -> list[tuple[str, Path]]:
        """(role, path) of every file the network is read from: ``sumocfg``, ``net``, a sumocfg's
        ``additional`` files, then each ``route``."""
        if self.entry is not None:
            sc = self.entry
            return [("net", sc.net_file), *(("route", p) for p in (self.route_files or sc.route_files))]
        if self.sumocfg is not None:
            if not self.sumocfg.is_file():
                raise ScenarioError(f"SUMO configuration {self.sumocfg} does not exist or is not a file")
            net, routes, _, _ = read_sumocfg(self.sumocfg)
            found = [("sumocfg", self.sumocfg), ("net", net)]
            found += [("additional", p) for p in sumocfg_additionals(self.sumocfg)]  # programs or traffic of their own
            return [*found, *(("route", p) for p in (self.route_files or routes))]
        return [("net", self.net_file), *(("route", p) for p in self.route_files)]

    # -- records ----------------------------------------------------------------------------------

    def record(self) -> dict[str, Any]:
        """What a run folder keeps of its network: its names, and each file's role, path and SHA-256."""
        files = []
        for role, path in self.files():
            if not path.is_file():
                raise ScenarioError(f"the {role} file {path} does not exist or is not a file")
            files.append({"role": role, "path": str(path), "sha256": sha256(path)})
        return {
            "name": self.label,
            "scenario": self.scenario,
            "net_file": str(self.net_file) if self.net_file else None,
            "route_files": [str(p) for p in self.route_files],
            "sumocfg": str(self.sumocfg) if self.sumocfg else None,
            "tls_ids": list(self.tls_ids) if self.tls_ids is not None else None,
            "files": files,
        }

    @classmethod
    def from_record(cls, record: Mapping[str, Any], where: str, route_files: Any = None, demand_hint: str = "") -> Network:
        """The network a run recorded, after checking that none of its files changed.

        :param record: the run's :meth:`record`
        :param where: the file that holds the record (for messages)
        :param route_files: other demand to play on purpose (its route files are then not checked)
        :param demand_hint: what the message of a changed route file adds (how to play other demand, where one can)
        """
        entries = record.get("files", []) if isinstance(record, Mapping) else None
        if not isinstance(entries, list) or not all(isinstance(f, Mapping) for f in entries):
            raise ScenarioError(f"{where}: its network record is damaged (not a mapping with a list of files)")
        try:
            network = cls(
                scenario=record.get("scenario"),
                net_file=record.get("net_file"),
                route_files=record.get("route_files") or (),
                sumocfg=record.get("sumocfg"),
                tls_ids=record.get("tls_ids"),
            )
        except (TypeError, ValueError) as exc:
            raise ScenarioError(f"{where}: its network record cannot be used ({' '.join(str(exc).split())})") from None
        recorded = [f for f in entries if not (route_files and f.get("role") == "route")]
        now = [(role, path) for role, path in network.files() if not (route_files and role == "route")]
        if [f.get("role") for f in recorded] != [role for role, _ in now]:
            raise ScenarioError(f"{where} records other network files than the network has now: name the network again")
        for entry, (role, path) in zip(recorded, now):
            if not path.is_file():
                raise ScenarioError(
                    f"the {role} file {path} that {where} records is gone: restore it, or name the network again"
                )
            if sha256(path) != entry.get("sha256"):
                hint = demand_hint if role == "route" else ""
                raise ScenarioError(
                    f"the {role} file {path} changed since {where} recorded it (SHA-256 "
                    f"{str(entry.get('sha256'))[:12]}... then, {sha256(path)[:12]}... now): restore it{hint}"
                )
        return network.with_demand(route_files)

    @staticmethod
    def digests(record: Mapping[str, Any] | None) -> list[tuple[Any, Any]]:
        """(role, SHA-256) of each file of a record, with its agent lights: what makes two recorded networks the same.

        :param record: a :meth:`record` (None or a damaged one: no files)
        """
        if not isinstance(record, Mapping) or not isinstance(record.get("files"), list):
            return []
        files = [(f.get("role"), f.get("sha256")) for f in record["files"] if isinstance(f, Mapping)]
        return [*files, ("tls_ids", tuple(sorted(record.get("tls_ids") or ())))]
