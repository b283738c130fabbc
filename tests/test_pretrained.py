"""MADDPG's exported actors and the pretrained policies shipped with the package."""

from __future__ import annotations

import dataclasses
import importlib.metadata

import numpy as np
import pytest
import yaml

from sb3_maddpg.common.envs import CueMatchingEnv
from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.scenarios import catalogue, catalogue_settings
from sb3_maddpg.evaluation import evaluate
from sb3_maddpg.evaluation import pretrained as pretrained_module
from sb3_maddpg.evaluation.models import model_env_kwargs
from sb3_maddpg.maddpg import MADDPG
from sb3_maddpg.maddpg.actors import MADDPGActors
from sb3_maddpg.training import train

HETEROGENEOUS = dict(n_agents=3, n_actions=(2, 3, 4), n_distractors=(0, 2, 1))


@pytest.mark.parametrize("model_kwargs", [{}, dict(n_sub_policies=2)], ids=["plain", "ensemble"])
def test_actors_act_as_the_model(tmp_path, model_kwargs):
    env = CueMatchingEnv(**HETEROGENEOUS)
    model = MADDPG(env, seed=0, learning_starts=100, batch_size=32, **model_kwargs).learn(200)
    obs = np.stack([env.observation_space.sample() for _ in range(64)])
    expected = model.predict(obs, deterministic=True)[0]
    actors = MADDPGActors.from_model(model, {"note": "test"})
    np.testing.assert_array_equal(actors.predict(obs)[0], expected)
    path = actors.save(tmp_path / "actors.pt")
    loaded = MADDPGActors.load(path)
    np.testing.assert_array_equal(loaded.predict(obs)[0], expected)
    np.testing.assert_array_equal(loaded.predict(obs[0])[0], expected[0])
    assert loaded.metadata == {"note": "test"} and loaded.agent_layout == env.agent_layout
    # the actors alone are a fraction of the model file
    model.save(tmp_path / "model.zip")
    assert path.stat().st_size < (tmp_path / "model.zip").stat().st_size / 3
    loaded.check_env(env)
    with pytest.raises(ValueError, match="not this env's"):
        loaded.check_env(CueMatchingEnv(n_agents=2))


def test_damaged_actor_files(tmp_path):
    path = tmp_path / "actors.pt"
    path.write_bytes(b"not a tensor file")
    with pytest.raises(ValueError, match=r"actors\.pt is not a readable actors file"):
        MADDPGActors.load(path)
    import torch as th

    th.save({"format": "something else"}, path)
    with pytest.raises(ValueError, match=r"not an actors file written by MADDPGActors\.save"):
        MADDPGActors.load(path)


def test_exported_tiny_policy_plays_as_pretrained(tmp_path, monkeypatch, no_sumo_left):
    model_path = train("maddpg", "tiny", tmp_path / "run", timesteps=120, progress_bar=False)
    shipped = tmp_path / "pretrained"
    pretrained_module.export_pretrained({0: model_path}, "tiny", shipped, command="sb3-maddpg train --scenario tiny")
    monkeypatch.setattr(pretrained_module, "pretrained_dir", lambda: shipped)
    assert pretrained_module.available() == {"tiny": [0]}
    manifest = yaml.safe_load((shipped / "tiny" / "maddpg.yml").read_text())
    assert manifest["env_kwargs"] == {"preset": "resco"} and manifest["seeds"] == [0]
    from_model = evaluate(str(model_path), "tiny", seed=0)
    from_actors = evaluate("pretrained:maddpg", "tiny", seed=0)
    assert from_actors["controller"] == "pretrained:maddpg"
    for key in ("delay_mean", "queue_mean", "trips_completed"):
        assert from_actors[key] == from_model[key]
    # a seed that was not shipped plays the first shipped actors
    assert (
        evaluate("pretrained:maddpg", "tiny", seed=5)["delay_mean"] == evaluate(str(model_path), "tiny", seed=5)["delay_mean"]
    )
    # the run and the manifest record the catalogue's settings; if the catalogue's defaults change
    # later (here the episode's end), both still play the episode they were trained on
    tiny = catalogue()["tiny"]
    settings = catalogue_settings("tiny", "resco")
    assert manifest["scenario_settings"] == settings and settings["preset"] == "resco"
    assert manifest["scenario_settings"]["end"] == tiny.end
    fixed = evaluate("fixed", "tiny", seed=0)["trips_completed"]
    monkeypatch.setitem(catalogue(), "tiny", dataclasses.replace(tiny, end=tiny.begin + 100))
    for controller in (str(model_path), "pretrained:maddpg"):
        assert evaluate(controller, "tiny", seed=0)["trips_completed"] == from_model["trips_completed"]
    assert evaluate("fixed", "tiny", seed=0)["trips_completed"] < fixed  # the new default, for everything else
    # another scenario or another preset asked for: only the run's own env_kwargs carry over
    assert model_env_kwargs(model_path, "tiny", "resco") == settings
    assert model_env_kwargs(model_path, "cologne8") == {"preset": "resco"}
    assert model_env_kwargs(model_path, "tiny", "paper") == {"preset": "resco"}


def test_damaged_manifest_is_a_clear_error(tmp_path, monkeypatch):
    (tmp_path / "tiny").mkdir()
    (tmp_path / "tiny" / "maddpg.yml").write_text("seeds: [0\n")
    monkeypatch.setattr(pretrained_module, "pretrained_dir", lambda: tmp_path)
    with pytest.raises(ScenarioError, match=r"cannot read the pretrained policy's .*maddpg\.yml \((Scanner|Parser)Error\)"):
        pretrained_module.available()


def test_unknown_pretrained_controllers(no_sumo_left):
    with pytest.raises(ScenarioError, match=r"no pretrained maddpg policy for scenario 'tiny'.*sb3-maddpg train"):
        evaluate("pretrained:maddpg", "tiny")
    with pytest.raises(ScenarioError, match="unknown pretrained controller 'pretrained:ppo'"):
        evaluate("pretrained:ppo", "cologne8")


@pytest.mark.slow
@pytest.mark.parametrize("scenario", sorted(pretrained_module.available()))
def test_shipped_policies_reproduce_their_recorded_results(scenario, no_sumo_left):
    """The shipped actors give, seed by seed, the delays recorded when they were exported; every seed's file is there."""
    folder = pretrained_module.pretrained_dir() / scenario
    manifest = yaml.safe_load((folder / "maddpg.yml").read_text())
    assert sorted(manifest["delay_mean"]) == manifest["seeds"]
    assert sorted(p.name for p in folder.glob("maddpg_seed*.pt")) == [f"maddpg_seed{s}.pt" for s in manifest["seeds"]]
    recorded_with = manifest["versions"]["libsumo"]
    if importlib.metadata.version("libsumo") != recorded_with:
        pytest.skip(f"the delays were recorded with SUMO {recorded_with}; another SUMO simulates other traffic")
    for seed, recorded in manifest["delay_mean"].items():
        # without the emission device and the per-second queues, which change no vehicle's trip (an
        # ingolstadt21 episode: 13.7 s against 23.0 s)
        result = evaluate("pretrained:maddpg", scenario, seed=int(seed), emissions=False, queues=False)
        assert result["delay_mean"] == pytest.approx(recorded, abs=1e-6)
