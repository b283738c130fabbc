"""A comparison's two tasks, each done once (a resumed comparison skips what is done): train one
learner on one seed, recording a diverged training, and evaluate one controller on one seed."""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from sb3_maddpg import algos, training
from sb3_maddpg import config as cfg
from sb3_maddpg.common.utils import write_json_atomic
from sb3_maddpg.compare.folder import ComparisonFolder, read_json_object
from sb3_maddpg.divergence import non_finite_parameters
from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.network import Network
from sb3_maddpg.evaluation import evaluate


def _is_nan_error(exc: BaseException) -> bool:
    if isinstance(exc, (cfg.ConfigError, ScenarioError)):  # bad input, not divergence
        return False
    return isinstance(exc, FloatingPointError) or re.search(r"\bnan\b", str(exc), re.IGNORECASE) is not None


def _has_finite_weights(model_path: Path, algo: str) -> bool:
    return not non_finite_parameters(algos.algo_spec(algo).load_class().load(model_path, device="cpu"))


def train_learner(
    folder: ComparisonFolder,
    algo: str,
    settings: Mapping[str, Any],
    seed: int,
    progress_bar: bool,
    network: Network,
    retrain: bool = False,
) -> bool:
    """Train one learner on one seed unless done (or ``retrain``); return False if this training diverged.

    :param folder: the comparison's files
    :param algo: a registered learner's name
    :param settings: from :func:`~sb3_maddpg.compare.settings.resolve_settings`
    :param seed: the training seed
    :param progress_bar: show SB3's progress bar
    :param network: the comparison's network
    :param retrain: train again over the finished run there (one that does not match the comparison:
        :func:`~sb3_maddpg.compare.settings.check_trained_runs`), as ``train --overwrite`` replaces a run: the
        old run stays as it is until the new one has saved its model
    """
    marker, model = folder.diverged(algo, seed), folder.model(algo, seed)
    if finished_training(folder, algo, seed, retrain):
        return not marker.is_file()
    error = None
    try:
        training.train(
            algo,
            network,
            folder.run_dir(algo, seed),
            env_kwargs=settings.get("env_overrides"),
            config_key=settings.get("config_key"),
            timesteps=settings["timesteps"],
            seed=seed,
            overwrite=retrain,
            progress_bar=progress_bar,
        )
    except (FloatingPointError, ValueError) as exc:
        if not _is_nan_error(exc):
            raise
        error = f"{type(exc).__name__}: {' '.join(str(exc).split())[:500]}"
    if error is None and not _has_finite_weights(model, algo):
        error = "the trained model has non-finite (NaN or infinite) weights"
        model.unlink()  # this training's: a diverged model must not pass for a finished one
    if error is None:
        return True
    # A retraining that raised left the old run as it was; the marker, this comparison's result, now counts.
    write_json_atomic(marker, {"algo": algo, "seed": seed, "error": error})
    return False


def finished_training(folder: ComparisonFolder, algo: str, seed: int, retrain: bool = False) -> bool:
    """Whether a training is done: its model.zip is there (and is not to be retrained), or its diverged.json.

    :param folder: the comparison's files
    :param algo: a registered learner's name
    :param seed: the training seed
    :param retrain: the run there is to be trained again
    """
    return folder.diverged(algo, seed).is_file() or (folder.model(algo, seed).is_file() and not retrain)


def finished_evaluation(
    folder: ComparisonFolder, controller: str, settings: Mapping[str, Any], seed: int
) -> tuple[bool, dict[str, Any] | None]:
    """(True, its result) if an evaluation is done (the result None for a learner whose training diverged),
    else (False, None).

    :param folder: the comparison's files
    :param controller: a rule-based controller's name or a learner's
    :param settings: from :func:`~sb3_maddpg.compare.settings.resolve_settings`
    :param seed: the evaluation seed
    """
    path = folder.evaluation(controller, seed)
    learner = controller in algos.ALGOS
    if learner and folder.diverged(controller, seed).is_file():
        return True, None
    model = folder.policy(controller, seed, settings.get("load_best", False)) if learner else None
    # A model retrained after its evaluation (e.g. its folder was replaced), or another model file of
    # the run (load_best switched), makes that evaluation stale.
    if path.is_file() and (model is None or path.stat().st_mtime >= model.stat().st_mtime):
        done = read_json_object(path, "an evaluation's result", "delete it, and compare evaluates it again")
        if model is None or Path(done.get("model") or "").name == model.name:
            return True, done
    return False, None


def evaluate_controller(
    folder: ComparisonFolder, controller: str, settings: Mapping[str, Any], seed: int, network: Network
) -> dict[str, Any] | None:
    """Evaluate one controller on one seed unless done; None for a learner whose training diverged.

    :param folder: the comparison's files
    :param controller: a rule-based controller's name or a learner's
    :param settings: from :func:`~sb3_maddpg.compare.settings.resolve_settings`
    :param seed: the evaluation seed (a learner's model of the same training seed is used)
    :param network: the comparison's network
    """
    done, result = finished_evaluation(folder, controller, settings, seed)
    if done:
        return result
    path = folder.evaluation(controller, seed)
    model = folder.policy(controller, seed, settings.get("load_best", False)) if controller in algos.ALGOS else None
    target = str(model) if model is not None else controller
    # per_light for the heat-map; finished evaluations of older folders, without it, are reused as they are
    result = evaluate(target, network, seed=seed, env_kwargs=settings["env_kwargs"], per_light=True)
    result = {**result, "controller": controller, "model": str(model) if model is not None else None}
    write_json_atomic(path, result)
    return json.loads(path.read_text())  # what a resumed run reads: NaN as null
