# The MADDPG ablation (docs/ablations.md): each entry changes one thing from Table 1 or from the entry it names.
# Entries that validate keep the lowest validation (tolerance: 0), as they did when docs/ablations.md measured them.
# 30 episodes of cologne8 (10800 decisions, 10 s steps), random actions for the first episode:
#   sb3-maddpg train --scenario cologne8 --seed S -c benchmarks/maddpg_ablation.yml --config-key KEY --out runs/ablation/KEY-S
#   sb3-maddpg evaluate --scenario cologne8 --controller runs/ablation/KEY-S/model.zip --seed S
# The *-explore-* entries were measured on grid4x4 (and ingolstadt21) the same way (--scenario grid4x4).

default:  # Table 1 (the class defaults)
  n_timesteps: 10800
  policy: MlpPolicy
  learning_starts: 360

table1: {}

lr-decay:  # the package default (configs/maddpg.yml)
  learning_rate: lin_1e-3

gamma-0.99:
  gamma: 0.99

shared-critic:
  policy_kwargs: "dict(share_critic=True)"

lr-decay-huber:  # lr-decay, and the critics fit the TD error with SB3 DQN's Huber loss
  learning_rate: lin_1e-3
  critic_update:
    loss: huber

lr-decay-ensemble:  # lr-decay, and the paper's policy ensembles with K = 2 sub-policies per agent (eq. 7)
  learning_rate: lin_1e-3
  n_sub_policies: 2

lr-decay-max-green:  # lr-decay, and no green lasts over 60 s (the env's max_green)
  learning_rate: lin_1e-3
  env_kwargs:
    max_green: 60

lr-decay-60ep:  # lr-decay over 60 episodes instead of 30
  n_timesteps: 21600
  learning_rate: lin_1e-3

lr-decay-validation:  # lr-decay, and the run keeps the policy with the lowest delay on two held-out seeds
  learning_rate: lin_1e-3
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

lr-decay-neighbours:  # lr-decay, and each critic reads only its own and its neighbouring lights' observations and actions
  learning_rate: lin_1e-3
  policy_kwargs: "dict(critic_input='neighbours')"

lr-decay-neighbours-validation:  # lr-decay-neighbours, and the run keeps its best policy on two held-out seeds
  learning_rate: lin_1e-3
  policy_kwargs: "dict(critic_input='neighbours')"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

lr-decay-explore:  # lr-decay, and epsilon-random actions per agent, 1 -> 0 over 80% of the run (as our IDQN)
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0

lr-decay-explore-neighbours:  # lr-decay-explore with neighbourhood critics
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours')"

lr-decay-explore-neighbours-60ep:  # lr-decay-explore-neighbours over 60 episodes, validating every second episode of the second half
  n_timesteps: 21600
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours')"
  validation:
    seeds: [1000, 1001]
    start: 10800
    every: 720
    tolerance: 0

lr-decay-explore-neighbours-shared-actor:  # lr-decay-explore-neighbours, and same-shaped lights share one actor
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"

lr-decay-explore-shared-mean-field:  # lr-decay-explore, one actor for same-shaped lights and one mean-field critic for all
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='mean-field', share_actor=True, share_critic=True)"

lr-decay-explore-neighbours-shared-actor-gamma-0.99:  # lr-decay-explore-neighbours-shared-actor with gamma 0.99 (IDQN's)
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"

lr-decay-explore-half-neighbours-shared-actor:  # lr-decay-explore-neighbours-shared-actor, random actions falling to 0 over half the run
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.5
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"

lr-decay-explore-neighbours-shared-actor-greedy:  # lr-decay-explore-neighbours-shared-actor, rollouts play the actors' argmax (plus the noise layer), not softmax samples
  learning_rate: lin_1e-3
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"

lr-decay-explore-neighbours-shared-actor-gamma-0.99-greedy-validation:  # the -gamma-0.99 and -greedy changes together, and the run keeps its best policy on two held-out seeds
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

lr-decay-explore-neighbours-shared-actor-gamma-0.99-greedy:  # the grid4x4 entry without validation
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"

grid4x4-entry-60ep:  # configs/maddpg.yml's grid4x4 entry over 60 episodes, validating every second episode of the second half
  n_timesteps: 21600
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"
  validation:
    seeds: [1000, 1001]
    start: 10800
    every: 720
    tolerance: 0

grid4x4-entry-constant-lr:  # configs/maddpg.yml's grid4x4 entry with Table 1's constant learning rate (1e-3), no validation
  learning_rate: !!float 1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"

grid4x4-entry-shared-critic:  # the grid4x4 entry without validation, and one critic (joint input plus agent id) for all lights
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(share_actor=True, share_critic=True)"

grid4x4-entry-shared-slot-critic:  # the grid4x4 entry without validation, and one neighbourhood critic for all lights, reading each neighbour in its compass slot
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, share_critic=True)"

lr-decay-explore-neighbours-validation:  # lr-decay-explore-neighbours, and the run keeps its best policy on two held-out seeds
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours')"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

grid4x4-entry-shared-slot-critic-256:  # grid4x4-entry-shared-slot-critic with a larger critic (256, 256): the one critic learns all 16 lights' values
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, share_critic=True, net_arch=dict(pi=[64, 64], qf=[256, 256]))"

grid4x4-entry-critic-256:  # the grid4x4 entry without validation, with larger neighbourhood critics (256, 256)
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, net_arch=dict(pi=[64, 64], qf=[256, 256]))"

grid4x4-entry-2-gradient-steps:  # the grid4x4 entry without validation, two gradient steps per decision
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  gradient_steps: 2
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"

lr-decay-explore-neighbours-detection-200:  # lr-decay-explore-neighbours, and the lights see 200 m along their lanes (the env's detection_range, RESCO's detectors)
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours')"
  env_kwargs:
    detection_range: 200

lr-decay-explore-neighbours-detection-200-huber:  # and the critics fit the TD error with the Huber loss (as the paper stand-in's entry): the ingolstadt21 entry
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  critic_update:
    loss: huber
  policy_kwargs: "dict(critic_input='neighbours')"

lr-decay-explore-neighbours-detection-200-huber-validation:  # the ingolstadt21 entry, and from episode 10 on the run keeps its best policy on two held-out seeds, every second episode
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  critic_update:
    loss: huber
  policy_kwargs: "dict(critic_input='neighbours')"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 720
    tolerance: 0

grid4x4-entry-expected-gradient:  # configs/maddpg.yml's grid4x4 entry, the actors following the exact gradient of their expected Q over every phase (actor_update.gradient: expected)
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  actor_update:
    gradient: expected
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True)"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

ingolstadt21-entry-expected-gradient:  # configs/maddpg.yml's ingolstadt21 entry, the actors following the exact gradient of their expected Q over every phase
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  critic_update:
    loss: huber
  actor_update:
    gradient: expected
  policy_kwargs: "dict(critic_input='neighbours')"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 720
    tolerance: 0

grid4x4-entry-critic-128-validation:  # configs/maddpg.yml's grid4x4 entry with wider neighbourhood critics (128, 128)
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, net_arch=dict(pi=[64, 64], qf=[128, 128]))"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

cologne8-entry-expected-gradient:  # configs/maddpg.yml's cologne8 entry (lr-decay-neighbours-validation), the actors trained on the exact gradient of their expected Q over their phases
  learning_rate: lin_1e-3
  actor_update:
    gradient: expected
  policy_kwargs: "dict(critic_input='neighbours')"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

grid4x4-entry-own-action-head:  # configs/maddpg.yml's grid4x4 entry, each critic giving one value per own phase (own_action_head) instead of reading its own action
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

grid4x4-entry-own-action-head-expected-gradient:  # grid4x4-entry-own-action-head, the actors following the exact gradient of their expected Q
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  actor_update:
    gradient: expected
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

grid4x4-entry-others-current-actions:  # configs/maddpg.yml's grid4x4 entry, the others playing their current actors' greedy actions in each actor's loss (actor_update.other_actions: policy)
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  actor_update:
    gradient: expected
    other_actions: policy
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

grid4x4-entry-buffer-6250:  # configs/maddpg.yml's grid4x4 entry, the replay buffer holding the last 6,250 decisions (about 17 episodes, as our IDQN's 100,000 light transitions)
  learning_rate: lin_1e-3
  buffer_size: 6250
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  actor_update:
    gradient: expected
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

cologne8-entry-own-action-head:  # configs/maddpg.yml's cologne8 entry, each critic giving one value per own phase (own_action_head)
  learning_rate: lin_1e-3
  actor_update:
    gradient: expected
  policy_kwargs: "dict(critic_input='neighbours', own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 360
    tolerance: 0

ingolstadt21-entry-own-action-head:  # configs/maddpg.yml's ingolstadt21 entry, each critic giving one value per own phase (own_action_head)
  learning_rate: lin_1e-3
  exploration:
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  critic_update:
    loss: huber
  actor_update:
    gradient: expected
  policy_kwargs: "dict(critic_input='neighbours', own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 3600
    every: 720
    tolerance: 0

grid4x4-entry-own-action-head-60ep:  # configs/maddpg.yml's grid4x4 entry over 60 episodes, validating every second episode of the second half
  n_timesteps: 21600
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  actor_update:
    gradient: expected
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 10800
    every: 720
    tolerance: 0

grid4x4-entry-own-action-head-100ep:  # configs/maddpg.yml's grid4x4 entry over 100 episodes (the issue's limit), validating every second episode of the second half
  n_timesteps: 36000
  learning_rate: lin_1e-3
  gamma: 0.99
  exploration:
    rollout_actions: greedy
    fraction: 0.8
    initial_eps: 1.0
    final_eps: 0.0
  actor_update:
    gradient: expected
  policy_kwargs: "dict(critic_input='neighbours', share_actor=True, own_action_head=True)"
  validation:
    seeds: [1000, 1001]
    start: 18000
    every: 720
    tolerance: 0
