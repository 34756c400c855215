# vehicle_sims/vehicle_sim_node: planar USV (the CNA of thesis ch. 3). Besides waypoints it
# obeys `cmd_heading` (std_msgs/Float64, rad ENU) at the speed of the last `cmd_vel`
# (geometry_msgs/Twist linear.x [m/s]; default cruise_speed_mps).
name: usv
type: usv
step_s: 0.1
initial_pose: {x: 0.0, y: 0.0, z: 0.0, yaw: 0.0}
usv:
  cruise_speed_mps: 1.0288    # 2 kn
  max_speed_mps: 1.5433       # 3 kn: ISL catamaran top speed (thesis sec. 3.3)
  min_speed_mps: 0.0
  max_accel_mps2: 0.3
  max_turn_rate_rad_s: 0.35   # also bounds the CNA planner's heading options (Algorithm 1)
  acceptance_radius_m: 3.0
