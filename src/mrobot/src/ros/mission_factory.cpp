#include "mrobot/ros/mission_ros.h"
#include "mrobot/ros/survey_mission_ros.h"
// --- search/tracking missions ---
#include "mrobot/ros/search_mission_ros.h"
#include "mrobot/ros/tracking_mission_ros.h"

namespace mrobot {

std::unique_ptr<MissionRos> makeMission(const std::string& mission, const ros::NodeHandle& nh,
                                        const ros::NodeHandle& pnh) {
  if (mission == "survey") return std::make_unique<SurveyMissionRos>(nh, pnh);
  // --- search/tracking missions ---
  if (mission == "search") return std::make_unique<SearchMissionRos>(nh, pnh);
  if (mission == "tracking") return std::make_unique<TrackingMissionRos>(nh, pnh);
  return nullptr;
}

}  // namespace mrobot
