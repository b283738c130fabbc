"""Hyperparameter search (`sb3-maddpg tune`): a real 3-trial study on tiny, pruning, the rl-zoo3 sampler, bad input."""

from __future__ import annotations

import csv
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import optuna
import pytest
import yaml
from conftest import cli_error, torch_on_one_thread

from sb3_maddpg import cli
from sb3_maddpg import config as cfg
from sb3_maddpg import tune as tuning
from sb3_maddpg.envs import make_env
from sb3_maddpg.maddpg import MADDPG

pytestmark = pytest.mark.usefixtures("no_sumo_left")

ROOT = Path(__file__).resolve().parents[1]
EPISODE = 30  # decisions per tiny episode (resco preset)
# Tiny budget: two episodes, a validation after each on one held-out seed, few gradient steps.
BASE = {
    "tiny": {
        "learning_starts": 45,
        "buffer_size": 2000,
        "env_kwargs": {"preset": "resco"},
        "validation": {"seeds": [1000], "start": EPISODE, "every": EPISODE},
    }
}


def base_file(tmp_path: Path, **changes) -> Path:
    path = tmp_path / "base.yml"
    path.write_text(yaml.safe_dump({"tiny": {**BASE["tiny"], **changes}}))
    return path


def rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as file:
        return list(csv.DictReader(file))


def journal(out: Path, name: str = "maddpg-tiny") -> optuna.Study:
    return optuna.load_study(study_name=name, storage=tuning.open_storage(None, out))


@pytest.fixture(scope="module")
def searched(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, str]:
    """A 3-trial `sb3-maddpg tune` on tiny, and what it printed."""
    tmp = tmp_path_factory.mktemp("tune")
    with torch_on_one_thread():
        args = ["tune", "--scenario", "tiny", "--trials", "3", "--timesteps", str(2 * EPISODE)]
        with pytest.MonkeyPatch.context() as patch:
            lines: list[str] = []
            patch.setattr(cli.Console, "print", lambda self, line, **kw: lines.append(str(line)))
            assert cli.main([*args, "-c", str(base_file(tmp)), "--out", str(tmp / "out")]) == 0
    return tmp / "out", "\n".join(lines)


def test_tune_scores_trials_on_validation_and_writes_the_best_entry(searched: tuple[Path, str]) -> None:
    out, printed = searched
    study = journal(out)
    assert [t.state for t in study.trials] == [optuna.trial.TrialState.COMPLETE] * 3
    for trial in study.trials:  # each trial's value: its run's best validation delay, on the held-out seed
        table = rows(out / "trials" / f"{trial.number:03d}" / "validation.csv")
        assert [int(r["timesteps"]) for r in table] == [EPISODE, 2 * EPISODE]
        assert list(table[0]) == ["timesteps", "delay_mean", "delay_1000", "seconds", "best"]
        assert trial.value == min(float(r["delay_mean"]) for r in table)
    best = study.best_trial
    entry = yaml.safe_load((out / "best.yml").read_text())["tiny"]
    assert entry == best.user_attrs["entry"]
    # merged over the base entry it searched from, with the search's budget
    assert entry["learning_starts"] == 45 and entry["n_timesteps"] == 2 * EPISODE
    assert entry["validation"] == BASE["tiny"]["validation"]
    assert f"best validation delay {best.value:.2f} s/veh" in printed
    assert f"sb3-maddpg train -c {out / 'best.yml'} --scenario tiny" in printed


def test_best_entry_trains_with_train_c(searched: tuple[Path, str], tmp_path: Path, one_thread: None) -> None:
    out, _ = searched
    run = tmp_path / "tuned"
    assert cli.main(["train", "-c", str(out / "best.yml"), "--scenario", "tiny", "--out", str(run), "--no-progress"]) == 0
    entry = yaml.safe_load((out / "best.yml").read_text())["tiny"]
    record = yaml.safe_load((run / "config.yml").read_text())
    assert record["n_timesteps"] == 2 * EPISODE
    assert {k: record["hyperparams"][k] for k in ("learning_rate", "gamma", "exploration")} == {
        k: entry[k] for k in ("learning_rate", "gamma", "exploration")
    }
    assert (run / "best_model.zip").is_file()
    # the same seed and entry: the best trial's training again, validation for validation
    trial = journal(out).best_trial
    delays = [r["delay_mean"] for r in rows(run / "validation.csv")]
    assert delays == [r["delay_mean"] for r in rows(Path(trial.user_attrs["folder"]) / "validation.csv")]


def test_gridlocked_validation_prunes_the_trial_and_stops_its_training(tmp_path: Path, one_thread: None) -> None:
    out = tmp_path / "out"
    with pytest.raises(ValueError, match="no trial of study 'maddpg-tiny' finished"):
        # every delay counts as gridlocked: the trial stops at its first validation
        tuning.tune("tiny", out, trials=1, config_file=base_file(tmp_path), timesteps=3 * EPISODE, gridlock_delay=0.0)
    (trial,) = journal(out).trials
    assert trial.state == optuna.trial.TrialState.PRUNED
    assert trial.user_attrs["pruned"].startswith(f"gridlocked validation at {EPISODE} decisions")
    folder = out / "trials" / "000"
    assert len(rows(folder / "validation.csv")) == 1 and len(rows(folder / "learning_curve.csv")) == 1
    assert (folder / "model.zip").is_file()  # stopped as a finished run, not killed
    assert not (out / "best.yml").exists()


def test_sampled_entries_are_valid_yaml_entries() -> None:
    study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=0))
    base = cfg.resolve(BASE, "tiny", MADDPG)
    for _ in range(20):
        entry = tuning.yaml_entry(tuning.merge_entry(base, tuning.sample_maddpg_params(study.ask())))
        text = yaml.safe_dump({"tiny": entry})
        resolved = cfg.resolve(yaml.safe_load(text), "tiny", MADDPG)  # the checks train runs
        assert resolved["learning_starts"] == 45 and isinstance(resolved["policy_kwargs"]["net_arch"], list)


def test_zoo_registers_a_sampler_whose_parameters_build_maddpg() -> None:
    from rl_zoo3.hyperparams_opt import HYPERPARAMS_CONVERTER, HYPERPARAMS_SAMPLER

    from sb3_maddpg import zoo

    zoo.register()
    assert HYPERPARAMS_SAMPLER["maddpg"] is tuning.zoo_sampler and HYPERPARAMS_CONVERTER["maddpg"] is tuning.zoo_converter
    study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=1))
    env = make_env("tiny", preset="resco")
    try:
        for _ in range(3):
            trial = study.ask()
            kwargs = HYPERPARAMS_SAMPLER["maddpg"](trial, 0, 1, {"using_her_replay_buffer": False})
            model = MADDPG(env=env, seed=0, device="cpu", **kwargs)
            assert model.batch_size == kwargs["batch_size"]
            assert model.exploration.noise_std == kwargs["exploration"]["noise_std"]
            assert sorted(HYPERPARAMS_CONVERTER["maddpg"](trial.params)) == sorted(kwargs)
            obs, _ = env.reset(seed=0)
            action, _ = model.predict(obs[np.newaxis], deterministic=True)
            assert action.shape == (1, env.action_space.shape[0])
    finally:
        env.close()


def test_rl_zoo3_optimize_samples_maddpg(tmp_path: Path) -> None:
    cmd = [sys.executable, "-m", "sb3_maddpg.zoo", "--algo", "maddpg", "--env", "sb3_maddpg/tiny-v0"]
    cmd += ["--gym-packages", "sb3_maddpg", "--conf-file", str(ROOT / "configs" / "maddpg.yml"), "-n", str(EPISODE)]
    cmd += ["-optimize", "--n-trials", "1", "--n-evaluations", "1", "--eval-episodes", "1", "--vec-env", "subproc"]
    cmd += ["-f", str(tmp_path), "--seed", "0", "--log-interval", "-1"]
    done = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "Trial 0 finished" in done.stderr and "critic_loss" in done.stderr, done.stderr[-2000:]


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (["--trials", "0"], "--trials must be a whole number >= 1, got 0"),
        (["--trials", "2", "--jobs", "0"], "--jobs must be a whole number >= 1, got 0"),
        (["--trials", "1", "--storage", "nosuch://db"], "--storage 'nosuch://db' cannot be opened as an Optuna storage"),
    ],
)
def test_bad_input_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str], match: str) -> None:
    conf = base_file(tmp_path)
    assert cli.main(["tune", "--scenario", "tiny", *args, "-c", str(conf), "--out", str(tmp_path / "out")]) == 2
    assert match in cli_error(capsys)
    assert not (tmp_path / "out" / "trials").exists()


def test_validation_on_the_evaluation_seeds_is_refused(tmp_path: Path) -> None:
    conf = base_file(tmp_path, validation={"seeds": [1, 1000], "start": EPISODE, "every": EPISODE})
    with pytest.raises(cfg.ConfigError, match=r"include the evaluation seeds \[1\]"):
        tuning.tune("tiny", tmp_path / "out", trials=1, config_file=conf, timesteps=2 * EPISODE)


def test_entry_without_validation_gets_held_out_seeds(tmp_path: Path) -> None:
    base = {"n_timesteps": 800}
    lines: list[str] = []
    validation = tuning._validation(base, "base [tiny]", lines.append)
    assert validation == {"seeds": [1000, 1001], "start": 400, "every": 100}
    assert not set(validation["seeds"]) & set(tuning.EVALUATION_SEEDS) and "has no validation" in lines[0]
    assert math.isfinite(tuning.GRIDLOCK_DELAY)
