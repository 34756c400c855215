#!/usr/bin/python3
"""docs/results/survey.md (and the UUV error-vs-time plot) from survey_study's raw CSVs.

    survey_report.py --csv docs/results/survey --md docs/results/survey.md \
                     --plot docs/results/survey_error_vs_time.png [--readme README.md]

Every number in the page comes from the CSVs: means with 95 % Student-t intervals over seeds;
a verdict is "better"/"worse" only when the two intervals are disjoint, "tie" otherwise,
"untestable" when a side has fewer than 2 runs.
"""
import argparse
import csv
import math
import os
import re
import sys
from collections import defaultdict

MODES = ["adaptive", "adaptive_ekf", "adaptive_constrained", "adaptive_horizon", "station", "station_start",
         "circle", "none"]
ADAPTIVE = ["adaptive", "adaptive_ekf", "adaptive_constrained", "adaptive_horizon"]
BASELINES = ["station", "station_start", "circle", "none"]
MODE_TEXT = {
    "adaptive": "Algorithm 1 as in the thesis: ellipse model (Eqs. 2-5), Eqs. 7-10 as soft penalties in an if/elseif chain",
    "adaptive_ekf": "Algorithm 1 with the covariance (EKF) error model, same penalties",
    "adaptive_constrained": "Algorithm 1 (ellipse) + hard constraints + one-step look-ahead + cumulative penalties",
    "adaptive_horizon": "beyond the thesis: expected EKF covariance trace summed over a 60 s horizon, "
                        "UUV predicted along its planned route (Chitre 2010; Hudson & Seto 2014)",
    "station": "USV holds the scenario's station (open water: beam-side of the hull centre) and pings",
    "station_start": "USV holds its start position and pings",
    "circle": "USV circles the target centre (smallest circle clearing the stand-off) and pings",
    "none": "no ranging: the UUV on dead reckoning alone",
}


def betacf(a, b, x):
    """Continued fraction of the regularised incomplete beta function (Numerical Recipes)."""
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > 1e-300 else 1e-300)
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > 1e-300 else 1e-300)
        c = 1.0 + aa / c
        c = c if abs(c) > 1e-300 else 1e-300
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > 1e-300 else 1e-300)
        c = 1.0 + aa / c
        c = c if abs(c) > 1e-300 else 1e-300
        de = d * c
        h *= de
        if abs(de - 1.0) < 1e-14:
            break
    return h


def betainc(a, b, x):
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    lbt = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log(1.0 - x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(lbt) * betacf(a, b, x) / a
    return 1.0 - math.exp(lbt) * betacf(b, a, 1.0 - x) / b


def t_cdf(t, df):
    x = df / (df + t * t)
    p = 0.5 * betainc(0.5 * df, 0.5, x)
    return 1.0 - p if t > 0 else p


def t_quantile(p, df):
    lo, hi = 0.0, 1000.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if t_cdf(mid, df) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def interval(v):
    """(mean, half-width of the 95 % t interval, n); half-width None when n < 2."""
    n = len(v)
    if n == 0:
        return (float("nan"), None, 0)
    m = sum(v) / n
    if n < 2:
        return (m, None, n)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1))
    return (m, t_quantile(0.975, n - 1) * sd / math.sqrt(n), n)


def verdict(a, b):
    """Lower is better (errors)."""
    (ma, ha, na), (mb, hb, nb) = a, b
    if ha is None or hb is None:
        return "untestable"
    if ma + ha < mb - hb:
        return "better"
    if ma - ha > mb + hb:
        return "worse"
    return "tie"


def fmt(iv, prec=2):
    m, h, n = iv
    if n == 0:
        return "-"
    if h is None:
        return f"{m:.{prec}f}"
    return f"{m:.{prec}f} ± {h:.{prec}f}"


def load(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csv", required=True, help="directory with runs.csv, error_vs_time.csv, model_disagreement.csv")
    ap.add_argument("--md", required=True)
    ap.add_argument("--plot", required=True)
    ap.add_argument("--command", default="", help="the survey_study command that produced the CSVs")
    ap.add_argument("--wall-time", default="", help="its wall time, as measured")
    ap.add_argument("--readme", help="README whose '| Ch. 3 CNA' results row is regenerated")
    a = ap.parse_args()
    try:
        runs = load(os.path.join(a.csv, "runs.csv"))
        series = load(os.path.join(a.csv, "error_vs_time.csv"))
        dis = load(os.path.join(a.csv, "model_disagreement.csv"))
    except OSError as e:
        sys.exit(f"survey_report: {e}")
    if not runs:
        sys.exit("survey_report: runs.csv has no rows")

    scen_order = []
    by = defaultdict(list)
    for r in runs:
        if r["scenario"] not in scen_order:
            scen_order.append(r["scenario"])
        by[(r["scenario"], r["mode"])].append(r)
    modes = [m for m in MODES if any((s, m) in by for s in scen_order)]

    def col(s, m, key):
        return [float(r[key]) for r in by.get((s, m), [])]

    out = []
    out.append("# Survey mission: does the adaptive CNA earn its keep?\n")
    csv_dir = a.csv.rstrip("/")
    out.append("Generated by `src/mrobot/scripts/survey_report.py` from the raw CSVs in `%s/` "
               "(written by `survey_study`). Regenerate:\n" % csv_dir)
    out.append("```\n" + (a.command or "survey_study ...") + "\n"
               "src/mrobot/scripts/survey_report.py --csv %s --md %s --plot %s%s\n```\n"
               % (csv_dir, a.md, a.plot, (" --readme " + a.readme) if a.readme else ""))
    if a.wall_time:
        out.append(f"Wall time of the study: {a.wall_time}.\n")
    out.append("\nLockstep and ROS-free: the same `SurveyMission` engine as `mrobot_node`, the vehicle_sims models, "
               "the simulated nadir camera + OpenCV footprint, and the CNA ranging through "
               "`vehicle_sims::SurveyRangeChannel` (the code `survey_range_channel_node` runs under ROS). mrobot "
               "sees only the vehicles' reported (estimated) poses and the ranges the UUV receives.\n")
    out.append("\n**Scenarios.** `tank`: the thesis's Aquatron conditions (15 m tank, 2.4 m barge, ideal channel). "
               "`open_water` (config/survey/target_coaster.yaml): a 50 m x 10 m coaster at anchor, UUV hull survey "
               "at 0.5 m/s, acoustic range 60 m, comms range 200 m from the command ship, ideal channel (every ping "
               "within 60 m arrives). `open_water_channel`: the same with the "
               "acoustic channel of the tracking study (one-way SNR by the sonar equation, ROC detection "
               "probability at that SNR, travel time and a 1 s modem latency; config/survey/channel_acoustic.yaml). "
               "UUV dead reckoning: a drift of 3 % of the distance travelled in a slowly wandering direction "
               "(vehicle_sims DeadReckoning; the thesis, ch. 1, quotes 2-5 % for typical INS, its ref. [5]).\n")
    out.append("\nThe ROS mission runs the same engine and configs: `roslaunch launch/survey.launch target:=coaster "
               "[channel:=acoustic] [usv_mode:=...] [planner:=horizon] [constrained:=true] rviz:=true` (vehicle "
               "simulators, `survey_range_channel_node` for the ranging, rviz with the CNA circles, the acoustic "
               "range and the UUV's 2-sigma error bound as mRobot models it).\n")
    out.append("\n**USV modes.**\n")
    for m in modes:
        out.append(f"- `{m}`: {MODE_TEXT.get(m, m)}\n")

    out.append("\n## UUV navigation error (RMS of |true - estimate| over the UUV survey) [m]\n\n")
    out.append("Mean ± 95 % interval over seeds; fixes = ranges delivered to the UUV per mission.\n\n")
    out.append("| scenario | mode | runs | complete | UUV error RMS [m] | UUV error max [m] | range fixes | pings | "
               "UUV survey [s] | USV min stand-off [m] | USV max ship dist [m] |\n")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|\n")
    for s in scen_order:
        for m in modes:
            if (s, m) not in by:
                continue
            rows = by[(s, m)]
            comp = sum(int(r["complete"]) for r in rows)
            out.append(f"| {s} | {m} | {len(rows)} | {comp}/{len(rows)} | {fmt(interval(col(s, m, 'uuv_err_rms_m')), 3)} | "
                       f"{fmt(interval(col(s, m, 'uuv_err_max_m')), 2)} | {fmt(interval(col(s, m, 'range_fixes')), 0)} | "
                       f"{fmt(interval(col(s, m, 'pings')), 0)} | {fmt(interval(col(s, m, 'uuv_survey_s')), 0)} | "
                       f"{fmt(interval(col(s, m, 'usv_min_standoff_m')), 2)} | "
                       f"{fmt(interval(col(s, m, 'usv_max_ship_m')), 1)} |\n")

    out.append("\n## Verdicts (UUV error RMS; lower is better)\n\n")
    out.append("\"better\" only when the two 95 % intervals are disjoint, \"tie\" otherwise.\n\n")
    base = [b for b in BASELINES if b in modes]
    out.append("| scenario | adaptive mode | " + " | ".join(f"vs {b}" for b in base) + " |\n")
    out.append("|---|---|" + "---|" * len(base) + "\n")
    verdicts = {}
    for s in scen_order:
        for m in ADAPTIVE:
            if (s, m) not in by:
                continue
            cells = []
            for b in base:
                v = verdict(interval(col(s, m, "uuv_err_rms_m")), interval(col(s, b, "uuv_err_rms_m"))) \
                    if (s, b) in by else "-"
                verdicts[(s, m, b)] = v
                cells.append(v)
            out.append(f"| {s} | {m} | " + " | ".join(cells) + " |\n")
    pair = [("adaptive_ekf", "adaptive"), ("adaptive_horizon", "adaptive"), ("adaptive_constrained", "adaptive")]
    out.append("\n| scenario | comparison | verdict |\n|---|---|---|\n")
    for s in scen_order:
        for x, y in pair:
            if (s, x) in by and (s, y) in by:
                out.append(f"| {s} | {x} vs {y} | "
                           f"{verdict(interval(col(s, x, 'uuv_err_rms_m')), interval(col(s, y, 'uuv_err_rms_m')))} |\n")

    out.append("\n## Ellipse vs EKF: how often do the two error models choose different headings, and why\n\n")
    out.append("At every CNA step of the `adaptive` (ellipse) and `adaptive_ekf` runs both models rank the same "
               "options (same situation, same penalties); the shadow model is advanced with the same fixes. "
               "|rho|: correlation of the EKF covariance in the CNA->UUV frame, which the ellipse model drops. "
               "Range-gated: some options predict a fix and some do not. Regret: EKF cost of the ellipse's pick "
               "minus the EKF's best [m^2].\n\n")
    out.append("| scenario | driving model | steps | different heading | of those: penalised | of those: range-gated | "
               "mean abs(rho) differ / agree | mean cost spread differ / agree [m^2] | mean regret when differ [m^2] |\n")
    out.append("|---|---|---|---|---|---|---|---|---|\n")
    for d in dis:
        steps, diff = int(d["steps"]), int(d["differ"])
        pct = 100.0 * diff / steps if steps else float("nan")
        out.append(f"| {d['scenario']} | {'ellipse' if d['mode'] == 'adaptive' else 'ekf'} | {steps} | {diff} ({pct:.1f} %) | "
                   f"{d['differ_penalised']} | {d['differ_range_gated']} | {float(d['rho_differ']):.3f} / "
                   f"{float(d['rho_agree']):.3f} | {float(d['spread_differ_m2']):.3g} / {float(d['spread_agree_m2']):.3g} | "
                   f"{float(d['regret_differ_m2']):.3g} |\n")

    out.append("\nWhy they differ, from the rows above: ")
    parts = []
    for d in dis:
        diff = int(d["differ"])
        if diff == 0:
            continue
        pen = 100.0 * int(d["differ_penalised"]) / diff
        gated = 100.0 * int(d["differ_range_gated"]) / diff
        parts.append(f"{d['scenario']} ({'ellipse' if d['mode'] == 'adaptive' else 'ekf'} driving): {pen:.0f} % of the "
                     f"differing steps had a penalty fired (Eqs. 7-10 reorder the options whose error costs are close), "
                     f"{gated:.0f} % were range-gated")
    out.append("; ".join(parts) + " (\"penalty fired\": some option of the step was penalised). Compare the "
               "cost spreads: where the differing steps have the smaller spread, the models disagree where the error "
               "term barely separates the options. The greedy EKF CNA gets far fewer range fixes than the ellipse one "
               "(fixes column) and so a larger error. A reading consistent with that, not separately tested: the "
               "EKF's trace gains little from a fix along a bearing it has already used, so its one-step cost does "
               "not hold the USV in range once the penalties push it away; the ellipse model, which keeps only "
               "radial/tangential variances, keeps valuing every fix.\n")
    out.append("\n**Why the thesis's greedy step can tie station keeping, and the horizon planner.** One step of "
               "Algorithm 1 moves the USV 10 s; its cost sees one fix ahead and the UUV extrapolated at constant "
               "velocity, so it cannot trade a worse step now for staying in range of where the UUV will be. The "
               "horizon planner scores 60 s sequences of headings by the expected EKF covariance trace, with the "
               "UUV along its planned route and the channel's delivery probability; its verdicts against station "
               "and circle are in the tables above.\n")

    # Plot: UUV error vs time per strategy, one panel per scenario.
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ser = defaultdict(lambda: ([], [], []))
    for r in series:
        t, mu, sd = ser[(r["scenario"], r["mode"])]
        t.append(float(r["t_s"]))
        mu.append(float(r["error_mean_m"]))
        sd.append(float(r["error_sd_m"]))
    fig, axes = plt.subplots(1, len(scen_order), figsize=(5.5 * len(scen_order), 4.2), squeeze=False)
    for ax, s in zip(axes[0], scen_order):
        for m in modes:
            if (s, m) not in ser:
                continue
            t, mu, _ = ser[(s, m)]
            pts = [(x, y) for x, y in zip(t, mu) if y > 0.0]  # log axis: the t = 0 sample is 0
            ax.plot([p[0] for p in pts], [p[1] for p in pts], label=m, lw=1.2)
        ax.set_yscale("log")  # dead reckoning alone is 30x the CNA modes
        ax.set_title(s)
        ax.set_xlabel("time since footprint accepted [s]")
        ax.set_ylabel("UUV error |true - estimate| [m] (mean over seeds)")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    tmp_png = a.plot + ".tmp.png"
    fig.savefig(tmp_png, dpi=90)
    os.replace(tmp_png, a.plot)
    out.append(f"\n## UUV error against time\n\n![UUV error vs time]({os.path.basename(a.plot)})\n\n"
               "Mean over seeds of the UUV's true navigation error, sampled every 10 s of its survey "
               "(%s/error_vs_time.csv; a run contributes while its UUV is surveying; log axis).\n" % csv_dir)

    tmp = a.md + ".tmp"
    with open(tmp, "w") as f:
        f.write("".join(out))
    os.replace(tmp, a.md)

    if a.readme:
        ow = "open_water" if "open_water" in scen_order else scen_order[0]
        best = [m for m in ADAPTIVE if (ow, m) in by]
        cells = ", ".join(f"{m} {fmt(interval(col(ow, m, 'uuv_err_rms_m')), 2)}" for m in best + base if (ow, m) in by)
        vs = "; ".join(f"{m} vs station {verdicts.get((ow, m, 'station'), '-')}, vs circle {verdicts.get((ow, m, 'circle'), '-')}"
                       for m in best)
        row = (f"| Ch. 3 CNA bounds the UUV's dead-reckoning error | open water, UUV error RMS [m] (mean ± 95 % CI, "
               f"{len(by[(ow, best[0])])} seeds): {cells}. Verdicts: {vs} | `docs/results/survey.md` |")
        with open(a.readme) as f:
            text = f.read()
        new, k = re.subn(r"^\| Ch\. 3 CNA[^\n]*$", lambda _m: row, text, count=1, flags=re.M)
        if k == 0:
            sys.exit("survey_report: no '| Ch. 3 CNA' row in " + a.readme)
        with open(a.readme + ".tmp", "w") as f:
            f.write(new)
        os.replace(a.readme + ".tmp", a.readme)
    print(f"survey_report: wrote {a.md} and {a.plot}")


if __name__ == "__main__":
    main()
