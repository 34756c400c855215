#!/usr/bin/python3
"""rostest: sim_clock_node runs sim time at ~rate x wall time and stops at max_duration_s."""
import threading
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Clock


class SimClockRateTest(unittest.TestCase):
    def test_rate_and_stop(self):
        lock = threading.Lock()
        samples = []

        def cb(m):
            with lock:
                samples.append((time.time(), m.clock.to_sec()))

        rospy.Subscriber("/clock", Clock, cb)
        deadline = time.time() + 20.0
        while time.time() < deadline:
            with lock:
                if samples:
                    break
            time.sleep(0.01)
        self.assertTrue(samples, "no /clock received")
        time.sleep(rospy.get_param("~measure_wall_s"))
        with lock:
            (w0, s0), (w1, s1) = samples[0], samples[-1]
        ratio = (s1 - s0) / (w1 - w0)
        rospy.loginfo("sim/wall ratio %.2f", ratio)
        # the rate is a ceiling: a loaded machine may slow the clock, it must never run ahead
        self.assertGreater(ratio, rospy.get_param("~ratio_min"), "the clock does not advance")
        self.assertLess(ratio, rospy.get_param("~ratio_max"), "the clock runs faster than its rate")
        with lock:
            stamps = [s for _, s in samples]
        # /clock is latched: on connecting, the latched tick can arrive beside the tick published
        # at that moment, in either order (roscpp queues the latched message to a new link while
        # the publisher may already be writing the next tick to it), so the first two stamps may
        # be equal or one step apart either way; after that, strictly increasing
        step = rospy.get_param("~step_s")
        self.assertGreaterEqual(stamps[1], stamps[0] - step - 1e-9, "clock went backwards")
        self.assertTrue(all(b > a for a, b in zip(stamps[1:], stamps[2:])), "clock not strictly increasing")

        # The clock stops at max_duration_s (wait for silence).
        max_d = rospy.get_param("~max_duration_s")
        deadline = time.time() + 40.0
        last_n = -1
        while time.time() < deadline:
            time.sleep(1.0)
            with lock:
                n = len(samples)
            if n == last_n:
                break
            last_n = n
        with lock:
            final = samples[-1][1]
        # never beyond max_duration_s; the last few ticks may not reach a loaded subscriber
        self.assertLessEqual(final, max_d + step * 0.5)
        self.assertGreater(final, max_d - 1.0)


if __name__ == "__main__":
    rospy.init_node("test_sim_clock_rate")
    rostest.rosrun("vehicle_sims", "sim_clock_rate", SimClockRateTest)
