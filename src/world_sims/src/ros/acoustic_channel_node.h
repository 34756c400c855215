#pragma once
// ROS glue of the simulated acoustic channel (private header of acoustic_channel_node).
#include "vehicle_sims/ros/clock_hold.h"
#include <mrobot_msgs/ClockHold.h>
#include <mrobot_msgs/RangeMeasurement.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Time.h>

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tracking_planner/world_acoustics.h"

namespace world_sims {

using vehicle_sims::AcousticChannel;
using vehicle_sims::AcousticConfig;
using vehicle_sims::ChannelConfig;

/** Config of the node, loaded from the private namespace (see loadChannelNodeConfig). */
struct ChannelNodeConfig {
  std::vector<std::string> sources{"uuv1", "uuv2", "uuv3"};  ///< pinging vehicles (odom topics)
  std::vector<Eigen::Vector2d> lbl_beacons;                  ///< if non-empty: stationary beacons lbl1..n instead
  int lead_index = 0;                                        ///< receiver (UUV 1)
  double ping_period_s = 10.0;
  /** Lockstep (with sim_clock_node's barrier): ping at scenario start + first_ping_s + k period
   *  from the vehicles' states at that sim time, deliver at the exact delivery times, and hold
   *  the clock (client hold_client) until each is done. */
  bool lockstep = false;
  double first_ping_s = 1.0;
  std::string hold_client = "acoustic_channel";
  std::uint64_t seed = 1;  ///< mission seed; the channel draws from deriveSeed(seed, kChannel)
  int detection_dof = 4;
  double detection_prior = 0.5;
  AcousticConfig acoustics;
  ChannelConfig channel;
};

/**
 * Reads ~sources, ~lbl_beacons ([[x, y], ...]), ~lead_index,
 * ~ping_period_s, ~first_ping_s, ~lockstep, ~hold_client,
 * ~seed, ~detection_dof, ~detection_prior,
 * ~acoustics/{frequency_khz, power_w, temperature_c, salinity_ppt, ph, depth_m, noise_level_db,
 * spreading, transition_range_m, broadside_ts_db, aspect_model},
 * ~channel/{sound_speed_mps, range_sigma_m, max_range_m, comm_snr_threshold_db, modem_latency_s}
 * starting from the struct defaults; validates.
 * @throws std::invalid_argument naming the bad parameter.
 */
ChannelNodeConfig loadChannelNodeConfig(const ros::NodeHandle& pnh);

class AcousticChannelNode {
 public:
  AcousticChannelNode(ros::NodeHandle nh, const ros::NodeHandle& pnh, const ChannelNodeConfig& config);

 private:
  struct Pose2 {
    bool valid = false;
    double stamp = 0.0;
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    Eigen::Vector2d v = Eigen::Vector2d::Zero();
    double yaw = 0.0;
  };
  static bool toPose(const nav_msgs::Odometry& m, Pose2& out);
  void onSourceOdom(std::size_t i, const nav_msgs::Odometry::ConstPtr& m);
  void onTargetOdom(const nav_msgs::Odometry::ConstPtr& m);
  void onPing(const ros::TimerEvent&);
  void onDeliver(const ros::TimerEvent&);
  void onScenario(const std_msgs::Time::ConstPtr& m);
  void onLockstep(const ros::WallTimerEvent&);
  void pingAt(double t);
  void deliverUpTo(double t);
  void publishHold(const ros::Time& until);
  /** True when every source's and the target's latest state is at the vehicle step <= t. */
  bool statesAt(const ros::Time& t) const;

  ChannelNodeConfig config_;
  AcousticChannel channel_;
  std::mt19937_64 rng_;
  ros::Publisher pub_;
  std::vector<ros::Subscriber> subs_;
  ros::Timer ping_timer_, deliver_timer_;
  ros::WallTimer lockstep_timer_;
  vehicle_sims::ClockHoldPublisher hold_;  // this client's hold on the sim clock
  ros::Subscriber scenario_sub_;
  double t0_ = -1.0;        ///< [s] scenario start (lockstep)
  double next_ping_ = 0.0;  ///< [s] absolute time of the next ping (lockstep)
  std::uint32_t published_ = 0;
  std::vector<Pose2> sources_;
  Pose2 target_;
  std::multimap<double, mrobot_msgs::RangeMeasurement> pending_;  // by delivery time
};

}  // namespace world_sims
