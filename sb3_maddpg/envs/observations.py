"""Observation functions: what an intersection's agent sees, normalised to [0, 1].

- ``"paper"``: the paper's state exactly, up to constant scaling: the sum over incoming lanes of
  the first (front) vehicle's waiting time, divided by (300 s x number of incoming lanes), and the
  sum of lane volumes (queued + moving vehicles) divided by the lanes' jam capacity (length / 7.5 m).
- ``"lanes"``: per incoming lane the front vehicle's waiting time / 300 s, the volume and the queue
  (halting vehicles) / capacity, then the current green phase one-hot and whether the minimum green
  has elapsed (the agent may switch now).
- ``"lanes+out"``: ``"lanes"`` and, before the phase, per outgoing lane the volume and the queue / capacity:
  a light sees that the road it would send traffic into is full.
- ``"lanes+short-out"``: the same for the outgoing lanes that are another light's incoming lanes and
  hold fewer than :data:`SHORT_ROAD_VEHICLES` vehicles (the lanes read for them): between two lights
  that close a queue has no room and reaches back into the junctions, which then lock each other.
  On a network without such roads it is ``"lanes"``, value for value.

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
OBSERVATIONS = ("lanes", "lanes+out", "lanes+short-out", "paper")
SHORT_ROAD_VEHICLES = 4.0  # a road between two lights that holds fewer (30 m) is "short" for "lanes+short-out"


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


def observed_out_lanes(kind: str, lights: Sequence[TrafficLight]) -> list[np.ndarray]:
    """Per agent, which of its outgoing lanes (positions in ``out_lanes``) its observation reads: all
    (``"lanes+out"``), the short roads into another light (``"lanes+short-out"``) or none.

    :param kind: one of :data:`OBSERVATIONS`
    :param lights: the agents' traffic lights
    """
    if kind == "lanes+out":
        return [np.arange(len(s.out_lanes)) for s in lights]
    if kind != "lanes+short-out":
        return [np.zeros(0, dtype=int) for _ in lights]
    entering = [set(s.in_lanes) for s in lights]

    def short_road_into_another(i: int, lane: str, capacity: float) -> bool:
        return capacity < SHORT_ROAD_VEHICLES and any(lane in lanes for j, lanes in enumerate(entering) if j != i)

    return [
        np.array(
            [k for k, (lane, c) in enumerate(zip(s.out_lanes, s.out_lane_capacity)) if short_road_into_another(i, lane, c)],
            dtype=int,
        )
        for i, s in enumerate(lights)
    ]


def observation_size(kind: str, light: TrafficLight, n_out: int = 0) -> int:
    """Size of one agent's observation.

    :param kind: one of :data:`OBSERVATIONS`
    :param light: the agent's traffic light
    :param n_out: the outgoing lanes it reads (:func:`observed_out_lanes`)
    """
    if kind == "paper":
        return 2
    return 3 * len(light.in_lanes) + 2 * n_out + light.n_phases + 1


class ObservationFunction:
    """Computes all agents' observations at once, as one joint vector in agent order.

    :param kind: one of :data:`OBSERVATIONS`
    :param lights: the agents' traffic lights
    :param in_lanes: per agent, indices of its incoming lanes in the readings
    :param n_lanes: number of lanes in the readings
    :param out_lanes: per agent, indices of its outgoing lanes in the readings (needed by the kinds that
        read some, :func:`observed_out_lanes`)
    """

    def __init__(
        self,
        kind: str,
        lights: Sequence[TrafficLight],
        in_lanes: Sequence[np.ndarray],
        n_lanes: int,
        out_lanes: Sequence[np.ndarray] | None = None,
    ) -> None:
        self.kind = kind
        read_out = observed_out_lanes(kind, lights)
        if out_lanes is None and any(len(k) for k in read_out):
            raise ValueError(f"the {kind!r} observation reads outgoing lanes: give their indices (out_lanes)")
        outs = [np.asarray(out_lanes[i], dtype=int)[k] for i, k in enumerate(read_out)] if out_lanes is not None else read_out
        self.sizes = [observation_size(kind, s, len(out)) for s, out in zip(lights, outs)]
        bounds = np.cumsum([0, *self.sizes])
        self.slices = [slice(int(a), int(b)) for a, b in itertools.pairwise(bounds)]
        # A lane into one light and out of another is read (and measured) the same for both.
        self._capacity = np.ones(n_lanes)
        for s, idx, k, out in zip(lights, in_lanes, read_out, outs):
            self._capacity[idx] = s.lane_capacity
            if len(k):
                self._capacity[out] = s.out_lane_capacity[k]
        self._in_cat = np.concatenate(in_lanes)
        self._starts = np.cumsum([0, *[len(i) for i in in_lanes[:-1]]])
        self._n_in = np.array([len(i) for i in in_lanes], dtype=np.float64)
        self._capacity_sum = np.add.reduceat(self._capacity[self._in_cat], self._starts)
        n_phases = [s.n_phases for s in lights]
        self._phase_offset = np.cumsum([0, *n_phases[:-1]])
        # For "lanes": the joint vector gathers from [first_wait | volume | queue | phase one-hots | flags]
        # (the "+out" kinds also the volume and queue of the outgoing lanes read).
        phase_base, flag_base = 3 * n_lanes, 3 * n_lanes + sum(n_phases)
        self._gather = np.concatenate(
            [
                np.concatenate(
                    [
                        *(idx, n_lanes + idx, 2 * n_lanes + idx),
                        *(n_lanes + out, 2 * n_lanes + out),
                        *(phase_base + off + np.arange(p), [flag_base + i]),
                    ]
                )
                for i, (idx, out, off, p) in enumerate(zip(in_lanes, outs, self._phase_offset, n_phases))
            ]
        ).astype(int)
        self._features = np.zeros(flag_base + len(lights))

    @property
    def spaces(self) -> list[spaces.Box]:
        """Each agent's observation space, in agent order."""
        return [spaces.Box(0.0, 1.0, shape=(size,), dtype=np.float32) for size in self.sizes]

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
