"""The ``sb3-maddpg`` command line: ``scenarios``, ``evaluate``, ``train``, ``compare``."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from sb3_maddpg.common.utils import write_json_atomic
from sb3_maddpg.envs.errors import ScenarioError, SimulationError

METRIC_ROWS = (
    ("trips_completed", "trips completed", "veh"),
    ("delay_mean", "average delay", "s/veh"),
    ("timeloss_mean", "average time loss", "s/veh"),
    ("duration_mean", "average trip time", "s"),
    ("waiting_mean", "average waiting time", "s"),
    ("queue_mean", "average queue", "veh/lane"),
    ("teleports", "teleports", ""),
)


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return "nan" if math.isnan(value) else f"{value:.2f}"
    return str(value)


def cmd_scenarios(args: argparse.Namespace, console: Console) -> None:
    from sb3_maddpg.envs import catalogue, make_parallel_env

    table = Table(title="sb3-maddpg scenarios")
    for col in ("scenario", "agents", "phases per agent", "window (s)", "preset"):
        table.add_column(col)
    for name, sc in catalogue().items():
        env = make_parallel_env(name)
        phases = " ".join(str(s.n_phases) for s in env.signals)
        table.add_row(name, str(len(env.signals)), phases, f"{sc.begin}-{sc.end}", sc.preset)
    console.print(table)


def _env_kwargs(args: argparse.Namespace) -> dict[str, Any]:
    kwargs: dict[str, Any] = {}
    if args.scenario is None:
        if args.sumocfg:
            kwargs["sumocfg"] = args.sumocfg
        elif args.net_file and args.route_file:
            kwargs.update(net_file=args.net_file, route_file=args.route_file)
        else:
            raise ScenarioError("give --scenario NAME, or --net-file F --route-file F (or --sumocfg F) for your own network")
    for key in ("begin", "end", "preset", "backend"):
        if getattr(args, key) is not None:
            kwargs[key] = getattr(args, key)
    return kwargs


def cmd_evaluate(args: argparse.Namespace, console: Console) -> None:
    from sb3_maddpg.evaluation import evaluate

    if args.json and Path(args.json).is_dir():
        raise ScenarioError(f"--json {args.json} is a folder: give a file name, e.g. {Path(args.json) / 'result.json'}")
    result = evaluate(args.controller, args.scenario, seed=args.seed, env_kwargs=_env_kwargs(args))
    table = Table(title=f"{result['controller']} on {result['scenario']} (seed {result['seed']})")
    table.add_column("metric")
    table.add_column("value", justify="right")
    table.add_column("unit")
    for key, label, unit in METRIC_ROWS:
        table.add_row(label, _fmt(result[key]), unit)
    console.print(table)
    if args.json:
        console.print(f"wrote {write_json_atomic(args.json, result)}")


def cmd_train(args: argparse.Namespace, console: Console) -> None:
    from sb3_maddpg.training import resumable_run, train

    if args.resume:
        if args.out and Path(args.out).resolve() != Path(args.resume).resolve():
            raise ValueError(f"--resume {args.resume} is the run's folder: leave out --out {args.out}")
        run, out = resumable_run(args.resume), args.resume
        algo, scenario = args.algo or run["algo"], args.scenario or run["scenario"]
        seed = run["seed"] if args.seed is None else args.seed
    elif args.scenario is None or args.out is None:
        raise ValueError("give --scenario NAME and --out FOLDER, or --resume FOLDER to continue an interrupted run")
    else:
        algo, scenario, seed, out = args.algo or "maddpg", args.scenario, args.seed or 0, args.out
    try:
        model = train(
            algo,
            scenario,
            out,
            config_file=args.config,
            config_key=args.config_key,
            timesteps=args.timesteps,
            seed=seed,
            checkpoint_every=args.checkpoint_every,
            resume=bool(args.resume),
            progress_bar=not args.no_progress,
            verbose=args.verbose,
        )
    except KeyboardInterrupt:
        if any((Path(out) / "checkpoint").glob("step-*/manifest.json")):
            console.print(f"continue from the last checkpoint: sb3-maddpg train --resume {out}")
        raise
    console.print(f"saved {model} (config.yml, learning_curve.csv and tensorboard/ beside it)")
    console.print(f"evaluate it: sb3-maddpg evaluate --scenario {scenario} --controller {model}")


def cmd_compare(args: argparse.Namespace, console: Console) -> None:
    from sb3_maddpg.compare import METRICS, compare, format_cell

    try:
        result = compare(
            args.scenario,
            args.algos,
            args.out,
            seeds=args.seeds,
            timesteps=args.timesteps,
            load_best=args.load_best,
            progress=not args.no_progress,
        )
    except KeyboardInterrupt:
        console.print(f"run the same command again to resume: what finished is kept in {args.out}")
        raise
    settings = result["settings"]
    table = Table(title=f"{settings['scenario']}: mean ± std over seeds {', '.join(map(str, settings['seeds']))}")
    for col in ("controller", *(title for _, _, title, _ in METRICS), "status"):
        table.add_column(col, justify="left" if col in ("controller", "status") else "right")
    for row in result["rows"]:
        cells = [format_cell(row, prefix, fmt) for _, prefix, _, fmt in METRICS]
        table.add_row(row["controller"], *cells, row["status"])
    console.print(table)
    console.print(f"wrote {', '.join(p.name for p in result['files'].values())} in {args.out}")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``sb3-maddpg``."""
    parser = argparse.ArgumentParser(prog="sb3-maddpg", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("scenarios", help="list the scenario catalogue").set_defaults(func=cmd_scenarios)

    ev = sub.add_parser("evaluate", help="play one episode with a controller and print its metrics")
    where = ev.add_argument_group("network (a catalogue scenario, or your own files)")
    where.add_argument("--scenario", help="a catalogue scenario (see `sb3-maddpg scenarios`)")
    where.add_argument("--net-file", help="your SUMO network (.net.xml)")
    where.add_argument("--route-file", help="your demand (.rou.xml)")
    where.add_argument("--sumocfg", help="your .sumocfg instead of --net-file/--route-file")
    where.add_argument("--begin", type=int, help="episode start (s); default: the scenario's")
    where.add_argument("--end", type=int, help="episode end (s); default: the scenario's")
    where.add_argument("--preset", choices=("paper", "resco"), help="decision interval / yellow preset")
    where.add_argument("--backend", choices=("libsumo", "traci"), help="SUMO API (default libsumo)")
    ev.add_argument(
        "--controller",
        required=True,
        help="fixed | max-pressure | random | PATH.zip (a trained model) | pretrained:maddpg (shipped for --scenario)",
    )
    ev.add_argument("--seed", type=int, default=0, help="episode seed (default 0)")
    ev.add_argument("--json", help="also write the metrics and the per-minute series to this JSON file")
    ev.set_defaults(func=cmd_evaluate)

    tr = sub.add_parser("train", help="train a learner on a scenario and save it (or resume an interrupted training)")
    tr.add_argument(
        "--algo",
        help="the learner: maddpg (default), dqn (centralized, one agent for all lights), "
        "idqn (DQN shared by the lights), ddpg (DDPG shared by the lights)",
    )
    tr.add_argument("--scenario", help="a catalogue scenario (see `sb3-maddpg scenarios`); required unless --resume")
    tr.add_argument("-c", "--config", help="hyperparameter YAML in rl-zoo format (default: configs/<algo>.yml)")
    tr.add_argument("--config-key", help="entry of the YAML to use (default: the scenario's, e.g. `paper` for Table 1)")
    tr.add_argument("--timesteps", type=int, help="override the config's n_timesteps")
    tr.add_argument("--seed", type=int, help="seed (default 0)")
    tr.add_argument(
        "--out", help="output folder (model.zip, config.yml, learning_curve.csv, tensorboard/); required unless --resume"
    )
    tr.add_argument(
        "--checkpoint-every",
        type=int,
        metavar="N",
        help="save a resumable checkpoint into OUT/checkpoint/ every N network decisions (the unit of --timesteps)",
    )
    tr.add_argument(
        "--resume",
        metavar="OUT",
        help="continue the interrupted run in OUT from its last checkpoint, with the settings of OUT/config.yml",
    )
    tr.add_argument("--no-progress", action="store_true", help="no progress bar")
    tr.add_argument("--verbose", type=int, default=0, help="SB3 verbosity (0, 1, 2)")
    tr.set_defaults(func=cmd_train)

    cp = sub.add_parser("compare", help="train learners on one budget, evaluate all controllers, write the table and Fig. 6")
    cp.add_argument("--scenario", required=True, help="a catalogue scenario (see `sb3-maddpg scenarios`)")
    cp.add_argument(
        "--algos",
        default=None,
        help="comma-separated: fixed, max-pressure, random and learners (default: fixed, max-pressure, every learner)",
    )
    cp.add_argument("--timesteps", type=int, help="every learner's budget (default: configs/maddpg.yml's n_timesteps)")
    cp.add_argument("--seeds", default="0,1,2", help="training and evaluation seeds (default 0,1,2)")
    cp.add_argument("--out", required=True, help="the comparison's folder; an existing one is resumed")
    cp.add_argument(
        "--load-best",
        action="store_true",
        help="evaluate the best_model.zip of learners whose config validates on held-out seeds (default: the final model.zip)",
    )
    cp.add_argument("--no-progress", action="store_true", help="no progress bars")
    cp.set_defaults(func=cmd_compare)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; bad input ends with a one-line error and exit status 2.

    :param argv: the arguments (default: sys.argv[1:])
    """
    args = build_parser().parse_args(argv)
    console = Console()
    try:
        args.func(args, console)
    except (ScenarioError, SimulationError, ValueError, OSError) as exc:
        print(f"sb3-maddpg: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sb3-maddpg: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
