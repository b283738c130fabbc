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

from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from sb3_maddpg.envs.signals import SignalLayout

WAIT_SCALE_S = 300.0
OBSERVATIONS = ("lanes", "paper")


@dataclass
class LaneReadings:
    """Lane measurements at one instant, over the env's lane list.

    :param vehicles: vehicles on each lane (volume)
    :param halting: halting vehicles (speed < 0.1 m/s) on each lane (queue)
    :param waiting: sum of the waiting times of the vehicles on each lane (s)
    :param first_wait: waiting time of the front vehicle of each lane (s)
    """

    vehicles: np.ndarray
    halting: np.ndarray
    waiting: np.ndarray
    first_wait: np.ndarray


def observation_size(kind: str, layout: SignalLayout) -> int:
    """Size of one agent's observation.

    :param kind: ``"paper"`` or ``"lanes"``
    :param layout: the agent's traffic light
    """
    if kind == "paper":
        return 2
    return 3 * len(layout.in_lanes) + layout.n_phases + 1


def observation_space(kind: str, layout: SignalLayout) -> spaces.Box:
    """The Box an agent's observations lie in.

    :param kind: ``"paper"`` or ``"lanes"``
    :param layout: the agent's traffic light
    """
    return spaces.Box(0.0, 1.0, shape=(observation_size(kind, layout),), dtype=np.float32)


def observe(
    kind: str, layout: SignalLayout, lanes: np.ndarray, readings: LaneReadings, phase: int, can_switch: bool
) -> np.ndarray:
    """One agent's observation.

    :param kind: ``"paper"`` or ``"lanes"``
    :param layout: the agent's traffic light
    :param lanes: indices of the light's incoming lanes in the readings
    :param readings: the current lane readings
    :param phase: index of the current green phase
    :param can_switch: whether the minimum green has elapsed and no yellow is running
    """
    first_wait = readings.first_wait[lanes]
    volume = readings.vehicles[lanes]
    if kind == "paper":
        obs = np.array(
            [first_wait.sum() / (WAIT_SCALE_S * len(lanes)), volume.sum() / layout.lane_capacity.sum()], dtype=np.float32
        )
    else:
        one_hot = np.zeros(layout.n_phases, dtype=np.float32)
        one_hot[phase] = 1.0
        obs = np.concatenate(
            [
                first_wait / WAIT_SCALE_S,
                volume / layout.lane_capacity,
                readings.halting[lanes] / layout.lane_capacity,
                one_hot,
                [float(can_switch)],
            ]
        ).astype(np.float32)
    return np.clip(obs, 0.0, 1.0)
