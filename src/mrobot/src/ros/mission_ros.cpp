#include "mrobot/ros/mission_ros.h"

#include "vehicle_sims/ros/param_tree.h"

namespace mrobot {

void MissionRos::initRunState(const ros::NodeHandle& pnh) {
  bool autostart = true;
  vehicle_sims::paramSource(pnh).get("autostart", &autostart);  // mistyped: mrobot_node exits 1
  run_state_ = autostart ? RunState::kRunning : RunState::kWaiting;
}

bool MissionRos::start(std::string* why) {
  if (ended_ || run_state_ == RunState::kAborted) {
    *why = "the mission has ended";
    return false;
  }
  if (run_state_ == RunState::kRunning) return true;  // already running: nothing to do
  const bool was_paused = run_state_ == RunState::kPaused;
  run_state_ = RunState::kRunning;
  ROS_INFO_STREAM_NAMED("control", "mrobot " << name() << ": " << (was_paused ? "resumed" : "started"));
  if (was_paused) resumeVehicles();
  publishStatusNow();
  return true;
}

bool MissionRos::pause(std::string* why) {
  if (ended_ || run_state_ == RunState::kAborted) {
    *why = "the mission has ended";
    return false;
  }
  if (run_state_ != RunState::kRunning) {
    *why = run_state_ == RunState::kPaused ? "already paused" : "not started";
    return false;
  }
  run_state_ = RunState::kPaused;
  ROS_INFO_STREAM_NAMED("control", "mrobot " << name() << ": paused, vehicles stopped");
  stopVehicles();
  publishStatusNow();
  return true;
}

bool MissionRos::abort(const std::string& reason, std::string* why) {
  if (ended_ || run_state_ == RunState::kAborted) {
    *why = "the mission has ended";
    return false;
  }
  run_state_ = RunState::kAborted;
  abort_reason_ = reason;
  ROS_WARN_STREAM_NAMED("control", "mrobot " << name() << ": aborted (" << reason << "), vehicles stopped");
  stopVehicles();
  publishStatusNow();
  return true;
}

void MissionRos::finishStatus(mrobot_msgs::MissionStatus& s) {
  if (!ended_) {
    if (run_state_ == RunState::kAborted) {
      s.state = "ABORTED";
      s.message = "aborted: " + abort_reason_ + (s.message.empty() ? "" : "; " + s.message);
    } else if (run_state_ == RunState::kPaused && !isTerminal(s.state)) {
      s.message = "paused in " + s.state + (s.message.empty() ? "" : "; " + s.message);
      s.state = "PAUSED";
    } else if (run_state_ == RunState::kWaiting && !isTerminal(s.state)) {
      s.state = "WAITING_FOR_START";
    }
    ended_ = isTerminal(s.state);
  } else if (run_state_ == RunState::kAborted) {
    s.state = "ABORTED";  // stays so
    s.message = "aborted: " + abort_reason_ + (s.message.empty() ? "" : "; " + s.message);
  }
  if (observer_) observer_(s);
}

}  // namespace mrobot
