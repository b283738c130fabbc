"""Any network end to end: your files, a catalogue scenario with other demand, a subset of the lights,
an OpenStreetMap extract; runs that remember their network; and the bad input around them (real SUMO)."""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import TINY_CFG, TINY_NET, TINY_ROUTES, cli_error, run_episode, tiny_files

from sb3_maddpg.cli import main
from sb3_maddpg.compare import compare
from sb3_maddpg.envs import ScenarioError, get_scenario, make_env
from sb3_maddpg.envs.network import Network, sha256
from sb3_maddpg.evaluation import evaluate

pytestmark = pytest.mark.usefixtures("no_sumo_left")

# Own files get the config's `default` entry: a small one, at 10 s decisions (30 per tiny episode),
# validated once at the end of the first episode (on held-out seed 1000).
FAST = {
    "default": {
        "learning_starts": 16,
        "batch_size": 16,
        "buffer_size": 1000,
        "env_kwargs": {"preset": "resco"},
        "validation": {"seeds": [1000], "start": 30, "every": 1000},
    }
}
SCALARS = ("trips_completed", "delay_mean", "waiting_mean", "queue_mean")


def _config(tmp_path: Path) -> Path:
    path = tmp_path / "fast.yml"
    path.write_text(yaml.safe_dump(FAST))
    return path


def _half_demand(tmp_path: Path) -> Path:
    """The tiny scenario's demand without every second vehicle: other traffic on the same network."""
    text = TINY_ROUTES.read_text()
    odd = lambda line: int(re.search(r'id="v(\d+)"', line)[1]) % 2  # noqa: E731
    kept = [line for line in text.splitlines() if "<vehicle " not in line or odd(line)]
    path = tmp_path / "half.rou.xml"
    path.write_text("\n".join(kept) + "\n")
    return path


def _train_own(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> tuple[Path, Path, Path]:
    """Train 30 decisions on copies of the tiny files through the CLI; (run folder, net, routes)."""
    net, routes = tiny_files(tmp_path, name="mine")
    out = tmp_path / "run"
    argv = ["train", "--net-file", str(net), "--route-file", str(routes), "--end", "300", "-c", str(_config(tmp_path))]
    assert main([*argv, "--timesteps", "30", "--out", str(out), "--no-progress"]) == 0, capsys.readouterr().err
    capsys.readouterr()
    return out, net, routes


def test_train_on_own_files_then_evaluate_and_resume_without_file_arguments(tmp_path: Path, capsys) -> None:
    out, net, routes = _train_own(tmp_path, capsys)
    run = yaml.safe_load((out / "config.yml").read_text())
    assert run["scenario"] is None and run["network"]["name"] == "mine"
    files = {(f["role"], f["path"]): f["sha256"] for f in run["network"]["files"]}
    assert files == {("net", str(net)): sha256(net), ("route", str(routes)): sha256(routes)}

    result_file = tmp_path / "eval.json"
    assert main(["evaluate", "--controller", str(out / "model.zip"), "--json", str(result_file)]) == 0
    result = json.loads(result_file.read_text())
    assert result["scenario"] == "mine"  # named by its file, not None
    assert len(result["series"]) == 5  # the run's --end 300, recorded with its env settings
    # The run's own network under its own settings (resco preset, end 300): the same as naming it again.
    named = evaluate(str(out / "model.zip"), Network(net_file=net, route_files=[routes]))
    assert {k: result[k] for k in SCALARS} == {k: named[k] for k in SCALARS}
    # The validation played the same network on its held-out seed, and scored the best model so.
    (row,) = list(csv.DictReader((out / "validation.csv").open()))
    best = evaluate(str(out / "best_model.zip"), seed=1000)
    assert float(row["delay_mean"]) == pytest.approx(best["delay_mean"])


def test_a_changed_file_of_a_run_is_a_one_line_error_unless_other_demand_is_asked_for(tmp_path: Path, capsys) -> None:
    out, net, routes = _train_own(tmp_path, capsys)
    routes.write_text(_half_demand(tmp_path).read_text())
    assert main(["evaluate", "--controller", str(out / "model.zip")]) == 2
    line = cli_error(capsys)
    assert f"the route file {routes} changed" in line and "--route-file" in line
    # Other demand on purpose: the network is still checked, the demand is the one given.
    assert main(["evaluate", "--controller", str(out / "model.zip"), "--route-file", str(routes)]) == 0
    capsys.readouterr()
    net.write_text(net.read_text().replace("<net ", "<net  ", 1))
    assert main(["evaluate", "--controller", str(out / "model.zip"), "--route-file", str(routes)]) == 2
    assert f"the net file {net} changed" in cli_error(capsys)
    net.unlink()
    assert main(["train", "--resume", str(out), "--no-progress"]) == 2
    assert str(net) in cli_error(capsys)


def test_demand_swap_keeps_the_scenario_settings_and_changes_the_traffic(tmp_path: Path, open_env) -> None:
    half = _half_demand(tmp_path)
    env = open_env("tiny", route_file=half).parallel_env
    own = open_env("tiny").parallel_env
    settings = ("begin", "end", "delta_time", "yellow_time", "min_green", "detection_range")
    assert {k: getattr(env, k) for k in settings} == {k: getattr(own, k) for k in settings}
    assert env.route_files == (half.resolve(),) and env.possible_agents == own.possible_agents
    swapped = evaluate("max-pressure", "tiny", env_kwargs={"route_file": str(half)})
    catalogue = evaluate("max-pressure", "tiny")
    assert swapped["scenario"] == f"tiny (demand {tmp_path.name}/half.rou.xml)"
    assert swapped["trips_completed"] < catalogue["trips_completed"]
    assert swapped["delay_mean"] != catalogue["delay_mean"]
    assert evaluate("max-pressure", Network("tiny", route_files=[half]))["delay_mean"] == swapped["delay_mean"]


def test_a_sumocfg_with_other_demand_plays_that_demand(tmp_path: Path) -> None:
    half = _half_demand(tmp_path)
    via_cfg = evaluate("fixed", Network(sumocfg=TINY_CFG, route_files=[half]))
    via_files = evaluate("fixed", Network(net_file=TINY_NET, route_files=[half]), env_kwargs={"begin": 0, "end": 300})
    assert {k: via_cfg[k] for k in SCALARS} == {k: via_files[k] for k in SCALARS}


def test_a_subset_of_the_lights_are_agents_and_the_others_run_their_programs(open_env) -> None:
    env = open_env("tiny", tls_ids=["B1", "A0"], preset="resco")
    assert env.parallel_env.possible_agents == ["A0", "B1"]
    assert env.action_space.nvec.tolist() == [2, 2]
    free = open_env("tiny", signal_control="program", preset="resco", backend="traci")
    states, programs = [], []
    env.reset(seed=0)
    free.reset(seed=0)
    for t in range(29):
        env.step(np.array([t % 2, 1]))
        free.step(free.action_space.sample())
        api, free_api = env.parallel_env._api, free.parallel_env._api
        programs.append({tls: api.trafficlight.getProgram(tls) for tls in ("A0", "A1", "B0", "B1")})
        state, free_state = api.trafficlight.getRedYellowGreenState, free_api.trafficlight.getRedYellowGreenState
        states.append([state(tls) == free_state(tls) for tls in ("A1", "B0")])
    # The agents' lights are set by the env (SUMO's "online" program), the others run program "0" unchanged.
    assert all(p["A0"] == p["B1"] == "online" and p["A1"] == p["B0"] == "0" for p in programs)
    assert all(all(same) for same in states)


def test_metrics_of_a_subset_stay_network_wide() -> None:
    everyone = evaluate("fixed", "tiny")
    subset = evaluate("fixed", "tiny", env_kwargs={"tls_ids": ["A0"]})
    assert subset["scenario"] == "tiny (lights A0)"
    # Fixed time runs every light's program: the same traffic, counted over the whole network.
    assert subset["trips_completed"] == everyone["trips_completed"]
    assert subset["delay_mean"] == everyone["delay_mean"]


def test_train_a_subset_records_it_and_evaluates_it_again(tmp_path: Path, capsys) -> None:
    out = tmp_path / "run"
    argv = ["train", "--scenario", "tiny", "--tls", "A0,B1", "--preset", "resco", "-c", str(_config(tmp_path))]
    assert main([*argv, "--config-key", "default", "--timesteps", "30", "--out", str(out), "--no-progress"]) == 0
    run = yaml.safe_load((out / "config.yml").read_text())
    assert run["network"]["tls_ids"] == ["A0", "B1"] and run["hyperparams"]["env_kwargs"]["preset"] == "resco"
    result = evaluate(str(out / "model.zip"))
    assert result["scenario"] == "tiny (lights A0, B1)"


# -- OpenStreetMap -----------------------------------------------------------------------------------


def write_osm(path: Path, signals: bool = True) -> Path:
    """A 4 x 4 grid of two-way streets 250 m apart; the four inner junctions are tagged traffic_signals."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6" generator="sb3-maddpg tests">']
    for i in range(4):
        for j in range(4):
            tag = '<tag k="highway" v="traffic_signals"/>' if signals and 1 <= i <= 2 and 1 <= j <= 2 else ""
            lat, lon = 50.94 + i * 0.0016, 6.95 + j * 0.0025
            lines.append(f'  <node id="{1 + 4 * i + j}" version="1" lat="{lat:.6f}" lon="{lon:.6f}">{tag}</node>')
    rows = [[1 + 4 * i + j for j in range(4)] for i in range(4)]
    for k, nodes in enumerate(rows + [list(column) for column in zip(*rows)]):
        refs = "".join(f'<nd ref="{n}"/>' for n in nodes)
        lines.append(f'  <way id="{100 + k}" version="1">{refs}<tag k="highway" v="secondary"/></way>')
    path.write_text("\n".join([*lines, "</osm>", ""]))
    return path


def test_import_osm_builds_a_scenario_that_trains_and_evaluates(tmp_path: Path, capsys) -> None:
    osm, out = write_osm(tmp_path / "map.osm"), tmp_path / "city"
    assert main(["import-osm", str(osm), "--out", str(out), "--seed", "3", "--period", "3", "--end", "600"]) == 0
    printed = capsys.readouterr().out
    assert "4 traffic lights" in printed and "scenario.sumocfg" in printed
    cfg = out / "scenario.sumocfg"
    assert sorted(p.name for p in out.iterdir()) == ["demand.rou.xml", "network.net.xml", "scenario.sumocfg"]
    demand_args = ["--seed", "3", "--period", "3", "--end", "600"]
    assert main(["import-osm", str(osm), "--out", str(tmp_path / "again"), *demand_args]) == 0
    for name in ("network.net.xml", "demand.rou.xml"):  # byte-identical: a run's record of them still holds
        assert (tmp_path / "again" / name).read_bytes() == (out / name).read_bytes()

    env = make_env(sumocfg=cfg, preset="resco")
    try:
        assert len(env.parallel_env.possible_agents) == 4 and (env.parallel_env.begin, env.parallel_env.end) == (0, 600)
        history = run_episode(env, lambda obs: env.action_space.sample())
    finally:
        env.close()
    assert len(history) == 60
    run = tmp_path / "run"
    argv = ["train", "--sumocfg", str(cfg), "-c", str(_config(tmp_path)), "--timesteps", "60", "--out", str(run)]
    assert main([*argv, "--no-progress"]) == 0
    capsys.readouterr()
    assert main(["evaluate", "--controller", str(run / "model.zip"), "--json", str(tmp_path / "r.json")]) == 0
    result = json.loads((tmp_path / "r.json").read_text())
    assert result["scenario"] == "city/scenario" and result["trips_completed"] > 50


@pytest.mark.parametrize(
    ("case", "match"),
    [
        ("no signals", "has no signalized junction"),
        ("not xml", "is not valid XML"),
        ("not osm", "not <osm>"),
        ("rejected", "netconvert rejected"),
        ("missing", "does not exist"),
        ("taken", "already holds network.net.xml"),
    ],
)
def test_import_osm_bad_input_is_a_one_line_error(tmp_path: Path, capsys, case: str, match: str) -> None:
    osm = write_osm(tmp_path / "map.osm", signals=case != "no signals")
    if case == "not xml":
        osm.write_text(osm.read_text()[:200])
    elif case == "not osm":
        osm.write_text("<routes/>")
    elif case == "rejected":  # streets without their nodes
        osm.write_text('<osm version="0.6"><way id="1"><nd ref="8"/><nd ref="9"/><tag k="highway" v="primary"/></way></osm>')
    elif case == "missing":
        osm = tmp_path / "none.osm"
    out = tmp_path / "city"
    if case == "taken":
        out.mkdir()
        (out / "network.net.xml").write_text("mine")
    assert main(["import-osm", str(osm), "--out", str(out)]) == 2
    assert match in cli_error(capsys)
    assert (not out.exists()) if case != "taken" else [p.name for p in out.iterdir()] == ["network.net.xml"]


# -- bad input ---------------------------------------------------------------------------------------


def _bad_network(tmp_path: Path, case: str) -> list[str]:
    net, routes = tiny_files(tmp_path)
    other = get_scenario("paper-standin").route_files[0]
    cases = {
        "missing net": ["--net-file", str(tmp_path / "none.net.xml"), "--route-file", str(routes)],
        "empty net": ["--net-file", str(tmp_path / "empty.net.xml"), "--route-file", str(routes)],
        "malformed route": ["--net-file", str(net), "--route-file", str(tmp_path / "bad.rou.xml")],
        "missing route": ["--net-file", str(net), "--route-file", str(tmp_path / "none.rou.xml")],
        "empty sumocfg": ["--sumocfg", str(tmp_path / "empty.sumocfg")],
        "another network's demand": ["--net-file", str(net), "--route-file", str(other)],
        "demand swap of another network": ["--scenario", "tiny", "--route-file", str(other)],
        "unknown light": ["--scenario", "tiny", "--tls", "A0,Z9"],
        "junction without a light": ["--net-file", str(tmp_path / "part.net.xml"), "--route-file", str(routes), "--tls", "B1"],
        "net without its demand": ["--net-file", str(net)],
        "two networks": ["--scenario", "tiny", "--net-file", str(net), "--route-file", str(routes)],
    }
    (tmp_path / "empty.net.xml").write_text("")
    (tmp_path / "bad.rou.xml").write_text("<routes><vehicle id='v'")
    (tmp_path / "empty.sumocfg").write_text("")
    # B1 without its light: a priority junction, still in the network.
    part = net.read_text()
    part = re.sub(r'<tlLogic id="B1".*?</tlLogic>', "", part, flags=re.S).replace('tl="B1" ', "")
    (tmp_path / "part.net.xml").write_text(re.sub(r'(<junction id="B1" type=)"traffic_light"', r'\1"priority"', part))
    return cases[case]


BAD_NETWORKS = {
    "missing net": "none.net.xml does not exist",
    "empty net": "empty.net.xml is not valid XML",
    "malformed route": "bad.rou.xml is not valid XML",
    "missing route": "none.rou.xml does not exist",
    "empty sumocfg": "empty.sumocfg is not valid XML",
    "another network's demand": "is it the demand of another network?",
    "demand swap of another network": "is it the demand of another network?",
    "unknown light": "'Z9' is not a traffic light of the network; its lights: A0, A1, B0, B1",
    "junction without a light": "junction 'B1' has no traffic light",
    "net without its demand": "needs its demand",
    "two networks": "give one network",
}


@pytest.mark.parametrize("command", ["train", "evaluate", "compare"])
@pytest.mark.parametrize("case", list(BAD_NETWORKS))
def test_bad_network_input_is_a_one_line_error_and_writes_nothing(tmp_path: Path, capsys, command: str, case: str) -> None:
    argv = [command, *_bad_network(tmp_path, case)]
    out = tmp_path / "out"
    if command == "evaluate":
        argv += ["--controller", "fixed", "--json", str(out / "r.json")]
    else:
        argv += ["--out", str(out), "--no-progress", "-c" if command == "train" else "--algos", "x"]
        argv[-1] = str(_config(tmp_path)) if command == "train" else "fixed"
    assert main(argv) == 2
    assert BAD_NETWORKS[case] in cli_error(capsys)
    assert not out.exists()


def test_a_damaged_network_record_of_a_run_is_a_one_line_error(tmp_path: Path, capsys) -> None:
    out, _, _ = _train_own(tmp_path, capsys)
    run = yaml.safe_load((out / "config.yml").read_text())
    run["network"] = ["not", "a", "record"]
    (out / "config.yml").write_text(yaml.safe_dump(run))
    assert main(["evaluate", "--controller", str(out / "model.zip")]) == 2
    assert "network record is damaged" in cli_error(capsys)


def test_compare_on_own_files_resumes_without_file_arguments(tmp_path: Path, capsys) -> None:
    net, routes = tiny_files(tmp_path, name="mine")
    out = tmp_path / "cmp"
    network = Network(net_file=net, route_files=[routes])
    first = compare(network, "fixed,max-pressure", out, seeds=[0], env_kwargs={"preset": "resco"}, progress=False)
    assert first["settings"]["scenario"] == "mine" and "mine" in (out / "results.md").read_text()
    capsys.readouterr()
    assert main(["compare", "--out", str(out), "--no-progress"]) == 0  # network, preset, controllers, seeds recorded
    assert compare(None, None, out, progress=False)["rows"] == first["rows"]
    routes.write_text(_half_demand(tmp_path).read_text())
    assert main(["compare", "--out", str(out), "--no-progress"]) == 2
    line = cli_error(capsys)
    assert f"the route file {routes} changed since {out / 'compare.json'} recorded it" in line
    assert "--route-file" not in line  # compare cannot play other demand in the same folder


def test_network_settings_are_no_env_settings(tmp_path: Path, capsys) -> None:
    conf = tmp_path / "net.yml"
    conf.write_text(yaml.safe_dump({"tiny": {"env_kwargs": {"route_file": str(TINY_ROUTES)}}}))
    assert main(["train", "--scenario", "tiny", "-c", str(conf), "--out", str(tmp_path / "out"), "--no-progress"]) == 2
    assert "env_kwargs 'route_file' names the network" in cli_error(capsys)
    with pytest.raises(ValueError, match="env_kwargs 'tls_ids' names the network"):
        compare("tiny", "fixed", tmp_path / "cmp", env_kwargs={"tls_ids": ["A0"]}, progress=False)
    assert not (tmp_path / "out").exists() and not (tmp_path / "cmp").exists()


def test_a_window_given_for_the_run_network_stays_with_it(tmp_path: Path, capsys) -> None:
    out, _, _ = _train_own(tmp_path, capsys)  # --end 300 on a copy of tiny's files
    assert len(evaluate(str(out / "model.zip"))["series"]) == 5
    # On another network file the run's window does not apply (its time base may differ): tiny's 0-300 s.
    other = tmp_path / "other"
    other.mkdir()
    net, routes = tiny_files(other, net_edit=lambda t: t.replace("<net ", "<net  ", 1))
    assert len(evaluate(str(out / "model.zip"), Network(net_file=net, route_files=[routes]))["series"]) == 60


def test_a_sumocfg_records_its_additional_files(tmp_path: Path, capsys) -> None:
    net, routes = tiny_files(tmp_path)
    extra = tmp_path / "extra.add.xml"
    extra.write_text('<additional><vType id="slow" maxSpeed="5"/></additional>')
    cfg = tmp_path / "mine.sumocfg"
    cfg.write_text(
        TINY_CFG.read_text()
        .replace("net.net.xml", net.name)
        .replace("routes.rou.xml", routes.name)
        .replace("    </input>", '        <additional-files value="extra.add.xml"/>\n    </input>')
    )
    record = Network(sumocfg=cfg).record()
    assert [f["role"] for f in record["files"]] == ["sumocfg", "net", "additional", "route"]
    extra.write_text('<additional><vType id="slow" maxSpeed="6"/></additional>')
    with pytest.raises(ScenarioError, match=f"the additional file {extra} changed"):
        Network.from_record(record, "run/config.yml")


def test_damaged_network_records_are_one_line_errors() -> None:
    for record in (["not", "a", "record"], {"files": ["x"]}, {"files": "x"}):
        with pytest.raises(ScenarioError, match="network record is damaged"):
            Network.from_record(record, "run/config.yml")
    assert Network.digests({"files": ["x"]}) == [("tls_ids", ())]


def test_network_names_and_records() -> None:
    assert Network("tiny", tls_ids="B1,A0").label == "tiny (lights A0, B1)"  # sorted, as the agents are
    with pytest.raises(ScenarioError, match="names no traffic light"):
        Network("tiny", tls_ids=",")
    with pytest.raises(ScenarioError, match="must be traffic light ids"):
        Network("tiny", tls_ids=5)
    with pytest.raises(ScenarioError, match="route files must be paths"):
        Network("tiny", route_files=5)
    assert Network("tiny").label == "tiny"
    assert Network(net_file=TINY_NET, route_files=str(TINY_ROUTES)).label == "net"
    assert Network(sumocfg=TINY_CFG).label == "tiny/scenario"
    with pytest.raises(ScenarioError, match="did you mean 'tiny'"):
        Network("tinyy")
    with pytest.raises(ScenarioError, match="route_file alone replaces the demand"):
        Network(route_files=[TINY_ROUTES])
    record = Network(sumocfg=TINY_CFG).record()
    assert [f["role"] for f in record["files"]] == ["sumocfg", "net", "route"]
    assert Network.from_record(record, "here") == Network(sumocfg=TINY_CFG)
