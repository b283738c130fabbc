"""The input checks every layer shares: the error of bad settings, seeds, counts and misspelled names.

They live here, below the environments and the algorithms, so that any module can refuse bad
input with the same one-line :class:`ConfigError` (``sb3-maddpg`` prints it and exits with status 2).
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Callable, Iterable
from typing import Any

MAX_SEED = 2**31 - 1  # SUMO's --seed is a 32-bit signed int


class ConfigError(ValueError):
    """A hyperparameter file or entry that cannot be used."""


def check_seed(seed: Any, what: str = "--seed") -> int:
    """A seed as a whole number in [0, MAX_SEED]; a ConfigError otherwise.

    :param seed: the seed
    :param what: its name, for the message
    """
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed <= MAX_SEED:
        raise ConfigError(f"{what} must be a whole number from 0 to {MAX_SEED}, got {seed!r}")
    return seed


def did_you_mean(name: str, choices: Iterable[str], otherwise: str = "") -> str:
    """A message's hint for a misspelled name: ``"; did you mean 'x'?"`` with the closest choice, else ``otherwise``.

    :param name: the name given
    :param choices: the valid names
    :param otherwise: the hint when no choice is close
    """
    close = difflib.get_close_matches(name, sorted(choices), n=1)
    return f"; did you mean {close[0]!r}?" if close else otherwise


def number(value: Any) -> float | None:
    """A real number's value (bool is none), else None.

    :param value: anything
    """
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def whole(value: Any) -> int | None:
    """A whole number's value (rl-zoo writes counts as floats too: ``1e6``), else None.

    :param value: anything
    """
    x = number(value)
    return int(x) if x is not None and math.isfinite(x) and x.is_integer() else None


def float_hint(value: Any) -> str:
    """YAML 1.1 reads ``1e-3`` (an exponent without a dot) as text: say how to write the number.

    :param value: the value YAML gave
    """
    if isinstance(value, str) and re.fullmatch(r"[+-]?\d+[eE][+-]?\d+", value.strip()):
        return f" (YAML reads {value} as text: write {value.replace('e', '.0e', 1)} or !!float {value})"
    return ""


def count(minimum: int, maximum: float = math.inf) -> Callable[[Any], str | None]:
    """A check of a whole number in [minimum, maximum]: None if the value is one, else what it must be.

    :param minimum: the smallest allowed
    :param maximum: the largest allowed
    """

    def check(value: Any) -> str | None:
        x = whole(value)
        ok = x is not None and minimum <= x <= maximum
        bound = f" and <= {maximum:.0e}" if maximum < math.inf else ""
        return None if ok else f"a whole number >= {minimum}{bound}{float_hint(value)}"

    return check


def device_problem(value: Any) -> str | None:
    """What is wrong with a torch device name on this machine (None: nothing): ``auto`` (CUDA when there
    is one, as SB3), ``cpu``, or a CUDA device that this machine has. An explicit CUDA device on a machine
    without one is refused instead of falling back to the CPU as SB3 does: a run that asked for a GPU
    should not take a CPU's hours without saying so.

    :param value: the device's name
    """
    import torch as th

    if value == "auto":
        return None
    try:
        device = th.device(value)
    except (RuntimeError, TypeError, ValueError):
        return "auto, cpu, cuda or cuda:N"
    if device.type == "cuda":
        if not th.cuda.is_available():
            return f"cpu or auto: this machine has no CUDA (torch {th.__version__})"
        if device.index is not None and device.index >= th.cuda.device_count():
            return f"one this machine has: cuda:0 to cuda:{th.cuda.device_count() - 1}"
    elif device.type != "cpu" and not _has_backend(device.type):
        return f"cpu or auto: this machine has no {device.type}"
    return None


def _has_backend(kind: str) -> bool:
    import torch as th

    backend = getattr(th.backends, kind, None)
    return bool(backend is not None and getattr(backend, "is_available", lambda: False)())
