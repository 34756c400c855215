#!/usr/bin/env python3
"""Recomputes a mission's metrics and plots from its rosbag alone (no master, no mrobot).

Usage: bag_report.py MISSION.bag [--out DIR] [--check] [--status-topic T]
Writes DIR/<bag stem>_report.md (metrics table), DIR/<bag stem>_paths.png and a
mission-specific plot (survey: UUV dead-reckoning error and USV distances; search: belief
entropy reduction over time; tracking: target error over time). The mission type is read
from /mrobot/status, or guessed from the topics present.

--check also verifies that the bag holds the whole mission (it starts within the first
simulated seconds, before the first plan, and ends with a terminal status) and that the
metrics recomputed from the raw topics agree with what the mission itself reported in its
last status: search information within 0.5 bit (Bayes updates of the recorded detections),
tracking RMSE within 1 m (the estimate against the target's truth at every estimate),
survey distances travelled within 1 % (as the mission summed them from the vehicles' own poses). Exit status 1 when a check fails.
"""
import argparse
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rosbag  # noqa: E402


def odom_series(bag, topic):
    t, x, y, z = [], [], [], []
    for _, m, _ in bag.read_messages(topics=[topic]):
        t.append(m.header.stamp.to_sec())
        p = m.pose.pose.position
        x.append(p.x), y.append(p.y), z.append(p.z)
    return np.array(t), np.array(x), np.array(y), np.array(z)


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def nav_series(bag, vehicle):
    """A vehicle's own navigation solution (REP 105: /<v>/odom, in the frame its header names)
    in map: composed with the recorded map -> <frame> transform of tf at or before each stamp."""
    odom = [m for _, m, _ in bag.read_messages(topics=["/%s/odom" % vehicle])]
    frames = {m.header.frame_id for m in odom} - {"", "map"}
    tfs = {}
    for _, m, _ in bag.read_messages(topics=["/tf", "/tf_static"]):
        for t in m.transforms:
            if t.header.frame_id == "map" and t.child_frame_id in frames:
                tfs.setdefault(t.child_frame_id, []).append(
                    (t.header.stamp.to_sec(), t.transform.translation.x, t.transform.translation.y,
                     t.transform.translation.z, yaw_of(t.transform.rotation)))
    for k in tfs:
        tfs[k].sort()
    t, x, y, z = [], [], [], []
    for m in odom:
        p = m.pose.pose.position
        px, py, pz = p.x, p.y, p.z
        f = m.header.frame_id
        if f not in ("", "map"):
            series = tfs.get(f)
            if not series:
                continue  # no transform recorded: not placeable in map
            stamp = m.header.stamp.to_sec()
            i = max(0, int(np.searchsorted([s[0] for s in series], stamp + 1e-9, side="right")) - 1)
            _, tx, ty, tz, yaw = series[i]
            c, s_ = math.cos(yaw), math.sin(yaw)
            px, py, pz = tx + c * p.x - s_ * p.y, ty + s_ * p.x + c * p.y, tz + p.z
        t.append(m.header.stamp.to_sec())
        x.append(px), y.append(py), z.append(pz)
    return np.array(t), np.array(x), np.array(y), np.array(z)


def path_length(x, y):
    return float(np.sum(np.hypot(np.diff(x), np.diff(y)))) if len(x) > 1 else 0.0


def interp(t_src, v_src, t):
    return np.interp(t, t_src, v_src) if len(t_src) else np.full(len(t), np.nan)


def entropy_bits(p):
    p = np.clip(p, 1e-12, 1 - 1e-12)
    return -(p * np.log2(p) + (1 - p) * np.log2(1 - p))


BAG_START_MAX_S = 2.0   # [s] sim time: the clock starts at 0 and the recorder before it
TERMINAL = ("COMPLETE", "FAULT", "ABORTED", "FAILED")


def search_info_from_detections(bag, prior):
    """Information [bit] after Bayes-updating each cell with its recorded detections."""
    h0 = float(entropy_bits(np.array([prior]))[0])
    belief = {}
    for _, m, _ in bag.read_messages(topics=["/search/detections"]):
        b = belief.get(m.cell_index, prior)
        like1, like0 = (m.p_d, m.p_f) if m.detected else (1.0 - m.p_d, 1.0 - m.p_f)
        den = b * like1 + (1.0 - b) * like0
        belief[m.cell_index] = b * like1 / den if den > 0 else b
    return float(sum(h0 - entropy_bits(np.array([b]))[0] for b in belief.values()))


def tracking_rmse_1s(bag, est_topic, t_end, target_topic="/target/ground_truth/odom", t_start=None):
    """RMSE [m] over 1 s samples, as the mission computes it: at each whole second the latest
    estimate against the latest target truth (zero-order hold on both)."""
    t, x, y, _ = odom_series(bag, target_topic)
    e = [(m.header.stamp.to_sec(), m.position.x, m.position.y)
         for _, m, _ in bag.read_messages(topics=[est_topic])]
    if not e or len(t) < 1:
        return float("nan"), 0
    e = np.array(e)
    t0 = max(e[0, 0], t[0]) if t_start is None else max(t_start, t[0])
    grid = np.arange(t0, t_end + 1e-9, 1.0)
    grid = grid[grid >= e[0, 0]]
    ie = np.searchsorted(e[:, 0], grid, side="right") - 1
    it = np.searchsorted(t, grid, side="right") - 1
    err2 = (e[ie, 1] - x[it]) ** 2 + (e[ie, 2] - y[it]) ** 2
    return (float(math.sqrt(np.mean(err2))), len(grid)) if len(grid) else (float("nan"), 0)


def frames_on_map(bag, topics, rows):
    """The frames of these topics' headers must reach map through the recorded tf (the world's
    map -> basin is one latched /tf_static message): else a replay cannot place them."""
    parent = {}
    for topic in ("/tf_static", "/tf"):
        for _, m, _ in bag.read_messages(topics=[topic]):
            for t in m.transforms:
                parent.setdefault(t.child_frame_id, (t.header.frame_id, topic))
    fails, placed = [], []
    for topic in topics:
        frame = next((m.header.frame_id for _, m, _ in bag.read_messages(topics=[topic])), None)
        if frame is None:
            continue
        chain, f = [], frame
        while f not in ("map", "") and f in parent and len(chain) < 32:
            chain.append(parent[f][1])
            f = parent[f][0]
        if f == "map" or frame == "":
            placed.append("%s: %s%s" % (topic, frame or "(none)", " via " + ", ".join(chain) if chain else ""))
        else:
            fails.append("frame %r of %s is not connected to map by the recorded /tf_static or /tf: a replay "
                         "cannot place it on the map" % (frame, topic))
    rows.append(("frames placed on map by the recorded tf", "; ".join(placed) or "-"))
    return fails


def check_bag(bag, status, mission, rows):
    """Whole-mission and metric-agreement checks; returns the list of failures."""
    fails = []
    start = bag.get_start_time()
    if start > BAG_START_MAX_S:
        fails.append("bag starts at sim time %.1f s (> %.1f s): the start of the mission is missing"
                     % (start, BAG_START_MAX_S))
    if not status:
        return fails + ["no /mrobot/status in the bag"]
    if status[0].progress > 0.01:
        fails.append("the first recorded status is already %.0f %% done (%s)" % (
            100 * status[0].progress, status[0].state))
    if status[-1].state not in TERMINAL:
        fails.append("the bag ends in state %s, not a terminal state" % status[-1].state)
    last = status[-1]
    if mission == "search":
        beliefs = [m for _, m, _ in bag.read_messages(topics=["/search/belief"])]
        prior = beliefs[0].data[0] / 100.0 if beliefs and len(beliefs[0].data) else 0.5
        info = search_info_from_detections(bag, prior)
        rows.append(("information from the recorded detections [bit]", "%.3f" % info))
        if abs(info - last.info_bits) > 0.5:
            fails.append("search information recomputed %.3f bit vs reported %.3f bit" % (info, last.info_bits))
    elif mission == "tracking":
        starts = [m.data.to_sec() for _, m, _ in bag.read_messages(topics=["/tracking/scenario_start"])]
        t0 = starts[0] if starts else None
        done = [m.header.stamp.to_sec() for m in status if m.state == "COMPLETE"]
        t_end = done[0] if done else last.header.stamp.to_sec()
        rmse, n = tracking_rmse_1s(bag, "/tracking/estimate", t_end, t_start=t0)
        rows.append(("RMSE of the recorded estimates, 1 s samples [m]", "%.2f (%d samples)" % (rmse, n)))
        if not math.isfinite(rmse) or abs(rmse - last.error_m) > 1.0:
            fails.append("tracking RMSE recomputed %.2f m vs reported %.2f m" % (rmse, last.error_m))
        fails += frames_on_map(bag, ["/tracking/estimate_pose", "/tracking/particles", "/target/ground_truth/odom"],
                               rows)
    elif mission == "survey":
        # what each vehicle reported travelling, as the mission summed it from the vehicles'
        # own poses: a bag that misses part of the mission misses part of the distance
        import re
        reported = dict((v, float(d)) for v, d in re.findall(r"\b(uav|usv|uuv) ([0-9.]+) m\b",
                                                            last.message.split("travelled", 1)[-1]))
        if len(reported) < 3:
            fails.append("the last survey status reports no distances travelled: %r" % last.message)
        for v, d_rep in sorted(reported.items()):
            t, x, y, z = nav_series(bag, v)
            d = float(np.sum(np.sqrt(np.diff(x) ** 2 + np.diff(y) ** 2 + np.diff(z) ** 2))) if len(x) > 1 else 0.0
            rows.append(("%s distance from its own recorded poses (3-D) / reported [m]" % v,
                         "%.2f / %.2f" % (d, d_rep)))
            if abs(d - d_rep) > max(0.01 * d_rep, 0.05):
                fails.append("survey %s distance recomputed %.2f m vs reported %.2f m" % (v, d, d_rep))
    return fails


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("bag")
    ap.add_argument("--out", default="")
    ap.add_argument("--check", action="store_true",
                    help="verify whole-mission coverage and metric agreement (exit 1 on failure)")
    a = ap.parse_args()
    if not os.path.isfile(a.bag):
        print("bag_report: no such bag file: %s" % a.bag, file=sys.stderr)
        return 2
    out = a.out or os.path.dirname(os.path.abspath(a.bag))
    os.makedirs(out, exist_ok=True)
    stem = os.path.splitext(os.path.basename(a.bag))[0]
    try:
        bag = rosbag.Bag(a.bag)
    except Exception as e:  # rosbag raises several types for damaged files
        print("bag_report: cannot read %s: %s" % (a.bag, e), file=sys.stderr)
        return 2
    topics = bag.get_type_and_topic_info().topics
    status = [m for _, m, _ in bag.read_messages(topics=["/mrobot/status"])]
    mission = status[-1].mission if status else (
        "tracking" if "/tracking/estimate" in topics else
        "search" if "/search/belief" in topics else "survey")
    rows = [("bag", os.path.basename(a.bag)), ("mission", mission),
            ("duration (sim) [s]", "%.1f" % (bag.get_end_time() - bag.get_start_time()))]
    if status:
        s = status[-1]
        rows += [("final state", s.state), ("progress", "%.0f %%" % (100 * s.progress)),
                 ("replans", str(s.replans)), ("status message", s.message)]

    truth_suffix = "/ground_truth/odom"
    vehicles = sorted({t[:-len(truth_suffix)].strip("/") for t in topics if t.endswith(truth_suffix)})
    fig, ax = plt.subplots(figsize=(7, 6))
    series = {}  # the simulated truth of each vehicle
    for v in vehicles:
        series[v] = odom_series(bag, "/%s%s" % (v, truth_suffix))
        t, x, y, _ = series[v]
        if len(x):
            ax.plot(x, y, label=v)
            ax.plot(x[-1], y[-1], "o", color=ax.lines[-1].get_color())
            rows.append(("%s distance travelled, true horizontal path [m]" % v, "%.1f" % path_length(x, y)))
    if mission == "tracking":
        est = [(m.header.stamp.to_sec(), m.position.x, m.position.y)
               for _, m, _ in bag.read_messages(topics=["/tracking/estimate"])]
        if est:
            e = np.array(est)
            ax.plot(e[:, 1], e[:, 2], "k.", ms=2, label="estimate")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x east [m]"), ax.set_ylabel("y north [m]"), ax.grid(True), ax.legend()
    ax.set_title("%s: paths (from %s)" % (mission, os.path.basename(a.bag)))
    fig.savefig(os.path.join(out, stem + "_paths.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4))
    if mission == "survey" and "uuv" in series:
        t, x, y, _ = series["uuv"]
        te, xe, ye, _ = nav_series(bag, "uuv")
        if len(te) and len(t):
            err = np.hypot(interp(te, xe, t) - x, interp(te, ye, t) - y)
            ax.plot(t - t[0], err, label="UUV dead-reckoning error")
            rows += [("UUV DR error mean [m]", "%.2f" % np.nanmean(err)),
                     ("UUV DR error max [m]", "%.2f" % np.nanmax(err))]
        if "usv" in series:
            tu, xu, yu, _ = series["usv"]
            d = np.hypot(interp(tu, xu, t) - x, interp(tu, yu, t) - y)
            ax.plot(t - t[0], d, label="USV-UUV distance")
            rows.append(("USV-UUV distance max [m]", "%.1f" % np.nanmax(d)))
        ax.set_ylabel("[m]")
    elif mission == "search":
        ts, info = [], []
        h0 = None
        for _, m, _ in bag.read_messages(topics=["/search/belief"]):
            p = np.array(m.data, dtype=float) / 100.0
            h = float(np.sum(entropy_bits(p)))
            h0 = h if h0 is None else h0
            ts.append(m.header.stamp.to_sec()), info.append(h0 - h)
        if ts:
            ax.plot(np.array(ts) - ts[0], info, label="belief entropy reduction")
            rows.append(("belief entropy reduction [bit] (1 % quantised grid)", "%.2f" % info[-1]))
        if status:
            rows += [("info_bits reported [bit]", "%.2f" % status[-1].info_bits),
                     ("energy / budget", "%.0f / %.0f" % (status[-1].energy, status[-1].energy_budget))]
        ax.set_ylabel("[bit]")
    elif mission == "tracking" and "target" in series:
        est = [(m.header.stamp.to_sec(), m.position.x, m.position.y)
               for _, m, _ in bag.read_messages(topics=["/tracking/estimate"])]
        t, x, y, _ = series["target"]
        if est and len(t):
            e = np.array(est)
            grid = np.arange(math.ceil(e[0, 0]), e[-1, 0], 1.0)  # each second, as the thesis
            err = np.hypot(interp(e[:, 0], e[:, 1], grid) - interp(t, x, grid),
                           interp(e[:, 0], e[:, 2], grid) - interp(t, y, grid))
            ax.plot(grid - grid[0], err, label="estimate error")
            rows += [("RMSE (1 s samples) [m]", "%.2f" % math.sqrt(np.nanmean(err ** 2))),
                     ("estimates", str(len(est)))]
        ax.set_ylabel("[m]")
    ax.set_xlabel("sim time [s]"), ax.grid(True)
    if ax.lines:
        ax.legend()
    fig.savefig(os.path.join(out, stem + "_%s.png" % mission), dpi=110)
    plt.close(fig)
    fails = check_bag(bag, status, mission, rows) if a.check else []
    bag.close()

    with open(os.path.join(out, stem + "_report.md"), "w") as f:
        f.write("# %s mission report (recomputed from the bag)\n\n| metric | value |\n|---|---|\n" % mission)
        for k, v in rows:
            f.write("| %s | %s |\n" % (k, v))
        f.write("\n![paths](%s_paths.png)\n![%s](%s_%s.png)\n" % (stem, mission, stem, mission))
    for k, v in rows:
        print("%-45s %s" % (k, v))
    for f in fails:
        print("bag_report: CHECK FAILED: " + f, file=sys.stderr)
    if a.check and not fails:
        print("bag_report: check ok (whole mission recorded, metrics agree with the mission's own)")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
