"""``compare()``: train, evaluate and tabulate a comparison (the rules: :mod:`sb3_maddpg.compare`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from contextlib import nullcontext
from pathlib import Path
from typing import Any

from rich.console import Console

from sb3_maddpg import plotting
from sb3_maddpg.common.utils import write_json_atomic
from sb3_maddpg.compare.folder import COMPARE_JSON, ComparisonFolder, folder_network, read_learning_curve
from sb3_maddpg.compare.parallel import is_parallel, parse_jobs, run_parallel
from sb3_maddpg.compare.progress import ProgressBar
from sb3_maddpg.compare.settings import (
    check_resumable,
    check_trained_runs,
    parse_controllers,
    parse_seeds,
    resolve_settings,
)
from sb3_maddpg.compare.table import best_controller, is_scored, summarize, write_long_table, write_table
from sb3_maddpg.compare.tasks import evaluate_controller, finished_training, train_learner
from sb3_maddpg.envs.joint_env import make_parallel_env
from sb3_maddpg.envs.network import Network
from sb3_maddpg.runs import versions


def compare(
    network: str | Network | None,
    controllers: str | Sequence[str] | None,
    out_dir: str | Path,
    *,
    env_kwargs: Mapping[str, Any] | None = None,
    seeds: str | Sequence[int] | None = None,
    timesteps: int | None = None,
    load_best: bool = False,
    retrain_mismatched: bool = False,
    progress: bool = True,
    console: Console | None = None,
    jobs: int | None = None,
    ray: bool | str = False,
    config_key: str | None = None,
) -> dict[str, Any]:
    """Train, evaluate and tabulate a comparison (see :mod:`sb3_maddpg.compare`); resumable.

    Returns the settings, the table's rows, the written files and a line per failed task (``failed``:
    only a parallel run goes on past a task that raises; the next call runs the failed tasks again).

    :param network: a catalogue scenario's name or a :class:`~sb3_maddpg.envs.network.Network`; None
        resumes the comparison in ``out_dir`` on its recorded network, with its recorded env settings,
        controllers, seeds and budget wherever they are not given
    :param controllers: rule-based controllers and learners (``"fixed,max-pressure,maddpg"`` or a list;
        None: :func:`~sb3_maddpg.compare.settings.default_controllers`)
    :param out_dir: the comparison's folder (created, or resumed)
    :param env_kwargs: env settings over the MADDPG configuration's (``begin``, ``end``, ``preset``, ...)
    :param seeds: training and evaluation seeds (default: 0, 1, 2)
    :param timesteps: every learner's training budget (default: MADDPG's ``n_timesteps`` for the scenario)
    :param load_best: evaluate the ``best_model.zip`` of learners that validate (see :mod:`sb3_maddpg.compare`)
    :param retrain_mismatched: train again the runs in ``out_dir`` that do not match the comparison (another
        budget, hyperparameters, env settings, seed or network), each replaced as ``train --overwrite`` does;
        without it such a run is a ConfigError naming it and what differs
    :param progress: show the overall progress bar and SB3's per training
    :param console: where the progress bar is drawn (default: rich's)
    :param jobs: run the trainings and evaluations as separate tasks, this many at a time, each in a fresh
        worker process (:mod:`~sb3_maddpg.compare.parallel`; None or 1 without ``ray``: one after another here)
    :param ray: run the tasks on Ray: True for a local Ray (``jobs`` CPUs, default all), or a cluster's
        address (``ray.init(address=...)``; ``jobs`` default: the cluster's CPUs)
    :param config_key: every learner's entry in its ``configs/<algo>.yml`` (``"default"``: the untuned
        default, no scenario entry; None: the scenario's entry, else ``default``; resumed: the comparison's)
    """
    parse_jobs(jobs)
    if network is None:  # resume: what is not given is the comparison's
        network, previous = folder_network(out_dir)
        env_kwargs = previous.get("env_overrides") if env_kwargs is None else env_kwargs
        controllers = previous.get("controllers") if controllers is None else controllers
        seeds = previous.get("seeds") if seeds is None else seeds
        timesteps = previous.get("timesteps") if timesteps is None else timesteps
        config_key = previous.get("config_key") if config_key is None else config_key
    names, seed_list = parse_controllers(controllers), parse_seeds((0, 1, 2) if seeds is None else seeds)
    network = Network.of(network)
    settings = {**resolve_settings(network, names, seed_list, timesteps, env_kwargs, config_key), "load_best": load_best}
    make_parallel_env(network, **settings["env_kwargs"]).close()  # bad files or lights fail before anything is written
    folder = ComparisonFolder(Path(out_dir))
    check_resumable(folder, settings)
    retrain = set(check_trained_runs(folder, settings, retrain_mismatched))
    write_json_atomic(folder.root / COMPARE_JSON, {**settings, "versions": versions()})

    learners = settings["learners"]
    bar = ProgressBar(len(learners) * len(seed_list) + len(names) * len(seed_list), progress, console)
    results: dict[str, dict[int, dict[str, Any] | None]] = {n: {} for n in names}
    failed: list[str] = []
    if is_parallel(jobs, ray):
        with bar.progress:
            results, failed = run_parallel(folder, settings, network, retrain, bar, jobs=jobs, ray=ray)
    else:
        _run_serial(folder, settings, network, retrain, bar, progress, results)

    rows = summarize(results)
    csv_path, md_path = write_table(folder, rows, settings)
    long_path = write_long_table(folder, results, settings)
    curves = {a: [read_learning_curve(folder.run_dir(a, s) / "learning_curve.csv") for s in seed_list] for a in learners}
    series = {n: [r["series"] for r in per_seed.values() if r and r.get("series")] for n, per_seed in results.items()}
    figures = plotting.plot_comparison(folder.root, curves, series, scenario=network.label, controllers=names)
    figures["per_light_delay"] = _per_light_figure(folder, rows, results, learners, network.label)
    files = {"csv": csv_path, "long_csv": long_path, "md": md_path, **figures}
    return {"settings": settings, "rows": rows, "files": files, "failed": failed}


def _run_serial(
    folder: ComparisonFolder,
    settings: Mapping[str, Any],
    network: Network,
    retrain: set[tuple[str, int]],
    bar: ProgressBar,
    progress: bool,
    results: dict[str, dict[int, dict[str, Any] | None]],
) -> None:
    """The trainings, then the evaluations, one after another in this process (filling ``results``)."""
    names, seed_list = settings["controllers"], settings["seeds"]
    with bar.progress:
        for algo in settings["learners"]:
            for seed in seed_list:
                bar.step(f"train {algo} (seed {seed})")
                again = (algo, seed) in retrain
                fresh = not finished_training(folder, algo, seed, again)
                with bar.paused() if (fresh and progress) else nullcontext():
                    train_learner(folder, algo, settings, seed, progress, network, retrain=again)
                bar.done()
        for name in names:
            for seed in seed_list:
                bar.step(f"evaluate {name} (seed {seed})")
                results[name][seed] = evaluate_controller(folder, name, settings, seed, network)
                bar.done()


def _per_light_figure(
    folder: ComparisonFolder,
    rows: Sequence[Mapping[str, Any]],
    results: Mapping[str, Mapping[int, Mapping[str, Any] | None]],
    learners: Sequence[str],
    label: str,
) -> Path:
    """per_light_delay.png: fixed-time against the best learner (or, without one, the best other
    controller), over the seeds that count in the table and whose evaluation has per-light figures."""
    best = best_controller(rows, learners)
    shown = [c for c in dict.fromkeys(("fixed", best)) if c in results]
    per_light = {c: [r["per_light"] for r in results[c].values() if is_scored(r) and r.get("per_light")] for c in shown}
    return plotting.plot_per_light_delay(
        folder.root / plotting.PER_LIGHT_FIGURE,
        per_light,
        worst_of=best,
        best_label="best learner" if best in learners else "best controller",
        scenario=label,
    )
