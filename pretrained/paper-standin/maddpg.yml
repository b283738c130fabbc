scenario: paper-standin
seeds:
- 0
- 1
- 2
env_kwargs:
  delta_time: 10
scenario_settings:
  preset: paper
  begin: 0
  end: 3600
  delta_time: 1
  yellow_time: 4
  min_green: 5
command: sb3-maddpg train --scenario paper-standin --seed S --threads 1 --out DIR
  (S in 0, 1, 2; the default with the entry's 10 s decisions), then DIR/best_model.zip
model_file: best_model.zip
delay_mean:
  0: 57.12722155688622
  1: 58.96817365269462
  2: 58.8619880239521
versions:
  python: 3.11.7
  sb3-maddpg: 0.1.0
  stable-baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  libsumo: 1.28.0
  eclipse-sumo: 1.28.0
  pettingzoo: 1.28.0
