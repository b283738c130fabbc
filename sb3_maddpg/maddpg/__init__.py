"""MADDPG: Multi-Agent Deep Deterministic Policy Gradient with policy ensembles."""

from sb3_maddpg.maddpg.maddpg import MADDPG
from sb3_maddpg.maddpg.policies import MADDPGPolicy, MlpPolicy

__all__ = ["MADDPG", "MADDPGPolicy", "MlpPolicy"]
