scenario: cologne8
seeds:
- 0
- 1
- 2
env_kwargs: {}
scenario_settings:
  preset: resco
  begin: 25200
  end: 28800
  delta_time: 10
  yellow_time: 3
  min_green: 5
command: 'python benchmarks/untuned.py --scenarios cologne8 --seeds 0,1,2 --jobs 2
  --out DIR: compare --config-key default, each training in a worker on one torch
  thread, with the settings of `sb3-maddpg train --scenario cologne8`; then DIR/cologne8/models/maddpg/seedS/best_model.zip'
model_file: best_model.zip
delay_mean:
  0: 18.411075268817207
  1: 18.765039100684263
  2: 18.30394916911046
versions:
  python: 3.11.7
  sb3-maddpg: 0.1.0
  stable-baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  libsumo: 1.28.0
  eclipse-sumo: 1.28.0
  pettingzoo: 1.28.0
