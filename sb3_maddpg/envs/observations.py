"""Observation functions: what an intersection's agent sees, normalised to [0, 1].

- ``"paper"``: the paper's state exactly, up to constant scaling: the sum over incoming lanes of
  the first (front) vehicle's waiting time, divided by (300 s x number of incoming lanes), and the
  sum of lane volumes (queued + moving vehicles) divided by the lanes' jam capacity (length / 7.5 m).
- ``"lanes"``: per incoming lane the front vehicle's waiting time / 300 s, the volume and the queue
  (halting vehicles) / capacity, then the current green phase one-hot and whether the minimum green
  has elapsed (the agent may switch now).

Every value is clipped to [0, 1] so the observation always lies inside its space.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from sb3_maddpg.envs.signals import TrafficLight

WAIT_SCALE_S = 300.0
OBSERVATIONS = ("lanes", "paper")


@dataclass
class LaneReadings:
    """Lane measurements at one instant, over the env's lane list.

    :param vehicles: vehicles on each lane (volume)
    :param halting: halting vehicles (speed < 0.1 m/s) on each lane (queue)
    :param waiting: sum of the waiting times of the vehicles on each lane (s)
    :param first_wait: waiting time of the front vehicle of each lane (s)
    :param co2: CO2 emitted by the vehicles on each lane since the last reading (mg); added up only
        for the ``"co2"`` reward, else None
    """

    vehicles: np.ndarray
    halting: np.ndarray
    waiting: np.ndarray
    first_wait: np.ndarray
    co2: np.ndarray | None = None


def observation_size(kind: str, light: TrafficLight) -> int:
    """Size of one agent's observation.

    :param kind: ``"paper"`` or ``"lanes"``
    :param light: the agent's traffic light
    """
    if kind == "paper":
        return 2
    return 3 * len(light.in_lanes) + light.n_phases + 1


def observation_space(kind: str, light: TrafficLight) -> spaces.Box:
    """The Box an agent's observations lie in.

    :param kind: ``"paper"`` or ``"lanes"``
    :param light: the agent's traffic light
    """
    return spaces.Box(0.0, 1.0, shape=(observation_size(kind, light),), dtype=np.float32)


class ObservationFunction:
    """Computes all agents' observations at once, as one joint vector in agent order.

    :param kind: ``"paper"`` or ``"lanes"``
    :param lights: the agents' traffic lights
    :param in_lanes: per agent, indices of its incoming lanes in the readings
    :param n_lanes: number of lanes in the readings
    """

    def __init__(self, kind: str, lights: Sequence[TrafficLight], in_lanes: Sequence[np.ndarray], n_lanes: int) -> None:
        self.kind = kind
        self.sizes = [observation_size(kind, s) for s in lights]
        bounds = np.cumsum([0, *self.sizes])
        self.slices = [slice(int(a), int(b)) for a, b in itertools.pairwise(bounds)]
        self._capacity = np.ones(n_lanes)
        for s, idx in zip(lights, in_lanes):
            self._capacity[idx] = s.lane_capacity
        self._in_cat = np.concatenate(in_lanes)
        self._starts = np.cumsum([0, *[len(i) for i in in_lanes[:-1]]])
        self._n_in = np.array([len(i) for i in in_lanes], dtype=np.float64)
        self._capacity_sum = np.add.reduceat(self._capacity[self._in_cat], self._starts)
        n_phases = [s.n_phases for s in lights]
        self._phase_offset = np.cumsum([0, *n_phases[:-1]])
        # For "lanes": the joint vector gathers from [first_wait | volume | queue | phase one-hots | flags].
        phase_base, flag_base = 3 * n_lanes, 3 * n_lanes + sum(n_phases)
        self._gather = np.concatenate(
            [
                np.concatenate([idx, n_lanes + idx, 2 * n_lanes + idx, phase_base + off + np.arange(p), [flag_base + i]])
                for i, (idx, off, p) in enumerate(zip(in_lanes, self._phase_offset, n_phases))
            ]
        ).astype(int)
        self._features = np.zeros(flag_base + len(lights))

    def __call__(self, readings: LaneReadings, phases: np.ndarray, can_switch: np.ndarray) -> np.ndarray:
        """The joint observation.

        :param readings: the current lane readings
        :param phases: each agent's current green phase index
        :param can_switch: whether each agent's minimum green has elapsed and no yellow is running
        """
        if self.kind == "paper":
            wait = np.add.reduceat(readings.first_wait[self._in_cat], self._starts) / (WAIT_SCALE_S * self._n_in)
            volume = np.add.reduceat(readings.vehicles[self._in_cat], self._starts) / self._capacity_sum
            obs = np.stack([wait, volume], axis=1).reshape(-1)
        else:
            n = len(self._capacity)
            f = self._features
            f[:n] = readings.first_wait / WAIT_SCALE_S
            f[n : 2 * n] = readings.vehicles / self._capacity
            f[2 * n : 3 * n] = readings.halting / self._capacity
            f[3 * n : -len(phases)] = 0.0
            f[3 * n + self._phase_offset + phases] = 1.0
            f[-len(phases) :] = can_switch
            obs = f[self._gather]
        return np.clip(obs, 0.0, 1.0).astype(np.float32)
