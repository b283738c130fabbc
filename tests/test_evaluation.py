"""Evaluation: the runner's metrics against SUMO's own tripinfo output, determinism, a real network."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import libsumo
import numpy as np
import pytest
from conftest import COLOGNE8_SHORT, TINY_ROUTES

from sb3_maddpg.controllers import FixedTimeController, MaxPressureController, RandomController
from sb3_maddpg.evaluation import episode_metrics, evaluate
from tests.conftest import RESULT_KEYS

pytestmark = pytest.mark.usefixtures("no_sumo_left")

TRIP_FIELDS = ("depart", "departDelay", "arrival", "duration", "timeLoss", "waitingTime")
# The hand computations read the queues once per decision: 1 s decisions (tiny's own preset is resco's).
PAPER = {"preset": "paper"}


@pytest.fixture(scope="module")
def tiny_max_pressure() -> dict:
    return evaluate("max-pressure", "tiny", seed=0, env_kwargs=PAPER)


@pytest.fixture
def own_episode(open_env, tmp_path: Path):
    """The same episode as ``tiny_max_pressure``, played here with a tripinfo output."""
    tripinfo = tmp_path / "tripinfo.xml"
    env = open_env(
        "tiny",
        **PAPER,
        record_queues=True,
        sumo_args=["--tripinfo-output", str(tripinfo), "--tripinfo-output.write-unfinished", "true"],
    )
    pe = env.parallel_env
    controlled = sorted({lane for s in pe.signals for lane in s.in_lanes})
    controller = MaxPressureController(env)
    obs, _ = env.reset(seed=0)
    done, queues = False, []
    while not done:
        action, _ = controller.predict(obs)
        obs, _, terminated, truncated, _ = env.step(action)
        done = terminated or truncated
        queues.append(np.mean([libsumo.lane.getLastStepHaltingNumber(lane) for lane in controlled]))
    history = list(pe.queue_history)
    env.close()  # SUMO writes the tripinfo now
    elements = list(ET.parse(tripinfo).iter("tripinfo"))
    trips = [{field: float(t.get(field)) for field in TRIP_FIELDS} for t in elements]
    ids = [t.get("id") for t in elements]
    return {"trips": trips, "ids": ids, "queue_history": history, "queues_by_hand": queues, "begin": pe.begin, "end": pe.end}


def test_metrics_match_the_tripinfo(tiny_max_pressure: dict, own_episode: dict) -> None:
    m, trips = tiny_max_pressure, own_episode["trips"]
    assert RESULT_KEYS <= set(m) and (m["scenario"], m["controller"], m["seed"]) == ("tiny", "max-pressure", 0)
    arrived = [t for t in trips if t["arrival"] >= 0]
    assert 0 < len(arrived) < len(trips)  # some trips were unfinished at the end: they are written too
    assert m["trips_completed"] == len(arrived)
    assert m["timeloss_mean"] == pytest.approx(np.mean([t["timeLoss"] for t in trips]))
    assert m["duration_mean"] == pytest.approx(np.mean([t["duration"] for t in trips]))
    assert m["waiting_mean"] == pytest.approx(np.mean([t["waitingTime"] for t in trips]))
    assert m["teleports"] == 0  # teleporting is off (RESCO's setting)


def test_queue_metric_is_the_mean_of_the_per_second_queue(tiny_max_pressure: dict, own_episode: dict) -> None:
    history = own_episode["queue_history"]
    assert len(history) == 300  # one value per simulation second
    np.testing.assert_allclose(history, own_episode["queues_by_hand"])  # 1 s decisions: one value per step
    assert tiny_max_pressure["queue_mean"] == pytest.approx(np.mean(history))
    assert tiny_max_pressure["queue_mean"] > 0


def test_series_per_minute(tiny_max_pressure: dict, own_episode: dict) -> None:
    series, begin = tiny_max_pressure["series"], own_episode["begin"]
    assert [row["minute"] for row in series] == [1, 2, 3, 4, 5]
    assert sum(row["arrived"] for row in series) == tiny_max_pressure["trips_completed"]
    assert [row["arrived_cumulative"] for row in series] == list(np.cumsum([row["arrived"] for row in series]))
    arrived = [t for t in own_episode["trips"] if t["arrival"] >= 0]
    for row in series:
        m = row["minute"]
        in_minute = [t for t in arrived if math.ceil((t["arrival"] - begin) / 60) == m]  # (60(m-1), 60m]
        assert row["arrived"] == len(in_minute)
        if in_minute:
            assert row["delay_mean"] == pytest.approx(np.mean([t["timeLoss"] + t["departDelay"] for t in in_minute]))
        else:
            assert math.isnan(row["delay_mean"])
        assert row["queue_mean"] == pytest.approx(np.mean(own_episode["queue_history"][(m - 1) * 60 : m * 60]))


def test_delay_counts_every_vehicle_due_in_the_episode(tiny_max_pressure: dict, own_episode: dict) -> None:
    """delay_mean (DESIGN.md): tripinfo timeLoss + departDelay, plus end - planned departure for each vehicle
    due before the end that never got onto the network."""
    end = own_episode["end"]
    planned = {v.get("id"): float(v.get("depart")) for v in ET.parse(TINY_ROUTES).iter("vehicle")}
    due = {v for v, t in planned.items() if t < end}
    entered = set(own_episode["ids"])
    never = due - entered
    delays = [t["timeLoss"] + t["departDelay"] for t in own_episode["trips"]] + [end - planned[v] for v in never]
    assert tiny_max_pressure["vehicles"] == len(due)
    assert tiny_max_pressure["delay_mean"] == pytest.approx(np.mean(delays))


@pytest.mark.parametrize("controller", ["fixed", "max-pressure", "random"])
def test_same_seed_same_metrics(controller: str) -> None:
    assert evaluate(controller, "tiny", seed=7) == evaluate(controller, "tiny", seed=7)


def test_random_controller_depends_on_the_seed() -> None:
    runs = [evaluate("random", "tiny", seed=s) for s in (0, 1)]
    assert runs[0]["delay_mean"] != runs[1]["delay_mean"]
    assert runs[0]["seed"] == 0 and runs[1]["seed"] == 1


def test_fixed_time_differs_from_max_pressure(tiny_max_pressure: dict) -> None:
    fixed = evaluate("fixed", "tiny", seed=0, env_kwargs=PAPER)
    assert fixed["controller"] == "fixed"
    assert fixed["series"] != tiny_max_pressure["series"]


def test_traci_backend_gives_the_same_metrics(tiny_max_pressure: dict) -> None:
    assert evaluate("max-pressure", "tiny", seed=0, env_kwargs={**PAPER, "backend": "traci"}) == tiny_max_pressure


def test_any_predictor_can_be_evaluated() -> None:
    class AlwaysPhaseOne:
        def predict(self, observation, state=None, episode_start=None, deterministic=True):
            return np.ones(4, dtype=int), None

    m = evaluate(AlwaysPhaseOne(), "tiny", seed=0)
    assert m["controller"] == "AlwaysPhaseOne" and m["trips_completed"] > 0


def test_unknown_controller_is_a_clear_error() -> None:
    with pytest.raises((ValueError, FileNotFoundError), match="no-such-controller"):
        evaluate("no-such-controller", "tiny")


def test_controllers_need_a_traffic_env(tiny_env) -> None:
    with pytest.raises(ValueError, match="signal_control='program'"):
        FixedTimeController(tiny_env)
    with pytest.raises(ValueError, match="needs a traffic env"):
        RandomController(object())
    with pytest.raises(ValueError, match="reset the env first"):
        MaxPressureController(tiny_env).act()


def test_cologne8_max_pressure_short_window() -> None:
    m = evaluate("max-pressure", "cologne8", seed=0, env_kwargs=COLOGNE8_SHORT)
    assert (m["scenario"], m["controller"]) == ("cologne8", "max-pressure")
    assert 50 < m["trips_completed"] <= m["vehicles"]
    assert 0 < m["timeloss_mean"] < m["duration_mean"] < 300
    assert 0 < m["delay_mean"] < 300 and 0 <= m["waiting_mean"] < 300
    assert 0 < m["queue_mean"] < 5 and m["teleports"] == 0
    assert len(m["series"]) == 5 and m["series"][-1]["arrived_cumulative"] == m["trips_completed"]


def test_episode_metrics_by_hand() -> None:
    trips = {
        "depart": np.array([0.0, 10.0, 20.0, 50.0]),
        "departDelay": np.array([0.0, 1.0, 0.0, 2.0]),
        "arrival": np.array([30.0, 60.0, 61.0, -1.0]),
        "duration": np.array([30.0, 50.0, 41.0, 70.0]),
        "timeLoss": np.array([1.0, 2.0, 3.0, 4.0]),
        "waitingTime": np.array([0.0, 1.0, 2.0, 3.0]),
    }
    m = episode_metrics(trips, np.array([5.0]), [1.0] * 60 + [3.0] * 60, teleports=2, begin=0, end=120)
    assert m["trips_completed"] == 3 and m["vehicles"] == 5 and m["teleports"] == 2
    assert m["delay_mean"] == pytest.approx((1 + 3 + 3 + 6 + 5) / 5)
    assert m["timeloss_mean"] == 2.5 and m["duration_mean"] == 47.75 and m["waiting_mean"] == 1.5
    assert m["queue_mean"] == 2.0
    assert [(r["arrived"], r["arrived_cumulative"], r["queue_mean"], r["delay_mean"]) for r in m["series"]] == [
        (2, 2, 1.0, 2.0),
        (1, 3, 3.0, 3.0),
    ]
