"""Run folders: a run never deletes what it did not write, an overwrite keeps the finished run until the
new one has saved its model, one training at a time per folder, and a damaged config.yml is refused."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from conftest import cli_error

from sb3_maddpg.cli import main
from sb3_maddpg.run_folder import RunFolder
from sb3_maddpg.training import train

pytestmark = pytest.mark.usefixtures("no_sumo_left")

FAST = {"tiny": {"learning_starts": 16, "batch_size": 16, "buffer_size": 1000, "env_kwargs": {"preset": "resco"}}}


@pytest.fixture
def conf(tmp_path: Path) -> Path:
    path = tmp_path / "fast.yml"
    path.write_text(yaml.safe_dump(FAST))
    return path


def _train_cli(conf: Path, out: str, *extra: str) -> int:
    return main(["train", "--scenario", "tiny", "-c", str(conf), "--timesteps", "30", "--out", out, "--no-progress", *extra])


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file() and p.name != ".lock"}


@pytest.mark.parametrize("out", ["", ".", "{cwd}"])
def test_the_current_folder_is_no_run_folder_and_nothing_there_is_deleted(
    tmp_path: Path, conf: Path, capsys, monkeypatch: pytest.MonkeyPatch, out: str
) -> None:
    work = tmp_path / "d"
    (work / "checkpoint" / "step-1").mkdir(parents=True)
    for name in ("best_model.zip", "validation.csv"):
        (work / name).write_text("mine")
    monkeypatch.chdir(work)
    before = _snapshot(work)
    assert _train_cli(conf, out.format(cwd=work)) == 2
    assert "is the current folder" in cli_error(capsys)
    assert _snapshot(work) == before and (work / "checkpoint" / "step-1").is_dir()


@pytest.mark.parametrize("config", [None, "hyperparameters"])
def test_files_that_are_not_a_run_are_never_deleted(tmp_path: Path, conf: Path, capsys, config: str | None) -> None:
    out = tmp_path / "mine"
    (out / "checkpoint" / "step-1").mkdir(parents=True)
    (out / "best_model.zip").write_text("mine")
    if config:  # a config.yml that is no run's: the user's own hyperparameter file
        (out / "config.yml").write_text(conf.read_text())
    before = _snapshot(out)
    assert _train_cli(conf, str(out)) == 2
    assert "no config.yml of a `sb3-maddpg train` run" in cli_error(capsys)
    assert _snapshot(out) == before
    assert _train_cli(conf, "..") == 2
    assert "a folder above this one" in cli_error(capsys)
    (tmp_path / "file").write_text("x")
    assert _train_cli(conf, str(tmp_path / "file")) == 2
    assert "is a file" in cli_error(capsys)


def test_a_finished_run_is_replaced_only_with_overwrite_and_only_once_the_new_model_is_saved(
    tmp_path: Path, conf: Path, capsys
) -> None:
    out = tmp_path / "run"
    assert _train_cli(conf, str(out)) == 0
    finished = _snapshot(out)
    assert _train_cli(conf, str(out), "--seed", "1") == 2
    assert "holds a finished run" in cli_error(capsys)
    # An overwrite that fails before it trains (the policy cannot be built: its activation is no function)
    # leaves the finished run as it was, and no stage behind.
    broken = tmp_path / "broken.yml"
    broken.write_text(yaml.safe_dump({"tiny": {**FAST["tiny"], "policy_kwargs": "dict(activation_fn=5)"}}))
    with pytest.raises(ValueError, match="the model cannot be built from these hyperparameters"):
        train("maddpg", "tiny", out, config_file=broken, timesteps=30, seed=1, overwrite=True, progress_bar=False)
    assert _snapshot(out) == finished and not (out / ".next-run").exists()
    assert _train_cli(conf, str(out), "--seed", "1", "--overwrite") == 0
    replaced = yaml.safe_load((out / "config.yml").read_text())
    assert replaced["seed"] == 1 and not (out / ".next-run").exists()
    assert _snapshot(out)["model.zip"] != finished["model.zip"]


def test_a_validated_best_model_counts_as_a_finished_run(tmp_path: Path, conf: Path, capsys) -> None:
    out = tmp_path / "run"
    assert _train_cli(conf, str(out)) == 0
    (out / "model.zip").rename(out / "best_model.zip")  # a run killed without checkpoints keeps its best model
    assert _train_cli(conf, str(out)) == 2
    assert "holds a finished run" in cli_error(capsys)


def test_an_overwrite_cut_while_it_replaced_the_files_is_finished_by_the_next_start(tmp_path: Path, conf: Path) -> None:
    out, other = tmp_path / "run", tmp_path / "other"
    assert _train_cli(conf, str(out)) == 0 and _train_cli(conf, str(other), "--seed", "1") == 0
    new = _snapshot(other)
    # The state a kill leaves in the middle of the replacement: the new run's files listed, its config
    # already moved up, the old model still in place.
    stage = out / ".next-run"
    shutil.copytree(other, stage)
    (stage / ".promoting").write_text("\n".join(p.name for p in stage.iterdir() if not p.name.startswith(".")))
    os.replace(stage / "config.yml", out / "config.yml")
    with RunFolder(out, overwrite=True).locked():
        pass
    assert {k: v for k, v in _snapshot(out).items() if not k.startswith("tensorboard")} == {
        k: v for k, v in new.items() if not k.startswith("tensorboard")
    }
    assert not (out / ".next-run").exists()


def test_an_interrupted_overwrite_keeps_the_finished_run_and_resumes_into_it(
    tmp_path: Path, conf: Path, capsys, monkeypatch: pytest.MonkeyPatch
) -> None:
    out = tmp_path / "run"
    assert _train_cli(conf, str(out)) == 0
    finished = _snapshot(out)
    cmd = [sys.executable, "-m", "sb3_maddpg.cli", "train", "--scenario", "tiny", "-c", str(conf), "--seed", "1"]
    cmd += ["--timesteps", "240", "--checkpoint-every", "60", "--out", str(out), "--overwrite", "--no-progress"]
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + 120
    while not list((out / ".next-run").glob("checkpoint/step-*/manifest.json")):
        assert proc.poll() is None and time.monotonic() < deadline, proc.stdout.read() if proc.poll() else "no checkpoint"
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    printed, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130 and f"sb3-maddpg train --resume {out}" in printed, printed
    assert _snapshot(out).items() >= finished.items()  # the finished run, untouched
    assert main(["evaluate", "--controller", str(out / "model.zip")]) == 0
    capsys.readouterr()
    monkeypatch.chdir(out)  # a run resumes in its own folder, also as the current one
    assert main(["train", "--resume", ".", "--no-progress"]) == 0, capsys.readouterr().err
    assert yaml.safe_load((out / "config.yml").read_text())["seed"] == 1 and not (out / ".next-run").exists()


def test_a_second_training_into_a_locked_folder_is_refused_naming_the_holder(tmp_path: Path, conf: Path) -> None:
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "sb3_maddpg.cli", "train", "--scenario", "tiny", "-c", str(conf), "--timesteps", "30"]
    with RunFolder(out).locked():  # this process trains there
        second = subprocess.run([*cmd, "--out", str(out), "--no-progress"], capture_output=True, text=True, timeout=120)
    assert second.returncode == 2 and "Traceback" not in second.stderr
    assert f"another training (pid {os.getpid()}) is writing into {out}" in second.stderr
    assert sorted(p.name for p in out.iterdir()) == [".lock"]  # the refused one wrote nothing


@pytest.mark.parametrize("damage", ["truncated", "edited", "no n_timesteps", "env_kwargs a list"])
def test_a_damaged_config_yml_is_a_one_line_error(tmp_path: Path, conf: Path, capsys, damage: str) -> None:
    out = tmp_path / "run"
    assert _train_cli(conf, str(out)) == 0
    path = out / "config.yml"
    text = path.read_text()
    if damage == "truncated":
        path.write_text(text[: text.index("env_kwargs:")])
    elif damage == "edited":
        path.write_text(text.replace("n_timesteps: 30", "n_timesteps: 60"))
    else:  # a config.yml from before the checksum, damaged
        run = yaml.safe_load(text)
        if damage == "no n_timesteps":
            del run["n_timesteps"]
        else:
            run["hyperparams"]["env_kwargs"] = ["preset", "resco"]
        path.write_text(yaml.safe_dump(run))
    assert main(["evaluate", "--controller", str(out / "model.zip")]) == 2
    line = cli_error(capsys)
    assert str(path) in line and "is damaged" in line
