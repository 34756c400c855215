#pragma once
/**
 * @file tracking_mission_ros.h
 * ROS layer of the 3-UUV tracking mission (thesis ch. 5, Fig. 5.6), hosted on the lead UUV 1.
 * The mission itself is tracking_planner::TrackingLead, the engine the batch runner uses:
 * this class only converts messages, schedules the engine's events on sim time and publishes
 * (estimate, particles, payout map, goals, status). Callbacks store; a timer runs the engine.
 *
 * Events are the engine's: every planning/sample period of mission time (1 s) from the
 * scenario start. With ~lockstep the node is a client ("~hold_client") of sim_clock_node's
 * barrier: it holds the clock at each event until its inputs for that sim time are in (the
 * team's and the target's states at the vehicle step at or before it, and every report the
 * channel has published before it, by the channel's ClockHold count), runs the event, hands
 * a new plan to the UUV sims by their set_waypoints service, and only then lets the clock
 * go on. The result then depends on the seed alone, not on the wall rate. The event runs when
 * its last input arrives (a 1 ms wall-time poll covers a time that arrives last).
 *
 * Parameters (private): ~trials_file, ~trial (required), ~solution ("uuv" | "lbl"), ~seed,
 * ~team (vehicle names, lead first), ~evaluate (subscribe target/ground_truth/odom, used only
 * to report the error),
 * ~max_duration_s (0 = the trial's), ~wait_for_scenario, ~particles_published, ~lockstep,
 * ~hold_client, ~channel_client, ~report_window_s, ~stall_timeout_s, ~timer_period_s.
 *
 * Topics (relative: push the mission into a namespace, remap to rename): in <v>/odom (each
 * UUV's navigation solution, REP 105, through tf2 into map), ranges, tracking/scenario_start,
 * target/ground_truth/odom (evaluation only); out ~status, tracking/{estimate, estimate_pose,
 * particles, payout, markers, estimate_path}, <v>/waypoints or the <v>/set_waypoints service.
 */
#include "vehicle_sims/ros/clock_hold.h"
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mrobot_msgs/ClockHold.h>
#include <mrobot_msgs/RangeMeasurement.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Time.h>

#include "mrobot/ros/map_frame_odometry.h"
#include "mrobot/ros/mission_ros.h"
#include "tracking_planner/tracking_lead.h"
#include "tracking_planner/trial_config.h"

namespace mrobot {

class TrackingMissionRos : public MissionRos {
 public:
  /** Never throws on bad parameters: logs ROS_ERROR, publishes state FAULT and stays idle. */
  TrackingMissionRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  std::string name() const override { return "tracking"; }
  std::vector<std::string> vehicles() const override;
  std::string linkTopic() const override { return "ranges"; }

 private:
  /** Latest state of a vehicle from its odometry. */
  struct State {
    bool valid = false;
    ros::Time stamp;
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    Eigen::Vector2d v = Eigen::Vector2d::Zero();  ///< map frame [m/s]
    double yaw = 0.0;
  };
  struct Member {
    std::string name;
    ros::Subscriber sub;
    ros::Publisher wp_pub;
    ros::ServiceClient wp_srv;
    State s;
  };
  void configure();
  void connectTeam();                         ///< the team members' topics (UUVs) or fixed positions (LBL)
  bool startWhenReady(const ros::Time& now);  ///< starts the mission clock once team and scenario are ready
  static bool toState(const nav_msgs::Odometry& m, State& out);
  void onRange(const mrobot_msgs::RangeMeasurement::ConstPtr& m);
  void onMemberOdom(std::size_t i, const nav_msgs::Odometry::ConstPtr& m);
  void onTruth(const nav_msgs::Odometry::ConstPtr& m);
  void onScenario(const std_msgs::Time::ConstPtr& m);
  void onHold(const mrobot_msgs::ClockHold::ConstPtr& m);
  void tick();
  /** After a callback stored an input: under lockstep, runs the event that waited for it. */
  void inputArrived();
  /** Small messages, one per event under lockstep: no Nagle delay. */
  ros::TransportHints lockstepHints() const {
    return lockstep_ ? ros::TransportHints().tcpNoDelay() : ros::TransportHints();
  }
  bool inputsReady(const ros::Time& t);
  void runEvent(double t);
  void forwardReports(const std::deque<mrobot_msgs::RangeMeasurement>& batch, double t);
  void sendPlan(const tracking_planner::TeamPlan& plan, const ros::Time& now);
  void publishHold(const ros::Time& until);
  void publishOutputs(const ros::Time& now, double t);
  /** The particle cloud, the estimate's path and the markers, every visual_period_s of sim time. */
  void publishVisuals(const tracking_planner::TrackerState& s, const std_msgs::Header& header, const ros::Time& now,
                      double t);
  void publishMarkers(const ros::Time& now);
  void publishStatus(const ros::Time& now, const std::string& state, const std::string& message);
  void stopVehicles() override;
  /** The engine plans every period: the next plan after a pause sets the UUVs going again. */
  void resumeVehicles() override {}
  void publishStatusNow() override;

  ros::NodeHandle nh_, pnh_;
  std::string fault_;
  tracking_planner::TrackingMissionConfig config_;
  tracking_planner::LeadOptions lead_options_;
  std::uint64_t seed_ = 1;
  std::unique_ptr<tracking_planner::TrackingLead> lead_;
  std::vector<Member> team_;
  double t0_ = -1.0;          ///< [s] ROS time of the mission start
  double next_sample_ = 0.0;  ///< [s] mission time of the next error sample
  double duration_s_ = 0.0;
  bool wait_for_scenario_ = true;
  bool lockstep_ = false;
  bool finished_ = false;
  int particles_published_ = 300;
  double visual_period_s_ = 30.0;  ///< [s] sim time between particle clouds, estimate paths, markers
  double last_visual_t_ = -1e308;
  std::string hold_client_ = "mrobot", channel_client_ = "acoustic_channel";
  std::string frame_ = "map";  ///< the world's frame (its datum's), of every pose in and out

  ros::Subscriber range_sub_, truth_sub_, scenario_sub_, hold_sub_;
  ros::Publisher estimate_pub_, particles_pub_, payout_pub_, markers_pub_, status_pub_, path_pub_, estimate_pose_pub_;
  MapFrameOdometry map_odom_;
  ros::Timer timer_;
  ros::WallTimer wall_timer_;
  ros::Time last_status_;
  vehicle_sims::ClockHoldPublisher hold_;  // this client's hold on the sim clock

  std::mutex mutex_;  // guards the fields below (callbacks store, the timer consumes)
  std::deque<mrobot_msgs::RangeMeasurement> pending_;
  State truth_;
  double scenario_start_ = -1.0;
  std::uint64_t ranges_received_ = 0;
  ros::Time channel_until_;
  std::uint64_t channel_published_ = 0;

  std::string state_ = "WAIT_FOR_SCENARIO";
  std::vector<std::pair<double, Eigen::Vector2d>> estimate_path_;
};

}  // namespace mrobot
