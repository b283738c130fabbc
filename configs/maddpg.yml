# MADDPG hyperparameters (rl-zoo format). `default` applies to every scenario; a scenario's entry
# (its name or its gymnasium id) updates it (sb3-maddpg train merges them; rl-zoo3 reads an entry alone). `paper` is the paper's Table 1, exactly:
#   sb3-maddpg train --algo maddpg --scenario paper-standin --config-key paper --out runs/paper
# The class defaults are Table 1 as well, so an empty entry trains the paper's configuration.

default:
  n_timesteps: 36000
  policy: MlpPolicy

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
  # RESCO's settings (10 s decisions, 3 s yellow); 30 episodes of 360 decisions
  n_timesteps: 10800
  policy: MlpPolicy
  learning_starts: 360
