#pragma once
/**
 * @file mission_diagnostics.h
 * diagnostic_updater for the mission mrobot_node hosts, on /diagnostics once a second of sim
 * time (hardware id "mrobot/<mission>"):
 *  - "<vehicle> odometry": its navigation solution (<vehicle>/odom) is stale when older than
 *    ~diagnostics/odom_stale_s [s sim] (WARN), missing when never received (ERROR);
 *  - "acoustic link": the mission's acoustic link (survey: <uuv>/range_fix, tracking: ranges)
 *    is lost when no message came for ~diagnostics/link_timeout_s [s sim] (ERROR), degraded when
 *    none of the last ones was a detection (WARN); after the mission's end it is idle (OK). The sim clock reports its
 * own lag (vehicle_sims sim_clock_node, "sim clock rate").
 */
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <diagnostic_updater/diagnostic_updater.h>
#include <mrobot_msgs/RangeMeasurement.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

namespace mrobot {

class MissionDiagnostics {
 public:
  /** `vehicles`: names whose `<v>/odom` is watched; `link_topic`: "" when the mission has none.
   *  @throws std::invalid_argument naming a bad ~diagnostics/ parameter. */
  MissionDiagnostics(ros::NodeHandle nh, const ros::NodeHandle& pnh, const std::string& mission,
                     const std::vector<std::string>& vehicles, const std::string& link_topic,
                     std::function<bool()> mission_ended);

 private:
  struct Feed {
    std::string name;
    ros::Subscriber sub;
    ros::Time last;  ///< sim time of the last message (zero: none yet)
    std::uint64_t count = 0;
    int recent_detected = 0;  ///< link: detections among the recent messages
    int recent = 0;
  };
  void odometryStatus(diagnostic_updater::DiagnosticStatusWrapper& st, const Feed& f) const;
  void linkStatus(diagnostic_updater::DiagnosticStatusWrapper& st);

  diagnostic_updater::Updater updater_;
  std::vector<std::unique_ptr<Feed>> odom_;
  std::unique_ptr<Feed> link_;
  ros::Time started_;
  std::function<bool()> mission_ended_;  ///< a silent link after the end is no loss
  double odom_stale_s_ = 5.0;
  double link_timeout_s_ = 60.0;
  ros::Timer timer_;
};

}  // namespace mrobot
