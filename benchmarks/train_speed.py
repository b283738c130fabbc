"""Wall time per episode of each learner's training with its shipped config, at the same budget, side by side.

Each learner trains with its config's entry for the scenario (validation included where the entry
has one) for the same number of network decisions, one after the other in one run, each in a fresh
``sb3-maddpg train`` process with the package's own thread choice (no ``OMP_NUM_THREADS``). The
script prints, per learner: the training's wall time per episode (validation apart), validation's
seconds and share of the run (what it cost the training: saving snapshots and waiting), decisions per
second, the whole run's wall time, its torch threads, and the ratio of MADDPG's whole run to IDQN's.
Before each run it waits for the load average to settle (``--settle``), so that each chooses its
threads as on an idle machine rather than counting the run before it as other work. MADDPG also trains
once without its entry's validation, so that what validation adds to the run, all told (its process
competes for the cores), is measured too. The issue's targets: at most 2.0 on cologne8 and grid4x4;
validation at most 10% of a run; cologne8's 30 episodes in 3 minutes; grid4x4's 100 in 25.

    python benchmarks/train_speed.py --scenario cologne8 --episodes 30
    python benchmarks/train_speed.py --scenario grid4x4 --episodes 5 --algos idqn,maddpg

``--repeats N`` runs the learners N rounds, one after another (each round in the same order), and
prints each figure's median; the ratios are taken within each round, where the runs are side by side,
and their medians printed with every round's.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from sb3_maddpg.algos import default_config_file
from sb3_maddpg.envs import episode_decisions
from sb3_maddpg.learning_curve import curve_totals
from sb3_maddpg.validation import validation_seconds


def without_validation(algo: str, scenario: str, out: Path) -> Path:
    """A copy of the learner's shipped config whose entry for ``scenario`` has no ``validation``.

    :param algo: the learner
    :param scenario: the catalogue scenario
    :param out: where the copy goes
    """
    data = yaml.safe_load(default_config_file(algo).read_text())
    for key in ("default", scenario, f"sb3_maddpg/{scenario}-v0"):  # an entry merges over the default's
        if isinstance(data.get(key), dict):
            data[key]["validation"] = None
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(yaml.safe_dump(data))
    return out


def settle(limit: float) -> None:
    """Wait until the 1-minute load average falls below half a core (at most ``limit`` seconds): the run
    before leaves its load there, and a training's ``threads: auto`` counts it as other work.

    :param limit: the most seconds to wait
    """
    deadline = time.monotonic() + limit
    while os.getloadavg()[0] >= 0.5 and time.monotonic() < deadline:
        time.sleep(5)


def timed_training(algo: str, scenario: str, decisions: int, out: Path, config: Path | None = None) -> dict[str, float]:
    """Train ``algo`` into ``out`` in a fresh process; its wall time, validation seconds and episodes.

    :param algo: the learner
    :param scenario: the catalogue scenario
    :param decisions: the budget in network decisions
    :param out: a fresh folder
    :param config: a hyperparameter file (default: the shipped one)
    """
    command = [sys.executable, "-m", "sb3_maddpg.cli", "train", "--algo", algo, "--scenario", scenario]
    command += ["--timesteps", str(decisions), "--out", str(out), "--no-progress"]
    command += ["-c", str(config)] if config is not None else []
    env = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}  # the package chooses its threads
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"{algo} failed ({done.returncode}): {done.stderr.strip()[-2000:]}")
    _, episodes = curve_totals(out)
    threads = yaml.safe_load((out / "config.yml").read_text()).get("threads")
    return {"wall": wall, "validation": validation_seconds(out), "episodes": episodes, "threads": threads}


def _figures(run: dict[str, float], decisions: int) -> list[float]:
    """One run's table row: training s/episode, validation s, validation %, decisions/s, run s."""
    training, validation = run["wall"] - run["validation"], run["validation"]
    return [training / max(run["episodes"], 1), validation, 100 * validation / run["wall"], decisions / training, run["wall"]]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="cologne8", help="catalogue scenario (default cologne8)")
    parser.add_argument("--algos", default="idqn,maddpg", help="comma-separated learners (default idqn,maddpg)")
    parser.add_argument("--episodes", type=int, default=30, help="every learner's budget in episodes (default 30)")
    parser.add_argument("--out", help="where the runs go (default: a temporary folder, removed after)")
    parser.add_argument("--no-plain", action="store_true", help="leave out MADDPG's run without validation")
    parser.add_argument(
        "--settle", type=float, default=240, help="most seconds to wait for the load to settle before each run (default 240)"
    )
    parser.add_argument(
        "--repeats", type=int, default=1, help="rounds of the runs, one after another; the table takes each figure's median"
    )
    args = parser.parse_args()
    if args.repeats < 1:
        parser.error(f"--repeats must be at least 1, got {args.repeats}")
    algos = [a.strip() for a in args.algos.split(",") if a.strip()]
    decisions = args.episodes * episode_decisions(args.scenario)
    plain = "maddpg" in algos and not args.no_plain  # what validation adds, all told (its process competes for the cores)
    names = [*algos, *(["maddpg-plain"] if plain else [])]
    rounds: list[dict[str, dict[str, float]]] = []
    with tempfile.TemporaryDirectory(prefix="train-speed-") as tmp:
        root = Path(args.out) if args.out else Path(tmp)
        root.mkdir(parents=True, exist_ok=True)
        config = without_validation("maddpg", args.scenario, root / "maddpg-plain.yml") if plain else None
        for round_ in range(args.repeats):
            results = {}
            for name in names:
                settle(args.settle)
                algo, given = ("maddpg", config) if name == "maddpg-plain" else (name, None)
                folder = root / (name if args.repeats == 1 else f"{name}-{round_}")
                results[name] = timed_training(algo, args.scenario, decisions, folder, given)
                done = results[name]
                print(f"{name}: {done['wall']:.1f} s, {done['threads']} threads", file=sys.stderr, flush=True)
            rounds.append(results)
    times = "" if args.repeats == 1 else f", {args.repeats} rounds (each figure the median of the rounds')"
    print(f"{args.scenario}: {args.episodes} episodes ({decisions} decisions) per learner, shipped configs", end="")
    print(f", one after another{times}")
    print(f"{'learner':<8} {'train s/ep':>10} {'valid. s':>9} {'valid. %':>9} {'decisions/s':>12} {'run s':>8} {'threads':>8}")
    for algo in algos:
        figures = np.median([_figures(r[algo], decisions) for r in rounds], axis=0)
        threads = "/".join(str(t) for t in sorted({r[algo]["threads"] for r in rounds}))
        print(
            f"{algo:<8} {figures[0]:>10.2f} {figures[1]:>9.1f} {figures[2]:>8.1f}% {figures[3]:>12.1f} {figures[4]:>8.1f} "
            f"{threads:>8}"
        )
    # The ratios of runs side by side in each round (the machine's speed drifts between rounds), then their medians.
    if plain:
        wall = float(np.median([r["maddpg-plain"]["wall"] for r in rounds]))
        print(f"maddpg without its validation: {wall:.1f} s")
        added = [100 * (r["maddpg"]["wall"] / r["maddpg-plain"]["wall"] - 1) for r in rounds]
        _print_ratio("validation adds to MADDPG's run (against its run without validation)", added, "{:.1f}%")
    if "maddpg" in algos and "idqn" in algos:
        ratio = [r["maddpg"]["wall"] / r["idqn"]["wall"] for r in rounds]
        _print_ratio("MADDPG / IDQN wall time (validation included)", ratio, "{:.2f}")


def _print_ratio(what: str, values: list[float], style: str) -> None:
    """Print a ratio's median over the rounds, and each round's when there are several."""
    rounds = f" (rounds: {', '.join(style.format(v) for v in values)})" if len(values) > 1 else ""
    print(f"{what}: {style.format(float(np.median(values)))}{rounds}")


if __name__ == "__main__":
    main()
