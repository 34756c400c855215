// survey_range_channel_node: the world's side of the survey's CNA ranging. mrobot asks for a
// ping on survey/cna_ping (std_msgs/Header, stamp = ping time); this node reads the true
// USV and UUV positions (usv/ground_truth/odom, uuv/ground_truth/odom), draws the outcome with
// vehicle_sims::SurveyRangeChannel (dropouts, travel time, modem latency) and, when the range
// arrives, publishes it on uuv/range_fix for the UUV's navigation filter (and mrobot's error
// model). Private parameters: seed, range_channel/{model, acoustic_range_m, range_sigma_m,
// sound_speed_mps, modem_latency_s, comm_snr_threshold_db}, range_channel/acoustics/{...}
// (defaults: cna/acoustic_range_m and range_sigma_m of the survey config).
// Exits 1 with a ROS_ERROR naming the parameter on a bad configuration.
//
// ~lockstep (true with vehicle_sims' lockstep barrier): pings come by the service
// /survey/range_ping (mrobot_msgs/RangePing, answered once both vehicles have stepped to the
// ping time, with the delivery time so that the caller can hold the clock there), and each
// range is handed to the UUV simulator by its service /uuv/apply_range_fix once the UUV has
// stepped to the delivery time, then published on /uuv/range_fix as without lockstep. The
// clock does not pass a delivery before it is done: the mission holds it there until the
// range has arrived. ~vehicle_step_s: the simulators' step (their poses are on this grid).
#include <deque>
#include <memory>
#include <stdexcept>

#include <cmath>
#include <cstdint>

#include <mrobot_msgs/ApplyRangeFix.h>
#include <mrobot_msgs/RangeMeasurement.h>
#include <mrobot_msgs/RangePing.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>

#include "tracking_planner/world_acoustics.h"
#include "vehicle_sims/ros/param_tree.h"
#include "vehicle_sims/survey_range_channel.h"
#include <vehicle_sims/process_lifetime.h>
#include <vehicle_sims/master_watch.h>

namespace {

vehicle_sims::SurveyRangeChannelConfig loadConfig(const vehicle_sims::ParamSource& p) {
  // The survey's own keys first (same defaults as mrobot's batch loader), range_channel/* over them.
  double acoustic_range_m = vehicle_sims::SurveyRangeChannelConfig{}.acoustic_range_m;
  p.get("cna.acoustic_range_m", &acoustic_range_m);
  return vehicle_sims::loadSurveyRangeChannelConfig(p, acoustic_range_m);
}

class SurveyRangeChannelRos {
 public:
  SurveyRangeChannelRos(ros::NodeHandle nh, const vehicle_sims::SurveyRangeChannelConfig& cfg, std::uint64_t seed,
                        bool lockstep, double vehicle_step_s)
      : channel_(cfg, seed,
                 cfg.model == "acoustic" ? tracking_planner::makeInformationOptimalDetectionModel() : nullptr),
        lockstep_(lockstep),
        vehicle_step_ns_(std::llround(vehicle_step_s * 1e9)) {
    const ros::TransportHints hints = lockstep_ ? ros::TransportHints().tcpNoDelay() : ros::TransportHints();
    // relative names (remap to rename): the world's truth of both vehicles
    usv_sub_ = nh.subscribe<nav_msgs::Odometry>(
        "usv/ground_truth/odom", 10, [this](const nav_msgs::OdometryConstPtr& m) { usv_ = m; }, ros::VoidConstPtr(),
        hints);
    uuv_sub_ = nh.subscribe<nav_msgs::Odometry>(
        "uuv/ground_truth/odom", 10,
        [this](const nav_msgs::OdometryConstPtr& m) {
          uuv_ = m;
          if (lockstep_) deliverLockstep();  // a range waiting for this state goes out at once
        },
        ros::VoidConstPtr(), hints);
    fix_pub_ = nh.advertise<mrobot_msgs::RangeMeasurement>("uuv/range_fix", 10);
    if (lockstep_) {
      ping_srv_ = nh.advertiseService("survey/range_ping", &SurveyRangeChannelRos::onPingSrv, this);
      uuv_fix_ = nh.serviceClient<mrobot_msgs::ApplyRangeFix>("uuv/apply_range_fix");
      wall_timer_ =
          nh.createWallTimer(ros::WallDuration(0.001), [this](const ros::WallTimerEvent&) { deliverLockstep(); });
    } else {
      ping_sub_ = nh.subscribe("survey/cna_ping", 10, &SurveyRangeChannelRos::onPing, this);
      timer_ = nh.createTimer(ros::Duration(0.05), &SurveyRangeChannelRos::onTimer, this);
    }
  }

 private:
  static Eigen::Vector3d pos(const nav_msgs::Odometry& m) {
    return {m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z};
  }
  void onPing(const std_msgs::Header::ConstPtr& h) {
    if (!usv_ || !uuv_) {
      ROS_WARN_THROTTLE(5.0, "survey_range_channel: ping before both vehicle poses are known; dropped");
      return;
    }
    const ros::Time t = h->stamp.isZero() ? ros::Time::now() : h->stamp;
    const auto d = channel_.ping(t.toSec(), pos(*usv_), pos(*uuv_));
    if (d)
      pending_.push_back(*d);
    else
      ++dropped_;
  }
  /** The last step of the simulators' grid at or before t. */
  ros::Time grid(const ros::Time& t) const {
    ros::Time g;
    g.fromNSec(t.toNSec() / static_cast<std::uint64_t>(vehicle_step_ns_) *
               static_cast<std::uint64_t>(vehicle_step_ns_));
    return g;
  }
  bool onPingSrv(mrobot_msgs::RangePing::Request& req, mrobot_msgs::RangePing::Response& res) {
    const ros::Time t = req.header.stamp;
    if (!usv_ || !uuv_ || usv_->header.stamp < grid(t) || uuv_->header.stamp < grid(t)) {
      res.ready = false;
      res.message = "the USV and UUV states at the ping time have not arrived yet";
      return true;
    }
    res.ready = true;
    const auto d = channel_.ping(t.toSec(), pos(*usv_), pos(*uuv_));
    res.delivered = d.has_value();
    if (d) {
      res.deliver_time = ros::Time(d->deliver_time_s);
      pending_.push_back(*d);
    } else {
      ++dropped_;
    }
    return true;
  }
  void deliverLockstep() {
    const ros::Time now = ros::Time::now();
    if (now.isZero()) return;
    while (!pending_.empty() && ros::Time(pending_.front().deliver_time_s) <= now) {
      if (!uuv_ || uuv_->header.stamp < grid(ros::Time(pending_.front().deliver_time_s))) return;  // UUV not there yet
      const mrobot_msgs::RangeMeasurement m = toMsg(pending_.front());
      mrobot_msgs::ApplyRangeFix srv;
      srv.request.fix = m;
      if (!uuv_fix_.call(srv) || !srv.response.accepted)
        ROS_WARN_STREAM("survey_range_channel: the UUV did not take the range delivered at "
                        << m.header.stamp.toSec() << " s: " << srv.response.message);
      fix_pub_.publish(m);  // for the mission (which holds the clock until it has it) and the record
      pending_.pop_front();
    }
  }
  static mrobot_msgs::RangeMeasurement toMsg(const vehicle_sims::RangeDelivery& d) {
    mrobot_msgs::RangeMeasurement m;
    m.header.stamp = ros::Time(d.deliver_time_s);
    m.header.frame_id = "map";
    m.source = "usv";
    m.receiver = "uuv";
    m.ping_time = ros::Time(d.ping_time_s);
    m.reply_time = m.header.stamp;
    m.source_position.x = d.source_position.x();
    m.source_position.y = d.source_position.y();
    m.source_position.z = d.source_position.z();
    m.detected = true;
    m.false_alarm = false;
    m.range_m = d.range_m;
    m.sigma_m = d.sigma_m;
    return m;
  }
  void onTimer(const ros::TimerEvent&) {
    const double now = ros::Time::now().toSec();
    while (!pending_.empty() && pending_.front().deliver_time_s <= now + 1e-9) {
      fix_pub_.publish(toMsg(pending_.front()));
      pending_.pop_front();
    }
  }

  vehicle_sims::SurveyRangeChannel channel_;
  bool lockstep_ = false;
  std::int64_t vehicle_step_ns_ = 50000000;
  ros::Subscriber usv_sub_, uuv_sub_, ping_sub_;
  ros::Publisher fix_pub_;
  ros::Timer timer_;
  ros::ServiceServer ping_srv_;
  ros::ServiceClient uuv_fix_;
  ros::WallTimer wall_timer_;
  nav_msgs::OdometryConstPtr usv_, uuv_;
  std::deque<vehicle_sims::RangeDelivery> pending_;  // deliver times are increasing (fixed latency)
  unsigned long dropped_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();  // roslaunch killed (even -9): this node shuts down too
  vehicle_sims::watchMaster();    // a restarted master: this node registers again
  ros::init(argc, argv, "survey_range_channel");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<SurveyRangeChannelRos> node;
  try {
    const vehicle_sims::ParamSource p = vehicle_sims::paramSource(pnh);
    int seed = 1;
    p.get("seed", &seed);
    bool lockstep = false;
    double vehicle_step_s = 0.05;
    p.get("lockstep", &lockstep);
    p.get("vehicle_step_s", &vehicle_step_s);
    if (!(vehicle_step_s > 0.0))
      vehicle_sims::configError(p.where("vehicle_step_s"), "must be > 0 (got " + std::to_string(vehicle_step_s) + ")");
    node = std::make_unique<SurveyRangeChannelRos>(nh, loadConfig(p), static_cast<std::uint64_t>(seed), lockstep,
                                                   vehicle_step_s);
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("survey_range_channel_node: invalid configuration: " << e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
