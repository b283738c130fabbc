"""Traffic-signal environments on SUMO: per-intersection (PettingZoo) and joint (gymnasium)."""

import gymnasium as gym

from sb3_maddpg.envs.errors import ScenarioError, SimulationError, SimulationWarning
from sb3_maddpg.envs.joint_env import JointTrafficEnv, make_env, make_parallel_env
from sb3_maddpg.envs.network import Network
from sb3_maddpg.envs.scenarios import PRESETS, Scenario, catalogue, get_scenario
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
    "get_scenario",
    "make_env",
    "make_parallel_env",
]

for _name in catalogue():
    if f"sb3_maddpg/{_name}-v0" not in gym.registry:
        gym.register(f"sb3_maddpg/{_name}-v0", entry_point="sb3_maddpg.envs.joint_env:make_env", kwargs={"scenario": _name})
