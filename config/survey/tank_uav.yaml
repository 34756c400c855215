# vehicle_sim_node config of the survey UAV (tank). Keys: vehicle_sims param_loader.
name: uav
type: uav
seed: 21
step_s: 0.05
initial_pose: {x: -4.0, y:  2.5, z:  0.3, yaw: 0.0}
uav:
  cruise_speed_mps: 0.8
  max_climb_rate_mps: 1.0
