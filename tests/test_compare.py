"""`sb3-maddpg compare` on the real SUMO with real training: the table, Fig. 6, resuming, divergence."""

from __future__ import annotations

import csv
import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from sb3_maddpg import algos, training
from sb3_maddpg import compare as cmp
from sb3_maddpg.cli import main
from sb3_maddpg.compare import settings as compare_settings
from sb3_maddpg.compare import tasks
from sb3_maddpg.config import ConfigError
from sb3_maddpg.maddpg.settings import FLAT_SETTINGS
from sb3_maddpg.plotting import FIGURES, PER_LIGHT_FIGURE, controller_colors

pytestmark = pytest.mark.usefixtures("no_sumo_left")

CONTROLLERS = ["fixed", "max-pressure", "random", "maddpg"]
ARGS = ["--scenario", "tiny", "--algos", ",".join(CONTROLLERS), "--timesteps", "60", "--seeds", "0,1", "--no-progress"]
MD_COLUMNS = ("average queue (veh/lane)", "average delay (s/veh)", "trips completed", "trip time (s)", "waiting time (s)")
EMISSIONS = [f"{p}_{s}" for _, p, _, _ in cmp.EMISSION_METRICS for s in ("mean", "std")]
RULE_BASED = ["fixed", "max-pressure"]
TINY_LIGHTS = "A0, A1, B0, B1"


def read_rows(out: Path, name: str = "results.csv") -> list[dict[str, str]]:
    with (out / name).open(newline="") as f:
        return list(csv.DictReader(f))


def by_hand_interval(values: list[float]) -> tuple[float, float]:
    """The 95% percentile bootstrap of the mean as results.md states it: 10,000 resamples, numpy seed 0."""
    x = np.asarray(values, dtype=float)
    picks = np.random.default_rng(0).integers(0, len(x), size=(10_000, len(x)))
    low, high = np.percentile(x[picks].mean(axis=1), [2.5, 97.5])
    return float(low), float(high)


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
    caption = "Mean over seeds [95% confidence interval: percentile bootstrap of the mean over seeds, 10,000 resamples"
    assert caption in md and "std" not in header
    delays = [json.loads((compared / "evals" / "fixed" / f"seed{s}.json").read_text())["delay_mean"] for s in (0, 1)]
    low, high = by_hand_interval(delays)
    fixed = next(line for line in md.splitlines() if line.startswith("| fixed"))
    assert f"| {np.mean(delays):.2f} [{low:.2f}, {high:.2f}] |" in fixed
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
    real_evaluate = tasks.evaluate
    monkeypatch.setattr(training, "train", no_training)
    monkeypatch.setattr(tasks, "evaluate", lambda c, *a, **kw: calls.append((c, kw["seed"])) or real_evaluate(c, *a, **kw))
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
    real = compare_settings.catalogue_settings
    monkeypatch.setattr(
        compare_settings, "catalogue_settings", lambda name, preset=None: {**real(name, preset), "min_green": 7}
    )
    before = (compared / "compare.json").read_bytes()
    match = (
        r"models/maddpg/seed0 was trained under other env settings \(min_green=\d+ there, 7 now\): move that run away .*"
        r"--retrain-mismatched, or use another --out \(1 other run does not match either\)$"
    )
    with pytest.raises(ConfigError, match=match):
        cmp.compare("tiny", CONTROLLERS, compared, seeds=[0, 1], timesteps=60, progress=False)
    assert (compared / "compare.json").read_bytes() == before


def test_the_long_form_holds_every_seed_of_the_evaluations(compared: Path) -> None:
    """results_long.csv: one row per (controller, seed, metric), the evaluation JSON's value; results.csv as before."""
    rows = read_rows(compared, "results_long.csv")
    assert tuple(rows[0]) == cmp.LONG_FIELDS == ("scenario", "controller", "seed", "metric", "value", "status")
    metrics = [k for k, *_ in (*cmp.METRICS, *cmp.EMISSION_METRICS)]
    expected = [(c, str(s), m) for c in CONTROLLERS for s in (0, 1) for m in metrics]
    assert [(r["controller"], r["seed"], r["metric"]) for r in rows] == expected  # each once, in the table's order
    for row in rows:
        result = json.loads((compared / "evals" / row["controller"] / f"seed{row['seed']}.json").read_text())
        value = result.get(row["metric"])
        assert row["scenario"] == "tiny"
        assert row["value"] == "" if value is None else float(row["value"]) == value, row  # every digit
        assert row["status"] == ("diverged" if (row["controller"], row["seed"]) == ("random", "1") else "ok"), row
    assert tuple(read_rows(compared)[0]) == cmp.CSV_FIELDS  # the summary keeps its columns for its readers


def test_the_interval_is_a_seeded_percentile_bootstrap_over_seeds() -> None:
    delays = [18.2, 20.9, 19.4]
    assert cmp.bootstrap_ci(delays) == by_hand_interval(delays)
    assert cmp.bootstrap_ci(delays) == cmp.bootstrap_ci(delays)  # seeded: the same table twice
    good = {k: 1.0 for k, *_ in cmp.METRICS}
    (three, one) = cmp.summarize(
        {"three": {s: {**good, "delay_mean": d} for s, d in enumerate(delays)}, "one": {0: {**good, "delay_mean": 4.2}}}
    )
    low, high = by_hand_interval(delays)
    assert (three["delay_ci_low"], three["delay_ci_high"]) == (low, high) and low < sum(delays) / 3 < high
    assert cmp.format_interval(three, "delay", ".2f") == f"19.50 [{low:.2f}, {high:.2f}]"
    # one seed: the bootstrap gives the value itself, which results.md shows as no interval
    assert cmp.bootstrap_ci([4.2]) == (4.2, 4.2) and (one["delay_ci_low"], one["delay_ci_high"]) == (4.2, 4.2)
    assert cmp.format_interval(one, "delay", ".2f") == "4.20 [n/a]"
    assert cmp.format_interval({**one, "co2_mean": math.nan}, "co2", ".1f") == "\u2013"


@pytest.mark.parametrize(
    ("train_args", "differs"),
    [
        (["--timesteps", "30"], "another budget (n_timesteps: 30 there, 60 now)"),
        (["--timesteps", "60", "-c", "LR_CONFIG"], "other hyperparameters (learning_rate: 0.0005 there, 'lin_1e-3' now)"),
    ],
    ids=["budget", "hyperparameter"],
)
def test_a_found_run_that_does_not_match_is_refused_or_retrained(
    compared: Path, tmp_path: Path, capsys, monkeypatch: pytest.MonkeyPatch, train_args: list[str], differs: str
) -> None:
    """A run dropped into the folder with another budget or learning rate is a one-line error naming it; with
    --retrain-mismatched it alone is trained again (as --overwrite replaces a run) and the results are a fresh
    compare's (the module's, on the same seeds and budget)."""
    lr_config = tmp_path / "lr.yml"
    data = yaml.safe_load(algos.default_config_file("maddpg").read_text())
    data["sb3_maddpg/tiny-v0"]["learning_rate"] = 5e-4
    lr_config.write_text(yaml.safe_dump(data))
    out = tmp_path / "compare"
    run = out / "models" / "maddpg" / "seed0"
    train_args = [str(lr_config) if a == "LR_CONFIG" else a for a in train_args]
    assert main(["train", "--scenario", "tiny", "--seed", "0", *train_args, "--out", str(run), "--no-progress"]) == 0
    (run / "notes.txt").write_text("mine")  # not a run's file: never removed
    shutil.copytree(compared / "models" / "maddpg" / "seed1", out / "models" / "maddpg" / "seed1")  # a matching run
    capsys.readouterr()

    argv = ["compare", "--scenario", "tiny", "--algos", "maddpg", "--timesteps", "60", "--seeds", "0,1", "--out", str(out)]
    assert main([*argv, "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"sb3-maddpg: error: {run} was trained with {differs}"), err
    assert "--retrain-mismatched" in err and ("budget" in differs) == ("budget" in err)
    assert not (out / "compare.json").exists() and not (out / "evals").exists()
    with pytest.raises(ConfigError, match=r"seed0 was trained with"):  # the same through the API
        cmp.compare("tiny", ["maddpg"], out, seeds=[0, 1], timesteps=60, progress=False)

    calls = []
    real_train = training.train
    monkeypatch.setattr(
        training, "train", lambda *a, **kw: calls.append((Path(a[2]), kw["overwrite"])) or real_train(*a, **kw)
    )
    assert main([*argv, "--no-progress", "--retrain-mismatched"]) == 0
    assert calls == [(run, True)]  # the mismatched run alone, through train's overwrite
    assert (run / "notes.txt").read_text() == "mine" and not (run / ".next-run").exists()
    retrained = yaml.safe_load((run / "config.yml").read_text())
    assert retrained["n_timesteps"] == 60 and retrained["hyperparams"]["learning_rate"] == "lin_1e-3"
    fresh = {r["controller"]: r for r in read_rows(compared)}
    assert read_rows(out) == [fresh["maddpg"]]
    fields = [k for k, *_ in (*cmp.METRICS, *cmp.EMISSION_METRICS)]
    for seed in (0, 1):
        ours, theirs = (json.loads((f / "evals" / "maddpg" / f"seed{seed}.json").read_text()) for f in (out, compared))
        assert {k: ours[k] for k in fields} == {k: theirs[k] for k in fields}
    calls.clear()
    assert main([*argv, "--no-progress"]) == 0 and calls == []  # it matches now: reused


def test_every_learners_own_runs_match_when_resumed(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The check reads each record as train writes it (SB3's DDPG adds n_critics to its policy_kwargs, say):
    a comparison's own trainings are reused by the next call, none refused or retrained."""
    learners = list(algos.ALGOS)
    cmp.compare("tiny", learners, tmp_path, seeds=[0], timesteps=30, progress=False)
    monkeypatch.setattr(training, "train", lambda *a, **kw: pytest.fail(f"{a[2]} was trained again"))
    cmp.compare("tiny", learners, tmp_path, seeds=[0], timesteps=30, retrain_mismatched=True, progress=False)
    assert compare_settings.check_trained_runs(cmp.ComparisonFolder(tmp_path), cmp.read_settings(tmp_path)) == []


def test_a_model_without_its_training_record_is_refused(tmp_path: Path) -> None:
    run = tmp_path / "models" / "maddpg" / "seed0"
    run.mkdir(parents=True)
    (run / "model.zip").write_bytes(b"someone's model")
    for retrain in (False, True):  # a retraining would have to delete what no run of train wrote
        with pytest.raises(ConfigError, match=r"seed0 holds a model.zip without the config.yml of its training"):
            cmp.compare("tiny", ["maddpg"], tmp_path, seeds=[0], timesteps=60, retrain_mismatched=retrain, progress=False)
    assert (run / "model.zip").read_bytes() == b"someone's model"


@pytest.mark.parametrize(
    ("option", "value", "match"),
    [
        ("--algos", "fixed,dqnn", "unknown controller(s) 'dqnn'; use a comma-separated list of fixed, max-pressure, random"),
        ("--seeds", "0,one", "--seeds must be comma-separated integers"),
        ("--config-key", "defualt", "maddpg.yml has no entry 'defualt'; did you mean 'default'?"),
    ],
    ids=["unknown-algo", "bad-seeds", "misspelled-entry"],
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
    assert "| maddpg |" + " diverged |" * 8 + " 0 | diverged |" in md  # the five measures and the three emissions
    kept = [r for r in read_rows(tmp_path, "results_long.csv") if r["controller"] == "maddpg"]
    assert len(kept) == 8 and all(r["seed"] == "0" and r["value"] == "" and r["status"] == "diverged" for r in kept)
    assert all((tmp_path / name).is_file() for name in FIGURES)


def test_model_with_nan_weights_counts_as_diverged(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A training that ends without an error but with NaN weights is not evaluated."""
    real_train = training.train

    def nan_train(*args, **kwargs):
        path = real_train(*args, **kwargs)
        model = algos.algo_spec("maddpg").load_class().load(path, device="cpu")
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
    real = algos.default_config_file
    monkeypatch.setitem(algos.ALGOS, "other", algos.ALGOS["maddpg"])
    monkeypatch.setattr(algos, "default_config_file", lambda algo: other if algo == "other" else real(algo))
    with pytest.raises(ConfigError, match=r"configs/other.yml asks for env settings \{'preset': 'paper'\}"):
        cmp.resolve_settings("tiny", ["fixed", "other"], [0], 60)


@pytest.mark.parametrize(
    ("controller", "preset"), [("fixed", None), ("max-pressure", None), ("max-pressure", "paper"), ("max-pressure", "resco")]
)
def test_a_rule_based_controller_scores_as_evaluate_does(
    tmp_path: Path, capsys, monkeypatch: pytest.MonkeyPatch, controller: str, preset: str | None
) -> None:
    """One controller, one number: compare's evaluation of a rule-based controller is `sb3-maddpg evaluate`'s,
    on the same seed and preset; the terminal's table shows the emissions after the other measures."""
    options = ["--scenario", "tiny", *(["--preset", preset] if preset else [])]
    out, alone = tmp_path / "compared", tmp_path / "alone.json"
    monkeypatch.setenv("COLUMNS", "250")  # one line per row
    assert main(["compare", *options, "--algos", controller, "--seeds", "1", "--no-progress", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    header = next(line for line in printed.splitlines() if "controller" in line)
    titles = [title for _, _, title, _ in (*cmp.METRICS, *cmp.EMISSION_METRICS)]
    assert [header.index(t) for t in titles] == sorted(header.index(t) for t in titles), header
    assert main(["evaluate", *options, "--controller", controller, "--seed", "1", "--json", str(alone)]) == 0
    compared = json.loads((out / "evals" / controller / "seed1.json").read_text())
    evaluated = json.loads(alone.read_text())
    assert {k: compared[k] for k, *_ in cmp.METRICS} == {k: evaluated[k] for k, *_ in cmp.METRICS}


def png_description(path: Path) -> str:
    """The ``Description`` text chunk of a PNG that plotting wrote."""
    from PIL import Image

    with Image.open(path) as image:
        assert image.format == "PNG"
        return image.text.get("Description", "")


@pytest.fixture(scope="module")
def rule_based(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished comparison of the rule-based controllers on tiny (no training: cheap)."""
    out = tmp_path_factory.mktemp("rule-based")
    cmp.compare("tiny", RULE_BASED, out, seeds=[0, 1], progress=False)
    return out


def test_the_table_has_the_emissions_and_the_evaluations_their_lights(rule_based: Path) -> None:
    rows = read_rows(rule_based)
    assert tuple(rows[0]) == cmp.CSV_FIELDS and list(rows[0])[-len(EMISSIONS) :] == EMISSIONS  # after the other columns
    for row in rows:
        co2, fuel, nox = (float(row[f"{p}_mean"]) for p in ("co2", "fuel", "nox"))
        assert 50 < co2 < 1000 and 0 < fuel and 0 < nox
    for name in RULE_BASED:
        per_seed = [json.loads((rule_based / "evals" / name / f"seed{s}.json").read_text()) for s in (0, 1)]
        row = next(r for r in rows if r["controller"] == name)
        assert float(row["co2_mean"]) == pytest.approx(sum(r["co2_g_per_veh"] for r in per_seed) / 2, rel=1e-5)
        assert all(sorted(r["per_light"]) == ["A0", "A1", "B0", "B1"] for r in per_seed)
    header = next(line for line in (rule_based / "results.md").read_text().splitlines() if line.startswith("| controller"))
    assert "| waiting time (s) | CO2 (g/veh) | fuel (ml/veh) | NOx (mg/veh) | seeds | status |" in header


def test_the_per_light_heat_map_sets_fixed_time_against_the_best(rule_based: Path) -> None:
    """Without a learner, the best other controller; its worst approach per light gets a column of its own."""
    figure = rule_based / PER_LIGHT_FIGURE
    assert png_description(figure) == f"rows: {TINY_LIGHTS}; columns: fixed, max-pressure, max-pressure worst approach"
    rows = cmp.summarize({"fixed": {0: None}, "maddpg": {0: None}, "max-pressure": {0: {k: 1.0 for k, *_ in cmp.METRICS}}})
    assert cmp.best_controller(rows, ["maddpg"]) == "max-pressure"  # the learner diverged
    good = {k: 1.0 for k, *_ in cmp.METRICS}
    rows = cmp.summarize(
        {"fixed": {0: good}, "dqn": {0: {**good, "delay_mean": 9.0}}, "ddpg": {0: {**good, "delay_mean": 5.0}}}
    )
    assert cmp.best_controller(rows, ["dqn", "ddpg"]) == "ddpg" and cmp.best_controller(rows[:1], []) is None


def test_an_older_folder_without_emissions_or_per_light_figures_resumes(
    rule_based: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Finished evaluations from before emissions and per-light figures are reused as they are: the
    emission cells show a dash (also where only some seeds lack them), the heat-map leaves them out."""
    old = tmp_path / "old"
    shutil.copytree(rule_based, old)
    (old / PER_LIGHT_FIGURE).unlink()
    dropped = ("per_light", *(k for k, *_ in cmp.EMISSION_METRICS))
    for path in [*(old / "evals" / "fixed").glob("*.json"), old / "evals" / "max-pressure" / "seed1.json"]:
        result = json.loads(path.read_text())
        path.write_text(json.dumps({k: v for k, v in result.items() if k not in dropped}))
    calls = []
    monkeypatch.setattr(tasks, "evaluate", lambda *a, **kw: calls.append(a) or pytest.fail("a finished evaluation was redone"))
    assert main(["compare", "--out", str(old), "--no-progress"]) == 0
    assert calls == []
    rows = {r["controller"]: r for r in read_rows(old)}
    assert all(rows[c]["status"] == "ok" and rows[c]["n_seeds"] == "2" for c in RULE_BASED)
    assert all(rows[c][f] == "" for c in RULE_BASED for f in EMISSIONS)  # max-pressure's seed 1 lacks them too
    assert rows["fixed"]["delay_mean"] == read_rows(rule_based)[0]["delay_mean"]
    line = next(line for line in (old / "results.md").read_text().splitlines() if line.startswith("| fixed"))
    assert line.endswith("| \u2013 | \u2013 | \u2013 | 2 | ok |")
    # only max-pressure's seed 0 has per-light figures: max-pressure alone, with its worst approaches
    assert (
        png_description(old / PER_LIGHT_FIGURE) == f"rows: {TINY_LIGHTS}; columns: max-pressure, max-pressure worst approach"
    )
    for path in (old / "evals" / "max-pressure").glob("*.json"):
        result = json.loads(path.read_text())
        path.write_text(json.dumps({k: v for k, v in result.items() if k != "per_light"}))
    cmp.compare(None, None, old, progress=False)
    assert png_description(old / PER_LIGHT_FIGURE) == "rows: none; columns: none"  # a figure that says why it is empty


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


def test_a_run_recorded_with_0_1_0s_flat_maddpg_settings_matches_their_groups() -> None:
    settings = cmp.resolve_settings("tiny", ["maddpg"], [0], 60)
    expected = compare_settings.expected_hyperparams("maddpg", settings)
    flat_name = {(cls.group, field): name for name, (cls, field) in FLAT_SETTINGS.items()}
    grouped = {**expected["hyperparams"], "critic_update": {"loss": "huber"}}  # at least one group to flatten
    flat = {k: v for k, v in grouped.items() if not isinstance(v, dict) or k == "env_kwargs" or k == "validation"}
    for group in ("exploration", "actor_update", "critic_update"):
        flat |= {flat_name[(group, field)]: value for field, value in grouped.get(group, {}).items()}  # as 0.1.0 wrote them
    expected = {**expected, "hyperparams": grouped}
    run = {"algo": "maddpg", "seed": 0, "n_timesteps": 60, "hyperparams": flat, "policy_kwargs": expected["policy_kwargs"]}
    assert compare_settings.run_mismatch(run, "maddpg", 0, settings, expected) is None
    run["hyperparams"] = {**flat, "critic_loss": "mse"}
    assert "critic_update" in compare_settings.run_mismatch(run, "maddpg", 0, settings, expected)


def test_a_run_that_spells_out_a_default_value_matches_one_that_leaves_it_out() -> None:
    settings = cmp.resolve_settings("tiny", ["maddpg"], [0], 60)
    expected = compare_settings.expected_hyperparams("maddpg", settings)
    spelled = {**expected["hyperparams"], "buffer_size": 100_000, "exploration": {"rollout_actions": "sample"}}
    run = {"algo": "maddpg", "seed": 0, "n_timesteps": 60, "hyperparams": spelled, "policy_kwargs": expected["policy_kwargs"]}
    assert compare_settings.run_mismatch(run, "maddpg", 0, settings, expected) is None
    run["hyperparams"] = {**spelled, "exploration": {"rollout_actions": "greedy"}}
    assert "exploration" in compare_settings.run_mismatch(run, "maddpg", 0, settings, expected)


def test_the_default_entry_is_compared_recorded_and_resumed(tmp_path: Path) -> None:
    out = tmp_path / "untuned"
    result = cmp.compare("tiny", "fixed,maddpg", out, seeds="0", timesteps=30, config_key="default", progress=False)
    assert result["settings"]["config_key"] == "default"
    run = yaml.safe_load((out / "models" / "maddpg" / "seed0" / "config.yml").read_text())
    assert run["config_key"] == "default" and run["hyperparams"]["critic_update"] == {"loss": "huber"}  # not tiny's entry
    assert cmp.compare(None, None, out, progress=False)["settings"]["config_key"] == "default"
    with pytest.raises(ConfigError, match=r"config_key: 'default' there, None now"):
        cmp.compare("tiny", "fixed,maddpg", out, seeds="0", timesteps=30, progress=False)
    with pytest.raises(ConfigError, match=r"no entry 'defualt'.*did you mean 'default'"):
        cmp.compare("tiny", "fixed,maddpg", tmp_path / "other", seeds="0", timesteps=30, config_key="defualt", progress=False)
