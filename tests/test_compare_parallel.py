"""`sb3-maddpg compare --jobs N` and `--ray`: the same results as the serial run's, a killed worker's row
marked and resumed, bad options as one-line errors (real SUMO, real training, the tiny scenario)."""

from __future__ import annotations

import builtins
import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sb3_maddpg import compare as cmp
from sb3_maddpg.cli import main
from sb3_maddpg.compare import pools

pytestmark = pytest.mark.usefixtures("no_sumo_left")

# A learner with a tiny budget beside a rule-based controller: 2 trainings and 4 evaluations.
CONTROLLERS = ["fixed", "maddpg"]
ARGS = ["--scenario", "tiny", "--algos", ",".join(CONTROLLERS), "--timesteps", "60", "--seeds", "0,1", "--no-progress"]
TABLES = ("results.csv", "results_long.csv")


def tables(out: Path) -> dict[str, str]:
    """The comparison's numbers: results.csv (means, std, intervals) and results_long.csv (every seed's value)."""
    return {name: (out / name).read_text() for name in TABLES}


@pytest.fixture(scope="module")
def serial(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The serial comparison (--jobs 1, today's run) the parallel ones must equal."""
    out = tmp_path_factory.mktemp("serial")
    assert main(["compare", *ARGS, "--out", str(out)]) == 0
    return out


def test_two_jobs_give_the_serial_results(serial: Path, tmp_path: Path) -> None:
    """Each task in a worker process of its own (torch on one thread there): the same seeds, the same numbers."""
    result = cmp.compare("tiny", CONTROLLERS, tmp_path, seeds=[0, 1], timesteps=60, progress=False, jobs=2)
    assert result["failed"] == []
    assert tables(tmp_path) == tables(serial)
    assert all((tmp_path / "models" / "maddpg" / f"seed{s}" / "model.zip").is_file() for s in (0, 1))


def test_a_local_ray_with_two_cpus_gives_the_serial_results(serial: Path, tmp_path: Path) -> None:
    """Seed 0 alone (each Ray worker is a fresh Python: seconds): every value as the serial run's seed 0."""
    pytest.importorskip("ray", reason="Ray is not installed (pip install 'sb3-maddpg[ray]'): --ray is not tested")
    result = cmp.compare("tiny", CONTROLLERS, tmp_path, seeds=[0], timesteps=60, progress=False, jobs=2, ray=True)
    assert result["failed"] == []
    with (tmp_path / "results_long.csv").open(newline="") as ours, (serial / "results_long.csv").open(newline="") as theirs:
        assert list(csv.DictReader(ours)) == [r for r in csv.DictReader(theirs) if r["seed"] == "0"]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="finds the processes through /proc")
def test_a_local_rays_tasks_run_at_the_callers_priority_and_a_killed_one_fails_alone() -> None:
    """Ray starts workers at nice 15: beside other work a comparison's tasks would starve; its local Ray does
    not. Each task runs in a fresh process forked by its Ray worker's server: one that dies fails alone and the
    worker goes on; a Ray worker killed mid-task (kill -9) fails its task and another takes its place; the
    pool's end leaves none of their processes."""
    pytest.importorskip("ray", reason="Ray is not installed (pip install 'sb3-maddpg[ray]'): --ray is not tested")
    with pools.ray_pool(None, 1) as (pool, n):
        assert n == 1 and pool.apply_async(os.nice, (0,)).get() == os.nice(0)
        with pytest.raises(pools.WorkerDied, match=r"died \(signal 6\) without a result"):
            pool.apply_async(os.abort).get()
        server = pool.apply_async(os.getppid).get()  # the same Ray worker's fork server: the worker was kept
        assert pool.apply_async(os.getppid).get() == server
        sleeping = pool.apply_async(time.sleep, (60,))
        time.sleep(1)
        os.kill(_parent(server), signal.SIGKILL)  # the Ray worker itself
        with pytest.raises(pools.WorkerDied, match="its Ray worker died"):
            sleeping.get()
        replaced = pool.apply_async(os.getppid).get()  # a new Ray worker with a fork server of its own
        assert replaced != server and _alive(replaced)
        pool.apply_async(time.sleep, (60,))
        time.sleep(1)
        left = [replaced, *_children(replaced)]
        assert len(left) == 2
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and any(map(_alive, left)):
        time.sleep(0.1)
    assert not any(map(_alive, left)), "a task's process or its fork server outlived the pool"


def _stat(pid: int) -> list[str]:
    """The fields of ``/proc/PID/stat`` after the command's name: the state, the parent, ..."""
    return Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()


def _parent(pid: int) -> int:
    """The parent process of ``pid`` (from /proc)."""
    return int(_stat(pid)[1])


def _alive(pid: int) -> bool:
    """Whether process ``pid`` runs (a zombie has ended)."""
    try:
        return _stat(pid)[0] not in "ZX"
    except OSError:
        return False


def _children(pid: int) -> list[int]:
    """The processes whose parent is ``pid`` (from /proc)."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                if _parent(int(entry.name)) == pid:
                    found.append(int(entry.name))
            except OSError:  # ended meanwhile
                continue
    return found


def _workers(pid: int) -> list[int]:
    """The compare's task workers: the fork server's children (the fork server: the child that has children)."""
    return [w for child in _children(pid) for w in _children(child)]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="finds the workers through /proc")
def test_a_killed_worker_marks_its_row_and_the_compare_resumes_to_the_serial_results(serial: Path, tmp_path: Path) -> None:
    """kill -9 of the worker of the first task (a training): its seed's row is marked failed, the other tasks
    finish, exit status 1; the same command again (here serially) trains it and gives the serial results."""
    out = tmp_path / "compare"
    command = [sys.executable, "-m", "sb3_maddpg.cli", "compare", *ARGS, "--jobs", "2", "--out", str(out)]
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=os.environ)
    deadline, workers = time.monotonic() + 120, []
    while not workers and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.05)
        workers = _workers(proc.pid)
    assert workers, "no worker process started"
    os.kill(min(workers), signal.SIGKILL)
    printed, _ = proc.communicate(timeout=300)
    assert proc.returncode == 1, printed
    failed = [line for line in printed.splitlines() if "failed:" in line]
    assert len(failed) == 2 and "train maddpg (seed " in failed[0] and "died (signal 9)" in failed[0], printed
    seed = failed[0].split("(seed ")[1][0]
    assert f"evaluate maddpg (seed {seed}) failed: its training failed" in failed[1]
    with (out / "results.csv").open(newline="") as f:
        rows = {r["controller"]: r for r in csv.DictReader(f)}
    assert rows["maddpg"]["status"] == f"failed on seed {seed}" and rows["fixed"]["status"] == "ok"
    assert not (out / "models" / "maddpg" / f"seed{seed}" / "model.zip").exists()
    assert main(["compare", "--out", str(out), "--no-progress"]) == 0  # resumed, serially
    assert tables(out) == tables(serial)


@pytest.mark.parametrize("jobs", ["0", "-2"])
def test_jobs_below_one_is_a_one_line_error(tmp_path: Path, capsys, jobs: str) -> None:
    out = tmp_path / "out"
    assert main(["compare", "--scenario", "tiny", "--algos", "fixed", "--out", str(out), "--jobs", jobs]) == 2
    err = capsys.readouterr().err
    assert err == f"sb3-maddpg: error: --jobs must be a positive number of worker processes, not {jobs}\n"
    assert not out.exists()


def test_ray_missing_or_unreachable_is_a_one_line_error(tmp_path: Path, capsys, monkeypatch: pytest.MonkeyPatch) -> None:
    argv = ["compare", "--scenario", "tiny", "--algos", "fixed", "--seeds", "0", "--no-progress"]
    if "ray" in sys.modules or _importable("ray"):
        assert main([*argv, "--out", str(tmp_path / "a"), "--ray", "127.0.0.1:1"]) == 2  # nothing listens on port 1
        err = capsys.readouterr().err
        assert err.startswith("sb3-maddpg: error: --ray 127.0.0.1:1: the Ray cluster cannot be reached (")
        assert err.count("\n") == 1
    real_import = builtins.__import__
    monkeypatch.delitem(sys.modules, "ray", raising=False)
    monkeypatch.setattr(
        builtins, "__import__", lambda name, *a, **kw: _no_ray(name) if name.startswith("ray") else real_import(name, *a, **kw)
    )
    assert main([*argv, "--out", str(tmp_path / "b"), "--ray"]) == 2
    assert capsys.readouterr().err == f"sb3-maddpg: error: {pools.RAY_MISSING}\n"


def _importable(name: str) -> bool:
    import importlib.util

    return importlib.util.find_spec(name) is not None


def _no_ray(name: str) -> None:
    raise ImportError(f"No module named {name!r}")


def test_a_failed_task_keeps_its_row_marked() -> None:
    """A failed seed is neither ok nor diverged: the row says which seeds failed; results_long.csv says failed."""
    good = {k: 1.0 for k, *_ in cmp.METRICS}
    failed = {"failed": "its worker process 123 died (signal 9) without a result"}
    rows = cmp.summarize({"a": {0: good, 1: failed}, "b": {0: failed}, "c": {0: None, 1: failed}})
    assert [r["status"] for r in rows] == ["failed on seed 1", "failed", "diverged on seed 0; failed on seed 1"]
    assert cmp.format_cell(rows[1], "delay", ".2f") == "failed" and rows[0]["n_seeds"] == 1
    long = cmp.long_rows({"a": {1: failed}}, "tiny")
    assert {r[-1] for r in long} == {"failed"}
