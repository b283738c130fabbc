"""Shared fixtures and helpers of the SUMO environment tests (real SUMO, no mocks).

libsumo runs one simulation per process, so every env a test opens is closed by a fixture, and
``no_sumo_left`` fails a test that left a libsumo simulation or a SUMO subprocess running.
"""

from __future__ import annotations

import contextlib
import functools
import gc
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import sumo
import torch as th

from sb3_maddpg.common.threads import given_threads, pin_threads, usable_cores, use_free_cores
from sb3_maddpg.envs import JointTrafficEnv, TrafficSignalEnv, make_env, make_parallel_env
from sb3_maddpg.envs import sumo as sumo_module

# The keys every evaluation result (and its --json file) holds: DESIGN.md's CLI contract.
RESULT_KEYS = {
    "scenario",
    "controller",
    "seed",
    "trips_completed",
    "delay_mean",
    "timeloss_mean",
    "duration_mean",
    "waiting_mean",
    "queue_mean",
    "teleports",
    "series",
}


def pytest_configure(config: pytest.Config) -> None:
    """One temporary folder for the whole test session, made here and removed at its end.

    What the package caches (``sb3-maddpg scenarios``' counts) goes there, so the tests leave the user's
    ~/.cache alone; so do SB3's loggers (every ``learn()`` that names no folder makes one, ``SB3-<time>``,
    in the system's temporary folder: some 650 a run of the suite) and the temporary files of the processes
    the tests start (``TMPDIR``): those the interrupt tests kill leave theirs (multiprocessing's ``pymp-*``,
    an evaluation's outputs). Ray's sessions go to a folder of their own in the system's temporary folder,
    whose short path keeps Ray's socket paths within their 107 bytes. xdist's workers, and every process a
    test starts, inherit the variables; a worker makes none of its own.
    """
    if hasattr(config, "workerinput"):  # an xdist worker: its controller made them
        return
    root, ray = tempfile.mkdtemp(prefix="sb3_maddpg_test_"), tempfile.mkdtemp(prefix="ray")
    for folder in (root, ray):
        config.add_cleanup(functools.partial(shutil.rmtree, folder, ignore_errors=True))
    os.environ.update(
        XDG_CACHE_HOME=os.path.join(root, "cache"), SB3_LOGDIR=os.path.join(root, "sb3_logs"), TMPDIR=root, RAY_TMPDIR=ray
    )


ROOT = Path(__file__).resolve().parents[1]
TINY = ROOT / "envs" / "tiny"
TINY_NET = TINY / "net.net.xml"
TINY_ROUTES = TINY / "routes.rou.xml"
TINY_CFG = TINY / "scenario.sumocfg"
COLOGNE8_BEGIN = 25200
# A short window of the real Cologne demand keeps the 8-light network fast.
COLOGNE8_SHORT = {"end": COLOGNE8_BEGIN + 300}


def replace_once(text: str, old: str, new: str) -> str:
    """``text`` with the single occurrence of ``old`` replaced (fails if the shipped file changed)."""
    assert text.count(old) == 1, f"expected exactly one {old!r} in the file"
    return text.replace(old, new)


def tiny_files(
    tmp_path: Path,
    net_edit: Callable[[str], str] | None = None,
    route_edit: Callable[[str], str] | None = None,
    name: str = "net",
) -> tuple[Path, Path]:
    """Copies of the tiny scenario's network and demand in ``tmp_path``, optionally edited as text."""
    net_text, route_text = TINY_NET.read_text(), TINY_ROUTES.read_text()
    net, routes = tmp_path / f"{name}.net.xml", tmp_path / f"{name}.rou.xml"
    net.write_text(net_edit(net_text) if net_edit else net_text)
    routes.write_text(route_edit(route_text) if route_edit else route_text)
    return net, routes


def add_vehicle(route_text: str, xml: str) -> str:
    """A route file's text with one more element before ``</routes>``."""
    return replace_once(route_text, "</routes>", f"    {xml}\n</routes>")


# A vehicle over an edge the network lacks, due late: SUMO reads routes ahead in steps, so it
# rejects the vehicle mid-episode (in the step after t=204 s), not at start-up.
LATE_UNKNOWN_EDGE = '<vehicle id="late" depart="299"><route edges="bottom0A0 NOPE"/></vehicle>'


def rejected_mid_run_files(tmp_path: Path) -> tuple[Path, Path]:
    """The tiny scenario with a vehicle that SUMO rejects mid-episode (see ``LATE_UNKNOWN_EDGE``)."""
    return tiny_files(tmp_path, route_edit=lambda t: add_vehicle(t, LATE_UNKNOWN_EDGE))


def netgenerate(tmp_path: Path, *args: str) -> Path:
    """A network built by SUMO's netgenerate (``--grid --grid.number 2`` plus ``args``)."""
    out = tmp_path / "grid.net.xml"
    binary = Path(sumo.SUMO_HOME) / "bin" / "netgenerate"
    subprocess.run(
        [str(binary), "--grid", "--grid.number", "2", *args, "-o", str(out)], check=True, capture_output=True, timeout=60
    )
    return out


def sumo_children(parent: int | None = None) -> set[int]:
    """Process ids of the SUMO children (running or not yet reaped) of this process or of ``parent``, read from /proc."""
    me, found = parent or os.getpid(), set()
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            stat = (proc / "stat").read_text()
            cmdline = (proc / "cmdline").read_bytes().split(b"\0")[0].decode(errors="replace")
        except OSError:
            continue
        name = stat[stat.index("(") + 1 : stat.rindex(")")]
        ppid = int(stat[stat.rindex(")") + 2 :].split()[1])
        if ppid == me and (name.startswith("sumo") or Path(cmdline).name.startswith("sumo")):
            found.add(int(proc.name))
    return found


def cli_error(capsys: pytest.CaptureFixture[str]) -> str:
    """The one line ``sb3-maddpg: error: ...`` that the CLI wrote to stderr (failing on a traceback or more lines)."""
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("sb3-maddpg: error: "), err
    return lines[0]


def run_episode(env: JointTrafficEnv, policy: Callable[[np.ndarray], Any], seed: int = 0) -> list[tuple]:
    """Play one episode; return (obs, reward, info) after every step."""
    obs, _ = env.reset(seed=seed)
    history, done = [], False
    while not done:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        history.append((obs, reward, info))
        done = terminated or truncated
    return history


def pytest_xdist_auto_num_workers(config: pytest.Config) -> int:
    """``-n auto``: a worker per core this process may use (its CPU affinity within a container's CPU quota),
    not per core of the machine."""
    return usable_cores()


@pytest.fixture(autouse=True, scope="session")
def threads_from_free_cores() -> None:
    """The in-process trainings use the cores the machine leaves free, as the package's commands do (the
    suite on a busy machine runs at one-thread speed without OMP_NUM_THREADS). Under pytest-xdist the
    workers share the cores: each takes its share for good (``pin_threads``, which its subprocesses keep),
    as compare's workers do, rather than all reading the same idle load average at once."""
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    if workers > 1 and given_threads() is None:
        pin_threads(max(1, usable_cores() // workers))
    else:
        use_free_cores()


@pytest.fixture(autouse=True, scope="session")
def ctrl_c_not_ignored() -> None:
    """The interrupt tests send SIGINT to subprocesses, which inherit an ignored SIGINT: a shell runs a
    background job (``bash .ci/run &``) with SIGINT ignored, and a Python handler here is reset to the
    default, Ctrl-C's, in a child."""
    if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture
def no_sumo_left() -> Iterator[None]:
    """Fail a test that leaves a libsumo simulation or a SUMO subprocess running.

    The SUMO test modules use it for every test: ``pytestmark = pytest.mark.usefixtures("no_sumo_left")``.
    """
    before = sumo_children()
    yield
    gc.collect()  # envs only referenced from cycles close in __del__
    active = sumo_module._active_libsumo
    if active is not None:
        active.close()  # keep the following tests working
        pytest.fail(f"the test left the libsumo simulation {active.name!r} running")
    left = sumo_children() - before
    if left:
        pytest.fail(f"the test left SUMO processes {sorted(left)} behind")


def _closing(factory: Callable[..., Any]) -> Iterator[Callable[..., Any]]:
    """Yield ``factory``, remembering what it built, and close all of it afterwards."""
    envs: list[Any] = []

    def _open(*args: Any, **kwargs: Any) -> Any:
        envs.append(factory(*args, **kwargs))
        return envs[-1]

    yield _open
    for env in envs:
        env.close()


@pytest.fixture
def open_env() -> Iterator[Callable[..., JointTrafficEnv]]:
    """``open_env(scenario, **kwargs)``: make_env whose envs are all closed after the test."""
    yield from _closing(make_env)


@pytest.fixture
def open_parallel() -> Iterator[Callable[..., TrafficSignalEnv]]:
    """``open_parallel(scenario, **kwargs)``: make_parallel_env whose envs are closed after the test."""
    yield from _closing(make_parallel_env)


@pytest.fixture
def tiny_env() -> Iterator[JointTrafficEnv]:
    """The tiny scenario's joint env under the paper preset (1 s decisions, 4 s yellow, 5 s min green;
    the scenario's own default is resco's)."""
    env = make_env("tiny", preset="paper")
    yield env
    env.close()


@contextlib.contextmanager
def torch_on_one_thread() -> Iterator[None]:
    """Torch on one thread, as the training subprocesses (OMP_NUM_THREADS=1, which train()'s thread choice keeps)."""
    threads, given = th.get_num_threads(), os.environ.get("OMP_NUM_THREADS")
    os.environ["OMP_NUM_THREADS"] = "1"
    th.set_num_threads(1)
    try:
        yield
    finally:
        th.set_num_threads(threads)
        if given is None:
            del os.environ["OMP_NUM_THREADS"]
        else:
            os.environ["OMP_NUM_THREADS"] = given


def die_in_worker(*args: Any) -> None:
    """A validation worker's task that kills its own process (importable by the worker: tests/ is on its path)."""
    os.kill(os.getpid(), 9)


def fail_in_worker(*args: Any) -> None:
    """A validation worker's task that raises (a bug, not a SUMO failure)."""
    raise ValueError("a bug in the worker (test)")


@pytest.fixture
def restore_threads() -> Iterator[None]:
    """Torch's thread count restored after the test."""
    threads = th.get_num_threads()
    yield
    th.set_num_threads(threads)


@pytest.fixture
def auto_threads_on_an_idle_machine(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """``threads="auto"`` as on an idle machine (no ``OMP_NUM_THREADS``, no other load); torch's count restored after."""
    from sb3_maddpg.common import threads as threads_module

    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    monkeypatch.setattr(threads_module._WATCH, "others", lambda: 0.0)
    threads = th.get_num_threads()
    yield
    th.set_num_threads(threads)


@pytest.fixture
def one_thread() -> Iterator[None]:
    """:func:`torch_on_one_thread` for a test."""
    with torch_on_one_thread():
        yield


class Interrupted(Exception):
    """Stands for a kill right after a checkpoint was written."""


@contextlib.contextmanager
def killed_at_the_second_checkpoint(monkeypatch: pytest.MonkeyPatch) -> Iterator[list[Path]]:
    """A training that saves its first checkpoint and is killed (:class:`Interrupted`) as it would save the
    second; yields the folders of the checkpoints saved (the first)."""
    from sb3_maddpg import checkpoint

    save, saved = checkpoint.save_checkpoint, []

    def save_once_then_stop(*args: Any, **kwargs: Any) -> None:
        if saved:
            raise Interrupted
        saved.append(save(*args, **kwargs))

    with monkeypatch.context() as patch:
        patch.setattr(checkpoint, "save_checkpoint", save_once_then_stop)
        with pytest.raises(Interrupted):
            yield saved


def play_slowly_in_worker(candidate: str, network: Any, seeds: list[int], env_kwargs: Any) -> list[float]:
    """A validation worker's task that logs when it played which seeds into its run's ``parts.log`` and
    scores each seed by its number (the snapshot lies in a folder of the run)."""
    start = time.monotonic()
    time.sleep(3.0)
    with (Path(candidate).parent.parent / "parts.log").open("a") as log:
        log.write(json.dumps({"seeds": seeds, "start": start, "end": time.monotonic()}) + "\n")
    return [float(seed) for seed in seeds]


def die_for_seed_102_in_worker(candidate: str, network: Any, seeds: list[int], env_kwargs: Any) -> list[float]:
    """A validation worker's task that kills its own process for the part with seed 102, and scores the others' seeds
    by their number."""
    if 102 in seeds:
        os.kill(os.getpid(), 9)
    return [float(seed) for seed in seeds]
