#!/usr/bin/python3
"""docs/results/tracking.md, its figures and the README's tracking rows, from the committed
CSVs in docs/results/tracking/data/ (nothing is typed by hand).

Two steps:

  1. (optional, slow) run the matrix and copy its CSVs into the data directory:
       make_tracking_results.py --run --bin devel/lib/tracking_planner/tracking_trials \
           [--seeds 10] [--threads 2] [--work /tmp/tracking_matrix]
     runs, for both acoustic readings (default = config/tracking/trials.yaml, literal =
     config/tracking/trials_literal.yaml), trials 0-37 with lbl,uuv and lbl-ranges,uuv-ranges,
     the figure runs (trials 1, 8, 21, 36, seed 1) and the acoustic tables; or
       make_tracking_results.py --collect WORK
     copies the outputs of such runs made by hand (WORK/<job>/ as named in JOBS below).
  2. make_tracking_results.py   (default) writes the page, the figures and the README rows.

Verdicts are those of tracking_trials (verdicts.csv): "<team> better" only when the 95 %
Student-t intervals of the mean RMSE over the seeds are disjoint, "untestable" when either
side averages fewer than 30 fixes per run, otherwise "tie".
"""
import argparse
import csv
import os
import re
import shutil
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.realpath(os.path.join(HERE, "..", "..", ".."))
CONFIG = os.path.join(REPO, "config", "tracking")
DOC = os.path.join(REPO, "docs", "results", "tracking.md")
DOC_DIR = os.path.join(REPO, "docs", "results", "tracking")
DATA = os.path.join(DOC_DIR, "data")
README = os.path.join(REPO, "README.md")
READINGS = {"default": "trials.yaml", "literal": "trials_literal.yaml"}
MATRIX_TRIALS = list(range(38))
FIG_TRIALS = [1, 8, 21, 36]
# job name -> (reading, solutions, per-run CSVs kept)
JOBS = {
    "default_main": ("default", "lbl,uuv", False),
    "literal_main": ("literal", "lbl,uuv", False),
    "default_ranges": ("default", "lbl-ranges,uuv-ranges", False),
    "literal_ranges": ("literal", "lbl-ranges,uuv-ranges", False),
    "default_ranges_running_average": ("default", "lbl-ranges,uuv-ranges", False),
    "literal_ranges_running_average": ("literal", "lbl-ranges,uuv-ranges", False),
    "figures": ("default", "lbl,uuv", True),
    "figures_literal": ("literal", "lbl,uuv", True),
}
# extra tracking_trials arguments of a job: the range-likelihood solutions with the thesis's
# running-average velocity instead of their default per-particle velocity state
JOB_ARGS = {j: ["--ranges-motion-model", "running_average"]
            for j in ("default_ranges_running_average", "literal_ranges_running_average")}
# manoeuvre variants (trials 7-9, UUV): name -> trials file under config/tracking/variants/
MANOEUVRE_TRIALS = [7, 8, 9]
MANOEUVRE = {
    "A_36deg_120s": "manoeuvre_A_36deg_120s.yaml",
    "C_36deg_60s": "manoeuvre_C_36deg_60s.yaml",
    "D_11deg_60s": "manoeuvre_D_11deg_60s.yaml",
}
# variant jobs, one directory per variant under data/<job>/: job -> (trials, solutions, variant ->
# trials file under config/tracking/). `--run --only <job>` reruns a job.
VARIANT_JOBS = {
    "manoeuvre": (MANOEUVRE_TRIALS, "uuv", {v: os.path.join("variants", f) for v, f in MANOEUVRE.items()}),
    # per-particle velocity state for the thesis's trilateration tracker: the default
    # (running_average) and the variant on the same seeds (the range-likelihood solutions carry
    # the velocity state by default; their running-average matrix is the *_ranges_running_average job)
    "velocity_state": ([1, 7, 8, 9, 21, 26, 27, 28], "uuv",
                       {"running_average": "trials.yaml",
                        "constant_velocity": os.path.join("variants", "constant_velocity.yaml"),
                        "constant_velocity_bound_q": os.path.join("variants", "constant_velocity_bound_q.yaml")}),
}
FIG_DECIMATE_S = 10  # figure runs are committed at one row per 10 s
LOSS_S = 2000.0  # fault trial 38: UUV 3 lost at t = 2000 s (config/tracking/trials.yaml)


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def fnum(s):
    return float(s) if s not in ("", None) else float("nan")


def f1(v, nd=1):
    return "n/a" if v != v else ("%.*f" % (nd, v))


# ---------------------------------------------------------------------------------------------
def run_matrix(a):
    import time
    os.makedirs(a.work, exist_ok=True)
    trials = ",".join(str(t) for t in MATRIX_TRIALS)
    timing = []

    def run(name, argv, runs):
        print(" ".join(argv), flush=True)
        t0 = time.monotonic()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
        timing.append((name, runs, time.monotonic() - t0))
        print("  %s: %d runs, %.0f s wall" % (name, runs, timing[-1][2]), flush=True)

    only = set(a.only.split(",")) if a.only else None
    want = lambda name: only is None or name in only  # noqa: E731
    for job, (reading, sols, runs) in JOBS.items():
        if not want(job):
            continue
        argv = [a.bin, "--solution", sols, "--threads", str(a.threads), "--no-progress",
                "--trials-file", os.path.join(CONFIG, READINGS[reading]), "--out", os.path.join(a.work, job)]
        argv += JOB_ARGS.get(job, [])
        if runs:
            argv += ["--trial", ",".join(str(t) for t in FIG_TRIALS), "--seeds", "1"]
            n = len(FIG_TRIALS) * len(sols.split(","))
        else:
            argv += ["--trial", trials, "--seeds", str(a.seeds), "--no-runs"]
            n = len(MATRIX_TRIALS) * len(sols.split(",")) * a.seeds
        run(job, argv, n)
    argv = [a.bin, "--trial", "38,39", "--solution", "lbl,uuv", "--seeds", str(a.seeds), "--threads",
            str(a.threads), "--no-progress", "--out", os.path.join(a.work, "fault")]
    if want("fault"):
        run("fault", argv, 4 * a.seeds)
    for job, (vtrials, sols, variants) in VARIANT_JOBS.items():
        if not want(job):
            continue
        for v, f in variants.items():
            argv = [a.bin, "--trial", ",".join(str(t) for t in vtrials), "--solution", sols, "--seeds",
                    str(a.seeds), "--threads", str(a.threads), "--no-progress", "--no-runs", "--trials-file",
                    os.path.join(CONFIG, f), "--out", os.path.join(a.work, job, v)]
            run(job + "_" + v, argv, len(vtrials) * len(sols.split(",")) * a.seeds)
    for reading, f in READINGS.items():
        with open(os.path.join(a.work, "snr_%s.csv" % reading), "w") as out:
            subprocess.run([a.bin, "--snr-table", "--trials-file", os.path.join(CONFIG, f)], check=True, stdout=out)
    # timing.csv: one row per job; a partial --only run replaces the rows of the jobs it ran
    # (the rows of earlier runs come from the work directory, else from the committed data)
    tpath = os.path.join(a.work, "timing.csv")
    ran = {name for name, _, _ in timing}
    prev = tpath if os.path.exists(tpath) else os.path.join(DATA, "timing.csv")
    old = [r for r in read_csv(prev) if r["job"] not in ran] if os.path.exists(prev) else []
    with open(tpath, "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["job", "runs", "wall_s", "threads", "cpus"])
        for r in old:
            w.writerow([r["job"], r["runs"], r["wall_s"], r["threads"], r["cpus"]])
        for name, n, wall in timing:
            w.writerow([name, n, "%.1f" % wall, a.threads, os.cpu_count()])
    collect(a.work)


def collect(work):
    os.makedirs(DATA, exist_ok=True)
    for job, (_, _, runs) in JOBS.items():
        src = os.path.join(work, job)
        if not os.path.isdir(src):
            print("collect: %s missing, skipped" % src)
            continue
        dst = os.path.join(DATA, job)
        os.makedirs(dst, exist_ok=True)
        for f in ("summary.csv", "stats.csv", "verdicts.csv"):
            shutil.copy(os.path.join(src, f), os.path.join(dst, f))
        if runs:
            os.makedirs(os.path.join(dst, "runs"), exist_ok=True)
            for f in sorted(os.listdir(os.path.join(src, "runs"))):
                rows = read_csv(os.path.join(src, "runs", f))
                keep = [r for r in rows if int(round(float(r["t_s"]))) % FIG_DECIMATE_S == 0]
                with open(os.path.join(dst, "runs", f), "w", newline="") as out:
                    w = csv.DictWriter(out, fieldnames=list(rows[0].keys()))
                    w.writeheader()
                    w.writerows(keep)
    fault = os.path.join(work, "fault")
    if os.path.isdir(os.path.join(fault, "runs")):
        # Fault trial: RMSE before / after the loss of UUV 3 (t = LOSS_S) per run.
        dst = os.path.join(DATA, "fault")
        os.makedirs(dst, exist_ok=True)
        shutil.copy(os.path.join(fault, "summary.csv"), os.path.join(dst, "summary.csv"))
        with open(os.path.join(dst, "phases.csv"), "w", newline="") as out:
            w = csv.writer(out)
            w.writerow(["trial", "solution", "seed", "rmse_before_m", "rmse_after_m", "pcrlb_rmse_after_m"])
            for r in read_csv(os.path.join(fault, "summary.csv")):
                rows = read_csv(os.path.join(fault, "runs", "trial%s_%s_seed%s.csv" % (r["trial"], r["solution"], r["seed"])))
                def rms(xs):
                    return (sum(x * x for x in xs) / len(xs)) ** 0.5 if xs else float("nan")
                before = [float(x["error_m"]) for x in rows if float(x["t_s"]) < LOSS_S]
                after = [float(x["error_m"]) for x in rows if float(x["t_s"]) >= LOSS_S]
                bound = [float(x["pcrlb_m"]) for x in rows if float(x["t_s"]) >= LOSS_S]
                w.writerow([r["trial"], r["solution"], r["seed"], "%.3f" % rms(before), "%.3f" % rms(after),
                            "%.3f" % rms(bound)])
    if os.path.exists(os.path.join(work, "timing.csv")):
        shutil.copy(os.path.join(work, "timing.csv"), os.path.join(DATA, "timing.csv"))
    for reading in READINGS:
        p = os.path.join(work, "snr_%s.csv" % reading)
        if os.path.exists(p):
            shutil.copy(p, os.path.join(DATA, "snr_%s.csv" % reading))
    for job in VARIANT_JOBS:
        if not os.path.isdir(os.path.join(work, job)):
            continue
        for v in sorted(os.listdir(os.path.join(work, job))):
            dst = os.path.join(DATA, job, v)
            os.makedirs(dst, exist_ok=True)
            for f in ("summary.csv", "stats.csv", "verdicts.csv"):
                shutil.copy(os.path.join(work, job, v, f), os.path.join(dst, f))
    print("collected into", DATA)


# ---------------------------------------------------------------------------------------------
def trial_meta():
    with open(os.path.join(CONFIG, "trials.yaml")) as f:
        t = yaml.safe_load(f)
    with open(os.path.join(CONFIG, t["world"])) as f:
        w = yaml.safe_load(f)
    out = {}
    for e in t["trials"]:
        env = w["environments"][e["environment"]]
        th = e.get("thesis", {})
        out[e["id"]] = dict(config=e["configuration"], traj=e["trajectory"], nl=env["noise_level_db"],
                            kn=e["target_speed_kn"], uuv_kn=e["uuv_speed_kn"],
                            th_lbl=th.get("lbl_rmse_m", float("nan")), th_uuv=th.get("uuv_rmse_m", float("nan")))
    return out


def load_job(job):
    d = os.path.join(DATA, job)
    if not os.path.isdir(d):
        return None
    stats = {(int(r["trial"]), r["solution"]): r for r in read_csv(os.path.join(d, "stats.csv"))}
    verdicts = {(int(r["trial"]), r["comparison"]): r for r in read_csv(os.path.join(d, "verdicts.csv"))}
    runs = read_csv(os.path.join(d, "summary.csv"))
    seeds = sorted({int(r["seed"]) for r in runs})
    return dict(stats=stats, verdicts=verdicts, runs=runs, seeds=seeds)


MOBILE = [t for t in MATRIX_TRIALS if t not in (0, 19)]


def counts(job, comparison, team, beacons):
    c = {team + " better": 0, beacons + " better": 0, "tie": 0, "untestable": 0}
    for t in MOBILE:
        v = job["verdicts"].get((t, comparison))
        if v:
            c[v["verdict"]] = c.get(v["verdict"], 0) + 1
    return c


def counts_text(c):
    return ", ".join("%s %d" % (k, v) for k, v in c.items())


def cell(st):
    return "%s ± %s" % (f1(fnum(st["rmse_mean_m"])), f1(fnum(st["rmse_ci95_m"])))


def main_table(job, meta, reading):
    L = ["| trial | conf. | NL (dB) | traj. | target (kn) | thesis UUV | thesis LBL | UUV RMSE ± 95 % | UUV fixes/run | UUV tracked | LBL RMSE ± 95 % | LBL fixes/run | LBL tracked | verdict | UUV within 2x of thesis |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    within = 0
    for t in MATRIX_TRIALS:
        m = meta[t]
        u, b = job["stats"].get((t, "uuv")), job["stats"].get((t, "lbl"))
        v = job["verdicts"].get((t, "uuv_vs_lbl"))
        if not (u and b and v):
            continue
        um = fnum(u["rmse_mean_m"])
        w2 = "yes" if (m["th_uuv"] == m["th_uuv"] and 0.5 * m["th_uuv"] <= um <= 2 * m["th_uuv"]) else "no"
        if t in MOBILE and w2 == "yes":
            within += 1
        L.append("| %d | %s | %.0f | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            t, m["config"], m["nl"], m["traj"], m["kn"], f1(m["th_uuv"]), f1(m["th_lbl"]), cell(u),
            f1(fnum(u["fixes_per_run"]), 0), f1(fnum(u["tracked_share"]), 2), cell(b), f1(fnum(b["fixes_per_run"]), 0),
            f1(fnum(b["tracked_share"]), 2), v["verdict"], w2))
    return L, within


def ranges_table(job, main):
    L = ["| trial | UUV-ranges RMSE ± 95 % | fixes/run | UUV-ranges / PCRLB | LBL-ranges RMSE ± 95 % | fixes/run | LBL-ranges / PCRLB | verdict | UUV (trilateration) RMSE |",
         "|---|---|---|---|---|---|---|---|---|"]
    good = total = 0
    for t in MATRIX_TRIALS:
        u, b = job["stats"].get((t, "uuv-ranges")), job["stats"].get((t, "lbl-ranges"))
        v = job["verdicts"].get((t, "uuv-ranges_vs_lbl-ranges"))
        if not (u and b and v):
            continue
        tri = main["stats"].get((t, "uuv")) if main else None
        ratio = fnum(u["rmse_over_pcrlb"])
        if fnum(u["fixes_per_run"]) >= 30:
            total += 1
            good += ratio <= 1.5
        L.append("| %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            t, cell(u), f1(fnum(u["fixes_per_run"]), 0), f1(ratio, 2), cell(b), f1(fnum(b["fixes_per_run"]), 0),
            f1(fnum(b["rmse_over_pcrlb"]), 2), v["verdict"], cell(tri) if tri else "n/a"))
    return L, good, total


def interval_verdict(a, b, name_a, name_b):
    """"<name> better" when the 95 % intervals of two stats rows are disjoint, "untestable" when
    either averages fewer than 30 fixes per run, else "tie" (the rule of tracking_trials)."""
    lo = lambda r: fnum(r["rmse_mean_m"]) - fnum(r["rmse_ci95_m"])  # noqa: E731
    hi = lambda r: fnum(r["rmse_mean_m"]) + fnum(r["rmse_ci95_m"])  # noqa: E731
    if min(fnum(a["fixes_per_run"]), fnum(b["fixes_per_run"])) < 30:
        return "untestable"
    if hi(a) < lo(b):
        return name_a + " better"
    if hi(b) < lo(a):
        return name_b + " better"
    return "tie"


def ranges_motion_lines(reading, cv, ra):
    """The range-likelihood matrix with the running-average velocity beside the default
    per-particle velocity state: counts, and uuv-ranges per trial with an interval verdict."""
    if not (cv and ra):
        return []
    c_ra = counts(ra, "uuv-ranges_vs_lbl-ranges", "UUV-ranges", "LBL-ranges")
    _, good, total = ranges_table(ra, None)
    L = ["| trial | uuv-ranges, velocity state: RMSE ± 95 % | RMSE/PCRLB | running average: RMSE ± 95 % | "
         "RMSE/PCRLB | verdict | lbl-ranges, velocity state | running average |", "|---|---|---|---|---|---|---|---|"]
    count = {"velocity state better": 0, "running average better": 0, "tie": 0, "untestable": 0}
    for t in MATRIX_TRIALS:
        a, b = cv["stats"].get((t, "uuv-ranges")), ra["stats"].get((t, "uuv-ranges"))
        la, lb = cv["stats"].get((t, "lbl-ranges")), ra["stats"].get((t, "lbl-ranges"))
        if not (a and b):
            continue
        v = interval_verdict(a, b, "velocity state", "running average")
        count[v] += 1
        L.append("| %d | %s | %s | %s | %s | %s | %s | %s |" % (
            t, cell(a), f1(fnum(a["rmse_over_pcrlb"]), 2), cell(b), f1(fnum(b["rmse_over_pcrlb"]), 2), v,
            cell(la) if la else "n/a", cell(lb) if lb else "n/a"))
    return ["#### The same with the running-average velocity (%s reading)" % reading, "",
            "The range-likelihood solutions move their particles with a per-particle velocity state whose "
            "acceleration spectral density is the PCRLB's own (q = `pcrlb.accel_psd_m2_s3`; `tracking_trials "
            "--ranges-motion-model`, default `constant_velocity`), so that RMSE/PCRLB compares the filter with the "
            "bound of its own motion model. With the thesis's running-average velocity instead "
            "(`--ranges-motion-model running_average`, data `%s_ranges_running_average/`): verdict counts **%s**; "
            "RMSE/PCRLB <= 1.5 in %d of the %d trials where uuv-ranges averages >= 30 fixes per run. Per trial, "
            "uuv-ranges with each motion model (verdict: \"better\" only when the 95 %% intervals are disjoint; "
            "counts: **%s**), and lbl-ranges with each:" % (reading, counts_text(c_ra), good, total,
                                                            counts_text(count)), ""] + L + [""]


def snr_table():
    L = ["| environment | NL (dB) | reading | spreading | alpha (dB/km) | broadside TS (dB) | thesis one-way SNR at 6 km (dB) | ours (dB) | P(echo) >= 0.5 to, broadside (m) | bow-on (m) | comms to (m) |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
    for reading in READINGS:
        p = os.path.join(DATA, "snr_%s.csv" % reading)
        if not os.path.exists(p):
            continue
        for r in read_csv(p):
            L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                r["environment"], r["noise_level_db"], reading, r["spreading"], r["absorption_db_per_km"],
                r["broadside_ts_db"], r["thesis_one_way_snr_6km_db"], r["one_way_snr_6km_db"],
                r["detection_range_broadside_m"], r["detection_range_bow_m"], r["comm_range_m"]))
    return L


def last_fix(path):
    rows = read_csv(path)
    prev, last = 0, None
    for r in rows:
        if int(r["fixes"]) > prev:
            last = r
        prev = int(r["fixes"])
    return last, rows


def first_fix_lines():
    """RMSE of the figure runs over the whole mission and from the first fix on (10 s samples)."""
    L = []
    for job, tag in (("figures", "default"), ("figures_literal", "literal")):
        d = os.path.join(DATA, job, "runs")
        if not os.path.isdir(d):
            continue
        for t in FIG_TRIALS:
            for sol in ("uuv", "lbl"):
                p = os.path.join(d, "trial%d_%s_seed1.csv" % (t, sol))
                if not os.path.exists(p):
                    continue
                rows = read_csv(p)
                err = [float(r["error_m"]) for r in rows]
                after = [float(r["error_m"]) for r in rows if int(r["fixes"]) > 0]
                first = next((float(r["t_s"]) for r in rows if int(r["fixes"]) > 0), float("nan"))
                rms = lambda xs: (sum(x * x for x in xs) / len(xs)) ** 0.5 if xs else float("nan")  # noqa: E731
                L.append("| %s | %d | %s | %s | %s | %s |" % (tag, t, sol, f1(first, 0), f1(rms(err)), f1(rms(after))))
    if L:
        L = ["| reading | trial | solution | first fix at (s) | RMSE whole mission (m) | RMSE from the first fix (m) |",
             "|---|---|---|---|---|---|"] + L
    return L


def lbl_loss_lines(job):
    L = []
    d = os.path.join(DATA, job, "runs")
    if not os.path.isdir(d):
        return L
    for t in (1, 8):
        p = os.path.join(d, "trial%d_lbl_seed1.csv" % t)
        if not os.path.exists(p):
            continue
        last, rows = last_fix(p)
        if last is None:
            L.append("- trial %d LBL (seed 1): no fix at all." % t)
            continue
        L.append("- trial %d LBL (seed 1): last fix at t = %.0f s with the target at x = %.0f m; error at the end %.0f m." % (
            t, float(last["t_s"]), float(last["true_x"]), float(rows[-1]["error_m"])))
    return L


def manoeuvre_lines():
    d = os.path.join(DATA, "manoeuvre")
    if not os.path.isdir(d):
        return []
    import statistics
    L = ["| variant | heading trigger | velocity window | trial 7 UUV | trial 8 UUV | trial 9 UUV |", "|---|---|---|---|---|---|"]
    desc = {"A_36deg_120s": ("36 deg (20 % of 180 deg)", "120 s"), "B_11deg_120s": ("11.5 deg (0.2 rad), default", "120 s"),
            "C_36deg_60s": ("36 deg (20 % of 180 deg)", "60 s"), "D_11deg_60s": ("11.5 deg (0.2 rad)", "60 s")}
    variants = {v: read_csv(os.path.join(d, v, "summary.csv")) for v in sorted(os.listdir(d))
                if os.path.isfile(os.path.join(d, v, "summary.csv"))}
    seeds = {r["seed"] for rows in variants.values() for r in rows}
    main = os.path.join(DATA, "default_main", "summary.csv")
    if os.path.exists(main) and "B_11deg_120s" not in variants:  # the default (B): main matrix, same seeds
        variants["B_11deg_120s"] = [r for r in read_csv(main) if r["solution"] == "uuv" and r["seed"] in seeds
                                    and int(r["trial"]) in (7, 8, 9)]
    for v in sorted(variants):
        rows = variants[v]
        cells = []
        for t in (7, 8, 9):
            x = [float(r["rmse_m"]) for r in rows if int(r["trial"]) == t]
            if len(x) >= 2:
                h = statistics.stdev(x) / len(x) ** 0.5 * T95[min(len(x) - 2, len(T95) - 1)]
                cells.append("%.1f ± %.1f (n=%d)" % (statistics.mean(x), h, len(x)))
            else:
                cells.append("n/a")
        hd, vw = desc.get(v, (v, ""))
        L.append("| %s | %s | %s | %s |" % (v, hd, vw, " | ".join(cells)))
    return L


# two-sided 95 % Student-t quantiles for 1..20 degrees of freedom
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
       2.131, 2.120, 2.110, 2.101, 2.093, 2.086]


def ci(xs):
    import statistics
    xs = [x for x in xs if x == x]
    if len(xs) < 2:
        return "n/a"
    t = T95[min(len(xs) - 2, len(T95) - 1)]
    return "%.2f ± %.2f" % (statistics.mean(xs), t * statistics.stdev(xs) / len(xs) ** 0.5)


VELOCITY_MODELS = {
    "constant_velocity": "q = 2e-3 m^2/s^3, from the turns of T2/T3 (`variants/constant_velocity.yaml`)",
    "constant_velocity_bound_q": "q = 1e-4 m^2/s^3, the motion model the PCRLB assumes "
                                 "(`variants/constant_velocity_bound_q.yaml`)",
}


def velocity_table(st, runs, base, other):
    """One comparison of the velocity-state section: rows per trial and solution, verdict counts."""
    def final(m, t, s):  # mean error at the end of the mission [m]
        x = [fnum(r["final_error_m"]) for r in runs[m] if int(r["trial"]) == t and r["solution"] == s]
        return sum(x) / len(x) if x else float("nan")

    trials, sols, _ = VARIANT_JOBS["velocity_state"]
    meta = trial_meta()
    L = ["| trial | conf. | traj. | target (kn) | solution | %s RMSE ± 95 %% | fixes/run | RMSE/PCRLB | "
         "final error | %s RMSE ± 95 %% | fixes/run | RMSE/PCRLB | final error | verdict |" % (base, other),
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    count = {other + " better": 0, base + " better": 0, "tie": 0, "untestable": 0}
    for t in trials:
        for s in sols.split(","):
            a, b = st[base].get((t, s)), st[other].get((t, s))
            if not (a and b):
                continue
            v = interval_verdict(b, a, other, base)
            count[v] += 1
            m = meta[t]
            L.append("| %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                t, m["config"], m["traj"], m["kn"], s, cell(a), f1(fnum(a["fixes_per_run"]), 0),
                f1(fnum(a["rmse_over_pcrlb"]), 2), f1(final(base, t, s), 0), cell(b),
                f1(fnum(b["fixes_per_run"]), 0), f1(fnum(b["rmse_over_pcrlb"]), 2), f1(final(other, t, s), 0), v))
    return L, count


def velocity_state_lines():
    """Section: each constant-velocity setting vs running_average (data/velocity_state/<model>/)."""
    d = os.path.join(DATA, "velocity_state")
    base = "running_average"
    models = [base] + [m for m in VELOCITY_MODELS if os.path.isfile(os.path.join(d, m, "stats.csv"))]
    if not os.path.isfile(os.path.join(d, base, "stats.csv")) or len(models) < 2:
        return []
    st = {m: {(int(r["trial"]), r["solution"]): r for r in read_csv(os.path.join(d, m, "stats.csv"))} for m in models}
    runs = {m: read_csv(os.path.join(d, m, "summary.csv")) for m in models}
    seeds = sorted({int(r["seed"]) for r in runs[base]})
    timing = [r for r in read_csv(os.path.join(DATA, "timing.csv")) if r["job"].startswith("velocity_state_")] \
        if os.path.exists(os.path.join(DATA, "timing.csv")) else []
    wall = (" Wall time of its `--run` step: %d runs in %.1f min (--threads %s)." % (
        sum(int(r["runs"]) for r in timing), sum(float(r["wall_s"]) for r in timing) / 60.0, timing[0]["threads"])
            if timing else "")
    out = ["## Per-particle velocity state (variant)", "",
           "Beyond the thesis: the particle filter's `motion_model: constant_velocity` (each particle carries "
           "(x, y, vx, vy), nearly-constant-velocity model; v-hat is the weighted particle velocity; model and "
           "parameters in `docs/fidelity/tracking_planner.md`) against the default running-average velocity, "
           "default acoustics, the same %d seeds (%s..%s), `data/velocity_state/<model>/` (`make_tracking_results.py "
           "--run --only velocity_state --seeds %d`).%s Its one open parameter, the acceleration spectral density q, "
           "at two values: %s. RMSE [m], mean ± 95 %% interval; *final error*: mean over the seeds of the "
           "error at the end of the mission [m]; verdict: \"<model> better\" only when "
           "the intervals are disjoint, \"untestable\" below 30 fixes per run, else \"tie\"." % (
               len(seeds), seeds[0], seeds[-1], len(seeds), wall,
               "; ".join("`%s`: %s" % (m, VELOCITY_MODELS[m]) for m in models[1:])), ""]
    for m in models[1:]:
        L, count = velocity_table(st, runs, base, m)
        out += ["### %s vs %s" % (m, base), "", "Counts: **%s**." % counts_text(count), ""] + L + [""]
    return out


def fault_lines():
    d = os.path.join(DATA, "fault")
    if not os.path.isdir(d):
        return []
    rm = {(r["trial"], r["solution"], r["seed"]): float(r["rmse_m"]) for r in read_csv(os.path.join(d, "summary.csv"))}
    ph = read_csv(os.path.join(d, "phases.csv"))
    L = ["| trial | solution | RMSE whole mission | before the loss | after the loss | PCRLB-RMSE after |", "|---|---|---|---|---|---|"]
    for t in ("38", "39"):
        for s in ("uuv", "lbl"):
            rows = [r for r in ph if r["trial"] == t and r["solution"] == s]
            if not rows:
                continue
            L.append("| %s | %s | %s | %s | %s | %s |" % (
                t, s, ci([rm[(t, s, r["seed"])] for r in rows]), ci([float(r["rmse_before_m"]) for r in rows]),
                ci([float(r["rmse_after_m"]) for r in rows]), ci([float(r["pcrlb_rmse_after_m"]) for r in rows])))
    return L


def figures(job, tag):
    d = os.path.join(DATA, job, "runs")
    if not os.path.isdir(d):
        return []
    sys.path.insert(0, HERE)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = []
    for t in FIG_TRIALS:
        fig, (ax_xy, ax_e) = plt.subplots(1, 2, figsize=(12, 3.6))
        found = False
        for s, col in (("lbl", "tab:red"), ("uuv", "tab:blue")):
            p = os.path.join(d, "trial%d_%s_seed1.csv" % (t, s))
            if not os.path.exists(p):
                continue
            rows = read_csv(p)
            g = {k: [float(r[k]) for r in rows] for k in rows[0]}
            if not found:
                ax_xy.plot(g["true_x"], g["true_y"], "k-", lw=1.5, label="target (truth)")
                for i in range(1, 4):
                    ax_xy.plot(g["s%d_x" % i][0], g["s%d_y" % i][0], "^", color="gold", mec="k", ms=8,
                               label="beacons / UUV starts" if i == 1 else None)
                found = True
            ax_xy.plot(g["est_x"], g["est_y"], "-", color=col, lw=0.8, label="%s estimate" % s.upper())
            if s == "uuv":
                for i in range(1, 4):
                    ax_xy.plot(g["s%d_x" % i], g["s%d_y" % i], ":", color="tab:cyan", lw=1.0,
                               label="UUV paths" if i == 1 else None)
            ax_e.plot(g["t_s"], g["error_m"], "-", color=col, lw=0.9, label="%s error" % s.upper())
            ax_e.plot(g["t_s"], g["pcrlb_m"], "--", color=col, lw=0.8, alpha=0.6, label="%s PCRLB" % s.upper())
        if not found:
            plt.close(fig)
            continue
        ax_xy.axvline(4000, color="grey", lw=0.6, ls="--")
        ax_xy.set_aspect("equal", adjustable="datalim")
        ax_xy.set_xlabel("x (m)")
        ax_xy.set_ylabel("y (m)")
        ax_xy.set_title("trial %d (%s reading, seed 1): paths (Fig. 5.10 style)" % (t, tag), fontsize=9)
        ax_xy.legend(fontsize=6, loc="upper left")
        ax_e.set_yscale("log")
        ax_e.set_xlabel("time (s)")
        ax_e.set_ylabel("position error (m)")
        ax_e.set_title("estimate error vs time (Fig. 5.11 style)", fontsize=9)
        ax_e.grid(True, which="both", alpha=0.3)
        ax_e.legend(fontsize=6)
        fig.tight_layout()
        name = "fig510_511_trial%d_%s.png" % (t, tag)
        fig.savefig(os.path.join(DOC_DIR, name), dpi=90)
        plt.close(fig)
        out.append(name)
    return out


def timed_jobs():
    p = os.path.join(DATA, "timing.csv")
    return {r["job"] for r in read_csv(p)} if os.path.exists(p) else set()


def timing_lines():
    p = os.path.join(DATA, "timing.csv")
    if not os.path.exists(p):
        return []
    rows = [r for r in read_csv(p) if not r["job"].startswith("velocity_state_")]
    runs = sum(int(r["runs"]) for r in rows)
    wall = sum(float(r["wall_s"]) for r in rows)
    main = [r for r in rows if r["job"].endswith("_main") or r["job"].endswith("_ranges")]
    timed = {r["job"] for r in rows}
    present = [j for j in list(JOBS) + ["fault"] if os.path.isdir(os.path.join(DATA, j))]
    present += ["manoeuvre_" + v for v in MANOEUVRE if os.path.isdir(os.path.join(DATA, "manoeuvre", v))]
    stale = [j for j in present if j not in timed]
    note = []
    if stale:
        note = ["Not rerun in that step (older data, produced before the particle filter's random stream changed; "
                "the same models otherwise): %s. `--run --only <job>` regenerates them." % ", ".join(stale), ""]
    missing = [j for j in JOBS if not os.path.isdir(os.path.join(DATA, j))]
    if missing:
        note += ["Not available yet: %s." % ", ".join(missing), ""]
    return note + ["Wall time of the `--run` step that produced these data (`data/timing.csv`, --threads %s on a %s-CPU "
            "machine shared with other work, `nice -n 10`): %d runs in %.1f min; of these the trials 0-37 matrix "
            "jobs (%s) %d runs in %.1f min." % (rows[0]["threads"], rows[0]["cpus"], runs, wall / 60.0,
                                              ", ".join(r["job"] for r in main), sum(int(r["runs"]) for r in main),
                                              sum(float(r["wall_s"]) for r in main) / 60.0), ""]


def write_page():
    meta = trial_meta()
    jobs = {j: load_job(j) for j in JOBS}
    P = ["# Tracking results (thesis chapter 5: 3-UUV team vs fixed LBL array)", "",
         "Generated by `src/tracking_planner/scripts/make_tracking_results.py` from the CSVs in "
         "`docs/results/tracking/data/` (regenerate the data with `make_tracking_results.py --run --bin "
         "devel/lib/tracking_planner/tracking_trials --seeds 10 --threads 2`; do not edit by hand).", "",
         "Each value is the mean over the seeds of the per-run RMSE (error sampled each second over the whole "
         "mission, Sec. 5.3) ± the half-width of its 95 % Student-t interval. *fixes/run*: filter updates per run; "
         "*tracked*: share of the mission's 1 s samples with error <= 100 m. Verdict (tracking_trials): "
         "\"UUV better\" / \"LBL better\" only when the two 95 % intervals are disjoint, \"untestable\" when either "
         "side averages fewer than 30 fixes per run, otherwise \"tie\".", ""] + timing_lines() + [
         "## Acoustic readings", "",
         "- **default** (`config/tracking/trials.yaml`): broadside TS 25 dB (Sec. 5.2.1, the Eq. 5.6 aspect shape "
         "shifted); Table 5.4 spherical spreading (Eq. 5.7) with 3.007 dB/km absorption, the value Table 5.4's own "
         "one-way SNR column implies; Table 5.5 cylindrical spreading (Eq. 5.8) with Ainslie & McColm absorption.",
         "- **literal** (`config/tracking/trials_literal.yaml`): Eq. 5.6 TS of the prism (14.9 dB broadside) and "
         "Ainslie & McColm absorption (4.72 dB/km) everywhere; spreading as in the default.",
         "- Why, equation by equation: `docs/fidelity/tracking_planner.md`.", "",
         "Per environment (`tracking_trials --snr-table [--trials-file F]`): one-way SNR at 6 km beside the thesis's "
         "Tables 5.4/5.5 column, and the predicted detection range (P_D - P_F >= 0.5 for one ping).", ""]
    P += snr_table()
    P.append("")
    readme_rows = []
    for reading in READINGS:
        main = jobs.get("%s_main" % reading)
        if not main:
            continue
        c = counts(main, "uuv_vs_lbl", "UUV", "LBL")
        L, within = main_table(main, meta, reading)
        P += ["## UUV vs LBL, %s reading (%d seeds: %s..%s)" % (reading, len(main["seeds"]), main["seeds"][0],
                                                              main["seeds"][-1]), "",
              "Verdict counts over the 36 mobile trials (1-18, 20-37; the thesis reports UUV < LBL in all 36): "
              "**%s**. UUV RMSE within a factor 2 (0.5x to 2x) of the thesis's UUV column in %d of 36." % (counts_text(c), within), ""]
        P += L
        P.append("")
        for t in (7, 8, 9):
            v = main["verdicts"].get((t, "uuv_vs_lbl"))
            if v:
                P.append("- trial %d (manoeuvre goal: UUV better): %s." % (t, v["verdict"]))
        P.append("- Why goals are missed (docs/fidelity/tracking_planner.md, \"Manoeuvre goals\"): a tie in trial 7 "
                 "comes from the LBL dead-reckoning the straight T1 track after its last fix while the 2 kn UUVs fall "
                 "behind the 4 kn target in some seeds; the within-2x count is low because configuration 1 at 55 dB "
                 "is 4-5x below the thesis's UUV column and configuration 2's whole-mission RMSE is mostly the ramp "
                 "before the first fix (section \"Where the RMSE comes from\"); NL 80 dB and 3-4 kn trials are "
                 "untestable for lack of LBL fixes.")
        not_better = [t for t in MOBILE if main["verdicts"].get((t, "uuv_vs_lbl"), {}).get("verdict") != "UUV better"]
        P.append("- Trials where the thesis reports UUV < LBL but ours is not \"UUV better\": %s." %
                 (", ".join(str(t) for t in not_better) or "none"))
        P.append("")
        readme_rows.append((reading, c, within, len(main["seeds"])))
        rj = jobs.get("%s_ranges" % reading)
        if rj:
            c2 = counts(rj, "uuv-ranges_vs_lbl-ranges", "UUV-ranges", "LBL-ranges")
            L2, good, total = ranges_table(rj, main)
            P += ["### Beyond the thesis: range-likelihood tracker (%s reading)" % reading, "",
                  "`uuv-ranges` = the UUV team with the range-likelihood tracker (`tracker.mode: ranges` with the "
                  "detection model and a per-particle velocity state matched to the PCRLB's motion model), against "
                  "`lbl-ranges` (the beacons with the same tracker). RMSE/PCRLB = mean over "
                  "seeds of the run's RMSE over its PCRLB-RMSE. The bound starts from the 300 m prior while the tracker's prior "
                  "is centred on the target's true entry point, so early in a run the estimate beats the bound and a ratio "
                  "below 1 is possible; read the ratio as an order of magnitude. Verdict counts (36 mobile trials): **%s**. "
                  "RMSE/PCRLB <= 1.5 in %d of the %d trials where uuv-ranges averages >= 30 fixes per run." %
                  (counts_text(c2), good, total), ""]
            P += L2
            P.append("")
            P += ranges_motion_lines(reading, rj, jobs.get("%s_ranges_running_average" % reading))
            readme_rows[-1] = readme_rows[-1] + (c2, good, total)
    fig_lines = []
    for job, tag in (("figures", "default"), ("figures_literal", "literal")):
        for name in figures(job, tag):
            fig_lines.append("![%s](tracking/%s)" % (name, name))
    P += ["## Sec. 5.3: configuration-1 LBL loses the target past x ~ 4000 m", ""]
    for job, tag in (("figures", "default"), ("figures_literal", "literal")):
        lines = lbl_loss_lines(job)
        if lines:
            P.append("%s reading:" % tag)
            P += lines
            P.append("")
    ff = first_fix_lines()
    if ff:
        P += ["## Where the RMSE comes from: before and after the first fix (figure runs, seed 1)", "",
              "Until its first fix the estimate is the prior at the Narrows entry (0, 1000) m while the target moves "
              "on, so the error grows at the target's speed; the whole-mission RMSE (the thesis's measure, Sec. 5.3) "
              "carries that ramp. Computed from the committed 10 s samples of the figure runs.", ""]
        P += ff
        P.append("")
    ml = manoeuvre_lines()
    if ml:
        P += ["## Manoeuvres: heading trigger and velocity window (trials 7, 8, 9, UUV, default acoustics)", "",
              "`data/manoeuvre/<variant>/summary.csv`, trials files `config/tracking/variants/manoeuvre_<variant>.yaml`: "
              "A = the default acoustics with the planner's `heading_full_scale_deg: 180` (the first reading), "
              "B = the default (0.2 rad trigger, 120 s window; the rows of the main matrix), C = A with "
              "`tracker.filter.velocity_window_s: 60`, D = B with the 60 s window; all on the same seeds. "
              "UUV RMSE [m], mean ± 95 % interval.", ""]
        P += ml
        P.append("")
    P += velocity_state_lines()
    fl = fault_lines()
    if fl:
        P += ["## Fault trial (beyond the thesis): one UUV lost mid-mission", "",
              "Trial 38 = trial 1 in `tracker: {mode: ranges}` with UUV 3 (beacon 3 for LBL) lost at t = 2000 s; "
              "trial 39 = the same without the loss (`tracking_trials --trial 38,39 --solution lbl,uuv --seeds N`). "
              "RMSE [m], mean ± 95 % interval over the seeds; before / after = over t < 2000 s / t >= 2000 s "
              "(`data/fault/`).", ""]
        P += fl
        P.append("")
    P += ["## Figures (Figs. 5.10 / 5.11 style, seed 1; committed runs decimated to 10 s)", ""] + fig_lines + [""]
    with open(DOC, "w") as f:
        f.write("\n".join(P))
    print("wrote", DOC)
    update_readme(readme_rows)


def update_readme(rows):
    begin, end = "<!-- tracking-results:begin -->", "<!-- tracking-results:end -->"
    with open(README) as f:
        s = f.read()
    if begin not in s:
        print("README: no %s marker, not updated" % begin)
        return
    lines = []
    for r in rows:
        reading, c, within, n = r[:4]
        text = ("| Ch. 5 3-UUV tracking beats fixed LBL in trials 1-18, 20-37 (%s acoustics) | verdicts over 36 trials, "
                "%d seeds, 95 %% intervals: %s; UUV RMSE within 0.5x-2x of the thesis's UUV column in %d of 36 | "
                "`docs/results/tracking.md` |" % (reading, n, counts_text(c), within))
        lines.append(text)
        if len(r) > 4:
            c2, good, total = r[4:]
            older = "" if "%s_ranges" % reading in timed_jobs() else " (older data: before the filter's stream change)"
            lines.append("| Beyond ch. 5: range-likelihood tracker, UUV team vs LBL (%s acoustics) | %s; RMSE/PCRLB <= 1.5 "
                         "in %d of %d trials with regular fixes%s | `docs/results/tracking.md` |" % (reading, counts_text(c2), good,
                                                                                            total, older))
    new = begin + "\n" + "\n".join(lines) + "\n" + end
    s = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda m: new, s, flags=re.S)
    with open(README, "w") as f:
        f.write(s)
    print("updated", README)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", action="store_true", help="run the matrix (slow), then collect and write")
    ap.add_argument("--collect", metavar="WORK", help="copy the CSVs of WORK/<job> into the data directory")
    ap.add_argument("--bin", default=os.path.join(REPO, "devel", "lib", "tracking_planner", "tracking_trials"))
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--work", default="/tmp/tracking_matrix")
    ap.add_argument("--only", help="with --run: only these jobs (comma list of %s, fault, %s)" % (
        ", ".join(JOBS), ", ".join(VARIANT_JOBS)))
    a = ap.parse_args()
    if a.run:
        run_matrix(a)
    elif a.collect:
        collect(a.collect)
    write_page()


if __name__ == "__main__":
    main()
