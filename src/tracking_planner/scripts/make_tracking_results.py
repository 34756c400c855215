#!/usr/bin/python3
"""Generate docs/results/tracking.md: our LBL column of thesis Tables 5.4/5.5 (and the
stationary-UUV reference trials 0 and 19) beside the thesis's values, the one-way SNR at 6 km
per noise level, the PCRLB per trial and Fig. 5.11-style plots; with --matrix also the 3-UUV
solution vs LBL section and the fault trial (make_tracking_collab_results.py).

  make_tracking_results.py [--bin PATH/tracking_trials] [--seeds 5] [--work /tmp/tracking_results]
                           [--doc PATH/docs/results/tracking.md] [--reuse]
                           [--matrix DIR --fault DIR]   (outputs of tracking_trials --all
                           --solution both --seeds 10 and --trial 38,39 --solution both)

Without --bin it runs `rosrun tracking_planner tracking_trials` (source devel/setup.bash first).
"""
import argparse
import csv
import io
import math
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.realpath(os.path.join(HERE, "..", "..", ".."))
CONFIG = os.path.join(REPO, "config", "tracking")


def runner(a):
    return [a.bin] if a.bin else ["rosrun", "tracking_planner", "tracking_trials"]


def run(cmd):
    print("+", " ".join(cmd), file=sys.stderr)
    return subprocess.run(cmd, check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def stats(rows, key):
    v = [float(r[key]) for r in rows if r[key] != ""]
    if not v:
        return float("nan"), float("nan")
    return statistics.mean(v), (statistics.stdev(v) if len(v) > 1 else 0.0)


def by_trial(rows, solution):
    out = {}
    for r in rows:
        if r["solution"] == solution:
            out.setdefault(int(r["trial"]), []).append(r)
    return out


def f1(x):
    return "" if x is None or (isinstance(x, float) and math.isnan(x)) else "%.1f" % x


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.environ.get("TRACKING_TRIALS", ""))
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--work", default="/tmp/tracking_results")
    ap.add_argument("--doc", default=os.path.join(REPO, "docs", "results", "tracking.md"))
    ap.add_argument("--reuse", action="store_true",
                    help="reuse the summaries/runs already in --work (only regenerate the page and plots)")
    ap.add_argument("--matrix", default="", help="tracking_trials --all --solution both output dir")
    ap.add_argument("--fault", default="", help="tracking_trials --trial 38,39 --solution both output dir")
    a = ap.parse_args()
    doc_dir = os.path.dirname(a.doc)
    os.makedirs(doc_dir, exist_ok=True)
    seeds = str(a.seeds)

    variants = [
        ("default", os.path.join(CONFIG, "trials.yaml"), "trilateration, Eq. 5.6 TS, Table 5.5 mixed spreading"),
        ("ranges", os.path.join(CONFIG, "trials_ranges.yaml"), "as default, range-likelihood update"),
        ("calibrated", os.path.join(CONFIG, "trials_thesis_calibrated.yaml"),
         "trilateration, broadside TS 25 dB, Table 5.5 pure cylindrical"),
    ]
    results = {}
    for name, tf, _ in variants:
        out = os.path.join(a.work, name)
        if not (a.reuse and os.path.exists(os.path.join(out, "summary.csv"))):
            run(runner(a) + ["--all", "--solution", "lbl", "--seeds", seeds, "--trials-file", tf,
                             "--out", out, "--no-progress"])
        results[name] = by_trial(read_csv(os.path.join(out, "summary.csv")), "lbl")
    ref_out = os.path.join(a.work, "reference_uuv")
    if not (a.reuse and os.path.exists(os.path.join(ref_out, "summary.csv"))):
        run(runner(a) + ["--trial", "0,19", "--solution", "uuv", "--seeds", seeds, "--out", ref_out, "--no-progress"])
    ref = by_trial(read_csv(os.path.join(ref_out, "summary.csv")), "uuv")
    snr = list(csv.DictReader(io.StringIO(run(runner(a) + ["--snr-table"]))))
    det = list(csv.DictReader(io.StringIO(run(runner(a) + ["--detection-table"]))))
    cal_det = list(csv.DictReader(io.StringIO(run(runner(a) + [
        "--detection-table", "--trials-file", os.path.join(CONFIG, "trials_thesis_calibrated.yaml")]))))

    # Plots (seed 1): Fig. 5.11 trials (configuration 1) and Fig. 5.14 trials (configuration 2).
    plot = os.path.join(HERE, "plot_tracking.py")
    figs = []
    for name in ("default", "calibrated"):
        for trials, tag in (("1,2,3,7,8,9", "fig511"), ("20,21,22,26,27,28", "fig514")):
            png = os.path.join(doc_dir, "tracking_%s_%s.png" % (tag, name))
            run([sys.executable, plot, "--runs", os.path.join(a.work, name, "runs"), "--trials", trials,
                 "--seed", "1", "--solutions", "lbl", "--out", png,
                 "--title", "LBL, %s variant (seed 1)" % name])
            figs.append((tag, name, os.path.basename(png)))

    thesis = {}
    for r in read_csv(os.path.join(a.work, "default", "summary.csv")):
        thesis[int(r["trial"])] = (r["thesis_lbl_rmse_m"], r["thesis_uuv_rmse_m"])

    def det_range(rows, env, key):
        best = 0.0
        for r in rows:
            if r["environment"] == env and float(r[key]) >= 0.5:
                best = max(best, float(r["range_m"]))
        return best

    L = []
    L.append("# Tracking results (thesis chapter 5: LBL baseline and the 3-UUV solution)\n")
    cmdline = " ".join(["src/tracking_planner/scripts/make_tracking_results.py"] + [
        os.path.relpath(x, REPO) if os.path.isabs(x) and x.startswith(REPO) else x for x in sys.argv[1:]])
    L.append("Generated by `%s` (runs `tracking_trials` unless `--reuse`; do not edit by hand). "
             "In the LBL sections each value is the mean (± standard "
             "deviation) over seeds 1..%d of the per-run RMSE, the root of the mean squared "
             "position error sampled each second over the whole mission (Sec. 5.3).\n" % (cmdline, a.seeds))
    L.append("## One-way SNR at 6 km (Tables 5.4 / 5.5 'acoustic environment' column)\n")
    L.append("| environment | NL (dB) | thesis (dB) | ours, spherical Eq. 5.7 | ours, cylindrical Eq. 5.8 | ours, mixed (spherical to 40 m) | ours, as configured | alpha (dB/km) |")
    L.append("|---|---|---|---|---|---|---|---|")
    for r in sorted(snr, key=lambda r: float(r["noise_level_db"])):
        L.append("| %s | %s | %s | %s | %s | %s | %s (%s) | %s |" % (
            r["environment"], r["noise_level_db"], r["thesis_one_way_snr_6km_db"], r["ours_spherical_db"],
            r["ours_cylindrical_db"], r["ours_mixed_db"], r["ours_configured_db"], r["spreading"],
            r["absorption_db_per_km"]))
    L.append("")
    L.append("Range [m] up to which a ping yields the target echo with probability >= 0.5 "
             "(P_D - P_F from the information-optimal ROC point; `tracking_trials --detection-table`):\n")
    L.append("| environment | broadside, default (TS 14.9 dB) | bow-on, default | broadside, calibrated (TS 25 dB) | bow-on, calibrated |")
    L.append("|---|---|---|---|---|")
    for env in sorted({r["environment"] for r in det}):
        L.append("| %s | %.0f | %.0f | %.0f | %.0f |" % (
            env, det_range(det, env, "p_target_broadside"), det_range(det, env, "p_target_bow"),
            det_range(cal_det, env, "p_target_broadside"), det_range(cal_det, env, "p_target_bow")))
    L.append("")
    L.append("## LBL solution, Tables 5.4 and 5.5\n")
    L.append("Variants: " + "; ".join("**%s** = %s (`%s`)" % (n, d, os.path.basename(t)) for n, t, d in variants) + ".\n")
    L.append("| trial | thesis LBL (m) | ours default (m) | ours ranges (m) | ours calibrated (m) | PCRLB default (m) | RMSE / PCRLB default | first fix default (s) | fixes default |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for k in sorted(results["default"]):
        if not thesis[k][0]:
            continue  # not a thesis trial (fault trials 38/39: see the 3-UUV section)
        d = results["default"][k]
        md, sd = stats(d, "rmse_m")
        mr, sr = stats(results["ranges"].get(k, []), "rmse_m")
        mc, sc = stats(results["calibrated"].get(k, []), "rmse_m")
        pb, _ = stats(d, "pcrlb_rmse_m")
        ratio, _ = stats(d, "rmse_over_pcrlb")
        ff = [float(r["time_first_fix_s"]) for r in d if float(r["time_first_fix_s"]) >= 0]
        fx, _ = stats(d, "fixes")
        L.append("| %d | %s | %s ± %s | %s ± %s | %s ± %s | %s | %s | %s | %s |" % (
            k, thesis[k][0], f1(md), f1(sd), f1(mr), f1(sr), f1(mc), f1(sc), f1(pb), f1(ratio),
            f1(statistics.mean(ff)) if ff else "never", f1(fx)))
    L.append("")
    L.append("## Reference trials 0 and 19: stationary UUVs (`--solution uuv`) vs LBL\n")
    L.append("| trial | thesis LBL | thesis UUV | ours LBL | ours UUV (stationary policy) |")
    L.append("|---|---|---|---|---|")
    for k in (0, 19):
        ml, sl = stats(results["default"][k], "rmse_m")
        mu, su = stats(ref.get(k, []), "rmse_m")
        L.append("| %d | %s | %s | %s ± %s | %s ± %s |" % (k, thesis[k][0], thesis[k][1], f1(ml), f1(sl), f1(mu), f1(su)))
    L.append("")
    L.append("Trials 0/19 run the UUV solution with the stationary policy at the beacon positions; the "
             "engine, sensor model and estimator are the same as for LBL, so the two columns agree to "
             "the seed noise (the runs use identical seeds and are identical run-for-run, which is the "
             "strongest form of the thesis's 'equal up to noise').\n")
    if a.matrix:
        sys.path.insert(0, HERE)
        import make_tracking_collab_results as collab
        images = os.path.join(doc_dir, "tracking")
        os.makedirs(images, exist_ok=True)
        L.extend(collab.collab_section(os.path.realpath(a.matrix), os.path.realpath(a.fault) if a.fault else "",
                                       images, doc_dir))
    L.append("## Plots (seed 1; like Fig. 5.11 / 5.14: track and estimate left, error and PCRLB right)\n")
    for tag, name, png in figs:
        L.append("- %s, %s variant: ![%s %s](%s)" % ("Fig. 5.11 trials 1-3, 7-9" if tag == "fig511" else "Fig. 5.14 trials 20-22, 26-28", name, tag, name, png))
    L.append("")
    L.append(EXPLANATION)
    with open(a.doc, "w") as f:
        f.write("\n".join(L) + "\n")
    print("wrote", a.doc)


EXPLANATION = """## Why our numbers differ from the thesis

- **Detection range.** With Eq. 5.6 applied to the prism's cross-section the broadside target
  strength is 14.9 dB (the thesis quotes 25 dB as typical), and with Ainslie & McColm absorption
  at 24 kHz (4.72 dB/km; the thesis's spherical SNR column implies ~3.0 dB/km) a ping returns the
  target echo with probability >= 0.5 only within the ranges listed above (1.6-2.2 km at NL
  55/85 dB, under 1 km at NL 80/110 dB). The thesis's discussion implies ~3.5-4 km (the LBL
  estimate is lost at x ~ 4000 m in configuration 1 and held between x ~ 2000 and 4500 m in
  configuration 2). Trilateration needs all three beacons in range in the same ping cycle, so
  in the default variant the NL 80 / 110 dB trials and most of configuration 2 never get a fix
  and their error is the distance from the prior at the basin entrance to the target; that is
  the huge default RMSE, not a filter failure (see the 'first fix' column).
- **Calibrated variant.** With broadside TS 25 dB and pure cylindrical spreading (Eq. 5.8) for
  Table 5.5, the detection ranges approach the thesis's; configuration 2 at NL 85 dB then gives
  ~200 m, of the order of the thesis's 75-150 m, and the NL 110 dB trials track for part of
  the mission. The one-way SNR column of the thesis is not consistent with either spreading
  law alone (see the SNR table: -1.3 dB at NL 110 only with spherical spreading to the 40 m
  depth and cylindrical beyond, but then 23.7 dB, not 26.1 dB, at NL 85).
- **After the target leaves the beacons' coverage** the particle filter coasts on the
  running-average velocity (Eqs. 5.1-5.2), so the error grows linearly with the velocity error
  at the time of the last fix for the rest of the mission; the RMSE over the whole mission is
  dominated by this and by the time before the first fix. Both phases depend on choices the
  thesis does not state: mission length (we run until the target reaches x = 7000 m), the
  target's start (0, 1000) and the prior before the first fix (N((0, 1000), 300^2) with zero
  velocity), the ping period (10 s) and the running-average window (120 s).
- **Range likelihoods** (the 'ranges' variant) fuse one or two ranges and the misses through
  the detection model. They help where two beacons hear the target (e.g. trial 0), but with
  only two ranges the position has a mirror ambiguity about the line through the two sensors
  (configuration 2's beacons 1 and 2 share x = 1500 m), and v-hat is only learned from
  three-range fixes in this mode, so some seeds follow the mirror image (large spread in
  configuration 2). The PCRLB column shows how much information the trilateration-only
  estimator leaves unused when fewer than three beacons hear the target (RMSE / PCRLB >> 1).
- **Track re-initialisation** around a fix far outside the particle cloud needs a second,
  consistent fix (false-alarm combinations can pass the 1-dof residual test of a three-range
  fix); the seed-to-seed spread that remains comes from which fixes arrive near the edge of
  coverage, and therefore from the velocity the filter coasts on afterwards.
- **PCRLB** is computed along the true trajectory for the same sensor geometry, nearly-constant
  velocity model (q = 1e-4 m^2/s^3), range information weighted by the probability of a
  delivered target echo; it ignores false alarms, delays and the heading change, so it is a
  loose lower bound during the manoeuvre.
"""

if __name__ == "__main__":
    main()
