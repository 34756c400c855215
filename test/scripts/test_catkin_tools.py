#!/usr/bin/env python3
"""The README's catkin-tools build: each package configured and built on its own.

Usage: test_catkin_tools.py [JUNIT_OUT.xml]   (MROBOT_KEEP_CATKIN_WS=1 keeps the temporary workspace)

scripts/build.sh builds the workspace as one CMake project, where a library's link
dependencies pass from target to target across packages; `catkin build` (catkin-tools) builds
each package in its own CMake project against the others' exported configs, so a package that
uses another's headers must find and link what those headers use. This test builds the
packages that way in a temporary workspace (src/ links to the packages; ccache as the compiler
launcher), in a clean environment (env -i, Debian's /usr/bin first), then runs a batch tool and
resolves a launch file from the new devel space.

Cost: about 5 min of wall time on 2 cores without a warm ccache, 2-3 min with one.
Exit status 0 when every check passed.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import unittest_junit

WS = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LOG = os.path.join(WS, "build", "last_catkin_tools_build.log")


def clean_env(home):
    env = {"PATH": "/usr/bin:/bin", "HOME": home, "LANG": "C.UTF-8", "ROS_HOME": os.path.join(home, "ros")}
    for k in ("CCACHE_DIR", "TMPDIR"):
        if k in os.environ:
            env[k] = os.environ[k]
    env.setdefault("CCACHE_DIR", os.path.join(os.path.expanduser("~"), ".cache", "ccache"))
    return env


class CatkinToolsBuild(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mrobot_catkin_tools_")
        cls.ws = os.path.join(cls.tmp, "ws")
        os.makedirs(os.path.join(cls.ws, "src"))
        for pkg in sorted(os.listdir(os.path.join(WS, "src"))):
            if os.path.exists(os.path.join(WS, "src", pkg, "package.xml")):
                os.symlink(os.path.join(WS, "src", pkg), os.path.join(cls.ws, "src", pkg))
        cls.env = clean_env(os.path.join(cls.tmp, "home"))
        os.makedirs(cls.env["HOME"])
        script = ("set -e; cd '%s'; catkin init > /dev/null; "
                  "catkin config --cmake-args -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 "
                  "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache > /dev/null; "
                  "catkin build -j2 --no-status --no-notify" % cls.ws)
        r = subprocess.run(["/bin/bash", "-c", script], env=cls.env, capture_output=True, text=True)
        cls.build_rc, cls.build_out = r.returncode, r.stdout + r.stderr
        os.makedirs(os.path.dirname(LOG), exist_ok=True)
        with open(LOG, "w") as f:
            f.write(cls.build_out)

    @classmethod
    def tearDownClass(cls):
        if not os.environ.get("MROBOT_KEEP_CATKIN_WS"):
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def sourced(self, command):
        r = subprocess.run(["/bin/bash", "-c", "source '%s/devel/setup.bash' && %s" % (self.ws, command)],
                           env=self.env, capture_output=True, text=True, timeout=300)
        return r.returncode, r.stdout + r.stderr

    def test_every_package_builds_on_its_own(self):
        self.assertEqual(self.build_rc, 0, "catkin build failed (log: %s):\n%s" % (LOG, self.build_out[-3000:]))
        self.assertIn("Failed: No packages failed", self.build_out)

    def test_a_batch_tool_runs_from_the_devel_space(self):
        if self.build_rc != 0:
            self.skipTest("the build failed")
        out_dir = os.path.join(self.tmp, "trials")
        rc, out = self.sourced("rosrun tracking_planner tracking_trials --trial 1 --solution lbl --seeds 1 --out '%s'"
                               % out_dir)
        self.assertEqual(rc, 0, out)
        self.assertTrue(os.path.exists(os.path.join(out_dir, "summary.csv")), out)

    def test_the_mission_launch_files_resolve(self):
        if self.build_rc != 0:
            self.skipTest("the build failed")
        for mission, args in (("survey", ""), ("search", ""), ("tracking", ""), ("replay", " bag:=/tmp/any.bag")):
            rc, out = self.sourced("roslaunch --files mrobot %s.launch%s" % (mission, args))
            self.assertEqual(rc, 0, "%s: %s" % (mission, out))
            self.assertIn("%s.launch" % mission, out)


if __name__ == "__main__":
    unittest_junit.main(CatkinToolsBuild, "test_catkin_tools")
