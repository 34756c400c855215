#pragma once
/** @file survey_markers.h  rviz markers of the survey: target, vehicles, CNA constraints (Fig. 3.5). */
#include <optional>

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "mrobot/survey_mission.h"

namespace mrobot {

struct MarkerInputs {
  std::optional<Pose3> uav, usv, uuv;  ///< true (or reported) poses
  double target_height_m = 0.2;
  double target_draft_m = 0.2;
};

/**
 * Target box (measured footprint, else the reported circle), the three vehicles, the CNA
 * distance constraints as circles (min/max distance around each team-mate, stand-off around
 * the target, comms range around the command ship, tank wall), and the last heading options.
 */
visualization_msgs::MarkerArray makeSurveyMarkers(const SurveyMission& mission, const MarkerInputs& in,
                                                  const ros::Time& stamp);

}  // namespace mrobot
