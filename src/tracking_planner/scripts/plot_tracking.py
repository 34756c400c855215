#!/usr/bin/python3
"""Plots like thesis Fig. 5.11 from tracking_trials run CSVs: per trial, the target track and
estimate(s) in the plane (left) and the estimate error against time with the PCRLB (right).

  plot_tracking.py --runs DIR/runs --trials 1,2,3,7,8,9 --seed 1 --out fig.png
         [--solutions lbl,uuv] [--title TEXT] [--dpi 110]
"""
import argparse
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    cols = {k: [float(r[k]) for r in rows] for k in rows[0].keys()} if rows else {}
    return cols


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", required=True, help="directory with trial<K>_<solution>_seed<S>.csv")
    ap.add_argument("--trials", required=True, help="comma-separated trial ids")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--solutions", default="lbl,uuv")
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--dpi", type=int, default=110)
    a = ap.parse_args()
    trials = [int(t) for t in a.trials.split(",")]
    sols = a.solutions.split(",")
    fig, axes = plt.subplots(len(trials), 2, figsize=(12, 2.6 * len(trials)), squeeze=False)
    colours = {"lbl": "tab:red", "uuv": "tab:blue"}
    found = False
    for row, k in enumerate(trials):
        ax_xy, ax_e = axes[row]
        truth_done = False
        for s in sols:
            p = os.path.join(a.runs, "trial%d_%s_seed%d.csv" % (k, s, a.seed))
            if not os.path.exists(p):
                continue
            found = True
            d = load(p)
            if not truth_done:
                ax_xy.plot(d["true_x"], d["true_y"], "k-", lw=1.5, label="target")
                truth_done = True
                for i in range(1, 10):
                    if "s%d_x" % i in d:
                        ax_xy.plot(d["s%d_x" % i][0], d["s%d_y" % i][0], "^", color="gold", mec="k")
            ax_xy.plot(d["est_x"], d["est_y"], "-", color=colours.get(s, "g"), lw=0.8, label="%s estimate" % s.upper())
            if s == "uuv":
                for i in range(1, 10):
                    if "s%d_x" % i in d:
                        ax_xy.plot(d["s%d_x" % i], d["s%d_y" % i], ":", color="tab:cyan", lw=0.8)
            ax_e.plot(d["t_s"], d["error_m"], "-", color=colours.get(s, "g"), lw=0.8, label="%s error" % s.upper())
            ax_e.plot(d["t_s"], d["pcrlb_m"], "--", color=colours.get(s, "g"), lw=0.8, alpha=0.6, label="%s PCRLB" % s.upper())
        ax_xy.set_title("trial %d" % k, fontsize=9)
        ax_xy.set_aspect("equal", adjustable="datalim")
        ax_xy.set_xlabel("x (m)")
        ax_xy.set_ylabel("y (m)")
        ax_e.set_yscale("log")
        ax_e.set_xlabel("time (s)")
        ax_e.set_ylabel("error (m)")
        ax_e.grid(True, which="both", alpha=0.3)
        if row == 0:
            ax_xy.legend(fontsize=7)
            ax_e.legend(fontsize=7)
    if not found:
        sys.exit("plot_tracking.py: no run CSVs found in %s" % a.runs)
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=a.dpi)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
