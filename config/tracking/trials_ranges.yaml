# Variant of trials.yaml (same trials 0-39): the particle filter fuses the range likelihoods
# directly (tracker.mode: ranges), so one or two delivered ranges also update the estimate,
# instead of the thesis's trilateration of three ranges.
#   rosrun tracking_planner tracking_trials --all --trials-file <this file>
base: trials.yaml
overrides:
  tracker: {mode: ranges}
