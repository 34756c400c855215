#pragma once
/**
 * @file survey_mission_ros.h
 * ROS layer of the survey mission (thesis ch. 3): loads the config from the private
 * namespace, feeds the latest vehicle poses into SurveyMission on a sim-time timer, extracts
 * the footprint from the UAV camera images, publishes waypoints, USV headings, CNA range
 * fixes, status, footprint, plans and rviz markers. Callbacks only store.
 *
 * Topics are relative (the mission runs inside any namespace); each role's vehicle name
 * comes from ~vehicle_names/{uav,usv,uuv}. In: <v>/odom (the vehicles' navigation solutions,
 * REP 105, through tf2 into map), <v>/waypoint_reached, <uuv>/range_fix,
 * <uav>/camera/image_raw (image_transport) and camera_info. Out: ~status, <v>/waypoint,
 * <usv>/cmd_heading, survey/{cna_ping, footprint, markers, photos, plan/<v>} (footprint and
 * photos latched: a viewer that starts late sees the last one).
 *
 * ~lockstep (with vehicle_sims' sim_clock_node listing ~hold_client in ~lockstep_clients and
 * the simulators, camera and range channel in lockstep mode): the mission steps at the
 * multiples of ~update_period_s of sim time and the clock is held at each until every input
 * due by then has arrived (the vehicles' states and waypoint_reached events by their step
 * reports, the frames the camera has taken by its ClockHold, the ranges of earlier pings; a
 * step that uses the image (footprint, photo) also waits for those frames' images), and the
 * commands go out by service (waypoints, USV heading, ping) before it moves on; a range
 * delivery also holds it. The result is then the same at any clock rate.
 */
#include "vehicle_sims/ros/clock_hold.h"
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <random>

#include <image_transport/image_transport.h>
#include <nav_msgs/Odometry.h>
#include <mrobot_msgs/ClockHold.h>
#include <mrobot_msgs/StepReport.h>
#include <mrobot_msgs/Waypoint.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "mrobot/footprint_extractor.h"
#include "mrobot/ros/map_frame_odometry.h"
#include "mrobot/ros/mission_ros.h"
#include "mrobot/survey_mission.h"

namespace mrobot {

class SurveyMissionRos : public MissionRos {
 public:
  /** Never throws on bad parameters: logs ROS_ERROR, publishes state FAULT and stays idle. */
  SurveyMissionRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  std::string name() const override { return "survey"; }
  std::vector<std::string> vehicles() const override;
  std::string linkTopic() const override;
  /** True if the configuration was accepted and the mission runs. */
  bool ok() const { return mission_ != nullptr; }

 private:
  struct VehicleIo {
    std::string name;
    ros::Subscriber est_sub, reached_sub;
    ros::Publisher wp_pub;
    ros::Publisher stop_pub;  ///< <v>/waypoints: the empty list of a pause or an abort
    std::optional<Pose3> est;
    ros::Time est_stamp;
    double distance_m = 0.0;  ///< [m] travelled, from the vehicle's own reported poses
  };

  /** What lockstep needs per vehicle (simulator step reports, command services). */
  struct LockstepIo {
    ros::Subscriber report_sub;
    ros::ServiceClient wp_srv, heading_srv;
    mrobot_msgs::StepReport report;
    bool reported = false;
    std::uint32_t reached_received = 0;  ///< waypoint_reached events of this simulator instance
  };

  /** ~lockstep, ~hold_client, ~camera_client, ~vehicle_step_s, ~update_period_s; throws
   *  std::invalid_argument naming a mistyped or out-of-range one (mrobot_node exits 1). */
  void readNodeParams();
  bool loadConfig();        ///< the mission and extractor configs; false (fault published) when invalid
  bool readVehicleNames();  ///< ~vehicle_names/{uav,usv,uuv}; false (fault published) when invalid
  void subscribeCamera(image_transport::ImageTransport& it, const std::string& uav);
  void connectVehicle(const std::string& v);  ///< role v's odometry, waypoint and plan topics
  void onVehicleOdom(const std::string& v, const nav_msgs::Odometry& m);
  void onTimer(const ros::TimerEvent&);
  void stepAt(const ros::Time& now);  ///< one mission step at sim time `now`
  /** The engine's step at `now` (nothing while not stepping: not started, paused, failed). */
  std::optional<MissionCommands> stepMission(const ros::Time& now);
  /** Carries out a step's commands (the image-dependent ones included) and reports. */
  void finishStep(const MissionCommands& cmd, const ros::Time& now);
  void setupLockstep();
  void releaseClockOnFault();  ///< lockstep with a rejected configuration: the clock goes on
  void lockstepTick();
  bool lockstepConnected();
  bool inputsReady(const ros::Time& t);
  void publishHold(const ros::Time& until);
  void pingLockstep(const ros::Time& t);
  void onStepReport(const std::string& v, const mrobot_msgs::StepReport::ConstPtr& m);
  void onStatusTimer(const ros::TimerEvent&);
  void onMarkerTimer(const ros::TimerEvent&);
  void execute(const MissionCommands& cmd, const ros::Time& now);
  void tryFootprint(const ros::Time& now);
  void publishStatus(const ros::Time& now);
  void stopVehicles() override;
  void resumeVehicles() override;
  void publishStatusNow() override;
  void publishPlans(const ros::Time& now);
  std::optional<Pose3> uavPoseAt(const ros::Time& stamp) const;

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<SurveyMission> mission_;
  std::string fault_;
  std::map<std::string, VehicleIo> io_;
  MapFrameOdometry map_odom_;
  image_transport::Subscriber image_sub_;
  ros::Subscriber info_sub_;
  image_transport::Publisher photo_pub_;
  ros::Publisher status_pub_, heading_pub_, ping_pub_, footprint_pub_, marker_pub_;
  ros::Subscriber range_sub_;
  unsigned long range_fixes_ = 0;
  std::map<std::string, ros::Publisher> plan_pubs_;
  ros::Timer timer_, status_timer_, marker_timer_;

  sensor_msgs::ImageConstPtr image_;
  ros::Time image_used_;
  std::optional<CameraModel> info_camera_;
  std::deque<std::pair<ros::Time, Pose3>> uav_history_;
  FootprintExtractor extractor_;
  double stale_timeout_s_ = 2.0;
  double start_delay_s_ = 0.0;  ///< [s] sim time to wait after the first tick before starting
  ros::Time first_tick_;
  unsigned plans_published_ = 0;
  SurveyState last_state_ = SurveyState::kWaitForTeam;

  bool lockstep_ = false;
  ros::TransportHints hints_;  ///< of the subscriptions (no Nagle delay under lockstep)
  std::string hold_client_ = "mrobot", camera_client_ = "uav_camera_sim";
  double vehicle_step_s_ = 0.05;  ///< [s] the simulators' step (their states are on this grid)
  std::int64_t period_ns_ = 100000000;
  bool lockstep_started_ = false;
  ros::WallTime connected_since_;
  ros::Time next_event_;
  std::map<std::string, LockstepIo> lock_;
  ros::Subscriber hold_sub_;
  vehicle_sims::ClockHoldPublisher hold_;  // this client's hold on the sim clock
  ros::ServiceClient ping_srv_;
  ros::WallTimer wall_timer_;
  ros::Time camera_until_;  ///< the camera has published every frame due before this
  std::uint32_t camera_published_ = 0, images_received_ = 0;
  std::optional<MissionCommands> pending_;  ///< a step that waits for the camera's images
  ros::Time pending_time_;
  std::deque<ros::Time> deliveries_;  ///< delivery times of the ranges still in flight
  unsigned long range_msgs_ = 0, range_msgs_matched_ = 0;
};

}  // namespace mrobot
