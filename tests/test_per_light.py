"""Emissions and per-intersection figures of an evaluation, against SUMO's own outputs by hand."""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from sb3_maddpg.cli import main
from sb3_maddpg.controllers import MaxPressureController
from sb3_maddpg.envs.scenarios import get_scenario, planned_routes
from sb3_maddpg.evaluation import evaluate
from sb3_maddpg.evaluation.per_light import EntryWait, charge_entry_waits, per_light_metrics, per_light_table

pytestmark = pytest.mark.usefixtures("no_sumo_left")


@pytest.fixture(scope="module")
def evaluated() -> dict:
    return evaluate("max-pressure", "tiny", seed=0, per_light=True)


EMISSION_DEVICE = ["--device.emissions.probability", "1", "--emissions.volumetric-fuel", "true"]


def _play(open_env, folder: Path, extra_args: list[str], **env_kwargs) -> dict:
    """The same episode as ``evaluated`` (or with other demand), played here with SUMO's tripinfo and edge data."""
    folder.mkdir(exist_ok=True)
    tripinfo, edges = folder / "tripinfo.xml", folder / "edges.xml"
    args = ["--tripinfo-output", str(tripinfo), "--tripinfo-output.write-unfinished", "true"]
    args += ["--edgedata-output", str(edges), *extra_args]
    env = open_env("tiny", record_queues=True, sumo_args=args, **env_kwargs)
    controller = MaxPressureController(env)
    obs, _ = env.reset(seed=0)
    done = False
    while not done:
        obs, _, terminated, truncated, _ = env.step(controller.predict(obs)[0])
        done = terminated or truncated
    lights = {s.tls_id: s.in_lanes for s in env.parallel_env.signals}
    env.close()  # SUMO writes its outputs now
    return {"trips": list(ET.parse(tripinfo).iter("tripinfo")), "edges": ET.parse(edges).getroot(), "lights": lights}


@pytest.fixture
def own_outputs(open_env, tmp_path: Path) -> dict:
    return _play(open_env, tmp_path, EMISSION_DEVICE)


def test_emission_metrics_are_tripinfos_sums_per_vehicle(evaluated: dict, own_outputs: dict) -> None:
    trips = own_outputs["trips"]
    emissions = [t.find("emissions") for t in trips]
    assert all(e is not None for e in emissions) and len(trips) > 0
    for metric, field, unit in (
        ("co2_g_per_veh", "CO2_abs", 1e-3),
        ("fuel_ml_per_veh", "fuel_abs", 1),
        ("nox_mg_per_veh", "NOx_abs", 1),
    ):
        by_hand = sum(float(e.get(field)) for e in emissions) * unit / len(trips)
        assert evaluated[metric] == pytest.approx(by_hand, rel=1e-9)
    assert 50 < evaluated["co2_g_per_veh"] < 1000  # a car's few hundred metres: grams, not milligrams


def test_the_emission_device_does_not_change_the_traffic(own_outputs: dict, open_env, tmp_path: Path) -> None:
    plain = _play(open_env, tmp_path / "plain", [])
    assert plain["trips"][0].find("emissions") is None

    def delays(outputs: dict) -> list[tuple[str, str, str]]:
        return [(t.get("id"), t.get("timeLoss"), t.get("departDelay")) for t in outputs["trips"]]

    assert delays(own_outputs) == delays(plain)


def _departed_on(trips: list[ET.Element]) -> dict[str, float]:
    """Edge -> the summed departDelay of the vehicles that departed on it."""
    waits: dict[str, float] = {}
    for trip in trips:
        edge = trip.get("departLane").rsplit("_", 1)[0]
        waits[edge] = waits.get(edge, 0.0) + float(trip.get("departDelay"))
    return waits


def _never_entered(routes: Path, trips: list[ET.Element], end: float) -> dict[str, tuple[str, float]]:
    """Vehicle -> (its route's first edge, end - planned departure) of the route file's vehicles that never entered."""
    root = ET.parse(routes).getroot()
    first = {r.get("id"): r.get("edges").split()[0] for r in root.iter("route")}
    entered = {t.get("id") for t in trips}
    return {
        v.get("id"): (first[v.get("route")], end - float(v.get("depart")))
        for v in root.iter("vehicle")
        if v.get("id") not in entered and float(v.get("depart")) < end
    }


def test_per_light_delay_and_throughput_are_the_edge_statistics_by_hand(evaluated: dict, own_outputs: dict) -> None:
    edges = {e.get("id"): e for e in own_outputs["edges"].iter("edge")}
    per_light = evaluated["per_light"]
    assert set(per_light) == set(own_outputs["lights"])
    # every tiny route starts on an approach: a vehicle's wait to enter is charged where it departs, or, for
    # one that never entered, on its route's first edge with (end - planned departure)
    entry = _departed_on(own_outputs["trips"])
    held = _never_entered(get_scenario("tiny").route_files[0], own_outputs["trips"], end=300)
    assert evaluated["vehicles"] == len(own_outputs["trips"]) + len(held) and sum(entry.values()) > 0
    for edge, wait in held.values():
        entry[edge] = entry.get(edge, 0.0) + wait
    for tls, in_lanes in own_outputs["lights"].items():
        approaches = sorted({lane.rsplit("_", 1)[0] for lane in in_lanes})
        assert sorted(per_light[tls]["approaches"]) == approaches
        lost = sum(float(edges[a].get("timeLoss")) + entry.get(a, 0.0) for a in approaches)
        not_in = sum(edge in approaches for edge, _ in held.values())
        drove = sum(float(edges[a].get("entered")) + float(edges[a].get("departed")) for a in approaches) + not_in
        assert per_light[tls]["delay_mean"] == pytest.approx(lost / drove)
        assert per_light[tls]["entry_delay"] == pytest.approx(sum(entry.get(a, 0.0) for a in approaches) / drove)
        assert per_light[tls]["throughput"] == sum(int(float(edges[a].get("left"))) for a in approaches)
        assert per_light[tls]["held"] == not_in and per_light[tls]["vehicles"] == drove
        for a in approaches:
            figures = per_light[tls]["approaches"][a]
            entered = float(edges[a].get("entered")) + float(edges[a].get("departed")) + figures["held"]
            assert figures["delay_mean"] == pytest.approx((float(edges[a].get("timeLoss")) + entry.get(a, 0.0)) / entered)
        worst = per_light[tls]["worst_approach"]
        assert per_light[tls]["approaches"][worst]["delay_mean"] == max(
            x["delay_mean"] for x in per_light[tls]["approaches"].values()
        )


BURST_ROUTES = """<routes>
    <route id="north" edges="bottom0A0 A0A1 A1top0"/>
    <route id="east" edges="left1A1 A1B1 B1right1"/>
{vehicles}
</routes>
"""


def test_the_wait_to_enter_is_charged_to_the_first_approach_as_tripinfo_says(open_env, tmp_path: Path) -> None:
    # 60 vehicles due at once on bottom0A0 (one lane): most wait to enter (departDelay > 0), some never do
    # by the end (300 s); one more is due in the last second, which SUMO never loads (the route file's route)
    burst = [f'    <vehicle id="b{i}" route="north" depart="200"/>' for i in range(60)]
    others = [f'    <vehicle id="e{i}" route="east" depart="{10 * i}"/>' for i in range(20)]
    vehicles = "\n".join([*others, *burst, '    <vehicle id="last" route="north" depart="299.5"/>'])
    routes = tmp_path / "burst.rou.xml"
    routes.write_text(BURST_ROUTES.format(vehicles=vehicles))
    result = evaluate("max-pressure", "tiny", seed=0, env_kwargs={"route_file": str(routes)}, per_light=True)
    own = _play(open_env, tmp_path / "own", [], route_file=str(routes))
    never = {vid: wait for vid, (_, wait) in _never_entered(routes, own["trips"], end=300).items()}
    assert len(never) > 1 and "last" in never and all(vid.startswith("b") or vid == "last" for vid in never)
    departed = _departed_on(own["trips"])
    assert departed["bottom0A0"] > 0

    approach = result["per_light"]["A0"]["approaches"]["bottom0A0"]
    edge = next(e for e in own["edges"].iter("edge") if e.get("id") == "bottom0A0")
    served = float(edge.get("entered")) + float(edge.get("departed"))
    charge = departed["bottom0A0"] + sum(never.values())
    assert approach["held"] == len(never) and approach["vehicles"] == served + len(never)
    assert approach["entry_delay"] * approach["vehicles"] == pytest.approx(charge)
    assert approach["delay_mean"] * approach["vehicles"] == pytest.approx(float(edge.get("timeLoss")) + charge)
    assert result["per_light"]["A0"]["worst_approach"] == "bottom0A0"
    # the east vehicles are charged where they enter, left1A1 (not B1's A1B1 further on)
    east = result["per_light"]["A1"]["approaches"]["left1A1"]
    assert east["entry_delay"] * east["vehicles"] == pytest.approx(departed.get("left1A1", 0.0))
    # every route crosses an approach, so the lights share out the network's whole entry wait
    charged = sum(
        a["entry_delay"] * a["vehicles"]
        for light in result["per_light"].values()
        for a in light["approaches"].values()
        if a["vehicles"]
    )
    assert charged == pytest.approx(sum(departed.values()) + sum(never.values()))
    assert result["delay_mean"] * result["vehicles"] == pytest.approx(
        sum(float(t.get("timeLoss")) for t in own["trips"]) + charged
    )


def test_the_entry_charge_goes_to_the_first_approach_and_counts_the_vehicles_it_has_not_reached() -> None:
    entry_waits = {
        "drove_on": EntryWait(5.0, ("feeder", "a", "b"), reached=3),  # through a: in edgeData's count
        "on_feeder": EntryWait(7.0, ("feeder", "a", "b"), reached=1),  # still before a at the end: held
        "outside": EntryWait(11.0, ("feeder", "a")),  # never entered: held
        "elsewhere": EntryWait(13.0, ("feeder", "exit")),  # crosses no approach: charged nowhere
        "second": EntryWait(17.0, ("b", "a"), reached=1),  # b comes first
    }
    charges = charge_entry_waits(entry_waits, {"a", "b"})
    assert charges == {"a": {"wait": 23.0, "held": 2}, "b": {"wait": 17.0, "held": 0}}
    edge_data = {
        "a": {"timeLoss": 40.0, "entered": 3.0, "departed": 0.0, "left": 3.0},
        "b": {"timeLoss": 2.0, "entered": 0.0, "departed": 1.0, "left": 1.0},
    }
    lanes = ["a_0", "a_1", "b_0"]
    report = per_light_metrics({"L": lanes[:2], "M": lanes[2:]}, edge_data, lanes, np.zeros((2, 3)), entry_waits)
    light = report["L"]
    assert light["vehicles"] == 5 and light["held"] == 2 and light["throughput"] == 3
    assert light["delay_mean"] == pytest.approx((40 + 23) / 5) and light["entry_delay"] == pytest.approx(23 / 5)
    assert light == {**light["approaches"]["a"], "worst_approach": "a", "approaches": light["approaches"]}
    assert report["M"]["delay_mean"] == pytest.approx(2 + 17) and report["M"]["held"] == 0


def test_planned_routes_read_references_own_routes_distributions_and_trips(tmp_path: Path) -> None:
    (tmp_path / "named.rou.xml").write_text(
        '<routes><route id="r" edges="x y"/><routeDistribution id="d"><route id="d0" edges="p q"/>'
        '<route id="d1" edges="s"/></routeDistribution></routes>'
    )
    (tmp_path / "demand.rou.xml").write_text(
        '<routes><vehicle id="ref" route="r" depart="0"/><vehicle id="dist" route="d" depart="0"/>'
        '<vehicle id="own" depart="0"><route edges="u v w"/></vehicle>'
        '<trip id="trip" from="f" via="g h" to="t" depart="0"/><vehicle id="lost" route="nowhere" depart="0"/></routes>'
    )
    routes = planned_routes([tmp_path / "named.rou.xml", tmp_path / "demand.rou.xml"])
    assert routes == {
        "ref": ("x", "y"),
        "dist": ("p", "q"),
        "own": ("u", "v", "w"),
        "trip": ("f", "g", "h", "t"),
        "lost": (),
    }


def test_per_light_queues_add_up_to_the_network_queue(evaluated: dict, own_outputs: dict) -> None:
    lanes = [lane for in_lanes in own_outputs["lights"].values() for lane in in_lanes]
    assert len(lanes) == len(set(lanes))  # tiny's lights share no lane, so their queues partition the network's
    total = sum(light["queue_mean"] for light in evaluated["per_light"].values())
    assert total == pytest.approx(evaluated["queue_mean"] * len(lanes))
    for light in evaluated["per_light"].values():
        assert light["queue_max"] >= max(a["queue_max"] for a in light["approaches"].values())
        assert light["queue_max"] >= light["queue_mean"] >= 0


def test_per_light_table_puts_the_worst_light_first(evaluated: dict) -> None:
    table = per_light_table(evaluated["per_light"]).splitlines()
    worst = max(evaluated["per_light"].items(), key=lambda item: item[1]["delay_mean"])
    assert table[2].startswith(worst[0]) and len(table) == 2 + len(evaluated["per_light"])
    assert worst[1]["worst_approach"] in table[2]


def test_per_light_is_only_computed_when_asked() -> None:
    result = evaluate("fixed", "tiny", seed=0)
    assert "per_light" not in result and not math.isnan(result["co2_g_per_veh"])
    assert np.isfinite([result["fuel_ml_per_veh"], result["nox_mg_per_veh"]]).all()


def test_cli_per_light_prints_the_worst_light_first_and_writes_it_to_the_json(tmp_path: Path, capsys) -> None:
    out = tmp_path / "result.json"
    args = ["evaluate", "--scenario", "tiny", "--controller", "max-pressure", "--per-light", "--json", str(out)]
    assert main(args) == 0
    result = json.loads(out.read_text())
    worst = max(result["per_light"], key=lambda tls: result["per_light"][tls]["delay_mean"])
    printed = capsys.readouterr().out.splitlines()
    header = next(i for i, line in enumerate(printed) if line.startswith("light "))
    assert printed[header + 2].startswith(worst) and "CO2" in "\n".join(printed)


def test_a_subset_of_the_lights_reports_what_the_whole_network_does_at_them() -> None:
    # Fixed-time runs every light's program: the traffic is the same with all lights as agents or one.
    whole = evaluate("fixed", "tiny", seed=0, per_light=True)["per_light"]
    subset = evaluate("fixed", "tiny", seed=0, per_light=True, env_kwargs={"tls_ids": ["A0"]})["per_light"]
    assert list(subset) == ["A0"]
    assert subset["A0"] == whole["A0"]  # waits that queue at other lights are not charged to A0
