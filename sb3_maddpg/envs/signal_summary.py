"""How many lights a network's agents are and how many green phases each has, remembered per net file.

Counting them means starting SUMO on the network (the green phases are read from its programs, as
the env does), a few tenths of a second per network; ``sb3-maddpg scenarios`` lists ten. The counts
are kept in the user's cache folder (``$XDG_CACHE_HOME/sb3-maddpg``, else ``~/.cache/sb3-maddpg``)
under the SHA-256 of the net file and SUMO's version, so the listing answers at once after its first
run, and an edited network or another SUMO is counted again. A cache that cannot be read or written is ignored.
"""

from __future__ import annotations

import importlib.metadata
import json
import os
from pathlib import Path

from sb3_maddpg.common.utils import write_text_atomic
from sb3_maddpg.envs.network import sha256

CACHE_FILE = "signals.json"


def cache_path() -> Path:
    """Where the counts are kept."""
    root = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(root) / "sb3-maddpg" / CACHE_FILE


def _read(path: Path) -> dict[str, list[int]]:
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def green_phases(scenario: str) -> tuple[int, ...]:
    """The number of green phases of each agent of a catalogue scenario, in agent order.

    :param scenario: a catalogue scenario's name
    """
    from sb3_maddpg.envs.joint_env import make_parallel_env  # starts SUMO: only when the cache has no answer
    from sb3_maddpg.envs.scenarios import get_scenario

    path = cache_path()
    cached = _read(path)
    key = f"{scenario}:{sha256(get_scenario(scenario).net_file)}:sumo-{importlib.metadata.version('eclipse-sumo')}"
    counts = cached.get(key)
    if isinstance(counts, list) and all(isinstance(n, int) for n in counts):
        return tuple(counts)
    env = make_parallel_env(scenario)
    counts = [s.n_phases for s in env.signals]
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomic(path, json.dumps({**cached, key: counts}, indent=1, sort_keys=True))
    except OSError:
        pass  # a read-only home: the listing is only slower
    return tuple(counts)
