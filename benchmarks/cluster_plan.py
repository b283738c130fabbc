"""What a comparison over the RESCO networks costs per task, and how long a cluster takes for all of it.

A comparison's tasks are trainings (one per network, learner and seed) and evaluations (one per
network, controller and seed). This script measures, on this machine, one thread per process:

- each network's episode under fixed-time control (``evaluate``: one evaluation task), and
- each learner's gradient step on that network (its config's entry for it, its batch, a replay
  buffer filled by playing the network),

and costs a training of E episodes as E x (the episode + 360 decisions x the entry's gradient steps per
decision, ``train_freq: auto`` resolved for the network) plus its validations (the entry's schedule
over E episodes, an episode per validation seed: they play in a process beside the training, which
on a cluster shares the task's CPU, so their CPU time is added). It then schedules every task
on a cluster of ``--nodes`` x ``--cores`` single-thread workers, longest first (as ``compare`` queues
them), and prints the per-task costs, the CPU hours and the wall time. Where a serial comparison's
folder is given (``--check DIR``, from ``benchmarks/compare_scaling.py --out``), its measured
training times are printed beside the estimates.

    python benchmarks/cluster_plan.py --episodes 100 --seeds 10 --nodes 100 --cores 16
"""

from __future__ import annotations

import argparse
import heapq
import tempfile
import time
from pathlib import Path
from typing import NamedTuple

import torch as th
from stable_baselines3.common.type_aliases import TrainFrequencyUnit

from sb3_maddpg.algos import algo_spec, default_config_file
from sb3_maddpg.config import ConfigError, ValidationSettings
from sb3_maddpg.envs import Network, episode_decisions
from sb3_maddpg.evaluation.runner import evaluate
from sb3_maddpg.learning_curve import curve_totals
from sb3_maddpg.model_builder import build_model, run_hyperparams
from sb3_maddpg.training_env import make_training_venv
from sb3_maddpg.validation import validation_seconds

RESCO = ("cologne1", "cologne3", "cologne8", "ingolstadt1", "ingolstadt7", "ingolstadt21", "grid4x4", "arterial4x4")
RULES = ("fixed", "max-pressure")


def episode_seconds(scenario: str) -> float:
    """Wall time of one fixed-time episode (an evaluation task)."""
    start = time.perf_counter()
    evaluate("fixed", scenario, seed=0, emissions=False)
    return time.perf_counter() - start


class LearnerCost(NamedTuple):
    """What a learner's training costs on a network beside its episodes."""

    step: float  # seconds per gradient step
    steps_per_decision: float  # gradient steps per network decision (the entry's train_freq, gradient_steps)
    validation: ValidationSettings | None  # the entry's validation
    decisions: int  # the decisions of one episode of the network (arterial4x4: 720, at 5 s)


def update_cost(algo: str, scenario: str, fill: int = 200, steps: int = 20) -> LearnerCost | None:
    """A learner's costs on ``scenario`` with its config's entry, the step timed on a buffer of ``fill``
    decisions of play; None where the learner cannot train there (DQN's joint action space).

    :param algo: the learner
    :param scenario: the catalogue scenario
    :param fill: decisions played before the steps
    :param steps: gradient steps timed
    """
    spec = algo_spec(algo)
    algo_class = spec.load_class()
    hyperparams, where = run_hyperparams(default_config_file(algo), None, scenario, algo_class, None)
    validation = hyperparams.pop("validation", None)
    try:
        venv = make_training_venv(algo, Network.of(scenario), hyperparams["env_kwargs"], 1, 0)
    except (ConfigError, ValueError):
        return None
    try:
        per_decision = venv.num_envs
        decisions = episode_decisions(scenario, **hyperparams["env_kwargs"])
        hyperparams["learning_starts"] = fill * per_decision
        with tempfile.TemporaryDirectory() as tmp:
            model = build_model(algo_class, hyperparams, venv, 0, 0, Path(tmp), where)
            model.learn(fill * per_decision)
            batch = model.batch_size
            model.train(gradient_steps=2, batch_size=batch)
            start = time.perf_counter()
            model.train(gradient_steps=steps, batch_size=batch)
            step = (time.perf_counter() - start) / steps
            # SB3 trains every train_freq steps of the VecEnv (one simulation here: a step is a decision, whose
            # transitions count once per env, a light's with per-light learners) or episodes; gradient_steps -1:
            # one per transition
            in_episodes = model.train_freq.unit == TrainFrequencyUnit.EPISODE
            every = model.train_freq.frequency * (decisions if in_episodes else 1)
            gradient_steps = model.gradient_steps if model.gradient_steps >= 0 else every * per_decision
            settings = ValidationSettings.from_config(validation, where) if validation else None
            return LearnerCost(step, gradient_steps / every, settings, decisions)
    finally:
        venv.close()


def validation_episodes(settings: ValidationSettings | None, episodes: int, decisions: int) -> int:
    """The episodes a training of ``episodes`` plays to validate: an episode per seed at each validation
    (episode ends from ``start`` decisions on, ``every`` apart, and the last policy).

    :param settings: the entry's validation (None: none)
    :param episodes: the training's episodes
    :param decisions: the decisions of one episode
    """
    if settings is None or episodes * decisions < settings.start:
        return 0
    validations, due = 0, settings.start
    for end in range(decisions, episodes * decisions + 1, decisions):
        if end >= due or end == episodes * decisions:
            validations, due = validations + 1, end + settings.every
    return validations * len(settings.seeds)


def makespan(costs: list[float], workers: int) -> float:
    """Wall time of the tasks on ``workers`` workers, longest first, each to the first free worker."""
    free = [0.0] * min(workers, max(len(costs), 1))
    for cost in sorted(costs, reverse=True):
        heapq.heappush(free, heapq.heappop(free) + cost)
    return max(free)


def measured_trainings(folder: Path) -> dict[str, float]:
    """Mean training seconds per episode of each learner in a serial comparison's folder, validation apart."""
    seconds: dict[str, list[float]] = {}
    for run in folder.glob("models/*/seed*"):
        wall, episodes = curve_totals(run)
        if episodes:
            seconds.setdefault(run.parent.name, []).append((wall - validation_seconds(run)) / episodes)
    return {algo: sum(s) / len(s) for algo, s in seconds.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--networks", default=",".join(RESCO), help="catalogue scenarios (default: RESCO's 8)")
    parser.add_argument("--algos", default="maddpg,idqn,ddpg,dqn", help="learners (default: every registered one)")
    parser.add_argument("--episodes", type=int, default=100, help="each training's episodes (default 100, RESCO's)")
    parser.add_argument("--seeds", type=int, default=10, help="seeds per learner and controller (default 10)")
    parser.add_argument("--nodes", type=int, default=100, help="cluster nodes (default 100)")
    parser.add_argument("--cores", type=int, default=16, help="cores per node, one task each (default 16)")
    parser.add_argument("--check", type=Path, help="a serial comparison's folder: its measured trainings beside the estimate")
    args = parser.parse_args()
    th.set_num_threads(1)  # as every worker of a cluster comparison
    networks = [n for n in args.networks.split(",") if n]
    algos = [a for a in args.algos.split(",") if a]

    print(
        f"{'network':<13} {'episode s':>9}  "
        + "  ".join(f"{a + ' ms (/dec)':>17}" for a in algos)
        + f"   training s/episode; minutes per training of {args.episodes} episodes, validations included"
    )
    trainings, evaluations, per_episode = [], [], {}
    for network in networks:
        episode = episode_seconds(network)
        updates = {a: update_cost(a, network) for a in algos}
        costs = {a: episode + u.decisions * u.steps_per_decision * u.step for a, u in updates.items() if u is not None}
        per_episode[network] = costs
        # a training's validations play in a process beside it, which on a cluster shares the task's CPU
        totals = {
            a: args.episodes * costs[a] + validation_episodes(u.validation, args.episodes, u.decisions) * episode
            for a, u in updates.items()
            if u is not None
        }
        cells = "  ".join(
            f"{u.step * 1000:>9.1f} ({u.steps_per_decision:.2f})" if u is not None else f"{'-':>17}" for u in updates.values()
        )
        print(
            f"{network:<13} {episode:>9.2f}  {cells}   "
            + ", ".join(f"{a} {c:.1f}" for a, c in costs.items())
            + "; "
            + ", ".join(f"{a} {t / 60:.0f}" for a, t in totals.items()),
            flush=True,
        )
        trainings += [t for t in totals.values() for _ in range(args.seeds)]
        evaluations += [episode] * (len(costs) + len(RULES)) * args.seeds

    if args.check:
        measured = measured_trainings(args.check)
        estimate = per_episode.get("cologne8", {})
        print("\ncologne8, measured in " + str(args.check) + " against the estimate (s per training episode):")
        for algo, seconds in sorted(measured.items()):
            print(f"  {algo}: measured {seconds:.2f}, estimated {estimate.get(algo, float('nan')):.2f}")

    workers = args.nodes * args.cores
    tasks = trainings + evaluations
    cpu = sum(tasks)
    print(
        f"\n{len(networks)} networks x {len(algos)} learners x {args.seeds} seeds, {args.episodes} episodes each "
        f"({len(trainings)} trainings where the learner trains, {len(evaluations)} evaluations):"
    )
    print(f"  CPU time: {cpu / 3600:.1f} core-hours; the longest task: {max(tasks) / 60:.1f} min")
    span = makespan(tasks, workers)
    print(f"  on {args.nodes} nodes x {args.cores} cores ({workers} workers): {span / 60:.1f} min, longest first")
    # the fewest nodes whose wall time is the longest task's: more only idle
    fewest = next((n for n in range(1, args.nodes + 1) if makespan(tasks, n * args.cores) <= max(tasks) * (1 + 1e-9)), None)
    for nodes in sorted({1, 2, 3, 4, *((fewest - 1, fewest) if fewest else ())} - {0}):
        if nodes <= args.nodes:
            wall = makespan(tasks, nodes * args.cores)
            print(f"  on {nodes} {args.cores}-core node{'s' if nodes > 1 else ''}: {wall / 3600:.1f} h ({wall / 60:.0f} min)")
    if fewest:
        print(f"  {fewest} nodes run it in the longest task's time")
    else:
        print(f"  more than {args.nodes} nodes would be needed to run it in the longest task's time")


if __name__ == "__main__":
    main()
