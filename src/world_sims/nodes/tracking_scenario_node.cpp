// tracking_scenario_node: sets up the simulated world of one tracking trial (thesis Tables
// 5.2-5.5) on the vehicle simulators: teleports the UUVs (UUV solution) to the configuration's
// start positions and the target to its trajectory's start, gives the target its scripted
// legs (Table 5.3) as a waypoint list at the trial's speed, then publishes the mission start
// time on the latched topic /tracking/scenario_start. Not needed with real vehicles. The target
// legs are tracking_planner::targetWaypoints(), the list the batch world's target flies.
//
// ~lockstep: a client ("tracking_scenario") of sim_clock_node's barrier: the clock holds while
// the world is set up, and the mission starts at the vehicle step the sims were reset at, so
// the start does not depend on wall-clock latency.
//
// Params (private): ~trials_file, ~trial (required), ~solution (uuv | lbl), ~team, ~target,
// ~service_timeout_s, ~max_duration_s, ~lockstep, ~hold_client.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include <mrobot_msgs/ResetVehicle.h>
#include <mrobot_msgs/SetWaypoints.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <std_msgs/Time.h>

#include "tracking_planner/tracking_vehicles.h"
#include "tracking_planner/trial_config.h"
#include "tracking_planner/trial_world.h"
#include <vehicle_sims/process_lifetime.h>
#include <vehicle_sims/ros/param_tree.h>
#include <vehicle_sims/master_watch.h>
#include <vehicle_sims/ros/clock_hold.h>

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
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  p.orientation = tf2::toMsg(q);
  return p;
}

/// The scenario's parameters, read and checked (~trials_file, ~trial, ~solution, ...).
struct ScenarioParams {
  tracking_planner::TrackingMissionConfig cfg;
  tracking_planner::WorldDatum datum;
  std::vector<std::string> team{"uuv1", "uuv2", "uuv3"};
  std::string target_name = "target";
  double timeout_s = 60.0;
  bool lockstep = false;
  std::string hold_client = "tracking_scenario";
};

/// Throws std::invalid_argument naming the parameter that is missing or wrong.
ScenarioParams readParams(const ros::NodeHandle& pnh) {
  ScenarioParams p;
  std::string trials_file = tracking_planner::defaultConfigDir() + "/trials.yaml", solution = "uuv";
  int trial = -1;
  const vehicle_sims::ParamSource s = vehicle_sims::paramSource(pnh);
  s.get("trials_file", &trials_file);
  if (!s.get("trial", &trial)) vehicle_sims::configError(pnh.getNamespace(), "missing key 'trial'");
  s.get("solution", &solution);
  s.get("team", &p.team);
  s.get("target", &p.target_name);
  s.get("service_timeout_s", &p.timeout_s);
  s.get("lockstep", &p.lockstep);
  double max_duration_s = 0.0;
  s.get("max_duration_s", &max_duration_s);
  if (max_duration_s < 0.0) vehicle_sims::configError(s.where("max_duration_s"), "must be >= 0 (0 = the trial's)");
  s.get("hold_client", &p.hold_client);
  const tracking_planner::TrialSet set = tracking_planner::loadTrials(trials_file);
  p.datum = set.datum;
  p.cfg = set.byId(trial).forSolution(tracking_planner::solutionFromString(solution));
  // the same cap as the mission's: the target's legs are those of the batch run
  if (max_duration_s > 0.0) p.cfg.max_duration_s = std::min(p.cfg.max_duration_s, max_duration_s);
  p.cfg.validate();
  if (p.cfg.solution == tracking_planner::Solution::kUuv && p.team.size() != p.cfg.sensor_positions.size())
    throw std::invalid_argument(pnh.resolveName("team") + " must name " +
                                std::to_string(p.cfg.sensor_positions.size()) + " vehicles");
  return p;
}

/// The world's frame in the ENU map (REP 105), from the world file's datum: the tracking world
/// keeps the thesis's coordinates (x along the basin) in its own frame. Also on the parameter
/// server, under tracking/datum/.
void publishDatum(ros::NodeHandle& nh, tf2_ros::StaticTransformBroadcaster& static_tf,
                  const tracking_planner::WorldDatum& datum) {
  if (datum.frame != "map") {
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time(0);
    t.header.frame_id = "map";
    t.child_frame_id = datum.frame;
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, datum.yawInMapRad());
    t.transform.rotation = tf2::toMsg(q);
    static_tf.sendTransform(t);
  }
  nh.setParam("tracking/datum/latitude_deg", datum.latitude_deg);
  nh.setParam("tracking/datum/longitude_deg", datum.longitude_deg);
  nh.setParam("tracking/datum/altitude_m", datum.altitude_m);
  nh.setParam("tracking/datum/frame", datum.frame);
  nh.setParam("tracking/datum/x_bearing_deg", datum.x_bearing_deg);
}

/// UUVs to their start positions (the LBL solution has fixed beacons and no UUV simulators).
bool resetTeam(ros::NodeHandle& nh, const ScenarioParams& p) {
  if (p.cfg.solution != tracking_planner::Solution::kUuv) return true;
  const ros::Duration wait(p.timeout_s);
  for (std::size_t i = 0; i < p.team.size(); ++i) {
    const std::string srv_name = nh.resolveName(p.team[i] + "/reset");
    if (!ros::service::waitForService(srv_name, wait)) {
      ROS_ERROR_STREAM("tracking_scenario: " << srv_name << " not available after " << p.timeout_s << " s");
      return false;
    }
    ros::ServiceClient c = nh.serviceClient<mrobot_msgs::ResetVehicle>(srv_name);
    mrobot_msgs::ResetVehicle srv;
    const Eigen::Vector2d& at = p.cfg.sensor_positions[i];
    srv.request.pose = pose(at.x(), at.y(), -p.cfg.acoustics.depth_m, 0.0);
    if (!call(c, srv, "reset of " + p.team[i])) return false;
  }
  return true;
}

/// The target: its start pose and its legs (the batch world's list).
bool setUpTarget(ros::NodeHandle& nh, const ScenarioParams& p) {
  const ros::Duration wait(p.timeout_s);
  const std::string reset_name = nh.resolveName(p.target_name + "/reset"),
                    wp_name = nh.resolveName(p.target_name + "/set_waypoints");
  if (!ros::service::waitForService(reset_name, wait) || !ros::service::waitForService(wp_name, wait)) {
    ROS_ERROR_STREAM("tracking_scenario: the target's services " << reset_name << ", " << wp_name
                                                                 << " are not available");
    return false;
  }
  ros::ServiceClient reset = nh.serviceClient<mrobot_msgs::ResetVehicle>(reset_name);
  ros::ServiceClient setwp = nh.serviceClient<mrobot_msgs::SetWaypoints>(wp_name);
  const vehicle_sims::Pose start = tracking_planner::targetStartPose(p.cfg);
  mrobot_msgs::ResetVehicle rs;
  rs.request.pose = pose(start.x, start.y, start.z, start.yaw);
  if (!call(reset, rs, "reset of the target")) return false;
  mrobot_msgs::SetWaypoints sw;
  sw.request.waypoints.vehicle = p.target_name;
  sw.request.waypoints.header.frame_id = p.datum.frame;
  unsigned k = 0;
  for (const auto& wp : tracking_planner::targetWaypoints(p.cfg)) {
    mrobot_msgs::Waypoint w;
    w.vehicle = p.target_name;
    w.index = k++;
    w.position.x = wp.x;
    w.position.y = wp.y;
    w.position.z = wp.z;
    w.acceptance_radius_m = wp.acceptance_radius_m;
    w.speed_mps = wp.speed_mps;
    sw.request.waypoints.waypoints.push_back(w);
  }
  return call(setwp, sw, "target trajectory");
}

/// The mission's start time: now, or under lockstep the last vehicle step at or before the
/// held first tick (the sims' states and the resets are those of that step).
ros::Time missionStart(bool lockstep) {
  ros::Time::waitForValid();
  ros::Time t = ros::Time::now();
  if (lockstep) {
    const std::uint64_t step_ns = static_cast<std::uint64_t>(std::llround(tracking_planner::kVehicleStepS * 1e9));
    t.fromNSec(t.toNSec() / step_ns * step_ns);
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();  // roslaunch killed (even -9): this node shuts down too
  vehicle_sims::watchMaster();    // a restarted master: this node registers again
  ros::init(argc, argv, "tracking_scenario");
  ros::NodeHandle nh, pnh("~");
  ScenarioParams p;
  try {
    p = readParams(pnh);
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("tracking_scenario: " << e.what());
    return 1;
  }
  tf2_ros::StaticTransformBroadcaster static_tf;
  publishDatum(nh, static_tf, p.datum);
  vehicle_sims::ClockHoldPublisher hold;
  hold.advertise(nh, p.hold_client);
  // Keep the clock at its first tick during the set-up while this thread waits for the
  // services; the wall timer lets ClockHoldPublisher repeat the hold once a wall second (the
  // clock takes silence for death).
  ros::Time held_until(0, 1);
  std::mutex held_mutex;
  ros::AsyncSpinner spinner(1);
  ros::WallTimer heartbeat;
  if (p.lockstep) {
    hold.hold(held_until);
    spinner.start();
    heartbeat = nh.createWallTimer(ros::WallDuration(0.25), [&](const ros::WallTimerEvent&) {
      std::lock_guard<std::mutex> lock(held_mutex);
      hold.hold(held_until);
    });
  }
  if (!resetTeam(nh, p) || !setUpTarget(nh, p)) return 1;

  ros::Publisher start_pub = nh.advertise<std_msgs::Time>("tracking/scenario_start", 1, true);
  std_msgs::Time m;
  m.data = missionStart(p.lockstep);
  start_pub.publish(m);
  if (p.lockstep) {
    std::lock_guard<std::mutex> lock(held_mutex);
    held_until = ros::TIME_MAX;
    hold.hold(held_until);
  }
  ROS_INFO_STREAM("tracking_scenario: trial " << p.cfg.trial_id << " set up, mission starts at t = " << m.data.toSec()
                                              << " s; target " << p.cfg.trajectory.name << " at "
                                              << p.cfg.target_speed_mps << " m/s");
  if (p.lockstep)
    ros::waitForShutdown();
  else
    ros::spin();
  return 0;
}
