# vehicle_sims/vehicle_sim_node: quadrotor UAV (holonomic in xy; z = altitude).
name: uav
type: uav
step_s: 0.05
initial_pose: {x: 0.0, y: 0.0, z: 0.0, yaw: 0.0}
uav:
  cruise_speed_mps: 3.0
  max_speed_mps: 5.0
  max_accel_mps2: 2.0
  max_climb_rate_mps: 1.5
  max_yaw_rate_rad_s: 1.0
  min_altitude_m: 0.0
  max_altitude_m: 120.0
  acceptance_radius_m: 1.0
