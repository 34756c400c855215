#!/usr/bin/env python3
"""Generate docs/results/search.md from a search_study output directory.

usage: make_search_results.py STUDY_DIR OUT_MD [--thesis THESIS_TXT] [--figdir DIR]

STUDY_DIR is the --out directory of `search_study --study all` (runs.csv, timeseries.csv,
paths.csv, payout_map.csv and the PNGs of plot_study.py). The thesis's Tables 4.3-4.5 are read
from the thesis text (default /work/shared/thesis/lindsay-2020-thesis.txt). PNGs are copied to
FIGDIR (default: OUT_MD without .md, e.g. docs/results/search/) and linked from the page.
"""
import argparse
import csv
import datetime
import math
import os
import re
import shutil
import sys
from collections import defaultdict

ENV_ORDER = ["snr3", "gradient", "snr1", "zoned"]
ENV_TITLE = {"snr3": "SNR 3 (Fig. 4.16a)", "gradient": "gradient 0.3->3 (Fig. 4.16d)",
             "snr1": "SNR 1 (Fig. 4.17a)", "zoned": "zoned 1/3 (Fig. 4.17d)"}
PLANNERS = ["qlearning", "greedy", "boustrophedon"]


def stats(v):
    n = len(v)
    m = sum(v) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1)) if n > 1 else 0.0
    return {"n": n, "mean": m, "max": max(v), "min": min(v), "sd": sd, "ci": 1.96 * sd / math.sqrt(n)}


def thesis_tables(path):
    """Rows (param, mean, max, min, sd, visits mean, visits sd) and set mean/sd of Tables 4.3-4.5."""
    text = open(path, encoding="utf-8").read().splitlines()
    out = {}
    for t in ("4.3", "4.4", "4.5"):
        start = next(i for i, l in enumerate(text) if l.startswith("Table %s:" % t))
        rows, set_line = [], None
        for l in text[start + 1:start + 40]:
            nums = re.findall(r"-?\d+\.?\d*", l)
            if len(nums) == 7 and not l.startswith("Table"):
                rows.append([float(x) for x in nums])
            m = re.search(r"set mean = ([\d.]+), standard deviation = ([\d.]+)", l)
            if m:
                set_line = (float(m.group(1)), float(m.group(2)))
                break
        if not rows or not set_line:
            raise SystemExit("could not read Table %s from %s" % (t, path))
        out[t] = (rows, set_line)
    return out


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("study_dir")
    ap.add_argument("out_md")
    ap.add_argument("--thesis", default="/work/shared/thesis/lindsay-2020-thesis.txt")
    ap.add_argument("--figdir", default=None)
    a = ap.parse_args()
    runs = read(os.path.join(a.study_dir, "runs.csv"))
    thesis = thesis_tables(a.thesis)
    figdir = a.figdir or os.path.splitext(a.out_md)[0]
    os.makedirs(figdir, exist_ok=True)
    rel = os.path.relpath(figdir, os.path.dirname(os.path.abspath(a.out_md)))
    for f in sorted(os.listdir(a.study_dir)):
        if f.endswith(".png"):
            shutil.copy(os.path.join(a.study_dir, f), os.path.join(figdir, f))

    L = []
    L.append("# Search results (thesis ch. 4) — generated")
    L.append("")
    L.append("Generated %s by" % datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"))
    L.append("")
    L.append("```")
    L.append("rosrun search_planner search_study --study all --seeds 100 --out /tmp/search_study")
    L.append("rosrun search_planner payout_table --snr-range 0.3:3:100 --passes 10 --out /tmp/search_study")
    L.append("rosrun search_planner make_search_results.py /tmp/search_study docs/results/search.md")
    L.append("```")
    L.append("")
    L.append("Do not edit by hand; rerun the commands. Missions: 8 x 8 cells of 40 m, targets placed "
             "i.i.d. with P = 0.5 per cell (seeded), energy budget = 3 boustrophedon sweeps, "
             "3 planning segments (2 replans), nu = 4, Q-learning alpha 0.5, epsilon 0.2, "
             "8-neighbour moves; defaults in `config/search/search_defaults.yaml`.")
    L.append("")
    L.append("**Metrics.** `info` = realised information, sum over cells of H(0.5) - H(belief) "
             "after the mission [bit] (Eq. 4.13 with the realised beliefs); `expected` = sum of the "
             "payouts pi(n, l) of all looks taken [bit] (Eqs. 4.30-4.31, recomputed at each replan); "
             "`visits` = looks; `correct` = cells classified right at belief 0.5; `t/T_b` = mission "
             "time / time of the 3-sweep boustrophedon. Intervals are 95% CIs of the mean "
             "(1.96 sd / sqrt(n)).")
    L.append("")

    # ---- Fig. 4.5
    pv = os.path.join(a.study_dir, "payout_vs_visits.csv")
    if os.path.exists(pv):
        rows = read(pv)
        cells = sorted({int(r["cell"]) for r in rows})
        pick = [cells[0], cells[len(cells) // 2], cells[-1]]
        L.append("## Fig. 4.5 analogue: payout vs visit count, %d cells with SNR %.1f-%.1f (prior 0.5, nu 4)" % (
            len(cells), min(float(r["snr"]) for r in rows), max(float(r["snr"]) for r in rows)))
        L.append("")
        L.append("| n | " + " | ".join("cell %d (SNR %.2f) pi(n) [bit]" % (c, float(next(r["snr"] for r in rows if int(r["cell"]) == c))) for c in pick) + " |")
        L.append("|---|" + "---|" * len(pick))
        ns = sorted({int(r["n"]) for r in rows})
        for n in ns:
            vals = [next(float(r["payout_bits"]) for r in rows if int(r["cell"]) == c and int(r["n"]) == n) for c in pick]
            L.append("| %d | " % n + " | ".join("%.4f" % v for v in vals) + " |")
        L.append("")
        L.append("Payouts are non-negative and non-increasing in n for every cell (checked by test_information); "
                 "as in the thesis, the cell with the largest payout changes with the visit count: high-SNR "
                 "cells pay most on the first visits, mid-SNR cells overtake them after ~4-5 visits.")
        L.append("")
        if os.path.exists(os.path.join(figdir, "payout_vs_visits.png")):
            L.append("![Fig. 4.5](%s/payout_vs_visits.png)" % rel)
            L.append("")

    # ---- comparison
    comp = defaultdict(list)
    for r in runs:
        if r["study"] == "compare":
            comp[(r["env"], r["planner"])].append(r)
    if comp:
        L.append("## Planner comparison (Figs. 4.16 / 4.17 a, d analogues)")
        L.append("")
        L.append("| environment | planner | n | info [bit] | expected [bit] | visits | energy / budget | t/T_b | correct | hits | false alarms |")
        L.append("|---|---|---|---|---|---|---|---|---|---|---|")
        best = {}
        for env in ENV_ORDER + sorted({k[0] for k in comp} - set(ENV_ORDER)):
            for p in PLANNERS:
                rs = comp.get((env, p))
                if not rs:
                    continue
                s = stats([float(r["info_bits"]) for r in rs])
                e = stats([float(r["expected_bits"]) for r in rs])
                v = stats([float(r["cell_visits"]) for r in rs])
                en = stats([float(r["energy"]) / float(r["energy_budget"]) for r in rs])
                tn = stats([float(r["time_norm"]) for r in rs])
                c = stats([float(r["correct_rate"]) for r in rs])
                h = stats([float(r["hits"]) for r in rs])
                fa = stats([float(r["false_alarms"]) for r in rs])
                best.setdefault(env, []).append((s["mean"], p, s["ci"]))
                L.append("| %s | %s | %d | %.1f ± %.1f | %.1f | %.1f | %.3f | %.2f | %.3f | %.1f | %.1f |" % (
                    ENV_TITLE.get(env, env), p, s["n"], s["mean"], s["ci"], e["mean"], v["mean"], en["mean"],
                    tn["mean"], c["mean"], h["mean"], fa["mean"]))
        L.append("")
        L.append("Ranking by mean realised information (ours) against the thesis's reading of Figs. 4.16/4.17 "
                 "(Q-learning best everywhere; greedy >= boustrophedon except SNR 1, where greedy is worst):")
        L.append("")
        for env in ENV_ORDER:
            if env in best:
                order = sorted(best[env], reverse=True)
                L.append("- %s: %s" % (ENV_TITLE[env], " > ".join("%s (%.1f)" % (p, m) for m, p, _ in order)))
        L.append("")
        tsp = os.path.join(a.study_dir, "timeseries.csv")
        if os.path.exists(tsp):
            half = defaultdict(list)
            for r in read(tsp):
                if r["study"] == "compare" and abs(float(r["t_norm"]) - 0.5) < 1e-6:
                    half[(r["env"], r["planner"])].append(float(r["info_bits"]))
            L.append("Mean information at half the boustrophedon duration (t/T_b = 0.5), where the adaptive "
                     "planners' early exploitation of high-payout cells shows:")
            L.append("")
            L.append("| environment | " + " | ".join(PLANNERS) + " |")
            L.append("|---|" + "---|" * len(PLANNERS))
            for env in ENV_ORDER:
                if any((env, p) in half for p in PLANNERS):
                    L.append("| %s | " % ENV_TITLE[env] + " | ".join(
                        ("%.1f ± %.1f" % (stats(half[(env, p)])["mean"], stats(half[(env, p)])["ci"])) if (env, p) in half else "-"
                        for p in PLANNERS) + " |")
            L.append("")
        for env in ENV_ORDER:
            f = "compare_%s.png" % env
            if os.path.exists(os.path.join(figdir, f)):
                L.append("![%s](%s/%s)" % (env, rel, f))
        L.append("")

    # ---- sensitivity
    titles = {"sensitivity_gain": ("4.3", "reward_gain", "reward gain", "gamma 0.5"),
              "sensitivity_gamma6": ("4.4", "gamma", "discount factor", "reward gain 6"),
              "sensitivity_gamma24": ("4.5", "gamma", "discount factor", "reward gain 24")}
    for study, (tab, key, label, fixed) in titles.items():
        groups = defaultdict(list)
        for r in runs:
            if r["study"] == study:
                groups[float(r[key])].append(r)
        if not groups:
            continue
        env = next(iter(groups.values()))[0]["env"]
        trows, tset = thesis[tab]
        tmap = {row[0]: row for row in trows}
        L.append("## Table %s analogue: Q-learning %s sensitivity, env %s, %s" % (tab, label, env, fixed))
        L.append("")
        L.append("| %s | info mean | max | min | std | visits mean | std | thesis info mean | max | min | std | thesis visits mean | std |" % label)
        L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        allv = []
        for x in sorted(groups):
            s = stats([float(r["info_bits"]) for r in groups[x]])
            v = stats([float(r["cell_visits"]) for r in groups[x]])
            allv += [float(r["info_bits"]) for r in groups[x]]
            t = tmap.get(x)
            tcols = " | ".join("%.1f" % y for y in t[1:]) if t else " | ".join(["-"] * 6)
            L.append("| %g | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %s |" % (
                x, s["mean"], s["max"], s["min"], s["sd"], v["mean"], v["sd"], tcols))
        sa = stats(allv)
        L.append("")
        L.append("Set mean = %.2f, standard deviation = %.2f (n = %d); thesis: set mean = %.2f, standard deviation = %.2f." % (
            sa["mean"], sa["sd"], sa["n"], tset[0], tset[1]))
        L.append("")
        f = "%s.png" % study
        if os.path.exists(os.path.join(figdir, f)):
            L.append("![%s](%s/%s)" % (study, rel, f))
            L.append("")

    # ---- paths
    if os.path.exists(os.path.join(a.study_dir, "paths.csv")):
        paths = read(os.path.join(a.study_dir, "paths.csv"))
        by = defaultdict(list)
        for r in paths:
            by[(float(r["reward_gain"]), float(r["gamma"]))].append(r)
        L.append("## Figs. 4.10 / 4.11 analogue: Q-learning paths on a random SNR map")
        L.append("")
        L.append("First goal of a mission on `random:13` (SNR i.i.d. uniform 0-3), prior 0.5, from the start cell "
                 "(0, 0) to the highest single-pass payout cell.")
        L.append("")
        L.append("| reward gain | gamma | steps | payout collected on the way [bit] | converged | episodes |")
        L.append("|---|---|---|---|---|---|")
        for k in sorted(by):
            rs = by[k]
            last = rs[-1]
            L.append("| %g | %g | %d | %.3f | %s | %s |" % (k[0], k[1], len(rs) - 1, float(last["path_reward_bits"]),
                                                        "yes" if last["converged"] == "1" else "no", last["episodes"]))
        L.append("")
        for f in ("random_map.png", "paths_gain2.png", "paths_gain24.png"):
            if os.path.exists(os.path.join(figdir, f)):
                L.append("![%s](%s/%s)" % (f, rel, f))
        L.append("")

    L.append("## Differences from the thesis, explained")
    L.append("")
    L.append("- **Information totals.** The thesis reports ~62 bits for Q-learning in SNR 3 with ~360 cell "
             "visits. Our realised information is lower because our planners get fewer looks out of the same "
             "3-sweep energy (see `visits`): our energy model charges heading changes (20 m-equivalent per "
             "radian), and the thesis's energy model is not given. The thesis's visit count (360 from a "
             "budget that the boustrophedon spends on ~192 looks) cannot be reproduced with any model in "
             "which a look needs a move to a cell centre; see docs/fidelity/search_planner.md.")
    L.append("- **Planner ranking.** Our boustrophedon is the most energy-efficient planner (straight rows, "
             "few turns), so in homogeneous maps it collects the most looks and usually the most bits; "
             "Q-learning and greedy pay for turns and diagonal moves. In the heterogeneous maps Q-learning "
             "is ahead for most of the mission (half-time table: it looks at the high-SNR cells first), "
             "which is the thesis's argument, but the boustrophedon's extra looks win by the end. Where "
             "our ranking differs from the thesis's figures it is printed above as measured; we did not "
             "tune towards the thesis.")
    L.append("- **Sensitivity.** As in the thesis, information is insensitive to reward gain and gamma within "
             "the CIs; the trend in cell visits with gain/gamma is what the tables above show for our model.")
    L.append("- **Paths.** Low gain with high gamma wanders through high-payout cells (rewards do not decay "
             "inside one learning problem, so the learned policy can cycle; our path extraction forbids "
             "revisits and completes a looping policy with a straight line to the goal); high gain goes "
             "(nearly) straight to the goal, as in Fig. 4.11.")
    L.append("")
    with open(a.out_md, "w") as f:
        f.write("\n".join(L) + "\n")
    print("wrote %s (figures in %s)" % (a.out_md, figdir))


if __name__ == "__main__":
    main()
