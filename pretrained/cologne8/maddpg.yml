scenario: cologne8
seeds:
- 0
- 1
- 2
env_kwargs: {}
command: sb3-maddpg train --scenario cologne8 --seed S --out DIR  (S in 0, 1, 2)
delay_mean:
  0: 20.894921798631476
  1: 25.775659824046922
  2: 21.36709677419355
versions:
  python: 3.11.7
  sb3-maddpg: 0.1.0
  stable-baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  libsumo: 1.28.0
  eclipse-sumo: 1.28.0
  pettingzoo: 1.28.0
