#!/usr/bin/env python3
"""Turns the raw output of scripts/benchmarks.sh into docs/results/benchmarks.csv and .md.

--raw DIR (Google Benchmark JSON files, sim_benchmark.txt, ros_rate_<mission>_<rate>.json) -> CSV rows
(benchmark, median, min, max, unit, repetitions, and with --baseline-raw the baseline's
median/min/max measured in the same run) -> the Markdown table, and with --readme the
README's table between its "benchmarks:begin" and "benchmarks:end" markers. With --from-csv
the tables are regenerated from a committed CSV alone.
"""
import argparse
import csv
import datetime
import glob
import json
import os
import platform
import re
import statistics
import subprocess
import sys

UNITS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}  # -> ms

# The project's speed targets: (benchmark name prefix, comparison, value). Configuration, not
# results: a row whose figure misses its target says so in the table.
TARGETS = [
    ("bench_tracking/BM_ParticleFilterUpdatePosition", "<=", 0.05),
    ("bench_tracking/BM_LblTrial", "<=", 250.0),
    ("bench_payout/BM_SinglePassMap75x75", "<=", 0.2),
    ("bench_replan/BM_Replan_", "<=", 5.0),
    ("tracking_planner_bench/BM_Replan", "<=", 200.0),
    ("sim_benchmark/real_time_factor_4_vehicles", ">=", 100.0),
    ("ros/", ">=", 100.0),  # every ROS mission's achieved rate
]
FIELDS = ["benchmark", "median", "min", "max", "unit", "repetitions", "baseline_median", "baseline_min",
          "baseline_max"]


def target_of(name):
    for prefix, op, v in TARGETS:
        if name.startswith(prefix):
            return op, v
    return None


def verdict(name, median):
    t = target_of(name)
    if t is None or median in ("", None):
        return "-"
    op, v = t
    ok = float(median) <= v if op == "<=" else float(median) >= v
    return "%s %g: %s" % (op, v, "met" if ok else "**missed**")


def from_gbench(path):
    data = json.load(open(path))
    runs = {}
    for b in data.get("benchmarks", []):
        if b.get("run_type") == "aggregate":
            continue
        name = b.get("run_name", b["name"])
        # CPU time of the benchmark's thread: on a shared machine it measures the kernel, where
        # wall time would measure the other jobs (every benchmark here is single-threaded)
        runs.setdefault(name, []).append(b["cpu_time"] * UNITS[b.get("time_unit", "ns")])
    rows = []
    exe = os.path.splitext(os.path.basename(path))[0]
    for name, v in runs.items():
        rows.append({"benchmark": "%s/%s" % (exe, name), "median": statistics.median(v), "min": min(v),
                     "max": max(v), "unit": "ms CPU", "repetitions": len(v)})
    return rows, data.get("context", {})


def from_sim(path):
    rows = []
    for line in open(path):
        m = re.match(r"\s*(\d+)\s+([\d.]+)\s+(\d+)\s+", line)
        if m:
            rows.append({"benchmark": "sim_benchmark/real_time_factor_%s_vehicles" % m.group(1),
                         "median": float(m.group(3)), "min": "", "max": "", "unit": "x real time (best of N)",
                         "repetitions": ""})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--raw", default="")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--md", required=True)
    ap.add_argument("--commit", default="unknown")
    ap.add_argument("--reps", default="")
    ap.add_argument("--baseline-raw", default="", help="the baseline's Google Benchmark JSON files")
    ap.add_argument("--baseline-commit", default="")
    ap.add_argument("--readme", default="", help="README whose benchmarks block is regenerated")
    ap.add_argument("--from-csv", action="store_true", help="only regenerate the .md from --csv")
    a = ap.parse_args()
    if not a.from_csv:
        rows, ctx = [], {}
        for p in sorted(glob.glob(os.path.join(a.raw, "*.json"))):
            if os.path.basename(p).startswith("ros_rate"):
                continue
            r, c = from_gbench(p)
            rows += r
            ctx = ctx or c
        sim = os.path.join(a.raw, "sim_benchmark.txt")
        if os.path.exists(sim):
            rows += from_sim(sim)
        for ros in sorted(glob.glob(os.path.join(a.raw, "ros_rate_*.json"))):
            mission, rate = os.path.basename(ros)[len("ros_rate_"):-len(".json")].rsplit("_", 1)
            j = json.load(open(ros))
            rows.append({"benchmark": "ros/%s_mission_achieved_rate_at_%sx" % (mission, rate),
                         "median": j.get("achieved_rate", 0.0), "min": "", "max": "",
                         "unit": "x real time (%s)" % j.get("state", "?"), "repetitions": 1})
        if not rows:
            print("make_benchmarks_md: no benchmark output in %s" % a.raw, file=sys.stderr)
            return 1
        if a.baseline_raw:
            base = {}
            for p in sorted(glob.glob(os.path.join(a.baseline_raw, "*.json"))):
                for r in from_gbench(p)[0]:
                    base[r["benchmark"]] = r
            for r in rows:
                b = base.get(r["benchmark"])
                if b:
                    r.update({"baseline_median": b["median"], "baseline_min": b["min"], "baseline_max": b["max"]})
        cpu = ""
        try:
            cpu = [l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")][0]
        except (OSError, IndexError):
            pass
        meta = {"date": datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"), "commit": a.commit,
                "machine": "%s, %d cores, %s" % (cpu or platform.machine(), os.cpu_count() or 0, platform.platform()),
                "load": "%.2f" % os.getloadavg()[0], "reps": a.reps, "baseline": a.baseline_commit}
        with open(a.csv, "w", newline="") as f:
            f.write("# " + json.dumps(meta) + "\n")
            w = csv.DictWriter(f, fieldnames=FIELDS, restval="")
            w.writeheader()
            w.writerows(rows)
    lines = open(a.csv).read().splitlines()
    meta = json.loads(lines[0][2:])
    rows = list(csv.DictReader(lines[1:]))
    fmt = lambda v: ("%.4g" % float(v)) if v not in ("", None) else "-"
    baseline = meta.get("baseline", "")
    if baseline:
        head = "| benchmark | before (%s): median [min, max] | after: median [min, max] | unit | target |\n" \
               "|---|---|---|---|---|\n" % baseline
        row = lambda r: "| `%s` | %s | %s | %s | %s |\n" % (
            r["benchmark"], cell(r, "baseline_"), cell(r, ""), r["unit"], verdict(r["benchmark"], r["median"]))
    else:
        head = "| benchmark | median [min, max] | unit | target |\n|---|---|---|---|\n"
        row = lambda r: "| `%s` | %s | %s | %s |\n" % (r["benchmark"], cell(r, ""), r["unit"],
                                                     verdict(r["benchmark"], r["median"]))

    def cell(r, pre):
        m = r.get(pre + "median", "")
        if m in ("", None):
            return "-"
        lo, hi = r.get(pre + "min", ""), r.get(pre + "max", "")
        return fmt(m) + (" [%s, %s]" % (fmt(lo), fmt(hi)) if lo not in ("", None) else "")

    table = head + "".join(row(r) for r in rows)
    where = ("measured on %s, %s, commit %s%s; 1-minute load average at the end %s; each Google Benchmark "
             "figure is the median of %s repetitions (CPU time)"
             % (meta["machine"], meta["date"], meta["commit"],
                (", before = commit %s built and run in the same run" % baseline) if baseline else "",
                meta["load"], meta["reps"]))
    with open(a.md, "w") as f:
        f.write("# Benchmarks\n\nGenerated by `scripts/benchmarks.sh [--baseline REV]` (raw figures: "
                "`benchmarks.csv`; the tables alone: `scripts/make_benchmarks_md.py --from-csv --csv "
                "docs/results/benchmarks.csv --md docs/results/benchmarks.md --readme README.md`).\n\n")
        f.write("- machine: %s\n- date: %s, commit %s\n- 1-minute load average at the end: %s\n"
                "- each Google Benchmark figure: median, min and max of %s repetitions (CPU time of the benchmark thread)\n"
                % (meta["machine"], meta["date"], meta["commit"], meta["load"], meta["reps"]))
        if baseline:
            f.write("- before: commit %s, built in `build_baseline/` and run in the same run, each benchmark "
                    "right before the current tree's\n" % baseline)
        f.write("\n" + table)
    if a.readme:
        text = open(a.readme).read()
        begin, end = "<!-- benchmarks:begin -->", "<!-- benchmarks:end -->"
        if begin not in text or end not in text:
            print("make_benchmarks_md: %s has no %s ... %s block" % (a.readme, begin, end), file=sys.stderr)
            return 1
        block = "%s\n<!-- generated by scripts/make_benchmarks_md.py from docs/results/benchmarks.csv -->\n" \
                "Measured by `scripts/benchmarks.sh`: %s.\n\n%s%s" % (begin, where, table, end)
        text = text[:text.index(begin)] + block + text[text.index(end) + len(end):]
        with open(a.readme, "w") as f:
            f.write(text)
    print("make_benchmarks_md: %d benchmarks -> %s" % (len(rows), a.md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
