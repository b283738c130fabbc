scenario: ingolstadt21
seeds:
- 0
- 1
- 2
env_kwargs: {}
command: sb3-maddpg train --scenario ingolstadt21 --seed S --out DIR (S in 0, 1, 2),
  then DIR/model.zip
model_file: model.zip
delay_mean:
  0: 105.51008175659892
  1: 144.624804952114
  2: 75.41572296192477
versions:
  python: 3.11.7
  sb3-maddpg: 0.1.0
  stable-baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  libsumo: 1.28.0
  eclipse-sumo: 1.28.0
  pettingzoo: 1.28.0
