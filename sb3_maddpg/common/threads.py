"""How many threads torch's operators use: the cores this process may use that other work leaves free.

Torch starts as many intra-op threads as the machine has cores. On an idle machine that is the
fastest choice for a training's learner, but on a busy one the threads wait on each other. One
update of grid4x4's entry (16 lights, batch 512) on 2 cores (``benchmarks/update_speedup.py
--busy``): idle, 65.0 ms on one thread and 37.6 ms on two; beside 3 busy processes, 153.7 ms on one
and 454.8 ms on two (``OMP_WAIT_POLICY=PASSIVE``: 83.9 ms idle, 161.6 ms busy). So a training's count comes
from the cores left free when it starts: this process's cores (its CPU affinity, within a
container's CPU quota) less the load of the other processes (the 1-minute load average less this
process's own recent CPU use), at least one. While one of its validations plays in a process beside
it, a MADDPG training leaves that process a core: torch takes one thread less meanwhile
(:class:`sb3_maddpg.validation.ValidationCallback`'s ``threads``; on 2 cores, cologne8's episodes took
9-10 s instead of 2.3-2.9 while a validation played beside two threads, and 3.0-3.3 s on one).

MADDPG's update gives the same bits on any thread count (no sum it computes is split between
threads: ``tests/test_maddpg_update.py`` checks 1 against 4 threads), so its count may change during a
run. SB3's DQN and DDPG are not checked for that: a baseline whose validations play beside it takes
one thread less for the whole run. The count is chosen once per run and recorded in its
``config.yml``, and a resumed run takes it again; pin it (``train --threads N``, ``OMP_NUM_THREADS``)
where a baseline must reproduce bit for bit across machines or loads.
"""

from __future__ import annotations

import math
import os
import time
from pathlib import Path
from typing import Any


def usable_cores() -> int:
    """The cores this process may run on: its CPU affinity where the platform has one, within a container's
    CPU quota (cgroup v2 ``cpu.max``, as ``docker --cpus`` and Slurm set it)."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # macOS, Windows
        cores = os.cpu_count() or 1
    quota = _cgroup_quota()
    return max(1, min(cores, math.ceil(quota))) if quota is not None else cores


def _cgroup_quota() -> float | None:
    try:
        limit, period = Path("/sys/fs/cgroup/cpu.max").read_text().split()[:2]
    except (OSError, ValueError):
        return None
    return None if limit == "max" else int(limit) / int(period)


class LoadWatch:
    """The cores other processes keep busy: the load average less this process's own CPU use since the last look."""

    def __init__(self) -> None:
        self._cpu, self._wall = _own_cpu_seconds(), time.monotonic()

    def others(self) -> float:
        """The load of the other processes, in cores (0 where the platform has no load average)."""
        cpu, wall = _own_cpu_seconds(), time.monotonic()
        own = (cpu - self._cpu) / (wall - self._wall) if wall > self._wall else 0.0
        self._cpu, self._wall = cpu, wall
        try:
            load = os.getloadavg()[0]
        except (AttributeError, OSError):
            return 0.0
        return max(0.0, load - own)


def _own_cpu_seconds() -> float:
    times = os.times()
    return times.user + times.system


# This process's own look at the load, from its import on: its own CPU use is measured since the last look,
# so that a second training of one process (a serial compare) does not count the first one's work as others'.
_WATCH = LoadWatch()


def free_threads(processes: int = 1, others: float | None = None) -> int:
    """Threads for each of ``processes`` processes that share this process's free cores (at least 1).

    :param processes: processes that run side by side on these cores
    :param others: the cores other work keeps busy (default: the load average now, less this process's own use)
    """
    if processes < 1:
        raise ValueError(f"processes must be >= 1, got {processes}")
    others = _WATCH.others() if others is None else others
    free = usable_cores() - others
    return max(1, int(free + 0.5) // processes)


def given_threads() -> int | None:
    """The count ``OMP_NUM_THREADS`` pins (a whole number >= 1), or None."""
    given = os.environ.get("OMP_NUM_THREADS", "").strip()
    return int(given) if given.isdigit() and int(given) > 0 else None


def use_free_cores(processes: int = 1, threads: int | None = None) -> int:
    """Set torch's intra-op threads to ``threads``, or to :func:`free_threads` unless ``OMP_NUM_THREADS``
    says otherwise; return the count set.

    :param processes: processes that run side by side on this machine's cores
    :param threads: the count to use (None: from the free cores)
    """
    import torch

    if threads is None:
        given = given_threads()
        threads = given if given is not None else free_threads(processes)
    if threads < 1:
        raise ValueError(f"threads must be >= 1, got {threads}")
    if torch.get_num_threads() != threads:
        torch.set_num_threads(threads)
    return threads


def pin_threads(threads: int) -> int:
    """Set this process's thread count for good: torch's, and ``OMP_NUM_THREADS``, which the trainings it
    runs keep (their ``threads="auto"`` reads it); a worker among several sharing the cores.

    :param threads: the count
    """
    os.environ["OMP_NUM_THREADS"] = str(threads)
    return use_free_cores(threads=threads)


def check_threads(threads: Any) -> None:
    """A ValueError unless ``threads`` is ``"auto"``, a whole number >= 1 or None.

    :param threads: a training's ``threads`` setting
    """
    if threads is None or threads == "auto":
        return
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ValueError(f"threads must be 'auto', a whole number >= 1 or None, got {threads!r}")


def apply_threads(threads: int | str | None) -> int:
    """Apply a training's ``threads`` setting; return torch's thread count.

    :param threads: ``"auto"`` (the free cores, unless ``OMP_NUM_THREADS`` is set), a count, or None (torch's
        setting as it is)
    """
    import torch

    check_threads(threads)
    if threads is None:
        return torch.get_num_threads()
    return use_free_cores(threads=None if threads == "auto" else int(threads))
