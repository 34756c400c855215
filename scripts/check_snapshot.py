#!/usr/bin/env python3
"""Checks that an rviz snapshot (scripts/rviz_snapshot.sh) shows the mission: the 3D view
holds at least --min-pixels pixels of the colour of each named display of the rviz config.

Usage: check_snapshot.py IMAGE.png --rviz CONFIG.rviz --display NAME [--display NAME ...]
                         [--min-pixels N] [--tolerance T]
       check_snapshot.py IMAGE.png --rviz CONFIG.rviz --view-only

The colours come from the config (the display's `Color`), the 3D view is found as the columns
mostly of the config's `Background Color` (the dock and tool bars are not); a pixel counts when
each of its channels is within --tolerance (0-255) of the display's colour. An empty view (a
fixed frame in which the data are off-screen, a transform that never arrives, a display that
receives nothing) shows the background and grid only. Exit status 0 when every display is
seen, 1 when one is not (naming it and its count), 2 on bad input. --view-only checks only that
rviz shows its 3D view (its main window is up, not its splash screen): rviz_snapshot.sh waits
for that before it takes a snapshot.
"""
import argparse
import sys

import matplotlib.image as mpimg
import numpy as np
import yaml


def fail_input(msg):
    print("check_snapshot: " + msg, file=sys.stderr)
    sys.exit(2)


def rgb(text, where):
    try:
        c = [int(v) for v in str(text).split(";")]
    except ValueError:
        c = []
    if len(c) != 3 or not all(0 <= v <= 255 for v in c):
        fail_input("%s: colour %r is not 'R; G; B' with 0-255 channels" % (where, text))
    return np.array(c)


def display_colours(config):
    """{display name: RGB} of the config's displays with a Color, and the background RGB."""
    try:
        with open(config) as f:
            doc = yaml.safe_load(f)
        vm = doc["Visualization Manager"]
        displays = vm["Displays"]
        background = rgb(vm["Global Options"]["Background Color"], config + " Global Options")
    except (OSError, yaml.YAMLError, KeyError, TypeError) as e:
        fail_input("%s: not an rviz config with Displays and a Background Color (%s)" % (config, e))
    colours = {}
    for d in displays:
        if isinstance(d, dict) and "Name" in d and "Color" in d:
            colours[d["Name"]] = rgb(d["Color"], "%s display %r" % (config, d["Name"]))
    return colours, background


def view_area(img, background, tol=3):
    """The 3D view: the span of columns whose pixels are mostly the background colour."""
    is_bg = np.abs(img - background).max(axis=2) <= tol
    cols = np.flatnonzero(is_bg.mean(axis=0) > 0.5)
    rows = np.flatnonzero(is_bg.mean(axis=1) > 0.5)
    if cols.size == 0 or rows.size == 0:
        return None
    return img[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1]


def count(view, colour, tol):
    return int((np.abs(view - colour).max(axis=2) <= tol).sum())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("image")
    ap.add_argument("--rviz", required=True, help="the rviz config the snapshot was taken with")
    ap.add_argument("--display", action="append", default=[], help="display name (repeatable)")
    ap.add_argument("--view-only", action="store_true", help="only check that the 3D view is shown")
    ap.add_argument("--min-pixels", type=int, default=20)
    ap.add_argument("--tolerance", type=int, default=20)
    a = ap.parse_args(argv)
    if a.min_pixels < 1:
        fail_input("--min-pixels must be >= 1, got %d" % a.min_pixels)
    if not 0 <= a.tolerance <= 255:
        fail_input("--tolerance must be in [0, 255], got %d" % a.tolerance)
    if not a.display and not a.view_only:
        fail_input("name at least one --display (or --view-only)")
    colours, background = display_colours(a.rviz)
    for name in a.display:
        if name not in colours:
            fail_input("%s has no display %r with a Color (displays with one: %s)"
                       % (a.rviz, name, ", ".join(sorted(colours))))
    try:
        img = mpimg.imread(a.image)
    except (OSError, SyntaxError, ValueError) as e:
        fail_input("%s: not a readable PNG (%s)" % (a.image, e))
    if img.ndim != 3 or img.shape[2] < 3:
        fail_input("%s: not an RGB image" % a.image)
    img = np.rint(img[..., :3] * (255.0 if img.dtype.kind == "f" else 1.0)).astype(int)
    view = view_area(img, background)
    if view is None:
        print("check_snapshot: %s: no 3D view of background %s found" % (a.image, ";".join(map(str, background))))
        return 1
    if a.view_only:
        print("check_snapshot: %s: 3D view %dx%d shown" % (a.image, view.shape[1], view.shape[0]))
        return 0
    bad = 0
    for name in a.display:
        n = count(view, colours[name], a.tolerance)
        ok = n >= a.min_pixels
        bad += not ok
        print("check_snapshot: %s: display %r (colour %s): %d pixels in the %dx%d view (need >= %d)%s"
              % (a.image, name, ";".join(map(str, colours[name])), n, view.shape[1], view.shape[0], a.min_pixels,
                 "" if ok else ": NOT SEEN"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
