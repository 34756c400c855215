#include "acoustic_channel_node.h"

#include <cmath>
#include <stdexcept>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "tracking_planner/tracking_lead.h"
#include "tracking_planner/tracking_vehicles.h"
#include "tracking_planner/trial_config.h"
#include "vehicle_sims/ros/param_tree.h"

namespace world_sims {

using tracking_planner::defaultConfigDir;
using tracking_planner::deriveSeed;
using tracking_planner::extrapolatedTruth;
using tracking_planner::kVehicleStepS;
using tracking_planner::loadTrials;
using tracking_planner::makeInformationOptimalDetectionModel;
using tracking_planner::SeedStream;
using tracking_planner::Solution;
using tracking_planner::solutionFromString;
using tracking_planner::TrackingMissionConfig;
using vehicle_sims::aspectModelFromString;
using vehicle_sims::PingOutcome;
using vehicle_sims::spreadingFromString;
using vehicle_sims::TargetTruth;
using vehicle_sims::toString;

// A flat table of parameter reads and their range checks, one line per field: long, not complex.
// NOLINTNEXTLINE(readability-function-size)
ChannelNodeConfig loadChannelNodeConfig(const ros::NodeHandle& pnh) {
  ChannelNodeConfig c;
  const vehicle_sims::ParamSource p = vehicle_sims::paramSource(pnh);
  // ~trial (with ~trials_file, ~solution): start from that trial's acoustic environment,
  // channel, ping period and (LBL) beacon positions; the parameters below still override.
  int trial = -1;
  if (p.get("trial", &trial)) {
    std::string trials_file = defaultConfigDir() + "/trials.yaml", solution = "uuv";
    p.get("trials_file", &trials_file);
    p.get("solution", &solution);
    const TrackingMissionConfig m = loadTrials(trials_file).byId(trial).forSolution(solutionFromString(solution));
    c.acoustics = m.acoustics;
    c.channel = m.channel;
    c.ping_period_s = m.ping_period_s;
    c.first_ping_s = m.first_ping_s;
    c.detection_dof = m.detection_dof;
    c.detection_prior = m.detection_prior;
    c.lead_index = m.lead_index;
    if (m.solution == Solution::kLbl) c.lbl_beacons = m.sensor_positions;
  }
  p.get("sources", &c.sources);
  if (const YAML::Node beacons = p.node("lbl_beacons")) {
    const std::string w = p.where("lbl_beacons");
    if (!beacons.IsSequence())
      vehicle_sims::configError(w, "expected a list of [x, y], got " + vehicle_sims::describeYaml(beacons));
    for (std::size_t i = 0; i < beacons.size(); ++i) {
      const std::string wi = w + "[" + std::to_string(i) + "]";
      const auto xy = vehicle_sims::valueAs<std::vector<double>>(beacons[i], wi);
      if (xy.size() != 2)
        vehicle_sims::configError(wi, "expected [x, y], got " + std::to_string(xy.size()) + " numbers");
      c.lbl_beacons.emplace_back(xy[0], xy[1]);
    }
  }
  p.get("lead_index", &c.lead_index);
  p.get("ping_period_s", &c.ping_period_s);
  p.get("first_ping_s", &c.first_ping_s);
  p.get("lockstep", &c.lockstep);
  p.get("hold_client", &c.hold_client);
  int seed = static_cast<int>(c.seed);
  p.get("seed", &seed);
  c.seed = static_cast<std::uint64_t>(seed);
  p.get("detection_dof", &c.detection_dof);
  p.get("detection_prior", &c.detection_prior);
  auto& a = c.acoustics;
  p.get("acoustics.frequency_khz", &a.frequency_khz);
  p.get("acoustics.power_w", &a.power_w);
  p.get("acoustics.temperature_c", &a.temperature_c);
  p.get("acoustics.salinity_ppt", &a.salinity_ppt);
  p.get("acoustics.ph", &a.ph);
  p.get("acoustics.depth_m", &a.depth_m);
  p.get("acoustics.noise_level_db", &a.noise_level_db);
  p.get("acoustics.transition_range_m", &a.transition_range_m);
  p.get("acoustics.broadside_ts_db", &a.target.broadside_ts_db);
  std::string spreading = toString(a.spreading), aspect;
  p.get("acoustics.spreading", &spreading);
  a.spreading = spreadingFromString(spreading);
  if (p.get("acoustics.aspect_model", &aspect)) a.target.aspect_model = aspectModelFromString(aspect);
  auto& ch = c.channel;
  p.get("channel.sound_speed_mps", &ch.sound_speed_mps);
  p.get("channel.range_sigma_m", &ch.range_sigma_m);
  p.get("channel.max_range_m", &ch.max_range_m);
  p.get("channel.comm_snr_threshold_db", &ch.comm_snr_threshold_db);
  p.get("channel.modem_latency_s", &ch.modem_latency_s);
  a.validate();
  ch.validate();
  const std::size_t n = c.lbl_beacons.empty() ? c.sources.size() : c.lbl_beacons.size();
  if (n == 0) throw std::invalid_argument("~sources (or ~lbl_beacons) must not be empty");
  if (c.lead_index < 0 || c.lead_index >= static_cast<int>(n))
    throw std::invalid_argument("~lead_index " + std::to_string(c.lead_index) + " out of range");
  if (!(c.ping_period_s > 0.0)) throw std::invalid_argument("~ping_period_s must be > 0");
  if (!std::isfinite(c.first_ping_s) || c.first_ping_s < 0.0) throw std::invalid_argument("~first_ping_s must be >= 0");
  if (c.lockstep && c.hold_client.empty()) throw std::invalid_argument("~hold_client must not be empty");
  if (seed < 0) throw std::invalid_argument("~seed must be >= 0");
  if (c.detection_dof < 1) throw std::invalid_argument("~detection_dof must be >= 1");
  if (!(c.detection_prior > 0.0 && c.detection_prior < 1.0))
    throw std::invalid_argument("~detection_prior must be in (0, 1)");
  return c;
}

AcousticChannelNode::AcousticChannelNode(ros::NodeHandle nh, const ros::NodeHandle& pnh,
                                         const ChannelNodeConfig& config)
    : config_(config),
      channel_(config.acoustics, config.channel,
               makeInformationOptimalDetectionModel(config.detection_dof, config.detection_prior)),
      rng_(deriveSeed(config.seed, SeedStream::kChannel)) {
  // Relative names, renamed by remapping: out "ranges" (what the lead's modem receives), in
  // the world's truth "<source>/ground_truth/odom" and "target/ground_truth/odom".
  pub_ = nh.advertise<mrobot_msgs::RangeMeasurement>("ranges", 50);
  if (config_.lbl_beacons.empty()) {
    sources_.resize(config_.sources.size());
    for (std::size_t i = 0; i < config_.sources.size(); ++i) {
      subs_.push_back(
          nh.subscribe<nav_msgs::Odometry>(config_.sources[i] + "/ground_truth/odom", 10,
                                           [this, i](const nav_msgs::Odometry::ConstPtr& m) { onSourceOdom(i, m); }));
    }
  } else {
    config_.sources.clear();
    for (std::size_t i = 0; i < config_.lbl_beacons.size(); ++i) {
      Pose2 p;
      p.valid = true;
      p.p = config_.lbl_beacons[i];
      sources_.push_back(p);
      config_.sources.push_back("lbl" + std::to_string(i + 1));
    }
  }
  subs_.push_back(nh.subscribe("target/ground_truth/odom", 10, &AcousticChannelNode::onTargetOdom, this));
  if (config_.lockstep) {
    hold_.advertise(nh, config_.hold_client);
    scenario_sub_ = nh.subscribe("tracking/scenario_start", 1, &AcousticChannelNode::onScenario, this);
    lockstep_timer_ = nh.createWallTimer(ros::WallDuration(0.001), &AcousticChannelNode::onLockstep, this);
  } else {
    ping_timer_ = pnh.createTimer(ros::Duration(config_.ping_period_s), &AcousticChannelNode::onPing, this);
    deliver_timer_ = pnh.createTimer(ros::Duration(0.05), &AcousticChannelNode::onDeliver, this);
  }
  ROS_INFO_STREAM("acoustic_channel_node: "
                  << sources_.size() << " sources, lead " << config_.sources[config_.lead_index] << ", NL "
                  << config_.acoustics.noise_level_db << " dB, " << toString(config_.acoustics.spreading)
                  << " spreading, ping every " << config_.ping_period_s << " s -> " << pub_.getTopic());
}

bool AcousticChannelNode::toPose(const nav_msgs::Odometry& m, Pose2& out) {
  const auto& p = m.pose.pose.position;
  const auto& q = m.pose.pose.orientation;
  const auto& v = m.twist.twist.linear;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(q.w) || !std::isfinite(q.z) || !std::isfinite(v.x) ||
      !std::isfinite(v.y))
    return false;
  out.valid = true;
  out.stamp = m.header.stamp.toSec();
  out.p = Eigen::Vector2d(p.x, p.y);
  tf2::Quaternion tq;
  tf2::fromMsg(q, tq);
  out.yaw = tf2::getYaw(tq);
  // twist is in the child (body) frame per nav_msgs/Odometry: rotate to map.
  out.v = Eigen::Vector2d(std::cos(out.yaw) * v.x - std::sin(out.yaw) * v.y,
                          std::sin(out.yaw) * v.x + std::cos(out.yaw) * v.y);
  return true;
}

void AcousticChannelNode::onSourceOdom(std::size_t i, const nav_msgs::Odometry::ConstPtr& m) {
  Pose2 p;
  if (!toPose(*m, p)) {
    ROS_WARN_THROTTLE(5.0, "acoustic_channel_node: ignoring non-finite odom of %s", config_.sources[i].c_str());
    return;
  }
  sources_[i] = p;
}

void AcousticChannelNode::onTargetOdom(const nav_msgs::Odometry::ConstPtr& m) {
  Pose2 p;
  if (!toPose(*m, p)) {
    ROS_WARN_THROTTLE(5.0, "acoustic_channel_node: ignoring non-finite target odom");
    return;
  }
  target_ = p;
}

void AcousticChannelNode::onPing(const ros::TimerEvent&) {
  if (!target_.valid) {
    ROS_WARN_THROTTLE(10.0, "acoustic_channel_node: no target odom yet, not pinging");
    return;
  }
  pingAt(ros::Time::now().toSec());
}

void AcousticChannelNode::onScenario(const std_msgs::Time::ConstPtr& m) {
  if (t0_ >= 0.0) return;
  t0_ = m->data.toSec();
  next_ping_ = t0_ + config_.first_ping_s;
}

void AcousticChannelNode::publishHold(const ros::Time& until) { hold_.hold(until, published_); }

bool AcousticChannelNode::statesAt(const ros::Time& t) const {
  const std::int64_t step_ns = static_cast<std::int64_t>(std::llround(kVehicleStepS * 1e9));
  const std::int64_t grid_ns = static_cast<std::int64_t>(t.toNSec()) / step_ns * step_ns;  // the step at or before t
  const double grid = static_cast<double>(grid_ns) * 1e-9;
  auto ok = [grid](const Pose2& p) { return p.valid && p.stamp >= grid - 1e-6; };
  if (!ok(target_)) return false;
  if (config_.lbl_beacons.empty())
    for (const auto& s : sources_)
      if (!ok(s)) return false;
  return true;
}

void AcousticChannelNode::onLockstep(const ros::WallTimerEvent&) {
  const ros::Time now = ros::Time::now();
  if (now.isZero()) return;
  if (t0_ < 0.0) {  // hold the clock until the scenario has started (nothing may be missed)
    publishHold(ros::Time(0, 1));
    return;
  }
  const double t = now.toSec();
  deliverUpTo(t);
  if (t >= next_ping_ - 1e-9) {
    if (!statesAt(ros::Time(next_ping_))) return;  // the vehicles have not stepped to the ping yet
    pingAt(next_ping_);
    next_ping_ += config_.ping_period_s;
    deliverUpTo(t);  // the lead's own report may be due at once
  }
  double until = next_ping_;
  if (!pending_.empty()) until = std::min(until, pending_.begin()->first);
  publishHold(ros::Time(until));
}

void AcousticChannelNode::deliverUpTo(double t) {
  while (!pending_.empty() && pending_.begin()->first <= t + 1e-9) {
    pub_.publish(pending_.begin()->second);
    ++published_;
    pending_.erase(pending_.begin());
  }
}

void AcousticChannelNode::pingAt(double now) {
  const Pose2 tgt = target_;
  // constant-velocity extrapolation of the latest true target state (as the batch world)
  const TargetTruth truth = extrapolatedTruth(tgt.p, tgt.v, tgt.yaw, tgt.stamp);
  const Pose2& lead = sources_[config_.lead_index];
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    if (!sources_[i].valid || !lead.valid) continue;
    try {
      const bool is_lead = static_cast<int>(i) == config_.lead_index;
      const PingOutcome o = channel_.ping(static_cast<int>(i), sources_[i].p, now, truth, lead.p, is_lead, rng_);
      if (!o.delivered) continue;  // relay below the one-way SNR threshold: lost
      mrobot_msgs::RangeMeasurement msg;
      msg.header.stamp = ros::Time(o.delivered_time_s);
      msg.header.frame_id = "map";
      msg.source = config_.sources[i];
      msg.receiver = config_.sources[config_.lead_index];
      msg.ping_time = ros::Time(o.ping_time_s);
      msg.reply_time = ros::Time(o.reply_time_s);
      msg.source_position.x = o.source_position.x();
      msg.source_position.y = o.source_position.y();
      msg.detected = o.detected;
      msg.false_alarm = o.false_alarm;
      msg.range_m = o.detected ? o.range_m : 0.0;
      msg.sigma_m = config_.channel.range_sigma_m;
      msg.snr_db = o.snr_db;
      pending_.emplace(o.delivered_time_s, msg);
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM("acoustic_channel_node: ping of " << config_.sources[i] << " failed: " << e.what());
    }
  }
}

void AcousticChannelNode::onDeliver(const ros::TimerEvent&) { deliverUpTo(ros::Time::now().toSec()); }

}  // namespace world_sims
