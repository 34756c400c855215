# A 4 x 4-cell search (40 m cells) for the end-to-end rostests: the thesis's mission (3
# boustrophedon sweeps of energy, 2 replans, Q-learning with reward gain 6, gamma 0.5) on a
# quarter of the area, so each environment runs in well under a minute of wall time.
grid: {nx: 4, ny: 4, cell_size_m: 40.0}
