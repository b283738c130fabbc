"""MADDPG with real SB3 training on the cue-matching game (no SUMO)."""

import dataclasses
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import torch as th
from stable_baselines3.common.callbacks import CheckpointCallback, EvalCallback
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.logger import configure
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

from sb3_maddpg.common.envs import CueMatchingEnv
from sb3_maddpg.common.torch_layers import StackedBatchNorm
from sb3_maddpg.maddpg import MADDPG, ActorUpdate, CriticUpdate, Exploration, MlpPolicy
from sb3_maddpg.maddpg.actors import MADDPGActors

FAST = dict(learning_starts=200, batch_size=64)
HETEROGENEOUS = dict(n_agents=3, n_actions=(2, 3, 4), n_distractors=(0, 2, 1))
CHAIN = ((1,), (0, 2), (1, 3), (2,))  # four agents in a row
SHARED_MEAN_FIELD = dict(policy_kwargs=dict(share_actor=True, share_critic=True, critic_input="mean-field"))


def _make_env(**kwargs) -> CueMatchingEnv:
    return CueMatchingEnv(**kwargs)


@pytest.mark.parametrize(
    "env_kwargs, model_kwargs",
    [
        (dict(n_agents=4, n_actions=4, n_distractors=2), {}),
        (HETEROGENEOUS, {}),
        (dict(n_agents=3, n_actions=4), dict(policy_kwargs=dict(share_critic=True))),
        (dict(n_agents=3), dict(n_sub_policies=2)),
        (dict(n_agents=3, n_actions=3), dict(critic_update=dict(loss="huber"))),
        (dict(n_agents=4, neighbours=CHAIN), dict(policy_kwargs=dict(critic_input="neighbours"))),
        (dict(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1, neighbours=CHAIN), SHARED_MEAN_FIELD),
        (dict(n_agents=3), dict(exploration=dict(rollout_actions="greedy", fraction=0.5, initial_eps=1.0))),
        (HETEROGENEOUS, dict(actor_update=dict(gradient="expected"))),
        (HETEROGENEOUS, dict(policy_kwargs=dict(own_action_head=True))),
        (HETEROGENEOUS, dict(actor_update=dict(other_actions="policy", gradient="expected"))),
        (
            dict(n_agents=4, neighbours=CHAIN, neighbour_slots=((1,), (3, 1), (3, 1), (3,))),
            dict(policy_kwargs=dict(critic_input="neighbours", share_critic=True, share_actor=True)),
        ),
    ],
    ids=[
        "separate-critics",
        "heterogeneous",
        "shared-critic",
        "ensemble",
        "huber-critic-loss",
        "neighbourhood-critics",
        "shared-actors-mean-field-critic",
        "greedy-rollouts",
        "expected-actor-gradient",
        "own-action-head",
        "others-current-actions",
        "shared-actors-slot-critic",
    ],
)
def test_reaches_the_optimum(env_kwargs, model_kwargs):
    env = CueMatchingEnv(**env_kwargs)
    # learn(700) already gives every variant the optimum (measured, each with its own schedule): 1,000 leaves a margin
    model = MADDPG(env, seed=0, **FAST, **model_kwargs).learn(1000)
    for k in range(model.n_sub_policies):
        model.policy.sub_policies[:] = k
        mean_return, _ = evaluate_policy(model, Monitor(env), n_eval_episodes=5)
        assert mean_return == pytest.approx(env.optimal_return)


def test_constructors_and_defaults():
    env = CueMatchingEnv()
    model = MADDPG(env)
    assert (model.batch_size, model.buffer_size, model.gamma, model.tau) == (512, 100_000, 0.95, 0.01)
    assert (model.learning_rate, model.max_grad_norm, model.n_sub_policies) == (1e-3, 1.0, 1)
    assert model.exploration == Exploration(rollout_actions="sample", noise_std=0.01, fraction=0.0, initial_eps=0.0)
    assert model.actor_update == ActorUpdate(gradient="gumbel", other_actions="buffer")
    assert model.critic_update == CriticUpdate(loss="mse", reward_scale=1.0, shared_reward=False)
    assert model.policy.actor_arch == model.policy.critic_arch == [64, 64]
    # a group is its class or a dict of its fields
    model = MADDPG(env, exploration=Exploration(noise_std=0.1), actor_update=dict(gradient="expected"))
    assert model.exploration.noise_std == 0.1 and model.actor_update == ActorUpdate(gradient="expected")
    assert isinstance(model.policy.actor.hidden[1], th.nn.LeakyReLU)
    assert isinstance(MADDPG("MlpPolicy", env).policy, MlpPolicy)
    assert isinstance(MADDPG(MlpPolicy, DummyVecEnv([_make_env])).policy, MlpPolicy)
    gym.register("CueMatchingTest-v0", entry_point=CueMatchingEnv)
    model = MADDPG("CueMatchingTest-v0", **FAST).learn(250)
    assert model.num_timesteps == 250


def test_decentralized_execution():
    env = CueMatchingEnv(**HETEROGENEOUS)
    model = MADDPG(env, seed=0, **FAST).learn(400)
    rng = np.random.default_rng(0)
    obs = rng.random((64, env.observation_space.shape[0])).astype(np.float32)
    for mode in (False, True):  # batch normalisation with running and with batch statistics
        model.policy.set_training_mode(mode)
        logits = model.actor(th.as_tensor(obs), th.zeros(64, 3, dtype=th.long))
        for i, own in enumerate(env.agent_layout.obs_slices):
            changed = obs.copy()
            others = np.ones(obs.shape[1], dtype=bool)
            others[own] = False
            changed[:, others] = rng.random((64, others.sum()))
            new_logits = model.actor(th.as_tensor(changed), th.zeros(64, 3, dtype=th.long))
            assert th.equal(new_logits[i], logits[i])
            assert not th.equal(new_logits, logits)
    model.policy.set_training_mode(False)
    actions, _ = model.predict(obs, deterministic=True)
    changed = obs.copy()
    changed[:, env.agent_layout.obs_slices[1]] = rng.random((64, env.agent_layout.obs_sizes[1]))
    new_actions, _ = model.predict(changed, deterministic=True)
    np.testing.assert_array_equal(actions[:, [0, 2]], new_actions[:, [0, 2]])


def test_predict_plays_the_running_statistics_whoever_set_the_mode_before():
    env = CueMatchingEnv(**HETEROGENEOUS)
    model = MADDPG(env, seed=0, **FAST).learn(400)
    obs = np.random.default_rng(0).random((64, env.observation_space.shape[0])).astype(np.float32)
    expected, _ = model.predict(obs, deterministic=True)
    for module in (model.policy, model.policy.actor, model.policy.critic, model.policy.actor.batch_norm):  # any part
        module.train(True)
        actions, _ = model.predict(obs, deterministic=True)
        np.testing.assert_array_equal(actions, expected)
        assert not any(part.training for net in (model.policy.actor, model.policy.critic) for part in net.modules())


def test_save_load_round_trip(tmp_path):
    env = CueMatchingEnv(**HETEROGENEOUS)
    model = MADDPG(env, seed=0, n_sub_policies=2, policy_kwargs=dict(share_critic=True), **FAST).learn(300)
    obs = np.stack([env.observation_space.sample() for _ in range(16)])
    actions, _ = model.predict(obs, deterministic=True)
    model.save(tmp_path / "model.zip")
    model.save_replay_buffer(tmp_path / "buffer.pkl")
    loaded = MADDPG.load(tmp_path / "model.zip", env=env)
    np.testing.assert_array_equal(loaded.predict(obs, deterministic=True)[0], actions)
    np.testing.assert_array_equal(MADDPG.load(tmp_path / "model.zip").predict(obs, deterministic=True)[0], actions)
    for p, q in zip(model.policy.state_dict().values(), loaded.policy.state_dict().values()):
        assert th.equal(p, q)
    assert loaded.n_sub_policies == 2 and loaded.policy.share_critic
    loaded.load_replay_buffer(tmp_path / "buffer.pkl")
    assert loaded.replay_buffer.size() == 300
    np.testing.assert_array_equal(loaded.replay_buffer.agent_rewards, model.replay_buffer.agent_rewards)
    loaded.learn(100, reset_num_timesteps=False)  # training goes on from the loaded optimizers and buffer


def test_same_seed_same_updates():
    def parameters(seed: int) -> list[th.Tensor]:
        model = MADDPG(CueMatchingEnv(**HETEROGENEOUS), seed=seed, **FAST).learn(260)
        return [p.detach().clone() for p in model.policy.parameters()]

    first, second, other = parameters(3), parameters(3), parameters(4)
    assert all(th.equal(p, q) for p, q in zip(first, second))
    assert not all(th.equal(p, q) for p, q in zip(first, other))


@pytest.mark.parametrize("n_envs", [1, 2])
def test_ensembles_keep_k_sub_policies_and_buffers(n_envs):
    k, episode_length = 3, 10
    env = make_vec_env(CueMatchingEnv, n_envs=n_envs, env_kwargs=dict(n_agents=2, episode_length=episode_length))
    model = MADDPG(env, n_sub_policies=k, seed=0, **FAST).learn(600)
    # K stacked actor networks per agent, one critic per agent
    assert model.actor.scale.weight.shape[0] == 2 * k
    assert model.critic.input_layer.weight.shape[0] == 2
    # K buffers D_i^k per agent, each holding about 1/K of the transitions
    counts = model.replay_buffer.sub_policy_counts(k)
    assert counts.shape == (2, k) and (counts.sum(axis=1) == 600).all() and (counts > 600 / k / 3).all()
    # one sub-policy per agent per episode, redrawn between episodes
    tags = model.replay_buffer.sub_policies[: 600 // n_envs]  # [steps, n_envs, n_agents]
    episodes = tags.reshape(-1, episode_length, n_envs, 2)
    assert (episodes == episodes[:, :1]).all()
    assert len(np.unique(episodes[:, 0].reshape(-1, 2), axis=0)) > 1
    # the sub-policies are different networks
    obs = th.as_tensor(np.stack([env.observation_space.sample() for _ in range(8)]))
    logits = [model.actor(obs, th.full((8, 2), j)) for j in range(k)]
    assert not th.allclose(logits[0], logits[1])


@pytest.mark.parametrize("vec_env_cls", [DummyVecEnv, SubprocVecEnv])
def test_multiple_envs(vec_env_cls):
    # spawn, as the package's own SubprocVecEnv: SB3's default would start this worker's one fork server without
    # the modules the validation and compare tests' pools preload (common.processes.share_fork_server)
    kwargs = {"vec_env_kwargs": {"start_method": "spawn"}} if vec_env_cls is SubprocVecEnv else {}
    env = make_vec_env(CueMatchingEnv, n_envs=2, vec_env_cls=vec_env_cls, env_kwargs=HETEROGENEOUS, **kwargs)
    model = MADDPG(env, seed=0, **FAST).learn(400)
    assert model.num_timesteps == 400 and model.replay_buffer.size() == 200
    env.close()


def test_callbacks_logger_and_progress_bar(tmp_path):
    env = CueMatchingEnv()
    model = MADDPG(env, seed=0, **FAST)
    model.set_logger(configure(str(tmp_path / "logs"), ["csv"]))
    checkpoint = CheckpointCallback(save_freq=150, save_path=str(tmp_path / "ckpt"), name_prefix="maddpg")
    evaluation = EvalCallback(Monitor(CueMatchingEnv()), eval_freq=150, n_eval_episodes=2, log_path=str(tmp_path / "eval"))
    model.learn(300, callback=[checkpoint, evaluation], progress_bar=True, log_interval=1)
    assert sorted(p.name for p in (tmp_path / "ckpt").iterdir()) == ["maddpg_150_steps.zip", "maddpg_300_steps.zip"]
    assert np.load(tmp_path / "eval" / "evaluations.npz")["results"].shape == (2, 2)
    header = (tmp_path / "logs" / "progress.csv").read_text().splitlines()[0]
    assert "train/critic_loss" in header and "train/actor_loss" in header
    MADDPG.load(tmp_path / "ckpt" / "maddpg_300_steps.zip", env=env)


class _NoLayoutEnv(gym.Env):
    observation_space = gym.spaces.Box(0, 1, (4,))
    action_space = gym.spaces.MultiDiscrete([2, 2])

    def reset(self, *, seed=None, options=None):
        return self.observation_space.sample(), {}

    def step(self, action):
        return self.observation_space.sample(), 0.0, False, False, {}


class _BoxActionEnv(CueMatchingEnv):
    def __init__(self):
        super().__init__()
        self.action_space = gym.spaces.Box(0, 1, (3,))


class _NoAgentRewardsEnv(CueMatchingEnv):
    def step(self, action):
        obs, reward, terminated, truncated, _ = super().step(action)
        return obs, reward, terminated, truncated, {}


def test_bad_environments():
    with pytest.raises(ValueError, match="has no agent layout"):
        MADDPG(_NoLayoutEnv())
    with pytest.raises(ValueError, match="needs a MultiDiscrete action space"):
        MADDPG(_BoxActionEnv())
    with pytest.raises(ValueError, match="shared_reward=True"):
        MADDPG(_NoAgentRewardsEnv(), **FAST).learn(10)
    MADDPG(_NoAgentRewardsEnv(), critic_update=dict(shared_reward=True), **FAST).learn(10)
    with pytest.raises(ValueError, match="needs an environment"):
        MADDPG()
    with pytest.raises(ValueError, match="n_sub_policies"):
        MADDPG(CueMatchingEnv(), n_sub_policies=0)


def test_bad_model_files(tmp_path):
    model = MADDPG(CueMatchingEnv(n_agents=2, n_actions=3, n_distractors=1))
    model.save(tmp_path / "model.zip")
    with pytest.raises(ValueError, match="trained on another env"):
        MADDPG.load(tmp_path / "model.zip", env=CueMatchingEnv(n_agents=3))
    # same joint spaces, other split between agents
    with pytest.raises(ValueError, match=r"use the env .* the model was trained on"):
        MADDPG.load(tmp_path / "model.zip", env=CueMatchingEnv(n_agents=2, n_actions=3, n_distractors=(0, 2)))
    (tmp_path / "corrupt.zip").write_bytes(b"not a zip file" * 10)
    with pytest.raises(ValueError, match="is not a model file"):
        MADDPG.load(tmp_path / "corrupt.zip")
    truncated = (tmp_path / "model.zip").read_bytes()[:200]
    (tmp_path / "truncated.zip").write_bytes(truncated)
    with pytest.raises(ValueError, match=r"not a model file|not a complete MADDPG model"):
        MADDPG.load(tmp_path / "truncated.zip")


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(critic_update=dict(loss="l2")), "critic_update.loss must be one of 'mse', 'huber', got 'l2'"),
        (dict(critic_update=dict(reward_scale=0)), "critic_update.reward_scale must be a finite number > 0, got 0"),
        (dict(actor_update=dict(gradient="exact")), "actor_update.gradient must be one of 'gumbel', 'expected', got 'exact'"),
        (dict(actor_update=dict(other_actions="now")), "other_actions must be one of 'buffer', 'policy', got 'now'"),
        (dict(exploration=dict(rollout_actions="argmax")), "rollout_actions must be one of 'sample', 'greedy', got 'argmax'"),
        (dict(exploration=dict(fraction=1.5)), r"exploration.fraction must be a number in \[0, 1\], got 1.5"),
        (dict(exploration=dict(initial_eps=-0.1)), r"exploration.initial_eps must be a number in \[0, 1\], got -0.1"),
        (dict(exploration=dict(final_eps=True)), r"exploration.final_eps must be a number in \[0, 1\], got True"),
        (dict(exploration=dict(noise_std=float("nan"))), "exploration.noise_std must be a finite number >= 0, got nan"),
        (dict(exploration=dict(fractoin=0.5)), "exploration has no setting 'fractoin'; did you mean 'fraction'?"),
        (dict(actor_update=dict(delay=0)), "actor_update.delay must be an integer >= 1, got 0"),
        (dict(actor_update=dict(delay=1.5)), "actor_update.delay must be an integer >= 1, got 1.5"),
        (dict(actor_update="expected"), "actor_update must be a dict of gradient, other_actions, delay"),
    ],
)
def test_grouped_settings_are_checked(kwargs, match):
    with pytest.raises(ValueError, match=match):
        MADDPG(CueMatchingEnv(), **kwargs)


def test_sub_policies_of_the_running_episodes_are_read_and_set_through_methods():
    env = make_vec_env(CueMatchingEnv, n_envs=2, env_kwargs=dict(n_agents=2, episode_length=100))
    model = MADDPG(env, n_sub_policies=3, seed=0, **FAST)
    assert model.get_sub_policies() is None  # no episode runs before training
    model.learn(20)
    running = model.get_sub_policies()
    assert running.shape == (2, 2) and ((running >= 0) & (running < 3)).all()
    running += 3
    assert (model.get_sub_policies() < 3).all()  # a copy
    model.set_sub_policies(np.array([[2, 1], [0, 2]]))
    model.learn(2, reset_num_timesteps=False)  # the episodes go on with them: the next step is tagged so
    buffer = model.replay_buffer
    np.testing.assert_array_equal(buffer.sub_policies[buffer.pos - 1], [[2, 1], [0, 2]])
    for bad, match in (
        (np.zeros((1, 2), dtype=int), r"integers of shape \(2, 2\)"),
        (np.full((2, 2), 0.5), "integers of shape"),
        (np.full((2, 2), 3), r"must be in \[0, 3\)"),
    ):
        with pytest.raises(ValueError, match=match):
            model.set_sub_policies(bad)
    model.set_sub_policies(None)  # none running: the next training start draws them
    model.learn(2, reset_num_timesteps=False)
    assert model.get_sub_policies().shape == (2, 2)


DATA = Path(__file__).parent / "data"
SLOTS = ((1,), (3, 1), (3, 1), (3,))


@pytest.mark.parametrize(
    "name, env_kwargs",
    [
        ("joint", dict(n_agents=2, n_actions=(2, 3))),
        ("slots-own-head", dict(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1, neighbours=CHAIN, neighbour_slots=SLOTS)),
    ],
)
def test_models_saved_by_0_1_0_load_and_predict_as_they_did(name, env_kwargs, tmp_path):
    """tests/data/maddpg-0.1.0-*.zip were written by sb3-maddpg 0.1.0 (commit ebe5879, flat settings), the .npz
    beside them by the same code: its predictions (per sub-policy) and critic values on fixed inputs."""
    expected = np.load(DATA / f"maddpg-0.1.0-{name}.npz")
    env = CueMatchingEnv(**env_kwargs)
    model = MADDPG.load(DATA / f"maddpg-0.1.0-{name}.zip", env=env)
    for k, predictions in enumerate(expected["predictions"]):
        model.policy.sub_policies[:] = k
        np.testing.assert_array_equal(model.predict(expected["obs"], deterministic=True)[0], predictions)
    obs, actions = th.as_tensor(expected["obs"]), th.as_tensor(expected["actions"])
    model.policy.set_training_mode(False)
    with th.no_grad():  # to float32 rounding: later kernels sum in another order (the bias inside the matmul)
        q = model.critic(obs, model.critic.one_hot(actions)).numpy()
    np.testing.assert_allclose(q, expected["q"], rtol=1e-6, atol=1e-7)
    np.testing.assert_array_equal(model.get_sub_policies(), expected["sub_policies"])
    if name == "slots-own-head":  # every flat setting of 0.1.0 was saved with a value of its own: each reaches its group
        assert model.exploration == Exploration("greedy", noise_std=0.05, fraction=0.5, initial_eps=1.0, final_eps=0.1)
        assert model.actor_update == ActorUpdate(gradient="expected", other_actions="policy")
        assert model.critic_update == CriticUpdate(loss="huber", reward_scale=0.5, shared_reward=True)
        assert (model.n_sub_policies, model.max_grad_norm, model.policy.own_action_head) == (2, 0.5, True)
    else:
        assert (model.exploration, model.actor_update, model.critic_update) == (Exploration(), ActorUpdate(), CriticUpdate())
    assert not hasattr(model, "noise_std") and not hasattr(model, "actor_gradient")
    # saved again, it holds the groups; load's keyword arguments may still use the flat names
    model.save(tmp_path / "model.zip")
    again = MADDPG.load(tmp_path / "model.zip", env=env, noise_std=0.2)
    assert again.exploration == dataclasses.replace(model.exploration, noise_std=0.2)
    assert again.critic_update == model.critic_update


def test_neighbourhood_critics_read_only_their_neighbours(tmp_path):
    env = CueMatchingEnv(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1, neighbours=CHAIN)
    model = MADDPG(env, seed=0, **FAST, policy_kwargs=dict(critic_input="neighbours")).learn(300)
    critic, layout = model.critic, model.agent_layout
    obs, actions = th.rand(8, layout.obs_dim), critic.one_hot(th.tensor([[0, 1, 1, 2]] * 8))
    q = critic(obs, actions)
    far = obs.clone()
    far[:, layout.obs_slices[3]] += 3.0  # agent 3 is no neighbour of agent 0 or 1
    other = critic.one_hot(th.tensor([[0, 1, 1, 0]] * 8))  # nor is its action
    for changed in (critic(far, actions), critic(obs, other)):
        assert th.equal(changed[:2], q[:2]) and not th.allclose(changed[2:], q[2:])
    _assert_own_action_correction(critic, obs, th.tensor([[0, 1, 1, 2]] * 8), [1, 2, 0, 1])
    # The masked first-layer weights get no gradient: training leaves them where they started.
    outside = critic.inputs.mask.expand_as(critic.input_layer.weight) == 0
    assert outside.any() and not critic.input_layer.weight[outside].any()  # zero from the start, and kept
    model.save(tmp_path / "model.zip")
    loaded = MADDPG.load(tmp_path / "model.zip", env=env)
    assert loaded.policy.critic_input == "neighbours" and th.equal(loaded.critic(obs, actions), q)
    # An env that does not list neighbours keeps the saved ones; one that lists others is refused.
    unlisted = CueMatchingEnv(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1)
    assert th.equal(MADDPG.load(tmp_path / "model.zip", env=unlisted).critic(obs, actions), q)
    ring = CueMatchingEnv(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1, neighbours=((1, 3), (0, 2), (1, 3), (0, 2)))
    with pytest.raises(ValueError, match=r"the model's critics read the neighbours .* the env lists"):
        MADDPG.load(tmp_path / "model.zip", env=ring)


def test_neighbourhood_critics_refuse_what_they_cannot_do():
    with pytest.raises(ValueError, match="critic_input='neighbours' needs an env whose agent layout lists"):
        MADDPG(CueMatchingEnv(), policy_kwargs=dict(critic_input="neighbours"))
    env = CueMatchingEnv(n_agents=4, neighbours=CHAIN)
    with pytest.raises(ValueError, match="neighbour_slots must give each neighbour of each agent its own slot"):
        CueMatchingEnv(n_agents=4, neighbours=CHAIN, neighbour_slots=((0,), (1, 1), (0, 1), (0,)))
    with pytest.raises(ValueError, match="neighbour_slots must give each neighbour"):
        CueMatchingEnv(n_agents=4, neighbours=CHAIN, neighbour_slots=((0,), (0, 1), (0, 1)))
    with pytest.raises(ValueError, match="critic_input='mean-field' needs an env whose agent layout lists"):
        MADDPG(CueMatchingEnv(), policy_kwargs=dict(critic_input="mean-field"))
    with pytest.raises(ValueError, match="critic_input='local' is unknown: use one of joint, neighbours, mean-field"):
        MADDPG(env, policy_kwargs=dict(critic_input="local"))
    with pytest.raises(ValueError, match="neighbours must list, per agent, other agents' indices"):
        CueMatchingEnv(n_agents=2, neighbours=((0,), (0,)))
    with pytest.raises(ValueError, match=r"other agents' indices \(each once\)"):
        CueMatchingEnv(n_agents=3, neighbours=((1, 1), (0,), (0,)))
    with pytest.raises(ValueError, match="share_actor must be True or False, got 'no'"):
        MADDPG(env, policy_kwargs=dict(share_actor="no"))


def test_random_action_schedule_explores_then_decays():
    env = CueMatchingEnv(n_agents=3, n_actions=(2, 3, 4))

    def stored(**exploration) -> tuple[MADDPG, np.ndarray]:
        """Actors that play phase 0 whatever they see (its logit 20 above the others), untrained, and the 1,199
        actions they stored after the first (which is random)."""
        model = MADDPG(env, seed=0, learning_starts=1, gradient_steps=0, exploration=exploration)
        with th.no_grad():
            model.actor.scale.weight.zero_()
            model.actor.scale.bias.zero_()
            model.actor.scale.bias[..., 0] = 20.0
        model.learn(1200)
        return model, model.replay_buffer.actions[1 : model.replay_buffer.pos, 0, :3].astype(int)

    assert (stored(initial_eps=0.0)[1] == 0).all()
    # Always random: the stored actions are uniform over every agent's own phases, whatever the actors prefer.
    _, actions = stored(initial_eps=1.0, final_eps=1.0)
    for agent, n in enumerate(env.n_actions):
        counts = np.bincount(actions[:, agent], minlength=n)
        assert len(counts) == n and np.allclose(counts / counts.sum(), 1 / n, atol=0.06), (agent, counts)
    # 1 -> 0 over the first half: the rate is DQN's linear schedule, and then the actors act alone.
    model, actions = stored(fraction=0.5, initial_eps=1.0)
    assert model.exploration_rate == 0.0 and model.exploration_schedule(0.75) == pytest.approx(0.5)
    assert (actions[600:] == 0).all() and (actions[:300] != 0).any()


def test_greedy_rollouts_play_the_actors_argmax():
    env = CueMatchingEnv(n_agents=3, n_actions=(2, 3, 4))
    model = MADDPG(env, seed=0, **FAST).learn(300)
    obs, subs = th.rand(256, env.agent_layout.obs_dim), th.zeros(256, 3, dtype=th.long)
    greedy = th.as_tensor(model.predict(obs.numpy(), deterministic=True)[0])
    assert th.equal(model.policy.explore(obs, subs, noise_std=0.0, sample=False), greedy)
    assert not th.equal(model.policy.explore(obs, subs, noise_std=0.0, sample=True), greedy)  # softmax samples
    # what MADDPG's rollouts play: the argmax without the noise layer, softmax samples by default
    model._last_obs = obs[:1].numpy()
    model.exploration = Exploration(rollout_actions="greedy", noise_std=0.0)
    assert all(np.array_equal(model._sample_action(0)[0], greedy[:1].numpy()) for _ in range(20))
    model.exploration = Exploration(rollout_actions="sample", noise_std=0.0)
    assert not all(np.array_equal(model._sample_action(0)[0], greedy[:1].numpy()) for _ in range(20))


def test_shared_actors_are_one_network_per_shape(tmp_path):
    # agents 0 and 2 have 3 observations and 2 phases, agents 1 and 3 have 4 and 3: two actors
    env = CueMatchingEnv(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1, neighbours=CHAIN)
    model = MADDPG(env, seed=0, **FAST, policy_kwargs=dict(share_actor=True, critic_input="neighbours")).learn(300)
    actor, layout = model.actor, model.agent_layout
    assert all(p.shape[0] == 2 for p in actor.parameters())
    obs = th.rand(8, layout.obs_dim)
    obs[:, layout.obs_slices[2]] = obs[:, layout.obs_slices[0]]  # same observation, same network: same logits
    model.policy.set_training_mode(False)
    logits = actor(obs, th.zeros(8, 4, dtype=th.long))
    assert th.equal(logits[0], logits[2]) and not th.equal(logits[1], logits[3])
    # both agents' samples train their network: the gradient of one agent's loss alone is not all of it
    model.policy.set_training_mode(True)
    noisy = obs + th.rand_like(obs)

    def first_layer_grad(agents: list[int]) -> th.Tensor:
        actor.zero_grad()
        actor(noisy, th.zeros(8, 4, dtype=th.long))[agents].logsumexp(-1).sum().backward()
        return actor.hidden[0].weight.grad[0].clone()

    assert not th.allclose(first_layer_grad([0]), first_layer_grad([0, 2]))
    model.save(tmp_path / "model.zip")
    loaded = MADDPG.load(tmp_path / "model.zip", env=env)
    greedy = model.predict(obs.numpy(), deterministic=True)[0]
    assert loaded.policy.share_actor and np.array_equal(loaded.predict(obs.numpy(), deterministic=True)[0], greedy)
    exported = MADDPGActors.from_model(model)
    again = MADDPGActors.load(exported.save(tmp_path / "actors.pt"))
    assert again.actor.share and np.array_equal(again.predict(obs.numpy())[0], greedy)


def test_shared_batch_norm_takes_statistics_over_every_agent_of_a_network():
    norm, reference = StackedBatchNorm(2, 3), th.nn.BatchNorm1d(3)
    x, nets = th.randn(3, 16, 3) * 4 + 1, th.tensor([1, 0, 1])  # rows 0 and 2 share network 1
    out = norm(x, nets)
    pooled = reference(th.cat([x[0], x[2]]))
    assert th.allclose(out[0], pooled[:16], atol=1e-5) and th.allclose(out[2], pooled[16:], atol=1e-5)
    assert th.allclose(norm.running_mean[1, 0], reference.running_mean) and th.allclose(
        norm.running_var[1, 0], reference.running_var
    )
    norm.eval(), reference.eval()
    assert th.allclose(norm(x, nets)[2], reference(x[2]), atol=1e-5)
    norm.train()
    before = norm.running_var[0].clone()
    norm(x, th.tensor([1, 1, 1]))  # network 0 serves no row: its running statistics stay
    assert th.equal(norm.running_var[0], before)


def _assert_own_action_correction(critic, obs: th.Tensor, actions: th.Tensor, replacements: list[int]) -> None:
    """The actor loss's corrected critic equals the critic recomputed with agent i's action replaced by ``replacements[i]``,
    and so does the critic of every own action (``gradient="expected"``)."""
    max_actions = critic.inputs.max_actions
    own = th.nn.functional.one_hot(th.tensor(replacements).view(-1, 1).expand(-1, obs.shape[0]), max_actions).float()
    own = own * critic.inputs.own_action_mask.unsqueeze(1)
    buffer_own = th.nn.functional.one_hot(actions.T, max_actions).float()
    corrected = critic.q_with_own_actions(obs, critic.one_hot(actions), buffer_own, own)
    for i, a in enumerate(replacements):
        replaced = actions.clone()
        replaced[:, i] = a
        assert th.allclose(corrected[i], critic(obs, critic.one_hot(replaced))[i], atol=1e-5)
    every = critic.q_of_every_own_action(obs, critic.one_hot(actions), buffer_own)
    for i, n_actions in enumerate(critic.inputs.own_action_mask.sum(1).tolist()):
        for a in range(n_actions):
            replaced = actions.clone()
            replaced[:, i] = a
            assert th.allclose(every[i, :, a], critic(obs, critic.one_hot(replaced))[i], atol=1e-5)


@pytest.mark.parametrize(
    "policy_kwargs",
    [
        dict(),
        dict(share_critic=True),
        dict(critic_input="neighbours"),
        dict(critic_input="neighbours", share_critic=True),
        dict(critic_input="mean-field"),
        dict(critic_input="mean-field", share_critic=True),
    ],
    ids=["joint", "shared-joint", "neighbours", "shared-slots", "mean-field", "shared-mean-field"],
)
def test_own_action_head_critics_give_a_value_per_own_phase(policy_kwargs, tmp_path):
    env = CueMatchingEnv(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1, neighbours=CHAIN)
    model = MADDPG(env, seed=0, **FAST, policy_kwargs=dict(own_action_head=True, **policy_kwargs)).learn(300)
    critic = model.critic
    assert critic.head[-1].weight.shape[-1] == 3  # one output per phase of the largest light
    obs, actions = th.rand(8, env.observation_space.shape[0]), th.tensor([[0, 1, 1, 2]] * 8)
    q = critic(obs, critic.one_hot(actions))
    every = critic.q_of_every_own_action(obs, critic.one_hot(actions), critic.own_actions(critic.one_hot(actions)))
    assert th.allclose(q, every.gather(2, actions.T.unsqueeze(-1)).squeeze(-1), atol=1e-6)
    # an agent's own action selects its output and is no input: its values of every phase do not depend on it
    for i in range(4):
        replaced = actions.clone()
        replaced[:, i] = (actions[:, i] + 1) % env.agent_layout.n_actions[i]
        one_hot = critic.one_hot(replaced)
        assert th.allclose(critic.q_of_every_own_action(obs, one_hot, critic.own_actions(one_hot))[i], every[i], atol=1e-5)
    _assert_own_action_correction(critic, obs, actions, [1, 2, 0, 1])
    if getattr(critic.inputs, "mask", None) is not None:  # separate critics hold no weights on their own action
        assert not critic.own_action_rows().any()
    model.save(tmp_path / "model.zip")
    loaded = MADDPG.load(tmp_path / "model.zip", env=env)
    assert loaded.policy.own_action_head and th.equal(loaded.critic(obs, critic.one_hot(actions)), q)
    with pytest.raises(ValueError, match="own_action_head must be True or False, got 'yes'"):
        MADDPG(env, policy_kwargs=dict(own_action_head="yes"))


@pytest.mark.parametrize("other_actions", ["buffer", "policy"])
def test_actor_losses_replace_own_actions_in_the_buffer_or_the_current_joint_action(other_actions, monkeypatch):
    env = CueMatchingEnv(**HETEROGENEOUS)
    model = MADDPG(env, seed=0, **FAST, actor_update=dict(gradient="expected", other_actions=other_actions)).learn(300)
    data = model.replay_buffer.sample(16)
    with th.no_grad():
        greedy = model.actor(data.observations, data.sub_policies).argmax(dim=-1).T
    seen = {}
    scores = model.critic.q_of_every_own_action

    def record(obs, joint_actions, buffer_own):
        seen["joint"], seen["own"] = joint_actions, buffer_own
        return scores(obs, joint_actions, buffer_own)

    monkeypatch.setattr(model.critic, "q_of_every_own_action", record)
    model._update(data)
    expected = data.actions if other_actions == "buffer" else greedy
    assert th.equal(seen["joint"], model.critic.one_hot(expected))
    assert th.equal(seen["own"].argmax(dim=-1), expected.T)
    assert other_actions == "buffer" or not th.equal(greedy, data.actions)  # the two differ on these samples


def test_a_policy_delay_steps_the_actors_and_the_targets_every_delay_steps():
    model = MADDPG(CueMatchingEnv(**HETEROGENEOUS), seed=0, **FAST, actor_update=dict(delay=2)).learn(300)
    data = model.replay_buffer.sample(64)
    nets = (model.critic, model.actor, model.critic_target, model.actor_target)
    before = [[p.clone() for p in net.parameters()] for net in nets]
    for n_updates, changed in ((3, (True, False, False, False)), (4, (True, True, True, True))):
        model._n_updates = n_updates
        critic_loss, actor_loss = model._update(data)
        assert np.isfinite(critic_loss) and (actor_loss is None) == (not changed[1])
        after = [[p.clone() for p in net.parameters()] for net in nets]
        assert [any(not th.equal(a, b) for a, b in zip(old, new)) for old, new in zip(before, after)] == list(changed)
        before = after


@pytest.mark.parametrize("share_critic", [False, True])
def test_joint_critics_score_replaced_own_actions(share_critic):
    env = CueMatchingEnv(n_agents=3, n_actions=(2, 3, 4), n_distractors=(0, 2, 1))
    critic = MADDPG(env, seed=0, policy_kwargs=dict(share_critic=share_critic)).critic
    obs, actions = th.rand(8, env.observation_space.shape[0]), th.tensor([[1, 2, 3]] * 8)
    _assert_own_action_correction(critic, obs, actions, [0, 1, 2])


@pytest.mark.parametrize("share_critic", [False, True])
def test_mean_field_critics_read_their_own_and_their_neighbours_mean(share_critic):
    env = CueMatchingEnv(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1, neighbours=CHAIN)
    policy_kwargs = dict(critic_input="mean-field", share_critic=share_critic)
    model = MADDPG(env, seed=0, **FAST, policy_kwargs=policy_kwargs).learn(300)
    critic, layout = model.critic, model.agent_layout
    obs, actions = th.rand(8, layout.obs_dim), th.tensor([[0, 1, 1, 2]] * 8)
    q = critic(obs, critic.one_hot(actions))
    swapped = obs.clone()  # agent 1 sees the mean of agents 0 and 2 (same shapes): their order does not matter
    swapped[:, layout.obs_slices[0]], swapped[:, layout.obs_slices[2]] = (
        obs[:, layout.obs_slices[2]],
        obs[:, layout.obs_slices[0]],
    )
    changed = critic(swapped, critic.one_hot(actions))
    assert th.allclose(changed[1], q[1], atol=1e-6) and not th.allclose(changed[[0, 2, 3]], q[[0, 2, 3]])
    far = critic.one_hot(th.tensor([[0, 1, 1, 0]] * 8))  # agent 3's action: only agents 2 and 3 read it
    assert th.equal(critic(obs, far)[:2], q[:2]) and not th.allclose(critic(obs, far)[2:], q[2:])
    # the actor loss's corrected pre-activation equals the critic on the replaced joint action
    _assert_own_action_correction(critic, obs, actions, [1, 2, 0, 1])
    assert critic.input_layer.weight.shape[:2] == (1 if share_critic else 4, 2 * (4 + 3))
    # the first layer reads [o_i, a_i, mean of the neighbours' o_j, mean of their a_j], zero-padded to 4 and 3
    padded, one_hot = _padded_inputs(layout, obs, actions, 4, 3)
    pre = critic.pre_activation(obs, critic.one_hot(actions))
    for i, near in enumerate(CHAIN):
        x = th.cat([padded[:, i], one_hot[:, i], padded[:, list(near)].mean(1), one_hot[:, list(near)].mean(1)], dim=1)
        net = 0 if share_critic else i
        expected = x @ critic.input_layer.weight[net] + critic.input_layer.bias[net]
        if share_critic:
            expected = expected + critic.agent_id[0, i]
        assert th.allclose(pre[i], expected, atol=1e-5)


def _padded_inputs(layout, obs: th.Tensor, actions: th.Tensor, max_obs: int, max_actions: int) -> tuple[th.Tensor, ...]:
    """Each agent's observation and one-hot action, zero-padded: ``[batch, n_agents, max_obs]``, ``[..., max_actions]``."""
    padded = th.zeros(obs.shape[0], layout.n_agents, max_obs)
    for j, obs_slice in enumerate(layout.obs_slices):
        padded[:, j, : obs_slice.stop - obs_slice.start] = obs[:, obs_slice]
    return padded, th.nn.functional.one_hot(actions, max_actions).float()


def test_a_shared_neighbourhood_critic_reads_each_neighbour_in_its_slot(tmp_path):
    # agent 1 has its left neighbour in slot 3 and its right one in slot 1 (as west and east); agent 2 the reverse order
    slots = ((1,), (3, 1), (3, 1), (3,))
    env = CueMatchingEnv(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1, neighbours=CHAIN, neighbour_slots=slots)
    model = MADDPG(env, seed=0, **FAST, policy_kwargs=dict(critic_input="neighbours", share_critic=True)).learn(300)
    critic, layout = model.critic, model.agent_layout
    assert critic.input_layer.weight.shape[:2] == (1, 5 * (4 + 3))  # own block and slots 0-3
    obs, actions = th.rand(8, layout.obs_dim), th.tensor([[0, 1, 1, 2]] * 8)
    padded, one_hot = _padded_inputs(layout, obs, actions, 4, 3)
    pre = critic.pre_activation(obs, critic.one_hot(actions))
    weight, bias = critic.input_layer.weight[0], critic.input_layer.bias[0]
    for i, near in enumerate(CHAIN):
        blocks = [th.zeros(8, 7) for _ in range(5)]
        blocks[0] = th.cat([padded[:, i], one_hot[:, i]], dim=1)
        for j, slot in zip(near, slots[i]):
            blocks[1 + slot] = th.cat([padded[:, j], one_hot[:, j]], dim=1)
        expected = th.cat(blocks, dim=1) @ weight + bias + critic.agent_id[0, i]
        assert th.allclose(pre[i], expected, atol=1e-5)
    # agent 3's action reaches only agents 2 and 3, and the actor loss's correction equals the recomputed critic
    q = critic(obs, critic.one_hot(actions))
    far = critic.one_hot(th.tensor([[0, 1, 1, 0]] * 8))
    assert th.equal(critic(obs, far)[:2], q[:2]) and not th.allclose(critic(obs, far)[2:], q[2:])
    _assert_own_action_correction(critic, obs, actions, [1, 2, 0, 1])
    # a loaded model reads the slots it was trained with, whatever the env lists
    model.save(tmp_path / "model.zip")
    unslotted_env = CueMatchingEnv(n_agents=4, n_actions=(2, 3, 2, 3), n_distractors=1, neighbours=CHAIN)
    assert th.equal(MADDPG.load(tmp_path / "model.zip", env=unslotted_env).critic(obs, critic.one_hot(actions)), q)
    # without slots the neighbours take slots 0, 1, ... in their order
    plain = CueMatchingEnv(n_agents=4, neighbours=CHAIN)
    unslotted = MADDPG(plain, seed=0, policy_kwargs=dict(critic_input="neighbours", share_critic=True))
    assert unslotted.critic.input_layer.weight.shape[1] == 3 * (3 + 3)


def test_load_changes_only_the_named_fields_of_a_settings_group(tmp_path) -> None:
    model = MADDPG(CueMatchingEnv(), exploration=dict(fraction=0.5, initial_eps=0.3))
    model.save(tmp_path / "model")
    loaded = MADDPG.load(tmp_path / "model", exploration=dict(noise_std=0.2))
    assert (loaded.exploration.noise_std, loaded.exploration.fraction, loaded.exploration.initial_eps) == (0.2, 0.5, 0.3)
