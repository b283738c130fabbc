# DDPG, the paper's DDPG baseline (rl-zoo format, as configs/maddpg.yml): MADDPG's network
# architecture (two hidden layers of 64, leaky ReLU) but no centralized critic: one SB3 DDPG
# shared across intersections (SuperSuit vec env, one entry per light), each light's action a
# score per phase in [-1, 1] whose argmax is its phase (padded scores never count). Same env
# settings as MADDPG's entries.
#   sb3-maddpg train --algo ddpg --scenario cologne8 --out runs/ddpg-cologne8
# n_timesteps counts network decisions, or full episodes ([N, episode]), as for MADDPG; SB3's own arguments (buffer_size,
# learning_starts) count SB3 timesteps: one per light per decision.
# Defaults are MADDPG's Table 1 where DDPG has the same parameter; noise_std is the std of the
# Gaussian exploration noise on the scores.

default:
  n_timesteps: [30, episode]  # 30 full episodes of the network, as MADDPG's default
  policy: MlpPolicy
  learning_rate: !!float 1e-3
  buffer_size: 100000
  learning_starts: 1000
  batch_size: 512
  gamma: 0.95
  tau: 0.01
  train_freq: 1
  gradient_steps: 1
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.LeakyReLU)"

# Scenario entries are keyed by gymnasium id, as in configs/maddpg.yml.
sb3_maddpg/tiny-v0:
  # 50 episodes of 30 decisions (10 s), MADDPG's tiny budget; 4 lights
  n_timesteps: 1500
  learning_starts: 400
  batch_size: 128
  env_kwargs:
    preset: resco

sb3_maddpg/cologne8-v0:
  # RESCO's 100 episodes of 360 decisions; 8 lights
  n_timesteps: 36000
  learning_starts: 2880

sb3_maddpg/paper-standin-v0:
  # MADDPG's env settings (10 s decisions); 8 lights
  n_timesteps: 10800
  learning_starts: 2880
  env_kwargs:
    delta_time: 10
