# Independent DQN with parameters shared across intersections, RESCO's strongest baseline (rl-zoo
# format, as configs/maddpg.yml): SB3's DQN on a SuperSuit vec env with one entry per light,
# observations and actions padded to the largest light's. Same env settings as MADDPG's entries.
#   sb3-maddpg train --algo idqn --scenario cologne8 --out runs/idqn-cologne8
# n_timesteps counts network decisions, or full episodes ([N, episode]), as for MADDPG; SB3's own arguments (buffer_size,
# learning_starts, target_update_interval) count SB3 timesteps: one per light per decision.
# Defaults follow RESCO's IDQN: batch 32, gamma 0.99, Adam lr 1e-3, epsilon 1 -> 0 over 80% of the
# run, hard target update every 500 decisions (500 x lights timesteps), one update per decision
# (RESCO's shared DQN), a 10,000-transition buffer per light.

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
  target_update_interval: 4000
  exploration_fraction: 0.8
  exploration_initial_eps: 1.0
  exploration_final_eps: 0.0
  policy_kwargs: "dict(net_arch=[64, 64])"

# Scenario entries are keyed by gymnasium id, as in configs/maddpg.yml.
sb3_maddpg/tiny-v0:
  # 50 episodes of 30 decisions (10 s), MADDPG's tiny budget; 4 lights
  n_timesteps: 1500
  buffer_size: 40000
  learning_starts: 400
  target_update_interval: 400
  exploration_fraction: 0.5
  env_kwargs:
    preset: resco

sb3_maddpg/cologne8-v0:
  # RESCO's 100 episodes of 360 decisions; 8 lights
  n_timesteps: 36000
  buffer_size: 80000
  target_update_interval: 4000

sb3_maddpg/paper-standin-v0:
  # MADDPG's env settings (10 s decisions); 8 lights
  n_timesteps: 10800
  buffer_size: 80000
  target_update_interval: 4000
  env_kwargs:
    delta_time: 10
