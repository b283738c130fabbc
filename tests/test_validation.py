"""Model selection on held-out seeds (`validation` key): validation.csv, best_model.zip, resume, compare --load-best."""

from __future__ import annotations

import csv
import functools
import json
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import torch as th
import yaml
from conftest import killed_at_the_second_checkpoint, torch_on_one_thread
from stable_baselines3.common.logger import configure

from sb3_maddpg import checkpoint
from sb3_maddpg import compare as cmp
from sb3_maddpg import config as cfg
from sb3_maddpg.common.processes import LocalPool
from sb3_maddpg.envs import make_env
from sb3_maddpg.envs.errors import SimulationWarning
from sb3_maddpg.envs.network import Network
from sb3_maddpg.evaluation import evaluate
from sb3_maddpg.maddpg import MADDPG
from sb3_maddpg.training import train
from sb3_maddpg.validation import BEST_MODEL, ValidationCallback, standard_error, validation_seconds

pytestmark = pytest.mark.usefixtures("no_sumo_left")

EPISODE = 30  # decisions per tiny episode (resco preset)
FAST = {"learning_starts": 32, "batch_size": 32, "buffer_size": 2000, "env_kwargs": {"preset": "resco"}}
VALIDATION = {"seeds": [100, 101], "start": 2 * EPISODE, "every": EPISODE}
TOTAL = 6 * EPISODE


def config_file(tmp_path: Path, name: str, **entry) -> Path:
    path = tmp_path / f"{name}.yml"
    path.write_text(yaml.safe_dump({"tiny": {**FAST, **entry}}))
    return path


def rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as file:
        return list(csv.DictReader(file))


def without_time(curve: list[dict[str, str]]) -> list[dict[str, str]]:
    return [{k: v for k, v in row.items() if k != "time_s"} for row in curve]


def weights(path: Path) -> dict[str, th.Tensor]:
    return MADDPG.load(path, device="cpu").policy.state_dict()


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """The same MADDPG run on tiny with validation (in the training process) and without."""
    tmp = tmp_path_factory.mktemp("validation")
    with torch_on_one_thread():
        validated = config_file(tmp, "validated", validation=VALIDATION)
        announced: list[str] = []
        kwargs = {"config_file": validated, "timesteps": TOTAL, "seed": 3, "progress_bar": False, "announce": announced.append}
        train("maddpg", "tiny", tmp / "validated", inline_validation=True, **kwargs)
        (tmp / "announced.txt").write_text("\n".join(announced))
        plain = config_file(tmp, "plain")
        train("maddpg", "tiny", tmp / "plain", config_file=plain, timesteps=TOTAL, seed=3, progress_bar=False)
    return tmp / "validated", tmp / "plain"


def test_validation_in_the_background_scores_as_in_the_training_process(tmp_path: Path, runs: tuple[Path, Path]) -> None:
    """Played in a process of its own while the training goes on, every validation scores exactly what the
    in-process one did, keeps the same best_model.zip and changes nothing in the training."""
    validated, _ = runs
    announced: list[str] = []
    conf = config_file(tmp_path, "validated", validation=VALIDATION)
    with torch_on_one_thread():
        train(
            "maddpg",
            "tiny",
            tmp_path / "background",
            config_file=conf,
            timesteps=TOTAL,
            seed=3,
            progress_bar=False,
            announce=announced.append,
        )
    background = tmp_path / "background"

    def scores(run: Path) -> list[dict[str, str]]:
        return [{k: v for k, v in row.items() if k != "seconds"} for row in rows(run / "validation.csv")]

    assert scores(background) == scores(validated) and len(scores(background)) == 5
    assert all(float(row["seconds"]) >= 0 for row in rows(background / "validation.csv"))
    assert without_time(rows(background / "learning_curve.csv")) == without_time(rows(validated / "learning_curve.csv"))
    for name, value in weights(background / "best_model.zip").items():
        assert th.equal(value, weights(validated / "best_model.zip")[name]), name
    assert len([line for line in announced if line.startswith("validation at ")]) == 5
    assert not list(background.glob(".validation-*"))  # every snapshot removed


def test_validation_keeps_the_latest_policy_within_a_standard_error_of_the_lowest_held_out_delay(
    runs: tuple[Path, Path],
) -> None:
    validated, _ = runs
    table = rows(validated / "validation.csv")
    assert [int(r["timesteps"]) for r in table] == list(range(2 * EPISODE, TOTAL + 1, EPISODE))
    delays = [float(r["delay_mean"]) for r in table]
    for r in table:
        assert float(r["delay_mean"]) == pytest.approx((float(r["delay_100"]) + float(r["delay_101"])) / 2, rel=1e-12)
        assert float(r["seconds"]) > 0
    assert validation_seconds(validated) == pytest.approx(sum(float(r["seconds"]) for r in table))
    # A row is flagged best when it beats every earlier one, or lies within one standard error (over its two
    # seeds) of the lowest earlier one; best_model.zip is the last flagged row's policy.
    expected, lowest, error = [], float("inf"), 0.0
    for r, d in zip(table, delays, strict=True):
        expected.append(int(d < lowest or d <= lowest + error))
        if d < lowest:
            lowest, error = d, standard_error([float(r["delay_100"]), float(r["delay_101"])])
    flags = [int(r["best"]) for r in table]
    assert flags == expected
    best = max(i for i, f in enumerate(flags) if f)
    # Played again here (libsumo; the validation ran through traci beside the training's libsumo),
    # best_model.zip scores exactly what its row recorded.
    for seed in (100, 101):
        again = evaluate(str(validated / "best_model.zip"), "tiny", seed=seed)["delay_mean"]
        assert again == float(table[best][f"delay_{seed}"])  # written in full precision
    assert (validated / "model.zip").is_file()


def test_a_later_policy_within_the_tolerance_replaces_the_lowest_and_a_resumed_run_goes_on_from_it(tmp_path: Path) -> None:
    """The one-standard-error rule on given scores (the runs above check it on played ones), and its resume."""
    env = make_env("tiny", preset="resco")
    said: list[str] = []
    settings = cfg.ValidationSettings((100, 101), start=0, every=1, tolerance=1.0)

    def callback() -> ValidationCallback:
        made = ValidationCallback(settings, tmp_path, Network.of("tiny"), {}, announce=said.append)
        model = MADDPG(env, seed=0)
        model.set_logger(configure(None, []))  # as learn() sets one
        made.init_callback(model)
        return made

    def record(made: ValidationCallback, decisions: int, delays: list[float]) -> None:
        snapshot = tmp_path / f"candidate{decisions}"
        snapshot.mkdir()
        (snapshot / "model.zip").write_text(str(decisions))  # which candidate best_model.zip is
        made._record(decisions, snapshot, delays, 0.0)

    try:
        first = callback()
        record(first, 10, [20.0, 22.0])  # mean 21, standard error 1: the lowest
        record(first, 20, [21.5, 22.3])  # 21.9, within 21 + 1: trained longer, kept
        record(first, 30, [22.5, 23.5])  # 23: not
        assert [r["best"] for r in rows(tmp_path / "validation.csv")] == ["1", "1", "0"]
        assert (tmp_path / BEST_MODEL).read_text() == "20"
        assert "within 1 standard error of the lowest (21.00 ± 1.00) and trained longer, saved as best_model.zip" in said[1]
        resumed = callback()  # reads validation.csv back, as a resumed run
        assert (resumed.best_delay, resumed.best_error) == (21.0, 1.0)
        record(resumed, 40, [21.0, 22.9])  # 21.95: within the first row's tolerance
        record(resumed, 50, [20.6, 20.8])  # 20.7: the lowest now, its standard error 0.1
        record(resumed, 60, [20.7, 20.8])  # 20.75: within 20.7 + 0.1
        record(resumed, 70, [21.0, 21.2])  # 21.1: within the first row's tolerance, not the new lowest's
        assert [r["best"] for r in rows(tmp_path / "validation.csv")][3:] == ["1", "1", "1", "0"]
        assert (tmp_path / BEST_MODEL).read_text() == "60"
    finally:
        env.close()


def test_training_announces_itself_and_each_validation_with_its_delay(runs: tuple[Path, Path]) -> None:
    validated, _ = runs
    first, *validations = (validated.parent / "announced.txt").read_text().splitlines()
    assert first.startswith("training maddpg (seed 3) on tiny with ") and f"{TOTAL} decisions" in first
    assert f"validated on seeds {', '.join(map(str, VALIDATION['seeds']))}" in first and str(validated) in first
    table = rows(validated / "validation.csv")
    assert len(validations) == len(table)
    for line, row in zip(validations, table):
        assert line.startswith(f"validation at {row['timesteps']} decisions: {float(row['delay_mean']):.2f} s/veh")
        assert ("saved as best_model.zip" in line) == (row["best"] == "1")


def test_validation_changes_nothing_in_the_training(runs: tuple[Path, Path]) -> None:
    validated, plain = runs
    assert without_time(rows(validated / "learning_curve.csv")) == without_time(rows(plain / "learning_curve.csv"))
    reference = weights(plain / "model.zip")
    for name, value in weights(validated / "model.zip").items():
        assert th.equal(value, reference[name]), name
    assert not (plain / "best_model.zip").exists() and not (plain / "validation.csv").exists()


@pytest.mark.parametrize(
    ("validation", "match"),
    [
        ({"start": 10}, r"validation.seeds must be a list of integer SUMO seeds"),
        ({"seeds": 7}, r"validation.seeds must be a list"),
        ({"seeds": [1, -2]}, r"validation.seeds must be a list of integer SUMO seeds >= 0"),
        ({"seeds": [1, 1]}, r"validation.seeds repeats a seed"),
        ({"seeds": [1], "seed": [2]}, r"unknown key 'seed' in validation; did you mean 'seeds'\?"),
        ({"seeds": [1], "every": 0}, r"validation.every must be a whole number >= 1 .*\(network decisions\)"),
        ({"seeds": [1], "start": 1.5}, r"validation.start must be a whole number >= 0"),
        ({"seeds": [1], "start": [10, "hour"]}, r"validation.start must be .* \(N full episodes\), got \[10, 'hour'\]"),
        ({"seeds": [1], "every": [0, "episode"]}, r"validation.every must be a whole number >= 1"),
        ({"seeds": [1], "tolerance": -1}, r"validation.tolerance must be a number >= 0 \(standard errors\), got -1"),
        ({"seeds": [1], "tolerance": "one"}, r"validation.tolerance must be a number >= 0"),
        ([1, 2], r"validation must be dict"),
    ],
)
def test_bad_validation_entries_are_named(validation: object, match: str) -> None:
    with pytest.raises(cfg.ConfigError, match=match):
        cfg.resolve({"tiny": {"validation": validation}}, "tiny", MADDPG)


def test_a_schedule_in_episodes_is_read_only_once_counted_for_a_network() -> None:
    entry = {"seeds": [1], "start": [10, "episode"], "every": [2, "episode"]}
    cfg.ValidationSettings.check(entry, "x [tiny]")  # a valid entry, as written in a file
    with pytest.raises(cfg.ConfigError, match=r"x \[tiny\]: validation.start \[10, 'episode'\] counts episodes"):
        cfg.ValidationSettings.from_config(entry, "x [tiny]")
    counted = cfg.budgets_in_decisions({"validation": entry}, 30)["validation"]
    assert cfg.ValidationSettings.from_config(counted, "x [tiny]") == cfg.ValidationSettings((1,), start=300, every=60)


def test_an_entry_drops_the_defaults_validation_with_null() -> None:
    data = {"default": {"validation": {"seeds": [1000], "start": 30}}, "tiny": {"validation": None}}
    assert "validation" not in cfg.resolve(data, "tiny", MADDPG)
    assert cfg.resolve(data, "cologne8", MADDPG)["validation"] == {"seeds": [1000], "start": 30}


def test_resumed_run_restores_its_validation_history(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, one_thread: None
) -> None:
    """What the killed run validated after its last checkpoint is dropped; the resumed run ends as an uninterrupted one."""
    conf = config_file(tmp_path, "validated", validation={**VALIDATION, "start": EPISODE})
    out = tmp_path / "run"
    with killed_at_the_second_checkpoint(monkeypatch) as calls:
        train("maddpg", "tiny", out, config_file=conf, timesteps=TOTAL, checkpoint_every=2 * EPISODE, progress_bar=False)
    # Killed at the second checkpoint (4 episodes): validations at 30 and 60 are in the first one, 90 and 120 were after it.
    assert [int(r["timesteps"]) for r in rows(out / "validation.csv")] == [30, 60, 90, 120]
    assert sorted(p.name for p in calls[0].iterdir()) == sorted(
        [*checkpoint.FILES, "best_model.zip", "manifest.json", "validation.csv"]
    )
    (out / "best_model.zip").write_bytes(b"PK\x03\x04 a policy of the lost episodes")

    train("maddpg", "tiny", out, resume=True, progress_bar=False)
    ref = tmp_path / "ref"
    train("maddpg", "tiny", ref, config_file=conf, timesteps=TOTAL, progress_bar=False)

    def scores(path: Path) -> list[dict[str, str]]:
        return [{k: v for k, v in row.items() if k != "seconds"} for row in rows(path)]

    assert scores(out / "validation.csv") == scores(ref / "validation.csv")
    reference = weights(ref / "best_model.zip")
    for name, value in weights(out / "best_model.zip").items():
        assert th.equal(value, reference[name]), name


def test_compare_load_best_evaluates_best_models_where_runs_have_them(tmp_path: Path, runs: tuple[Path, Path]) -> None:
    """--load-best plays best_model.zip where it exists (re-evaluating), model.zip elsewhere (reused)."""
    out = tmp_path / "compare"
    cmp.compare("tiny", ["fixed", "maddpg"], out, seeds=[0, 1], timesteps=60, progress=False)
    evals = out / "evals" / "maddpg"
    before = {s: (evals / f"seed{s}.json").stat().st_mtime_ns for s in (0, 1)}
    shutil.copyfile(runs[0] / "best_model.zip", out / "models" / "maddpg" / "seed0" / "best_model.zip")

    result = cmp.compare("tiny", ["fixed", "maddpg"], out, seeds=[0, 1], timesteps=60, load_best=True, progress=False)
    assert result["settings"]["load_best"] is True
    seed0 = evaluate(str(runs[0] / "best_model.zip"), "tiny", seed=0)
    played = {s: json.loads((evals / f"seed{s}.json").read_text()) for s in (0, 1)}
    assert played[0]["model"].endswith("seed0/best_model.zip")
    assert played[0]["delay_mean"] == pytest.approx(seed0["delay_mean"])
    assert played[1]["model"].endswith("seed1/model.zip")
    assert (evals / "seed1.json").stat().st_mtime_ns == before[1]  # reused: the same model file
    report = (out / "results.md").read_text()
    assert "Validated best models (best_model.zip) are evaluated for maddpg (seeds 0), final models for the rest." in report


def test_failed_validation_episode_scores_nan_and_training_goes_on(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, one_thread: None
) -> None:
    """A SUMO failure in a validation episode is a NaN row and a warning; an earlier run's leftovers are removed."""
    from sb3_maddpg.envs.errors import SimulationError, SimulationWarning
    from sb3_maddpg.evaluation import runner

    out = tmp_path / "run"
    (out / ".validation-killed").mkdir(parents=True)  # what a killed validation leaves
    real = runner.evaluate
    calls = []

    def fail_once(controller, scenario, *, seed, env_kwargs, **options):
        calls.append(seed)
        if len(calls) == 1:
            raise SimulationError("SUMO died (test)")
        return real(controller, scenario, seed=seed, env_kwargs=env_kwargs, **options)

    monkeypatch.setattr(runner, "evaluate", fail_once)
    conf = config_file(tmp_path, "validated", validation={"seeds": [100], "start": 2 * EPISODE, "every": 2 * EPISODE})
    with pytest.warns(SimulationWarning, match="validation episode on seed 100 failed, scored NaN: SUMO died"):
        # in this process, where the patched evaluate fails
        train("maddpg", "tiny", out, config_file=conf, timesteps=5 * EPISODE, progress_bar=False, inline_validation=True)
    table = rows(out / "validation.csv")
    # 60 and 120 at episode ends, and the final policy at 150 when the training ends.
    assert [int(r["timesteps"]) for r in table] == [60, 120, 150]
    assert table[0]["delay_mean"] == "nan" and table[0]["best"] == "0" and table[1]["best"] == "1"
    assert not list(out.glob(".validation-*")) and (out / "best_model.zip").is_file()


def test_a_training_in_a_worker_process_validates_in_one_of_its_own(tmp_path: Path) -> None:
    """A comparison's training (`compare --jobs N`) runs in a worker process and starts its validation's."""
    conf = config_file(tmp_path, "validated", validation={"seeds": [100], "start": EPISODE, "every": EPISODE})
    job = functools.partial(train, config_file=str(conf), timesteps=2 * EPISODE, progress_bar=False)
    pool = LocalPool(1)
    try:
        model = pool.apply_async(job, ("maddpg", "tiny", str(tmp_path / "run"))).get(timeout=300)
    finally:
        pool.terminate()
    assert Path(model).is_file()
    assert [int(r["timesteps"]) for r in rows(tmp_path / "run" / "validation.csv")] == [EPISODE, 2 * EPISODE]


def test_a_killed_validation_worker_scores_nan_and_a_failing_one_stops_the_training(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A worker killed (kill -9, out of memory) is a NaN row with a warning, as a SUMO failure; a worker whose
    task raises is a bug, which ends the training as it would inline, leaving no snapshot behind."""
    import conftest

    from sb3_maddpg import validation

    conf = config_file(tmp_path, "validated", validation={"seeds": [100], "start": EPISODE, "every": EPISODE})
    monkeypatch.setattr(validation, "_play_in_worker", conftest.die_in_worker)
    with pytest.warns(SimulationWarning, match="validation episode on seed 100 failed, scored NaN: its worker process"):
        train("maddpg", "tiny", tmp_path / "killed", config_file=conf, timesteps=2 * EPISODE, progress_bar=False)
    assert [r["delay_mean"] for r in rows(tmp_path / "killed" / "validation.csv")] == ["nan", "nan"]
    assert (tmp_path / "killed" / "model.zip").is_file() and not list((tmp_path / "killed").glob(".validation-*"))
    monkeypatch.setattr(validation, "_play_in_worker", conftest.fail_in_worker)
    with pytest.raises(RuntimeError, match=f"the validation at {EPISODE} decisions failed: ValueError: a bug in the worker"):
        train("maddpg", "tiny", tmp_path / "failed", config_file=conf, timesteps=3 * EPISODE, progress_bar=False)
    assert not list((tmp_path / "failed").glob(".validation-*"))


def four_seed_run(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, worker: Callable[..., Any], every: int, episodes: int
) -> Path:
    """A tiny training validated on four seeds by a stand-in for the validation worker (a function of conftest)."""
    from sb3_maddpg import validation

    settings = {"seeds": [100, 101, 102, 103], "start": EPISODE, "every": every}
    conf = config_file(tmp_path, "validated", validation=settings)
    monkeypatch.setattr(validation, "_play_in_worker", worker)
    train("maddpg", "tiny", tmp_path / "run", config_file=conf, timesteps=episodes * EPISODE, progress_bar=False)
    return tmp_path / "run"


@pytest.mark.usefixtures("auto_threads_on_an_idle_machine")
def test_a_training_that_waits_for_its_validation_plays_its_seeds_on_its_own_cores_too(tmp_path: Path, monkeypatch) -> None:
    """Beside the training a validation's seeds play in turn, in one process; once the training waits for
    them (its end here), on the cores it leaves free as well: the two halves of the final validation overlap,
    and its row puts every seed's score in its place."""
    import conftest

    run = four_seed_run(tmp_path, monkeypatch, conftest.play_slowly_in_worker, every=100 * EPISODE, episodes=1)
    parts = sorted((json.loads(line) for line in (run / "parts.log").read_text().splitlines()), key=lambda p: p["seeds"])
    assert [part["seeds"] for part in parts] == [[100, 101], [102, 103]]
    assert parts[1]["start"] < parts[0]["end"]  # at once
    (row,) = rows(run / "validation.csv")
    assert [float(row[f"delay_{seed}"]) for seed in (100, 101, 102, 103)] == [100, 101, 102, 103]
    assert float(row["delay_mean"]) == 101.5


@pytest.mark.usefixtures("auto_threads_on_an_idle_machine")
def test_a_killed_part_of_a_validation_scores_its_own_seeds_nan(tmp_path: Path, monkeypatch) -> None:
    import conftest

    with pytest.warns(SimulationWarning) as warned:
        run = four_seed_run(tmp_path, monkeypatch, conftest.die_for_seed_102_in_worker, every=100 * EPISODE, episodes=1)
    for seed in (102, 103):
        assert any(f"on seed {seed} failed, scored NaN: its worker process" in str(w.message) for w in warned), seed
    (row,) = rows(run / "validation.csv")
    assert [row[f"delay_{seed}"] for seed in (100, 101, 102, 103)] == ["100.0", "101.0", "nan", "nan"]


@pytest.mark.usefixtures("auto_threads_on_an_idle_machine")
def test_validations_that_fall_behind_hold_the_training_back_at_the_second(tmp_path: Path, monkeypatch) -> None:
    """One validation plays and the next waits its turn; the one after that waits for the first to end."""
    import conftest

    from sb3_maddpg import validation

    queued: list[int] = []
    submit = validation.ValidationCallback._submit

    def counted(self: validation.ValidationCallback, *args: Any) -> None:
        queued.append(len(self._pending))
        submit(self, *args)

    monkeypatch.setattr(validation.ValidationCallback, "_submit", counted)
    run = four_seed_run(tmp_path, monkeypatch, conftest.play_slowly_in_worker, every=EPISODE, episodes=4)
    assert len(queued) == 4 and max(queued) == validation.QUEUED - 1  # each slower than an episode
    assert [int(r["timesteps"]) for r in rows(run / "validation.csv")] == [30, 60, 90, 120]


FORK_SERVER = """
import sys
sys.path.insert(0, {data!r})
import imported
from sb3_maddpg.common.processes import LocalPool
from sb3_maddpg.envs.network import Network
from sb3_maddpg.training_env import make_training_venv
from sb3_maddpg.validation import WORKER_MODULES

if __name__ == "__main__":
    venv = make_training_venv("maddpg", Network.of("tiny"), {{}}, 2, 0)  # two SUMO workers first
    LocalPool(1, preload=("wave",))  # a module the package does not import
    pool = LocalPool(1, preload=WORKER_MODULES)  # a validation's pool
    names = ["wave", "sb3_maddpg.validation", "stable_baselines3", "torch._dynamo"]
    print(pool.apply_async(imported.imported, (names,)).get(60))
    venv.close()
"""


def test_a_pools_worker_comes_with_every_pools_modules_also_after_parallel_simulations() -> None:
    """A process has one fork server: two pools' preloads add up, and n_envs > 1 does not start it without them."""
    script = FORK_SERVER.format(data=str(Path(__file__).parent / "data"))
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "[True, True, True, True]"


def test_a_task_queued_behind_another_waits_for_its_turn() -> None:
    pool = LocalPool(1)
    first, second = pool.apply_async(time.sleep, (1.0,)), pool.apply_async(os.getpid)
    try:
        assert not second.started
        assert second.get(timeout=60) > 0 and first.ready()  # get() waited through the task before it
    finally:
        pool.terminate()
