#pragma once
// A lockstep client's side of the sim clock's barrier (mrobot_msgs/ClockHold on sim_clock/hold,
// relative to the client's namespace; see sim_clock_node).

#include <mrobot_msgs/ClockHold.h>
#include <ros/ros.h>

#include <cstdint>
#include <string>

namespace vehicle_sims {

/**
 * Publishes a client's hold: sim time may run up to `until`. A changed hold goes out at once;
 * an unchanged one is repeated about once a wall second, because the clock takes a silent
 * client for a dead one.
 */
class ClockHoldPublisher {
 public:
  /// Advertises sim_clock/hold (latched) in `nh`'s namespace for client `client`.
  void advertise(ros::NodeHandle& nh, const std::string& client) {
    client_ = client;
    pub_ = nh.advertise<mrobot_msgs::ClockHold>("sim_clock/hold", 10, true);
  }
  /// Holds the clock at `until`; `published` counts the client's data messages so far.
  void hold(const ros::Time& until, std::uint32_t published = 0) {
    const ros::WallTime wall = ros::WallTime::now();
    if (until == last_ && (wall - last_wall_).toSec() < 1.0) return;
    last_ = until;
    last_wall_ = wall;
    mrobot_msgs::ClockHold h;
    h.client = client_;
    h.until = until;
    h.published = published;
    pub_.publish(h);
  }
  /// The last hold sent (zero before the first).
  const ros::Time& last() const { return last_; }

 private:
  std::string client_;
  ros::Publisher pub_;
  ros::Time last_;
  ros::WallTime last_wall_;
};

}  // namespace vehicle_sims
