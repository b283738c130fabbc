"""The one default on networks no one tuned for: every learner with its config's ``default`` entry, one table.

For each scenario, runs (or resumes) ``sb3-maddpg compare --config-key default`` into ``OUT/<scenario>``:
fixed-time, max-pressure and every learner trained with the ``default`` entry of its
``configs/<algo>.yml`` (no scenario entry), each training seed S evaluated on SUMO seed S, which
no training or validation episode plays (training episodes draw their seeds from the run's seed;
MADDPG's default validates on seeds 1000-1003). Learners that validate are evaluated by their
``best_model.zip``. It prints the average delay (s/veh, mean ± std over the seeds), the jammed
evaluation episodes, each learner's training minutes per seed, and the issue's targets::

    python benchmarks/untuned.py --scenarios cologne3 --seeds 0 --out runs/untuned
    python benchmarks/untuned.py --out runs/untuned --jobs 2       # all nine networks, 3 seeds

Every budget is the default's (``n_timesteps: [30, episode]``: 10,800 decisions, arterial4x4's 21,600), except grid4x4's,
which keeps the 100 episodes its tuned entry trained for. Each network plays the env settings of its MADDPG entry,
which are the network's, not tuning (paper-standin's 10 s decisions). On
the four networks that have or had a tuned entry (cologne8, grid4x4, ingolstadt21, paper-standin) only MADDPG
trains: its target is that entry's mean. A scenario already complete in OUT is only re-tabulated.

An evaluation episode is **jammed** when its average delay is over twice fixed-time's on the same
seed, or when vehicles arrived in its last ten minutes at under a quarter of fixed-time's rate on
that seed (the network stopped draining: a jam lasts, as teleporting is off). Both are relative to
fixed-time on the same demand, so that oversaturated networks such as arterial4x4 stay measurable.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

from quality import training_minutes
from rich.console import Console
from rich.table import Table

from sb3_maddpg.algos import default_config_file
from sb3_maddpg.compare import compare, format_cell
from sb3_maddpg.config import load_file, resolve
from sb3_maddpg.maddpg import MADDPG

UNTUNED = ("cologne1", "cologne3", "ingolstadt1", "ingolstadt7", "arterial4x4")
# the tuned entries' 3-seed means (s/veh): ingolstadt21's is still in configs/maddpg.yml
TUNED = {"cologne8": 18.60, "grid4x4": 32.48, "ingolstadt21": 58.67, "paper-standin": 88.68}
RESCO_IDQN = {"cologne3": 23.99, "cologne8": 22.06, "ingolstadt21": 59.64, "grid4x4": 32.95}
BUDGETS = {"grid4x4": 36000}  # grid4x4 keeps its 100 episodes; the others get the default's budget
LEARNERS = ("idqn", "ddpg", "maddpg")
RULES = ("fixed", "max-pressure")
LAST_MINUTES = 10  # the end of the episode over which draining is judged
JAM_RATE = 0.25  # arrivals per minute at the end, as a fraction of fixed-time's on the same seed
JAM_DELAY = 2.0  # average delay, as a multiple of fixed-time's on the same seed


def entry_env_settings(scenario: str) -> dict[str, Any] | None:
    """The env settings of the scenario's entry in configs/maddpg.yml (None when it has none).

    :param scenario: a catalogue scenario
    """
    return resolve(load_file(default_config_file("maddpg")), scenario, MADDPG)["env_kwargs"] or None


def late_arrivals(evaluation: dict[str, Any]) -> float:
    """Vehicles arrived per minute over an evaluation episode's last :data:`LAST_MINUTES` minutes.

    :param evaluation: an ``evals/<controller>/seed<S>.json``
    """
    series = evaluation.get("series") or []
    tail = series[-LAST_MINUTES:]
    return sum(minute["arrived"] for minute in tail) / len(tail) if tail else math.nan


def jammed_seeds(out: Path, controller: str, seeds: list[int]) -> list[int]:
    """The seeds on which ``controller``'s evaluation jammed (see the module's docstring).

    :param out: the scenario's compare folder
    :param controller: a controller of the comparison
    :param seeds: its seeds
    """
    locked = []
    for seed in seeds:
        played, fixed = (out / "evals" / c / f"seed{seed}.json" for c in (controller, "fixed"))
        if not (played.is_file() and fixed.is_file()):
            continue
        played, fixed = json.loads(played.read_text()), json.loads(fixed.read_text())
        drains = late_arrivals(played) >= JAM_RATE * late_arrivals(fixed)  # False for NaN (no series) too
        if not (drains and played["delay_mean"] <= JAM_DELAY * fixed["delay_mean"]):
            locked.append(seed)
    return locked


def verdicts(scenario: str, rows: dict[str, dict], locked: dict[str, list[int]]) -> list[str]:
    """The issue's targets for one scenario, each met or not.

    :param scenario: the catalogue scenario
    :param rows: the comparison's table rows by controller
    :param locked: the jammed seeds by controller
    """
    delay = {c: row["delay_mean"] for c, row in rows.items()}
    maddpg = delay.get("maddpg", math.nan)
    lines = []
    if scenario in TUNED:
        target = 1.05 * TUNED[scenario]
        lines.append(f"MADDPG {maddpg:.2f} within 5% of the tuned entry's {TUNED[scenario]:.2f}: {_met(maddpg <= target)}")
    else:
        rules = all(maddpg < delay[c] for c in RULES if c in delay)
        lines.append(f"MADDPG below fixed-time and max-pressure: {_met(rules)}")
        learners = [c for c in LEARNERS if c in delay and not math.isnan(delay[c])]
        best = min(learners, key=delay.get) if learners else "none"
        lines.append(f"best learner: {best}")
    if scenario == "cologne3":
        lines.append(f"MADDPG below RESCO's IDQN ({RESCO_IDQN[scenario]}): {_met(maddpg < RESCO_IDQN[scenario])}")
    stuck = [f"{c} on seed(s) {', '.join(map(str, s))}" for c, s in locked.items() if s]
    lines.append(f"jammed evaluations: {'; '.join(stuck) if stuck else 'none'}")
    return [f"{scenario}: {line}" for line in lines]


def _met(ok: bool) -> str:
    return "met" if ok else "not met"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", default=",".join((*UNTUNED, *TUNED)), help="comma-separated catalogue scenarios")
    parser.add_argument("--seeds", default="0,1,2", help="training seeds, each evaluated on its own SUMO seed")
    parser.add_argument("--learners", default=",".join(LEARNERS), help="comma-separated learners")
    parser.add_argument("--out", default="runs/untuned", help="one compare folder per scenario in here (resumed)")
    parser.add_argument("--jobs", type=int, help="compare --jobs: trainings and evaluations N at a time")
    parser.add_argument(
        "--retrain-mismatched", action="store_true", help="train again the runs in OUT that another default trained"
    )
    args = parser.parse_args()
    console = Console()
    learners = args.learners.split(",")
    table = Table(title=f"the default entries, no scenario entry: average delay (s/veh), mean ± std over seeds {args.seeds}")
    for col in ("scenario", *RULES, *learners, "RESCO IDQN", "MADDPG min/seed", "learners' min/seed"):
        table.add_column(col, justify="left" if col == "scenario" else "right")
    notes = []
    for scenario in args.scenarios.split(","):
        out = Path(args.out) / scenario
        trained = [a for a in learners if a == "maddpg" or scenario not in TUNED]  # tuned (or formerly): MADDPG's target
        result = compare(
            scenario,
            [*RULES, *trained],
            out,
            seeds=args.seeds,
            env_kwargs=entry_env_settings(scenario),
            timesteps=BUDGETS.get(scenario),
            load_best=True,
            config_key="default",
            console=console,
            jobs=args.jobs,
            retrain_mismatched=args.retrain_mismatched,
        )
        rows = {row["controller"]: row for row in result["rows"]}
        seeds = result["settings"]["seeds"]
        locked = {c: jammed_seeds(out, c, seeds) for c in rows if c != "fixed"}
        minutes = {algo: training_minutes(out, algo) for algo in trained}
        per_seed = {algo: f"{sum(m) / len(m):.1f}" if m else "n/a" for algo, m in minutes.items()}
        table.add_row(
            scenario,
            *(format_cell(rows[c], "delay", ".2f") if c in rows else "" for c in (*RULES, *learners)),
            f"{RESCO_IDQN[scenario]:.2f}" if scenario in RESCO_IDQN else "",
            per_seed.get("maddpg", "n/a"),
            ", ".join(f"{a} {per_seed[a]}" for a in trained if a != "maddpg"),
        )
        notes += verdicts(scenario, rows, locked)
        notes.append(f"{scenario}: every learner trained {result['settings']['timesteps']} decisions")
    console.print(table)
    console.print("\n".join(notes))


if __name__ == "__main__":
    main()
