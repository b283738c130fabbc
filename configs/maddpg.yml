# MADDPG hyperparameters (rl-zoo format). `default` applies to every scenario; a scenario's entry
# (its name or its gymnasium id) updates it (sb3-maddpg train merges them; rl-zoo3 reads an entry alone). `paper` is the paper's Table 1, exactly:
#   sb3-maddpg train --algo maddpg --scenario paper-standin --config-key paper --out runs/paper
# The class defaults are Table 1 as well; `default` changes only the learning-rate schedule.

default:
  # Table 1, except the learning rate: 1e-3 decayed linearly to 0 over the run (cologne8, 3 seeds:
  # 22.68 +- 2.69 s/veh against Table 1's 27.73 +- 9.36; README "Tuning MADDPG")
  n_timesteps: 36000
  policy: MlpPolicy
  learning_rate: lin_1e-3

paper:
  n_timesteps: 3600000  # 1,000 episodes of 3,600 one-second steps, as in the paper
  buffer_size: 100000
  batch_size: 512
  gamma: 0.95
  tau: 0.01
  learning_rate: !!float 1e-3
  reward_scale: 1.0
  noise_std: 0.01
  train_freq: 1
  gradient_steps: 1
  max_grad_norm: 1.0
  policy_kwargs: "dict(net_arch=[64, 64])"
  env_kwargs:
    preset: paper

# Scenario entries are keyed by gymnasium id so that rl-zoo3 (python -m sb3_maddpg.zoo) reads them too.
sb3_maddpg/tiny-v0:
  # 10 s decisions: 50 episodes of 30 decisions train in about half a minute and beat random control
  n_timesteps: 1500
  policy: MlpPolicy
  learning_starts: 100
  env_kwargs:
    preset: resco

sb3_maddpg/cologne8-v0:
  # RESCO's settings (10 s decisions, 3 s yellow); 30 episodes of 360 decisions. Each critic reads
  # its own and its neighbouring lights' observations and actions. From episode 10 on, each
  # episode's policy plays two held-out SUMO seeds; the run keeps the best as best_model.zip
  # (`sb3-maddpg compare --load-best`; 3 seeds 20.82 +- 0.53 s/veh). The actors follow the exact
  # gradient of their expected Q over their phases instead of the Gumbel-softmax sample's (3 seeds:
  # 19.81 +- 1.84), and each critic gives one value per own phase instead of reading its own action
  # (3 seeds: 18.60 +- 0.85; README "Tuning MADDPG")
  n_timesteps: 10800
  policy: MlpPolicy
  learning_starts: 360
  actor_gradient: expected
  policy_kwargs: "dict(critic_input='neighbours', own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360

sb3_maddpg/grid4x4-v0:
  # 100 episodes of 360 decisions (10 s), the issue's limit. Without exploration the first learned
  # actors deadlock the grid (1452 s/veh); random actions falling from 1 to 0 over 80% of the run
  # keep it moving. The 16 lights are alike and share one actor; each critic reads its
  # neighbourhood; rollouts play the actors' argmax (the random actions explore); gamma 0.99
  # (IDQN's). Over 30 episodes, keeping the best policy on two held-out seeds from episode 10 on:
  # 3 seeds 35.77 +- 0.45 s/veh. Each critic gives one value per own phase instead of reading its
  # own action, and the actors follow the exact gradient of their expected Q over their phases
  # (3 seeds: 34.51 +- 0.22); over 100 episodes, validating every second episode of the second
  # half: 3 seeds 32.48 +- 0.15 (README "Tuning MADDPG")
  n_timesteps: 36000
  policy: MlpPolicy
  learning_starts: 360
  gamma: 0.99
  rollout_actions: greedy
  exploration_fraction: 0.8
  exploration_initial_eps: 1.0
  exploration_final_eps: 0.0
  actor_gradient: expected
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 18000
    every: 720

sb3_maddpg/paper-standin-v0:
  # Decisions every 10 s instead of the paper's 1 s (the paper's 4 s yellow and 5 s min green stay):
  # ten times fewer decisions per episode; 30 episodes of 360 decisions. Early policies gridlock the
  # stand-in and its rewards grow a thousandfold; the Huber loss keeps those TD errors from
  # swamping the critics (README "Tuning MADDPG")
  n_timesteps: 10800
  policy: MlpPolicy
  learning_starts: 360
  critic_loss: huber
  env_kwargs:
    delta_time: 10

sb3_maddpg/ingolstadt21-v0:
  # RESCO's settings, and the lights see 200 m along their lanes (the scenario's detection_range:
  # half of its incoming lanes are under 24 m); 30 episodes of 360 decisions (10 s). Random actions
  # falling from 1 to 0 over 80% of the run; each critic reads its neighbourhood. A jam lasts (no
  # teleports) and its rewards are twenty times larger: the Huber loss keeps those TD errors from
  # swamping the critics (3 seeds: 184.82 +- 130.08 -> 108.52 +- 34.70 s/veh). From episode 10 on,
  # every second episode's policy plays two held-out seeds; the run keeps the best as best_model.zip
  # (3 seeds: 85.09 +- 16.50). The actors follow the exact gradient of their expected Q over their
  # phases instead of the Gumbel-softmax sample's (3 seeds: 58.67 +- 1.55; README
  # "Tuning MADDPG")
  n_timesteps: 10800
  policy: MlpPolicy
  learning_starts: 360
  exploration_fraction: 0.8
  exploration_initial_eps: 1.0
  exploration_final_eps: 0.0
  critic_loss: huber
  actor_gradient: expected
  policy_kwargs: "dict(critic_input='neighbours')"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 720
