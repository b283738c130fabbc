scenario: paper-standin
seeds:
- 0
- 1
- 2
env_kwargs:
  delta_time: 10
command: sb3-maddpg train --scenario paper-standin --seed S --out DIR  (S in 0, 1,
  2)
delay_mean:
  0: 69.6762754491018
  1: 110.2222874251497
  2: 86.14164071856288
versions:
  python: 3.11.7
  sb3-maddpg: 0.1.0
  stable-baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  libsumo: 1.28.0
  eclipse-sumo: 1.28.0
  pettingzoo: 1.28.0
