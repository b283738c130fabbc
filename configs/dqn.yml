# Centralized DQN, the paper's DQN baseline (rl-zoo format, as configs/maddpg.yml): one agent picks
# every light's phase through one Discrete action over the joint phase choices (the product of the
# lights' phase counts, at most 65,536; use idqn beyond). Same env settings as MADDPG's entries.
#   sb3-maddpg train --algo dqn --scenario cologne8 --out runs/dqn-cologne8
# n_timesteps counts network decisions, or full episodes ([N, episode]); SB3's own arguments count SB3 timesteps (the same here).
# Defaults follow RESCO's IDQN: batch 32, gamma 0.99, Adam lr 1e-3, epsilon 1 -> 0 over 80% of the
# run, hard target update every 500 decisions, one update per decision.

default:
  n_timesteps: [30, episode]  # 30 full episodes of the network, as MADDPG's default
  policy: MlpPolicy
  learning_rate: !!float 1e-3
  buffer_size: 100000
  learning_starts: 32
  batch_size: 32
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  target_update_interval: 500
  exploration_fraction: 0.8
  exploration_initial_eps: 1.0
  exploration_final_eps: 0.0
  policy_kwargs: "dict(net_arch=[64, 64])"

# Scenario entries are keyed by gymnasium id, as in configs/maddpg.yml.
sb3_maddpg/tiny-v0:
  # 50 episodes of 30 decisions (10 s), MADDPG's tiny budget; 2^4 = 16 joint actions
  n_timesteps: 1500
  learning_starts: 100
  target_update_interval: 100
  exploration_fraction: 0.5
  env_kwargs:
    preset: resco

sb3_maddpg/cologne8-v0:
  # RESCO's 100 episodes of 360 decisions; 6,912 joint actions (4*2*3*4*3*2*3*4)
  n_timesteps: 36000
  learning_starts: 360

sb3_maddpg/paper-standin-v0:
  # MADDPG's env settings (10 s decisions); 1,152 joint actions (3*2*4*2*3*2*2*2)
  n_timesteps: 10800
  learning_starts: 360
  env_kwargs:
    delta_time: 10
