#!/usr/bin/python3
"""rostest: vehicle_sim_node accepts good configs and exits 1 naming the problem on bad ones.

Each case runs the real node binary in a namespace prepared by config_validation.test
(or set here), and asserts on its exit code and stderr."""
import os
import signal
import subprocess
import time
import unittest

import roslib.packages
import rospkg
import rospy
import rostest
import yaml


def node_binary():
    paths = roslib.packages.find_node("vehicle_sims", "vehicle_sim_node")
    if not paths:
        raise RuntimeError("vehicle_sim_node not found")
    return paths[0]


class ConfigValidationTest(unittest.TestCase):
    def run_node(self, ns, alive_s=3.0):
        """Returns (returncode or None if still alive after alive_s, stderr text)."""
        p = subprocess.Popen([node_binary(), "__ns:=/" + ns, "__name:=sim"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
        deadline = time.time() + alive_s
        while time.time() < deadline and p.poll() is None:
            time.sleep(0.05)
        rc = p.poll()
        if rc is None:
            p.send_signal(signal.SIGINT)
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        _, err = p.communicate()
        return rc, err

    def assert_rejected(self, ns, *needles):
        rc, err = self.run_node(ns, alive_s=15.0)
        self.assertEqual(rc, 1, "%s: expected exit 1, got %r; stderr: %s" % (ns, rc, err))
        for n in needles:
            self.assertIn(n, err, "%s: %r not in stderr: %s" % (ns, n, err))

    def test_good_uuv_accepted(self):
        rc, err = self.run_node("good_uuv")
        self.assertIsNone(rc, "good config exited with %r: %s" % (rc, err))
        self.assertNotIn("ERROR", err)

    def test_missing_name(self):
        self.assert_rejected("bad_missing_name", "parameters: missing key 'name'")

    def test_negative_speed(self):
        self.assert_rejected("bad_negative_speed", "uuv.cruise_speed_mps must be > 0")

    def test_unknown_type(self):
        self.assert_rejected("bad_unknown_type", "unknown vehicle type 'submarine'")

    def test_unknown_key(self):
        self.assert_rejected("bad_unknown_key", "usv: unknown key 'max_sped_mps'")

    def test_nan(self):
        self.assert_rejected("bad_nan", "initial_pose.x: expected a finite number, got '.nan'")

    def test_no_params(self):
        self.assert_rejected("nothing_here", "parameters: missing key 'name'")

    def test_shipped_examples(self):
        """The example configs in the workspace's config/vehicles/ are accepted."""
        pkg = os.path.realpath(rospkg.RosPack().get_path("vehicle_sims"))
        d = os.path.join(pkg, "..", "..", "config", "vehicles")
        if not os.path.isdir(d):
            self.skipTest("config/vehicles not found next to the source tree (installed package)")
        names = sorted(f for f in os.listdir(d) if f.endswith(".yaml"))
        self.assertTrue({"uuv.yaml", "usv.yaml", "uav.yaml", "target.yaml"} <= set(names))
        for f in names:
            with open(os.path.join(d, f)) as fh:
                params = yaml.safe_load(fh)
            ns = "example_" + f[:-5]
            rospy.set_param("/" + ns + "/sim", params)
            rc, err = self.run_node(ns, alive_s=2.0)
            self.assertIsNone(rc, "%s exited with %r: %s" % (f, rc, err))


if __name__ == "__main__":
    rospy.init_node("test_config_validation")
    rostest.rosrun("vehicle_sims", "config_validation", ConfigValidationTest)
