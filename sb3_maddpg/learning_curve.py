"""The learning curve: ``learning_curve.csv``, one row per finished training episode, and the same
episodes in SB3's Monitor format (``monitor.csv``), which SB3's ``load_results``/``results_plotter``
and rl-zoo3's ``plot_train`` read.
"""

from __future__ import annotations

import csv
import time
from pathlib import Path

from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.monitor import Monitor, ResultsWriter

MONITOR = Monitor.EXT  # "monitor.csv", beside the learning curve
MONITOR_KEYS = ("teleports", "gridlock", "sim_error")  # Monitor's info_keywords columns


class LearningCurveCallback(BaseCallback):
    """Appends one CSV row per finished training episode (Monitor's episode statistics plus the traffic's health).

    ``timesteps`` counts network decisions (summed over parallel simulations) for every algorithm.
    ``teleports``, ``gridlock`` (1: the episode was cut off because the network deadlocked) and
    ``sim_error`` (SUMO's message when it crashed and the episode was cut short) come from the
    episode's last ``info`` (the first agent's, for the shared baselines); TensorBoard gets them as
    ``traffic/teleports``, ``traffic/gridlocks`` and ``traffic/sim_errors``, per episode, averaged
    over each log interval.

    ``monitor.csv`` beside it holds the same episodes in SB3's Monitor format (``r``, ``l``, ``t`` =
    training seconds, and the three traffic columns). It is derived from the learning curve: a
    resumed run writes it again from the curve as the checkpoint left it, then goes on appending.

    :param path: the CSV file
    :param steps_per_decision: SB3 timesteps per network decision (one per agent for the shared baselines)
    :param episodes: episodes the CSV already holds (a resumed run appends after them)
    :param elapsed: training seconds before this run (a resumed run's ``time_s`` goes on from there)
    :param env_id: what Monitor's header names as the env (the network)
    """

    FIELDS = ("episode", "timesteps", "reward", "length", "time_s", "teleports", "gridlock", "sim_error")

    def __init__(
        self, path: Path, steps_per_decision: int = 1, episodes: int = 0, elapsed: float = 0.0, env_id: str = ""
    ) -> None:
        super().__init__()
        self.path = path
        self.monitor_path = path.with_name(MONITOR)
        self.env_id = env_id
        self.steps_per_decision = steps_per_decision
        self.episodes = episodes
        self._elapsed_before = elapsed
        self._start = time.time()

    @property
    def elapsed(self) -> float:
        """Training seconds so far."""
        return self._elapsed_before + time.time() - self._start

    def _on_training_start(self) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = self.path.open("a" if self.episodes else "w", newline="")
        self._writer = csv.writer(self._file)
        if not self.episodes:
            self._writer.writerow(self.FIELDS)
        self._start = time.time()
        self._monitor = ResultsWriter(
            str(self.monitor_path),
            header={"t_start": self._start - self._elapsed_before, "env_id": self.env_id},
            extra_keys=MONITOR_KEYS,
        )
        if self.episodes:  # resumed: the episodes up to the checkpoint, from the curve it restored
            with self.path.open(newline="") as curve:
                for row in csv.DictReader(curve):
                    self._monitor.write_row(
                        {"r": float(row["reward"]), "l": int(row["length"]), "t": float(row["time_s"]), **_traffic(row)}
                    )

    def _on_step(self) -> bool:
        for info in self.locals.get("infos", []):
            episode = info.get("episode")
            if episode is not None:
                self.episodes += 1
                teleports, gridlock = int(info.get("teleports", 0)), bool(info.get("gridlock", False))
                error = " ".join(str(info.get("sim_error", "")).split())
                self._writer.writerow(
                    [
                        self.episodes,
                        self.num_timesteps // self.steps_per_decision,
                        f"{episode['r']:.6g}",
                        episode["l"],
                        f"{self.elapsed:.2f}",
                        teleports,
                        int(gridlock),
                        error,
                    ]
                )
                self._file.flush()
                row = {"teleports": teleports, "gridlock": int(gridlock), "sim_error": error}
                self._monitor.write_row({"r": episode["r"], "l": episode["l"], "t": round(self.elapsed, 6), **row})
                self.logger.record_mean("traffic/teleports", teleports)
                self.logger.record_mean("traffic/gridlocks", int(gridlock))
                self.logger.record_mean("traffic/sim_errors", int(bool(error)))
        return True

    def _on_training_end(self) -> None:
        self.close()

    def close(self) -> None:
        """Close the CSV (SB3 skips ``_on_training_end`` when learning raises)."""
        file = getattr(self, "_file", None)
        if file is not None and not file.closed:
            file.close()
        monitor = getattr(self, "_monitor", None)
        if monitor is not None:
            monitor.close()


def curve_totals(run: Path) -> tuple[float, int]:
    """A run's wall-clock seconds (its learning curve's last ``time_s``, validation included) and its
    finished episodes; ``(0.0, 0)`` before its first episode.

    :param run: the run's folder
    """
    path = run / "learning_curve.csv"
    if not path.is_file():
        return 0.0, 0
    with path.open(newline="") as file:
        rows = list(csv.DictReader(file))
    return (float(rows[-1]["time_s"]), len(rows)) if rows else (0.0, 0)


def _traffic(row: dict[str, str]) -> dict[str, object]:
    return {"teleports": int(row["teleports"]), "gridlock": int(row["gridlock"]), "sim_error": row["sim_error"]}
