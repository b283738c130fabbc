"""sb3-maddpg: MADDPG for network-wide adaptive traffic signal control in SUMO, on Stable-Baselines3."""

from pathlib import Path

from sb3_maddpg.envs import make_env
from sb3_maddpg.maddpg import MADDPG

__version__ = (Path(__file__).parent / "version.txt").read_text().strip()

__all__ = ["MADDPG", "__version__", "make_env"]
