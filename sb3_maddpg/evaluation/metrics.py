"""Episode metrics from SUMO's own outputs (tripinfo with unfinished trips, statistics).

Definitions (also in the README):

- ``trips_completed``: vehicles that arrived during the episode (the paper's throughput).
- ``delay_mean``: mean over vehicles of tripinfo ``timeLoss + departDelay``, unfinished trips
  included, and each vehicle that never got onto the network counted with (episode end - planned
  departure): RESCO's "average delay" (s/veh).
- ``timeloss_mean``, ``duration_mean``, ``waiting_mean``: means of tripinfo ``timeLoss``,
  ``duration``, ``waitingTime`` over the vehicles that entered the network (s).
- ``queue_mean``: halting vehicles (speed < 0.1 m/s) per controlled incoming lane, averaged over the
  lanes and over every simulation second (veh).
- ``teleports``: SUMO's teleport count (statistic output).
- ``co2_g_per_veh``, ``fuel_ml_per_veh``, ``nox_mg_per_veh``: the CO2 (g), fuel (ml) and NOx (mg)
  that SUMO's emission device (HBEFA classes of the vehicle types) reports in tripinfo's
  ``emissions`` element, summed over the vehicles that entered the network, unfinished trips
  included, per such vehicle.
- ``series``: per minute of the episode: vehicles arrived, cumulative arrived, mean queue, and the
  mean delay of the vehicles that arrived in that minute.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

TRIP_FIELDS = ("depart", "departDelay", "arrival", "duration", "timeLoss", "waitingTime")
# tripinfo's <emissions> attributes (mg, fuel in ml with --emissions.volumetric-fuel) -> metric, unit factor
EMISSIONS = {"CO2_abs": ("co2_g_per_veh", 1e-3), "fuel_abs": ("fuel_ml_per_veh", 1.0), "NOx_abs": ("nox_mg_per_veh", 1.0)}


def _parse(path: Path) -> ET.ElementTree:
    try:
        return ET.parse(path)
    except (ET.ParseError, OSError) as exc:
        raise ValueError(f"SUMO's output {path} could not be read ({exc}): did the simulation end early?") from None


def read_tripinfo(path: Path) -> dict[str, np.ndarray]:
    """The tripinfo fields of every vehicle written by SUMO (arrival is -1 for unfinished trips).

    :param path: a tripinfo output file
    """
    trips = list(_parse(path).getroot().iter("tripinfo"))
    table = np.array([[float(t.get(f, "nan")) for f in TRIP_FIELDS] for t in trips], dtype=np.float64)
    table = table.reshape(-1, len(TRIP_FIELDS))
    emitted = [t.find("emissions") for t in trips]
    emissions = np.array([[float(e.get(f, "nan")) if e is not None else np.nan for f in EMISSIONS] for e in emitted])
    emissions = emissions.reshape(-1, len(EMISSIONS))
    return {
        "id": np.array([t.get("id") for t in trips], dtype=object),
        **{f: table[:, i] for i, f in enumerate(TRIP_FIELDS)},
        **{f: emissions[:, i] for i, f in enumerate(EMISSIONS)},
    }


def read_teleports(path: Path) -> int:
    """Total teleports from a SUMO statistic output file.

    :param path: a --statistic-output file
    """
    el = _parse(path).getroot().find("teleports")
    return int(el.get("total", 0)) if el is not None else 0


def _mean(values: np.ndarray) -> float:
    return float(values.mean()) if len(values) else math.nan


def episode_metrics(
    trips: dict[str, np.ndarray],
    pending_delays: np.ndarray,
    queue_per_second: Sequence[float],
    teleports: int,
    begin: float,
    end: float,
) -> dict[str, Any]:
    """The metrics of one episode (see the module docstring for the definitions).

    :param trips: tripinfo fields (from :func:`read_tripinfo`)
    :param pending_delays: per vehicle that never entered the network, (episode end - planned departure)
    :param queue_per_second: mean halting vehicles per controlled lane, every simulation second
    :param teleports: SUMO's teleport count
    :param begin: start of the episode (s)
    :param end: end of the episode (s)
    """
    arrived = trips["arrival"] >= 0
    delays = np.concatenate([trips["timeLoss"] + trips["departDelay"], pending_delays])
    minutes = max(1, math.ceil((end - begin) / 60))
    minute_of = np.clip(((trips["arrival"][arrived] - begin - 1) // 60).astype(int), 0, minutes - 1)
    arrivals = np.bincount(minute_of, minlength=minutes)
    delay_sum = np.bincount(minute_of, weights=(trips["timeLoss"] + trips["departDelay"])[arrived], minlength=minutes)
    queue = np.asarray(queue_per_second, dtype=np.float64)
    series = [
        {
            "minute": m + 1,
            "arrived": int(arrivals[m]),
            "arrived_cumulative": int(arrivals[: m + 1].sum()),
            "queue_mean": _mean(queue[m * 60 : (m + 1) * 60]),
            "delay_mean": float(delay_sum[m] / arrivals[m]) if arrivals[m] else math.nan,
        }
        for m in range(minutes)
    ]
    emissions = {
        metric: _mean(trips[field]) * factor
        for field, (metric, factor) in EMISSIONS.items()
        if field in trips and not np.isnan(trips[field]).any()  # the emission device was on for every vehicle
    }
    return {
        "trips_completed": int(arrived.sum()),
        "vehicles": len(delays),
        "delay_mean": _mean(delays),
        "timeloss_mean": _mean(trips["timeLoss"]),
        "duration_mean": _mean(trips["duration"]),
        "waiting_mean": _mean(trips["waitingTime"]),
        "queue_mean": _mean(queue),
        "teleports": int(teleports),
        **emissions,
        "series": series,
    }
