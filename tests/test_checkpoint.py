"""Checkpoints and resuming: a killed `sb3-maddpg train` goes on to its total, with a continuous learning curve."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import pytest
import torch as th
import yaml
from conftest import Interrupted, tiny_files
from stable_baselines3.common.monitor import load_results

from sb3_maddpg import checkpoint
from sb3_maddpg.algos import ALGOS, algo_spec
from sb3_maddpg.cli import main
from sb3_maddpg.training import train

pytestmark = pytest.mark.usefixtures("no_sumo_left")

EPISODE = 30  # decisions per episode of the tiny scenario with the resco preset
TINY_LIGHTS = 4
JOINT_ENV_LEARNERS = ("maddpg", "dqn")  # one SB3 timestep per decision; the others one per light
CONFIG = {"learning_starts": 32, "batch_size": 32, "buffer_size": 2000, "env_kwargs": {"preset": "resco"}}


@pytest.fixture
def conf(tmp_path: Path) -> Path:
    """A fast hyperparameter file for every learner on tiny (learning from the second episode on)."""
    path = tmp_path / "fast.yml"
    path.write_text(yaml.safe_dump({"tiny": CONFIG}))
    return path


def interrupted_run(
    out: Path, conf: Path, monkeypatch: pytest.MonkeyPatch, timesteps: int = 5 * EPISODE, every: int = EPISODE
) -> Path:
    """A MADDPG run stopped right after its first checkpoint."""
    save = checkpoint.save_checkpoint

    def save_then_stop(*args, **kw):
        save(*args, **kw)
        raise Interrupted

    with monkeypatch.context() as patch:
        patch.setattr(checkpoint, "save_checkpoint", save_then_stop)
        with pytest.raises(Interrupted):
            train("maddpg", "tiny", out, config_file=conf, timesteps=timesteps, checkpoint_every=every, progress_bar=False)
    return out


def curve(out: Path) -> list[dict[str, str]]:
    with (out / "learning_curve.csv").open(newline="") as file:
        return list(csv.DictReader(file))


def without_time(rows: list[dict[str, str]]) -> list[dict[str, str]]:
    return [{k: v for k, v in row.items() if k != "time_s"} for row in rows]


def complete_rows(out: Path) -> int:
    """Rows of the learning curve written in full so far."""
    try:
        return max((out / "learning_curve.csv").read_text().count("\n") - 1, 0)
    except OSError:
        return 0


def newest_manifest(out: Path) -> dict | None:
    manifests = []
    for path in (out / "checkpoint").glob("step-*/manifest.json"):
        try:
            manifests.append(json.loads(path.read_text()))
        except OSError:  # deleted by the next checkpoint meanwhile
            continue
    return max(manifests, key=lambda m: m["step"], default=None)


def session_processes(sid: int) -> list[int]:
    """Processes of a session (the killed training and whatever it started), from /proc."""
    found = []
    for proc in Path("/proc").iterdir():
        try:
            stat = (proc / "stat").read_text() if proc.name.isdigit() else ""
        except OSError:
            continue
        if stat and int(stat[stat.rindex(")") + 2 :].split()[3]) == sid:
            found.append(int(proc.name))
    return found


def kill_after_a_checkpoint(
    out: Path, algo: str, conf: Path, timesteps: int, every: int, network: Sequence[str] = ("--scenario", "tiny")
) -> dict:
    """Start `sb3-maddpg train` and SIGKILL it once it trained past a complete checkpoint; return its manifest."""
    cmd = [sys.executable, "-m", "sb3_maddpg.cli", "train", "--algo", algo, *network, "-c", str(conf)]
    cmd += ["--timesteps", str(timesteps), "--checkpoint-every", str(every), "--out", str(out), "--no-progress"]
    log = out.parent / f"{out.name}.log"
    with log.open("w") as output:
        proc = subprocess.Popen(
            cmd, stdout=output, stderr=subprocess.STDOUT, env={**os.environ, "OMP_NUM_THREADS": "1"}, start_new_session=True
        )
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            assert proc.poll() is None, f"the training ended before it could be killed:\n{log.read_text()}"
            manifest = newest_manifest(out)
            if manifest is not None and complete_rows(out) > manifest["episodes"]:
                os.kill(proc.pid, signal.SIGKILL)  # the trainer alone, as the OOM killer would
                proc.wait()
                break
            time.sleep(0.02)
        else:
            pytest.fail(f"no checkpoint within 120 s:\n{log.read_text()}")
        for _ in range(100):  # what the trainer started goes with it
            if not session_processes(proc.pid):
                break
            time.sleep(0.05)
        assert not session_processes(proc.pid), "the killed training left processes behind"
    finally:
        if proc.poll() is None or session_processes(proc.pid):
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    return manifest


@pytest.mark.parametrize("algo", ALGOS)
def test_killed_training_resumes_to_exactly_its_total_with_a_continuous_curve(
    tmp_path: Path, conf: Path, algo: str, one_thread: None, capsys
) -> None:
    total, every = 10 * EPISODE, 2 * EPISODE
    out = tmp_path / "run"
    kill_after_a_checkpoint(out, algo, conf, total, every)
    before = curve(out)
    manifest = newest_manifest(out)
    assert manifest is not None and len(before) > manifest["episodes"] >= 2
    # A kill during a checkpoint's write leaves a folder without manifest: resuming skips it.
    partial = out / "checkpoint" / "step-999999999"
    partial.mkdir()
    (partial / "model.zip").write_bytes(b"PK\x03\x04 half a model")

    assert main(["train", "--resume", str(out), "--no-progress"]) == 0, capsys.readouterr().err
    model = algo_spec(algo).load_class().load(out / "model.zip", device="cpu")
    assert model.num_timesteps == total * (1 if algo in JOINT_ENV_LEARNERS else TINY_LIGHTS)
    rows = curve(out)
    assert [int(r["episode"]) for r in rows] == list(range(1, total // EPISODE + 1))
    assert [int(r["timesteps"]) for r in rows] == [EPISODE * int(r["episode"]) for r in rows]
    kept = manifest["episodes"]
    assert rows[:kept] == before[:kept]  # the curve up to the checkpoint, as the killed run wrote it
    assert not (out / "checkpoint").exists()  # a finished run keeps no checkpoints
    # SB3's Monitor file holds the same episodes: written again from the restored curve, then appended to.
    monitor = load_results(str(out))
    assert list(monitor["l"]) == [int(r["length"]) for r in rows]
    assert list(monitor["r"]) == pytest.approx([float(r["reward"]) for r in rows], rel=1e-5)
    assert list(monitor["teleports"]) == [int(r["teleports"]) for r in rows]

    # The checkpoint fell on an episode end, and the joint envs' seed streams were restored: the
    # resumed run retraces the uninterrupted one (the shared baselines' SuperSuit envs play new traffic).
    if algo in JOINT_ENV_LEARNERS:
        ref = train(algo, "tiny", tmp_path / "ref", config_file=conf, timesteps=total, progress_bar=False)
        assert without_time(rows) == without_time(curve(tmp_path / "ref"))
        reference = algo_spec(algo).load_class().load(ref, device="cpu").policy.state_dict()
        for name, value in model.policy.state_dict().items():
            assert th.equal(value, reference[name]), name


def test_resumed_parallel_simulations_retrace_the_uninterrupted_run(
    tmp_path: Path, conf: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """n_envs=2 (one SUMO per SubprocVecEnv worker): each worker's episode-seed stream is restored."""
    parallel = tmp_path / "parallel.yml"
    parallel.write_text(yaml.safe_dump({"tiny": {**CONFIG, "n_envs": 2}}))
    # 2 envs x 3 episodes; a checkpoint at 60 decisions, where both envs end an episode
    out = interrupted_run(tmp_path / "run", parallel, monkeypatch, timesteps=6 * EPISODE, every=2 * EPISODE)
    train("maddpg", "tiny", out, resume=True, progress_bar=False)
    train("maddpg", "tiny", tmp_path / "ref", config_file=parallel, timesteps=6 * EPISODE, progress_bar=False)
    assert [int(r["episode"]) for r in curve(out)] == [1, 2, 3, 4, 5, 6]
    assert without_time(curve(out)) == without_time(curve(tmp_path / "ref"))


def test_resumed_policy_ensembles_keep_their_running_sub_policies(
    tmp_path: Path, conf: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """K = 2 sub-policies (eq. 7): a checkpoint saves those of the running episode (MADDPG.get_sub_policies) and the
    resumed run puts them back (set_sub_policies) instead of drawing new ones: it retraces the uninterrupted run."""
    ensembles = tmp_path / "ensembles.yml"
    ensembles.write_text(yaml.safe_dump({"tiny": {**CONFIG, "n_sub_policies": 2}}))
    out = interrupted_run(tmp_path / "run", ensembles, monkeypatch, timesteps=4 * EPISODE, every=EPISODE)
    train("maddpg", "tiny", out, resume=True, progress_bar=False)
    train("maddpg", "tiny", tmp_path / "ref", config_file=ensembles, timesteps=4 * EPISODE, progress_bar=False)
    assert without_time(curve(out)) == without_time(curve(tmp_path / "ref"))


@pytest.mark.parametrize("name", ["model.zip", "replay_buffer.pkl", "state.pkl", "learning_curve.csv"])
def test_truncated_checkpoint_file_is_a_one_line_error_naming_it(
    tmp_path: Path, conf: Path, monkeypatch: pytest.MonkeyPatch, capsys, name: str
) -> None:
    out = interrupted_run(tmp_path / "run", conf, monkeypatch)
    (path,) = (out / "checkpoint").glob(f"step-*/{name}")
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    capsys.readouterr()
    assert main(["train", "--resume", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert str(path) in err and "truncated or corrupt" in err


def train_error(capsys: pytest.CaptureFixture, *argv: str) -> str:
    """The one-line error of a `sb3-maddpg train` that must fail with exit status 2."""
    capsys.readouterr()
    assert main(["train", *argv, "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    return err


def test_nothing_to_resume_is_a_one_line_error(tmp_path: Path, conf: Path, monkeypatch: pytest.MonkeyPatch, capsys) -> None:
    def error(*argv: str) -> str:
        return train_error(capsys, *argv)

    assert "no config.yml" in error("--resume", str(tmp_path / "nowhere"))
    finished = tmp_path / "finished"
    train("maddpg", "tiny", finished, config_file=conf, timesteps=EPISODE, checkpoint_every=EPISODE, progress_bar=False)
    assert "no complete checkpoint" in error("--resume", str(finished))
    out = interrupted_run(tmp_path / "run", conf, monkeypatch)
    (manifest,) = (out / "checkpoint").glob("step-*/manifest.json")
    manifest.unlink()  # the kill came before the manifest: the checkpoint is incomplete
    assert "no complete checkpoint" in error("--resume", str(out))
    assert main(["train", "--scenario", "tiny", "-c", str(conf), "--timesteps", "30", "--out", str(out), "--no-progress"]) == 0
    assert not (out / "checkpoint").exists()  # a new run clears what the old one left
    assert "give --scenario NAME (or --net-file F --route-file F, or --sumocfg F) and --out FOLDER" in error()


def test_resume_refuses_other_settings_and_a_new_run_keeps_the_checkpoint(
    tmp_path: Path, conf: Path, monkeypatch: pytest.MonkeyPatch, capsys
) -> None:
    out = interrupted_run(tmp_path / "run", conf, monkeypatch)

    def error(*argv: str) -> str:
        return train_error(capsys, *argv)

    assert "has seed 0, not 1" in error("--resume", str(out), "--seed", "1")
    assert "has algo 'maddpg', not 'idqn'" in error("--resume", str(out), "--algo", "idqn")
    assert "has scenario 'tiny', not 'cologne1'" in error("--resume", str(out), "--scenario", "cologne1")
    assert "has n_timesteps 150, not 300" in error("--resume", str(out), "--timesteps", "300")
    assert "--resume" in error("--scenario", "tiny", "-c", str(conf), "--out", str(out))  # would overwrite the run
    assert checkpoint.latest_checkpoint(out / "checkpoint") is not None


def test_killed_training_on_own_files_resumes_on_the_recorded_network(tmp_path: Path, one_thread: None, capsys) -> None:
    net, routes = tiny_files(tmp_path, name="mine")
    conf = tmp_path / "own.yml"
    conf.write_text(yaml.safe_dump({"default": CONFIG}))  # own files get the `default` entry
    out, total = tmp_path / "run", 10 * EPISODE
    own = ("--net-file", str(net), "--route-file", str(routes), "--end", "300")  # the demand's window (default: 1 h)
    kill_after_a_checkpoint(out, "maddpg", conf, total, 2 * EPISODE, own)
    assert main(["train", "--resume", str(out), "--no-progress"]) == 0, capsys.readouterr().err
    assert checkpoint_free_model_steps(out) == total
    run = yaml.safe_load((out / "config.yml").read_text())
    assert run["scenario"] is None and [f["path"] for f in run["network"]["files"]] == [str(net), str(routes)]


def checkpoint_free_model_steps(out: Path) -> int:
    """The finished run's timesteps (its checkpoints removed, as a finished run leaves it)."""
    assert not (out / "checkpoint").exists()
    return algo_spec("maddpg").load_class().load(out / "model.zip", device="cpu").num_timesteps
