#!/usr/bin/python3
"""Section "3-UUV solution vs LBL, Tables 5.4 and 5.5" of docs/results/tracking.md, from the
outputs of

  tracking_trials --all --solution both --seeds 10 --out MATRIX        (trials 0-37)
  tracking_trials --trial 38,39 --solution both --seeds 10 --out FAULT (fault trial)

(summary.csv or summary_shard*of*.csv in each directory, per-run CSVs in DIR/runs).

  make_tracking_collab_results.py --matrix MATRIX --fault FAULT [--images DOC_DIR/tracking]
                                  [--doc-dir DOC_DIR] [--out section.md]

make_tracking_results.py calls collab_section() to put the section into the page; run alone,
this script prints the section (or writes it to --out).
"""
import argparse
import csv
import glob
import math
import os
import statistics
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.realpath(os.path.join(HERE, "..", "..", ".."))
CONFIG = os.path.join(REPO, "config", "tracking")

# Two-sided 95 % Student t quantiles t(0.975, df), df = 1..30.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042]


def read_summaries(d):
    files = sorted(glob.glob(os.path.join(d, "summary.csv")) + glob.glob(os.path.join(d, "summary_shard*of*.csv")))
    if not files:
        sys.exit("make_tracking_collab_results.py: no summary*.csv in %s" % d)
    rows, seen = [], set()
    for p in files:
        with open(p) as f:
            for r in csv.DictReader(f):
                key = (int(r["trial"]), r["solution"], int(r["seed"]))
                if key in seen:
                    continue
                seen.add(key)
                rows.append(r)
    return rows


def group(rows):
    out = {}
    for r in rows:
        out.setdefault((int(r["trial"]), r["solution"]), []).append(r)
    for v in out.values():
        v.sort(key=lambda r: int(r["seed"]))
    return out


def mean_ci(values):
    """Mean and half-width of the 95 % t confidence interval of the mean."""
    v = [x for x in values if not math.isnan(x)]
    if not v:
        return float("nan"), float("nan"), 0
    m = statistics.mean(v)
    if len(v) < 2:
        return m, float("nan"), len(v)
    t = T975[min(len(v) - 1, len(T975)) - 1]
    return m, t * statistics.stdev(v) / math.sqrt(len(v)), len(v)


def col(rows, key):
    return [float(r[key]) if r[key] not in ("", "nan") else float("nan") for r in rows]


def fmt(m, h=None):
    if m is None or math.isnan(m):
        return ""
    if h is None:
        return "%.1f" % m
    return "%.1f ± %.1f" % (m, h) if not math.isnan(h) else "%.1f" % m


def trial_meta(trials_file):
    with open(trials_file) as f:
        doc = yaml.safe_load(f)
    with open(os.path.join(os.path.dirname(trials_file), doc["world"])) as f:
        world = yaml.safe_load(f)
    meta = {}
    for t in doc["trials"]:
        env = t["environment"]
        nl = world["environments"][env].get("noise_level_db")
        th = t.get("thesis", {}) or {}
        meta[int(t["id"])] = dict(configuration=str(t["configuration"]), trajectory=t["trajectory"],
                                  environment=env, nl=nl, v=float(t["target_speed_kn"]),
                                  uuv_speed=float(t["uuv_speed_kn"]),
                                  th_lbl=th.get("lbl_rmse_m"), th_uuv=th.get("uuv_rmse_m"),
                                  overrides=t.get("overrides", {}) or {})
    return meta


def rmse_after(path, t0, key="error_m"):
    with open(path) as f:
        e = [float(r[key]) for r in csv.DictReader(f) if float(r["t_s"]) >= t0]
    return math.sqrt(sum(x * x for x in e) / len(e)) if e else float("nan")


def fmt2(m, h):
    return "" if math.isnan(m) else ("%.2f ± %.2f" % (m, h) if not math.isnan(h) else "%.2f" % m)


def plot(cmd):
    print("+", " ".join(cmd), file=sys.stderr)
    subprocess.run(cmd, check=True)


def collab_section(matrix, fault, images_dir, doc_dir, trials_file=os.path.join(CONFIG, "trials.yaml"),
                   make_plots=True):
    meta = trial_meta(trials_file)
    g = group(read_summaries(matrix))
    seeds = sorted({int(r["seed"]) for v in g.values() for r in v})
    L = []
    L.append("## 3-UUV solution vs LBL, Tables 5.4 and 5.5\n")
    L.append("From `tracking_trials --all --solution both --seeds %d --out %s` (UUV = the collaborative "
             "Q-learning policy, `src/multi_qlearning_policy.cpp`; LBL = the stationary beacons; same "
             "seeds for both; trials 0 and 19 run the UUV solution with stationary UUVs). Values: mean "
             "± half-width of the 95 %% confidence interval of the mean (Student t) over seeds %d..%d "
             "of the per-run RMSE [m] (error sampled each second over the whole mission). UUV/LBL = "
             "ratio of the means; RMSE/PCRLB = mean over seeds of the UUV run's RMSE over its "
             "PCRLB-RMSE (bound along the UUVs' actual paths).\n"
             % (len(seeds), os.path.relpath(matrix, REPO) if matrix.startswith(REPO) else matrix,
                seeds[0], seeds[-1]))
    L.append("| trial | config | NL (dB) | traj. | target (kn) | thesis UUV | thesis LBL | ours UUV | ours LBL | UUV/LBL | RMSE/PCRLB UUV | seeds UUV < LBL | UUV runs with a fix | UUV fixes per run | UUV final error |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    res = {}
    for k in sorted({k for k, _ in g}):
        if k not in meta:
            continue
        u = g.get((k, "uuv"), [])
        b = g.get((k, "lbl"), [])
        mu, hu, nu = mean_ci(col(u, "rmse_m"))
        ml, hl, nl_ = mean_ci(col(b, "rmse_m"))
        rp, _, _ = mean_ci(col(u, "rmse_over_pcrlb"))
        bs = {int(r["seed"]): float(r["rmse_m"]) for r in b}
        wins = sum(1 for r in u if int(r["seed"]) in bs and float(r["rmse_m"]) < bs[int(r["seed"])])
        pairs = sum(1 for r in u if int(r["seed"]) in bs)
        res[k] = dict(mu=mu, hu=hu, ml=ml, hl=hl, u=u, b=b)
        m = meta[k]
        fixed = sum(1 for r in u if float(r["time_first_fix_s"]) >= 0)
        nfix, _, _ = mean_ci(col(u, "fixes"))
        fin, _, _ = mean_ci(col(u, "final_error_m"))
        res[k].update(fixed=fixed, nfix=nfix, n=len(u))
        L.append("| %d | %s | %s | %s | %g | %s | %s | %s | %s | %s | %s | %d/%d | %d/%d | %.0f | %.0f |" % (
            k, m["configuration"], fmt(m["nl"]), m["trajectory"], m["v"], fmt(m["th_uuv"] or float("nan")),
            fmt(m["th_lbl"] or float("nan")), fmt(mu, hu), fmt(ml, hl),
            "%.2f" % (mu / ml) if ml > 0 else "", "%.1f" % rp if not math.isnan(rp) else "", wins, pairs,
            fixed, len(u), nfix, fin))
    L.append("")
    # Where the UUV team gets fixes (trilateration needs 3 detections in one cycle).
    good = [k for k in res if k not in (0, 19) and res[k]["fixed"] == res[k]["n"] and res[k]["n"] > 0]
    poor = [k for k in res if k not in (0, 19) and res[k]["nfix"] < 30]
    sig = sorted(k for k in res if k not in (0, 19) and res[k]["mu"] + res[k]["hu"] < res[k]["ml"] - res[k]["hl"])
    ratios = [res[k]["ml"] / res[k]["mu"] for k in sig if res[k]["mu"] > 0]
    worse = sorted(k for k in res if k not in (0, 19) and res[k]["mu"] >= res[k]["ml"] and k in good)
    L.append("Fixes: the UUV team gets a trilateration fix in every run of trials %s; in trials %s it "
             "averages fewer than 30 fixes per run, so there the estimate mostly stays at the prior near "
             "the basin entrance and both solutions' RMSE is essentially the distance from the prior to "
             "the target (the detection-range limit explained for LBL below: see the range table above; "
             "the thesis's acoustics give several km). Where the UUV's 95 %% interval lies below LBL's "
             "(trials %s) LBL's mean RMSE is %.1f-%.1fx the UUV's. Trials with fixes in every run where "
             "the UUV mean is not below LBL: %s (compare the final-error column: the target is lost "
             "before the end of the mission).\n"
             % (", ".join(str(k) for k in sorted(good)), ", ".join(str(k) for k in sorted(poor)),
                ", ".join(str(k) for k in sig), min(ratios) if ratios else float("nan"),
                max(ratios) if ratios else float("nan"), ", ".join(str(k) for k in worse) or "none"))

    # (a) UUV below LBL in trials 1-18 and 20-37.
    moving = [k for k in list(range(1, 19)) + list(range(20, 38)) if k in res]
    below = [k for k in moving if res[k]["mu"] < res[k]["ml"]]
    sig = [k for k in moving if res[k]["mu"] + res[k]["hu"] < res[k]["ml"] - res[k]["hl"]]
    not_below = [k for k in moving if k not in below]
    L.append("### Thesis claims checked\n")
    L.append("- **(a) UUV below LBL in trials 1-18 and 20-37** (thesis: all 36). Ours: mean UUV RMSE < "
             "mean LBL RMSE in **%d of %d** trials; the 95 %% intervals are disjoint (UUV upper < LBL "
             "lower) in %d of %d.%s"
             % (len(below), len(moving), len(sig), len(moving),
                (" Not below: trials %s." % ", ".join(str(k) for k in not_below)) if not_below else ""))

    # (b) error grows with noise level and with target speed, per group.
    def gmean(ks, key):
        v = [res[k][key] for k in ks if k in res and not math.isnan(res[k][key])]
        return statistics.mean(v) if v else float("nan")

    def thmean(ks, key):
        v = [meta[k][key] for k in ks if k in meta and meta[k][key] is not None]
        return statistics.mean(v) if v else float("nan")

    groups = [("Table 5.4, configuration 1", 1, 10), ("Table 5.5, configuration 2", 20, 29)]
    L.append("- **(b) errors grow with noise level and target speed** (thesis Sec. 5.3). Group means "
             "over the three trajectories, ours (thesis) [m]:\n")
    L.append("  | group | solution | 2 kn | 3 kn | 4 kn | grows with speed? | all 9 trials | grows with NL? |")
    L.append("  |---|---|---|---|---|---|---|---|")
    for title, lo_start, hi_start in groups:
        for start in (lo_start, hi_start):
            ks = list(range(start, start + 9))
            nl = meta[start]["nl"]
            for sol, key, thk in (("UUV", "mu", "th_uuv"), ("LBL", "ml", "th_lbl")):
                sp = [gmean(ks[3 * i:3 * i + 3], key) for i in range(3)]
                th = [thmean(ks[3 * i:3 * i + 3], thk) for i in range(3)]
                grows = all(sp[i] < sp[i + 1] for i in range(2))
                th_grows = all(th[i] < th[i + 1] for i in range(2))
                allm = gmean(ks, key)
                if start == hi_start:
                    low = gmean(list(range(lo_start, lo_start + 9)), key)
                    pair = sum(1 for k in ks if k in res and k - 9 in res and res[k][key] > res[k - 9][key])
                    th_hi = thmean(ks, thk)
                    th_lo = thmean(list(range(lo_start, lo_start + 9)), thk)
                    nl_txt = "%s (%.1f vs %.1f at the lower NL; %d/9 trial pairs; thesis %.1f vs %.1f)" % (
                        "yes" if allm > low else "no", allm, low, pair, th_hi, th_lo)
                else:
                    nl_txt = "(lower NL)"
                L.append("  | %s, NL %g dB | %s | %s | %s | %s | %s (thesis %s) | %s | %s |" % (
                    title, nl, sol, "%.1f (%.1f)" % (sp[0], th[0]), "%.1f (%.1f)" % (sp[1], th[1]),
                    "%.1f (%.1f)" % (sp[2], th[2]), "yes" if grows else "no", "yes" if th_grows else "no",
                    fmt(allm), nl_txt))
    L.append("")

    # (c) trials 0 and 19: UUV == LBL.
    for k in (0, 19):
        if k not in res:
            continue
        bs = {int(r["seed"]): r["rmse_m"] for r in res[k]["b"]}
        same = sum(1 for r in res[k]["u"] if bs.get(int(r["seed"])) == r["rmse_m"])
        L.append("- **(c) trial %d: UUV == LBL** (stationary UUVs at the beacon positions; thesis %s vs %s m). "
                 "Ours: UUV %s, LBL %s; identical RMSE in %d of %d seeds (same engine, seeds and geometry)."
                 % (k, fmt(meta[k]["th_uuv"]), fmt(meta[k]["th_lbl"]), fmt(res[k]["mu"], res[k]["hu"]),
                    fmt(res[k]["ml"], res[k]["hl"]), same, len(res[k]["u"])))
    L.append("")

    # Fault trial.
    fr = group(read_summaries(fault)) if fault else {}
    if fr:
        lost = [k for k in sorted({k for k, _ in fr}) if meta.get(k, {}).get("overrides", {}).get("mission", {}).get("lost_sensor", -1) >= 0]
        L.append("### Fault trial (beyond the thesis): one UUV lost mid-mission\n")
        for k in lost:
            ms = meta[k]["overrides"]["mission"]
            ref = [j for j in fr if j[0] != k and meta.get(j[0], {}).get("overrides", {}).get("mission", {}).get("lost_sensor", -1) < 0]
            refk = ref[0][0] if ref else None
            t_loss = float(ms["lost_at_s"])
            L.append("Trial %d = trial 1 (T1, configuration 1, NL 55 dB, 2 kn) in `tracker: {mode: ranges}` with UUV %d "
                     "lost at t = %g s (it stops and pings no more; the planner replans for the two left, the "
                     "tracker expects 2 reports per cycle); trial %s = the same without the loss (3 UUVs, "
                     "same mode: the fair comparison; `tracking_trials --trial %d,%s --solution both --seeds %d "
                     "--out %s`). RMSE [m], mean ± 95 %% CI over the seeds; \"after loss\" = RMSE over t >= %g s "
                     "from the per-run CSVs.\n"
                     % (k, int(ms["lost_sensor"]) + 1, t_loss, refk, k, refk,
                        len(fr[(k, "uuv")]), os.path.relpath(fault, REPO) if fault.startswith(REPO) else fault, t_loss))
            L.append("| run | solution | RMSE whole mission | RMSE before (t < %g s) | RMSE after loss (t >= %g s) | PCRLB-RMSE after loss |" % (t_loss, t_loss))
            L.append("|---|---|---|---|---|---|")
            after_mean = {}
            for kk, label in ((k, "trial %d (UUV %d lost)" % (k, int(ms["lost_sensor"]) + 1)), (refk, "trial %s (no loss)" % refk)):
                if kk is None:
                    continue
                for sol in ("uuv", "lbl"):
                    rows = fr.get((kk, sol), [])
                    if not rows:
                        continue
                    after, before, bound = [], [], []
                    for r in rows:
                        p = os.path.join(fault, "runs", "trial%d_%s_seed%s.csv" % (kk, sol, r["seed"]))
                        if os.path.exists(p):
                            after.append(rmse_after(p, t_loss))
                            bound.append(rmse_after(p, t_loss, "pcrlb_m"))
                            with open(p) as f:
                                e = [float(x["error_m"]) for x in csv.DictReader(f) if float(x["t_s"]) < t_loss]
                            before.append(math.sqrt(sum(x * x for x in e) / len(e)) if e else float("nan"))
                    m, h, _ = mean_ci(col(rows, "rmse_m"))
                    ma, ha, _ = mean_ci(after)
                    mb, hb, _ = mean_ci(before)
                    mp, hp, _ = mean_ci(bound)
                    after_mean[(kk, sol)] = (after, ma)
                    L.append("| %s | %s | %s | %s | %s | %s |" % (label, "3-UUV team" if sol == "uuv" and kk == refk else
                                                         ("2 UUVs after the loss" if sol == "uuv" else
                                                          ("LBL, beacon %d lost" % (int(ms["lost_sensor"]) + 1) if kk == k else "LBL")),
                                                         fmt(m, h), fmt(mb, hb), fmt2(ma, ha), fmt2(mp, hp)))
            L.append("")
            fu, mfu = after_mean.get((k, "uuv"), ([], float("nan")))
            ru, mru = after_mean.get((refk, "uuv"), ([], float("nan")))
            if fu and ru:
                L.append("Degradation of the UUV solution by the loss, RMSE over t >= %g s: %.2f m with 2 UUVs vs "
                         "%.2f m with 3 (ratio %.2f); same-seed comparison: the loss raises it in %d of %d seeds. "
                         "Before the loss both trials are identical run-for-run (same seeds), so the whole-mission "
                         "RMSE, dominated by the ramp before the first fix, hides the difference.\n"
                         % (t_loss, mfu, mru, mfu / mru, sum(1 for a, b in zip(fu, ru) if a > b), min(len(fu), len(ru))))
            if make_plots and images_dir and refk is not None:
                png = os.path.join(images_dir, "fault_trial%d_vs_%s.png" % (k, refk))
                plot([sys.executable, os.path.join(HERE, "plot_tracking.py"), "--runs", os.path.join(fault, "runs"),
                      "--trials", "%d,%s" % (k, refk), "--seed", "1", "--solutions", "lbl,uuv", "--out", png,
                      "--dpi", "80", "--title", "Fault trial %d (UUV %d lost at %g s) vs trial %s (seed 1)"
                      % (k, int(ms["lost_sensor"]) + 1, t_loss, refk)])
                L.append("![fault trial](%s)\n" % os.path.relpath(png, doc_dir))

    if make_plots and images_dir:
        L.append("### Plots like Figs. 5.10 / 5.11 (seed 1)\n")
        L.append("Left: target (black), LBL (red) and UUV (blue) estimates, beacons/UUV starts (triangles) and "
                 "the UUV paths (dotted cyan) adapting to the target; right: error against time with the "
                 "PCRLB (dashed), log scale.\n")
        for trials, tag in (("1,2,3", "fig510_511_trials1-3"), ("7,8,9", "fig510_511_trials7-9")):
            png = os.path.join(images_dir, "uuv_vs_lbl_%s.png" % tag)
            plot([sys.executable, os.path.join(HERE, "plot_tracking.py"), "--runs", os.path.join(matrix, "runs"),
                  "--trials", trials, "--seed", "1", "--solutions", "lbl,uuv", "--out", png, "--dpi", "80",
                  "--title", "UUV (Q-learning) vs LBL, trials %s (seed 1)" % trials])
            L.append("- trials %s: ![%s](%s)" % (trials, tag, os.path.relpath(png, doc_dir)))
        L.append("")
    return L


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--matrix", required=True)
    ap.add_argument("--fault", default="")
    ap.add_argument("--doc-dir", default=os.path.join(REPO, "docs", "results"))
    ap.add_argument("--images", default="", help="directory for the PNGs (default DOC_DIR/tracking)")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    images = a.images or os.path.join(a.doc_dir, "tracking")
    os.makedirs(images, exist_ok=True)
    L = collab_section(os.path.realpath(a.matrix), os.path.realpath(a.fault) if a.fault else "", images,
                       a.doc_dir, make_plots=not a.no_plots)
    text = "\n".join(L) + "\n"
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
