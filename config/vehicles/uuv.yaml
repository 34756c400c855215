# vehicle_sims/vehicle_sim_node: UUV (kinematic, dead reckoning). Load as private params:
#   <node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" ns="uuv1">
#     <rosparam command="load" file="$(find ...)/config/vehicles/uuv.yaml"/>
# Units: SI, angles in rad, map frame ENU (z = -depth). Unknown keys are rejected.
name: uuv1                    # required: tf prefix (uuv1/base_link); [A-Za-z][A-Za-z0-9_]*
type: uuv                     # required: uuv | usv | uav | target
seed: 1                       # seeds the dead-reckoning drift (same seed -> same drift)
step_s: 0.1                   # [s] sim-time step of the model (timer period)
publish_period_s: 0.0         # [s] odom / odom_estimate / tf period, 0 = every step
path_period_s: 1.0            # [s] period of the `path` samples
path_max_poses: 10000         # the oldest path poses are dropped beyond this
frame_id: map
initial_pose: {x: 700.0, y: 700.0, z: -10.0, yaw: 0.0}   # thesis Table 5.2 config 1, UUV 1
uuv:
  cruise_speed_mps: 1.0288    # 2 kn (thesis ch. 5)
  max_speed_mps: 1.5433       # 3 kn
  min_speed_mps: 0.0          # hover-capable (IMOTUS)
  max_accel_mps2: 0.2
  max_turn_rate_rad_s: 0.2
  max_depth_rate_mps: 0.5
  max_depth_m: 200.0
  acceptance_radius_m: 5.0    # default when a waypoint's acceptance_radius_m <= 0
  dead_reckoning:
    enabled: true
    drift_fraction: 0.03      # error growth per metre travelled (INS: 2-5 %, thesis ch. 1)
    direction_walk_rad_per_sqrt_m: 0.01   # random walk of the world-frame drift direction
    initial_sigma_m: 0.0
