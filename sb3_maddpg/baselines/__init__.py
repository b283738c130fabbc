"""SB3 baselines of the paper and of RESCO: centralized DQN, parameter-shared independent DQN and DDPG."""

from sb3_maddpg.baselines.ddpg import PhaseDDPG
from sb3_maddpg.baselines.independent import SharedAgentPredictor, load_shared_model
from sb3_maddpg.baselines.joint_dqn import MAX_JOINT_ACTIONS, JointDiscreteAction, JointDQNPredictor, load_joint_dqn
from sb3_maddpg.baselines.shared_env import SeededSB3VecEnv, TeamVecMonitor, make_shared_vec_env, shared_parallel_env

__all__ = [
    "MAX_JOINT_ACTIONS",
    "JointDQNPredictor",
    "JointDiscreteAction",
    "PhaseDDPG",
    "SeededSB3VecEnv",
    "SharedAgentPredictor",
    "TeamVecMonitor",
    "load_joint_dqn",
    "load_shared_model",
    "make_shared_vec_env",
    "shared_parallel_env",
]
