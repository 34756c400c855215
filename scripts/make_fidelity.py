#!/usr/bin/env python3
"""Assembles docs/thesis-fidelity.md from docs/fidelity/*.md: 00-overview.md first, then one
page per package in the layering's order (mrobot, search_planner, tracking_planner,
vehicle_sims, world_sims), shifting each page's headings down one level."""
import os
import re

ORDER = ["00-overview.md", "mrobot.md", "search_planner.md", "tracking_planner.md", "vehicle_sims.md", "world_sims.md"]


def main():
    ws = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    d = os.path.join(ws, "docs", "fidelity")
    names = ORDER + sorted(n for n in os.listdir(d) if n.endswith(".md") and n not in ORDER)
    out = []
    for i, n in enumerate(names):
        p = os.path.join(d, n)
        if not os.path.exists(p):
            continue
        text = open(p).read().rstrip() + "\n"
        if i > 0:
            lines, fenced = [], False
            for line in text.splitlines():
                if line.lstrip().startswith("```"):
                    fenced = not fenced
                elif not fenced and re.match(r"^#+ ", line):
                    line = "#" + line
                lines.append(line)
            text = "\n<!-- from docs/fidelity/%s -->\n" % n + "\n".join(lines) + "\n"
        out.append(text)
    with open(os.path.join(ws, "docs", "thesis-fidelity.md"), "w") as f:
        f.write("\n".join(out))
    print("wrote docs/thesis-fidelity.md from %d sections" % len(out))


if __name__ == "__main__":
    main()
