# The 2.4 m x 1.4 m x 0.4 m barge (thesis Sec. 3.3.2) in the 15 m Aquatron tank.
target:
  name: barge
  reported:                   # what the command ship tells mrobot
    x: 0.3
    y: 0.2
    length_m: 2.4
    width_m: 1.4
    height_m: 0.2             # freeboard (half of the 0.4 m hull depth)
    draft_m: 0.2
    uncertainty_m: 0.6
  max_footprint_offset_m: 1.5
target_truth:                 # ground truth rendered by uav_camera_sim_node
  x: 0.6
  y: 0.4
  yaw_rad: 0.35
  length_m: 2.4
  width_m: 1.4
  height_m: 0.2
  draft_m: 0.2
