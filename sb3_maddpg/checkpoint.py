"""Resumable training checkpoints: ``OUT/checkpoint/step-<decisions>/``.

A checkpoint holds what SB3 needs to continue a run where it stopped: ``model.zip``
(``model.save``: weights, optimizers, counters such as ``num_timesteps`` and ``_episode_num``),
``replay_buffer.pkl`` (``save_replay_buffer``), ``state.pkl`` (the random generators, the envs'
episode-seed streams, the learning curve's episode count and clock) and ``learning_curve.csv`` (the
curve so far). Every file is written under a temporary name and renamed into place, and
``manifest.json`` (step, episodes, every file's size and SHA-256) comes last: a folder without one
is an interrupted write and is ignored. The previous checkpoint is deleted only once the new one
is complete, so a kill at any moment leaves a complete checkpoint behind.
"""

from __future__ import annotations

import hashlib
import json
import pickle
import random
import shutil
import zipfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.save_util import load_from_pkl, save_to_pkl
from stable_baselines3.common.vec_env import VecEnv

from sb3_maddpg.common.checks import ConfigError
from sb3_maddpg.common.utils import copy_atomic, write_atomic, write_json_atomic
from sb3_maddpg.common.wrappers import SEED_STATE
from sb3_maddpg.divergence import check_finite
from sb3_maddpg.learning_curve import LearningCurveCallback

MANIFEST = "manifest.json"
FILES = ("model.zip", "replay_buffer.pkl", "state.pkl", "learning_curve.csv")


class CheckpointError(ConfigError):
    """A run folder that cannot be resumed: no checkpoint, a corrupt one, or settings that differ from the run's."""


def random_state(model: BaseAlgorithm) -> dict[str, Any]:
    """The states of the random generators training draws from: Python's, NumPy's, torch's and the action space's.

    :param model: the model (its action space samples the warm-up actions)
    """
    state = {
        "python": random.getstate(),
        "numpy": np.random.get_state(),
        "torch": th.get_rng_state(),
        "action_space": model.action_space.np_random.bit_generator.state,
    }
    if th.cuda.is_available():
        state["cuda"] = th.cuda.get_rng_state_all()
    return state


def set_random_state(model: BaseAlgorithm, state: dict[str, Any]) -> None:
    """Put back the generators' states of :func:`random_state`.

    :param model: the model
    :param state: what :func:`random_state` returned
    """
    random.setstate(state["python"])
    np.random.set_state(state["numpy"])
    th.set_rng_state(state["torch"])
    model.action_space.np_random.bit_generator.state = state["action_space"]
    if "cuda" in state and th.cuda.is_available() and len(state["cuda"]) == th.cuda.device_count():
        th.cuda.set_rng_state_all(state["cuda"])


def _digest(path: Path) -> dict[str, Any]:
    sha = hashlib.sha256()
    with path.open("rb") as file:
        for block in iter(lambda: file.read(1 << 20), b""):
            sha.update(block)
    return {"size": path.stat().st_size, "sha256": sha.hexdigest()}


def save_checkpoint(
    root: Path,
    model: BaseAlgorithm,
    step: int,
    curve_path: Path,
    curve_state: dict[str, Any],
    extras: Sequence[Path] = (),
) -> Path:
    """Write a complete checkpoint ``root/step-<step>/`` and delete the older ones; return its folder.

    :param root: the checkpoint folder (``OUT/checkpoint``)
    :param model: the off-policy model, between two rollouts
    :param step: network decisions so far
    :param curve_path: the learning curve CSV (copied as it is)
    :param curve_state: the learning curve's counters: ``episodes`` and ``elapsed`` (seconds)
    :param extras: further files of the run to restore with the checkpoint (those that exist are
        copied: the validation's ``validation.csv`` and ``best_model.zip``)
    """
    folder = root / f"step-{step:09d}"
    folder.mkdir(parents=True, exist_ok=True)  # a leftover partial folder of this step is overwritten
    venv = model.get_env()
    assert venv is not None
    try:
        env_seeds = venv.get_attr(SEED_STATE)
    except AttributeError:  # the shared baselines: SuperSuit's envs keep their seed streams to themselves
        env_seeds = None
    get_sub_policies = getattr(model, "get_sub_policies", None)  # MADDPG's; other algorithms have none
    state = {
        **curve_state,
        "random": random_state(model),
        "env_seeds": env_seeds,
        # MADDPG's sub-policies of the running episodes (eq. 7); resuming redraws them otherwise.
        "sub_policies": get_sub_policies() if get_sub_policies is not None else None,
    }
    write_atomic(folder / "model.zip", model.save)
    write_atomic(folder / "replay_buffer.pkl", model.save_replay_buffer)
    write_atomic(folder / "state.pkl", lambda path: save_to_pkl(path, state))
    copy_atomic(curve_path, folder / "learning_curve.csv")
    kept = [extra for extra in extras if extra.is_file()]
    for extra in kept:
        copy_atomic(extra, folder / extra.name)
    manifest = {
        "step": step,
        "timesteps": model.num_timesteps,
        "episodes": curve_state["episodes"],
        "files": {name: _digest(folder / name) for name in (*FILES, *(extra.name for extra in kept))},
        "extras": [extra.name for extra in kept],
    }
    write_json_atomic(folder / MANIFEST, manifest)  # from here on the checkpoint is complete
    for old in root.glob("step-*"):
        if old != folder:
            shutil.rmtree(old, ignore_errors=True)
    return folder


@dataclass(frozen=True)
class Checkpoint:
    """A complete checkpoint whose files match its manifest (see :func:`latest_checkpoint`).

    :param folder: its folder
    :param step: network decisions done
    :param episodes: training episodes in its learning curve
    :param state: what ``state.pkl`` holds: random states, env seed streams, learning-curve counters
    :param extras: names of the further run files it holds (see :func:`save_checkpoint`)
    """

    folder: Path
    step: int
    episodes: int
    state: dict[str, Any]
    extras: tuple[str, ...] = ()

    def restore_extras(self, out_dir: Path, names: Sequence[str]) -> None:
        """Put the run files ``names`` back into ``out_dir`` as they were at the checkpoint (absent then: removed).

        :param out_dir: the run's folder
        :param names: the files the run keeps in its checkpoints
        """
        for name in names:
            if name in self.extras:
                copy_atomic(self.folder / name, out_dir / name)
            else:
                (out_dir / name).unlink(missing_ok=True)

    def env_seed(self, run_seed: int) -> int | None:
        """The seed to build the resumed run's VecEnv with.

        None where the envs' seed streams are restored instead (:meth:`restore_envs`); else
        (SuperSuit's envs) a seed drawn from the run's seed and the episodes done, so that the
        resumed run plays new traffic, the same on every resume of this checkpoint.

        :param run_seed: the run's seed
        """
        if self.state["env_seeds"] is not None:
            return None
        return int(np.random.SeedSequence([run_seed, self.episodes]).generate_state(1)[0] >> 1)

    def restore_envs(self, venv: VecEnv) -> None:
        """Give each env its saved seed stream: it replays its interrupted episode from the start, then goes on.

        :param venv: the resumed run's VecEnv, not reset yet
        """
        for i, seeds in enumerate(self.state["env_seeds"] or []):
            venv.env_method("restore_episode_seeds", seeds, indices=[i])

    def load_model(self, algo_class: type[BaseAlgorithm], venv: VecEnv, **kwargs: Any) -> Any:
        """The saved model with its replay buffer, on ``venv``.

        :param algo_class: the model's class
        :param venv: the env to train on
        :param kwargs: attributes to change on the loaded model (SB3's ``load``)
        """
        # Loading without the env and setting it after keeps SB3 from re-seeding the env (load
        # calls set_random_seed), whose seed streams were just restored.
        model = _load(self.folder / "model.zip", lambda path: algo_class.load(path, **kwargs))
        model.set_env(venv)
        _load(self.folder / "replay_buffer.pkl", model.load_replay_buffer)
        return model


def _load(path: Path, load: Callable[[Path], Any]) -> Any:
    try:
        return load(path)
    except (ValueError, KeyError, EOFError, pickle.UnpicklingError, zipfile.BadZipFile) as exc:
        raise CheckpointError(
            f"checkpoint file {path} cannot be loaded ({type(exc).__name__}: {exc}): "
            f"was it written by another version? remove {path.parent} to start over"
        ) from None


def latest_checkpoint(root: Path) -> Checkpoint | None:
    """The newest complete checkpoint in ``root``, every file checked against its manifest; None if there is none.

    Folders without a manifest are interrupted writes and are skipped. A file that does not match
    the manifest (truncated, corrupt, missing) is a :class:`CheckpointError` naming it.

    :param root: the checkpoint folder (``OUT/checkpoint``)
    """
    steps = [p for p in root.glob("step-*") if p.name[5:].isdigit() and (p / MANIFEST).is_file()]
    if not steps:
        return None
    folder = max(steps, key=lambda p: int(p.name[5:]))
    manifest_path = folder / MANIFEST
    try:
        manifest = json.loads(manifest_path.read_text())
        step, episodes, files = int(manifest["step"]), int(manifest["episodes"]), dict(manifest["files"])
        extras = tuple(str(name) for name in manifest.get("extras", []))
    except (ValueError, KeyError, TypeError) as exc:
        raise CheckpointError(f"checkpoint manifest {manifest_path} is unreadable ({exc}): remove {folder}") from None
    for name in (*FILES, *extras):
        path, expected = folder / name, files.get(name)
        if not path.is_file():
            raise CheckpointError(f"checkpoint file {path} is missing: restore it, or remove {folder} and train again")
        found = _digest(path)
        if found != expected:
            if expected is None:
                detail = "not in its manifest"
            elif not isinstance(expected, dict) or "size" not in expected:
                detail = f"its manifest entry {expected!r} is damaged"
            elif found["size"] != expected["size"]:
                detail = f"{found['size']} bytes, its manifest says {expected['size']}"
            else:
                detail = "its SHA-256 differs from its manifest's"
            raise CheckpointError(
                f"checkpoint file {path} is truncated or corrupt ({detail}): "
                f"restore it, or remove {folder} and train again without --resume"
            )
    rows = max((folder / "learning_curve.csv").read_text().count("\n") - 1, 0)
    if episodes != rows:
        raise CheckpointError(
            f"checkpoint manifest {manifest_path} says {episodes} episodes, but its learning curve holds {rows}: "
            f"remove {folder} and resume from an earlier checkpoint, or train again"
        )
    return Checkpoint(folder, step, episodes, _load(folder / "state.pkl", load_from_pkl), extras)


class ResumableCheckpointCallback(BaseCallback):
    """Saves a resumable checkpoint (see :mod:`sb3_maddpg.checkpoint`) every ``every`` network decisions.

    Unlike SB3's ``CheckpointCallback``, which saves in ``_on_step`` (before the step's transition
    reaches the replay buffer and before its gradient steps), it saves when a rollout starts, where
    the model, its buffer, its counters and the random generators agree: a resumed run then goes on
    exactly as the interrupted one would have, up to the envs, which start their episode again.

    :param root: the checkpoint folder (``OUT/checkpoint``)
    :param every: network decisions between checkpoints
    :param curve: the run's learning curve (its CSV is copied, its counters saved)
    :param extras: further run files to save with each checkpoint (see :func:`save_checkpoint`)
    :param before_save: called before each checkpoint is saved (the validations under way write their rows
        and ``best_model.zip``, which the checkpoint keeps)
    """

    def __init__(
        self,
        root: Path,
        every: int,
        curve: LearningCurveCallback,
        extras: Sequence[Path] = (),
        before_save: Callable[[], None] | None = None,
    ) -> None:
        super().__init__()
        self.root = root
        self.every = every
        self.curve = curve
        self.extras = tuple(extras)
        self.before_save = before_save

    def _decisions(self) -> int:
        return self.model.num_timesteps // self.curve.steps_per_decision

    def _init_callback(self) -> None:
        self._next = (self._decisions() // self.every + 1) * self.every

    def _on_rollout_start(self) -> None:
        decisions = self._decisions()
        if decisions >= self._next:
            earlier = any(self.root.glob("step-*/manifest.json"))
            check_finite(
                self.model, f"the last good checkpoint is kept in {self.root}" if earlier else "no checkpoint was saved"
            )
            if self.before_save is not None:
                self.before_save()
            curve_state = {"episodes": self.curve.episodes, "elapsed": self.curve.elapsed}
            save_checkpoint(self.root, self.model, decisions, self.curve.path, curve_state, self.extras)
            self._next = (decisions // self.every + 1) * self.every

    def _on_step(self) -> bool:
        return True


class RestoreRandomState(BaseCallback):
    """Puts a checkpoint's random generators (and MADDPG's sub-policies) back when training starts.

    Training start comes after SB3 reset the envs and MADDPG drew sub-policies for the new
    episodes, which drew from the generators the checkpoint saved.

    :param state: the checkpoint's :meth:`Checkpoint.state`
    """

    def __init__(self, state: dict[str, Any]) -> None:
        super().__init__()
        self.state = state

    def _on_training_start(self) -> None:
        set_random_state(self.model, self.state["random"])
        if self.state["sub_policies"] is not None:
            self.model.set_sub_policies(self.state["sub_policies"].copy())

    def _on_step(self) -> bool:
        return True
