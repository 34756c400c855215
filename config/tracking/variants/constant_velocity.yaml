# Per-particle velocity state (beyond the thesis): the default reading with the particle
# filter's nearly-constant-velocity motion model (each particle carries (x, y, vx, vy); v-hat is
# the weighted particle velocity) instead of the running-average velocity of Eqs. 5.1-5.2.
# q and the initial velocity sigma: docs/fidelity/tracking_planner.md, "Per-particle velocity state".
base: ../trials.yaml
overrides:
  tracker: {filter: {motion_model: constant_velocity, cv_accel_psd_m2_s3: 2.0e-3, cv_initial_velocity_sigma_mps: 1.5}}
