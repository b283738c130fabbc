"""Model selection on held-out traffic: the YAML key ``validation`` and ``best_model.zip``.

Like SB3's ``EvalCallback`` (and rl-zoo's ``best_model.zip``), but scored by what the comparison
reports, the average delay (``delay_mean``, s/veh), on SUMO seeds kept apart from the training
and evaluation seeds. An entry such as ::

    validation:
      seeds: [1000, 1001]  # SUMO seeds of the validation episodes
      start: 3600          # first validation after this many network decisions
      every: 360           # and then every this many (validations run when an episode ends);
                           # either also in full episodes of the network: [2, episode]
      tolerance: 1.0       # standard errors: a later policy this close to the lowest mean is kept instead

makes ``sb3-maddpg train`` play the current policy deterministically on each seed, append a row to
``validation.csv`` (``timesteps, delay_mean, delay_<seed>..., seconds, best``; ``timesteps`` counts
network decisions, as the learning curve does) and keep the policy of the
lowest mean delay as ``best_model.zip`` beside ``model.zip`` (the final policy), or a later one that
the seeds cannot tell from it (``tolerance``, below). ``sb3-maddpg
compare --load-best`` evaluates the ``best_model.zip`` of the runs that have one.

A validation saves the policy (a snapshot) and plays it in a fresh process of its own, through
libsumo, while the training goes on (with :func:`sb3_maddpg.training.train`'s ``threads="auto"``, on
one torch thread less meanwhile); its row and ``best_model.zip`` are written once it has ended, in order. A
validation slower than the training's episodes does not hold the training back: the next snapshot
waits its turn (the one after that waits for the first to end). When the training waits for its
validations (at its end, before a checkpoint, and where a result decides whether the training goes
on, ``sb3-maddpg tune``'s pruning), their seeds play on the training's cores too. With ``inline`` it
plays in the training process instead, through traci while the training's own simulation holds this
process's libsumo (about 3x slower per episode on cologne8). Either way a validation scores the same
and leaves the training's random generators as they were, so a run with validation trains exactly as
one without; a checkpoint, and the end of the training, wait for the
validations under way.
"""

from __future__ import annotations

import csv
import itertools
import os
import shutil
import tempfile
import time
import warnings
from collections import deque
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.callbacks import BaseCallback

from sb3_maddpg.checkpoint import random_state, set_random_state
from sb3_maddpg.common.processes import LocalPool, LocalResult, TaskFailed, WorkerDied
from sb3_maddpg.common.utils import write_atomic
from sb3_maddpg.config import ValidationSettings
from sb3_maddpg.envs.errors import SimulationError, SimulationWarning
from sb3_maddpg.envs.network import Network
from sb3_maddpg.envs.sumo import libsumo_in_use
from sb3_maddpg.evaluation import runner
from sb3_maddpg.run_folder import VALIDATION_TEMP

BEST_MODEL = "best_model.zip"
QUEUED = 2  # background validations under way at most (one playing, the next waiting its turn)
CSV = "validation.csv"
FILES = (CSV, BEST_MODEL)  # what a run keeps in its checkpoints


def read_rows(path: Path) -> list[dict[str, str]]:
    """The rows of a ``validation.csv`` (none if it does not exist).

    :param path: the CSV
    """
    if not path.is_file():
        return []
    with path.open(newline="") as file:
        return list(csv.DictReader(file))


def play_candidate(candidate: str, network: Network, seeds: Sequence[int], env_kwargs: Mapping[str, Any]) -> list[Any]:
    """Each seed's mean delay of a saved candidate, or the one-line reason SUMO failed there.

    :param candidate: the candidate's ``model.zip`` (a copy of the run's ``config.yml`` beside it)
    :param network: the network the run trains on
    :param seeds: the validation seeds
    :param env_kwargs: the training's env settings (and the SUMO backend)
    """
    results: list[Any] = []
    for seed in seeds:
        try:
            result = runner.evaluate(candidate, network, seed=seed, env_kwargs=dict(env_kwargs), emissions=False, queues=False)
            results.append(float(result["delay_mean"]))
        except SimulationError as exc:
            results.append(str(exc))
    return results


def standard_error(delays: Sequence[float]) -> float:
    """The standard error of the mean of one validation's delays over its seeds (0 for one seed).

    :param delays: each seed's mean delay
    """
    return float(np.std(delays, ddof=1) / np.sqrt(len(delays))) if len(delays) > 1 else 0.0


# What a validation's fork server imports once: the task's own module (with SB3; 0.22 s per task of tiny
# against 0.56 s with the evaluation runner alone, benchmarks/validation_worker.py) and torch._dynamo (loading
# a model imports it, its optimizers do: 1.3 s of each process otherwise)
WORKER_MODULES = (__name__, "torch._dynamo")


def _play_in_worker(*args: Any) -> list[Any]:
    """:func:`play_candidate` in a validation's own process (a module-level function: the worker imports it)."""
    th.set_num_threads(1)  # a deterministic policy on one episode: nothing for more threads to do
    return play_candidate(*args)


def _split(items: Sequence[int], parts: int) -> list[list[int]]:
    """``items`` in ``parts`` consecutive runs whose lengths differ by one at most (the longer first)."""
    size, extra = divmod(len(items), parts)
    bounds = [i * size + min(i, extra) for i in range(parts + 1)]
    return [list(items[a:b]) for a, b in itertools.pairwise(bounds)]


@dataclass
class _Pending:
    """A validation playing in the background: its decisions, its snapshot's folder, and its seeds in parts, each a task."""

    decisions: int
    folder: Path
    parts: list[list[int]]
    tasks: list[LocalResult]
    seconds: float  # what it cost the training so far (saving the snapshot)


class ValidationCallback(BaseCallback):
    """Validates the policy on held-out SUMO seeds and keeps the best one as ``best_model.zip``.

    The best is the policy of the lowest mean delay, or a later one whose mean lies within
    ``settings.tolerance`` standard errors of it (the lowest row's, over its seeds): of two policies that
    the validation cannot tell apart, the longer-trained (the one-standard-error rule of model selection).
    An early policy of a low mean is often one that a rarer traffic jams: on cologne3 the lowest mean,
    at 4,320 of 10,800 decisions, jammed two of eight other held-out seeds, and the final policy, within
    one standard error of it, none (docs/defaults.md).

    ``validation.csv`` has one row per validation: ``timesteps`` (network decisions so far, the
    unit of the learning curve's column), ``delay_mean`` and ``delay_<seed>`` (s/veh, written in
    full precision), ``seconds`` (the wall-clock time the validation cost the training, part of the
    learning curve's ``time_s``: in the background, saving its snapshot and any wait for its end) and
    ``best`` (1: this policy became ``best_model.zip``). A validation episode that
    SUMO fails scores NaN, with a warning, and the training goes on. A resumed run reads the CSV
    back (restored with the checkpoint) and goes on from its best score; a new run starts without
    one (:func:`sb3_maddpg.training.train` removes an earlier run's files).

    :param settings: when and on which seeds
    :param out_dir: the run's folder (its ``config.yml`` must exist: the validation reads the env settings from it)
    :param network: the network the run trains on
    :param env_kwargs: the training's env settings
    :param steps_per_decision: SB3 timesteps per network decision (one per agent for the shared baselines)
    :param verbose: 1: print each validation's result
    :param announce: called with each validation's result instead (the CLI's console)
    :param proceed: called after each validation with its decisions and mean delay; False stops the
        training there, as a finished one (``sb3-maddpg tune`` prunes a trial so): the training waits for
        each validation
    :param inline: play the validations in the training process (through traci beside the training's
        libsumo) instead of in a process of their own
    :param processes: how many processes the validations may use while the training waits for them (at
        its end, before a checkpoint, for ``proceed``); beside the training they play in one
    :param threads: the training's torch threads, of which it leaves one (down to one) to a validation's process
        while one plays beside it; None: torch's count is left alone. MADDPG's update gives the same bits on any
        count (``tests/test_maddpg_update.py``), so the count may follow the validations' timing
    """

    def __init__(
        self,
        settings: ValidationSettings,
        out_dir: Path,
        network: Network,
        env_kwargs: Mapping[str, Any],
        steps_per_decision: int = 1,
        verbose: int = 0,
        announce: Callable[[str], None] | None = None,
        proceed: Callable[[int, float], bool] | None = None,
        inline: bool = False,
        processes: int = 1,
        threads: int | None = None,
    ) -> None:
        super().__init__(verbose)
        if processes < 1:
            raise ValueError(f"processes must be >= 1, got {processes}")
        if threads is not None and threads < 1:
            raise ValueError(f"threads must be >= 1, got {threads}")
        self.proceed = proceed
        self.inline = inline
        self.processes = processes
        self.threads = threads
        self._pool: LocalPool | None = None
        self._pending: deque[_Pending] = deque()
        self.announce = announce if announce is not None else print if verbose else None
        self.settings = settings
        self.out_dir = out_dir
        self.network = network
        self.env_kwargs = dict(env_kwargs)
        self.steps_per_decision = steps_per_decision
        self.best_delay = np.inf  # the lowest mean delay so far
        self.best_error = 0.0  # its standard error over the seeds
        self.last_delay = np.nan  # the mean delay of the last validation written
        self._next = settings.start
        self._last = -1  # decisions at the last validation

    @property
    def csv_path(self) -> Path:
        """The run's ``validation.csv``."""
        return self.out_dir / CSV

    def _decisions(self) -> int:
        return self.model.num_timesteps // self.steps_per_decision

    def _init_callback(self) -> None:
        rows = read_rows(self.csv_path)
        if rows:  # a resumed run
            delays = [float(row["delay_mean"]) for row in rows]
            if not np.isnan(delays).all():
                lowest = rows[int(np.nanargmin(delays))]
                self.best_delay = float(lowest["delay_mean"])
                try:
                    self.best_error = standard_error([float(lowest[f"delay_{s}"]) for s in self.settings.seeds])
                except (KeyError, ValueError):  # a row of other seeds than these: the lowest alone counts
                    self.best_error = 0.0
            self._last = int(rows[-1]["timesteps"])
            self._next = max(self.settings.start, self._last + self.settings.every)

    def _on_training_start(self) -> None:
        due = self.settings.start * self.steps_per_decision <= self.locals["total_timesteps"]  # a validation in the budget
        if not self.inline and due:
            self._background().start_server()  # its imports (2 s) beside the first episodes, not at the first validation

    def _on_step(self) -> bool:
        self._collect(wait=False)
        go_on = True
        if self._decisions() >= self._next and any(self.locals.get("dones", ())):
            delay = self.validate()
            go_on = self.proceed is None or delay is None or bool(self.proceed(self._last, delay))
        self._share_cores()
        return go_on

    def _share_cores(self) -> None:
        """Torch on one thread less while a validation plays beside the training, on all of them otherwise."""
        if self.threads is None:
            return
        playing = self._pool is not None and self._pool.running() > 0
        threads = max(1, self.threads - 1) if playing else self.threads
        if th.get_num_threads() != threads:
            th.set_num_threads(threads)

    def _on_training_end(self) -> None:
        # A run that stops between episode ends still scores its final policy.
        decisions = self._decisions()
        if decisions >= self.settings.start and decisions != self._last:
            delay = self.validate()
            if self.proceed is not None and delay is not None:
                self.proceed(decisions, delay)
        self.wait()

    def validate(self) -> float | None:
        """Play the current policy on every validation seed, log it, keep it if it is the best; return its
        mean delay (None when it plays in the background: its row is written once it has ended)."""
        start = time.monotonic()
        self.wait(keep=QUEUED - 1)  # validations that fall further behind the training hold it back
        decisions = self._decisions()
        self._last, self._next = decisions, decisions + self.settings.every
        # Saved beside a copy of config.yml, the candidate loads as `evaluate` loads any trained model.
        folder = Path(tempfile.mkdtemp(prefix=VALIDATION_TEMP, dir=self.out_dir))
        try:
            self.model.save(folder / "model.zip")
            shutil.copyfile(self.out_dir / "config.yml", folder / "config.yml")
            if self.inline:
                return self._record(decisions, folder, self._play_here(folder), time.monotonic() - start)
            self._submit(decisions, folder, start)
        except BaseException:
            shutil.rmtree(folder, ignore_errors=True)
            raise
        if self.proceed is None:
            return None  # the training goes on
        self.wait()
        return self.last_delay

    def _play_here(self, folder: Path) -> list[Any]:
        # Loading the candidate re-seeds the global generators (SB3's load calls set_random_seed):
        # the training gets its own states back after the validation.
        generators = random_state(self.model)
        try:
            kwargs = {**self.env_kwargs, "backend": "traci" if libsumo_in_use() else "libsumo"}
            return play_candidate(str(folder / "model.zip"), self.network, self.settings.seeds, kwargs)
        finally:
            set_random_state(self.model, generators)

    def _background(self) -> LocalPool:
        """The pool the validations play in beside the training (made at the first need)."""
        if self._pool is None:
            self._pool = LocalPool(1, preload=WORKER_MODULES)
        return self._pool

    def _submit(self, decisions: int, folder: Path, start: float) -> None:
        pool = self._background()
        kwargs = {**self.env_kwargs, "backend": "libsumo"}  # a process of its own
        # The seeds in as many parts as may play at once when the training waits; beside it they play in turn.
        parts = _split(self.settings.seeds, max(1, min(self.processes, len(self.settings.seeds))))
        tasks = [pool.apply_async(_play_in_worker, (str(folder / "model.zip"), self.network, part, kwargs)) for part in parts]
        self._pending.append(_Pending(decisions, folder, parts, tasks, time.monotonic() - start))

    def _collect(self, wait: bool, keep: int = 0) -> None:
        """Write the rows of the background validations that have ended, in order (``wait``: of all of them
        but the last ``keep``)."""
        while self._pending and ((wait and len(self._pending) > keep) or all(task.ready() for task in self._pending[0].tasks)):
            pending, start = self._pending[0], time.monotonic()
            results: list[Any] = []
            for task, part in zip(pending.tasks, pending.parts, strict=True):
                try:
                    results += task.get()
                except WorkerDied as exc:  # its process was killed: the training goes on
                    results += [str(exc)] * len(part)
                except TaskFailed as exc:  # not SUMO (that is a result): a bug or bad files, as inline it would raise
                    raise RuntimeError(f"the validation at {pending.decisions} decisions failed: {exc}") from None
            self._pending.popleft()  # only now: an interrupted wait leaves it for close() to remove
            self._record(pending.decisions, pending.folder, results, pending.seconds + time.monotonic() - start)

    def wait(self, keep: int = 0) -> None:
        """Wait for the validations under way and write their rows (before a checkpoint, at the end), on
        :attr:`processes` processes: the training's cores are free meanwhile.

        :param keep: leave this many of the latest ones under way
        """
        if len(self._pending) <= keep:
            return
        if self._pool is not None:
            self._pool.processes = self.processes
        try:
            self._collect(wait=True, keep=keep)
        finally:
            if self._pool is not None:
                self._pool.processes = 1  # beside the training again: one at a time
            self._share_cores()

    def close(self) -> None:
        """Stop the validations under way (an interrupted training) and remove their snapshots."""
        if self._pool is not None:
            self._pool.terminate()
        while self._pending:
            shutil.rmtree(self._pending.popleft().folder, ignore_errors=True)
        self._share_cores()  # the training's own count again

    def _record(self, decisions: int, folder: Path, results: Sequence[Any], seconds: float) -> float:
        """Log one validation's results (a delay, or why SUMO failed, per seed) and keep its snapshot if best."""
        delays = []
        for seed, result in zip(self.settings.seeds, results, strict=True):
            if isinstance(result, str):  # one failed episode must not end a long training
                message = f"validation episode on seed {seed} failed, scored NaN: {result}"
                warnings.warn(message, SimulationWarning, stacklevel=2)
            delays.append(float("nan") if isinstance(result, str) else float(result))
        delay = self.last_delay = float(np.mean(delays))
        lowest = bool(delay < self.best_delay)  # False for NaN
        tolerance = self.settings.tolerance
        best = lowest or bool(tolerance > 0 and delay <= self.best_delay + tolerance * self.best_error)
        if lowest:
            self.best_delay, self.best_error = delay, standard_error(delays)
        if best:
            os.replace(folder / "model.zip", self.out_dir / BEST_MODEL)  # same folder: atomic
        shutil.rmtree(folder, ignore_errors=True)
        self._append(decisions, delay, delays, seconds, best)
        self.logger.record("validation/delay_mean", delay)
        self.logger.record("validation/best_delay_mean", self.best_delay)
        if self.announce is not None:
            if lowest:
                kept = ": the lowest so far, saved as best_model.zip"
            elif best:
                kept = (
                    f": within {tolerance:g} standard error of the lowest ({self.best_delay:.2f} ± "
                    f"{self.best_error:.2f}) and trained longer, saved as best_model.zip"
                )
            else:
                kept = f" (lowest {self.best_delay:.2f})"
            self.announce(f"validation at {decisions} decisions: {delay:.2f} s/veh{kept}")
        return delay

    def _append(self, decisions: int, delay: float, delays: Sequence[float], seconds: float, best: bool) -> None:
        rows = read_rows(self.csv_path)
        header = ["timesteps", "delay_mean", *(f"delay_{s}" for s in self.settings.seeds), "seconds", "best"]
        row = [decisions, repr(delay), *(repr(float(d)) for d in delays), f"{seconds:.2f}", int(best)]

        def write(path: Path) -> None:
            with path.open("w", newline="") as file:
                writer = csv.writer(file, lineterminator="\n")
                writer.writerow(header)
                writer.writerows([old.get(k, "") for k in header] for old in rows)
                writer.writerow(row)

        write_atomic(self.csv_path, write)  # a kill mid-write keeps the previous rows


def validation_seconds(out_dir: Path) -> float:
    """Seconds a run spent validating (0 without ``validation.csv``, or from before it recorded them).

    :param out_dir: the run's folder
    """
    return sum(float(row.get("seconds") or 0.0) for row in read_rows(out_dir / CSV))
