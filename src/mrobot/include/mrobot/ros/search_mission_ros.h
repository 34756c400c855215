#pragma once
/**
 * @file search_mission_ros.h
 * ROS layer of the underwater search mission (thesis ch. 4, Fig. 4.7): plans a segment with
 * search_planner::SearchMission, sends it to the UUV as a waypoint list of cell centres,
 * feeds the detection outcomes of each look (mrobot_msgs/CellDetection from the ROC or
 * camera sensor node) back into the engine, replans at the segment ends, and publishes the
 * belief and payout grids, the plan and the mission status. Callbacks store; a sim-time
 * timer does the work.
 *
 * ~lockstep (bool, default false): the node is a client of the sim clock's barrier
 * (mrobot_msgs/ClockHold on sim_clock/hold, client name ~hold_client, default "mrobot"). It
 * works at sim times k * ~timer_period_s and lets the clock run only to the next one, so a plan
 * that takes wall time to compute (a replan, the first plan) is sent at the same sim time at
 * any clock rate, and no sim time passes while it is computed: the rate is a ceiling.
 * The first plan waits (state WAIT_FOR_VEHICLE) for the vehicle's odometry and for a
 * publisher on search/detections, so that no look is reported before the link is up.
 */
#include "vehicle_sims/ros/clock_hold.h"
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <mrobot_msgs/CellDetection.h>
#include <mrobot_msgs/ClockHold.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "mrobot/ros/mission_ros.h"
#include "mrobot/ros/search_params.h"

namespace mrobot {

class SearchMissionRos : public MissionRos {
 public:
  /** Never throws on bad parameters: logs ROS_ERROR, publishes state FAULT and stays idle. */
  SearchMissionRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  std::string name() const override { return "search"; }
  std::vector<std::string> vehicles() const override { return {params_.vehicle}; }

 private:
  void onDetection(const mrobot_msgs::CellDetection::ConstPtr& msg);
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  void onTimer(const ros::TimerEvent&);
  void tick();  // the work of one timer period (both modes)
  void onLockstep(const ros::WallTimerEvent&);
  void publishHold(const ros::Time& until);
  /** The segment's waypoints from plan position `from` on (0: the whole segment). */
  void publishPlan(const ros::Time& now, std::size_t from = 0);
  void stopVehicles() override;
  void resumeVehicles() override;
  void publishStatusNow() override;
  void publishGrids(const ros::Time& now);
  void publishStatus(const ros::Time& now, const std::string& state, const std::string& message);

  ros::NodeHandle nh_, pnh_;
  SearchParams params_;
  std::unique_ptr<search_planner::SearchMission> mission_;
  std::string fault_;
  ros::Subscriber detection_sub_, odom_sub_;
  ros::Publisher waypoints_pub_, belief_pub_, payout_pub_, plan_pub_, status_pub_;
  ros::Timer timer_;
  // lockstep
  bool lockstep_ = false;
  std::string hold_client_ = "mrobot";
  vehicle_sims::ClockHoldPublisher hold_;  // this client's hold on the sim clock
  ros::WallTimer lockstep_timer_;
  ros::Duration period_;
  ros::Time next_tick_;  // sim time of the next tick (zero: not started)

  std::mutex mutex_;  // guards the fields below (callbacks store, the timer consumes)
  struct PendingDetection {
    mrobot_msgs::CellDetection msg;
    bool reached;  // the cell was marked in entered_ when the detection arrived
  };
  std::deque<PendingDetection> pending_;
  /** False (counted in rejected_, logged) for a detection from another vehicle, off the grid,
   *  after the mission, or for a cell the vehicle has not reached. */
  bool detectionAcceptable(const PendingDetection& pd, int current_cell);
  /** Adds the acceptable detections of a batch to the mission; true if any was added. */
  bool applyDetections(const std::deque<PendingDetection>& batch, int current_cell, const ros::Time& now);
  /** Plans the next segment and publishes it; true if a plan was made (state_ FAILED if not). */
  bool planNextSegment(const ros::Time& now);
  bool have_odom_ = false;
  /** Per cell, from the vehicle's position estimate: kReached once it has been inside the cell
   *  since its last accepted look there; kLookedInside after a look while it is still inside
   *  (a further look there is possible until it leaves, then kNotReached). A detection is
   *  accepted only for the next planned cell and only when the cell was reached at its
   *  arrival: a look at a cell the vehicle has not reached is rejected and counted. */
  enum Reach : char { kNotReached = 0, kReached = 1, kLookedInside = 2 };
  std::vector<char> entered_;
  int current_cell_ = -1;               // cell of the latest position estimate (-1: outside the grid)
  double last_x_ = 0.0, last_y_ = 0.0;  // [m] the latest position estimate
  bool have_last_ = false;

  int plans_sent_ = 0;
  bool resend_ = false;  ///< resumed after a pause: hand the rest of the segment over again
  int rejected_ = 0;
  double progress_timeout_s_ = 600.0;  // [s] sim time without an accepted look -> FAULT
  ros::Time last_progress_;
  std::string state_ = "WAIT_FOR_VEHICLE";
};

}  // namespace mrobot
