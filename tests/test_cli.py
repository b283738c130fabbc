"""The ``sb3-maddpg`` command line, in-process and as the installed console script."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import TINY_CFG, TINY_NET, TINY_ROUTES, add_vehicle, netgenerate, tiny_files

from sb3_maddpg.cli import main
from sb3_maddpg.envs import catalogue
from sb3_maddpg.envs.network import sha256
from sb3_maddpg.evaluation import evaluate
from tests.conftest import RESULT_KEYS

pytestmark = pytest.mark.usefixtures("no_sumo_left")

SCALARS = ("trips_completed", "delay_mean", "timeloss_mean", "duration_mean", "waiting_mean", "queue_mean", "teleports")


def _script() -> str:
    path = Path(sys.executable).parent / "sb3-maddpg"
    found = str(path) if path.exists() else shutil.which("sb3-maddpg")
    assert found, "the sb3-maddpg console script is not installed"
    return found


def _assert_one_line_error(stderr: str, match: str) -> None:
    assert "Traceback" not in stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    assert lines[0].startswith("sb3-maddpg: error: ") and match in lines[0], lines[0]


def test_scenarios_lists_the_catalogue(capsys) -> None:
    assert main(["scenarios"]) == 0
    out = capsys.readouterr().out
    rows = {line.split("│")[1].strip(): line for line in out.splitlines() if line.count("│") >= 5}
    assert set(catalogue()) <= set(rows)
    assert "2 2 2 2" in rows["tiny"] and "0-300" in rows["tiny"] and "resco" in rows["tiny"]
    assert "4 2 3 4 3 2 3 4" in rows["cologne8"] and "25200-28800" in rows["cologne8"]


def test_scenarios_remembers_the_counts_per_net_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert main(["scenarios"]) == 0
    first = capsys.readouterr().out
    cache = tmp_path / "sb3-maddpg" / "signals.json"
    counts = json.loads(cache.read_text())
    tiny = next(key for key in counts if key.startswith("tiny:"))
    assert counts[tiny] == [2, 2, 2, 2] and sha256(TINY_NET) in tiny  # keyed by the net file's bytes
    assert main(["scenarios"]) == 0 and capsys.readouterr().out == first  # answered from the cache
    cache.write_text("{ not json")  # a damaged cache is counted again
    assert main(["scenarios"]) == 0 and capsys.readouterr().out == first
    assert json.loads(cache.read_text()) == counts


def test_evaluate_writes_the_json(tmp_path: Path, capsys) -> None:
    out = tmp_path / "results" / "mp.json"
    assert main(["evaluate", "--scenario", "tiny", "--controller", "max-pressure", "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    result = json.loads(out.read_text())
    assert RESULT_KEYS <= set(result)
    assert (result["scenario"], result["controller"], result["seed"]) == ("tiny", "max-pressure", 0)
    expected = evaluate("max-pressure", "tiny", seed=0)
    assert {k: result[k] for k in SCALARS} == {k: expected[k] for k in SCALARS}
    assert [row["arrived"] for row in result["series"]] == [row["arrived"] for row in expected["series"]]
    assert "trips completed" in printed and str(result["trips_completed"]) in printed
    assert not list(out.parent.glob("*.tmp"))


def test_evaluate_own_files(tmp_path: Path) -> None:
    net, routes = tiny_files(tmp_path, name="mynet")
    out = tmp_path / "own.json"
    args = ["evaluate", "--net-file", str(net), "--route-file", str(routes), "--begin", "0", "--end", "120"]
    assert main([*args, "--controller", "fixed", "--seed", "3", "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    assert (result["scenario"], result["controller"], result["seed"]) == ("mynet", "fixed", 3)
    assert len(result["series"]) == 2
    same = evaluate("fixed", "tiny", seed=3, env_kwargs={"end": 120})  # the same files under another name
    assert {k: result[k] for k in SCALARS} == {k: same[k] for k in SCALARS}


def test_evaluate_sumocfg(tmp_path: Path) -> None:
    out = tmp_path / "cfg.json"
    assert main(["evaluate", "--sumocfg", str(TINY_CFG), "--controller", "max-pressure", "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    expected = evaluate("max-pressure", "tiny", seed=0, env_kwargs={"preset": "paper"})  # own files: the paper preset
    assert {k: result[k] for k in SCALARS} == {k: expected[k] for k in SCALARS}


def _one_green_phase(net: str) -> str:
    return net.replace('state="rrrGGgrrrGGg"', 'state="rrrrrrrrrrrr"').replace('state="rrryyyrrryyy"', 'state="rrrrrrrrrrrr"')


BAD = {
    "unknown scenario": (["--scenario", "tinyy"], "unknown scenario 'tinyy' (did you mean 'tiny'?)"),
    "no network": ([], "give --scenario NAME, or --net-file F --route-file F"),
    "no demand in the window": (["--scenario", "tiny", "--begin", "5000", "--end", "5600"], "no vehicle departs"),
    "empty window": (["--scenario", "tiny", "--begin", "300", "--end", "100"], "time window is empty"),
    "missing model": (["--scenario", "tiny", "--controller", "nosuch.zip"], "nosuch.zip"),
    "missing net file": (["--net-file", "{tmp}/none.net.xml", "--route-file", str(TINY_ROUTES)], "does not exist"),
    "truncated net": (["--net-file", "{truncated}", "--route-file", str(TINY_ROUTES)], "is not valid XML"),
    "one green phase": (["--net-file", "{one_green}", "--route-file", str(TINY_ROUTES)], "has 1 green phase"),
    "no traffic lights": (["--net-file", "{no_tls}", "--route-file", "{no_tls_routes}"], "has no traffic lights"),
    "unknown edge": (["--net-file", "{net}", "--route-file", "{bad_routes}"], "The edge 'NOPE'"),
}


def _bad_files(tmp_path: Path) -> dict[str, str]:
    net, _ = tiny_files(tmp_path)
    truncated, _ = tiny_files(tmp_path, net_edit=lambda t: t[: len(t) // 3], name="truncated")
    one_green, _ = tiny_files(tmp_path, net_edit=_one_green_phase, name="one_green")
    _, bad_routes = tiny_files(
        tmp_path, route_edit=lambda t: add_vehicle(t, '<vehicle id="x" depart="1"><route edges="NOPE"/></vehicle>'), name="bad"
    )
    no_tls = netgenerate(tmp_path)
    no_tls_routes = tmp_path / "grid.rou.xml"
    no_tls_routes.write_text('<routes><vehicle id="v" depart="0"><route edges="A0A1 A1B1"/></vehicle></routes>')
    return {
        "tmp": str(tmp_path),
        "net": str(net),
        "truncated": str(truncated),
        "one_green": str(one_green),
        "bad_routes": str(bad_routes),
        "no_tls": str(no_tls),
        "no_tls_routes": str(no_tls_routes),
    }


@pytest.mark.parametrize("case", list(BAD))
def test_bad_input_is_a_one_line_error(tmp_path: Path, capfd, case: str) -> None:
    args, match = BAD[case]
    files = _bad_files(tmp_path) if any("{" in a for a in args) else {}
    args = [a.format(**files) for a in args]
    if "--controller" not in args:
        args += ["--controller", "fixed"]
    assert main(["evaluate", *args]) == 2
    _assert_one_line_error(capfd.readouterr().err, match)


@pytest.mark.parametrize(
    "argv",
    [["evaluate", "--scenario", "tiny"], ["bogus"], ["evaluate", "--scenario", "tiny", "--controller", "x", "--seed", "a"]],
)
def test_usage_errors_exit_2(argv: list[str], capsys) -> None:
    with pytest.raises(SystemExit) as info:
        main(argv)
    assert info.value.code == 2
    assert "usage: sb3-maddpg" in capsys.readouterr().err


def test_console_script_evaluates(tmp_path: Path) -> None:
    out = tmp_path / "fixed.json"
    proc = subprocess.run(
        [_script(), "evaluate", "--scenario", "tiny", "--controller", "fixed", "--seed", "1", "--json", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    result = json.loads(out.read_text())
    assert RESULT_KEYS <= set(result) and (result["scenario"], result["controller"], result["seed"]) == ("tiny", "fixed", 1)
    assert result["trips_completed"] == evaluate("fixed", "tiny", seed=1)["trips_completed"]
    assert "average delay" in proc.stdout


@pytest.mark.parametrize("case", ["unknown scenario", "truncated net"])
def test_console_script_bad_input(tmp_path: Path, case: str) -> None:
    """A separate process: a malformed network must give the message, not a crash of SUMO (exit 2, not -11)."""
    args, match = BAD[case]
    args = [a.format(**_bad_files(tmp_path)) for a in args]
    proc = subprocess.run([_script(), "evaluate", *args, "--controller", "fixed"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    _assert_one_line_error(proc.stderr, match)


def test_json_path_that_is_a_directory_is_a_one_line_error(tmp_path: Path, capfd) -> None:
    folder = tmp_path / "results"
    folder.mkdir()
    assert main(["evaluate", "--scenario", "tiny", "--controller", "fixed", "--json", str(folder)]) == 2
    _assert_one_line_error(capfd.readouterr().err, str(folder))
    assert folder.is_dir() and not (tmp_path / "results.tmp").exists()
