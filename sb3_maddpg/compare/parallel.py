"""A comparison's tasks on a pool of worker processes (``--jobs N``, ``--ray``): one task list, one loop.

The trainings are queued first (the longest tasks), then the rule-based controllers' evaluations; a
learner's evaluation on a seed is queued once its training on that seed has ended. At most the pool's
size run at once, each in a fresh process. What is already done is not queued (the same checks as the
serial run's), so a stopped comparison resumes where it stopped, whatever the number of jobs. A task
that fails (raises, or its worker is killed) is recorded in the result as ``{"failed": message}`` (the
table marks its row) and the others go on; nothing of it is kept, so the next call runs it again.
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sb3_maddpg.common.threads import pin_threads
from sb3_maddpg.compare.folder import ComparisonFolder
from sb3_maddpg.compare.pools import LocalPool, TaskFailed, TaskResult, WorkerDied, one_line, ray_pool
from sb3_maddpg.compare.progress import ProgressBar
from sb3_maddpg.compare.table import FAILED
from sb3_maddpg.compare.tasks import evaluate_controller, finished_evaluation, finished_training, train_learner
from sb3_maddpg.envs.network import Network

_POLL_S = 0.2
# What every worker's fork server imports once: the tasks' modules, and torch._dynamo, which torch's
# optimizers import on first use (seconds that every task would spend again)
_PRELOAD = (__name__, "torch._dynamo")


@dataclass(frozen=True)
class Task:
    """One training or evaluation of a comparison.

    :param kind: ``"train"`` or ``"evaluate"``
    :param name: the learner or controller
    :param seed: the seed
    """

    kind: str
    name: str
    seed: int

    def __str__(self) -> str:
        return f"{self.kind} {self.name} (seed {self.seed})"


def run_task(task: Task, root: str, settings: Mapping[str, Any], network: Network, retrain: bool) -> Any:
    """A worker's task (a module-level function: workers import it): train_learner's or evaluate_controller's value.

    :param task: what to do
    :param root: the comparison's folder
    :param settings: the comparison's settings
    :param network: its network
    :param retrain: train again over a mismatched run (trainings)
    """
    pin_threads(1)  # several workers share the cores
    folder = ComparisonFolder(Path(root))
    if task.kind == "train":
        return train_learner(folder, task.name, settings, task.seed, False, network, retrain=retrain)
    return evaluate_controller(folder, task.name, settings, task.seed, network)


def _message(exc: BaseException) -> str:
    if isinstance(exc, (TaskFailed, WorkerDied)):
        return str(exc)
    return f"{type(exc).__name__}: {one_line(exc)}"[:500]


class _Run:
    """The state of one parallel run: the tasks waiting, the results, the failures."""

    def __init__(
        self, folder: ComparisonFolder, settings: Mapping[str, Any], retrain: set[tuple[str, int]], bar: ProgressBar
    ) -> None:
        self.names, seeds = settings["controllers"], settings["seeds"]
        self.bar = bar
        self.results: dict[str, dict[int, dict[str, Any] | None]] = {n: dict.fromkeys(seeds) for n in self.names}
        self.failed: list[str] = []
        self.waiting: list[Task] = []
        for algo in settings["learners"]:
            for seed in seeds:
                if finished_training(folder, algo, seed, (algo, seed) in retrain):
                    bar.done()
                else:
                    self.waiting.append(Task("train", algo, seed))
        training = {(t.name, t.seed) for t in self.waiting}
        for name in self.names:
            for seed in seeds:
                if (name, seed) in training:
                    continue  # queued once its training ends
                done, result = finished_evaluation(folder, name, settings, seed)
                if done:
                    self.results[name][seed] = result
                    bar.done()
                else:
                    self.waiting.append(Task("evaluate", name, seed))

    def fail(self, task: Task, message: str) -> None:
        """Record a failed task (and, for a training, its evaluation).

        :param task: the task
        :param message: what went wrong, one line
        """
        self.failed.append(f"{task} failed: {message}")
        self.results[task.name][task.seed] = {FAILED: message}
        self.bar.done()
        if task.kind == "train":
            self.fail(Task("evaluate", task.name, task.seed), "its training failed")

    def finish(self, task: Task, value: Any) -> None:
        """Record a task's value: an evaluation's result; a training's, its evaluation queued (or, diverged, None).

        :param task: the task
        :param value: what :func:`run_task` returned
        """
        self.bar.done()
        if task.kind == "evaluate":
            self.results[task.name][task.seed] = value
        elif value:
            self.waiting.insert(0, Task("evaluate", task.name, task.seed))  # before the queue: its model is ready
        else:  # diverged: not evaluated
            self.results[task.name][task.seed] = None
            self.bar.done()


def run_parallel(
    folder: ComparisonFolder,
    settings: Mapping[str, Any],
    network: Network,
    retrain: set[tuple[str, int]],
    bar: ProgressBar,
    *,
    jobs: int | None,
    ray: bool | str = False,
) -> tuple[dict[str, dict[int, dict[str, Any] | None]], list[str]]:
    """Run a comparison's trainings and evaluations on a pool; the evaluations' results (controller -> seed,
    in the serial run's order) and a line per failed task.

    :param folder: the comparison's files
    :param settings: its settings (the learners, controllers and seeds)
    :param network: its network
    :param retrain: the (learner, seed) runs to train again
    :param bar: the overall progress bar
    :param jobs: tasks at once (None with ``ray``: the Ray cluster's CPUs)
    :param ray: False for local processes; True for a local Ray; a Ray cluster's address
    """
    run = _Run(folder, settings, retrain, bar)
    if not run.waiting:
        return run.results, run.failed
    pools = ray_pool(None if ray is True else ray, jobs, _PRELOAD) if ray is not False else _local_pool(jobs or 1)
    with pools as (pool, size):
        running: dict[Task, TaskResult] = {}
        try:
            while run.waiting or running:
                while run.waiting and len(running) < size:
                    task = run.waiting.pop(0)
                    args = (task, str(folder.root), dict(settings), network, (task.name, task.seed) in retrain)
                    running[task] = pool.apply_async(run_task, args)
                bar.step(f"{len(running)} running: {', '.join(map(str, running))}")
                time.sleep(_POLL_S)
                for task in [t for t, handle in running.items() if handle.ready()]:
                    try:
                        value = running.pop(task).get()
                    except Exception as exc:  # the task's failure (a worker's exception, its death), not this loop's
                        run.fail(task, _message(exc))
                    else:
                        run.finish(task, value)
        except BaseException:
            pool.terminate()  # Ctrl-C: the workers stop, cleaning up as train does
            raise
    return run.results, run.failed


@contextmanager
def _local_pool(jobs: int) -> Iterator[tuple[LocalPool, int]]:
    """A :class:`LocalPool` whose fork server has imported the tasks' modules, and its size; terminated on exit."""
    pool = LocalPool(jobs, preload=_PRELOAD)
    try:
        yield pool, jobs
    finally:
        pool.terminate()


def parse_jobs(jobs: int | None) -> int | None:
    """``jobs`` checked: None or a positive integer (a ValueError otherwise, one line).

    :param jobs: ``--jobs``
    """
    if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1):
        raise ValueError(f"--jobs must be a positive number of worker processes, not {jobs!r}")
    return jobs


def is_parallel(jobs: int | None, ray: bool | str | None) -> bool:
    """Whether the tasks go to a pool (``--jobs`` above 1, or ``--ray``) rather than run one after another here.

    :param jobs: ``--jobs``
    :param ray: ``--ray``
    """
    return (ray not in (None, False)) or (jobs or 1) > 1
