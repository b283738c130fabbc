# MADDPG hyperparameters (rl-zoo format). `default` applies to every scenario; a scenario's entry
# (its name or its gymnasium id) updates it (sb3-maddpg train merges them; rl-zoo3 reads an entry alone).
# Grouped settings are dicts: exploration (rollout_actions, noise_std, fraction, initial_eps,
# final_eps), actor_update (gradient, other_actions, delay), critic_update (loss, reward_scale, shared_reward);
# an entry's group changes the fields it names. `validation: null` drops the default's validation.
# `paper` is the paper's Table 1, exactly (the class defaults are Table 1 as well):
#   sb3-maddpg train --algo maddpg --scenario paper-standin --config-key paper --out runs/paper

# The one default, for any network without an entry (docs/defaults.md says what each key does there
# and what it was measured on). What it derives from the network: lights of the same shape (lanes
# and phases) share one actor; each light's critic reads its own and its neighbouring lights'
# observations and actions (its own action an input like the others'); the actors follow the exact
# gradient of their expected Q over their phases. Random actions fall from 1 to 0 over 80% of the run
# (the first policies would jam the network), the critics fit the TD error with the Huber loss (a
# jam's TD errors are huge), and from episode 10 on every second episode's policy plays four held-out
# SUMO seeds; the run keeps the best as best_model.zip (or a later policy within one standard error
# of it). 30 episodes, whatever their length in decisions. A gradient step trains every light's critic and actor,
# so its cost grows with the lights: `train_freq: auto` takes one step per decision for 1-2 lights,
# every 2 for 3-4, 3 for 5-6, 4 from 7 on.
default:
  n_timesteps: [30, episode]  # 30 full episodes of the network (10,800 decisions of an hour at 10 s)
  policy: MlpPolicy
  learning_rate: lin_1e-3  # 1e-3 decayed linearly to 0 over the run
  learning_starts: 360
  train_freq: auto
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  actor_update:
    gradient: expected
  critic_update:
    loss: huber
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, own_action_head=False)"
  validation:
    seeds: [1000, 1001, 1002, 1003]
    start: [10, episode]
    every: [2, episode]

# Each entry below names the keys in which it differs from the default (rl-zoo3, which reads an entry
# alone, gets the class defaults, Table 1, for the others): `paper` is the paper's algorithm, tiny the
# test suite's; the networks' entries hold a budget and env settings, except ingolstadt21's, tuned by hand
# before the default existed (the default does not yet match it there: docs/defaults.md).
paper:
  n_timesteps: 3600000  # 1,000 episodes of 3,600 one-second steps, as in the paper
  buffer_size: 100000
  learning_starts: 1000
  batch_size: 512
  gamma: 0.95
  tau: 0.01
  learning_rate: !!float 1e-3
  exploration:
    noise_std: 0.01
    fraction: 0.0
    initial_eps: 0.0
  actor_update:
    gradient: gumbel
  critic_update:
    loss: mse
    reward_scale: 1.0
  train_freq: 1
  gradient_steps: 1
  max_grad_norm: 1.0
  policy_kwargs: "dict(net_arch=[64, 64])"
  validation: null
  env_kwargs:
    preset: paper

# Scenario entries are keyed by gymnasium id so that rl-zoo3 (python -m sb3_maddpg.zoo) reads them too.
sb3_maddpg/tiny-v0:
  # 50 episodes of 30 decisions (10 s each, the resco preset) train in about half a minute and beat
  # random control: Table 1 with the default's learning-rate decay (the tests' settings).
  n_timesteps: 1500
  policy: MlpPolicy
  learning_starts: 100
  exploration: {fraction: 0.0, initial_eps: 0.0}
  actor_update: {gradient: gumbel}
  critic_update: {loss: mse}
  train_freq: 1
  policy_kwargs: "dict()"
  validation: null
  env_kwargs:
    preset: resco

sb3_maddpg/cologne8-v0:
  # RESCO's settings (10 s decisions, 3 s yellow) and the default's: 30 episodes of 360 decisions. The
  # entry is here for rl-zoo3, which reads an entry alone (and so trains Table 1's settings with its
  # budget); sb3-maddpg merges it over the default.
  n_timesteps: 10800
  policy: MlpPolicy

sb3_maddpg/grid4x4-v0:
  # The default's settings for 100 episodes of 360 decisions (10 s): the 16 alike lights share one
  # actor, and a gradient step every 4 decisions (`train_freq: auto`). Here for rl-zoo3, as cologne8's.
  n_timesteps: 36000
  policy: MlpPolicy

sb3_maddpg/paper-standin-v0:
  # The default's settings, with decisions every 10 s instead of the paper's 1 s (the paper's 4 s
  # yellow and 5 s min green stay): 30 episodes of 360 decisions. Here for rl-zoo3, as cologne8's.
  n_timesteps: 10800
  policy: MlpPolicy
  env_kwargs:
    delta_time: 10

sb3_maddpg/ingolstadt21-v0:
  # RESCO's settings, and the lights see 200 m along their lanes (the scenario's detection_range);
  # 30 episodes of 360 decisions (10 s). Random actions fall from 1 to 0 over 80% of the run; each
  # critic reads its neighbourhood and fits the TD error with the Huber loss; the actors follow the
  # exact gradient of their expected Q. From episode 10 on, every second episode's policy plays two
  # held-out seeds; the run keeps the best as best_model.zip.
  n_timesteps: 10800
  policy: MlpPolicy
  learning_starts: 360
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  critic_update:
    loss: huber
  actor_update:
    gradient: expected
  train_freq: 1
  policy_kwargs: "dict(critic_input='neighbours')"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 720
    tolerance: 0  # the lowest, as its shipped policies were picked
