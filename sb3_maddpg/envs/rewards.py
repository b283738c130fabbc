"""Reward functions, measured after the decision (at t + delta_time), per intersection.

- ``"paper"`` (default): r_i = -a1 (sum_{l in Lp} a2 q[l] + sum_{l not in Lp} b2 q[l])
  - b1 (sum_{l in Lp} a2 w[l] + sum_{l not in Lp} b2 w[l]), with q the queue (halting vehicles) and
  w the summed waiting time (s) of the vehicles on incoming lane l, and Lp the priority lanes.
  Requires a1, b1 >= 0, a2 >= b2 >= 0, a2 + b2 = 1.
- ``"queue"``: minus the halting vehicles on the incoming lanes.
- ``"pressure"``: vehicles on the outgoing lanes minus vehicles on the incoming lanes.
- ``"diff-waiting-time"``: the decrease of the incoming lanes' summed waiting time since the last
  decision, in units of 100 s (sumo-rl's default reward, on lane waiting times).
- ``"co2"``: minus the CO2 (g) that the vehicles on the incoming lanes emitted since the last
  decision, second by second (SUMO's HBEFA model of their vehicle types): idling and stop-and-go
  cost the most.

Every reward is multiplied by ``reward_scale`` (the paper's r_c).
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping, Sequence

import numpy as np

from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.observations import LaneReadings
from sb3_maddpg.envs.signals import TrafficLight

REWARDS = ("paper", "queue", "pressure", "diff-waiting-time", "co2")
PAPER_DEFAULTS = {"a1": 1.0, "b1": 0.01, "a2": 0.5, "b2": 0.5}


def _is_number(value: object) -> bool:
    """A real number (numpy's too), but not a bool: ``True`` as a weight is a mistake, not 1."""
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def check_paper_weights(a1: float, b1: float, a2: float, b2: float) -> None:
    """Raise a ScenarioError naming the value at fault if the paper's reward weights are invalid.

    :param a1: weight of the queue term
    :param b1: weight of the waiting-time term
    :param a2: weight of priority lanes
    :param b2: weight of the other lanes
    """
    for name, value in (("a1", a1), ("b1", b1), ("a2", a2), ("b2", b2)):
        if not (_is_number(value) and math.isfinite(value)) or value < 0:
            raise ScenarioError(f"reward weight {name}={value!r} is invalid: the paper's weights must be finite and >= 0")
    if a2 < b2:
        raise ScenarioError(f"reward weights a2={a2} < b2={b2}: priority lanes must weigh at least as much (a2 >= b2)")
    if not math.isclose(a2 + b2, 1.0, abs_tol=1e-9):
        raise ScenarioError(f"reward weights a2 + b2 = {a2 + b2:g}: the paper requires a2 + b2 = 1")


def lane_priorities(lights: Sequence[TrafficLight], priority_lanes: Mapping[str, Sequence[str]] | None) -> list[np.ndarray]:
    """For each light, a boolean mask over its incoming lanes marking the priority lanes Lp.

    :param lights: the lights, in agent order
    :param priority_lanes: traffic light id -> lane or edge ids of its priority approaches
    """
    masks = [np.zeros(len(light.in_lanes), dtype=bool) for light in lights]
    by_id = {light.tls_id: i for i, light in enumerate(lights)}
    for tls_id, ids in (priority_lanes or {}).items():
        if tls_id not in by_id:
            raise ScenarioError(f"priority_lanes names traffic light {tls_id!r}, which is not in the network's agents")
        light = lights[by_id[tls_id]]
        if isinstance(ids, str):
            ids = [ids]
        for lane_or_edge in ids:
            hits = [
                i for i, lane in enumerate(light.in_lanes) if lane == lane_or_edge or lane.rsplit("_", 1)[0] == lane_or_edge
            ]
            if not hits:
                raise ScenarioError(
                    f"priority lane {lane_or_edge!r} is not an incoming lane or edge of traffic light {tls_id!r} "
                    f"(its incoming lanes: {', '.join(light.in_lanes)})"
                )
            masks[by_id[tls_id]][hits] = True
    return masks


class RewardFunction:
    """Computes every agent's reward from the lane readings.

    :param kind: one of ``REWARDS``
    :param in_lanes: per agent, indices of its incoming lanes in the readings
    :param out_lanes: per agent, indices of its outgoing lanes in the readings
    :param priority: per agent, a boolean mask of its priority incoming lanes (paper reward)
    :param weights: the paper's a1, b1, a2, b2 (missing ones take ``PAPER_DEFAULTS``)
    :param scale: the reward scale r_c
    """

    def __init__(
        self,
        kind: str,
        in_lanes: Sequence[np.ndarray],
        out_lanes: Sequence[np.ndarray],
        priority: Sequence[np.ndarray],
        weights: Mapping[str, float] | None = None,
        scale: float = 1.0,
    ) -> None:
        if kind not in REWARDS:
            raise ScenarioError(f"unknown reward {kind!r}: use one of {', '.join(REWARDS)}")
        unknown = set(weights or {}) - set(PAPER_DEFAULTS)
        if unknown:
            raise ScenarioError(
                f"unknown reward weight(s) {', '.join(map(repr, sorted(unknown)))}: the paper reward takes a1, b1, a2, b2"
            )
        if not (_is_number(scale) and math.isfinite(scale) and scale > 0):
            raise ScenarioError(f"reward_scale={scale!r} is invalid: it must be a finite number > 0")
        self.weights = {**PAPER_DEFAULTS, **(weights or {})}
        check_paper_weights(**self.weights)
        self.kind = kind
        self._in_cat, self._in_starts = np.concatenate(in_lanes), np.cumsum([0, *[len(i) for i in in_lanes[:-1]]])
        self._out_cat, self._out_starts = np.concatenate(out_lanes), np.cumsum([0, *[len(i) for i in out_lanes[:-1]]])
        self._lane_weights = np.concatenate([np.where(p, self.weights["a2"], self.weights["b2"]) for p in priority])
        self.scale = float(scale)
        self._last_wait = np.zeros(len(in_lanes))

    def _per_agent(self, values: np.ndarray) -> np.ndarray:
        return np.add.reduceat(values[self._in_cat], self._in_starts)

    def reset(self, readings: LaneReadings) -> None:
        """Start a new episode from these readings.

        :param readings: the lane readings at the episode's start
        """
        self._last_wait = self._per_agent(readings.waiting)

    def __call__(self, readings: LaneReadings) -> np.ndarray:
        """Rewards of all agents, in agent order.

        :param readings: the lane readings after the decision
        """
        if self.kind == "paper":
            w = self._lane_weights
            queue = np.add.reduceat(w * readings.halting[self._in_cat], self._in_starts)
            wait = np.add.reduceat(w * readings.waiting[self._in_cat], self._in_starts)
            r = -self.weights["a1"] * queue - self.weights["b1"] * wait
        elif self.kind == "queue":
            r = -self._per_agent(readings.halting)
        elif self.kind == "pressure":
            r = np.add.reduceat(readings.vehicles[self._out_cat], self._out_starts) - self._per_agent(readings.vehicles)
        elif self.kind == "co2":
            r = -self._per_agent(readings.co2) / 1000.0  # mg -> g
        else:
            wait = self._per_agent(readings.waiting)
            r = (self._last_wait - wait) / 100.0
            self._last_wait = wait
        return np.asarray(r, dtype=np.float64) * self.scale
