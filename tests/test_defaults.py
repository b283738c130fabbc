"""The one default: configs/maddpg.yml's ``default`` entry, what it derives from a network (docs/defaults.md
says the same), and that it learns. Real SUMO, real trainings."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import TINY_NET, TINY_ROUTES
from stable_baselines3 import DQN

from sb3_maddpg.algos import default_config_file
from sb3_maddpg.common.agent_layout import AgentLayout
from sb3_maddpg.common.checks import ConfigError
from sb3_maddpg.compare import learner_config, resolve_settings
from sb3_maddpg.config import budgets_in_decisions, check_values, load_file
from sb3_maddpg.envs import episode_decisions, make_env
from sb3_maddpg.envs.network import Network
from sb3_maddpg.evaluation.runner import evaluate
from sb3_maddpg.maddpg import MADDPG
from sb3_maddpg.maddpg.maddpg import auto_train_freq
from sb3_maddpg.model_builder import build_model, run_hyperparams
from sb3_maddpg.training import train
from sb3_maddpg.training_env import make_training_venv

pytestmark = pytest.mark.usefixtures("no_sumo_left")


def default_model(scenario: str, tmp_path: Path) -> MADDPG:
    """MADDPG built from the ``default`` entry on a catalogue scenario, as ``train --config-key default`` builds it."""
    hyperparams, where = run_hyperparams(default_config_file("maddpg"), "default", scenario, MADDPG, None)
    venv = make_training_venv("maddpg", Network.of(scenario), hyperparams["env_kwargs"], 1, 0)
    try:
        return build_model(MADDPG, hyperparams, venv, 0, 0, tmp_path, where)
    finally:
        venv.close()


def read_features(model: MADDPG, agent: int) -> set[int]:
    """The joint-input features (observations, then one-hot actions) that agent's critic has weights on."""
    weight = model.policy.critic.input_layer.weight[agent]
    return set((weight.abs().sum(dim=1) > 0).nonzero().flatten().tolist())


def neighbourhood(layout: AgentLayout, agent: int) -> set[int]:
    """Its own observation and action, and its neighbours' observations and actions: what the docs say its critic reads."""
    offsets = np.cumsum([layout.obs_dim, *layout.n_actions])
    features = set(range(layout.obs_dim)[layout.obs_slices[agent]]) | set(range(offsets[agent], offsets[agent + 1]))
    for j in layout.neighbours[agent]:
        features |= set(range(layout.obs_dim)[layout.obs_slices[j]]) | set(range(offsets[j], offsets[j + 1]))
    return features


def test_grid4x4s_sixteen_alike_lights_share_one_actor_and_each_critic_reads_its_neighbourhood(tmp_path: Path) -> None:
    model = default_model("grid4x4", tmp_path)
    layout, actor = model.agent_layout, model.policy.actor
    assert layout.n_agents == 16 and len(set(zip(layout.obs_sizes, layout.n_actions, strict=True))) == 1
    assert actor.scores.weight.shape[0] == 1 and actor.net_index.tolist() == [0] * 16
    assert sorted(len(near) for near in layout.neighbours) == [2] * 4 + [3] * 8 + [4] * 4  # corners, edges, centre
    for agent in range(16):
        assert read_features(model, agent) == neighbourhood(layout, agent)
    assert not model.policy.own_action_head and model.policy.critic.head[-1].weight.shape[-1] == 1  # Q(x, a): one value
    assert model.train_freq.frequency == 4  # 16 lights: a gradient step every 4 decisions


def test_ingolstadt7s_unlike_lights_keep_their_own_actors_and_a_lone_light_reads_itself(tmp_path: Path) -> None:
    model = default_model("ingolstadt7", tmp_path)
    layout, actor = model.agent_layout, model.policy.actor
    shapes = list(zip(layout.obs_sizes, layout.n_actions, strict=True))
    assert actor.scores.weight.shape[0] == len(set(shapes)) == 7  # no two of its lights have the same lanes and phases
    for agent in range(layout.n_agents):
        assert read_features(model, agent) == neighbourhood(layout, agent)
    lone = [i for i, near in enumerate(layout.neighbours) if not near]
    assert lone and all(read_features(model, i) == neighbourhood(layout, i) for i in lone)  # its own observation and action
    assert model.policy.critic.head[-1].weight.shape[-1] == 1  # the own action is an input, as the others'
    assert model.train_freq.frequency == 4  # 7 lights


def test_the_default_holds_what_the_docs_say(tmp_path: Path) -> None:
    hyperparams, _ = run_hyperparams(default_config_file("maddpg"), "default", "cologne1", MADDPG, None)
    model = default_model("cologne1", tmp_path)
    assert model.exploration.initial_eps == 1.0 and model.exploration.final_eps == 0.0
    assert model.exploration.fraction == 0.8
    assert model.critic_update.loss == "huber" and model.actor_update.gradient == "expected"
    assert hyperparams["validation"] == {"seeds": [1000, 1001, 1002, 1003], "start": 3600, "every": 720}
    assert hyperparams["n_timesteps"] == 10800 == 30 * 360  # 30 episodes of an hour at 10 s decisions
    assert hyperparams["train_freq"] == "auto" and model.gradient_steps == 1
    assert model.train_freq.frequency == 1  # cologne1's one light: a step per decision


NETWORKS = ("cologne8", "grid4x4", "paper-standin")  # entries of networks (ingolstadt21's is still tuned, tiny's the tests')


@pytest.mark.parametrize("scenario", NETWORKS)
def test_a_networks_entry_holds_a_budget_and_env_settings_and_nothing_tuned(scenario: str) -> None:
    # What the docs' entries table says: these networks, which had tuned entries, train with the default itself.
    path = default_config_file("maddpg")
    entry = load_file(path)[f"sb3_maddpg/{scenario}-v0"]
    assert set(entry) <= {"n_timesteps", "policy", "env_kwargs"}
    # `train --scenario S` against the default under the entry's env settings (the episodes it counts)
    merged, _ = run_hyperparams(path, None, scenario, MADDPG, None)
    default, _ = run_hyperparams(path, "default", scenario, MADDPG, entry.get("env_kwargs"))
    assert {key for key in default.keys() | merged.keys() if default.get(key) != merged.get(key)} <= {"n_timesteps"}


def test_the_default_counts_its_budget_and_validations_in_the_networks_episodes() -> None:
    # 30 episodes, validated from the 10th every second one, whatever an episode's decisions (docs/defaults.md)
    assert episode_decisions("arterial4x4") == 720  # an hour at 5 s decisions
    hyperparams, _ = run_hyperparams(default_config_file("maddpg"), "default", "arterial4x4", MADDPG, None)
    assert hyperparams["n_timesteps"] == 30 * 720
    assert (hyperparams["validation"]["start"], hyperparams["validation"]["every"]) == (10 * 720, 2 * 720)
    # your own files: the paper preset's 1 s decisions over the window asked for
    own = Network(net_file=TINY_NET, route_files=(TINY_ROUTES,))
    hyperparams, _ = run_hyperparams(default_config_file("maddpg"), "default", own, MADDPG, {"begin": 0, "end": 600})
    assert hyperparams["n_timesteps"] == 30 * 600 and hyperparams["validation"]["start"] == 10 * 600
    # compare trains every learner on MADDPG's budget, and each baseline's own default counts the same episodes
    settings = resolve_settings("arterial4x4", ["fixed", "idqn", "ddpg", "maddpg"], [0], None, config_key="default")
    assert settings["timesteps"] == 30 * 720
    assert [learner_config(algo, "arterial4x4", "default")["n_timesteps"] for algo in ("idqn", "ddpg", "dqn")] == [21600] * 3
    with pytest.raises(ConfigError, match=r"x \[default\]: n_timesteps \[2000000000, 'episode'\] is 1.44e\+12 network"):
        budgets_in_decisions({"n_timesteps": [2 * 10**9, "episode"]}, 720, "x [default]")


def test_train_freq_auto_takes_a_gradient_step_per_two_lights_and_keeps_it_when_saved(tmp_path: Path) -> None:
    assert [auto_train_freq(n) for n in (1, 2, 3, 4, 5, 6, 7, 8, 16, 21)] == [1, 1, 2, 2, 3, 3, 4, 4, 4, 4]
    env = make_env("tiny", preset="resco")
    try:
        model = MADDPG(env, train_freq="auto", learning_starts=10, seed=0)
        assert model.train_freq.frequency == 2  # tiny's 4 lights
        model.learn(40)
        assert model._n_updates == (40 - 10) // 2
        model.save(tmp_path / "auto.zip")
        assert MADDPG.load(tmp_path / "auto.zip", env=env).train_freq.frequency == 2
    finally:
        env.close()
    with pytest.raises(ConfigError, match=r"train_freq 'auto' is MADDPG's .*give DQN a whole number"):
        check_values({"train_freq": "auto"}, DQN, "idqn.yml [x]")


def test_a_short_training_on_tiny_with_the_default_beats_random_control_on_unseen_seeds(tmp_path: Path) -> None:
    # The default entry (no tiny entry) with its own budget, 30 of tiny's episodes, without its validation,
    # which would play 44 tiny episodes and changes nothing in the training: model.zip is the default's final
    # policy either way.
    data = yaml.safe_load(default_config_file("maddpg").read_text())
    data["default"]["validation"] = None
    config = tmp_path / "maddpg.yml"
    config.write_text(yaml.safe_dump(data))
    said: list[str] = []
    run = tmp_path / "run"
    model = train(
        "maddpg",
        "tiny",
        run,
        config_file=config,
        config_key="default",
        progress_bar=False,
        announce=said.append,
    )
    assert "900 decisions, torch on" in said[0] and not (run / "validation.csv").exists()
    seeds = (7001, 7002)  # neither a training episode's nor a validation seed
    learned = np.mean([evaluate(str(model), "tiny", seed=s)["delay_mean"] for s in seeds])
    random = np.mean([evaluate("random", "tiny", seed=s)["delay_mean"] for s in seeds])
    assert learned < random, (learned, random)
