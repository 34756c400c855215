name: uuv1
type: uuv
seed: 3
step_s: 0.1
initial_pose: {x: 0.0, y: 0.0, z: -2.0, yaw: 0.0}
uuv:
  cruise_speed_mps: 1.5
  max_speed_mps: 2.0
  acceptance_radius_m: 2.0
  dead_reckoning: {drift_fraction: 0.01}
