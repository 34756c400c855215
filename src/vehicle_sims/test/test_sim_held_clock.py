#!/usr/bin/python3
"""rostest (sim_held_clock.test): a vehicle simulator under a held lockstep clock.

The test is the clock's one lockstep client: it lets sim time run to hold_s and holds it there
for a second of wall time (sim_clock_node repeats the held time every 50 ms meanwhile). Then:
- /tf carries each frame once per stamp (tf2 would drop a repeat as TF_REPEATED_DATA);
- the odometry of the held time is repeated (a client waiting for it gets it again);
- a subscriber that connects during the hold gets the odometry and the tf of the held time.
"""
import threading
import time
import unittest
from collections import Counter

import rospy
import rostest
from mrobot_msgs.msg import ClockHold
from nav_msgs.msg import Odometry
from tf2_msgs.msg import TFMessage


class SimHeldClock(unittest.TestCase):
    def test_held_clock(self):
        hold_s = rospy.get_param("~hold_s")
        lock = threading.Lock()
        tf_stamps = Counter()  # (child frame, stamp ns) -> messages
        odom_stamps = Counter()

        def on_tf(m):
            with lock:
                for t in m.transforms:
                    tf_stamps[(t.child_frame_id, t.header.stamp.to_nsec())] += 1

        def on_odom(m):
            with lock:
                odom_stamps[m.header.stamp.to_nsec()] += 1

        rospy.Subscriber("/tf", TFMessage, on_tf)
        rospy.Subscriber("/uuv1/odom", Odometry, on_odom)
        pub = rospy.Publisher("/sim_clock/hold", ClockHold, queue_size=1, latch=True)
        time.sleep(1.0)  # connections up before time runs
        hold = ClockHold(client="held_clock_test", until=rospy.Time(hold_s))
        pub.publish(hold)
        held_ns = rospy.Time(hold_s).to_nsec()
        deadline = time.time() + 30.0
        while time.time() < deadline and rospy.Time.now() < rospy.Time(hold_s):
            time.sleep(0.01)
        self.assertEqual(rospy.Time.now(), rospy.Time(hold_s), "the clock did not reach the hold")
        time.sleep(1.0)  # ~20 repeats of the held time

        # a node that subscribes now, during the hold
        late_odom, late_tf = [], []
        rospy.Subscriber("/uuv1/ground_truth/odom", Odometry, lambda m: late_odom.append(m.header.stamp.to_nsec()))
        rospy.Subscriber("/tf", TFMessage,
                         lambda m: late_tf.extend((t.child_frame_id, t.header.stamp.to_nsec()) for t in m.transforms))
        deadline = time.time() + 5.0
        while time.time() < deadline and not (late_odom and ("uuv1/base_link", held_ns) in late_tf):
            time.sleep(0.01)
        self.assertEqual(rospy.Time.now(), rospy.Time(hold_s), "the clock moved during the hold")
        self.assertIn(held_ns, late_odom, "a late subscriber did not get the held state")
        self.assertIn(("uuv1/base_link", held_ns), late_tf, "a late subscriber did not get the held tf")

        with lock:
            repeated = {k: n for k, n in tf_stamps.items() if n > 1}
            frames = {f for f, _ in tf_stamps}
            odom_at_hold = odom_stamps[held_ns]
        self.assertEqual(frames, {"uuv1/odom", "uuv1/base_link"})
        self.assertGreaterEqual(len(tf_stamps), 2 * 10, "too few transforms: %d" % len(tf_stamps))
        self.assertEqual(repeated, {}, "tf repeated a stamp")
        self.assertIn(("uuv1/base_link", held_ns), tf_stamps)
        self.assertGreater(odom_at_hold, 2, "the odometry of the held time was not repeated")

        pub.publish(ClockHold(client="held_clock_test", until=rospy.Time(hold_s + 1.0)))
        deadline = time.time() + 10.0
        while time.time() < deadline and rospy.Time.now() < rospy.Time(hold_s + 1.0):
            time.sleep(0.01)
        time.sleep(0.5)
        with lock:
            after = [s for (f, s) in tf_stamps if f == "uuv1/base_link" and s > held_ns]
        self.assertTrue(after, "no tf after the hold was released")


if __name__ == "__main__":
    rospy.init_node("test_sim_held_clock")
    rostest.rosrun("vehicle_sims", "sim_held_clock", SimHeldClock)
