scenario: paper-standin
generator: sb3_maddpg.envs.generate.generate_paper_standin
seed: 0
sumo_version: 1.28.0
network:
  tls:
  - A
  - B
  - C
  - D
  - E
  - F
  - G
  - H
  node_jitter_m: 15.0
  road_classes:
    arterial:
      lanes: 2
      speed_mps: 20.12
      priority: 3
    collector:
      lanes: 2
      speed_mps: 17.88
      priority: 2
    local:
      lanes: 1
      speed_mps: 15.65
      priority: 1
  lane_overrides:
    wA_A: 3
    eE_E: 3
    sC_C: 3
    B_C: 3
    D_C: 3
  tls_green_time_s: 31
  tls_yellow_time_s: 4
  tls_left_green_time_s: 10
demand:
  begin_s: 0.0
  end_s: 3600.0
  periods:
  - begin_s: 0.0
    end_s: 1800.0
    veh_per_hour: 2300.0
  - begin_s: 1800.0
    end_s: 3600.0
    veh_per_hour: 1100.0
  fringe_weights:
    wA: 3.0
    nA: 1.0
    sA: 1.0
    sC: 2.0
    sD: 1.0
    eE: 3.0
    sE: 1.0
    wF: 1.0
    nG: 2.0
    nH: 1.0
  n_routes: 90
  n_vehicles: 1670
vtype:
  id: paper_car
  max_speed_mps: 26.82
  accel_mps2: 1.006
  decel_mps2: 4.572
