name: usv
type: usv
step_s: 0.1
initial_pose: {x: 10.0, y: -5.0, z: 0.0, yaw: 0.0}
usv:
  max_speed_mps: 1.5
  max_turn_rate_rad_s: 0.35
