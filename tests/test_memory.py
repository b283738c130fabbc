"""The allocator's settings for a training (sb3_maddpg.common.memory), each in a fresh Python process."""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys

import pytest

pytestmark = pytest.mark.skipif(
    platform.system() != "Linux" or platform.libc_ver()[0] != "glibc", reason="the settings are glibc's"
)

# Page faults of rounds of six 16 MiB arrays allocated, touched and freed, as an update's temporaries are,
# before and after the settings (or after a short MADDPG training, which sets them).
FAULTS = """
import json, resource, sys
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


def _faults(how: str, **env: str) -> dict:
    done = subprocess.run(
        [sys.executable, "-c", FAULTS, how], capture_output=True, text=True, check=True, env={**os.environ, **env}
    )
    return json.loads(done.stdout.splitlines()[-1])


@pytest.mark.parametrize("how", ["call", "learn"])
def test_freed_memory_is_reused_instead_of_faulted_in_again(how):
    result = _faults(how)
    assert result["took"] is True
    assert min(result["default"][1:]) > 1000  # glibc's defaults give the pages back every round
    assert result["after"][1:] == [0] * (len(result["after"]) - 1)  # kept: no page faults after the first round


def test_the_users_own_allocator_settings_win():
    result = _faults("call", MALLOC_TRIM_THRESHOLD_=str(1024**2))
    assert result["took"] is False
    assert min(result["after"][1:]) > 1000
