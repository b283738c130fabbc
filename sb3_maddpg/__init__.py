"""sb3-maddpg: MADDPG for network-wide adaptive traffic signal control in SUMO, on Stable-Baselines3."""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import TYPE_CHECKING, Any

import sb3_maddpg.envs  # noqa: F401  (registers the gymnasium ids sb3_maddpg/<scenario>-v0; light: no SUMO, no torch)

if TYPE_CHECKING:
    from sb3_maddpg.envs import make_env
    from sb3_maddpg.maddpg import MADDPG

__version__ = (Path(__file__).parent / "version.txt").read_text().strip()

__all__ = ["MADDPG", "__version__", "make_env"]

# Imported on first use (PEP 562): torch takes seconds to import, and `sb3-maddpg --help`,
# `sb3-maddpg scenarios` or an argument error should answer at once.
_LAZY = {"MADDPG": "sb3_maddpg.maddpg", "make_env": "sb3_maddpg.envs.joint_env"}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
