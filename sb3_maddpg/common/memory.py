"""The C allocator's settings for a training: freed tensors' memory reused instead of mapped afresh.

A learner's update allocates tensors of tens of MiB and frees them milliseconds later: grid4x4's
expected actor gradient passes 16 x 4,096 x 64 floats (16 MiB) through the critics' later layers,
several such tensors at once. glibc maps an allocation above its mmap threshold (128 KiB at start,
rising with what is freed, to 32 MiB at most) as fresh pages, and gives the top of its heap back to
the kernel once twice that threshold lies free there: every update paid again for its temporaries'
pages, a page fault and the kernel's zeroing per 4 KiB on their first touch. The largest mmap
threshold and a trim threshold of 1 GiB keep those pages in the process instead (one grid4x4 update:
1.17x faster on one thread, 1.34x on two; ``docs/speed.md#the-allocator``). The settings hold for
the whole process, after the training as well: freed memory stays with it, up to the largest set of
temporaries it has held at once. The package's arithmetic is the same; ``SB3_MADDPG_KEEP_ALLOCATOR=1``
in the environment leaves the allocator as it is.
"""

from __future__ import annotations

import ctypes
import functools
import os
import platform

M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3  # glibc's mallopt parameters (malloc.h)
MMAP_THRESHOLD = 32 * 1024**2  # the largest glibc accepts on 64-bit (HEAP_MAX_SIZE / 2)
TRIM_THRESHOLD = 1024**3
# A user's own settings of these thresholds win over the package's (each also stops glibc's adjusting them).
USER_SETTINGS = ("MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_", "MALLOC_TOP_PAD_", "MALLOC_MMAP_MAX_")
KEEP = "SB3_MADDPG_KEEP_ALLOCATOR"  # set (to anything but 0 or an empty string): leave the allocator alone


def _left_alone() -> bool:
    """Whether the environment sets the allocator or asks the package to leave it."""
    own = any(v in os.environ for v in USER_SETTINGS) or "glibc.malloc." in os.environ.get("GLIBC_TUNABLES", "")
    return own or os.environ.get(KEEP, "") not in ("", "0")


@functools.cache
def reuse_freed_memory() -> bool:
    """Set glibc's mmap and trim thresholds for a training (once per process); whether they were set.

    Nothing happens on another C library or platform, or where the environment sets these thresholds
    (:data:`USER_SETTINGS`, or ``glibc.malloc.*`` in ``GLIBC_TUNABLES``) or sets :data:`KEEP`. An
    allocator put in glibc's place with ``LD_PRELOAD`` (jemalloc, tcmalloc) ignores the call.
    """
    if platform.system() != "Linux" or platform.libc_ver()[0] != "glibc" or _left_alone():
        return False
    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes, mallopt.restype = (ctypes.c_int, ctypes.c_int), ctypes.c_int
    return bool(mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD)) and bool(mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD))
