"""MADDPG: Multi-Agent Deep Deterministic Policy Gradient with policy ensembles."""

from sb3_maddpg.maddpg.maddpg import MADDPG
from sb3_maddpg.maddpg.policies import MADDPGPolicy, MlpPolicy
from sb3_maddpg.maddpg.settings import ActorUpdate, CriticUpdate, Exploration

__all__ = ["MADDPG", "ActorUpdate", "CriticUpdate", "Exploration", "MADDPGPolicy", "MlpPolicy"]
