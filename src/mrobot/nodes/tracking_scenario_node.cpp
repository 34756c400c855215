// tracking_scenario_node: sets up the simulated world of one tracking trial (thesis Tables
// 5.2-5.5) on the vehicle simulators: teleports the UUVs (UUV solution) to the configuration's
// start positions and the target to its trajectory's start, gives the target its scripted
// legs (Table 5.3) as a waypoint list at the trial's speed, then publishes the mission start
// time on the latched topic /tracking/scenario_start. Not needed with real vehicles.
//
// Params (private): ~trials_file, ~trial (required), ~solution (uuv | lbl), ~team, ~target,
// ~service_timeout_s.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <mrobot_msgs/ResetVehicle.h>
#include <mrobot_msgs/SetWaypoints.h>
#include <ros/ros.h>
#include <std_msgs/Time.h>

#include "tracking_planner/trial_config.h"
#include "tracking_planner/world.h"

namespace {

template <class Srv>
bool call(ros::ServiceClient& c, Srv& srv, const std::string& what) {
  if (!c.call(srv)) {
    ROS_ERROR_STREAM("tracking_scenario: service " << c.getService() << " failed (" << what << ")");
    return false;
  }
  if (!srv.response.accepted) {
    ROS_ERROR_STREAM("tracking_scenario: " << what << " rejected: " << srv.response.message);
    return false;
  }
  return true;
}

geometry_msgs::Pose pose(double x, double y, double z, double yaw) {
  geometry_msgs::Pose p;
  p.position.x = x;
  p.position.y = y;
  p.position.z = z;
  p.orientation.z = std::sin(0.5 * yaw);
  p.orientation.w = std::cos(0.5 * yaw);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "tracking_scenario");
  ros::NodeHandle nh, pnh("~");
  tracking_planner::MissionConfig cfg;
  std::vector<std::string> team{"uuv1", "uuv2", "uuv3"};
  std::string target_name = "target";
  double timeout_s = 60.0;
  try {
    std::string trials_file = tracking_planner::defaultConfigDir() + "/trials.yaml", solution = "uuv";
    int trial = -1;
    pnh.param("trials_file", trials_file, trials_file);
    if (!pnh.getParam("trial", trial)) throw std::invalid_argument(pnh.resolveName("trial") + " is required");
    pnh.param("solution", solution, solution);
    pnh.param("team", team, team);
    pnh.param("target", target_name, target_name);
    pnh.param("service_timeout_s", timeout_s, timeout_s);
    cfg = tracking_planner::loadTrials(trials_file).byId(trial).forSolution(tracking_planner::solutionFromString(solution));
    cfg.validate();
    if (cfg.solution == tracking_planner::Solution::kUuv && team.size() != cfg.sensor_positions.size())
      throw std::invalid_argument(pnh.resolveName("team") + " must name " + std::to_string(cfg.sensor_positions.size()) +
                                  " vehicles");
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("tracking_scenario: " << e.what());
    return 1;
  }
  const ros::Duration wait(timeout_s);
  // UUVs to their start positions (the LBL solution has fixed beacons and no UUV simulators)
  if (cfg.solution == tracking_planner::Solution::kUuv) {
    for (std::size_t i = 0; i < team.size(); ++i) {
      const std::string srv_name = "/" + team[i] + "/reset";
      if (!ros::service::waitForService(srv_name, wait)) {
        ROS_ERROR_STREAM("tracking_scenario: " << srv_name << " not available after " << timeout_s << " s");
        return 1;
      }
      ros::ServiceClient c = nh.serviceClient<mrobot_msgs::ResetVehicle>(srv_name);
      mrobot_msgs::ResetVehicle srv;
      srv.request.pose = pose(cfg.sensor_positions[i].x(), cfg.sensor_positions[i].y(), -cfg.acoustics.depth_m, 0.0);
      if (!call(c, srv, "reset of " + team[i])) return 1;
    }
  }
  // the target: start pose and scripted legs
  const tracking_planner::ScriptedTarget target(cfg.trajectory, cfg.target_speed_mps);
  const std::string reset_name = "/" + target_name + "/reset", wp_name = "/" + target_name + "/set_waypoints";
  if (!ros::service::waitForService(reset_name, wait) || !ros::service::waitForService(wp_name, wait)) {
    ROS_ERROR_STREAM("tracking_scenario: the target's services " << reset_name << ", " << wp_name << " are not available");
    return 1;
  }
  ros::ServiceClient reset = nh.serviceClient<mrobot_msgs::ResetVehicle>(reset_name);
  ros::ServiceClient setwp = nh.serviceClient<mrobot_msgs::SetWaypoints>(wp_name);
  const Eigen::Vector2d start = target.positionAt(0.0);
  mrobot_msgs::ResetVehicle rs;
  rs.request.pose = pose(start.x(), start.y(), -cfg.acoustics.depth_m, target.headingAt(0.0));
  if (!call(reset, rs, "reset of the target")) return 1;
  mrobot_msgs::SetWaypoints sw;
  sw.request.waypoints.vehicle = target_name;
  sw.request.waypoints.header.frame_id = "map";
  std::vector<double> times;
  if (std::isfinite(target.changeTime())) times.push_back(target.changeTime());
  const double end = std::isfinite(target.endTime()) ? target.endTime() : cfg.max_duration_s;
  times.push_back(end + 600.0);  // keeps going past the mission's end, as the batch target
  unsigned k = 0;
  for (double t : times) {
    const Eigen::Vector2d p = target.positionAt(t);
    mrobot_msgs::Waypoint w;
    w.vehicle = target_name;
    w.index = k++;
    w.position.x = p.x();
    w.position.y = p.y();
    w.position.z = -cfg.acoustics.depth_m;
    w.acceptance_radius_m = 1.0;
    w.speed_mps = cfg.target_speed_mps;
    sw.request.waypoints.waypoints.push_back(w);
  }
  if (cfg.target_speed_mps > 0.0 && !call(setwp, sw, "target trajectory")) return 1;

  ros::Publisher start_pub = nh.advertise<std_msgs::Time>("/tracking/scenario_start", 1, true);
  std_msgs::Time m;
  m.data = ros::Time::now();
  start_pub.publish(m);
  ROS_INFO_STREAM("tracking_scenario: trial " << cfg.trial_id << " set up, mission starts at t = " << m.data.toSec()
                                              << " s; target " << cfg.trajectory.name << " at "
                                              << cfg.target_speed_mps << " m/s");
  ros::spin();
  return 0;
}
