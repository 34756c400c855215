#include "mrobot/ros/tracking_mission_ros.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include <geometry_msgs/PoseArray.h>
#include <mrobot_msgs/MissionStatus.h>
#include <mrobot_msgs/TargetEstimate.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <visualization_msgs/MarkerArray.h>

#include "mrobot/ros/conversions.h"
#include "tracking_planner/detection_model.h"
#include "tracking_planner/multi_qlearning_policy.h"
#include "tracking_planner/world.h"

namespace mrobot {
namespace {

geometry_msgs::Point point(const Eigen::Vector2d& p, double z = 0.0) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = z;
  return q;
}

}  // namespace

TrackingMissionRos::TrackingMissionRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  std::string status_topic = "/mrobot/status";
  pnh_.param("status_topic", status_topic, status_topic);
  pnh_.param("out_ns", out_ns_, out_ns_);
  status_pub_ = nh_.advertise<mrobot_msgs::MissionStatus>(status_topic, 10, true);
  estimate_pub_ = nh_.advertise<mrobot_msgs::TargetEstimate>(out_ns_ + "/estimate", 10);
  particles_pub_ = nh_.advertise<geometry_msgs::PoseArray>(out_ns_ + "/particles", 2);
  payout_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>(out_ns_ + "/payout", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>(out_ns_ + "/markers", 2, true);
  path_pub_ = nh_.advertise<nav_msgs::Path>(out_ns_ + "/estimate_path", 1, true);
  try {
    configure();
  } catch (const std::exception& e) {
    fault_ = e.what();
    ROS_ERROR_STREAM("mrobot tracking: rejected configuration: " << fault_);
  }
  double period_s = 1.0;
  pnh_.param("timer_period_s", period_s, period_s);
  if (!(period_s > 0.0)) period_s = 1.0;
  timer_ = nh_.createTimer(ros::Duration(period_s), &TrackingMissionRos::onTimer, this);
}

void TrackingMissionRos::configure() {
  std::string trials_file = tracking_planner::defaultConfigDir() + "/trials.yaml";
  pnh_.param("trials_file", trials_file, trials_file);
  int trial = -1;
  if (!pnh_.getParam("trial", trial)) throw std::invalid_argument(pnh_.resolveName("trial") + " is required");
  std::string solution = "uuv";
  pnh_.param("solution", solution, solution);
  int seed = 1;
  pnh_.param("seed", seed, seed);
  if (seed < 0) throw std::invalid_argument(pnh_.resolveName("seed") + " must be >= 0");
  seed_ = static_cast<std::uint64_t>(seed);
  const tracking_planner::TrialSet set = tracking_planner::loadTrials(trials_file);
  config_ = set.byId(trial).forSolution(tracking_planner::solutionFromString(solution));
  config_.validate();

  double max_duration_s = 0.0;
  pnh_.param("max_duration_s", max_duration_s, max_duration_s);
  if (!std::isfinite(max_duration_s) || max_duration_s < 0.0)
    throw std::invalid_argument(pnh_.resolveName("max_duration_s") + " must be >= 0 (0 = the trial's)");
  const tracking_planner::ScriptedTarget target(config_.trajectory, config_.target_speed_mps);
  duration_s_ = std::min(target.endTime(), config_.max_duration_s);
  if (max_duration_s > 0.0) duration_s_ = std::min(duration_s_, max_duration_s);
  pnh_.param("wait_for_scenario", wait_for_scenario_, wait_for_scenario_);
  pnh_.param("particles_published", particles_published_, particles_published_);

  // derived RNG streams, as in the batch engine: tracker and policy never share a generator
  std::seed_seq tracker_seq{seed_, std::uint64_t{0x7ac4}};
  std::seed_seq policy_seq{seed_, std::uint64_t{0x9011}};
  std::uint64_t tracker_seed = 0, policy_seed = 0;
  {
    std::mt19937_64 a(tracker_seq), b(policy_seq);
    tracker_seed = a();
    policy_seed = b();
  }
  tracker_ = std::make_unique<tracking_planner::TargetTracker>(config_.tracker, tracker_seed);
  channel_ = std::make_unique<tracking_planner::AcousticChannel>(
      config_.acoustics, config_.channel,
      tracking_planner::makeInformationOptimalDetectionModel(config_.detection_dof, config_.detection_prior));
  mobile_ = config_.solution == tracking_planner::Solution::kUuv && config_.uuv_speed_mps > 0.0;
  policy_ = tracking_planner::makePolicy(mobile_ ? config_.policy : "stationary", config_);
  policy_->reset(policy_seed);
  policy_rng_.seed(policy_seed);

  std::vector<std::string> names;
  if (config_.solution == tracking_planner::Solution::kUuv) {
    names = {"uuv1", "uuv2", "uuv3"};
    pnh_.param("team", names, names);
  } else {
    for (std::size_t i = 0; i < config_.sensor_positions.size(); ++i) names.push_back("lbl" + std::to_string(i + 1));
  }
  if (names.size() != config_.sensor_positions.size())
    throw std::invalid_argument(pnh_.resolveName("team") + " names " + std::to_string(names.size()) +
                                " vehicles, the trial has " + std::to_string(config_.sensor_positions.size()));
  team_.resize(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    Member& m = team_[i];
    m.name = names[i];
    if (config_.solution == tracking_planner::Solution::kUuv) {
      m.sub = nh_.subscribe<nav_msgs::Odometry>("/" + m.name + "/odom_estimate", 10,
                                                [this, i](const nav_msgs::Odometry::ConstPtr& o) { onMemberOdom(i, o); });
      if (mobile_) m.wp_pub = nh_.advertise<mrobot_msgs::WaypointList>("/" + m.name + "/waypoints", 1, true);
    } else {
      m.p = config_.sensor_positions[i];  // fixed, surveyed beacons
      m.valid = true;
    }
  }
  std::string ranges_topic = "/" + team_.front().name + "/ranges";
  pnh_.param("ranges_topic", ranges_topic, ranges_topic);
  std::string truth_topic = "/target/odom";
  pnh_.param("truth_topic", truth_topic, truth_topic);
  range_sub_ = nh_.subscribe(ranges_topic, 100, &TrackingMissionRos::onRange, this);
  if (!truth_topic.empty()) truth_sub_ = nh_.subscribe(truth_topic, 10, &TrackingMissionRos::onTruth, this);
  scenario_sub_ = nh_.subscribe("/tracking/scenario_start", 1, &TrackingMissionRos::onScenario, this);
  ROS_INFO_STREAM("mrobot tracking: trial " << config_.trial_id << " (" << config_.description << "), solution "
                                            << solution << ", policy " << policy_->name() << ", seed " << seed_
                                            << ", duration " << duration_s_ << " s");
}

void TrackingMissionRos::onRange(const mrobot_msgs::RangeMeasurement::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.push_back(*m);
}

void TrackingMissionRos::onMemberOdom(std::size_t i, const nav_msgs::Odometry::ConstPtr& m) {
  const auto& p = m->pose.pose.position;
  const auto& q = m->pose.pose.orientation;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
    ROS_WARN_STREAM_THROTTLE(5.0, "mrobot tracking: ignoring non-finite odometry of " << team_[i].name);
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  team_[i].p = Eigen::Vector2d(p.x, p.y);
  team_[i].yaw = 2.0 * std::atan2(q.z, q.w);
  team_[i].valid = true;
}

void TrackingMissionRos::onTruth(const nav_msgs::Odometry::ConstPtr& m) {
  const auto& p = m->pose.pose.position;
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  truth_ = Eigen::Vector2d(p.x, p.y);
}

void TrackingMissionRos::onScenario(const std_msgs::Time::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  scenario_start_ = m->data.toSec();
}

void TrackingMissionRos::onTimer(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  if (!tracker_) {
    publishStatus(now, "FAULT", "configuration rejected: " + fault_);
    return;
  }
  std::deque<mrobot_msgs::RangeMeasurement> batch;
  bool team_ready = true;
  double scenario_start;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(pending_);
    for (const auto& m : team_) team_ready = team_ready && m.valid;
    scenario_start = scenario_start_;
  }
  if (t0_ < 0.0) {
    const bool scenario_ok = !wait_for_scenario_ || scenario_start >= 0.0;
    if (!team_ready || !scenario_ok) {
      publishStatus(now, state_, team_ready ? "waiting for /tracking/scenario_start" : "waiting for the team's odometry");
      return;
    }
    t0_ = wait_for_scenario_ ? std::max(scenario_start, 0.0) : now.toSec();
    tracker_->reset(0.0);
    state_ = "TRACKING";
  }
  const double t = now.toSec() - t0_;
  for (const auto& r : batch) {
    const double ping_t = r.ping_time.toSec() - t0_;
    if (ping_t < 0.0) {
      ++stale_reports_;  // pinged before the mission started
      continue;
    }
    int source = -1;
    for (std::size_t i = 0; i < team_.size(); ++i)
      if (team_[i].name == r.source) source = static_cast<int>(i);
    const bool finite = std::isfinite(r.range_m) && std::isfinite(r.source_position.x) && std::isfinite(r.source_position.y);
    if (source < 0 || !finite || (r.detected && r.range_m < 0.0)) {
      ++rejected_reports_;
      ROS_WARN_STREAM_THROTTLE(5.0, "mrobot tracking: rejecting a range report from '" << r.source
                                                                                       << "' (unknown source or bad value)");
      continue;
    }
    auto it = cycles_.find(r.ping_time.toNSec());
    if (it == cycles_.end()) it = cycles_.emplace(r.ping_time.toNSec(), static_cast<int>(cycles_.size())).first;
    tracking_planner::RangeReport rep;
    rep.cycle = it->second;
    rep.source = source;
    rep.source_position = Eigen::Vector2d(r.source_position.x, r.source_position.y);
    rep.ping_time_s = ping_t;
    rep.reply_time_s = r.reply_time.toSec() - t0_;
    rep.delivered_time_s = std::max(ping_t, r.header.stamp.toSec() - t0_);
    rep.detected = r.detected;
    rep.range_m = r.range_m;
    rep.sigma_m = r.sigma_m > 0.0 ? r.sigma_m : config_.channel.range_sigma_m;
    tracker_->addReport(rep);
  }
  try {
    tracker_->advanceTo(std::max(t, tracker_->filter().time()));
  } catch (const std::exception& e) {
    ROS_WARN_STREAM_THROTTLE(5.0, "mrobot tracking: tracker update failed: " << e.what());
  }
  if (mobile_ && t >= next_plan_ && t < duration_s_) {
    next_plan_ = t + config_.planning_period_s;
    plan(t);
  }
  // error against the truth each second of mission time (evaluation only, as the thesis)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    while (truth_ && t >= next_error_sample_ && next_error_sample_ <= duration_s_) {
      const double e = (tracker_->state().position - *truth_).norm();
      sq_error_sum_ += e * e;
      ++error_samples_;
      next_error_sample_ += config_.sample_period_s;
    }
  }
  if (t >= duration_s_) state_ = "COMPLETE";
  publishOutputs(now, t);
  publishStatus(now, state_, "");
}

void TrackingMissionRos::plan(double t) {
  tracking_planner::PlanningContext ctx;
  ctx.t_s = t;
  ctx.target = tracker_->state();
  ctx.filter = &tracker_->filter();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& m : team_) {
      ctx.uuv_positions.push_back(m.p);
      ctx.uuv_headings_rad.push_back(m.yaw);
    }
  }
  ctx.uuv_speed_mps = config_.uuv_speed_mps;
  ctx.channel = channel_.get();
  ctx.boundary = &config_.boundary;
  ctx.rng = &policy_rng_;
  std::optional<tracking_planner::TeamPlan> p;
  try {
    p = policy_->plan(ctx);
  } catch (const std::exception& e) {
    ROS_WARN_STREAM_THROTTLE(5.0, "mrobot tracking: planning failed, keeping the current plan: " << e.what());
    return;
  }
  if (!p) return;
  ++plans_;
  const ros::Time now = ros::Time::now();
  for (std::size_t i = 0; i < team_.size() && i < p->waypoints.size(); ++i) {
    mrobot_msgs::WaypointList list;
    list.header.stamp = now;
    list.header.frame_id = "map";
    list.vehicle = team_[i].name;
    unsigned k = 0;
    for (const auto& w : p->waypoints[i]) {
      mrobot_msgs::Waypoint wp;
      wp.header = list.header;
      wp.vehicle = team_[i].name;
      wp.index = k++;
      wp.position = point(w, -config_.acoustics.depth_m);
      wp.acceptance_radius_m = config_.waypoint_acceptance_m;
      wp.speed_mps = config_.uuv_speed_mps;
      list.waypoints.push_back(wp);
    }
    team_[i].wp_pub.publish(list);
  }
  const auto* q = dynamic_cast<const tracking_planner::MultiQLearningPolicy*>(policy_.get());
  const tracking_planner::TrackingPlan* last = q ? q->lastPlan() : nullptr;
  if (last && !last->payout_maps.empty()) {
    const auto& map = last->payout_maps.back();  // level L_N, where the goals are chosen
    nav_msgs::OccupancyGrid g;
    g.header.stamp = now;
    g.header.frame_id = "map";
    g.info.map_load_time = now;
    g.info.resolution = static_cast<float>(map.grid.cell_size_m);
    g.info.width = static_cast<unsigned>(map.grid.nx);
    g.info.height = static_cast<unsigned>(map.grid.ny);
    g.info.origin.position = point(map.grid.origin_m);
    g.info.origin.orientation.w = 1.0;
    const double mx = map.maxPayout();
    g.data.resize(map.payout_bits.size());
    for (std::size_t c = 0; c < map.payout_bits.size(); ++c)
      g.data[c] = static_cast<std::int8_t>(mx > 0.0 ? std::lround(100.0 * map.payout_bits[c] / mx) : 0);
    payout_pub_.publish(g);
  }
  ROS_INFO_STREAM("mrobot tracking: plan " << plans_ << " at t = " << t << " s ("
                                           << (q ? q->lastDecision() : std::string("policy")) << ")");
}

void TrackingMissionRos::publishOutputs(const ros::Time& now, double t) {
  const tracking_planner::TrackerState s = tracker_->state();
  mrobot_msgs::TargetEstimate e;
  e.header.stamp = now;
  e.header.frame_id = "map";
  e.position = point(s.position);
  e.velocity.x = s.velocity.x();
  e.velocity.y = s.velocity.y();
  e.speed_mps = s.speed_mps;
  e.heading_rad = s.heading_rad;
  e.covariance.fill(0.0);
  e.covariance[0] = s.position_covariance(0, 0);
  e.covariance[1] = s.position_covariance(0, 1);
  e.covariance[4] = s.position_covariance(1, 0);
  e.covariance[5] = s.position_covariance(1, 1);
  const double vv = std::pow(config_.tracker.filter.velocity_sigma_mps, 2);
  e.covariance[10] = vv;
  e.covariance[15] = vv;
  e.num_measurements = static_cast<unsigned>(s.num_updates);
  if (s.initialized) estimate_pub_.publish(e);

  const auto& particles = tracker_->filter().particles();
  if (!particles.empty() && particles_published_ > 0) {
    geometry_msgs::PoseArray pa;
    pa.header = e.header;
    const std::size_t stride = std::max<std::size_t>(1, particles.size() / static_cast<std::size_t>(particles_published_));
    for (std::size_t i = 0; i < particles.size(); i += stride) {
      geometry_msgs::Pose p;
      p.position = point(particles[i]);
      p.orientation.z = std::sin(0.5 * s.heading_rad);
      p.orientation.w = std::cos(0.5 * s.heading_rad);
      pa.poses.push_back(p);
    }
    particles_pub_.publish(pa);
  }
  if (s.initialized && (estimate_path_.empty() || t - estimate_path_.back().first >= 5.0)) {
    estimate_path_.emplace_back(t, s.position);
    nav_msgs::Path path;
    path.header = e.header;
    for (const auto& [tt, p] : estimate_path_) {
      geometry_msgs::PoseStamped ps;
      ps.header.frame_id = "map";
      ps.header.stamp = ros::Time(std::max(0.0, t0_ + tt));
      ps.pose.position = point(p);
      ps.pose.orientation.w = 1.0;
      path.poses.push_back(ps);
    }
    path_pub_.publish(path);
  }
  publishMarkers(now);
}

void TrackingMissionRos::publishMarkers(const ros::Time& now) {
  visualization_msgs::MarkerArray ma;
  auto boundary = makeMarker("boundary", 0, visualization_msgs::Marker::LINE_STRIP, now);
  boundary.scale.x = 15.0;
  boundary.color.r = 0.9f, boundary.color.g = 0.9f, boundary.color.b = 0.9f;
  for (const auto& v : config_.boundary.vertices) boundary.points.push_back(point(v));
  if (!boundary.points.empty()) boundary.points.push_back(boundary.points.front());
  ma.markers.push_back(boundary);
  int id = 0;
  for (std::size_t i = 0; i < team_.size(); ++i) {
    auto s = makeMarker("team", id++, visualization_msgs::Marker::SPHERE, now);
    s.pose.position = point(team_[i].p);
    s.scale.x = s.scale.y = s.scale.z = 120.0;
    s.color.r = 0.4f, s.color.g = 0.7f, s.color.b = 1.0f;
    ma.markers.push_back(s);
    auto label = makeMarker("team_labels", id++, visualization_msgs::Marker::TEXT_VIEW_FACING, now);
    label.pose.position = point(team_[i].p + Eigen::Vector2d(0.0, 180.0));
    label.scale.z = 160.0;
    label.color.r = label.color.g = label.color.b = 1.0f;
    label.text = team_[i].name;
    ma.markers.push_back(label);
  }
  const tracking_planner::TrackerState st = tracker_->state();
  if (st.initialized) {
    auto est = makeMarker("estimate", 0, visualization_msgs::Marker::SPHERE, now);
    est.pose.position = point(st.position);
    est.scale.x = est.scale.y = est.scale.z = 100.0;
    est.color.r = 1.0f, est.color.g = 0.85f, est.color.b = 0.1f;
    ma.markers.push_back(est);
  }
  const auto* q = dynamic_cast<const tracking_planner::MultiQLearningPolicy*>(policy_.get());
  const tracking_planner::TrackingPlan* last = q ? q->lastPlan() : nullptr;
  if (last) {
    int g = 0;
    for (const auto& goal : last->goals.goals) {
      auto m = makeMarker("goals", g++, visualization_msgs::Marker::CYLINDER, now);
      m.pose.position = point(goal.position_m);
      m.scale.x = m.scale.y = 150.0;
      m.scale.z = 5.0;
      m.color.r = 0.2f, m.color.g = 1.0f, m.color.b = 0.3f, m.color.a = 0.8f;
      ma.markers.push_back(m);
    }
    if (!last->payout_maps.empty()) {
      const auto& lm = last->payout_maps.back();
      auto ring = makeMarker("standoff", 0, visualization_msgs::Marker::LINE_STRIP, now);
      ring.scale.x = 8.0;
      ring.color.r = 1.0f, ring.color.g = 0.3f, ring.color.b = 0.3f;
      for (int k = 0; k <= 48; ++k) {
        const double a = 2.0 * M_PI * k / 48.0;
        ring.points.push_back(point(lm.target_m + lm.standoff_radius_m * Eigen::Vector2d(std::cos(a), std::sin(a))));
      }
      ma.markers.push_back(ring);
    }
  }
  markers_pub_.publish(ma);
}

void TrackingMissionRos::publishStatus(const ros::Time& now, const std::string& state, const std::string& message) {
  mrobot_msgs::MissionStatus s;
  s.header.stamp = now;
  s.mission = "tracking";
  s.state = state;
  if (tracker_) {
    const double t = t0_ < 0.0 ? 0.0 : now.toSec() - t0_;
    s.progress = static_cast<float>(duration_s_ > 0.0 ? std::clamp(t / duration_s_, 0.0, 1.0) : 0.0);
    s.replans = static_cast<unsigned>(plans_);
    s.waypoint_index = static_cast<unsigned>(tracker_->stats().fixes);
    s.waypoint_count = static_cast<unsigned>(tracker_->stats().cycles);
    s.error_m = error_samples_ > 0 ? std::sqrt(sq_error_sum_ / error_samples_) : 0.0;
    s.message = message.empty() ? "trial " + std::to_string(config_.trial_id) + " " +
                                      tracking_planner::toString(config_.solution) + ": RMSE so far " +
                                      std::to_string(s.error_m) + " m over " + std::to_string(error_samples_) +
                                      " s, fixes " + std::to_string(tracker_->stats().fixes) + ", reports " +
                                      std::to_string(tracker_->stats().reports) + ", rejected " +
                                      std::to_string(rejected_reports_)
                                : message;
  } else {
    s.message = message;
  }
  status_pub_.publish(s);
}

}  // namespace mrobot
