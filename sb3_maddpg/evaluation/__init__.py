"""Evaluation: play an episode with any controller, measure it with SUMO's tripinfo."""

from sb3_maddpg.evaluation.metrics import episode_metrics, read_tripinfo
from sb3_maddpg.evaluation.runner import evaluate

__all__ = ["episode_metrics", "evaluate", "read_tripinfo"]
