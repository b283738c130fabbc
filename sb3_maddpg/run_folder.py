"""The folder a training writes into: what a new run may write over, one training at a time, and an
``--overwrite`` that keeps the finished run until the new one has saved its model.

Rules, checked before anything is written:

- ``--out`` must name a folder: not the current one (``''`` or ``.``), not a file.
- A new run goes into a folder that does not exist, holds no run file (:data:`RUN_FILES`), or holds an
  unfinished run of ``sb3-maddpg train`` (its ``config.yml`` without ``model.zip``; a complete
  checkpoint is refused by :func:`~sb3_maddpg.training.train`: resume it). Run files without the
  ``config.yml`` of a run are someone else's: they are never deleted, the run is refused.
- A finished run (``model.zip`` beside its ``config.yml``) is replaced only with ``overwrite``; the new
  run then trains in ``OUT/.next-run/`` and replaces the old run's files only once it has saved its
  model (:meth:`RunFolder.promote`). An interrupted overwrite resumes there (``--resume OUT``).
- :meth:`RunFolder.locked` holds an exclusive lock on ``OUT/.lock`` for the whole training: a second
  training into the same folder is refused, naming the first one's process id.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import shutil
import signal
from collections.abc import Iterator
from pathlib import Path

from sb3_maddpg.common.checks import ConfigError
from sb3_maddpg.common.utils import write_text_atomic
from sb3_maddpg.runs import load_run_config

CONFIG, MODEL, CHECKPOINTS = "config.yml", "model.zip", "checkpoint"
# Everything a run writes (the validation's files and temporary folders included).
RUN_FILES = (
    *(MODEL, CONFIG, "learning_curve.csv", "monitor.csv", "tensorboard", CHECKPOINTS),
    *("validation.csv", "best_model.zip"),
)
STAGE, LOCK, PROMOTING = ".next-run", ".lock", ".promoting"
VALIDATION_TEMP = ".validation-"  # the prefix of the folders of candidates being validated


class RunFolderError(ConfigError):
    """A run folder that a training must not write into."""


def has_checkpoint(folder: Path) -> bool:
    """Whether a run's (or a stage's) folder holds a complete checkpoint to resume.

    :param folder: the folder
    """
    return any((folder / CHECKPOINTS).glob("step-*/manifest.json"))


def check_out(out: str | Path) -> Path:
    """The run folder named by ``--out``; a RunFolderError for the current folder, one above it, the
    home folder, or a file.

    :param out: the folder as given
    """
    if str(out).strip() in ("", "."):
        raise RunFolderError(f"--out {str(out)!r} is the current folder: give a folder for the run, e.g. runs/NAME")
    path = Path(out).expanduser()
    where = path.resolve()
    if where == Path.cwd().resolve():
        raise RunFolderError(f"--out {out} is the current folder: give a folder for the run, e.g. runs/NAME")
    if where in Path.cwd().resolve().parents or where == Path.home().resolve():
        raise RunFolderError(f"--out {out} is {where}, a folder above this one or your home: give a folder for the run")
    if path.exists() and not path.is_dir():
        raise RunFolderError(f"--out {out} is a file, not a folder: give a folder for the run")
    return path


def _is_run(folder: Path) -> bool:
    """Whether ``folder/config.yml`` is the record of a ``sb3-maddpg train`` run (whole, not someone else's YAML)."""
    try:
        return load_run_config(folder / MODEL) is not None
    except ConfigError:
        return False


class RunFolder:
    """Where a training writes: ``out`` itself, or ``out/.next-run`` while it overwrites a finished run.

    :meth:`plan` applies the rules of the module docstring (before anything is built, to fail fast, and
    again under :meth:`locked`, where nothing can change them); :attr:`work` is then where this training
    writes its files.

    :param out: the run's folder
    :param overwrite: a new run may replace a finished one there
    :param resume: the training resumes the interrupted run there
    """

    def __init__(self, out: str | Path, overwrite: bool = False, resume: bool = False) -> None:
        self.out = Path(out).expanduser() if resume else check_out(out)  # a run resumes in its own folder, wherever
        self.overwrite = overwrite
        self.resume = resume
        self._created = not self.out.exists()
        self.work = self.plan()
        self._found: set[str] = set()

    def plan(self) -> Path:
        """Where this training may write, after the rules; a RunFolderError where it may not."""
        path, stage = self.out, self.out / STAGE
        if self.resume:  # an interrupted overwrite goes on in its stage while the finished run is there
            return stage if has_checkpoint(stage) and (path / MODEL).is_file() else path
        found = [name for name in RUN_FILES if (path / name).exists()]
        if found and not _is_run(path):
            raise RunFolderError(
                f"{path} holds {', '.join(found)} but no config.yml of a `sb3-maddpg train` run (or a damaged one): "
                "they are not a run's, and a run never deletes what it did not write; give a new or empty --out"
            )
        if (path / MODEL).is_file() or (path / "best_model.zip").is_file():
            if not self.overwrite:
                raise RunFolderError(
                    f"{path} holds a finished run (its model): use another --out, or --overwrite to replace it "
                    "(the old run stays as it is until the new one has saved its model)"
                )
            if has_checkpoint(stage):
                raise RunFolderError(
                    f"{path} holds an interrupted --overwrite run ({stage}): continue it with "
                    f"`sb3-maddpg train --resume {path}`, or delete {stage} to start over"
                )
            return stage
        if has_checkpoint(path):
            raise RunFolderError(
                f"{path} holds a checkpoint of an unfinished run: continue it with `sb3-maddpg train --resume {path}`, "
                f"or delete {path / CHECKPOINTS} to start over"
            )
        return path

    @contextlib.contextmanager
    def locked(self) -> Iterator[None]:
        """Hold the folder's lock (creating the folder) while the block runs, the rules checked again under it;
        a RunFolderError if another training holds it, or changed the folder since :meth:`plan`."""
        self.out.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.out / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as exc:
                if exc.errno not in (errno.EAGAIN, errno.EACCES):
                    raise
                holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "unknown"
                raise RunFolderError(
                    f"another training (pid {holder}) is writing into {self.out}: wait for it to end, or use another --out"
                ) from None
            os.pwrite(fd, f"{os.getpid()}\n".ljust(16).encode(), 0)
            stage = self.out / STAGE
            if (stage / MODEL).is_file() and not has_checkpoint(stage):
                self._promote(stage)  # an overwrite that was cut while it replaced the old run's files
            if self.plan() != self.work:
                raise RunFolderError(
                    f"{self.out} changed while this training started (another run ended there): start it again"
                )
            self._found = {name for name in RUN_FILES if (self.work / name).exists()}  # an earlier run's files
            yield
        finally:
            os.close(fd)  # releases the lock

    def clear_unfinished(self) -> None:
        """Remove what an earlier unfinished run in the working folder left (its checkpoints and validation files)."""
        for name in (CHECKPOINTS, "validation.csv", "best_model.zip"):
            target = self.work / name
            shutil.rmtree(target) if target.is_dir() else target.unlink(missing_ok=True)
        self.remove_temporaries()

    def remove_temporaries(self) -> None:
        """Remove the candidates of validations that a killed training left (``.validation-*``)."""
        for leftover in self.work.glob(f"{VALIDATION_TEMP}*"):
            shutil.rmtree(leftover, ignore_errors=True)

    def abandon(self) -> None:
        """Undo a start that failed before training began: remove the files it wrote (not an earlier run's),
        and the folders it made."""
        for name in set(RUN_FILES) - self._found:
            target = self.work / name
            shutil.rmtree(target, ignore_errors=True) if target.is_dir() else target.unlink(missing_ok=True)
        if self.work != self.out:
            shutil.rmtree(self.work, ignore_errors=True)
        if self._created:
            (self.out / LOCK).unlink(missing_ok=True)
            with contextlib.suppress(OSError):
                self.out.rmdir()  # only if empty: nothing else is ever removed

    def promote(self) -> None:
        """Replace the finished run in ``out`` by the one just finished in the stage (``model.zip`` last)."""
        if self.work != self.out:
            self._promote(self.work)

    def _promote(self, stage: Path) -> None:
        # Ctrl-C and SIGTERM wait until the files are in place (a kill mid-way is finished by the next start).
        blocked = {signal.SIGINT, signal.SIGTERM}
        previous = signal.pthread_sigmask(signal.SIG_BLOCK, blocked)
        try:
            # The new run's files, listed before any moves: a replacement cut by a kill goes on from the list.
            listing = stage / PROMOTING
            if not listing.is_file():
                write_text_atomic(listing, "\n".join(name for name in RUN_FILES if (stage / name).exists()))
            new_files = set(listing.read_text().split())
            for name in (*RUN_FILES[1:], MODEL):
                old, new = self.out / name, stage / name
                if name not in new_files:  # the old run's file that the new run did not write
                    shutil.rmtree(old, ignore_errors=True) if old.is_dir() else old.unlink(missing_ok=True)
                elif new.exists():  # else it was moved up before the cut
                    if old.is_dir():
                        shutil.rmtree(old)
                    os.replace(new, old)
            shutil.rmtree(stage, ignore_errors=True)
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, previous)
