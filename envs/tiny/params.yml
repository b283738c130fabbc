scenario: tiny
generator: sb3_maddpg.envs.generate.generate_tiny
seed: 0
sumo_version: 1.28.0
network:
  grid_number: 2
  grid_length_m: 150.0
  attach_length_m: 150.0
  tls:
  - A0
  - A1
  - B0
  - B1
  tls_green_time_s: 31
  tls_yellow_time_s: 4
demand:
  begin_s: 0.0
  end_s: 300.0
  periods:
  - begin_s: 0.0
    end_s: 300.0
    veh_per_hour: 1500.0
  n_routes: 56
  n_vehicles: 133
vtype:
  id: paper_car
  max_speed_mps: 26.82
  accel_mps2: 1.006
  decel_mps2: 4.572
