#pragma once
/**
 * @file tracking_mission_ros.h
 * ROS layer of the 3-UUV tracking mission (thesis ch. 5, Fig. 5.6), hosted on the lead UUV 1:
 * range reports delivered over the simulated (or a real) acoustic modem are grouped by ping
 * cycle and fused by tracking_planner::TargetTracker (particle filter); for the UUV solution
 * the collaborative planner (look-ahead payout maps, goal selection, multi-UUV Q-learning,
 * Algorithm 3) is asked every planning period and its waypoint lists go to the team. The
 * estimate, particles, payout map, goals and mission status are published. Callbacks store;
 * a sim-time timer fuses and plans.
 *
 * Parameters (private): ~trials_file, ~trial (required), ~solution ("uuv" | "lbl"), ~seed,
 * ~team (vehicle names, lead first), ~ranges_topic, ~out_ns (topic prefix of the outputs),
 * ~status_topic, ~truth_topic (target odometry, used only to report the error),
 * ~max_duration_s (0 = the trial's), ~wait_for_scenario, ~particles_published.
 */
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mrobot_msgs/RangeMeasurement.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Time.h>

#include "mrobot/ros/mission_ros.h"
#include "tracking_planner/acoustic_channel.h"
#include "tracking_planner/policy.h"
#include "tracking_planner/target_tracker.h"
#include "tracking_planner/trial_config.h"

namespace mrobot {

class TrackingMissionRos : public MissionRos {
 public:
  /** Never throws on bad parameters: logs ROS_ERROR, publishes state FAULT and stays idle. */
  TrackingMissionRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  std::string name() const override { return "tracking"; }

 private:
  struct Member {
    std::string name;
    ros::Subscriber sub;
    ros::Publisher wp_pub;
    bool valid = false;
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    double yaw = 0.0;
  };
  void configure();
  void onRange(const mrobot_msgs::RangeMeasurement::ConstPtr& m);
  void onMemberOdom(std::size_t i, const nav_msgs::Odometry::ConstPtr& m);
  void onTruth(const nav_msgs::Odometry::ConstPtr& m);
  void onScenario(const std_msgs::Time::ConstPtr& m);
  void onTimer(const ros::TimerEvent&);
  void plan(double t);
  void publishOutputs(const ros::Time& now, double t);
  void publishMarkers(const ros::Time& now);
  void publishStatus(const ros::Time& now, const std::string& state, const std::string& message);

  ros::NodeHandle nh_, pnh_;
  std::string fault_;
  tracking_planner::MissionConfig config_;
  std::uint64_t seed_ = 1;
  std::unique_ptr<tracking_planner::TargetTracker> tracker_;
  std::shared_ptr<tracking_planner::UuvMotionPolicy> policy_;
  std::unique_ptr<tracking_planner::AcousticChannel> channel_;
  std::mt19937_64 policy_rng_;
  std::vector<Member> team_;
  bool mobile_ = false;
  double duration_s_ = 0.0;
  double t0_ = -1.0;          ///< [s] ROS time of the mission start
  double next_plan_ = 0.0;
  bool wait_for_scenario_ = true;
  int particles_published_ = 300;
  std::string out_ns_ = "/tracking";

  ros::Subscriber range_sub_, truth_sub_, scenario_sub_;
  ros::Publisher estimate_pub_, particles_pub_, payout_pub_, markers_pub_, status_pub_, path_pub_;
  ros::Timer timer_;

  std::mutex mutex_;  // guards the fields below (callbacks store, the timer consumes)
  std::deque<mrobot_msgs::RangeMeasurement> pending_;
  std::optional<Eigen::Vector2d> truth_;
  double scenario_start_ = -1.0;

  std::map<std::int64_t, int> cycles_;  ///< ping time [ns] -> cycle index
  int plans_ = 0, stale_reports_ = 0, rejected_reports_ = 0;
  double sq_error_sum_ = 0.0;
  int error_samples_ = 0;
  double next_error_sample_ = 0.0;
  std::string state_ = "WAIT_FOR_SCENARIO";
  std::vector<std::pair<double, Eigen::Vector2d>> estimate_path_;
};

}  // namespace mrobot
