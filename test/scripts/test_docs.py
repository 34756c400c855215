#!/usr/bin/env python3
"""Docs that match the code: the README's layout table names every launch file and script
(top-level and each package's own), the fidelity pages are one per package, and no tracked
file carries process words (issue numbers, who wrote what). Usage: test_docs.py [JUNIT_FILE]"""
import os
import re
import subprocess
import unittest

import unittest_junit

WS = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGES = ["mrobot", "mrobot_msgs", "search_planner", "tracking_planner", "vehicle_sims", "world_sims"]
# an issue number, a tracker reference, or words about who wrote a piece
PROCESS_WORDS = re.compile(r"\bissue\s*#?\s*\d+|\bissues?/\d+|\bhelper (session|agent)s?\b|\bother helper\b|"
                           r"\bsubagent", re.I)


def tracked_files():
    out = subprocess.run(["git", "-C", WS, "ls-files"], capture_output=True, text=True, check=True).stdout
    return [f for f in out.splitlines() if f]


def readme_layout():
    text = open(os.path.join(WS, "README.md")).read()
    i = text.index("## Layout")
    j = text.find("\n## ", i + 1)
    return text[i:j if j > 0 else len(text)]


class Docs(unittest.TestCase):
    def test_layout_names_every_launch_file_and_script(self):
        layout = readme_layout()
        missing = []
        folders = ["launch", "scripts"] + [os.path.join("src", p, sub) for p in PACKAGES for sub in ("launch", "scripts")]
        for folder in folders:
            if not os.path.isdir(os.path.join(WS, folder)):
                continue
            for name in sorted(os.listdir(os.path.join(WS, folder))):
                if os.path.isfile(os.path.join(WS, folder, name)) and name not in layout:
                    missing.append(folder + "/" + name)
        self.assertEqual(missing, [], "the README's Layout section does not name: %s" % ", ".join(missing))

    def test_one_fidelity_page_per_package(self):
        pages = sorted(n for n in os.listdir(os.path.join(WS, "docs", "fidelity")) if n.endswith(".md"))
        expected = sorted(["00-overview.md"] + [p + ".md" for p in PACKAGES if p != "mrobot_msgs"])
        self.assertEqual(pages, expected)

    def test_no_process_words(self):
        hits = []
        for f in tracked_files():
            if "/fuzz/corpus/" in f or f.endswith((".png", ".bag", ".jpg")):
                continue
            try:
                text = open(os.path.join(WS, f), errors="replace").read()
            except (IsADirectoryError, FileNotFoundError):
                continue
            for n, line in enumerate(text.splitlines(), 1):
                if PROCESS_WORDS.search(line):
                    hits.append("%s:%d: %s" % (f, n, line.strip()[:100]))
        self.assertEqual(hits, [], "process words in tracked files:\n" + "\n".join(hits[:20]))


if __name__ == "__main__":
    unittest_junit.main(Docs, "docs")
