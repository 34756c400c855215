name: usv
type: usv
usv:
  max_sped_mps: 2.0
