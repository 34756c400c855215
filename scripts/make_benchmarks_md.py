#!/usr/bin/env python3
"""Turns the raw output of scripts/benchmarks.sh into docs/results/benchmarks.csv and .md.

--raw DIR (Google Benchmark JSON files, sim_benchmark.txt, ros_rate_<mission>_<rate>.json) -> CSV rows
(benchmark, median, min, max, unit, repetitions, and with --baseline-raw the baseline's
median/min/max measured in the same run) -> the Markdown table, and with --readme the
README's table between its "benchmarks:begin" and "benchmarks:end" markers. With --from-csv
the tables are regenerated from a committed CSV alone.

The ROS rate checks' CPU profiles (ros_cpu_<mission>_<rate>.csv, from wait_mission.py --cpu-csv)
go to --cpu-csv (mission, rate, node, cpu_s, wall_s, sim_s) and to a table of where each
mission's wall time goes: each node's CPU seconds over the rate window, and the rate the
machine's cores would allow if that CPU were the only limit (sim s / (CPU s / cores)).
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


CPU_FIELDS = ["mission", "rate", "node", "cpu_s", "wall_s", "sim_s"]


def write_cpu_profiles(raw, path):
    """ros_cpu_<mission>_<rate>.csv of the raw directory -> one CSV (none there: no file)"""
    rows = []
    for p in sorted(glob.glob(os.path.join(raw, "ros_cpu_*.csv"))):
        mission, rate = os.path.basename(p)[len("ros_cpu_"):-len(".csv")].rsplit("_", 1)
        for r in csv.DictReader(open(p)):
            rows.append(dict(r, mission=mission, rate=rate))
    if os.path.exists(path):
        os.remove(path)
    if rows:
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=CPU_FIELDS)
            w.writeheader()
            w.writerows(rows)


def cpu_section(path, cores):
    """Markdown: per ROS mission, each node's CPU over the rate window and the CPU-bound rate"""
    if not os.path.exists(path):
        return ""
    missions = {}
    for r in csv.DictReader(open(path)):
        missions.setdefault((r["mission"], r["rate"]), []).append(r)
    out = ["\n## Where a ROS mission's wall time goes\n\n"
           "CPU seconds (user + system) of each node of the mission's ROS master, and of the master, "
           "over the window of the achieved rate above (first to last mission status; `wait_mission.py "
           "--cpu-csv`). *CPU-bound rate* = sim seconds / (total CPU seconds / %d cores): the rate the "
           "machine allows if the nodes' CPU were the only limit and spread perfectly over the cores; "
           "the achieved rate is below it by the lockstep round trips.\n" % cores]
    for (mission, rate), rs in sorted(missions.items()):
        wall, sim = float(rs[0]["wall_s"]), float(rs[0]["sim_s"])
        total = sum(float(r["cpu_s"]) for r in rs)
        out.append("\n### %s at %sx: %.1f sim s in %.2f wall s (%.1fx achieved); CPU %.2f s, %.0f %% of %d cores; "
                   "CPU-bound rate %.0fx\n\n" % (mission, rate, sim, wall, sim / max(wall, 1e-9), total,
                                                  100.0 * total / max(cores * wall, 1e-9), cores,
                                                  sim / max(total / cores, 1e-9)))
        out.append("| node | CPU s | share of the mission's CPU | CPU ms per sim s |\n|---|---|---|---|\n")
        for r in rs:
            c = float(r["cpu_s"])
            out.append("| `%s` | %.2f | %.0f %% | %.2f |\n" % (r["node"], c, 100.0 * c / max(total, 1e-9),
                                                          1e3 * c / max(sim, 1e-9)))
    return "".join(out)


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
    ap.add_argument("--cpu-csv", default="", help="the ROS missions' CPU profiles (default: beside --csv)")
    a = ap.parse_args()
    cpu_csv = a.cpu_csv or os.path.join(os.path.dirname(a.csv), "benchmarks_ros_cpu.csv")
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
        write_cpu_profiles(a.raw, cpu_csv)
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
        f.write(cpu_section(cpu_csv, os.cpu_count() or 1))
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
