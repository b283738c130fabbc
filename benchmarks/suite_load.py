"""Wall time of the test suite beside other work: the README's test command with N busy processes beside it.

The issue's target: the suite under 15 minutes at a load of 4 on 2 cores. The other work here is ``--busy N``
processes that each keep one core busy (a Python loop, at the suite's own priority), so the load is the
suite's workers (one per usable core, and the processes they start) plus N. With ``--idle`` the suite also runs alone first,
and the script prints the ratio of the two runs, side by side in one run (the machine's speed drifts).
It prints each run's wall time and the 1-minute load average sampled every 10 s during it (mean, max), and
exits non-zero when a run's tests fail.

    python benchmarks/suite_load.py --busy 2 [--idle] [-- PYTEST_ARGS]
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def spin(parent: int) -> None:
    """Keep one core busy until killed or until the script is gone, however it ended.

    :param parent: the script's process id
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the script's to handle
    while os.getppid() == parent:
        for _ in range(1_000_000):
            pass


def timed_suite(pytest_args: list[str], busy: int) -> tuple[float, list[float], str, int]:
    """Run the suite with ``busy`` spinning processes beside it; its wall time, the load samples, its last line
    and pytest's exit status.

    :param pytest_args: extra pytest arguments
    :param busy: how many busy processes
    """
    spinners = [multiprocessing.Process(target=spin, args=(os.getpid(),), daemon=True) for _ in range(busy)]
    for process in spinners:
        process.start()
    loads: list[float] = []
    stop = threading.Event()

    def sample() -> None:
        while not stop.wait(10):
            loads.append(os.getloadavg()[0])

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    start = time.perf_counter()
    try:
        done = subprocess.run(
            [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *pytest_args],
            cwd=ROOT,
            capture_output=True,
            text=True,
        )
    finally:
        wall = time.perf_counter() - start
        stop.set()
        sampler.join()
        for process in spinners:
            process.kill()
            process.join()
    lines = done.stdout.strip().splitlines()
    return wall, loads, lines[-1] if lines else done.stderr.strip()[-500:], done.returncode


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--busy", type=int, default=2, help="busy processes beside the suite (default 2)")
    parser.add_argument("--idle", action="store_true", help="run the suite alone first, for the ratio")
    parser.add_argument("pytest_args", nargs="*", help="extra pytest arguments (after --)")
    args = parser.parse_args()
    if args.busy < 0:
        parser.error(f"--busy must be at least 0, got {args.busy}")
    if args.idle and args.busy == 0:
        parser.error("--idle runs the suite alone first: give --busy 1 or more for the run beside it")
    runs = [0, args.busy] if args.idle else [args.busy]
    walls: dict[int, float] = {}
    failed = False
    for busy in runs:
        wall, loads, last, status = timed_suite(args.pytest_args, busy)
        walls[busy], failed = wall, failed or status != 0
        load = f"load {sum(loads) / len(loads):.2f} mean, {max(loads):.2f} max" if loads else "no load samples"
        print(f"{busy} busy processes: {wall:.1f} s ({wall / 60:.1f} min), {load}: {last}", flush=True)
    if args.idle:
        print(f"beside {args.busy} busy processes / alone: {walls[args.busy] / walls[0]:.2f}")
    if failed:
        sys.exit("the suite failed: its times are not those of a passing run")


if __name__ == "__main__":
    main()
