"""Rule-based signal controllers with the ``predict`` signature of SB3 models.

Evaluation treats every controller alike: ``actions, _ = controller.predict(obs)``. A controller
whose ``signal_control`` is ``"program"`` asks the env to run the network's own signal programs.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from sb3_maddpg.envs.joint_env import JointTrafficEnv
from sb3_maddpg.envs.traffic_env import TrafficSignalEnv


def _parallel_env(env: Any) -> TrafficSignalEnv:
    unwrapped = env.unwrapped if hasattr(env, "unwrapped") else env
    if isinstance(unwrapped, JointTrafficEnv):
        return unwrapped.parallel_env
    if isinstance(unwrapped, TrafficSignalEnv):
        return unwrapped
    raise ValueError(
        f"a rule-based controller needs a traffic env (JointTrafficEnv or TrafficSignalEnv), got {type(env).__name__}"
    )


class RuleBasedController:
    """Base class: a controller of all the lights of one traffic env.

    :param env: the traffic env it controls (joint or parallel)
    """

    signal_control = "agents"

    def __init__(self, env: Any) -> None:
        self.env = _parallel_env(env)

    def act(self) -> np.ndarray:
        """One green-phase index per agent, in agent order."""
        raise NotImplementedError

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, None]:
        """Actions for the current state of the env, shaped like SB3's ``predict``.

        :param observation: the joint observation (unused by rule-based controllers, which read SUMO)
        :param state: unused (no recurrent state)
        :param episode_start: unused
        :param deterministic: unused
        """
        actions = self.act()
        return (actions[None] if np.ndim(observation) == 2 else actions), None


class FixedTimeController(RuleBasedController):
    """The network's own fixed-time signal programs (the env runs them; actions are ignored)."""

    signal_control = "program"

    def __init__(self, env: Any) -> None:
        super().__init__(env)
        if self.env.signal_control != "program":
            raise ValueError("fixed-time control runs the network's own programs: build the env with signal_control='program'")

    def act(self) -> np.ndarray:
        return self.env.phases.astype(np.int64)


class MaxPressureController(RuleBasedController):
    """Max-pressure control (Varaiya 2013): the green phase with the largest pressure.

    A phase's pressure is the sum over its green movements of the vehicles on the upstream lane
    minus the vehicles on the downstream lane. The env's yellow and minimum green still apply.
    """

    def act(self) -> np.ndarray:
        env = self.env
        readings = env.last_readings
        if readings is None:
            raise ValueError("max-pressure needs lane readings: reset the env first")
        actions = []
        for s, inc, out in zip(env.signals, env.in_lane_index, env.out_lane_index):
            up, down = readings.vehicles[inc], readings.vehicles[out]
            pressure = [sum(up[i] - down[o] for i, o in moves) for moves in s.movements]
            actions.append(int(np.argmax(pressure)))
        return np.array(actions, dtype=np.int64)


class RandomController(RuleBasedController):
    """A uniformly random green phase for every light at every decision.

    :param env: the traffic env it controls
    :param seed: seed of its random generator
    """

    def __init__(self, env: Any, seed: int | None = None) -> None:
        super().__init__(env)
        self.rng = np.random.default_rng(seed)

    def act(self) -> np.ndarray:
        return np.array([self.rng.integers(s.n_phases) for s in self.env.signals], dtype=np.int64)


CONTROLLERS: dict[str, type[RuleBasedController]] = {
    "fixed": FixedTimeController,
    "max-pressure": MaxPressureController,
    "random": RandomController,
}
