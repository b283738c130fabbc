# The scenario catalogue: one entry per scenario. `folder` is a folder beside this file, or
# `sumo-rl:<path>` for the files that the installed sumo-rl package ships (the RESCO benchmark
# networks of Ault & Sharon, NeurIPS 2021 Datasets & Benchmarks; not copied here).
# `preset` is the default of delta_time / yellow_time / min_green (see sb3_maddpg/envs/scenarios.py);
# `presets` overrides a preset's settings (or adds env settings) on one network.

tiny:
  description: generated 2x2 grid, 4 signals, 5 minutes of demand (for tests)
  folder: tiny
  net: net.net.xml
  routes: [routes.rou.xml]
  begin: 0
  end: 300
  preset: resco

paper-standin:
  description: generated stand-in for the paper's Montgomery County network (PM peak + recovery)
  folder: paper-standin
  net: net.net.xml
  routes: [routes.rou.xml]
  begin: 0
  end: 3600
  preset: paper

cologne1:
  description: Cologne (DE), 1 signal, real demand 07:00-08:00
  folder: sumo-rl:RESCO/cologne1
  net: cologne1.net.xml
  routes: [cologne1.rou.xml]
  begin: 25200
  end: 28800
  preset: resco

cologne3:
  description: Cologne (DE), 3 signals, real demand 07:00-08:00
  folder: sumo-rl:RESCO/cologne3
  net: cologne3.net.xml
  routes: [cologne3.rou.xml]
  begin: 25200
  end: 28800
  preset: resco

cologne8:
  description: Cologne (DE), 8 heterogeneous signals, real demand 07:00-08:00
  folder: sumo-rl:RESCO/cologne8
  net: cologne8.net.xml
  routes: [cologne8.rou.xml]
  begin: 25200
  end: 28800
  preset: resco

ingolstadt1:
  description: Ingolstadt (DE), 1 signal, real demand 16:00-17:00
  folder: sumo-rl:RESCO/ingolstadt1
  net: ingolstadt1.net.xml
  routes: [ingolstadt1.rou.xml]
  begin: 57600
  end: 61200
  preset: resco
  presets:
    resco: {detection_range: 200}  # most incoming lanes are short: the lights see 200 m (README "The environment")

ingolstadt7:
  description: Ingolstadt (DE), 7 signals, real demand 16:00-17:00
  folder: sumo-rl:RESCO/ingolstadt7
  net: ingolstadt7.net.xml
  routes: [ingolstadt7.rou.xml]
  begin: 57600
  end: 61200
  preset: resco
  presets:
    resco: {detection_range: 200}  # most incoming lanes are short: the lights see 200 m (README "The environment")

ingolstadt21:
  description: Ingolstadt (DE), 21 heterogeneous signals, real demand 16:00-17:00
  folder: sumo-rl:RESCO/ingolstadt21
  net: ingolstadt21.net.xml
  routes: [ingolstadt21.rou.xml]
  begin: 57600
  end: 61200
  preset: resco
  presets:
    resco: {detection_range: 200}  # most incoming lanes are short: the lights see 200 m (README "The environment")

grid4x4:
  description: synthetic 4x4 grid, 16 signals, 1 hour of demand
  folder: sumo-rl:RESCO/grid4x4
  net: grid4x4.net.xml
  routes: [grid4x4_1.rou.xml]
  begin: 0
  end: 3600
  preset: resco

arterial4x4:
  description: synthetic 4x4 arterial grid, 16 signals, 1 hour of heavy demand
  folder: sumo-rl:RESCO/arterial4x4
  net: arterial4x4.net.xml
  routes: [arterial4x4_1.rou.xml]
  begin: 0
  end: 3600
  preset: resco
  presets:
    resco: {delta_time: 5, yellow_time: 2}
