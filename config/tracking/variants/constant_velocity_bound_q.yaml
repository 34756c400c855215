# Per-particle velocity state with the acceleration spectral density of the motion model the
# PCRLB assumes (pcrlb.accel_psd_m2_s3 = 1e-4 m^2/s^3, bedford_basin.yaml), so that RMSE/PCRLB
# compares the filter with the bound of its own model; the physics-derived q of
# constant_velocity.yaml is the other setting. docs/fidelity/tracking_planner.md,
# "Per-particle velocity state".
base: ../trials.yaml
overrides:
  tracker: {filter: {motion_model: constant_velocity, cv_accel_psd_m2_s3: 1.0e-4, cv_initial_velocity_sigma_mps: 1.5}}
