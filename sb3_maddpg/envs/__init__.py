"""Traffic-signal environments on SUMO: per-intersection (PettingZoo) and joint (gymnasium)."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

import gymnasium as gym

from sb3_maddpg.envs.errors import ScenarioError, SimulationError, SimulationWarning
from sb3_maddpg.envs.network import Network
from sb3_maddpg.envs.scenarios import PRESETS, Scenario, catalogue, get_scenario

if TYPE_CHECKING:
    from sb3_maddpg.envs.joint_env import JointTrafficEnv, episode_decisions, make_env, make_parallel_env
    from sb3_maddpg.envs.traffic_env import TrafficSignalEnv

__all__ = [
    "PRESETS",
    "JointTrafficEnv",
    "Network",
    "Scenario",
    "ScenarioError",
    "SimulationError",
    "SimulationWarning",
    "TrafficSignalEnv",
    "catalogue",
    "episode_decisions",
    "get_scenario",
    "make_env",
    "make_parallel_env",
]

# The environments pull in SUMO's bindings and PettingZoo: imported on first use (PEP 562), so that
# reading the catalogue (the CLI's `scenarios`, its argument checks) stays fast.
_LAZY = {
    "JointTrafficEnv": "sb3_maddpg.envs.joint_env",
    "episode_decisions": "sb3_maddpg.envs.joint_env",
    "make_env": "sb3_maddpg.envs.joint_env",
    "make_parallel_env": "sb3_maddpg.envs.joint_env",
    "TrafficSignalEnv": "sb3_maddpg.envs.traffic_env",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


for _name in catalogue():
    if f"sb3_maddpg/{_name}-v0" not in gym.registry:
        gym.register(f"sb3_maddpg/{_name}-v0", entry_point="sb3_maddpg.envs.joint_env:make_env", kwargs={"scenario": _name})
