# The search UUV for the end-to-end rostests: the shipped config/search/uuv1.yaml with a
# 3 m/s cruise speed, so a mission takes less sim time. Speed changes only the timing: the
# planner's energy model (search_defaults.yaml) and therefore the plan are unchanged.
name: uuv1
type: uuv
seed: 1
step_s: 0.1
path_period_s: 2.0
initial_pose: {x: 20.0, y: 20.0, z: -10.0, yaw: 0.0}
uuv:
  cruise_speed_mps: 3.0
  max_speed_mps: 3.0
  max_accel_mps2: 1.0
  max_turn_rate_rad_s: 0.6
  max_depth_rate_mps: 1.0
  acceptance_radius_m: 3.0
  dead_reckoning: {enabled: false, drift_fraction: 0.0, direction_walk_rad_per_sqrt_m: 0.0, initial_sigma_m: 0.0}
