scenario: grid4x4
seeds:
- 0
- 1
- 2
env_kwargs: {}
scenario_settings:
  preset: resco
  begin: 0
  end: 3600
  delta_time: 10
  yellow_time: 3
  min_green: 5
command: 'python benchmarks/untuned.py --scenarios grid4x4 --seeds 0,1,2 --jobs 2
  --out DIR (36,000 decisions): compare --config-key default, each training in a worker
  on one torch thread, with the settings of `sb3-maddpg train --scenario grid4x4`;
  seed 2 by `sb3-maddpg train --scenario grid4x4 --config-key default --timesteps
  36000 --seed 2 --threads 1 --out DIR/grid4x4/models/maddpg/seed2`, the same training;
  then DIR/grid4x4/models/maddpg/seedS/best_model.zip'
model_file: best_model.zip
delay_mean:
  0: 31.667298031228786
  1: 32.97372708757637
  2: 32.49033944331297
versions:
  python: 3.11.7
  sb3-maddpg: 0.1.0
  stable-baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  libsumo: 1.28.0
  eclipse-sumo: 1.28.0
  pettingzoo: 1.28.0
