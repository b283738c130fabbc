"""`sb3-maddpg compare` on the real SUMO with real training: the table, Fig. 6, resuming, divergence."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import pytest
import yaml

from sb3_maddpg import compare as cmp
from sb3_maddpg import training
from sb3_maddpg.cli import main
from sb3_maddpg.config import ConfigError
from sb3_maddpg.plotting import FIGURES, controller_colors

pytestmark = pytest.mark.usefixtures("no_sumo_left")

CONTROLLERS = ["fixed", "max-pressure", "random", "maddpg"]
ARGS = ["--scenario", "tiny", "--algos", ",".join(CONTROLLERS), "--timesteps", "60", "--seeds", "0,1", "--no-progress"]
MD_COLUMNS = ("average queue (veh/lane)", "average delay (s/veh)", "trips completed", "trip time (s)", "waiting time (s)")


def read_rows(out: Path) -> list[dict[str, str]]:
    with (out / "results.csv").open(newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def compared(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished comparison on tiny through the CLI, with random's seed-1 evaluation made NaN beforehand."""
    out = tmp_path_factory.mktemp("compare")
    nan_eval = {"controller": "random", "seed": 1, "queue_mean": 0.5, "delay_mean": None, "trips_completed": 80}
    nan_eval.update(duration_mean=70.0, waiting_mean=20.0, series=[])
    (out / "evals" / "random").mkdir(parents=True)
    (out / "evals" / "random" / "seed1.json").write_text(json.dumps(nan_eval))
    assert main(["compare", *ARGS, "--out", str(out)]) == 0
    return out


def test_compare_writes_the_table_figures_and_settings(compared: Path) -> None:
    rows = read_rows(compared)
    assert tuple(rows[0]) == cmp.CSV_FIELDS
    assert [r["controller"] for r in rows] == CONTROLLERS
    ok = [r for r in rows if r["controller"] != "random"]
    assert all(r["status"] == "ok" and r["n_seeds"] == "2" for r in ok)
    assert all(float(r["trips_completed_mean"]) > 0 and float(r["delay_std"]) >= 0 for r in ok)
    md = (compared / "results.md").read_text()
    header = next(line for line in md.splitlines() if line.startswith("| controller"))
    assert all(col in header for col in MD_COLUMNS)
    assert "evaluated with seed S" in md and "60 timesteps" in md
    assert all(" ± " in line for line in md.splitlines() if line.startswith("| fixed"))
    for name in FIGURES:
        assert (compared / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
    settings = json.loads((compared / "compare.json").read_text())
    assert settings["timesteps"] == 60 and settings["seeds"] == [0, 1] and settings["env_kwargs"] == {"preset": "resco"}
    assert "libsumo" in settings["versions"]
    for seed in (0, 1):
        run = compared / "models" / "maddpg" / f"seed{seed}"
        assert (run / "model.zip").is_file() and (run / "learning_curve.csv").is_file()
        assert yaml.safe_load((run / "config.yml").read_text())["n_timesteps"] == 60
        for name in CONTROLLERS:
            result = json.loads((compared / "evals" / name / f"seed{seed}.json").read_text())
            assert result["seed"] == seed and result["controller"] == name


def test_nan_evaluation_keeps_its_row_as_diverged(compared: Path) -> None:
    random = next(r for r in read_rows(compared) if r["controller"] == "random")
    assert random["status"] == "diverged on seed 1" and random["n_seeds"] == "1"
    assert random["delay_std"] == "0"  # one seed left
    line = next(line for line in (compared / "results.md").read_text().splitlines() if line.startswith("| random"))
    assert "diverged on seed 1" in line


def test_second_compare_reuses_what_exists(compared: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Only the evaluation removed (as if interrupted before it) is redone; no training is."""
    models = sorted((compared / "models").rglob("model.zip"))
    mtimes = {p: p.stat().st_mtime_ns for p in [*models, *(compared / "evals").rglob("*.json")]}
    (compared / "evals" / "fixed" / "seed0.json").unlink()
    before = read_rows(compared)

    def no_training(*args, **kwargs):
        raise AssertionError("a finished training was redone")

    calls = []
    real_evaluate = cmp.evaluate
    monkeypatch.setattr(training, "train", no_training)
    monkeypatch.setattr(cmp, "evaluate", lambda c, *a, **kw: calls.append((c, kw["seed"])) or real_evaluate(c, *a, **kw))
    result = cmp.compare("tiny", CONTROLLERS, compared, seeds=[0, 1], timesteps=60, progress=False)
    assert calls == [("fixed", 0)]
    assert all(p.stat().st_mtime_ns == t for p, t in mtimes.items() if p.name != "seed0.json" or "fixed" not in str(p))
    assert read_rows(compared) == before
    assert [r["controller"] for r in result["rows"]] == CONTROLLERS


def test_a_folder_of_other_settings_is_refused(compared: Path) -> None:
    with pytest.raises(ConfigError, match=r"other settings \(timesteps: 60 there, 61 now\)"):
        cmp.compare("tiny", CONTROLLERS, compared, seeds=[0, 1], timesteps=61, progress=False)


def test_models_trained_under_other_scenario_defaults_are_refused(compared: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A package update that changes the catalogue's settings must not have the rule-based controllers play another problem."""
    real = cmp.catalogue_settings
    monkeypatch.setattr(cmp, "catalogue_settings", lambda name, preset=None: {**real(name, preset), "min_green": 7})
    before = (compared / "compare.json").read_bytes()
    match = r"models/maddpg/seed0 was trained under other env settings \(min_green=\d+ there, 7 now\): move that run away"
    with pytest.raises(ConfigError, match=match):
        cmp.compare("tiny", CONTROLLERS, compared, seeds=[0, 1], timesteps=60, progress=False)
    assert (compared / "compare.json").read_bytes() == before


@pytest.mark.parametrize(
    ("option", "value", "match"),
    [
        ("--algos", "fixed,dqnn", "unknown controller(s) 'dqnn'; use a comma-separated list of fixed, max-pressure, random"),
        ("--seeds", "0,one", "--seeds must be comma-separated integers"),
    ],
    ids=["unknown-algo", "bad-seeds"],
)
def test_bad_options_are_one_line_errors(tmp_path: Path, capsys, option: str, value: str, match: str) -> None:
    args = {"--scenario": "tiny", "--algos": "fixed", "--seeds": "0", "--out": str(tmp_path / "out"), option: value}
    assert main(["compare", *(x for kv in args.items() for x in kv), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("sb3-maddpg: error: ") and match in err, err
    assert "maddpg" in err or option == "--seeds"
    assert not (tmp_path / "out").exists()


def test_diverged_training_keeps_its_row_and_is_not_redone(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    calls = []

    def diverging_train(algo, scenario, out_dir, **kwargs):
        calls.append(algo)
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        (Path(out_dir) / "learning_curve.csv").write_text("episode,timesteps,reward,length,time_s\n1,30,-200,30,0.1\n")
        raise FloatingPointError("NaN in the critic loss")

    monkeypatch.setattr(training, "train", diverging_train)
    for _ in range(2):
        result = cmp.compare("tiny", "fixed,maddpg", tmp_path, seeds=[0], timesteps=60, progress=False)
    assert calls == ["maddpg"]
    marker = json.loads((tmp_path / "models" / "maddpg" / "seed0" / "diverged.json").read_text())
    assert "NaN in the critic loss" in marker["error"]
    maddpg = next(r for r in result["rows"] if r["controller"] == "maddpg")
    assert maddpg["status"] == "diverged" and maddpg["n_seeds"] == 0
    md = (tmp_path / "results.md").read_text()
    assert "| maddpg | diverged | diverged | diverged | diverged | diverged | 0 | diverged |" in md
    assert all((tmp_path / name).is_file() for name in FIGURES)


def test_model_with_nan_weights_counts_as_diverged(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A training that ends without an error but with NaN weights is not evaluated."""
    real_train = training.train

    def nan_train(*args, **kwargs):
        path = real_train(*args, **kwargs)
        model = training.algo_spec("maddpg").load_class().load(path, device="cpu")
        for param in model.policy.parameters():
            param.data.fill_(math.nan)
        model.save(path)
        return path

    monkeypatch.setattr(training, "train", nan_train)
    result = cmp.compare("tiny", ["maddpg"], tmp_path, seeds=[0], timesteps=30, progress=False)
    assert result["rows"][0]["status"] == "diverged"
    assert "non-finite" in json.loads((tmp_path / "models" / "maddpg" / "seed0" / "diverged.json").read_text())["error"]
    assert not (tmp_path / "models" / "maddpg" / "seed0" / "model.zip").exists()
    assert not (tmp_path / "evals" / "maddpg").exists()


def test_learner_with_other_env_settings_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    other = tmp_path / "other.yml"
    other.write_text(yaml.safe_dump({"sb3_maddpg/tiny-v0": {"env_kwargs": {"preset": "paper"}}}))
    real = training.default_config_file
    monkeypatch.setitem(training.ALGOS, "other", training.ALGOS["maddpg"])
    monkeypatch.setattr(training, "default_config_file", lambda algo: other if algo == "other" else real(algo))
    with pytest.raises(ConfigError, match=r"configs/other.yml asks for env settings \{'preset': 'paper'\}"):
        cmp.resolve_settings("tiny", ["fixed", "other"], [0], 60)


def test_summary_statistics_and_cells() -> None:
    good = {k: 1.0 for k, *_ in cmp.METRICS}
    rows = cmp.summarize(
        {
            "a": {0: good, 1: {**good, "delay_mean": 3.0}},
            "b": {0: {**good, "queue_mean": math.nan}},
            "c": {0: good, 1: None},
        }
    )
    a, b, c = rows
    assert a["delay_mean"] == 2.0 and a["delay_std"] == pytest.approx(math.sqrt(2)) and a["status"] == "ok"
    assert b["status"] == "diverged" and cmp.format_cell(b, "delay", ".2f") == "diverged"
    assert c["status"] == "diverged on seed 1" and cmp.format_cell(c, "delay", ".2f") == "1.00 ± 0.00"


def test_each_controller_keeps_its_colour() -> None:
    one, two = controller_colors(["fixed", "maddpg", "a", "b"]), controller_colors(["maddpg", "dqn", "a"])
    assert one["maddpg"] == two["maddpg"] and one["a"] == two["a"]
    assert len(set(one.values())) == 4 and len(set(controller_colors([*CONTROLLERS, "dqn", "idqn", "ddpg"]).values())) == 7
