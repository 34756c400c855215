#!/usr/bin/env python3
"""Plot payout vs visit count (thesis Fig. 4.5) from payout_table --snr-range output.

usage: plot_payout.py payout_vs_visits.csv out.png
"""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    cells = {}
    with open(sys.argv[1]) as f:
        for row in csv.DictReader(f):
            c = int(row["cell"])
            cells.setdefault(c, (float(row["snr"]), [], []))
            cells[c][1].append(int(row["n"]))
            cells[c][2].append(float(row["payout_bits"]))
    snrs = [v[0] for v in cells.values()]
    lo, hi = min(snrs), max(snrs)
    cmap = plt.get_cmap("viridis")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for c in sorted(cells):
        s, n, p = cells[c]
        ax.plot(n, p, color=cmap((s - lo) / (hi - lo) if hi > lo else 0.5), lw=0.8)
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(lo, hi))
    fig.colorbar(sm, ax=ax, label="cell SNR (linear)")
    ax.set_xlabel("cell visitation count n")
    ax.set_ylabel("information payout pi(n) [bit]")
    ax.set_title("Payout vs visit count, %d cells (cf. thesis Fig. 4.5)" % len(cells))
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)


if __name__ == "__main__":
    main()
