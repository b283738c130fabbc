"""A comparison's folder: where its files are, and how compare.json and the evaluations are read back."""

from __future__ import annotations

import csv
import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from sb3_maddpg import config as cfg
from sb3_maddpg.envs.network import Network
from sb3_maddpg.validation import BEST_MODEL

COMPARE_JSON = "compare.json"


@dataclass(frozen=True)
class ComparisonFolder:
    """Where a comparison keeps its files.

    :param root: the comparison's folder
    """

    root: Path

    def run_dir(self, algo: str, seed: int) -> Path:
        """The training run of a learner on a seed (``train``'s output folder).

        :param algo: the learner
        :param seed: its training seed
        """
        return self.root / "models" / algo / f"seed{seed}"

    def model(self, algo: str, seed: int) -> Path:
        """The run's final model, ``model.zip``: the training is done once it exists.

        :param algo: the learner
        :param seed: its training seed
        """
        return self.run_dir(algo, seed) / "model.zip"

    def policy(self, algo: str, seed: int, load_best: bool) -> Path:
        """The model to evaluate: the run's ``best_model.zip`` with ``load_best`` where it validated, else ``model.zip``.

        :param algo: the learner
        :param seed: its training seed
        :param load_best: prefer the validated best model
        """
        best = self.run_dir(algo, seed) / BEST_MODEL
        return best if load_best and best.is_file() else self.model(algo, seed)

    def diverged(self, algo: str, seed: int) -> Path:
        """The run's ``diverged.json``, written instead of a model when the training diverged.

        :param algo: the learner
        :param seed: its training seed
        """
        return self.run_dir(algo, seed) / "diverged.json"

    def evaluation(self, controller: str, seed: int) -> Path:
        """The result of one evaluation (JSON).

        :param controller: a rule-based controller's name or a learner's
        :param seed: the evaluation seed
        """
        return self.root / "evals" / controller / f"seed{seed}.json"


def read_json_object(path: Path, what: str, remedy: str) -> dict[str, Any]:
    """A JSON object of the comparison's folder; a ConfigError naming the file, and the remedy, if it is damaged.

    :param path: the file
    :param what: what it should hold, for the message
    :param remedy: what the user can do, for the message
    """
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise cfg.ConfigError(f"{path} is damaged ({' '.join(str(exc).split())}): {remedy}") from None
    if not isinstance(data, dict):
        raise cfg.ConfigError(f"{path} is not {what}: {remedy}")
    return data


def read_settings(out_dir: str | Path) -> dict[str, Any] | None:
    """The compare.json of a comparison folder, or None if it has none.

    :param out_dir: the comparison's folder
    """
    path = Path(out_dir) / COMPARE_JSON
    if not path.is_file():
        return None
    return read_json_object(path, "the settings of a comparison", "restore it, or use another --out")


def folder_network(out_dir: str | Path) -> tuple[Network, dict[str, Any]]:
    """The network of the comparison in a folder (to resume it without naming it again), its files
    checked, and the comparison's settings (compare.json).

    :param out_dir: the comparison's folder
    """
    settings = read_settings(out_dir)
    if settings is None:
        raise cfg.ConfigError(
            f"{out_dir} holds no comparison to resume (no {COMPARE_JSON}): name the network with --scenario, "
            "--net-file/--route-file or --sumocfg"
        )
    if settings.get("network") is not None:
        return Network.from_record(settings["network"], str(Path(out_dir) / COMPARE_JSON)), settings
    return Network.of(settings.get("scenario")), settings


def record_name(record: Any) -> str:
    """A network record's name, for messages (a damaged record has none).

    :param record: a :meth:`~sb3_maddpg.envs.network.Network.record`, as read back
    """
    return record.get("name") if isinstance(record, Mapping) else "a damaged record"


def read_learning_curve(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(episode numbers, episode team rewards) of a training's learning_curve.csv (empty if missing).

    :param path: the CSV file
    """
    if not path.is_file():
        return np.zeros(0), np.zeros(0)
    with path.open(newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("reward")]
    return np.array([int(r["episode"]) for r in rows]), np.array([float(r["reward"]) for r in rows])
