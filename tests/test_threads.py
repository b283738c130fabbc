"""The package picks torch's threads itself (from the cores left free), and the count changes no result."""

from __future__ import annotations

import warnings

import pytest
import torch as th
import yaml
from conftest import killed_at_the_second_checkpoint

from sb3_maddpg.common import threads as threads_module
from sb3_maddpg.common.threads import apply_threads, free_threads, usable_cores, use_free_cores
from sb3_maddpg.config import ConfigError
from sb3_maddpg.envs.network import Network
from sb3_maddpg.maddpg import MADDPG
from sb3_maddpg.training import train
from sb3_maddpg.training_env import make_training_venv


def test_free_threads_share_the_cores_that_other_work_leaves():
    cores = usable_cores()
    assert free_threads(others=0.0) == cores
    assert free_threads(others=float(cores)) == 1  # a busy machine: one thread, never none
    assert free_threads(others=cores + 5.0) == 1
    assert free_threads(processes=cores, others=0.0) == 1
    assert free_threads(processes=2, others=0.0) == max(1, cores // 2)
    with pytest.raises(ValueError, match="processes must be >= 1"):
        free_threads(processes=0)


def test_omp_num_threads_wins_over_the_free_cores(monkeypatch, restore_threads):
    monkeypatch.setenv("OMP_NUM_THREADS", "1")
    assert use_free_cores() == 1 and th.get_num_threads() == 1
    assert apply_threads("auto") == 1
    monkeypatch.delenv("OMP_NUM_THREADS")
    assert 1 <= apply_threads("auto") <= usable_cores()
    assert apply_threads(2) == 2 and th.get_num_threads() == 2
    th.set_num_threads(1)
    assert apply_threads(None) == 1 and th.get_num_threads() == 1  # None leaves torch as it is
    for bad in (0, -1, "two", 1.5, True):
        with pytest.raises(ValueError, match="threads must be"):
            apply_threads(bad)


def test_a_run_records_its_thread_count_and_its_resume_takes_it_again(tmp_path, restore_threads, monkeypatch):
    """A thread count can change a result's last bits: a run keeps the one it started on, also when resumed
    on a machine whose free cores say otherwise."""
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    out = tmp_path / "run"
    with killed_at_the_second_checkpoint(monkeypatch):
        train("maddpg", "tiny", out, timesteps=120, checkpoint_every=30, threads=2, progress_bar=False)
    assert yaml.safe_load((out / "config.yml").read_text())["threads"] == 2
    th.set_num_threads(1)
    monkeypatch.setattr(threads_module, "free_threads", lambda *args, **kwargs: 1)  # a busy machine now
    announced: list[str] = []
    train("maddpg", "tiny", out, resume=True, progress_bar=False, announce=announced.append)
    assert th.get_num_threads() == 2 and "torch on 2 threads" in announced[0]


def test_training_sets_the_threads_it_is_given(tmp_path, restore_threads, monkeypatch):
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    train("maddpg", "tiny", tmp_path / "run", timesteps=40, threads=1, progress_bar=False)
    assert th.get_num_threads() == 1


def test_more_simulations_than_cores_warn_with_the_core_count(restore_threads):
    cores = usable_cores()
    with pytest.warns(UserWarning, match=f"n_envs {cores + 1} runs more simulations than this machine's {cores} cores"):
        venv = make_training_venv("maddpg", Network.of("tiny"), {}, cores + 1, 0)
    venv.close()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        make_training_venv("maddpg", Network.of("tiny"), {}, 1, 0).close()


@pytest.mark.skipif(th.cuda.is_available(), reason="this machine has CUDA")
def test_a_cuda_device_without_cuda_is_a_one_line_error(tmp_path):
    with pytest.raises(ConfigError, match=r"device must be cpu or auto: this machine has no CUDA .*got 'cuda'"):
        train("maddpg", "tiny", tmp_path / "run", timesteps=40, device="cuda", progress_bar=False)
    assert not (tmp_path / "run").exists()
    config = tmp_path / "maddpg.yml"
    config.write_text("tiny:\n  n_timesteps: 40\n  device: cuda:1\n")
    with pytest.raises(ConfigError, match=r"\[tiny\]: device must be cpu or auto"):
        train("maddpg", "tiny", tmp_path / "run", config_file=config, progress_bar=False)
    config.write_text("tiny:\n  n_timesteps: 40\n  device: gpu\n")
    with pytest.raises(ConfigError, match=r"device must be auto, cpu, cuda or cuda:N, got 'gpu'"):
        train("maddpg", "tiny", tmp_path / "run", config_file=config, progress_bar=False)
    assert not (tmp_path / "run").exists()


def test_the_device_is_recorded_beside_the_hyperparameters(tmp_path):
    """A resources setting: recorded in config.yml, but not a hyperparameter (compare does not match runs on it)."""
    model = train("maddpg", "tiny", tmp_path / "run", timesteps=40, device="cpu", progress_bar=False)
    run = yaml.safe_load((model.parent / "config.yml").read_text())
    assert run["device"] == "cpu" and "device" not in run["hyperparams"]
    assert MADDPG.load(model).device.type == "cpu"
    with pytest.raises(ValueError, match="threads must be 'auto', a whole number >= 1 or None, got 0"):
        train("maddpg", "tiny", tmp_path / "other", timesteps=40, threads=0, progress_bar=False)
    assert not (tmp_path / "other").exists()


@pytest.mark.usefixtures("auto_threads_on_an_idle_machine")
def test_a_run_leaves_a_core_to_a_validation_while_it_plays_beside_it(tmp_path, monkeypatch):
    """Torch's threads spin while one of them waits for its core: while a validation plays in a process beside
    the training, torch takes one thread less; before and after it, all the free cores (the recorded count)."""
    import conftest

    from sb3_maddpg import validation

    monkeypatch.setattr(validation, "_play_in_worker", conftest.play_slowly_in_worker)  # 3 s: episodes go on meanwhile
    config = tmp_path / "maddpg.yml"
    config.write_text("tiny:\n  validation: {seeds: [100], start: 30, every: 1000}\n")
    counts: list[int] = []
    set_num_threads = th.set_num_threads
    monkeypatch.setattr(th, "set_num_threads", lambda n: (counts.append(n), set_num_threads(n)))
    cores = usable_cores()
    train("maddpg", "tiny", tmp_path / "run", config_file=config, timesteps=300, progress_bar=False)
    assert yaml.safe_load((tmp_path / "run" / "config.yml").read_text())["threads"] == cores
    if cores > 1:
        assert set(counts) == {cores, cores - 1} and counts[-2:] == [cores - 1, cores]  # one less during the validation
    assert th.get_num_threads() == cores


@pytest.mark.usefixtures("auto_threads_on_an_idle_machine")
def test_a_baseline_leaves_a_core_to_its_validations_for_the_whole_run(tmp_path):
    """SB3's learners are not checked to give the same bits on any thread count: their count stays as chosen,
    one core less than the free ones when their validations play beside them."""
    config = tmp_path / "idqn.yml"
    config.write_text("tiny:\n  learning_starts: 10\n  validation: {seeds: [100], start: 30, every: 1000}\n")
    train("idqn", "tiny", tmp_path / "run", config_file=config, timesteps=60, progress_bar=False)
    assert yaml.safe_load((tmp_path / "run" / "config.yml").read_text())["threads"] == max(1, usable_cores() - 1)
