#!/usr/bin/env python3
"""Config validation of mrobot_node (see survey_config_validation.test)."""
import subprocess
import threading
import unittest

import rospy
import rostest
from mrobot_msgs.msg import MissionStatus
from mrobot_msgs.msg import Waypoint


class SurveyConfigTest(unittest.TestCase):
    def test_bad_swath_reports_fault_and_sends_nothing(self):
        got = threading.Event()
        status = []
        waypoints = []
        rospy.Subscriber("/mrobot/status", MissionStatus, lambda m: (status.append(m), got.set()))
        for v in ("uav", "usv", "uuv"):
            rospy.Subscriber("/%s/waypoint" % v, Waypoint, waypoints.append)
        self.assertTrue(got.wait(30.0), "no /mrobot/status")
        rospy.sleep(2.0)
        self.assertEqual(status[-1].state, "FAULT")
        self.assertIn("swath_width_m", status[-1].message)
        self.assertEqual(waypoints, [])

    def test_unknown_mission_exits_1(self):
        proc = subprocess.run(["rosrun", "mrobot", "mrobot_node", "__name:=bogus_mission", "_mission:=iceberg"],
                              capture_output=True, text=True, timeout=30)
        self.assertEqual(proc.returncode, 1)
        self.assertIn("iceberg", proc.stdout + proc.stderr)

    def test_bad_node_parameter_exits_1_naming_it(self):
        # a node parameter read before the mission's configuration: mistyped or out of range,
        # mrobot_node exits 1 naming it (roscpp's param() would have taken the default silently)
        cases = [
            ("survey", "_lockstep:=maybe", "lockstep: expected a bool"),
            ("survey", "_update_period_s:=-1", "update_period_s: must be finite and > 0"),
            ("survey", "_vehicle_step_s:=fast", "vehicle_step_s: expected a finite number"),
            ("search", "_timer_period_s:=0", "timer_period_s: must be finite and > 0"),
            ("search", "_progress_timeout_s:=-5", "progress_timeout_s: must be finite and > 0"),
            ("tracking", "_timer_period_s:=-1", "timer_period_s: must be finite and > 0"),
            ("survey", "_autostart:=perhaps", "autostart: expected a bool"),
            ("search", "_diagnostics/odom_stale_s:=0", "diagnostics.odom_stale_s: must be > 0"),
        ]
        for i, (mission, arg, expected) in enumerate(cases):
            with self.subTest(mission=mission, arg=arg):
                proc = subprocess.run(["rosrun", "mrobot", "mrobot_node", "__name:=bad_node_param_%d" % i,
                                       "_mission:=" + mission, arg], capture_output=True, text=True, timeout=30)
                self.assertEqual(proc.returncode, 1, proc.stdout + proc.stderr)
                self.assertIn(expected, proc.stdout + proc.stderr)


if __name__ == "__main__":
    rospy.init_node("survey_config_check")
    rostest.rosrun("mrobot", "survey_config_check", SurveyConfigTest)
