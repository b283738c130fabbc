"""The allocator's settings for a training (sb3_maddpg.common.memory): their effect, in fresh processes, and who wins."""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
from typing import Any

import pytest

from sb3_maddpg.common import memory
from sb3_maddpg.common.memory import KEEP, USER_SETTINGS, _left_alone, reuse_freed_memory

glibc_only = pytest.mark.skipif(
    platform.system() != "Linux" or platform.libc_ver()[0] != "glibc", reason="the settings are glibc's"
)

# Page faults of rounds of six 16 MiB arrays allocated, touched and freed, as an update's temporaries are,
# before and after the settings (or after a short MADDPG training, which sets them).
FAULTS = """
import ctypes, json, resource, sys
ctypes.CDLL(None).prctl(41, 1, 0, 0, 0)  # PR_SET_THP_DISABLE: small pages, whatever the kernel's THP setting
import numpy as np
from sb3_maddpg.common.memory import reuse_freed_memory

def faults(rounds=6):
    counts = []
    for _ in range(rounds):
        before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        arrays = [np.ones(4 * 1024**2, dtype=np.float32) for _ in range(6)]
        del arrays
        counts.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
    return counts

default = faults()
if sys.argv[1] == "learn":
    from sb3_maddpg import MADDPG
    from sb3_maddpg.common.envs import CueMatchingEnv
    MADDPG(CueMatchingEnv(), learning_starts=8, batch_size=8, seed=0).learn(16)
    took = reuse_freed_memory.cache_info().currsize == 1 and reuse_freed_memory()
else:
    took = reuse_freed_memory()
print(json.dumps({"default": default, "took": took, "after": faults()}))
"""


def _faults(how: str, **env: str) -> dict[str, Any]:
    clean = {k: v for k, v in os.environ.items() if k not in (*USER_SETTINGS, KEEP, "GLIBC_TUNABLES")}
    clean["NUMPY_MADVISE_HUGEPAGE"] = "0"
    command = [sys.executable, "-c", FAULTS, how]
    done = subprocess.run(command, capture_output=True, text=True, check=True, env={**clean, **env})
    return json.loads(done.stdout.splitlines()[-1])


@glibc_only
@pytest.mark.parametrize("how", ["call", "learn"])
def test_freed_memory_is_reused_instead_of_faulted_in_again(how):
    result = _faults(how)
    assert result["took"] is True
    assert min(result["default"][1:]) > 1000  # glibc's defaults give the pages back every round
    assert max(result["after"][1:]) < 64  # kept: (next to) no page faults after the first round


@glibc_only
def test_the_users_own_allocator_settings_win():
    result = _faults("call", MALLOC_TRIM_THRESHOLD_=str(1024**2))
    assert result["took"] is False
    assert min(result["after"][1:]) > 1000


@pytest.mark.parametrize(
    "env, left",
    [
        ({"MALLOC_MMAP_MAX_": "0"}, True),
        ({"GLIBC_TUNABLES": "glibc.malloc.trim_threshold=131072"}, True),
        ({"GLIBC_TUNABLES": "glibc.pthread.rseq=0"}, False),  # tunables of other things do not count
        ({KEEP: "1"}, True),
        ({KEEP: "0"}, False),
    ],
)
def test_which_settings_leave_the_allocator_alone(env, left, monkeypatch):
    for name in (*USER_SETTINGS, KEEP, "GLIBC_TUNABLES"):
        monkeypatch.delenv(name, raising=False)
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    assert _left_alone() is left
    if left:  # returns before it sets anything, so it can run in this process
        assert reuse_freed_memory.__wrapped__() is False


def test_other_c_libraries_are_left_alone(monkeypatch):
    monkeypatch.setattr(memory.platform, "libc_ver", lambda: ("", ""))
    assert reuse_freed_memory.__wrapped__() is False
