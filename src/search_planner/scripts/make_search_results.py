#!/usr/bin/env python3
"""Generate docs/results/search.md from the committed search study CSVs.

usage: make_search_results.py --pack STUDY_DIR SWEEP_DIR DATA_DIR
       make_search_results.py DATA_DIR OUT_MD [--thesis THESIS_TXT] [--figdir DIR]

--pack copies the CSVs of `search_study --study all` (STUDY_DIR) and `search_study --study
sweep` (SWEEP_DIR) into DATA_DIR, keeping the columns the page uses and the time series at
t/T_b steps of 0.1, so they stay small enough to commit. The second form reads DATA_DIR
(runs.csv, timeseries.csv, paths.csv, paths_before.csv, payout_map.csv, payout_vs_visits.csv,
sweep_runs.csv) and writes OUT_MD and the sweep margin figure; PNGs found in DATA_DIR
(plot_study.py) are copied to FIGDIR (default: OUT_MD without .md). The thesis's Tables 4.3-4.5
are read from the thesis text (default /work/shared/thesis/lindsay-2020-thesis.txt).
"""
import argparse
import csv
import datetime
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
from collections import defaultdict

ENV_ORDER = ["snr3", "gradient", "snr1", "zoned"]
ENV_TITLE = {"snr3": "SNR 3 (Fig. 4.16a)", "gradient": "gradient 0.3->3 (Fig. 4.16d)",
             "snr1": "SNR 1 (Fig. 4.17a)", "zoned": "zoned 1/3 (Fig. 4.17d)"}
PLANNERS = ["qlearning", "qlearning_energy", "greedy", "boustrophedon"]
RUN_COLS = ["job", "study", "env", "planner", "seed", "reward_gain", "gamma", "turn_cost", "neighbours",
            "info_bits", "expected_bits", "cell_visits", "energy", "energy_budget", "time_norm",
            "correct_rate", "hits", "false_alarms", "goals", "episodes", "unconverged_goals",
            "looping_policies", "q_plans_flown"]
SWEEP_COLS = ["env", "planner", "seed", "turn_cost", "neighbours", "info_bits", "expected_bits",
              "cell_visits", "energy", "energy_budget", "looping_policies", "q_plans_flown"]
FAMILY_ORDER = ["snr3", "snr1", "gradient", "zoned", "random", "stripes", "checker"]
FAMILY_TITLE = {"snr3": "SNR 3", "snr1": "SNR 1", "gradient": "gradient", "zoned": "zoned",
                "random": "random (new map per seed)", "stripes": "stripes 0.3/3", "checker": "checker 0.3/3"}


def family(env):
    return "random" if env.startswith("random:") else env


def write_csv(path, rows, cols):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            w.writerow([r[c] for c in cols])


def pack(study_dir, sweep_dir, data_dir):
    os.makedirs(data_dir, exist_ok=True)
    write_csv(os.path.join(data_dir, "runs.csv"), read(os.path.join(study_dir, "runs.csv")), RUN_COLS)
    ts = [r for r in read(os.path.join(study_dir, "timeseries.csv"))
          if abs(float(r["t_norm"]) * 10 - round(float(r["t_norm"]) * 10)) < 1e-6]
    write_csv(os.path.join(data_dir, "timeseries.csv"), ts,
              ["study", "env", "planner", "seed", "t_norm", "info_bits"])
    for f in ("paths.csv", "payout_map.csv", "payout_vs_visits.csv"):
        if not os.path.exists(os.path.join(study_dir, f)):
            # every section of the page needs its CSV: a missing one is an error, not a gap
            sys.exit("make_search_results.py --pack: %s has no %s (run search_study --study all and "
                     "payout_table --snr-range 0.3:3:100 --passes 10 --out %s first)" % (study_dir, f, study_dir))
        shutil.copy(os.path.join(study_dir, f), os.path.join(data_dir, f))
    write_csv(os.path.join(data_dir, "sweep_runs.csv"), read(os.path.join(sweep_dir, "runs.csv")), SWEEP_COLS)
    for d, name in ((study_dir, "study_wall.csv"), (sweep_dir, "sweep_wall.csv")):
        if os.path.exists(os.path.join(d, "wall.csv")):
            shutil.copy(os.path.join(d, "wall.csv"), os.path.join(data_dir, name))
    print("packed %s and %s into %s" % (study_dir, sweep_dir, data_dir))


def paired(a, b):
    """Mean and 95 % half-width of the paired difference a - b (same seeds, same targets)."""
    d = [x - y for x, y in zip(a, b)]
    s = stats(d)
    return s["mean"], s["ci"], s["n"]


def n_seeds_of(margins):
    return max((m[2] for m in margins.values()), default=0)


def verdict(m, ci, n):
    if n < 10:
        return "untestable"
    if m - ci > 0:
        return "better"
    if m + ci < 0:
        return "worse"
    return "tie"


def sweep_section(sweep, figdir, rel):
    """Margin table and figure of the turn cost x action set x map sweep; returns lines."""
    L = []
    by = defaultdict(dict)  # (family, nb, tc, planner) -> {seed: info}
    for r in sweep:
        by[(family(r["env"]), int(r["neighbours"]), float(r["turn_cost"]), r["planner"])][int(r["seed"])] = float(r["info_bits"])
    fams = [f for f in FAMILY_ORDER if any(k[0] == f for k in by)]
    nbs = sorted({k[1] for k in by})
    tcs = sorted({k[2] for k in by})
    learners = [p for p in ("qlearning", "qlearning_energy") if any(k[3] == p for k in by)]
    margins = {}
    for f in fams:
        for nb in nbs:
            for tc in tcs:
                base_b = by.get((f, nb, tc, "boustrophedon"), {})
                base_g = by.get((f, nb, tc, "greedy"), {})
                for p in learners:
                    q = by.get((f, nb, tc, p), {})
                    for name, ref in (("B", base_b), ("G", base_g)):
                        seeds = sorted(set(q) & set(ref))
                        margins[(f, nb, tc, p, name)] = paired([q[s] for s in seeds], [ref[s] for s in seeds])
    n_seeds = max((m[2] for m in margins.values()), default=0)
    L.append("## Sensitivity to the open choices: turn cost x action set x map")
    L.append("")
    L.append("Every planner flies the same seeds (same targets, same sensor draws) at each setting; a margin "
             "is the mean paired difference of realised information [bit] with its 95 %% interval "
             "(1.96 sd / sqrt(n) of the per-seed differences, n = %d seeds). Verdict: `better` / `worse` when "
             "the interval excludes 0, `tie` otherwise. Q = Algorithm 2 Q-learning (`qlearning`), E = the "
             "energy-aware variant (`qlearning_energy`), B = boustrophedon, G = greedy. The action set "
             "applies to the Q-learning planners (greedy flies straight to any cell, the boustrophedon "
             "along rows)." % n_seeds)
    L.append("")
    hdr = "| map | neighbours | turn cost [m/rad] |"
    sep = "|---|---|---|"
    for p in learners:
        t = "Q" if p == "qlearning" else "E"
        hdr += " %s - B [bit] | %s - G [bit] |" % (t, t)
        sep += "---|---|"
    L.append(hdr)
    L.append(sep)
    counts = defaultdict(lambda: defaultdict(int))
    for f in fams:
        for nb in nbs:
            for tc in tcs:
                row = "| %s | %d | %g |" % (FAMILY_TITLE.get(f, f), nb, tc)
                for p in learners:
                    for name in ("B", "G"):
                        m, ci, n = margins[(f, nb, tc, p, name)]
                        v = verdict(m, ci, n)
                        counts[(p, name)][v] += 1
                        row += " %+.2f ± %.2f %s |" % (m, ci, v)
                L.append(row)
    L.append("")
    total = len(fams) * len(nbs) * len(tcs)
    for p in learners:
        for name, ref in (("B", "boustrophedon"), ("G", "greedy")):
            c = counts[(p, name)]
            L.append("- `%s` vs %s over the %d settings: better %d, tie %d, worse %d." % (
                p, ref, total, c["better"], c["tie"], c["worse"]))
    L.append("")
    # break-even turn cost of Algorithm 2 against the boustrophedon (4 neighbours)
    for nb in nbs:
        wins = []
        for f in fams:
            be = [tc for tc in tcs if verdict(*margins[(f, nb, tc, "qlearning", "B")]) == "better"] if "qlearning" in learners else []
            wins.append("%s: %s" % (FAMILY_TITLE.get(f, f), ("better at turn cost " + ", ".join("%g" % t for t in be)) if be else "never better"))
        L.append("- Algorithm 2 Q-learning vs boustrophedon, %d neighbours: %s." % (nb, "; ".join(wins)))
    L.append("")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2, len(fams), figsize=(3.2 * len(fams), 6.4), sharex=True, squeeze=False)
        styles = {("qlearning", 4): ("tab:blue", "--"), ("qlearning", 8): ("tab:blue", "-"),
                  ("qlearning_energy", 4): ("tab:red", "--"), ("qlearning_energy", 8): ("tab:red", "-")}
        for j, f in enumerate(fams):
            for i, name in enumerate(("B", "G")):
                ax = axes[i][j]
                ax.axhline(0.0, color="k", lw=0.8)
                for p in learners:
                    for nb in nbs:
                        ms = [margins[(f, nb, tc, p, name)] for tc in tcs]
                        col, ls = styles.get((p, nb), ("k", "-"))
                        ax.errorbar([t + (0.4 if p == "qlearning_energy" else 0) for t in tcs], [m[0] for m in ms],
                                    yerr=[m[1] for m in ms], color=col, ls=ls, marker="o", ms=3, capsize=2,
                                    label="%s, %d nb" % ("Q" if p == "qlearning" else "E", nb))
                ax.set_title("%s: %s" % (FAMILY_TITLE.get(f, f), "Q - boustrophedon" if name == "B" else "Q - greedy"), fontsize=9)
                if i == 1:
                    ax.set_xlabel("turn cost [m-equivalent/rad]")
                if j == 0:
                    ax.set_ylabel("information margin [bit]")
        axes[0][0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(figdir, "sweep_margins.png"), dpi=90)
        plt.close(fig)
        L.append("![sweep margins](%s/sweep_margins.png)" % rel)
        L.append("")
    except ImportError:
        L.append("(matplotlib missing: figure not drawn)")
        L.append("")
    return L, margins, fams, nbs, tcs, learners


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
    if len(sys.argv) == 5 and sys.argv[1] == "--pack":
        pack(sys.argv[2], sys.argv[3], sys.argv[4])
        return
    ap = argparse.ArgumentParser()
    ap.add_argument("study_dir")
    ap.add_argument("out_md")
    ap.add_argument("--thesis", default="/work/shared/thesis/lindsay-2020-thesis.txt")
    ap.add_argument("--figdir", default=None)
    ap.add_argument("--readme", default=None, help="README.md whose Ch. 4 claim row is rewritten from the data")
    a = ap.parse_args()
    runs = read(os.path.join(a.study_dir, "runs.csv"))
    thesis = thesis_tables(a.thesis)
    figdir = a.figdir or os.path.splitext(a.out_md)[0]
    os.makedirs(figdir, exist_ok=True)
    rel = os.path.relpath(figdir, os.path.dirname(os.path.abspath(a.out_md)))
    # Figures: plot_study.py (beside this script) on a scratch copy of the committed CSVs, and
    # plot_payout.py for Fig. 4.5; the PNGs go to FIGDIR.
    here = os.environ.get("SEARCH_PLANNER_SCRIPTS", os.path.dirname(os.path.realpath(__file__)))
    scratch = tempfile.mkdtemp(prefix="search_results_")
    try:
        for f in os.listdir(a.study_dir):
            if f.endswith(".csv"):
                shutil.copy(os.path.join(a.study_dir, f), os.path.join(scratch, f))
        subprocess.run([sys.executable, os.path.join(here, "plot_study.py"), scratch], check=True)
        pv = os.path.join(scratch, "payout_vs_visits.csv")
        if os.path.exists(pv):
            subprocess.run([sys.executable, os.path.join(here, "plot_payout.py"), pv,
                            os.path.join(scratch, "payout_vs_visits.png")], check=True)
        for f in sorted(os.listdir(scratch)):
            if f.endswith(".png"):
                shutil.copy(os.path.join(scratch, f), os.path.join(figdir, f))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    L = []
    L.append("# Search results (thesis ch. 4) — generated")
    L.append("")
    L.append("Generated %s by" % datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"))
    L.append("")
    L.append("```")
    L.append("rosrun search_planner search_study --study all --seeds 30 --threads 2 --out /tmp/search_study")
    L.append("rosrun search_planner payout_table --snr-range 0.3:3:100 --passes 10 --out /tmp/search_study")
    L.append("rosrun search_planner search_study --study sweep --maps snr3,snr1,gradient,zoned,random,stripes,checker \\")
    L.append("    --seeds 30 --threads 2 --out /tmp/search_sweep")
    L.append("rosrun search_planner make_search_results.py --pack /tmp/search_study /tmp/search_sweep docs/results/search/data")
    L.append("rosrun search_planner make_search_results.py docs/results/search/data docs/results/search.md")
    L.append("```")
    L.append("")
    L.append("The page is generated from the CSVs committed in `docs/results/search/data/` (the last command "
             "alone regenerates it from them).")
    L.append("")
    L.append("Do not edit by hand; rerun the commands. Missions: 8 x 8 cells of 40 m, targets placed "
             "i.i.d. with P = 0.5 per cell (seeded), energy budget = 3 boustrophedon sweeps, "
             "3 planning segments (2 replans), nu = 4, Q-learning alpha 0.5, epsilon 0.2, gain 6, gamma 0.5, "
             "8-neighbour moves, turn cost 20 m-equivalent/rad (the default reading, see below); defaults in "
             "`config/search/search_defaults.yaml`.")
    L.append("")
    L.append("**Metrics.** `info` = realised information, sum over cells of H(0.5) - H(belief) "
             "after the mission [bit] (Eq. 4.13 with the realised beliefs); `expected` = sum of the "
             "payouts pi(n, l) of all looks taken [bit] (Eqs. 4.30-4.31, recomputed at each replan); "
             "`visits` = looks; `correct` = cells classified right at belief 0.5; `t/T_b` = mission "
             "time / time of the 3-sweep boustrophedon. Intervals are 95% CIs of the mean "
             "(1.96 sd / sqrt(n)).")
    L.append("")

    # ---- the open choices: sweep, default reading, the claim
    sw = os.path.join(a.study_dir, "sweep_runs.csv")
    if os.path.exists(sw):
        SL, margins, fams, nbs, tcs, learners = sweep_section(read(sw), figdir, rel)
        L.append("## The thesis's claim, in the terms the data supports")
        L.append("")
        L.append("The thesis (ch. 4, conclusions) says: *\"the Q-Learning based planner showed improved information "
                 "gain performance compared to the boustrophedon and greedy approaches. This improvement was "
                 "observed for both homogeneous and variable SNR environments.\"* Two choices it leaves open "
                 "decide that comparison, so both are swept below:")
        L.append("")
        L.append("- **Action set.** *\"Specifically, an allowed action is the transition to any neighbouring "
                 "cell.\"* (Section 4.2.) A diagonal cell is a neighbouring cell, so the default is **8 "
                 "neighbours**; 4 neighbours is the named variant.")
        L.append("- **Turn cost.** *\"For a UUV under-way in a horizontal plane, the majority of the energy "
                 "consumption is due to surge, yet significant energy is still required for yaw control\"* "
                 "(Section 4.4.1), with no constant. The default is **20 m-equivalent per radian**: a 90 degree "
                 "turn (31 m) is significant yet less than the 40 m surge of one cell, so surge stays the "
                 "majority on any path of cell moves. The sweep covers 0-30 m/rad.")
        L.append("")
        tc0 = 20.0 if 20.0 in tcs else tcs[len(tcs) // 2]
        nb0 = 8 if 8 in nbs else nbs[-1]
        for p in learners:
            parts = []
            for name, ref in (("B", "boustrophedon"), ("G", "greedy")):
                vs = defaultdict(list)
                for f in fams:
                    m, ci, n = margins[(f, nb0, tc0, p, name)]
                    vs[verdict(m, ci, n)].append("%s %+.1f ± %.1f" % (FAMILY_TITLE.get(f, f), m, ci))
                parts.append("vs %s — %s" % (ref, "; ".join("%s: %s" % (k, ", ".join(v)) for k, v in sorted(vs.items()))))
            L.append("- Default reading (%d neighbours, %g m/rad), `%s`: %s." % (nb0, tc0, p, " | ".join(parts)))
        L.append("")
        if a.readme and os.path.exists(a.readme):
            cells = []
            for p in learners:
                for name, ref in (("B", "boustrophedon"), ("G", "greedy")):
                    c = defaultdict(int)
                    for f in fams:
                        for nb in nbs:
                            for tc in tcs:
                                c[verdict(*margins[(f, nb, tc, p, name)])] += 1
                    cells.append("`%s` vs %s: better %d, tie %d, worse %d" % (p, ref, c["better"], c["tie"], c["worse"]))
            row = ("| Ch. 4 Q-learning gains more information than greedy and boustrophedon for the same energy | "
                   "depends on the open choices (turn cost %g-%g m-eq/rad x %s neighbours x %d map families, %d "
                   "seeds, paired 95 %% intervals, %d settings): %s | `docs/results/search.md` |" % (
                       tcs[0], tcs[-1], "/".join(str(n) for n in nbs), len(fams), n_seeds_of(margins),
                       len(fams) * len(nbs) * len(tcs), "; ".join(cells)))
            text = open(a.readme).read().splitlines()
            text = [row if t.startswith("| Ch. 4 Q-learning gains more information") else t for t in text]
            open(a.readme, "w").write("\n".join(text) + "\n")
        L.append("So the claim holds only where the margins above say `better`; elsewhere it is a tie or the "
                 "reverse. The sweep table below gives every setting.")
        L.append("")
        L += SL

    # ---- replan speed and study wall time
    benches = [os.path.join(a.study_dir, f) for f in ("bench_replan.csv",) if os.path.exists(os.path.join(a.study_dir, f))]
    bench = benches[0] if benches else os.path.join(a.study_dir, "bench_replan.csv")
    walls = [r for f in ("study_wall.csv", "sweep_wall.csv") if os.path.exists(os.path.join(a.study_dir, f))
             for r in read(os.path.join(a.study_dir, f))]
    if os.path.exists(bench) or walls:
        L.append("## Replan speed and study wall time")
        L.append("")
    before = {}
    bench_before = os.path.join(a.study_dir, "bench_replan_before.csv")
    if os.path.exists(bench_before):  # the previous implementation, measured in the same session
        lines = open(bench_before).read().splitlines()
        start = next(i for i, l in enumerate(lines) if l.startswith("name,"))
        for r in csv.DictReader(lines[start:]):
            if r["name"].endswith("_median"):
                unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[r["time_unit"]]
                before[r["name"]] = float(r["cpu_time"]) * unit
    if os.path.exists(bench):
        rows = []
        for b in benches:  # Google Benchmark CSV: context lines, then the table from "name,"
            lines = open(b).read().splitlines()
            start = next(i for i, l in enumerate(lines) if l.startswith("name,"))
            rows += [r for r in csv.DictReader(lines[start:]) if r["name"].endswith("_median")]
        L.append("One replan = payout matrix from the updated beliefs + the planner's plan of one segment, 64 cells, "
                 "from mid-mission beliefs; each repetition times the same 200 replans (`bench_replan "
                 "--benchmark_repetitions=5 --benchmark_report_aggregates_only=true "
                 "--benchmark_out=docs/results/search/data/bench_replan.csv --benchmark_out_format=csv`). CPU = the "
                 "benchmark thread's CPU time; wall includes the load of the shared 2-core machine. Goal: <= 5 ms.")
        L.append("")
        about_before = os.path.join(a.study_dir, "bench_replan_before.txt")
        if before:
            what = open(about_before).read().strip() if os.path.exists(about_before) else "an earlier build"
            L.append("Before = %s, run with the same command in the same session (`bench_replan_before.csv`)." % what)
            L.append("")
        L.append("| benchmark | median CPU [ms] | median wall [ms] | looks per segment | <= 5 ms (CPU) |" +
                 (" before: median CPU [ms] |" if before else ""))
        L.append("|---|---|---|---|---|" + ("---|" if before else ""))
        for r in rows:
            unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[r["time_unit"]]
            cpu, wall = float(r["cpu_time"]) * unit, float(r["real_time"]) * unit
            L.append("| %s | %.2f | %.2f | %s | %s |" % (re.sub(r"/iterations:\d+", "", r["name"].replace("_median", "").replace("BM_Replan_", "")),
                                                      cpu, wall, "%.0f" % float(r["looks_per_segment"]) if r.get("looks_per_segment") else "-",
                                                      "yes" if cpu <= 5.0 else "no") +
                     ((" %.2f |" % before[r["name"]]) if r["name"] in before else (" - |" if before else "")))
        L.append("")
    for r in walls:
        L.append("- `search_study --study %s`: %s missions in %s s wall on %s threads." % (
            r["study"], r["missions"], r["wall_s"], r["threads"]))
    if walls:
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
        before = defaultdict(list)
        bp = os.path.join(a.study_dir, "paths_before.csv")
        if os.path.exists(bp):
            for r in read(bp):
                before[(float(r["reward_gain"]), float(r["gamma"]))].append(r)
        L.append("Now = payouts consumed when the path enters a cell (Algorithm 2 as specified, `consume_payouts: "
                 "true`); before = the stationary reward matrix with the earlier path-extraction patches "
                 "(`paths_before.csv`, the previous implementation). Information is what the path's looks take.")
        L.append("")
        L.append("| reward gain | gamma | steps now | information now [bit] | reached goal now | converged | episodes | steps before | information before [bit] |")
        L.append("|---|---|---|---|---|---|---|---|---|")
        for k in sorted(by):
            rs = by[k]
            last = rs[-1]
            b = before.get(k)
            L.append("| %g | %g | %d | %.3f | %s | %s | %s | %s | %s |" % (
                k[0], k[1], len(rs) - 1, float(last["path_reward_bits"]),
                "yes" if last.get("reached_goal", "1") == "1" else "no (straight completion)",
                "yes" if last["converged"] == "1" else "no", last["episodes"],
                (len(b) - 1) if b else "-", ("%.3f" % float(b[-1]["path_reward_bits"])) if b else "-"))
        L.append("")
        L.append("Fig. 4.11 says a higher gamma gives a more direct path. Within Algorithm 2 the goal is worth "
                 "gain x payout discounted by gamma^steps, while every fresh cell on the way pays its own "
                 "payout: a higher gamma raises the weight of both. The path gets more direct with gamma only "
                 "when the goal outweighs the discounted sum of the cells a detour would take (high gain, "
                 "or few rewarding cells); at gain 2 on a map where every cell pays, a longer path through "
                 "fresh cells is worth more at high gamma, which the table shows where it happens. The "
                 "stationary reading made it worse: a two-cell loop was worth r / (1 - gamma).")
        L.append("")
        for f in ("random_map.png", "paths_gain2.png", "paths_gain24.png"):
            if os.path.exists(os.path.join(figdir, f)):
                L.append("![%s](%s/%s)" % (f, rel, f))
        L.append("")

    L.append("## Differences from the thesis, explained")
    L.append("")
    L.append("- **Information totals.** The thesis reports ~62 bits for Q-learning in SNR 3 with ~360 cell "
             "visits. Our planners get fewer looks out of the same 3-sweep energy (see `visits`): the energy "
             "model charges heading changes, and the thesis's is not given. The thesis's visit count cannot "
             "be reproduced with any model in which a look needs a move to a cell centre; see "
             "docs/fidelity/search_planner.md.")
    L.append("- **Homogeneous maps decide by tie-break, not learning.** On SNR 3 and SNR 1 every cell pays the "
             "same, so the goal is the nearest cell (ties: least energy, then lowest index) and a Q-learning "
             "path's moves tie too: the rule that keeps the heading (`tie_tolerance`) decides them. The random, "
             "gradient and zoned maps (and the `stripes`/`checker` families of alternating good and poor "
             "seabed) are where the goal choice matters.")
    L.append("- **The energy-aware variant** (`qlearning_energy`, beyond the thesis) learns over (cell, heading) "
             "states with each move's energy priced in the reward, picks goals by information per "
             "metre-equivalent, and flies, per segment, whichever of its Q-learning plan, the lawnmower "
             "continuation and the greedy plan takes the most expected information over the energy the "
             "mission has left (`q_plans_flown` in runs.csv counts the segments its Q-learning plan won).")
    L.append("- **Sensitivity.** The tables above are measured with payouts consumed inside an episode; compare "
             "the thesis's columns for the trend, not the level.")
    L.append("")
    with open(a.out_md, "w") as f:
        f.write("\n".join(L) + "\n")
    print("wrote %s (figures in %s)" % (a.out_md, figdir))


if __name__ == "__main__":
    main()
