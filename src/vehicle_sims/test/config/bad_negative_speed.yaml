name: uuv2
type: uuv
uuv:
  cruise_speed_mps: -1.0
