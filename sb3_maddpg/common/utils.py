"""Small helpers shared across the package."""

import errno
import json
import math
import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

PACKAGE_DIR = Path(__file__).resolve().parents[1]


def data_dir(name: str, repo_folder: str) -> Path:
    """A data folder of the package: installed as ``sb3_maddpg/<name>``, ``<repo_folder>/`` in a checkout.

    setup.cfg maps the repository's top-level data folders (envs/, configs/) into the package, so a
    regular install has them inside it; an editable install or a source checkout reads them in place.

    :param name: the folder's name inside the installed package
    :param repo_folder: the folder's name at the repository's top level
    """
    installed = PACKAGE_DIR / name
    return installed if installed.is_dir() else PACKAGE_DIR.parent / repo_folder


def _json_safe(value: Any) -> Any:
    """NaN and infinities become null: JSON has no such numbers."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    return value


def _read_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


# Read once, at import: setting the umask to read it is not thread-safe (other threads' files).
UMASK = _read_umask()


def write_atomic(path: str | Path, write: Callable[[Path], Any]) -> Path:
    """Write a file through ``write(temporary path)``, then rename it into place: readers see the old or the new file.

    :param path: the file
    :param write: writes the content to the path it is given
    """
    path = Path(path)
    if path.is_dir():
        raise IsADirectoryError(f"{path} is a folder: give a file name")
    path.parent.mkdir(parents=True, exist_ok=True)
    # Same folder (rename stays atomic), unique name (two writers never share a temporary file), same
    # suffix (SB3 appends .zip/.pkl to a name without one).
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    tmp = Path(name)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~UMASK)  # mkstemp's 0600 would make results unreadable to others
        os.replace(tmp, path)
    except OSError as exc:
        if exc.errno == errno.ENOSPC:  # say which file: the disk's message names none
            raise OSError(exc.errno, f"no space left on the device to write {path}: free some space and run again") from None
        raise
    finally:
        tmp.unlink(missing_ok=True)
    return path


def copy_atomic(source: str | Path, path: str | Path) -> Path:
    """Copy a file atomically (see :func:`write_atomic`).

    :param source: the file to copy
    :param path: the copy
    """
    return write_atomic(path, lambda tmp: shutil.copyfile(source, tmp))


def write_text_atomic(path: str | Path, text: str) -> Path:
    """Write a text file atomically (see :func:`write_atomic`).

    :param path: the file
    :param text: its new content
    """
    return write_atomic(path, lambda tmp: tmp.write_text(text))


def write_json_atomic(path: str | Path, data: Any) -> Path:
    """Write JSON atomically (NaN written as null).

    :param path: the file
    :param data: what to write
    """
    return write_text_atomic(path, json.dumps(_json_safe(data), indent=2, allow_nan=False))
