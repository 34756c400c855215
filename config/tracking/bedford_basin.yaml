# Bedford Basin world of the chapter-5 tracking trials (thesis Sec. 5.2, Figs. 5.8/5.9,
# Tables 5.2/5.3). The coordinates below are the thesis's frame (Fig. 5.8): x along the
# basin's long side, origin at the entrance from the Narrows, metres; on tf it is the frame
# `basin`, rotated in the ENU `map` (x east, y north, origin at the datum) as `datum` says.
# Fig. 5.8/5.9 are not in the text; the boundary below is a simplified outline chosen to
# contain configurations 1/2 and trajectories T1-T3 (see docs/fidelity/tracking_planner.md).
#
# Sections:
#   datum           map origin (WGS 84) and the bearing of the world's x axis (REP 105)
#   boundary        polygon [[x, y], ...] (m)
#   defaults        every MissionConfig section with its default (trials may override any)
#   configurations  beacon / UUV start positions per configuration (Table 5.2)
#   trajectories    target trajectories (Table 5.3); heading_change_deg + = port (CCW)
#   environments    acoustic environments (spreading law + ambient noise level)

# The entrance from the Narrows (the map origin), and the long side's bearing, clockwise from
# true north (x toward Bedford): not given in the thesis (Fig. 5.8 is not in the text). Source:
# the basin "is oriented northwest-southeast, measuring approximately 8 km long and 5 km wide"
# (Wikipedia, "Bedford Basin"; the outline below is 8.3 x 4.9 km); the bearing of its long
# axis from the Narrows' north mouth toward Bedford was read off a chart: 330 deg, good to
# about +-10 deg. tf: map -> basin yaw = 90 - 330 = -240 deg (x_bearing_deg 90, x east, would
# be the ENU map itself). Only where the world appears on a chart (rviz's `map`, a geodetic
# conversion) depends on them, no result does: the trials run in `basin` coordinates
# (docs/fidelity/tracking_planner.md, "World datums").
datum:
  latitude_deg: 44.6815
  longitude_deg: -63.6235
  altitude_m: 0.0
  frame: basin
  x_bearing_deg: 330.0

boundary:
  - [-300, 200]
  - [600, -200]
  - [3000, -300]
  - [6000, 0]
  - [8000, 800]
  - [8300, 2500]
  - [7500, 4200]
  - [5000, 4600]
  - [2500, 4200]
  - [800, 3300]
  - [-300, 1800]

defaults:
  mission:
    ping_period_s: 10.0          # all three sensors ping together (not given in the thesis)
    first_ping_s: 1.0
    max_duration_s: 12000.0      # cap; the mission normally ends when the target reaches end_x
    sample_period_s: 1.0         # RMSE sampled each second (Sec. 5.3)
    planning_period_s: 1.0       # how often the UUV planner is asked for a plan
    waypoint_acceptance_m: 5.0
    lead_index: 0                # UUV 1 / beacon 1 receives all reports
    detection_dof: 4             # chi-squared nu of the ROC (Eq. 4.4)
    detection_prior: 0.5         # prior of the information measure (Eq. 4.30)
    policy: qlearning            # planner for --solution uuv when the UUVs move
  acoustics:
    frequency_khz: 24.0          # WHOI micromodem
    power_w: 100.0               # -> SL = 190.8 dB (Eq. 5.5)
    temperature_c: 10.0
    salinity_ppt: 35.0
    ph: 8.0
    depth_m: 40.0                # constant-depth channel
    transition_range_m: 40.0     # mixed spreading: spherical to the 40 m depth, cylindrical beyond
    # absorption_override_db_per_km: 3.0   # uncomment to bypass Ainslie & McColm
    target:                      # Victoria-class submarine as a prism (Eq. 5.6)
      length_m: 70.86
      beam_m: 7.6
      draught_m: 5.5
      aspect_model: facet        # facet | projected
      broadside_ts_db: 25.0      # Sec. 5.2.1 "typical broadside" TS (Eq. 5.6 shape shifted; none = Eq. 5.6 as is, 14.9 dB)
      # broadside_ts_db: 25.0    # uncomment to calibrate broadside TS to the thesis's 25 dB
  channel:
    sound_speed_mps: 1500.0
    range_sigma_m: 1.0           # "1 m variance" -> sigma = 1 m
    max_range_m: 6000.0          # listening window; false-alarm ranges uniform in it
    comm_snr_threshold_db: 0.0   # "SNR above 1" read as linear 1 = 0 dB
    modem_latency_s: 0.0
  tracker:
    mode: trilateration          # trilateration (thesis) | ranges (range likelihoods)
    expected_reports: 3
    cycle_timeout_s: 10.0
    compensate_delay: false
    max_residual_sigma: 4.0
    reinit_gate_sigma: 6.0
    prior_position: [0.0, 1000.0]   # target known to enter from the Narrows
    prior_sigma_m: 300.0
    reinit_on_first_fix: true
    use_sensor_model: true       # ranges mode: detection probabilities + misses in the likelihood
    range_pair_fixes: true       # ranges mode: a two-range cycle gives both ring intersections as candidates
    pair_confirmations: 3        # ranges mode: chained far cycles that re-draw a lost cloud (>= 2)
    trilateration:
      max_gdop: 20.0
    filter:
      num_particles: 1000
      init_sigma_m: 10.0
      position_diffusion_m_per_sqrt_s: 1.0
      velocity_sigma_mps: 0.3
      unknown_velocity_sigma_mps: 1.5
      velocity_window_s: 120.0
      min_velocity_baseline_s: 5.0
      max_speed_mps: 5.0
      resample_ess_fraction: 1.0
      outlier_probability: 0.05
      outlier_extent_m: 6000.0
  pcrlb:
    accel_psd_m2_s3: 1.0e-4
    prior_position_sigma_m: 300.0
    prior_velocity_sigma_mps: 1.0
  planner:                       # Table 5.1, the qlearning planner's parameters
    max_lookahead: 7
    payout_map_m: 3000.0
    cell_m: 40.0
    gamma: 0.5
    reward_gain: 6.0
    epsilon: 0.4
    alpha: 0.1
    velocity_change_pct: 20.0
    heading_change_pct: 20.0
    # "20 % heading change" read as a 20 % change of the unit heading vector, |dh| >= 0.2 rad
    # (11.5 deg): 20 % of a 1 rad full scale. T2 / T3 turn 17 / 34 deg; a 180 deg full scale
    # (36 deg) let neither turn trigger a replan.
    heading_full_scale_deg: 57.29578

configurations:                  # Table 5.2
  "1": [[700, 700], [700, 2700], [2000, 2000]]      # yellow
  "2": [[1500, 700], [1500, 2700], [5700, 3000]]    # green

trajectories:                    # Table 5.3 (start and end_x chosen, see fidelity doc)
  T1: {start: [0, 1000], initial_heading_deg: 9.0, change_x_m: 4000.0, heading_change_deg: 0.0, end_x_m: 7000.0}
  T2: {start: [0, 1000], initial_heading_deg: 0.0, change_x_m: 4000.0, heading_change_deg: 17.0, end_x_m: 7000.0}
  T3: {start: [0, 1000], initial_heading_deg: 32.0, change_x_m: 4000.0, heading_change_deg: -34.0, end_x_m: 7000.0}

environments:
  # Default acoustic reading "thesis-calibrated" (docs/fidelity/tracking_planner.md, decided
  # equation by equation): Table 5.4 spherical spreading (Eq. 5.7) with the absorption its own
  # one-way SNR column implies (42.2 / 17.2 dB at 6 km for NL 55 / 80 -> 3.007 dB/km);
  # Table 5.5 cylindrical spreading as written (Eq. 5.8) with Ainslie & McColm (4.72 dB/km),
  # because that column is not self-consistent (26.1 vs -1.3 dB for a 25 dB step in NL).
  # The literal reading (trials_literal.yaml) uses Eq. 5.6 TS and Ainslie & McColm everywhere.
  spherical_55: {spreading: spherical, noise_level_db: 55.0, absorption_override_db_per_km: 3.007}  # Table 5.4
  spherical_80: {spreading: spherical, noise_level_db: 80.0, absorption_override_db_per_km: 3.007}
  cylindrical_85: {spreading: cylindrical, noise_level_db: 85.0}                                    # Table 5.5
  cylindrical_110: {spreading: cylindrical, noise_level_db: 110.0}
