#pragma once
/** @file mission_ros.h  Interface of the missions hosted by mrobot_node, and their factory. */
#include <memory>
#include <string>

#include <ros/ros.h>

namespace mrobot {

/** A mission's ROS layer: constructed with the node handles, runs on its own timers. */
class MissionRos {
 public:
  virtual ~MissionRos() = default;
  /** Mission name ("survey" | "search" | "tracking"). */
  virtual std::string name() const = 0;
};

/**
 * Build the mission named `mission`: "survey" -> SurveyMissionRos. "search" and "tracking"
 * are registered by the lead in mission_factory.cpp.
 * @return nullptr if the name is unknown (the caller reports it and exits 1).
 */
std::unique_ptr<MissionRos> makeMission(const std::string& mission, ros::NodeHandle nh, ros::NodeHandle pnh);

}  // namespace mrobot
