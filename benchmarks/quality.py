"""Control quality: MADDPG against our baselines and RESCO's published learners, one table.

For each scenario, runs (or resumes) ``sb3-maddpg compare`` with the default configurations into
``OUT/<scenario>`` and prints the average delay (s/veh, mean ± std over the seeds) of every
controller beside RESCO's published numbers (Ault & Sharon 2021, raw results; step 10 s, yellow 3 s)
and the issue's target for MADDPG, with the training time MADDPG took on this machine.

    python benchmarks/quality.py --scenarios cologne8 --out runs/quality
    python benchmarks/quality.py --scenarios cologne8,paper-standin,grid4x4,ingolstadt21 --out runs/quality

A scenario that is already complete in OUT is only re-tabulated, so the table can be rebuilt at no cost.
Learners whose configuration validates on held-out seeds (``validation``, configs/maddpg.yml's
cologne8 entry) are evaluated by their ``best_model.zip`` (``compare --load-best``); ``--final``
evaluates every learner's final ``model.zip`` instead.
``--export`` writes MADDPG's actors of every seed into the package's ``pretrained/<scenario>/``
(what ``--controller pretrained:maddpg`` plays), with the delays measured here.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

from sb3_maddpg import make_env
from sb3_maddpg.baselines.joint_dqn import MAX_JOINT_ACTIONS
from sb3_maddpg.compare import compare, format_cell
from sb3_maddpg.evaluation.pretrained import export_pretrained
from sb3_maddpg.learning_curve import curve_totals
from sb3_maddpg.validation import validation_seconds

# RESCO's repository numbers (DESIGN.md "Reference numbers"); average delay in s/veh.
RESCO = {
    "cologne8": {"fixed": 63.77, "max-pressure": 47.73, "IDQN": 22.06, "IPPO": 21.62},
    "ingolstadt21": {"fixed": 133.10, "max-pressure": 136.72, "IDQN": 59.64, "IPPO": 93.11},
    "grid4x4": {"max-pressure": 52.55, "IDQN": 32.95, "IPPO": 44.00},
}
# The target for MADDPG's mean delay (s/veh); the paper stand-in's target is an ordering.
TARGETS = {"cologne8": 21.0, "ingolstadt21": 59.0, "grid4x4": 32.5}
CONTROLLERS = ("fixed", "max-pressure", "dqn", "idqn", "ddpg", "maddpg")


def joint_dqn_fits(scenario: str) -> bool:
    """Whether the centralized DQN's joint action (the product of the lights' phase counts) is within its limit.

    :param scenario: the catalogue scenario
    """
    env = make_env(scenario)
    try:
        return int(np.prod(env.action_space.nvec, dtype=object)) <= MAX_JOINT_ACTIONS
    finally:
        env.close()


def training_minutes(out: Path, algo: str) -> list[float]:
    """Wall-clock training time of each seed of a learner (validation episodes excluded), from its run's files.

    :param out: the scenario's compare folder
    :param algo: the learner
    """
    minutes = []
    for run in sorted((out / "models" / algo).glob("seed*")):
        wall, episodes = curve_totals(run)
        if episodes:
            minutes.append((wall - validation_seconds(run)) / 60)
    return minutes


def verdict(scenario: str, rows: dict[str, dict]) -> str:
    """Whether MADDPG meets the scenario's target."""
    maddpg = rows.get("maddpg", {}).get("delay_mean", math.nan)
    if math.isnan(maddpg):
        return "no MADDPG result"
    if scenario in TARGETS:
        ours = [rows[c]["delay_mean"] for c in ("fixed", "max-pressure") if c in rows]
        met = maddpg <= TARGETS[scenario] and all(maddpg < d for d in ours)
        return f"target <= {TARGETS[scenario]} and below fixed/max-pressure: {'met' if met else 'not met'}"
    others = [c for c in ("fixed", "dqn", "ddpg") if c in rows]
    keys = (("delay_mean", min), ("queue_mean", min), ("trips_completed_mean", max))
    best = all(fn(rows[c][k] for c in [*others, "maddpg"]) == rows["maddpg"][k] for k, fn in keys)
    return f"MADDPG best of {', '.join(others)} on delay, queue and trips: {'yes' if best else 'no'}"


def export(out: Path, scenario: str, seeds: list[int]) -> Path:
    """Ship the actors of the MADDPG models the compare evaluated, with the delay each seed measured.

    :param out: the scenario's compare folder
    :param scenario: the catalogue scenario
    :param seeds: the training seeds to ship
    """
    evals = {s: out / "evals" / "maddpg" / f"seed{s}.json" for s in seeds}
    played = {s: json.loads(path.read_text()) for s, path in evals.items() if path.is_file()}
    models = {s: out / "models" / "maddpg" / f"seed{s}" / Path(p["model"]).name for s, p in played.items()}
    missing = [s for s in seeds if s not in models or not models[s].is_file()]
    if missing:
        raise SystemExit(f"cannot export {scenario}: MADDPG seed(s) {missing} have no model or evaluation (diverged?)")
    files = sorted({m.name for m in models.values()})
    seeds_text, played_files = ", ".join(map(str, seeds)), " or ".join(files)
    return export_pretrained(
        models,
        scenario,
        command=f"sb3-maddpg train --scenario {scenario} --seed S --out DIR (S in {seeds_text}), then DIR/{played_files}",
        model_file=files[0] if len(files) == 1 else files,
        delay_mean={s: played[s]["delay_mean"] for s in seeds},
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", default="cologne8", help="comma-separated catalogue scenarios")
    parser.add_argument("--seeds", default="0,1,2")
    parser.add_argument("--out", default="runs/quality", help="one compare folder per scenario in here (resumed)")
    parser.add_argument("--timesteps", type=int, help="every learner's budget (default: configs/maddpg.yml's)")
    parser.add_argument("--export", action="store_true", help="ship MADDPG's actors as pretrained:maddpg")
    parser.add_argument(
        "--final", action="store_true", help="evaluate the learners' final model.zip, not the validated best_model.zip"
    )
    args = parser.parse_args()
    console = Console()
    table = Table(title=f"average delay (s/veh), mean ± std over seeds {args.seeds}")
    for col in ("scenario", "controller", "ours", "RESCO"):
        table.add_column(col, justify="left" if col in ("scenario", "controller") else "right")
    notes = []
    for scenario in args.scenarios.split(","):
        controllers = [c for c in CONTROLLERS if c != "dqn" or joint_dqn_fits(scenario)]
        out = Path(args.out) / scenario
        result = compare(
            scenario, controllers, out, seeds=args.seeds, timesteps=args.timesteps, load_best=not args.final, console=console
        )
        rows = {row["controller"]: row for row in result["rows"]}
        for row in result["rows"]:
            published = RESCO.get(scenario, {}).get(row["controller"])
            table.add_row(
                scenario, row["controller"], format_cell(row, "delay", ".2f"), f"{published:.2f}" if published else ""
            )
        for name in ("IDQN", "IPPO"):
            if name in RESCO.get(scenario, {}):
                table.add_row(scenario, f"{name} (RESCO)", "", f"{RESCO[scenario][name]:.2f}")
        minutes = training_minutes(out, "maddpg")
        timing = f"{sum(minutes) / len(minutes):.1f} min per seed" if minutes else "n/a"
        budget = result["settings"]["timesteps"]
        notes.append(f"{scenario}: {verdict(scenario, rows)}; MADDPG trained {budget} decisions, {timing}")
        if args.export:
            notes.append(f"{scenario}: exported MADDPG's actors to {export(out, scenario, result['settings']['seeds'])}")
    console.print(table)
    for note in notes:
        console.print(note)


if __name__ == "__main__":
    main()
