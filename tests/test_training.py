"""Training runs on the real SUMO: hyperparameter files, `sb3-maddpg train`, learning on tiny, rl-zoo3."""

from __future__ import annotations

import csv
import importlib.util
import subprocess
import sys
import threading
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml
from stable_baselines3.common.monitor import load_results
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from sb3_maddpg import MADDPG, make_env
from sb3_maddpg import config as cfg
from sb3_maddpg.algos import default_config_file
from sb3_maddpg.cli import main
from sb3_maddpg.evaluation import evaluate
from sb3_maddpg.training import train

ROOT = Path(__file__).resolve().parents[1]
# Fast settings every learner accepts: learning starts within the first episode of tiny.
FAST = {"tiny": {"learning_starts": 32, "batch_size": 32, "buffer_size": 2000, "env_kwargs": {"preset": "resco"}}}


def write_yaml(path: Path, data: dict) -> Path:
    path.write_text(yaml.safe_dump(data))
    return path


def test_config_merges_default_and_scenario_entry_and_parses_policy_kwargs(tmp_path: Path) -> None:
    data = {
        "default": {"n_timesteps": 100, "batch_size": 64, "env_kwargs": {"observation": "paper"}},
        "sb3_maddpg/tiny-v0": {
            "batch_size": 32,
            "policy_kwargs": "dict(net_arch=[32, 32])",
            "env_kwargs": {"preset": "resco"},
        },
    }
    resolved = cfg.resolve(data, "tiny", MADDPG)
    assert resolved["n_timesteps"] == 100
    assert resolved["batch_size"] == 32
    assert resolved["policy_kwargs"] == {"net_arch": [32, 32]}
    assert resolved["env_kwargs"] == {"observation": "paper", "preset": "resco"}
    kwargs = cfg.constructor_kwargs({**resolved, "learning_rate": "lin_0.001"})
    assert "n_timesteps" not in kwargs and "env_kwargs" not in kwargs
    assert kwargs["learning_rate"](1.0) == pytest.approx(1e-3) and kwargs["learning_rate"](0.0) == pytest.approx(0.0)


def test_shipped_config_resolves_for_every_entry() -> None:
    data = cfg.load_file(default_config_file("maddpg"))
    for key in data:
        cfg.resolve(data, key, MADDPG)


@pytest.mark.parametrize(
    ("entry", "match"),
    [
        ({"batch_sise": 32}, r"unknown key 'batch_sise'.*did you mean 'batch_size'"),
        ({"n_timesteps": "many"}, r"n_timesteps must be a whole number >= 1 .*\(network decisions\) or \[N, 'episode'\]"),
        (
            {"n_timesteps": [30, "episodes"]},
            r"n_timesteps must be .* \(N full episodes\), got \[30, 'episodes'\]",
        ),
        ({"env_kwargs": ["resco"]}, r"env_kwargs must be dict"),
        ({"policy_kwargs": "dict(net_arch=[64,"}, r"policy_kwargs .* is not a valid expression"),
        ({"n_envs": 0}, r"n_envs must be a whole number >= 1"),
        (
            {"actor_gradient": "expected"},
            r"actor_gradient is now actor_update.gradient: write `actor_update: \{gradient: 'expected'\}`",
        ),
        ({"exploration": {"noise_std": -1}}, r"exploration.noise_std must be a finite number >= 0, got -1"),
        ({"critic_update": {"los": "huber"}}, r"critic_update has no setting 'los'; did you mean 'loss'"),
    ],
)
def test_bad_config_entries_are_named(entry: dict, match: str) -> None:
    with pytest.raises(cfg.ConfigError, match=match):
        cfg.resolve({"tiny": entry}, "tiny", MADDPG)


def test_malformed_config_file_is_a_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yml"
    bad.write_text("tiny: [unclosed\n")
    with pytest.raises(cfg.ConfigError, match="not valid YAML"):
        cfg.load_file(bad)
    with pytest.raises(cfg.ConfigError, match="does not exist"):
        cfg.load_file(tmp_path / "missing.yml")


def test_cli_train_writes_model_config_curve_and_logs_then_evaluates(tmp_path: Path, capsys) -> None:
    conf = write_yaml(
        tmp_path / "m.yml", {"tiny": {"learning_starts": 32, "batch_size": 32, "env_kwargs": {"preset": "resco"}}}
    )
    out = tmp_path / "run"
    assert main(["train", "--scenario", "tiny", "-c", str(conf), "--timesteps", "90", "--out", str(out), "--no-progress"]) == 0
    assert (out / "model.zip").is_file()
    run = yaml.safe_load((out / "config.yml").read_text())
    assert run["algo"] == "maddpg" and run["seed"] == 0 and run["n_timesteps"] == 90
    assert run["hyperparams"]["env_kwargs"] == {"preset": "resco"}
    assert "libsumo" in run["versions"]
    rows = list(csv.DictReader((out / "learning_curve.csv").open()))
    assert [int(r["episode"]) for r in rows] == [1, 2, 3]  # 30 decisions per episode at 10 s
    assert int(rows[-1]["timesteps"]) == 90
    assert any((out / "tensorboard").rglob("events.out.tfevents.*"))
    monitor = load_results(str(out))  # SB3's Monitor format, for results_plotter and rl-zoo3's plot_train
    assert list(monitor["l"]) == [30, 30, 30] and set(monitor.columns) >= {"r", "l", "t", "teleports", "gridlock", "sim_error"}
    assert list(monitor["r"]) == pytest.approx([float(r["reward"]) for r in rows], rel=1e-5)
    printed = capsys.readouterr().out
    assert "training maddpg (seed 0) on tiny with" in printed and "90 decisions, torch on " in printed
    assert f"thread{'s' if run['threads'] > 1 else ''}, into {out}" in printed and run["threads"] >= 1
    assert main(["evaluate", "--scenario", "tiny", "--controller", str(out / "model.zip")]) == 0
    assert "average delay" in capsys.readouterr().out


def test_bad_model_files_are_one_line_errors(tmp_path: Path, capsys) -> None:
    corrupt = tmp_path / "model.zip"
    corrupt.write_bytes(b"not a zip at all")
    assert main(["evaluate", "--scenario", "tiny", "--controller", str(corrupt)]) == 2
    assert "not a saved model" in capsys.readouterr().err
    assert main(["evaluate", "--scenario", "tiny", "--controller", str(tmp_path / "nope.zip")]) == 2
    assert "neither fixed, max-pressure, random nor an existing model file" in capsys.readouterr().err


@pytest.mark.parametrize("damage", ["truncated", "flipped byte"])
def test_damaged_trained_model_is_a_one_line_error_naming_it(tmp_path: Path, damage: str, capsys) -> None:
    model = train(
        "dqn", "tiny", tmp_path / "run", config_file=write_yaml(tmp_path / "d.yml", FAST), timesteps=30, progress_bar=False
    )
    data = bytearray(model.read_bytes())
    with zipfile.ZipFile(model) as archive:
        policy = archive.getinfo("policy.pth")
    if damage == "truncated":
        data = data[: len(data) // 2]
    else:  # inside the compressed weights: the archive's directory is intact
        data[policy.header_offset + 30 + len(policy.filename) + policy.compress_size // 2] ^= 0xFF
    model.write_bytes(bytes(data))
    capsys.readouterr()
    assert main(["evaluate", "--scenario", "tiny", "--controller", str(model)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err and str(model) in err


@pytest.mark.parametrize("algo", ["maddpg", "dqn", "ddpg"])
def test_same_seed_gives_the_same_learning_curve(tmp_path: Path, algo: str) -> None:
    """Three episodes, learning from the second decision batch on: exploration, updates and traffic repeat exactly."""
    conf = write_yaml(tmp_path / "fast.yml", FAST)
    curves = []
    for run in ("a", "b"):
        train(algo, "tiny", tmp_path / run, config_file=conf, timesteps=90, seed=3, progress_bar=False)
        rows = list(csv.DictReader((tmp_path / run / "learning_curve.csv").open()))
        curves.append([{k: v for k, v in row.items() if k != "time_s"} for row in rows])
    assert len(curves[0]) == 3 and curves[0] == curves[1]


@pytest.mark.parametrize(("algo", "timesteps"), [("maddpg", 120), ("idqn", 30)])
def test_learning_curve_and_tensorboard_report_teleports(tmp_path: Path, algo: str, timesteps: int) -> None:
    """A 1 s teleport time makes SUMO teleport waiting vehicles; the shared baselines report the first agent's info."""
    conf = write_yaml(tmp_path / "t.yml", {"tiny": {**FAST["tiny"], "env_kwargs": {"preset": "resco", "time_to_teleport": 1}}})
    train(algo, "tiny", tmp_path / "run", config_file=conf, timesteps=timesteps, progress_bar=False)
    rows = list(csv.DictReader((tmp_path / "run" / "learning_curve.csv").open()))
    assert list(rows[0])[:5] == ["episode", "timesteps", "reward", "length", "time_s"]  # compare.py and plots read these
    assert all(int(r["teleports"]) > 0 and r["gridlock"] == "0" and r["sim_error"] == "" for r in rows)
    (events,) = (tmp_path / "run" / "tensorboard").rglob("events.out.tfevents.*")
    accumulator = EventAccumulator(str(events))
    accumulator.Reload()
    assert {"traffic/teleports", "traffic/gridlocks", "traffic/sim_errors"} <= set(accumulator.Tags()["scalars"])
    assert accumulator.Scalars("traffic/teleports")[-1].value > 0


def test_model_of_another_network_is_refused(tmp_path: Path, capsys) -> None:
    env = make_env("cologne1", end=25200 + 60)
    model = MADDPG(env, learning_starts=10, batch_size=8, seed=0)
    env.close()
    model.save(tmp_path / "cologne1.zip")
    assert main(["evaluate", "--scenario", "tiny", "--controller", str(tmp_path / "cologne1.zip")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_short_training_on_tiny_beats_random_control(tmp_path: Path) -> None:
    """The shipped tiny configuration learns: MADDPG's delay is below random control's on unseen seeds."""
    model_path = train("maddpg", "tiny", tmp_path, seed=0, progress_bar=False)
    env_kwargs = {"preset": "resco"}
    maddpg = [evaluate(str(model_path), "tiny", seed=s)["delay_mean"] for s in (10, 11, 12)]
    random = [evaluate("random", "tiny", seed=s, env_kwargs=env_kwargs)["delay_mean"] for s in (10, 11, 12)]
    assert np.mean(maddpg) < 0.9 * np.mean(random), (maddpg, random)


@pytest.mark.skipif(importlib.util.find_spec("rl_zoo3") is None, reason="rl-zoo3 not installed (extra `zoo`)")
def test_rl_zoo3_trains_maddpg(tmp_path: Path) -> None:
    cmd = [sys.executable, "-m", "sb3_maddpg.zoo", "--algo", "maddpg", "--env", "sb3_maddpg/tiny-v0"]
    cmd += ["--gym-packages", "sb3_maddpg", "--conf-file", str(ROOT / "configs" / "maddpg.yml"), "-n", "60"]
    cmd += ["--eval-freq", "-1", "-f", str(tmp_path), "--seed", "0", "--log-interval", "-1"]
    subprocess.run(cmd, check=True, cwd=tmp_path, capture_output=True, timeout=300)
    assert list(tmp_path.rglob("sb3_maddpg-tiny-v0.zip")), sorted(p.name for p in tmp_path.rglob("*"))


def test_parallel_simulations_through_subprocesses(tmp_path: Path) -> None:
    """n_envs > 1 runs one libsumo simulation per SubprocVecEnv worker."""
    conf = write_yaml(
        tmp_path / "m.yml", {"tiny": {"n_envs": 2, "learning_starts": 32, "batch_size": 32, "env_kwargs": {"preset": "resco"}}}
    )
    train("maddpg", "tiny", tmp_path / "run", config_file=conf, timesteps=120, progress_bar=False)
    rows = list(csv.DictReader((tmp_path / "run" / "learning_curve.csv").open()))
    assert len(rows) == 4  # 2 envs x 2 episodes of 30 decisions (SB3 counts 2 timesteps per vec step)
    assert int(rows[-1]["timesteps"]) == 120


def test_a_training_leaves_no_thread_behind(tmp_path: Path) -> None:
    """The run's logger is closed: its TensorBoard writer's thread (and file) ended with the training."""
    conf = write_yaml(
        tmp_path / "m.yml", {"tiny": {"learning_starts": 16, "batch_size": 16, "env_kwargs": {"preset": "resco"}}}
    )
    before = set(threading.enumerate())
    train("maddpg", "tiny", tmp_path / "run", config_file=conf, timesteps=40, progress_bar=False)
    assert set(threading.enumerate()) - before == set()
    assert list((tmp_path / "run" / "tensorboard").rglob("events.out.tfevents.*"))  # it wrote its events


def test_config_accepts_rl_zoo_floats_and_either_key_form() -> None:
    data = {"tiny": {"n_timesteps": 1e3, "batch_size": 16}}
    resolved = cfg.resolve(data, "sb3_maddpg/tiny-v0", MADDPG)
    assert resolved["n_timesteps"] == 1000 and isinstance(resolved["n_timesteps"], int)
    assert resolved["batch_size"] == 16
    with pytest.raises(cfg.ConfigError, match="n_timesteps must be a whole number >= 1"):
        cfg.resolve({"tiny": {"n_timesteps": 10.5}}, "tiny", MADDPG)


def test_misspelled_config_key_is_named(tmp_path: Path) -> None:
    with pytest.raises(cfg.ConfigError, match=r"no entry 'paperr'; did you mean 'paper'"):
        train("maddpg", "tiny", tmp_path / "run", config_key="paperr", timesteps=10, progress_bar=False)
    assert not (tmp_path / "run").exists()


def test_grouped_settings_merge_field_by_field_over_default() -> None:
    data = {"default": {"exploration": {"noise_std": 0.05}}, "tiny": {"exploration": {"fraction": 0.8, "initial_eps": 1.0}}}
    assert cfg.resolve(data, "tiny", MADDPG)["exploration"] == {"noise_std": 0.05, "fraction": 0.8, "initial_eps": 1.0}
