"""Wall time of one comparison run serially, with ``--jobs N`` and (Ray installed) with ``--ray``, side by side.

Each run is ``sb3-maddpg compare`` in a fresh process and a fresh folder (nothing reused), one after
another; the script prints the wall times, their ratios to the serial run's, and whether each run's
tables (results.csv, results_long.csv) are the serial run's, digit for digit. The issue's targets:
``--jobs 2`` at most 0.6 of ``--jobs 1`` on a 2-core machine, ``--ray`` (a local Ray of 2 CPUs) within
10% of ``--jobs 2``.

    python benchmarks/compare_scaling.py --scenario cologne8 --algos fixed,max-pressure,idqn,maddpg --seeds 0,1 --episodes 30
    python benchmarks/compare_scaling.py --scenario tiny --algos fixed,maddpg --seeds 0,1 --timesteps 60
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from sb3_maddpg.envs import episode_decisions
from sb3_maddpg.learning_curve import curve_totals
from sb3_maddpg.validation import validation_seconds

TABLES = ("results.csv", "results_long.csv")


def _machine_cpu() -> float:
    """CPU seconds the whole machine has spent busy (Linux's /proc/stat): the compare's workers are
    grandchildren (forked by a server) or Ray's processes, which no rusage of this process counts."""
    user, nice, system, _idle, _iowait, irq, softirq, steal = map(int, Path("/proc/stat").read_text().split()[1:9])
    return (user + nice + system + irq + softirq + steal) / os.sysconf("SC_CLK_TCK")


def timed_compare(out: Path, base: list[str], extra: list[str]) -> tuple[float, float]:
    """Run ``sb3-maddpg compare`` into ``out``; its wall time and CPU time in seconds (exits on a failed run).

    :param out: a fresh folder
    :param base: the comparison's options
    :param extra: ``--jobs N`` or ``--ray``
    """
    command = [sys.executable, "-m", "sb3_maddpg.cli", "compare", *base, *extra, "--out", str(out), "--no-progress"]
    start, before = time.perf_counter(), _machine_cpu()
    done = subprocess.run(command, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    cpu = _machine_cpu() - before  # the machine's: run this on an otherwise idle machine
    if done.returncode != 0:
        sys.exit(f"{' '.join(extra) or 'serial'} failed ({done.returncode}): {done.stderr.strip() or done.stdout[-2000:]}")
    return seconds, cpu


def print_task_costs(out: Path, wall: float) -> None:
    """Each training's seconds in the serial run (its learning curve's last ``time_s``, validation
    included), and what the rest took (evaluations, start-up): the per-task costs a cluster plan needs.

    :param out: the serial comparison's folder
    :param wall: its wall time
    """
    trainings = 0.0
    for run in sorted((out / "models").glob("*/seed*")):
        seconds, _ = curve_totals(run)
        trainings += seconds
        print(f"    training {run.parent.name} {run.name}: {seconds:.1f} s ({validation_seconds(run):.1f} s of it validating)")
    print(f"    the rest (evaluations, start-up): {wall - trainings:.1f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="cologne8", help="catalogue scenario (default cologne8)")
    parser.add_argument("--algos", default="fixed,max-pressure,idqn,maddpg", help="the controllers (default: the issue's)")
    parser.add_argument("--seeds", default="0,1", help="seeds (default 0,1)")
    budget = parser.add_mutually_exclusive_group()
    budget.add_argument("--episodes", type=int, default=30, help="every learner's budget in episodes (default 30)")
    budget.add_argument("--timesteps", type=int, help="every learner's budget in network decisions (instead of --episodes)")
    parser.add_argument("--jobs", type=int, default=2, help="the parallel runs' jobs (default 2)")
    parser.add_argument("--no-ray", action="store_true", help="leave out the --ray run")
    parser.add_argument("--out", help="where the runs' folders go (default: a temporary folder, removed after)")
    args = parser.parse_args()

    timesteps = args.timesteps or args.episodes * episode_decisions(args.scenario)
    base = ["--scenario", args.scenario, "--algos", args.algos, "--seeds", args.seeds, "--timesteps", str(timesteps)]
    runs = {"--jobs 1": ["--jobs", "1"], f"--jobs {args.jobs}": ["--jobs", str(args.jobs)]}
    if not args.no_ray and importlib.util.find_spec("ray") is not None:
        runs[f"--ray (local, {args.jobs} CPUs)"] = ["--ray", "--jobs", str(args.jobs)]
    elif not args.no_ray:
        print("Ray is not installed (pip install 'sb3-maddpg[ray]'): no --ray run")

    with tempfile.TemporaryDirectory(prefix="compare_scaling_") as tmp:
        root = Path(args.out or tmp)
        print(f"{args.scenario}: {args.algos} x seeds {args.seeds}, {timesteps} timesteps per training; folders in {root}")
        seconds, tables = {}, {}
        for i, (name, extra) in enumerate(runs.items()):
            out = root / f"run{i}"
            if out.exists():
                sys.exit(f"{out} exists: give a fresh --out")
            seconds[name], cpu = timed_compare(out, base, extra)
            tables[name] = [(out / t).read_text() for t in TABLES]
            cores = cpu / seconds[name]
            print(f"  {name:<24} {seconds[name]:8.1f} s, {cores:.2f} of the machine's cores busy on average", flush=True)
            if i == 0:
                print_task_costs(out, seconds[name])

    serial, parallel = list(runs)[:2]
    print(f"\n{'run':<24} {'wall (s)':>9} {'vs --jobs 1':>12} {'vs ' + parallel:>12}  same tables as --jobs 1")
    for name, wall in seconds.items():
        same = "yes" if tables[name] == tables[serial] else "NO"
        print(f"{name:<24} {wall:9.1f} {wall / seconds[serial]:12.2f} {wall / seconds[parallel]:12.2f}  {same}")


if __name__ == "__main__":
    main()
