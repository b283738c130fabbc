scenario: grid4x4
seeds:
- 0
- 1
- 2
env_kwargs: {}
command: sb3-maddpg train --scenario grid4x4 --seed S --out DIR (S in 0, 1, 2), then
  DIR/best_model.zip
model_file: best_model.zip
delay_mean:
  0: 36.13990495587237
  1: 35.888112695179906
  2: 35.26896130346232
versions:
  python: 3.11.7
  sb3-maddpg: 0.1.0
  stable-baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  libsumo: 1.28.0
  eclipse-sumo: 1.28.0
  pettingzoo: 1.28.0
