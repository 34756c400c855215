# The ISL catamaran USV as a target (thesis Sec. 3.3.2) in the Aquatron tank: two pontoons
# and the aluminium frame holding them together.
target:
  name: usv
  reported:
    x: -0.2
    y: 0.3
    length_m: 1.8
    width_m: 1.2
    height_m: 0.45
    draft_m: 0.2
    uncertainty_m: 0.6
  max_footprint_offset_m: 1.5
target_truth:
  x: 0.1
  y: 0.5
  yaw_rad: -0.6
  length_m: 1.8
  width_m: 1.2
  height_m: 0.45
  draft_m: 0.2
  # parts: centre_x, centre_y, length_m, width_m, z_min_m, z_max_m (target frame)
  parts: [0.0,  0.45, 1.8, 0.3, -0.2, 0.15,
          0.0, -0.45, 1.8, 0.3, -0.2, 0.15,
          0.0,  0.0,  0.9, 1.2,  0.3, 0.45]
uuv_boustrophedon:
  swath_width_m: 0.5
