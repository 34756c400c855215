# Sensitivity variant of trials.yaml (same 38 trials) with the two acoustic readings under
# which the thesis's detection ranges (~3.5-4 km, Sec. 5.3) are reproduced:
#   - broadside target strength 25 dB ("a typical value for the broadside ... is 25 dB",
#     Sec. 5.2.1), the aspect shape of Eq. 5.6 kept;
#   - Table 5.5's environments with pure cylindrical spreading, Eq. 5.8 (10 log10 R).
# Everything else is as in trials.yaml. Format: `base` imports a trials file, `overrides`
# applies default sections to every trial, `environment_overrides` applies `acoustics` keys
# to the trials of one environment.
#   rosrun tracking_planner tracking_trials --all --trials-file <this file>
base: trials.yaml
overrides:
  acoustics:
    target: {broadside_ts_db: 25.0}
environment_overrides:
  cylindrical_85: {spreading: cylindrical}
  cylindrical_110: {spreading: cylindrical}
