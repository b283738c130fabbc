"""The C allocator's settings for a training: freed tensors' memory reused instead of mapped afresh.

A learner's update allocates tensors of tens of MiB and frees them milliseconds later: grid4x4's
expected actor gradient passes 16 x 4,096 x 64 floats (16 MiB) through the critics' later layers,
several such tensors at once. glibc maps an allocation above its mmap threshold (128 KiB at start,
rising with what is freed, to 32 MiB at most) as fresh pages, and gives the top of its heap back to
the kernel once twice that threshold lies free there: every update paid again for its temporaries'
pages, a page fault and the kernel's zeroing per 4 KiB on their first touch. The largest mmap
threshold and a trim threshold of 1 GiB keep those pages in the process instead (one grid4x4
update: 90-116 ms against 74-97 ms on one thread, 54-56 against 44-47 on two; cologne8's 24-26
against 20-22, ``docs/speed.md``). Freed memory then stays with the process, up to the largest
set of temporaries it has held at once. Nothing is computed differently.
"""

from __future__ import annotations

import ctypes
import functools
import os
import platform

M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3  # glibc's mallopt parameters (malloc.h)
MMAP_THRESHOLD = 32 * 1024**2  # the largest glibc accepts on 64-bit (HEAP_MAX_SIZE / 2)
TRIM_THRESHOLD = 1024**3
# A user's own settings of the allocator win over the package's.
USER_SETTINGS = ("MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_", "MALLOC_TOP_PAD_", "GLIBC_TUNABLES")


@functools.cache
def reuse_freed_memory() -> bool:
    """Set glibc's mmap and trim thresholds for a training (once per process); whether they were set.

    Nothing happens on another C library or platform, or where the environment sets the allocator
    (``MALLOC_*_`` variables, ``GLIBC_TUNABLES``).
    """
    if platform.system() != "Linux" or platform.libc_ver()[0] != "glibc" or any(v in os.environ for v in USER_SETTINGS):
        return False
    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes, mallopt.restype = (ctypes.c_int, ctypes.c_int), ctypes.c_int
    return bool(mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD)) and bool(mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD))
