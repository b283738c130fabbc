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
from collections.abc import Iterator
from pathlib import Path

from sb3_maddpg.config import ConfigError

CONFIG, MODEL, CHECKPOINTS = "config.yml", "model.zip", "checkpoint"
# Everything a run writes (the validation's files and temporary folders included).
RUN_FILES = (MODEL, CONFIG, "learning_curve.csv", "tensorboard", CHECKPOINTS, "validation.csv", "best_model.zip")
STAGE, LOCK = ".next-run", ".lock"
VALIDATION_TEMP = ".validation-"  # the prefix of the folders of candidates being validated


class RunFolderError(ConfigError):
    """A run folder that a training must not write into."""


def _has_checkpoint(folder: Path) -> bool:
    return any((folder / CHECKPOINTS).glob("step-*/manifest.json"))


def check_out(out: str | Path) -> Path:
    """The run folder named by ``--out``; a RunFolderError for the current folder or a file.

    :param out: the folder as given
    """
    if str(out).strip() in ("", "."):
        raise RunFolderError(f"--out {str(out)!r} is the current folder: give a folder for the run, e.g. runs/NAME")
    path = Path(out).expanduser()
    if path.resolve() == Path.cwd().resolve():
        raise RunFolderError(f"--out {out} is the current folder: give a folder for the run, e.g. runs/NAME")
    if path.exists() and not path.is_dir():
        raise RunFolderError(f"--out {out} is a file, not a folder: give a folder for the run")
    return path


class RunFolder:
    """Where a training writes: ``out`` itself, or ``out/.next-run`` while it overwrites a finished run.

    :param out: the run's folder
    :param work: where this training writes its files
    """

    def __init__(self, out: Path, work: Path) -> None:
        self.out = out
        self.work = work
        self._created = not out.exists()
        self._found = {name for name in RUN_FILES if (work / name).exists()}  # an earlier run's files

    @classmethod
    def new_run(cls, out: str | Path, overwrite: bool = False) -> RunFolder:
        """The folder of a new run into ``out``, after the rules of the module docstring.

        :param out: the run's folder
        :param overwrite: replace a finished run there (once the new one has saved its model)
        """
        path = check_out(out)
        found = [name for name in RUN_FILES if (path / name).exists()]
        if found and not (path / CONFIG).is_file():
            raise RunFolderError(
                f"{path} holds {', '.join(found)} but no config.yml of a `sb3-maddpg train` run: they are not a run's, "
                "and a run never deletes what it did not write; give a new or empty --out"
            )
        if (path / MODEL).is_file():
            if not overwrite:
                raise RunFolderError(
                    f"{path} holds a finished run (model.zip): use another --out, or --overwrite to replace it "
                    "(the old run stays as it is until the new one has saved its model)"
                )
            stage = path / STAGE
            if _has_checkpoint(stage):
                raise RunFolderError(
                    f"{path} holds an interrupted --overwrite run ({stage}): continue it with "
                    f"`sb3-maddpg train --resume {path}`, or delete {stage} to start over"
                )
            return cls(path, stage)
        return cls(path, path)

    @classmethod
    def resumed(cls, out: str | Path) -> RunFolder:
        """The folder of a run to resume: an interrupted overwrite's stage if it has a checkpoint, else ``out``.

        :param out: the run's folder
        """
        path = check_out(out)
        stage = path / STAGE
        return cls(path, stage if _has_checkpoint(stage) else path)

    @contextlib.contextmanager
    def locked(self) -> Iterator[None]:
        """Hold the folder's lock (creating the folder) while the block runs; a RunFolderError if another training holds it."""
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
            os.ftruncate(fd, 0)
            os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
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
        if self.work == self.out:
            return
        for name in (*RUN_FILES[1:], MODEL):
            old, new = self.out / name, self.work / name
            if new.is_dir() or old.is_dir():
                shutil.rmtree(old, ignore_errors=True)
                if new.exists():
                    os.replace(new, old)
            elif new.exists():
                os.replace(new, old)
            elif name != MODEL:
                old.unlink(missing_ok=True)  # the old run's file that the new run did not write
        shutil.rmtree(self.work, ignore_errors=True)
