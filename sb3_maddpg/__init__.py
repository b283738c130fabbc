"""sb3-maddpg: MADDPG for network-wide adaptive traffic signal control in SUMO, on Stable-Baselines3."""

from pathlib import Path

__version__ = (Path(__file__).parent / "version.txt").read_text().strip()
