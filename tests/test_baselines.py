"""The SB3 baselines on the real SUMO: centralized DQN, shared independent DQN and DDPG train, load and evaluate."""

from __future__ import annotations

import csv
import math
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from sb3_maddpg.algos import default_config_file
from sb3_maddpg.baselines import JointDiscreteAction, PhaseDDPG, SharedAgentPredictor
from sb3_maddpg.cli import main
from sb3_maddpg.evaluation import evaluate
from sb3_maddpg.evaluation.models import load_model
from sb3_maddpg.training import train
from tests.conftest import COLOGNE8_BEGIN

pytestmark = pytest.mark.usefixtures("no_sumo_left")

COLOGNE8_PHASES = (4, 2, 3, 4, 3, 2, 3, 4)


def write_yaml(path: Path, data: dict) -> Path:
    path.write_text(yaml.safe_dump(data))
    return path


def curve(run: Path) -> list[dict[str, str]]:
    return list(csv.DictReader((run / "learning_curve.csv").open()))


def test_joint_action_wrapper_round_trips_every_joint_action_of_a_heterogeneous_network(open_env) -> None:
    env = open_env("cologne8")
    wrapper = JointDiscreteAction(env)
    assert wrapper.nvec == COLOGNE8_PHASES
    assert wrapper.action_space.n == math.prod(COLOGNE8_PHASES) == 6_912
    phases = np.array([wrapper.action(k) for k in range(wrapper.action_space.n)])
    assert all(env.action_space.contains(p) for p in phases)
    assert len({tuple(p) for p in phases}) == wrapper.action_space.n  # a bijection onto the joint phases
    assert [wrapper.reverse_action(p) for p in phases] == list(range(wrapper.action_space.n))
    np.testing.assert_array_equal(wrapper.action(0), np.zeros(8))
    np.testing.assert_array_equal(wrapper.action(wrapper.action_space.n - 1), np.array(COLOGNE8_PHASES) - 1)
    np.testing.assert_array_equal(wrapper.action(3), [0, 0, 0, 0, 0, 0, 0, 3])  # the last light is the fastest digit


def test_too_large_joint_action_space_is_a_one_line_error_before_any_training(tmp_path: Path, capsys) -> None:
    start = time.perf_counter()
    assert main(["train", "--algo", "dqn", "--scenario", "grid4x4", "--out", str(tmp_path / "run"), "--no-progress"]) == 2
    assert time.perf_counter() - start < 20
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert "281,474,976,710,656" in err and "--algo idqn" in err  # 8^16 joint phase choices
    assert not (tmp_path / "run").exists()


def test_joint_action_limit_is_a_parameter(open_env) -> None:
    with pytest.raises(ValueError, match=r"have 16 \(above 15\): use --algo idqn"):
        JointDiscreteAction(open_env("tiny"), max_actions=15)


@pytest.mark.parametrize("algo", ["dqn", "idqn", "ddpg"])
def test_shipped_config_trains_on_tiny_and_the_model_evaluates(tmp_path: Path, algo: str) -> None:
    """150 decisions: 5 episodes of 30 at 10 s, past learning_starts (100 decisions) of every shipped tiny entry."""
    model_path = train(algo, "tiny", tmp_path, timesteps=150, seed=0, progress_bar=False)
    run = yaml.safe_load((tmp_path / "config.yml").read_text())
    assert run["algo"] == algo and run["hyperparams"]["env_kwargs"] == {"preset": "resco"}
    rows = curve(tmp_path)
    # One row per network episode (not per light), its team reward, timesteps counting network decisions.
    assert [int(r["episode"]) for r in rows] == [1, 2, 3, 4, 5]
    assert [int(r["timesteps"]) for r in rows] == [30, 60, 90, 120, 150]
    assert all(int(r["length"]) == 30 and float(r["reward"]) < 0 for r in rows)
    result = evaluate(str(model_path), "tiny", seed=3)
    assert result["trips_completed"] > 0
    assert all(math.isfinite(result[k]) for k in ("delay_mean", "queue_mean", "duration_mean", "waiting_mean"))


def test_shared_vec_env_reports_the_joint_envs_team_episode_once_per_network(open_env) -> None:
    """Seeded like the joint env and played with the same phases, the per-light vec env ends with the same team reward."""
    from sb3_maddpg.baselines import make_shared_vec_env

    phases = np.array([1, 0, 1, 0])
    venv = make_shared_vec_env("tiny", {"preset": "resco"}, n_envs=1, seed=7)
    try:
        assert venv.num_envs == 4
        venv.reset()
        episodes, summed = [], 0.0
        for _ in range(30):
            _, rewards, dones, infos = venv.step(phases)
            summed += float(rewards.sum())
            episodes += [(i, info["episode"]) for i, info in enumerate(infos) if "episode" in info]
        assert dones.all() and all(info["TimeLimit.truncated"] for info in infos)
    finally:
        venv.close()
    assert [(i, e["l"]) for i, e in episodes] == [(0, 30)]
    assert episodes[0][1]["r"] == pytest.approx(summed, rel=1e-5)

    env = open_env("tiny", preset="resco")
    env.reset(seed=7)
    joint = sum(env.step(phases)[1] for _ in range(30))
    assert summed == pytest.approx(joint, rel=1e-4)


@pytest.mark.parametrize("algo", ["idqn", "ddpg"])
def test_shared_baselines_on_a_heterogeneous_network_choose_valid_phases(tmp_path: Path, algo: str, open_env) -> None:
    """cologne8 (4, 2, 3, 4, 3, 2, 3, 4 phases; 9-23 observation values), 5 minutes: padded spaces in, valid phases out."""
    entry = {"learning_starts": 32, "batch_size": 16, "env_kwargs": {"end": COLOGNE8_BEGIN + 300}}
    conf = write_yaml(tmp_path / "c.yml", {"cologne8": entry})
    model_path = train(algo, "cologne8", tmp_path / "run", config_file=conf, timesteps=60, progress_bar=False)
    assert len(curve(tmp_path / "run")) == 2
    result = evaluate(str(model_path), "cologne8", seed=1)  # the env raises on any invalid phase
    assert result["trips_completed"] > 0 and math.isfinite(result["delay_mean"])

    env = open_env("cologne8", end=COLOGNE8_BEGIN + 300)
    predictor = load_model(model_path, env)
    assert isinstance(predictor, SharedAgentPredictor)
    assert predictor.obs_size == 23 and predictor.valid.sum(axis=1).tolist() == list(COLOGNE8_PHASES)
    # Make the padded phase 3 the model's favourite: lights without it must still pick a phase they have.
    if algo == "idqn":
        predictor.model.q_net.q_net[-1].bias.data[3] = 1e6
    else:
        predictor.model.actor.mu[-2].bias.data[3] = 1e6  # before the tanh
    obs = np.random.default_rng(0).uniform(size=(64, env.observation_space.shape[0])).astype(np.float32)
    actions, _ = predictor.predict(obs)
    assert actions.shape == (64, 8)
    assert (actions < np.array(COLOGNE8_PHASES)).all()
    np.testing.assert_array_equal(actions[:, np.array(COLOGNE8_PHASES) == 4], 3)


def test_shared_baseline_runs_one_process_per_network_copy(tmp_path: Path) -> None:
    """n_envs > 1: SuperSuit runs each copy of the network (one libsumo simulation) in a process of its own."""
    conf = write_yaml(tmp_path / "c.yml", {"tiny": {"n_envs": 2, "learning_starts": 64, "env_kwargs": {"preset": "resco"}}})
    train("idqn", "tiny", tmp_path / "run", config_file=conf, timesteps=120, progress_bar=False)
    rows = curve(tmp_path / "run")
    assert len(rows) == 4  # 2 copies x 2 episodes of 30 decisions
    assert int(rows[-1]["timesteps"]) == 120
    assert len({r["reward"] for r in rows[:2]}) == 2  # the copies run different seeds


def test_model_of_another_network_is_refused(tmp_path: Path, capsys) -> None:
    conf = write_yaml(tmp_path / "c.yml", {"tiny": {"env_kwargs": {"preset": "resco"}}})
    model_path = train("idqn", "tiny", tmp_path / "run", config_file=conf, timesteps=30, progress_bar=False)
    assert main(["evaluate", "--scenario", "cologne3", "--controller", str(model_path), "--end", "25500"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "trained on another network" in err


@pytest.mark.parametrize("algo", ["dqn", "idqn", "ddpg"])
def test_shipped_configs_resolve_for_every_entry(algo: str) -> None:
    from sb3_maddpg import config as cfg
    from sb3_maddpg.algos import algo_spec

    data = cfg.load_file(default_config_file(algo))
    assert {"default", "sb3_maddpg/tiny-v0", "sb3_maddpg/cologne8-v0"} <= set(data)
    for key in data:
        cfg.resolve(data, key, algo_spec(algo).load_class())


def test_ddpg_has_maddpgs_architecture_and_gaussian_exploration(open_env) -> None:
    from sb3_maddpg.baselines import make_shared_vec_env

    venv = make_shared_vec_env("tiny", {"preset": "resco"}, n_envs=1, seed=0, phase_scores=True)
    try:
        model = PhaseDDPG("MlpPolicy", venv, noise_std=0.2)
    finally:
        venv.close()
    layers = [m for m in model.actor.mu if hasattr(m, "out_features")]
    assert [m.out_features for m in layers] == [64, 64, 2]
    assert type(model.actor.mu[1]).__name__ == "LeakyReLU"
    np.testing.assert_allclose(model.action_noise._sigma, [0.2, 0.2])
