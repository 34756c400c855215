# vehicle_sims/vehicle_sim_node: tracked target (thesis ch. 5, Table 5.3 trajectory T2:
# initial heading 0 deg, port 17 deg at x = 4000 m).
# mode: scripted (legs) | waypoints (list below) | stationary.
# A leg fires when its trigger holds: x_ge / x_le / y_ge / y_le [m] or time_ge [s since start];
# give exactly one of heading_rad, heading_deg (absolute ENU) or heading_change_rad,
# heading_change_deg (+ = port / CCW); optional speed_mps changes the speed.
name: target
type: target
step_s: 0.1
initial_pose: {x: 0.0, y: 1700.0, z: 0.0, yaw: 0.0}
target:
  mode: scripted
  speed_kn: 2.0               # or speed_mps (1 kn = 0.5144 m/s)
  max_turn_rate_rad_s: 0.0    # 0 = instantaneous heading changes
  acceptance_radius_m: 10.0
  legs:
    - {trigger: x_ge, value: 4000.0, heading_change_deg: 17.0}
  # mode: waypoints uses:
  # waypoints:
  #   - {x: 2000.0, y: 1500.0}
  #   - {x: 6000.0, y: 2500.0, speed_mps: 2.0}
