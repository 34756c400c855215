#!/usr/bin/env python3
"""Waits until the mrobot mission reaches a terminal state on /mrobot/status.

Usage: wait_mission.py [--timeout WALL_S] [--json OUT.json] [--topic T] [--progress-every WALL_S]
                       [--cpu-csv OUT.csv]
Exit 0 on COMPLETE, 1 on FAULT, ABORTED or FAILED (at once, with the reason), 2 on timeout
(the last status is printed either way). The JSON file also holds the achieved sim rate.
With --progress-every, a progress line (progress, sim time, achieved rate, ETA from the
progress so far) goes to stderr every that many wall seconds.
With --cpu-csv, the CPU seconds (user + system) that each ROS node of this master, and the
master itself, spent over the same window as the achieved rate (from the first status to the
last) go to a CSV (node, cpu_s, wall_s, sim_s): where a mission's wall time goes.
"""
import argparse
import csv
import json
import os
import sys
import time

import rospy
from mrobot_msgs.msg import MissionStatus


def eta_text(seconds):
    seconds = int(round(seconds))
    return "%d min %02d s" % (seconds // 60, seconds % 60) if seconds >= 60 else "%d s" % seconds


def progress_line(m, first, elapsed):
    """progress, sim time, achieved rate and the ETA extrapolated from the progress so far"""
    if m is None:
        return "waiting for the first status (%s)" % eta_text(elapsed)
    p = max(0.0, min(1.0, m.progress))
    line = "%s %s %.0f%%, sim %.0f s" % (m.mission, m.state, 100.0 * p, m.header.stamp.to_sec())
    if first:
        wall = max(time.time() - first["wall"], 1e-6)
        line += ", %.0fx" % ((m.header.stamp.to_sec() - first["sim"]) / wall)
        line += (", ETA %s" % eta_text(wall * (1.0 - p) / p)) if p > 0.01 else ", ETA unknown"
    return line + ", %s elapsed" % eta_text(elapsed)


def ros_processes(master_uri):
    """{pid: node name} of the processes of this ROS master: its nodes (by their __name:= and
    ROS_NAMESPACE) and rosmaster; not this process"""
    out = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open("/proc/%s/cmdline" % pid, "rb") as f:
                argv = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
            with open("/proc/%s/environ" % pid, "rb") as f:
                env = dict(e.decode(errors="replace").split("=", 1) for e in f.read().split(b"\0") if b"=" in e)
        except OSError:
            continue
        if env.get("ROS_MASTER_URI") != master_uri:
            continue
        names = [a[len("__name:="):] for a in argv if a.startswith("__name:=")]
        if names:
            ns = env.get("ROS_NAMESPACE", "/").strip("/")
            out[pid] = ("/" + ns + "/" if ns else "/") + names[0]
        elif any(os.path.basename(a) == "rosmaster" for a in argv[:2]):
            out[pid] = "rosmaster"
    return out


def cpu_seconds(pids):
    """{pid: user + system CPU seconds} of those still running"""
    tick = os.sysconf("SC_CLK_TCK")
    out = {}
    for pid in pids:
        try:
            with open("/proc/%s/stat" % pid) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        out[pid] = (int(fields[11]) + int(fields[12])) / tick  # utime, stime (proc(5) fields 14, 15)
    return out


def write_cpu_csv(path, names, before, after, wall_s, sim_s):
    per_node = {}
    for pid, name in names.items():
        if pid in after:
            per_node[name] = per_node.get(name, 0.0) + after[pid] - before.get(pid, 0.0)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["node", "cpu_s", "wall_s", "sim_s"])
        for name, cpu in sorted(per_node.items(), key=lambda kv: (-kv[1], kv[0])):
            w.writerow([name, "%.3f" % cpu, "%.3f" % wall_s, "%.3f" % sim_s])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--timeout", type=float, default=600.0, help="wall-clock seconds")
    ap.add_argument("--json", default="", help="write the final status here")
    ap.add_argument("--topic", default="/mrobot/status")
    ap.add_argument("--progress-every", type=float, default=0.0, help="wall seconds between progress lines")
    ap.add_argument("--cpu-csv", default="", help="write each node's CPU seconds over the rate window here")
    a = ap.parse_args(rospy.myargv()[1:])
    rospy.init_node("wait_mission", anonymous=True, disable_signals=True)
    master_uri = os.environ.get("ROS_MASTER_URI", "")
    last = {}

    def cb(m):
        last["msg"] = m

    rospy.Subscriber(a.topic, MissionStatus, cb)
    t0 = time.time()
    first = {}
    rc = 2
    shown = ""
    next_progress = t0 + a.progress_every
    while time.time() - t0 < a.timeout:
        m = last.get("msg")
        if m is not None and "wall" not in first:
            first["wall"], first["sim"] = time.time(), m.header.stamp.to_sec()
            if a.cpu_csv:
                first["names"] = ros_processes(master_uri)
                first["cpu"] = cpu_seconds(first["names"])
        if m is not None:
            line = "%s %s %.0f%% %s" % (m.mission, m.state, 100.0 * m.progress, m.message)
            if line != shown:
                print("wait_mission: " + line, flush=True)
                shown = line
            if m.state in ("COMPLETE", "FAULT", "ABORTED", "FAILED"):
                rc = 0 if m.state == "COMPLETE" else 1
                break
        if a.progress_every > 0.0 and time.time() >= next_progress:
            next_progress += a.progress_every
            print("wait_mission: " + progress_line(m, first, time.time() - t0), file=sys.stderr, flush=True)
        time.sleep(0.2)
    end_wall = time.time()
    m = last.get("msg")
    if a.cpu_csv and first and m is not None:
        names = dict(first["names"], **ros_processes(master_uri))
        write_cpu_csv(a.cpu_csv, names, first["cpu"], cpu_seconds(names), end_wall - first["wall"],
                      m.header.stamp.to_sec() - first["sim"])
    if a.json:
        with open(a.json, "w") as f:
            json.dump({} if m is None else {
                "mission": m.mission, "state": m.state, "progress": m.progress,
                "waypoint_index": m.waypoint_index, "waypoint_count": m.waypoint_count,
                "replans": m.replans, "info_bits": m.info_bits, "energy": m.energy,
                "energy_budget": m.energy_budget, "error_m": m.error_m,
                "fixes": m.fixes, "rejected_messages": m.rejected_messages,
                "message": m.message, "wall_s": time.time() - t0,
                "sim_time_s": m.header.stamp.to_sec(),
                "achieved_rate": ((m.header.stamp.to_sec() - first["sim"]) /
                                  max(end_wall - first["wall"], 1e-6)) if first else 0.0},
                f, indent=2)
    if rc == 2:
        print("wait_mission: timeout after %.0f s" % a.timeout, file=sys.stderr)
    elif rc == 1:
        print("wait_mission: mission ended in %s: %s" % (m.state, m.message), file=sys.stderr)
    return rc


if __name__ == "__main__":
    sys.exit(main())
