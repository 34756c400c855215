#!/usr/bin/env python3
"""Counts the JUnit results of every test tier of the workspace and prints the totals.

Reads build/test_results/**/*.xml (catkin gtests and rostests, the mission rostests of
test/) and prints one line per result file, then `N passed, M failed` (skipped cases are
listed separately). Exit status 1 when a case failed or errored, or when no test ran.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def cases(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return [("<unparsable result file>", "failed", str(e))]
    out = []
    suites = [root] if root.tag == "testsuite" else root.iter("testsuite")
    for s in suites:
        for c in s.findall("testcase"):
            name = "%s.%s" % (c.get("classname", ""), c.get("name", ""))
            if c.find("failure") is not None or c.find("error") is not None:
                el = c.find("failure") if c.find("failure") is not None else c.find("error")
                out.append((name, "failed", (el.get("message") or el.text or "").strip()[:300]))
            elif c.find("skipped") is not None or c.get("status") == "notrun":
                out.append((name, "skipped", ""))
            else:
                out.append((name, "passed", ""))
        # rostest reports a crashed/absent test node as a suite-level error without cases
        if not s.findall("testcase") and int(s.get("errors", "0") or 0) + int(s.get("failures", "0") or 0) > 0:
            out.append((s.get("name", path), "failed", "suite reported errors without test cases"))
    return out


def main():
    ws = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    base = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ws, "build", "test_results")
    files = sorted(glob.glob(os.path.join(base, "**", "*.xml"), recursive=True))
    passed = failed = skipped = 0
    failures = []
    for f in files:
        cs = cases(f)
        p = sum(1 for c in cs if c[1] == "passed")
        m = sum(1 for c in cs if c[1] == "failed")
        k = sum(1 for c in cs if c[1] == "skipped")
        passed, failed, skipped = passed + p, failed + m, skipped + k
        print("  %-70s %4d passed %3d failed %3d skipped" % (os.path.relpath(f, base), p, m, k))
        failures += [(os.path.relpath(f, base), c[0], c[2]) for c in cs if c[1] == "failed"]
    # a mission rostest that was killed (CTest timeout) or crashed leaves no result file
    for t in sorted(glob.glob(os.path.join(ws, "test", "*.test"))):
        name = os.path.splitext(os.path.basename(t))[0]
        if not glob.glob(os.path.join(base, "**", "rostest-%s.xml" % name), recursive=True):
            failed += 1
            failures.append(("missions", name, "no result file: the mission test crashed or timed out"))
    for f, name, msg in failures:
        print("FAILED %s :: %s\n    %s" % (f, name, msg.replace("\n", "\n    ")))
    if skipped:
        print("(%d skipped)" % skipped)
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
