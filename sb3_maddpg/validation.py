"""Model selection on held-out traffic: the YAML key ``validation`` and ``best_model.zip``.

Like SB3's ``EvalCallback`` (and rl-zoo's ``best_model.zip``), but scored by what the comparison
reports, the average delay (``delay_mean``, s/veh), on SUMO seeds kept apart from the training
and evaluation seeds. An entry such as ::

    validation:
      seeds: [1000, 1001]  # SUMO seeds of the validation episodes
      start: 3600          # first validation after this many network decisions
      every: 360           # and then every this many (validations run when an episode ends)

makes ``sb3-maddpg train`` play the current policy deterministically on each seed, append a row to
``validation.csv`` (``timesteps, delay_mean, delay_<seed>..., seconds, best``; ``timesteps`` counts
network decisions, as the learning curve does) and keep the policy of the
lowest mean delay as ``best_model.zip`` beside ``model.zip`` (the final policy). ``sb3-maddpg
compare --load-best`` evaluates the ``best_model.zip`` of the runs that have one.

A validation episode runs in the training process: through traci while the training's own
simulation holds this process's libsumo, else through libsumo (both give the same traffic). It
leaves the training's random generators as they were, so a run with validation trains exactly as
one without.
"""

from __future__ import annotations

import csv
import os
import shutil
import tempfile
import time
import warnings
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from sb3_maddpg.checkpoint import random_state, set_random_state
from sb3_maddpg.common.utils import write_atomic
from sb3_maddpg.config import ValidationSettings
from sb3_maddpg.envs.errors import SimulationError, SimulationWarning
from sb3_maddpg.envs.network import Network
from sb3_maddpg.envs.sumo import libsumo_in_use
from sb3_maddpg.evaluation import runner
from sb3_maddpg.run_folder import VALIDATION_TEMP

BEST_MODEL = "best_model.zip"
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


class ValidationCallback(BaseCallback):
    """Validates the policy on held-out SUMO seeds and keeps the best one as ``best_model.zip``.

    ``validation.csv`` has one row per validation: ``timesteps`` (network decisions so far, the
    unit of the learning curve's column), ``delay_mean`` and ``delay_<seed>`` (s/veh, written in
    full precision), ``seconds`` (the validation's wall-clock time, part of the learning curve's
    ``time_s``) and ``best`` (1: this policy became ``best_model.zip``). A validation episode that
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
        training there, as a finished one (``sb3-maddpg tune`` prunes a trial so)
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
    ) -> None:
        super().__init__(verbose)
        self.proceed = proceed
        self.announce = announce if announce is not None else print if verbose else None
        self.settings = settings
        self.out_dir = out_dir
        self.network = network
        self.env_kwargs = dict(env_kwargs)
        self.steps_per_decision = steps_per_decision
        self.best_delay = np.inf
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
            self.best_delay = float(np.nanmin(delays)) if not np.isnan(delays).all() else np.inf
            self._last = int(rows[-1]["timesteps"])
            self._next = max(self.settings.start, self._last + self.settings.every)

    def _on_step(self) -> bool:
        if self._decisions() >= self._next and any(self.locals.get("dones", ())):
            delay = self.validate()
            return self.proceed is None or bool(self.proceed(self._last, delay))
        return True

    def _on_training_end(self) -> None:
        # A run that stops between episode ends still scores its final policy.
        decisions = self._decisions()
        if decisions >= self.settings.start and decisions != self._last:
            delay = self.validate()
            if self.proceed is not None:
                self.proceed(decisions, delay)

    def validate(self) -> float:
        """Play the current policy on every validation seed, log it, keep it if it is the best; return its mean delay."""
        start = time.monotonic()
        decisions = self._decisions()
        # Loading the candidate re-seeds the global generators (SB3's load calls set_random_seed):
        # the training gets its own states back after the validation.
        generators = random_state(self.model)
        try:
            # Saved beside a copy of config.yml, the candidate loads as `evaluate` loads any trained model.
            with tempfile.TemporaryDirectory(prefix=VALIDATION_TEMP, dir=self.out_dir) as tmp:
                candidate = Path(tmp) / "model.zip"
                self.model.save(candidate)
                shutil.copyfile(self.out_dir / "config.yml", Path(tmp) / "config.yml")
                delays = [self._play(candidate, seed) for seed in self.settings.seeds]
                delay = float(np.mean(delays))
                best = bool(delay < self.best_delay)  # False for NaN
                if best:
                    self.best_delay = delay
                    os.replace(candidate, self.out_dir / BEST_MODEL)  # same folder: atomic
        finally:
            set_random_state(self.model, generators)
        self._append(decisions, delay, delays, time.monotonic() - start, best)
        self.logger.record("validation/delay_mean", delay)
        self.logger.record("validation/best_delay_mean", self.best_delay)
        if self.announce is not None:
            kept = ": the best so far, saved as best_model.zip" if best else f" (best {self.best_delay:.2f})"
            self.announce(f"validation at {decisions} decisions: {delay:.2f} s/veh{kept}")
        self._last, self._next = decisions, decisions + self.settings.every
        return delay

    def _play(self, candidate: Path, seed: int) -> float:
        kwargs = {**self.env_kwargs, "backend": "traci" if libsumo_in_use() else "libsumo"}
        try:
            result = runner.evaluate(str(candidate), self.network, seed=seed, env_kwargs=kwargs, emissions=False)
            return float(result["delay_mean"])
        except SimulationError as exc:  # one failed episode must not end a long training
            warnings.warn(f"validation episode on seed {seed} failed, scored NaN: {exc}", SimulationWarning, stacklevel=2)
            return float("nan")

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
