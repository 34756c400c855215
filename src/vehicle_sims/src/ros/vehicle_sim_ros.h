#pragma once
/**
 * @file vehicle_sim_ros.h
 * ROS wrapper of one simulated vehicle (topic contract: docs/dev-conventions.md).
 * Callbacks validate and hand commands to the core model; a ros::Timer (sim time) steps
 * the model in fixed `step_s` increments and publishes.
 */
#include <cstdint>
#include <memory>
#include <string>

#include <geometry_msgs/Twist.h>
#include <mrobot_msgs/ApplyRangeFix.h>
#include <mrobot_msgs/RangeMeasurement.h>
#include <mrobot_msgs/ResetVehicle.h>
#include <mrobot_msgs/SetHeading.h>
#include <mrobot_msgs/SetWaypoints.h>
#include <mrobot_msgs/StepReport.h>
#include <mrobot_msgs/Waypoint.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64.h>
#include <tf2_msgs/TFMessage.h>
#include <Eigen/Core>

#include "ros/param_loader.h"
#include "vehicle_sims/world.h"

namespace vehicle_sims {

/** Convert a message waypoint; throws std::invalid_argument naming the bad field. */
Waypoint fromMsg(const mrobot_msgs::Waypoint& msg, const std::string& vehicle, const std::string& frame_id,
                 const std::string& field);

class VehicleSimRos {
 public:
  /** Builds the vehicle from `config` (throws std::invalid_argument) and advertises everything. */
  VehicleSimRos(const ros::NodeHandle& nh, const NodeConfig& config);
  ~VehicleSimRos();

 private:
  void onTimer(const ros::TimerEvent& ev);
  void onClock(const rosgraph_msgs::Clock::ConstPtr& m);
  void stepTo(const ros::Time& now);
  /** The state at `stamp` on the publishing schedule: tf (once per stamp), odometry, truth. */
  void publishState(const ros::Time& stamp);
  /** The estimated pose in <v>/odom: the estimate less the accumulated position fixes. */
  Pose estimateInOdom() const;
  void publishTf(const ros::Time& stamp);
  /** The publishing grid: every publish_period_s from `stamp` (the start or a reset). */
  void anchorPublishing(const ros::Time& stamp);
  /** odom and ground_truth/odom (also repeated while the clock is held). */
  void publishOdometry(const ros::Time& stamp);
  void publishReached(const ros::Time& stamp);
  void samplePath(const ros::Time& stamp);
  void publishPath(const ros::Time& stamp);
  void resumeIfRestarted(const ros::Time& now);
  void storeResumePose(const ros::Time& stamp, const Pose& p);
  std::string applyList(const mrobot_msgs::WaypointList& list);         ///< "" on success, else the reason
  std::string applyRangeFix(const mrobot_msgs::RangeMeasurement& msg);  ///< "" on success, else the reason
  std::string applyHeading(double heading_rad);                         ///< "" on success, else the reason
  void publishStepReport();

  void waypointCb(const mrobot_msgs::Waypoint::ConstPtr& msg);
  void waypointsCb(const mrobot_msgs::WaypointList::ConstPtr& msg);
  void rangeFixCb(const mrobot_msgs::RangeMeasurement::ConstPtr& msg);
  void headingCb(const std_msgs::Float64::ConstPtr& msg);
  void cmdVelCb(const geometry_msgs::Twist::ConstPtr& msg);
  bool setWaypointsSrv(mrobot_msgs::SetWaypoints::Request& req, mrobot_msgs::SetWaypoints::Response& res);
  bool resetSrv(mrobot_msgs::ResetVehicle::Request& req, mrobot_msgs::ResetVehicle::Response& res);
  bool setHeadingSrv(mrobot_msgs::SetHeading::Request& req, mrobot_msgs::SetHeading::Response& res);
  bool applyRangeFixSrv(mrobot_msgs::ApplyRangeFix::Request& req, mrobot_msgs::ApplyRangeFix::Response& res);

  ros::NodeHandle nh_;
  NodeConfig cfg_;
  std::unique_ptr<Vehicle> vehicle_;
  std::string child_frame_;                               ///< <name>/base_link
  std::string odom_frame_;                                ///< <name>/odom (REP 105)
  Eigen::Vector2d fix_offset_ = Eigen::Vector2d::Zero();  ///< [m] map -> odom: the sum of the fixes' corrections

  ros::Publisher odom_pub_, truth_pub_, path_pub_, reached_pub_;
  ros::Subscriber wp_sub_, wps_sub_, range_sub_, heading_sub_, cmd_vel_sub_;
  ros::ServiceServer set_wps_srv_, reset_srv_, set_heading_srv_, range_fix_srv_;
  ros::Publisher step_report_pub_;  ///< lockstep only
  std::uint32_t reached_published_ = 0;
  std::uint64_t instance_ = 0;
  ros::Timer timer_;
  ros::Time last_clock_;
  ros::Subscriber clock_sub_;  ///< sim time: steps on every /clock tick (no timer phase)
  /// /tf, latched: a node that starts while the clock is held gets this vehicle's transforms of
  /// that time (sent once per stamp: tf2 drops a repeated stamp)
  ros::Publisher tf_pub_;

  bool started_ = false;
  ros::WallTime last_resume_store_;
  ros::Time stepped_to_;     ///< sim time the model has been advanced to
  ros::Time next_publish_;   ///< the next state due on the publishing grid
  ros::Time last_tf_stamp_;  ///< the stamp of the last tf sent
  bool tf_sent_ = false;
  ros::Time last_path_pub_;
  ros::Time last_path_;
  nav_msgs::Path path_;
  double usv_speed_cmd_mps_;  ///< speed used with cmd_heading (from cmd_vel, default cruise)
};

}  // namespace vehicle_sims
