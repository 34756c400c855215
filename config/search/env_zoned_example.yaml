# Example user SNR map for search_study --env / ~env (row-major, iy = 0 = south row first).
nx: 8
ny: 8
cell_size_m: 40.0
snr: [3, 3, 3, 3, 1, 1, 1, 1,
      3, 3, 3, 3, 1, 1, 1, 1,
      3, 3, 3, 3, 1, 1, 1, 1,
      3, 3, 3, 3, 1, 1, 1, 1,
      1, 1, 1, 1, 3, 3, 3, 3,
      1, 1, 1, 1, 3, 3, 3, 3,
      1, 1, 1, 1, 3, 3, 3, 3,
      1, 1, 1, 1, 3, 3, 3, 3]
