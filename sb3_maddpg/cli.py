"""The ``sb3-maddpg`` command line: ``scenarios``, ``evaluate``, ``train``, ``compare``, ``tune``, ``import-osm``."""

from __future__ import annotations

import argparse
import math
import os
import signal
import sys
import threading
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from sb3_maddpg.common.utils import write_json_atomic
from sb3_maddpg.envs.errors import ScenarioError, SimulationError
from sb3_maddpg.envs.network import Network

METRIC_ROWS = (
    ("trips_completed", "trips completed", "veh"),
    ("delay_mean", "average delay", "s/veh"),
    ("timeloss_mean", "average time loss", "s/veh"),
    ("duration_mean", "average trip time", "s"),
    ("waiting_mean", "average waiting time", "s"),
    ("queue_mean", "average queue", "veh/lane"),
    ("teleports", "teleports", ""),
    ("co2_g_per_veh", "CO2", "g/veh"),
    ("fuel_ml_per_veh", "fuel", "ml/veh"),
    ("nox_mg_per_veh", "NOx", "mg/veh"),
)
DESCRIPTION = (
    "MADDPG for network-wide traffic signal control in SUMO: list the scenarios, evaluate a controller, "
    "train a learner, compare them on one budget, or import an OpenStreetMap extract."
)


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return "nan" if math.isnan(value) else f"{value:.2f}"
    return str(value)


def cmd_scenarios(args: argparse.Namespace, console: Console) -> None:
    from sb3_maddpg.envs import catalogue
    from sb3_maddpg.envs.signal_summary import green_phases

    table = Table(title="sb3-maddpg scenarios")
    for col in ("scenario", "agents", "phases per agent", "window (s)", "preset"):
        table.add_column(col)
    for name, sc in catalogue().items():
        phases = green_phases(name)
        table.add_row(name, str(len(phases)), " ".join(map(str, phases)), f"{sc.begin}-{sc.end}", sc.preset)
    console.print(table)


def add_network_args(parser: argparse.ArgumentParser) -> None:
    """The options that name a network, the same in every command.

    :param parser: the command's parser
    """
    where = parser.add_argument_group("network (a catalogue scenario, or your own files)")
    where.add_argument("--scenario", help="a catalogue scenario (see `sb3-maddpg scenarios`)")
    where.add_argument("--net-file", help="your SUMO network (.net.xml), with --route-file")
    where.add_argument(
        "--route-file",
        metavar="F[,F...]",
        help="your demand (.rou.xml); with --scenario or --sumocfg (or, for evaluate, a trained run's model): "
        "other demand for that network",
    )
    where.add_argument("--sumocfg", help="your .sumocfg instead of --net-file/--route-file (e.g. from import-osm)")
    where.add_argument(
        "--tls", metavar="ID[,ID...]", help="only these traffic lights are agents; the others run their own programs"
    )
    where.add_argument("--begin", type=int, help="episode start (s); default: the scenario's")
    where.add_argument("--end", type=int, help="episode end (s); default: the scenario's or .sumocfg's, else begin + 3600")
    where.add_argument("--preset", choices=("paper", "resco"), help="decision interval / yellow preset")


def network_args(args: argparse.Namespace) -> tuple[Network | None, dict[str, Any], dict[str, Any]]:
    """The network the options name (None if they name none), the demand or lights given without
    one (for a trained run's network), and the env settings (begin, end, preset).

    :param args: the parsed options of :func:`add_network_args`
    """
    files = {k: v for k, v in (("route_file", args.route_file), ("tls_ids", args.tls)) if v is not None}
    settings = {key: getattr(args, key) for key in ("begin", "end", "preset") if getattr(args, key) is not None}
    if args.scenario is None and args.net_file is None and args.sumocfg is None:
        return None, files, settings
    return Network.of(args.scenario, net_file=args.net_file, sumocfg=args.sumocfg, **files), {}, settings


def check_output_file(path: str, option: str) -> None:
    """Refuse an output path that cannot be written, before the work that fills it.

    :param path: the file to write
    :param option: its option, for the message
    """
    target = Path(path)
    if target.is_dir():
        raise ScenarioError(f"{option} {path} is a folder: give a file name, e.g. {target / 'result.json'}")
    parent = next(p for p in [target.parent, *target.parent.parents] if p.exists())  # the first that exists
    if not parent.is_dir():
        raise ScenarioError(f"{option} {path} cannot be written: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK):
        raise ScenarioError(f"{option} {path} cannot be written: {parent} is not writable")


def cmd_evaluate(args: argparse.Namespace, console: Console) -> None:
    from sb3_maddpg.evaluation import evaluate

    if args.json:
        check_output_file(args.json, "--json")
    network, files, settings = network_args(args)
    if args.backend is not None:
        settings["backend"] = args.backend
    if args.video_every is not None and args.video is None:
        raise ValueError("--video-every needs --video FILE (.mp4 or .gif) to record into")
    recording = {"per_light": args.per_light, "video": args.video, "video_every": args.video_every}
    result = evaluate(args.controller, network, seed=args.seed, env_kwargs={**files, **settings}, **recording)
    console.print(f"{result['controller']} on {result['scenario']}, seed {result['seed']}", soft_wrap=True)
    table = Table()
    table.add_column("metric")
    table.add_column("value", justify="right")
    table.add_column("unit")
    for key, label, unit in METRIC_ROWS:
        if key in result:
            table.add_row(label, _fmt(result[key]), unit)
    console.print(table)
    if args.per_light:
        from sb3_maddpg.evaluation.per_light import per_light_table

        console.print(per_light_table(result["per_light"]), soft_wrap=True, markup=False, highlight=False)
    if args.video:
        console.print(f"wrote {args.video}", soft_wrap=True)
    if args.json:
        console.print(f"wrote {write_json_atomic(args.json, result)}")


def cmd_train(args: argparse.Namespace, console: Console) -> None:
    from sb3_maddpg.run_folder import STAGE, has_checkpoint
    from sb3_maddpg.training import train

    network, _, settings = network_args(args)  # demand or lights without a network: the error below
    if args.algo is not None and not args.algo.strip():
        raise ValueError("--algo is empty: give maddpg, dqn, idqn or ddpg (or leave it out for maddpg)")
    if args.resume:
        if args.out and Path(args.out).resolve() != Path(args.resume).resolve():
            raise ValueError(f"--resume {args.resume} is the run's folder: leave out --out {args.out}")
        if settings or args.net_file or args.sumocfg or args.route_file or args.tls:
            raise ValueError(
                f"--resume plays the network and env settings of {args.resume}/config.yml: leave out the network options"
            )
        target, out = args.scenario, args.resume  # train reads the run's config.yml: its algorithm, seed and network
    elif network is None or args.out is None:
        raise ValueError(
            "give --scenario NAME (or --net-file F --route-file F, or --sumocfg F) and --out FOLDER, "
            "or --resume FOLDER to continue an interrupted run"
        )
    else:
        target, out = network, args.out
    try:
        model = train(
            args.algo,
            target,
            out,
            env_kwargs=settings or None,
            config_file=args.config,
            config_key=args.config_key,
            timesteps=args.timesteps,
            seed=args.seed,
            checkpoint_every=args.checkpoint_every,
            resume=bool(args.resume),
            overwrite=args.overwrite,
            progress_bar=not args.no_progress,
            verbose=args.verbose,
            threads=args.threads,
            device=args.device,
            inline_validation=args.inline_validation,
            announce=lambda line: console.print(line, soft_wrap=True, markup=False, highlight=False),
        )
    except KeyboardInterrupt:
        if has_checkpoint(Path(out)) or has_checkpoint(Path(out) / STAGE):
            console.print(f"continue from the last checkpoint: sb3-maddpg train --resume {out}", soft_wrap=True)
        raise
    console.print(f"saved {model} (config.yml, learning_curve.csv, monitor.csv and tensorboard/ beside it)", soft_wrap=True)
    best = model.with_name("best_model.zip")
    if best.is_file():
        hint = f"evaluate the validated best policy: sb3-maddpg evaluate --controller {best} (the final one: {model})"
    else:
        hint = f"evaluate it (on the network it trained on): sb3-maddpg evaluate --controller {model}"
    console.print(hint, soft_wrap=True, markup=False, highlight=False)


def cmd_compare(args: argparse.Namespace, console: Console) -> int:
    from sb3_maddpg.compare import EMISSION_METRICS, METRICS, compare, format_cell

    network, files, settings = network_args(args)
    if files:
        raise ValueError("--route-file and --tls need the network they belong to: give --scenario, --net-file or --sumocfg")
    try:
        result = compare(
            network,
            args.algos,
            args.out,
            env_kwargs=settings or None,
            seeds=args.seeds,
            timesteps=args.timesteps,
            load_best=args.load_best,
            config_key=args.config_key,
            retrain_mismatched=args.retrain_mismatched,
            progress=not args.no_progress,
            jobs=args.jobs,
            ray=False if args.ray is None else (True if args.ray == "" else args.ray),
        )
    except KeyboardInterrupt:
        console.print(f"run the same command again to resume: what finished is kept in {args.out}", soft_wrap=True)
        raise
    settings = result["settings"]
    metrics = (*METRICS, *EMISSION_METRICS)  # the emissions after the other measures, as in results.md
    table = Table(title=f"{settings['scenario']}: mean ± std over seeds {', '.join(map(str, settings['seeds']))}")
    for col in ("controller", *(title for _, _, title, _ in metrics), "status"):
        table.add_column(col, justify="left" if col in ("controller", "status") else "right")
    for row in result["rows"]:
        cells = [format_cell(row, prefix, fmt) for _, prefix, _, fmt in metrics]
        table.add_row(row["controller"], *cells, row["status"])
    console.print(table)
    console.print(f"wrote {', '.join(p.name for p in result['files'].values())} in {args.out}", soft_wrap=True)
    for line in result["failed"]:
        console.print(line, soft_wrap=True, markup=False, highlight=False)
    if result["failed"]:
        console.print(f"run the same command again to retry the failed tasks (the rest is kept in {args.out})", soft_wrap=True)
        return 1
    return 0


def cmd_tune(args: argparse.Namespace, console: Console) -> None:
    from sb3_maddpg.tune import MISSING, tune

    try:
        import optuna  # noqa: F401
    except ImportError:
        raise ValueError(MISSING) from None  # one line, as any other bad setup
    network, files, settings = network_args(args)
    if files or network is None:
        raise ValueError("give the network to search on: --scenario NAME (or --net-file F --route-file F, or --sumocfg F)")

    def say(line: str) -> None:
        console.print(line, soft_wrap=True, markup=False, highlight=False)

    options = {"trials": args.trials, "jobs": args.jobs, "storage": args.storage, "study_name": args.study}
    try:
        best = tune(
            network,
            args.out,
            config_file=args.config,
            config_key=args.config_key,
            env_kwargs=settings or None,
            timesteps=args.timesteps,
            seed=args.seed,
            announce=say,
            **options,
        )
    except KeyboardInterrupt:
        console.print(f"run the same command again to go on with the study: its trials are kept in {args.out}", soft_wrap=True)
        raise
    counts = ", ".join(f"{n} {state}" for state, n in best["counts"].items())
    say(f"best validation delay {best['value']:.2f} s/veh: trial {best['trial']:03d} ({best['folder']}); trials: {counts}")
    names = ("scenario", "net_file", "route_file", "sumocfg", "tls")  # the network as given (its env settings are in best.yml)
    where = " ".join(f"--{key.replace('_', '-')} {getattr(args, key)}" for key in names if getattr(args, key) is not None)
    command = f"sb3-maddpg train -c {best['best_file']} {where} --out runs/{best['key']}-tuned"
    say(f"wrote {best['best_file']}; train with it: {command}")


def cmd_import_osm(args: argparse.Namespace, console: Console) -> None:
    from sb3_maddpg.envs.osm import import_osm

    kwargs = {"seed": args.seed, "period": args.period, "begin": args.begin, "end": args.end}
    built = import_osm(args.osm_file, args.out, overwrite=args.overwrite, **kwargs)
    lights = built["lights"]
    shown = ", ".join(lights[:10]) + (", ..." if len(lights) > 10 else "")
    console.print(f"wrote {built['net']} ({len(lights)} traffic lights: {shown})", soft_wrap=True)
    console.print(f"wrote {built['routes']} ({built['vehicles']} vehicles, seed {args.seed})", soft_wrap=True)
    console.print(f"wrote {built['config']}", soft_wrap=True)
    # the resco preset's 10 s decisions, on which the default was measured (the paper's 1 s: ten times the decisions)
    hint = f"sb3-maddpg train --sumocfg {built['config']} --preset resco --out runs/my-map"
    console.print(f"train on it: {hint}", soft_wrap=True)


class Terminated(KeyboardInterrupt):
    """SIGTERM: handled as Ctrl-C is (temporary files removed, the resume hint printed), exit status 143."""


def _terminate(signum: int, frame: Any) -> None:
    signal.signal(signal.SIGTERM, signal.SIG_IGN)  # a second SIGTERM must not cut the cleanup short
    raise Terminated


def _threads(value: str) -> int | str:
    if value == "auto":
        return value
    if not value.isdigit() or int(value) < 1:
        raise argparse.ArgumentTypeError(f"give a whole number >= 1 or auto, got {value!r}")
    return int(value)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``sb3-maddpg``."""
    parser = argparse.ArgumentParser(prog="sb3-maddpg", description=DESCRIPTION)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("scenarios", help="list the scenario catalogue").set_defaults(func=cmd_scenarios)

    ev = sub.add_parser("evaluate", help="play one episode with a controller and print its metrics")
    add_network_args(ev)
    ev.add_argument("--backend", choices=("libsumo", "traci"), help="SUMO API (default libsumo)")
    ev.add_argument(
        "--controller",
        required=True,
        help="fixed | max-pressure | random | PATH.zip (a trained model; without network options it plays the "
        "network its run trained on) | pretrained:maddpg (shipped for --scenario)",
    )
    ev.add_argument("--seed", type=int, default=0, help="episode seed (default 0)")
    ev.add_argument("--json", help="also write the metrics and the per-minute series to this JSON file")
    ev.add_argument(
        "--per-light",
        action="store_true",
        help="also report delay, queue and throughput per light and approach (worst first; in the JSON as per_light)",
    )
    ev.add_argument("--video", metavar="FILE", help="record the episode into FILE (.mp4 or .gif), the network seen from above")
    ev.add_argument(
        "--video-every", type=int, metavar="S", help="simulation seconds between the video's frames (default: every decision)"
    )
    ev.set_defaults(func=cmd_evaluate)

    tr = sub.add_parser("train", help="train a learner on a network and save it (or resume an interrupted training)")
    tr.add_argument(
        "--algo",
        help="the learner: maddpg (default), dqn (centralized, one agent for all lights), "
        "idqn (DQN shared by the lights), ddpg (DDPG shared by the lights)",
    )
    add_network_args(tr)
    tr.add_argument("-c", "--config", help="hyperparameter YAML in rl-zoo format (default: configs/<algo>.yml)")
    tr.add_argument(
        "--config-key", help="entry of the YAML to use (default: the scenario's, else `default`; `paper` for Table 1)"
    )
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
        help="continue the interrupted run in OUT from its last checkpoint, with the settings of its config.yml "
        "(an interrupted --overwrite goes on in OUT/.next-run)",
    )
    tr.add_argument(
        "--overwrite",
        action="store_true",
        help="replace a finished run in --out (it stays as it is until the new run has saved its model)",
    )
    tr.add_argument(
        "--device",
        help="where the networks train: cpu, cuda, cuda:N or auto (CUDA when the machine has it); default: the entry's "
        "device, else auto. A CUDA device on a machine without one is an error",
    )
    tr.add_argument(
        "--threads",
        type=_threads,
        default="auto",
        metavar="N|auto",
        help="torch's threads (default auto: the cores that other work leaves free when the run starts, one less while "
        "a validation plays beside it; OMP_NUM_THREADS wins; recorded in config.yml, and a resumed run takes the same count)",
    )
    tr.add_argument(
        "--inline-validation",
        action="store_true",
        help="play the entry's validation episodes in the training process, through traci (default: in a process of "
        "their own, through libsumo, while the training goes on; the scores are the same)",
    )
    tr.add_argument("--no-progress", action="store_true", help="no progress bar")
    tr.add_argument("--verbose", type=int, default=0, help="SB3 verbosity (0, 1, 2)")
    tr.set_defaults(func=cmd_train)

    cp = sub.add_parser("compare", help="train learners on one budget, evaluate all controllers, write the table and Fig. 6")
    add_network_args(cp)
    cp.add_argument(
        "--algos",
        default=None,
        help="comma-separated: fixed, max-pressure, random and learners (default: fixed, max-pressure, every learner; "
        "resumed: the comparison's)",
    )
    cp.add_argument(
        "--timesteps",
        type=int,
        help="every learner's budget (default: configs/maddpg.yml's n_timesteps; resumed: the comparison's)",
    )
    cp.add_argument("--seeds", help="training and evaluation seeds (default 0,1,2; resumed: the comparison's)")
    cp.add_argument(
        "--config-key",
        help="every learner's entry of its configs/<algo>.yml (default: the scenario's, else `default`; "
        "`default`: the untuned default on a catalogue scenario too; resumed: the comparison's)",
    )
    cp.add_argument(
        "--out", required=True, help="the comparison's folder; an existing one is resumed (no network options needed)"
    )
    cp.add_argument(
        "--load-best",
        action="store_true",
        help="evaluate the best_model.zip of learners whose config validates on held-out seeds (default: the final model.zip)",
    )
    cp.add_argument(
        "--retrain-mismatched",
        action="store_true",
        help="train again the runs found in the folder whose budget, hyperparameters, env settings, seed or network "
        "differ from the comparison's (each replaced as train --overwrite does; default: refuse them, naming what differs)",
    )
    cp.add_argument(
        "--jobs",
        type=int,
        metavar="N",
        help="run the trainings and evaluations as separate tasks, N at a time, each in a fresh worker process "
        "(default 1: one after another in this process; with --ray: the Ray cluster's CPUs)",
    )
    cp.add_argument(
        "--ray",
        nargs="?",
        const="",
        metavar="ADDRESS",
        help="run the tasks on Ray: a local Ray without ADDRESS, else the cluster at ADDRESS (HOST:PORT, ray://HOST:PORT, "
        "auto); needs pip install 'sb3-maddpg[ray]'",
    )
    cp.add_argument("--no-progress", action="store_true", help="no progress bars")
    cp.set_defaults(func=cmd_compare)

    tu = sub.add_parser(
        "tune", help="search MADDPG's hyperparameters with Optuna on held-out validation seeds; write the best as YAML"
    )
    add_network_args(tu)
    tu.add_argument(
        "--trials", type=int, required=True, help="the study's trials in all (earlier ones of a resumed study count)"
    )
    tu.add_argument("--jobs", type=int, default=1, help="trials at once, one worker process each (default 1)")
    tu.add_argument(
        "--storage",
        metavar="URL",
        help="an Optuna storage (sqlite:///study.db, postgresql://..., or a journal FILE.log) that several machines "
        "share, each with the same --study (default: OUT/study.log)",
    )
    tu.add_argument("--study", help="the study's name in the storage (default: maddpg-<network>)")
    tu.add_argument("-c", "--config", help="the hyperparameter YAML to search from (default: configs/maddpg.yml)")
    tu.add_argument("--config-key", help="its entry to search from (default: the scenario's, else `default`)")
    tu.add_argument("--timesteps", type=int, help="every trial's budget (default: the entry's n_timesteps)")
    tu.add_argument("--seed", type=int, default=0, help="every trial's training seed, and the sampler's (default 0)")
    tu.add_argument("--out", required=True, help="the search's folder: study.log, trials/NNN (each a run), best.yml")
    tu.set_defaults(func=cmd_tune)

    osm = sub.add_parser("import-osm", help="build a scenario folder (network, demand, .sumocfg) from an OpenStreetMap map")
    osm.add_argument("osm_file", metavar="MAP.osm", help="the OpenStreetMap extract (.osm XML)")
    osm.add_argument("--out", required=True, help="the scenario folder to write")
    osm.add_argument("--seed", type=int, default=0, help="seed of the random demand (default 0)")
    osm.add_argument("--period", type=float, default=2.0, help="seconds between departures (default 2)")
    osm.add_argument("--begin", type=float, default=0.0, help="first departure and episode start (s, default 0)")
    osm.add_argument("--end", type=float, default=3600.0, help="last departure and episode end (s, default 3600)")
    osm.add_argument("--overwrite", action="store_true", help="replace the files of an earlier import in --out")
    osm.set_defaults(func=cmd_import_osm)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; bad input ends with a one-line error and exit status 2.

    :param argv: the arguments (default: sys.argv[1:])
    """
    args = build_parser().parse_args(argv)
    console = Console()
    on_main_thread = threading.current_thread() is threading.main_thread()  # where signal handlers may be set
    previous = signal.signal(signal.SIGTERM, _terminate) if on_main_thread else None  # a kill cleans up as Ctrl-C
    try:
        code = args.func(args, console)
    except (ScenarioError, SimulationError, ValueError, OSError) as exc:
        print(f"sb3-maddpg: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    except FloatingPointError as exc:  # a diverged training: the input was in range, the run went wrong
        print(f"sb3-maddpg: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 1
    except KeyboardInterrupt as exc:
        print("sb3-maddpg: interrupted", file=sys.stderr)
        return 143 if isinstance(exc, Terminated) else 130
    finally:
        if on_main_thread:
            signal.signal(signal.SIGTERM, previous)
    return code or 0  # a command may return 1: it ran, and some of its work failed


if __name__ == "__main__":
    sys.exit(main())
