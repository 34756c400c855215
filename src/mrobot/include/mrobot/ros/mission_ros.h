#pragma once
/** @file mission_ros.h  Interface of the missions hosted by mrobot_node, and their factory. */
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <mrobot_msgs/MissionStatus.h>
#include <ros/ros.h>

namespace mrobot {

/**
 * A mission's ROS layer: constructed with the node handles, runs on its own timers.
 *
 * Mission control (mrobot_node's ~mission_control action and ~pause / ~resume services, see
 * MissionControl) drives the run state: a mission waits for a start when ~autostart is false,
 * a paused mission plans and commands nothing and its vehicles are stopped, an aborted one
 * stops its vehicles and ends in ABORTED. Each mission steps its engine only while
 * stepping(), and passes every status through finishStatus() before publishing it.
 */
class MissionRos {
 public:
  enum class RunState { kWaiting, kRunning, kPaused, kAborted };

  virtual ~MissionRos() = default;
  /** Mission name ("survey" | "search" | "tracking"). */
  virtual std::string name() const = 0;
  /** The vehicles whose navigation solution (<v>/odom) the mission uses (diagnostics). */
  virtual std::vector<std::string> vehicles() const = 0;
  /** The acoustic link's topic the mission listens to, "" if it has none (diagnostics). */
  virtual std::string linkTopic() const { return ""; }

  /** Start a waiting mission or resume a paused one; false (and why) otherwise. */
  bool start(std::string* why);
  /** Pause a running mission (its vehicles stop); false (and why) otherwise. */
  bool pause(std::string* why);
  /** Abort a mission that has not ended: its vehicles stop and it ends ABORTED. */
  bool abort(const std::string& reason, std::string* why);

  RunState runState() const { return run_state_; }
  /** True once the mission published a terminal state (COMPLETE, FAULT, ABORTED). */
  bool ended() const { return ended_; }
  /** Called with every status the mission publishes (mission control's feedback). */
  void setStatusObserver(std::function<void(const mrobot_msgs::MissionStatus&)> f) { observer_ = std::move(f); }

  static bool isTerminal(const std::string& state) {
    return state == "COMPLETE" || state == "FAULT" || state == "ABORTED" || state == "FAILED";
  }

 protected:
  /** ~autostart (default true): false makes the mission wait for mission control's start. */
  void initRunState(const ros::NodeHandle& pnh);
  /** The engine may step: running, not paused, not aborted. */
  bool stepping() const { return run_state_ == RunState::kRunning; }
  /** Overrides the state for waiting / paused / aborted missions and notifies the observer. */
  void finishStatus(mrobot_msgs::MissionStatus& s);
  /** Stop every vehicle of the mission (an empty waypoint list each). */
  virtual void stopVehicles() = 0;
  /** Hand the work in progress to the vehicles again after a pause. */
  virtual void resumeVehicles() = 0;
  /** Publish the current status now (called after a run-state change). */
  virtual void publishStatusNow() = 0;

 private:
  RunState run_state_ = RunState::kRunning;
  bool ended_ = false;
  std::string abort_reason_;
  std::function<void(const mrobot_msgs::MissionStatus&)> observer_;
};

/**
 * Build the mission named `mission`: "survey" -> SurveyMissionRos. "search" and "tracking"
 * are registered in mission_factory.cpp.
 * @return nullptr if the name is unknown (the caller reports it and exits 1).
 */
std::unique_ptr<MissionRos> makeMission(const std::string& mission, const ros::NodeHandle& nh,
                                        const ros::NodeHandle& pnh);

}  // namespace mrobot
