#pragma once
// ROS glue of the ROC search sensor (search_sensor_node): odometry + waypoint lists in,
// mrobot_msgs/CellDetection and truth markers out. The looks come from the core RocSensor.

#include "search_planner/roc_sensor.h"
#include "search_planner/search_mission.h"

#include <mrobot_msgs/Waypoint.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <memory>
#include <string>
#include <vector>

namespace world_sims {
/**
 * Parameters (private namespace):
 *  ~uuv (string, "uuv1")            vehicle whose odom/waypoints are used
 *  ~seed (int, 0)                   mission seed: targets and detection draws (as the batch harness)
 *  ~config (string, "")             optional mission YAML (e.g. config/search/search_defaults.yaml) overlaid on
 * defaults ~env (string)                    overrides the config's SNR environment ~target_prior (double) overrides the
 * config's target prior ~default_acceptance_radius_m (double, 5.0) used when a waypoint's radius is <= 0 ~frame_id
 * (string, "map") Each received WaypointList is one planning segment: waypoints are mapped to the cells that contain
 * them, and a look is emitted when the vehicle (true odom) is within the acceptance radius of the next waypoint of the
 * list.
 */
class SearchSensorNode {
 public:
  /** @throws std::invalid_argument on a bad parameter (the main logs it and shuts down) */
  SearchSensorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  /** The simulator's (or vehicle's) echo of a reached waypoint: looks up to and including it. */
  void onReached(const mrobot_msgs::Waypoint::ConstPtr& msg);
  /** Takes the looks of list positions next_ .. last (inclusive), in order. */
  void takeLooks(std::size_t last, const ros::Time& stamp);
  void onWaypoints(const mrobot_msgs::WaypointList::ConstPtr& msg);
  void publishTruth();

  std::string uuv_;
  std::string frame_id_;
  double default_radius_m_ = 5.0;
  search_planner::MissionConfig config_;
  std::unique_ptr<search_planner::SearchGrid> grid_;
  std::unique_ptr<search_planner::RocSensor> sensor_;
  mrobot_msgs::WaypointList list_;
  std::vector<int> cells_;
  std::size_t next_ = 0;
  ros::Subscriber odom_sub_, wp_sub_, reached_sub_;
  ros::Publisher det_pub_, truth_pub_;
};

}  // namespace world_sims
