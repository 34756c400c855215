#include "mrobot/ros/tracking_mission_ros.h"

#include "vehicle_sims/ros/param_tree.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <mrobot_msgs/MissionStatus.h>
#include <mrobot_msgs/SetWaypoints.h>
#include <mrobot_msgs/TargetEstimate.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <visualization_msgs/MarkerArray.h>

#include "mrobot/ros/conversions.h"
#include "tracking_planner/planners.h"
#include "tracking_planner/tracking_vehicles.h"
#include "vehicle_sims/angles.h"

namespace mrobot {
namespace {

geometry_msgs::Point point(const Eigen::Vector2d& p, double z = 0.0) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = z;
  return q;
}

constexpr double kEps = 1e-9;

/** The vehicle step at or before t (the state a sim has published for time t). */
ros::Time stepAtOrBefore(const ros::Time& t) {
  const auto step_ns = static_cast<std::uint64_t>(std::llround(tracking_planner::kVehicleStepS * 1e9));
  ros::Time g;
  g.fromNSec(t.toNSec() / step_ns * step_ns);
  return g;
}

}  // namespace

TrackingMissionRos::TrackingMissionRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
  // Relative names (a mission runs inside any namespace); a second mission next to this one
  // remaps its outputs (launch/tracking.launch, solution:=both).
  status_pub_ = pnh_.advertise<mrobot_msgs::MissionStatus>("status", 10, true);
  initRunState(pnh_);
  estimate_pub_ = nh_.advertise<mrobot_msgs::TargetEstimate>("tracking/estimate", 10);
  estimate_pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("tracking/estimate_pose", 10);
  particles_pub_ = nh_.advertise<geometry_msgs::PoseArray>("tracking/particles", 2);
  payout_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("tracking/payout", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("tracking/markers", 2, true);
  path_pub_ = nh_.advertise<nav_msgs::Path>("tracking/estimate_path", 1, true);
  const vehicle_sims::ParamSource params = vehicle_sims::paramSource(pnh_);  // (a mistyped one: mrobot_node exits 1)
  params.get("lockstep", &lockstep_);
  params.get("hold_client", &hold_client_);
  params.get("channel_client", &channel_client_);
  if (lockstep_) {
    hold_.advertise(nh_, hold_client_);
    hold_sub_ = nh_.subscribe("sim_clock/hold", 100, &TrackingMissionRos::onHold, this, lockstepHints());
  }
  try {
    configure();
  } catch (const std::exception& e) {
    fault_ = e.what();
    lead_.reset();
    ROS_ERROR_STREAM_NAMED("tracking", "mrobot tracking: rejected configuration: " << fault_);
    // at once (latched), not at the first tick: the world's nodes may have rejected the same
    // file, and the clock then waits for them (~lockstep_timeout_s) before it ticks
    publishStatus(ros::Time::now(), "FAULT", "configuration rejected: " + fault_);
    if (lockstep_) publishHold(ros::TIME_MAX);
  }
  double period_s = 1.0;
  params.get("timer_period_s", &period_s);
  if (!(std::isfinite(period_s) && period_s > 0.0))
    vehicle_sims::configError(params.where("timer_period_s"), "must be finite and > 0");
  if (lockstep_) {
    // Polls on wall time: the clock waits for this node, so a sim-time timer would never fire.
    wall_timer_ = nh_.createWallTimer(ros::WallDuration(0.001), [this](const ros::WallTimerEvent&) { tick(); });
  } else {
    timer_ = nh_.createTimer(
        ros::Duration(std::min(period_s, config_.planning_period_s > 0.0 ? config_.planning_period_s : period_s)),
        [this](const ros::TimerEvent&) { tick(); });
  }
}

// The team: each UUV's odometry and waypoint output (from ~team), or the trial's fixed LBL beacons.
void TrackingMissionRos::connectTeam() {
  std::vector<std::string> names;
  if (config_.solution == tracking_planner::Solution::kUuv) {
    names = {"uuv1", "uuv2", "uuv3"};
    vehicle_sims::paramSource(pnh_).get("team", &names);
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
      m.sub = nh_.subscribe<nav_msgs::Odometry>(
          m.name + "/odom", 10, [this, i](const nav_msgs::Odometry::ConstPtr& o) { onMemberOdom(i, o); },
          ros::VoidConstPtr(), lockstepHints());
      if (lead_->mobile()) {
        if (lockstep_)
          m.wp_srv = nh_.serviceClient<mrobot_msgs::SetWaypoints>(m.name + "/set_waypoints");
        else
          m.wp_pub = nh_.advertise<mrobot_msgs::WaypointList>(m.name + "/waypoints", 1, true);
      }
    } else {
      m.s.p = config_.sensor_positions[i];  // fixed, surveyed beacons
      m.s.valid = true;
      m.s.stamp = ros::TIME_MAX;
    }
  }
}

void TrackingMissionRos::configure() {
  const vehicle_sims::ParamSource params = vehicle_sims::paramSource(pnh_);
  std::string trials_file = tracking_planner::defaultConfigDir() + "/trials.yaml";
  params.get("trials_file", &trials_file);
  int trial = -1;
  if (!params.get("trial", &trial)) vehicle_sims::configError(pnh_.getNamespace(), "missing key 'trial'");
  std::string solution = "uuv";
  params.get("solution", &solution);
  int seed = 1;
  params.get("seed", &seed);
  if (seed < 0) vehicle_sims::configError(params.where("seed"), "must be >= 0");
  seed_ = static_cast<std::uint64_t>(seed);
  const tracking_planner::TrialSet set = tracking_planner::loadTrials(trials_file);
  // the world's coordinates are its datum's frame (Bedford Basin: `basin`, rotated in ENU map)
  frame_ = set.datum.frame;
  map_odom_.setTargetFrame(frame_);
  config_ = set.byId(trial).forSolution(tracking_planner::solutionFromString(solution));
  double max_duration_s = 0.0;
  params.get("max_duration_s", &max_duration_s);
  if (max_duration_s < 0.0) vehicle_sims::configError(params.where("max_duration_s"), "must be >= 0 (0 = the trial's)");
  // A shortened mission is the trial with a smaller cap: the engine (and the target's legs)
  // see the same config as a batch run with the same cap.
  if (max_duration_s > 0.0) config_.max_duration_s = std::min(config_.max_duration_s, max_duration_s);
  config_.validate();
  vehicle_sims::setParamTree(pnh_, "tracking", tracking_planner::dumpMissionConfig(config_));  // the effective trial
  params.get("report_window_s", &lead_options_.report_window_s);
  params.get("stall_timeout_s", &lead_options_.stall_timeout_s);
  params.get("wait_for_scenario", &wait_for_scenario_);
  params.get("particles_published", &particles_published_);
  params.get("visual_period_s", &visual_period_s_);
  if (visual_period_s_ < 0.0)
    vehicle_sims::configError(params.where("visual_period_s"),
                              "must be >= 0 (got " + std::to_string(visual_period_s_) + ")");
  if (lockstep_ && !wait_for_scenario_)
    throw std::invalid_argument(pnh_.resolveName("lockstep") + " needs " + pnh_.resolveName("wait_for_scenario"));

  lead_ = std::make_unique<tracking_planner::TrackingLead>(
      config_, seed_, tracking_planner::makePlanner(config_.planner, config_), nullptr, lead_options_);
  duration_s_ = lead_->duration();

  connectTeam();
  // the lead's modem: the ranges it receives (remapped to the channel's topic by the launch)
  range_sub_ = nh_.subscribe("ranges", 1000, &TrackingMissionRos::onRange, this, lockstepHints());
  // evaluation only (the error reported in the status), never planning: the target's truth
  bool evaluate = true;
  params.get("evaluate", &evaluate);
  if (evaluate)
    truth_sub_ = nh_.subscribe("target/ground_truth/odom", 10, &TrackingMissionRos::onTruth, this, lockstepHints());
  scenario_sub_ = nh_.subscribe("tracking/scenario_start", 1, &TrackingMissionRos::onScenario, this);
  ROS_INFO_STREAM_NAMED("tracking", "mrobot tracking: trial " << config_.trial_id << " (" << config_.description
                                                              << "), solution " << solution << ", planner "
                                                              << lead_->planner().name() << ", seed " << seed_
                                                              << ", duration " << duration_s_ << " s"
                                                              << (lockstep_ ? ", lockstep with the sim clock" : ""));
}

bool TrackingMissionRos::toState(const nav_msgs::Odometry& m, State& out) {
  const auto& p = m.pose.pose.position;
  tf2::Quaternion tq;
  const auto& q = m.pose.pose.orientation;
  const auto& v = m.twist.twist.linear;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(q.z) || !std::isfinite(q.w) || !std::isfinite(q.x) ||
      !std::isfinite(q.y) || !std::isfinite(v.x) || !std::isfinite(v.y))
    return false;
  out.valid = true;
  out.stamp = m.header.stamp;
  out.p = Eigen::Vector2d(p.x, p.y);
  tf2::fromMsg(q, tq);
  out.yaw = tf2::getYaw(tq);
  // nav_msgs/Odometry's twist is in the child (body) frame: rotate to map.
  out.v = Eigen::Vector2d(std::cos(out.yaw) * v.x - std::sin(out.yaw) * v.y,
                          std::sin(out.yaw) * v.x + std::cos(out.yaw) * v.y);
  return true;
}

void TrackingMissionRos::onRange(const mrobot_msgs::RangeMeasurement::ConstPtr& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++ranges_received_;
    pending_.push_back(*m);
  }
  inputArrived();
}

void TrackingMissionRos::inputArrived() {
  // Under lockstep the clock waits for this node: the event waiting for this input runs at
  // once instead of at the next poll (callbacks and the poll share one thread).
  if (lockstep_) tick();
}

void TrackingMissionRos::onMemberOdom(std::size_t i, const nav_msgs::Odometry::ConstPtr& m) {
  State s;
  nav_msgs::Odometry in_map;
  std::string why;
  if (!map_odom_.toMap(*m, &in_map, &why)) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "tracking",
                                   "mrobot tracking: ignoring odometry of " << team_[i].name << ": " << why);
    return;
  }
  if (!toState(in_map, s)) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "tracking",
                                   "mrobot tracking: ignoring non-finite odometry of " << team_[i].name);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    team_[i].s = s;
  }
  inputArrived();
}

void TrackingMissionRos::onTruth(const nav_msgs::Odometry::ConstPtr& m) {
  State s;
  if (!toState(*m, s)) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    truth_ = s;
  }
  inputArrived();
}

void TrackingMissionRos::onScenario(const std_msgs::Time::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  scenario_start_ = m->data.toSec();
}

void TrackingMissionRos::onHold(const mrobot_msgs::ClockHold::ConstPtr& m) {
  if (m->client != channel_client_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    channel_until_ = m->until;
    channel_published_ = m->published;
  }
  inputArrived();
}

void TrackingMissionRos::publishHold(const ros::Time& until) {
  if (!lockstep_) return;
  hold_.hold(until);
}

bool TrackingMissionRos::inputsReady(const ros::Time& t) {
  const ros::Time grid = stepAtOrBefore(t);
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& m : team_)
    if (!m.s.valid || m.s.stamp < grid) return false;
  if (truth_sub_ && (!truth_.valid || truth_.stamp < grid)) return false;
  // The channel has done everything due up to t, and all it published has arrived.
  if (channel_until_ <= t) return false;
  return ranges_received_ >= channel_published_;
}

// The mission clock starts (t0_) once the team has reported and, if awaited, the scenario
// has started; false (the clock held at its start, the wait reported) until then.
bool TrackingMissionRos::startWhenReady(const ros::Time& now) {
  bool team_ready = true;
  double scenario_start;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& m : team_) team_ready = team_ready && m.s.valid;
    scenario_start = scenario_start_;
  }
  const bool scenario_ok = !wait_for_scenario_ || scenario_start >= 0.0;
  if (!team_ready || !scenario_ok) {
    publishHold(ros::Time(0, 1));
    if (now - last_status_ >= ros::Duration(1.0) || now < last_status_) {
      last_status_ = now;
      publishStatus(now, state_,
                    team_ready ? "waiting for tracking/scenario_start" : "waiting for the team's odometry");
    }
    return false;
  }
  t0_ = wait_for_scenario_ ? std::max(scenario_start, 0.0) : now.toSec();
  state_ = "TRACKING";
  return true;
}

void TrackingMissionRos::tick() {
  const ros::Time now = ros::Time::now();
  if (now.isZero()) return;
  if (!lead_) {
    if (now - last_status_ >= ros::Duration(1.0) || now < last_status_) {
      last_status_ = now;
      publishStatus(now, "FAULT", "configuration rejected: " + fault_);
    }
    publishHold(ros::TIME_MAX);
    return;
  }
  if (!stepping() && !finished_) {
    if (runState() == RunState::kAborted) {  // the clock goes free, nothing runs any more
      finished_ = true;
      publishHold(ros::TIME_MAX);
      return;
    }
    // waiting for a start or paused: under lockstep the clock stays where it is held
    publishHold(hold_.last().isZero() ? ros::Time(0, 1) : hold_.last());
    if (now - last_status_ >= ros::Duration(1.0) || now < last_status_) {
      last_status_ = now;
      publishStatus(now, state_, "");
    }
    return;
  }
  if (finished_) return;
  if (t0_ < 0.0 && !startWhenReady(now)) return;
  // The engine's events: planning and error samples, every period of mission time (all
  // that are due; under lockstep the clock stops at each, so that is one).
  for (;;) {
    const double t_event = std::min(lead_->nextPlanTime(), next_sample_);
    const ros::Time t_abs(t0_ + t_event);
    if (now < t_abs) {
      publishHold(t_abs);
      return;
    }
    if (lockstep_ && !inputsReady(t_abs)) {
      publishHold(t_abs);  // still alive, still waiting
      return;
    }
    runEvent(t_event);
    if (finished_) {
      publishHold(ros::TIME_MAX);
      return;
    }
  }
}

// Hands the received ranges to the lead (mission time t [s]), warning about the ones it refuses.
void TrackingMissionRos::forwardReports(const std::deque<mrobot_msgs::RangeMeasurement>& batch, double t) {
  for (const auto& r : batch) {
    int source = -1;
    for (std::size_t i = 0; i < team_.size(); ++i)
      if (team_[i].name == r.source) source = static_cast<int>(i);
    tracking_planner::RangeReport rep;
    rep.source = source;
    rep.source_position = Eigen::Vector2d(r.source_position.x, r.source_position.y);
    rep.ping_time_s = r.ping_time.toSec() - t0_;
    rep.reply_time_s = r.reply_time.toSec() - t0_;
    rep.delivered_time_s = r.header.stamp.toSec() - t0_;
    rep.detected = r.detected;
    rep.range_m = r.detected ? r.range_m : 0.0;
    rep.sigma_m = r.sigma_m > 0.0 ? r.sigma_m : config_.channel.range_sigma_m;
    if (!std::isfinite(r.sigma_m)) rep.sigma_m = r.sigma_m;  // rejected as invalid by the engine
    const tracking_planner::ReportVerdict v = lead_->addReport(rep, t);
    if (v != tracking_planner::ReportVerdict::kAccepted && v != tracking_planner::ReportVerdict::kBeforeStart) {
      ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "tracking",
                                     "mrobot tracking: rejecting a range report from '"
                                         << r.source << "' (ping at " << r.ping_time.toSec() << " s, mission time " << t
                                         << " s): " << tracking_planner::toString(v) << "; window -"
                                         << lead_options_.report_window_s << "/+" << lead_options_.report_future_s
                                         << " s");
    }
  }
}

void TrackingMissionRos::runEvent(double t) {
  const ros::Time now = ros::Time::now();
  std::deque<mrobot_msgs::RangeMeasurement> batch;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(pending_);
  }
  forwardReports(batch, t);
  try {
    lead_->advanceTo(t);
  } catch (const std::exception& e) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "tracking", "mrobot tracking: tracker update failed: " << e.what());
  }
  if (lead_->planDue()) {
    std::vector<Eigen::Vector2d> pos;
    std::vector<double> yaw;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& m : team_) {
        pos.push_back(m.s.p);
        yaw.push_back(m.s.yaw);
      }
    }
    try {
      const auto plan = lead_->plan(pos, yaw);
      if (plan && lead_->mobile() && t < duration_s_) sendPlan(*plan, now);
    } catch (const std::exception& e) {
      ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "tracking",
                                     "mrobot tracking: plan refused, keeping the current plan: " << e.what());
    }
  }
  if (t >= next_sample_ - kEps) {
    next_sample_ += config_.sample_period_s;
    State tr;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tr = truth_;
    }
    // evaluation only (as the thesis): the truth at t from the target's latest state
    if (tr.valid) lead_->sampleError(tr.p + tr.v * (t - (tr.stamp.toSec() - t0_)));
  }
  if (!lead_->fault().empty()) {
    state_ = "FAULT";
    finished_ = true;
    ROS_ERROR_STREAM_NAMED("tracking", "mrobot tracking: FAULT: " << lead_->fault());
  } else if (t >= duration_s_ - kEps) {
    state_ = "COMPLETE";
    finished_ = true;
  }
  publishOutputs(now, t);
  publishStatus(now, state_, state_ == "FAULT" ? lead_->fault() : "");
}

void TrackingMissionRos::stopVehicles() {
  if (!lead_ || !lead_->mobile()) return;  // fixed beacons: nothing moves
  for (auto& m : team_) {
    mrobot_msgs::WaypointList stop;  // an empty list: the UUV stops where it is
    stop.header.stamp = ros::Time::now();
    stop.header.frame_id = frame_;
    stop.vehicle = m.name;
    if (m.wp_srv) {
      mrobot_msgs::SetWaypoints srv;
      srv.request.waypoints = stop;
      if (!m.wp_srv.call(srv) || !srv.response.accepted)
        ROS_WARN_STREAM_NAMED("tracking",
                              "mrobot tracking: " << m.name << " did not take the stop: " << srv.response.message);
    } else if (m.wp_pub) {
      m.wp_pub.publish(stop);
    }
  }
}

std::vector<std::string> TrackingMissionRos::vehicles() const {
  std::vector<std::string> v;
  if (config_.solution == tracking_planner::Solution::kUuv)
    for (const auto& m : team_) v.push_back(m.name);
  return v;
}

void TrackingMissionRos::publishStatusNow() { publishStatus(ros::Time::now(), state_, lead_ ? "" : fault_); }

void TrackingMissionRos::sendPlan(const tracking_planner::TeamPlan& plan, const ros::Time& now) {
  for (std::size_t i = 0; i < team_.size() && i < plan.waypoints.size(); ++i) {
    mrobot_msgs::WaypointList list;
    list.header.stamp = now;
    list.header.frame_id = frame_;
    list.vehicle = team_[i].name;
    unsigned k = 0;
    for (const auto& w : tracking_planner::uuvWaypoints(config_, plan.waypoints[i])) {
      mrobot_msgs::Waypoint wp;
      wp.header = list.header;
      wp.vehicle = team_[i].name;
      wp.index = k++;
      wp.position.x = w.x;
      wp.position.y = w.y;
      wp.position.z = w.z;
      wp.acceptance_radius_m = w.acceptance_radius_m;
      wp.speed_mps = w.speed_mps;
      list.waypoints.push_back(wp);
    }
    if (lockstep_) {
      // Synchronous hand-over: the sim has the plan before the clock moves on.
      mrobot_msgs::SetWaypoints srv;
      srv.request.waypoints = list;
      if (!team_[i].wp_srv.call(srv) || !srv.response.accepted)
        ROS_WARN_STREAM_NAMED(
            "tracking", "mrobot tracking: " << team_[i].name << " did not take its plan: " << srv.response.message);
    } else {
      team_[i].wp_pub.publish(list);
    }
  }
  const tracking_planner::TeamPlan* last = lead_->planner().lastPlan();
  if (last && !last->payout_maps.empty()) {
    const auto& map = last->payout_maps.back();  // level L_N, where the goals are chosen
    nav_msgs::OccupancyGrid g;
    g.header.stamp = now;
    g.header.frame_id = frame_;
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
  ROS_INFO_STREAM_NAMED("tracking", "mrobot tracking: plan " << lead_->counters().plans << " at t = " << lead_->time()
                                                             << " s (" << lead_->planner().lastDecision() << ")");
}

void TrackingMissionRos::publishOutputs(const ros::Time& now, double t) {
  const tracking_planner::TrackerState s = lead_->tracker().state();
  mrobot_msgs::TargetEstimate e;
  e.header.stamp = now;
  e.header.frame_id = frame_;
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
  if (s.initialized) {
    estimate_pub_.publish(e);
    // the same estimate as a standard type, for rviz's covariance display
    geometry_msgs::PoseWithCovarianceStamped pc;
    pc.header = e.header;
    pc.pose.pose.position = e.position;
    pc.pose.pose.orientation = quatFromYaw(s.heading_rad);
    pc.pose.covariance[0] = s.position_covariance(0, 0);
    pc.pose.covariance[1] = s.position_covariance(0, 1);
    pc.pose.covariance[6] = s.position_covariance(1, 0);
    pc.pose.covariance[7] = s.position_covariance(1, 1);
    pc.pose.covariance[14] = 1e6;  // z and the attitude are not estimated: large, not zero
    pc.pose.covariance[21] = pc.pose.covariance[28] = pc.pose.covariance[35] = 1e6;
    estimate_pose_pub_.publish(pc);
  }

  publishVisuals(s, e.header, now, t);
}

void TrackingMissionRos::publishVisuals(const tracking_planner::TrackerState& s, const std_msgs::Header& header,
                                        const ros::Time& now, double t) {
  // the particle cloud, the estimate's path and the markers are for the eye (rviz, replay):
  // published every visual_period_s of sim time, and at the end, not at every event
  const bool visual =
      last_visual_t_ < -1e300 || t - last_visual_t_ >= visual_period_s_ - 1e-9 || t >= config_.max_duration_s;
  if (!visual) return;
  last_visual_t_ = t;
  const auto& particles = lead_->tracker().filter().particles();
  if (!particles.empty() && particles_published_ > 0) {
    geometry_msgs::PoseArray pa;
    pa.header = header;
    const std::size_t stride =
        std::max<std::size_t>(1, particles.size() / static_cast<std::size_t>(particles_published_));
    for (std::size_t i = 0; i < particles.size(); i += stride) {
      geometry_msgs::Pose p;
      p.position = point(particles[i]);
      p.orientation = quatFromYaw(s.heading_rad);
      pa.poses.push_back(p);
    }
    particles_pub_.publish(pa);
  }
  if (s.initialized && (estimate_path_.empty() || t - estimate_path_.back().first >= 10.0)) {
    estimate_path_.emplace_back(t, s.position);
    nav_msgs::Path path;
    path.header = header;
    for (const auto& [tt, p] : estimate_path_) {
      geometry_msgs::PoseStamped ps;
      ps.header.frame_id = frame_;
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
    s.pose.position = point(team_[i].s.p);
    s.scale.x = s.scale.y = s.scale.z = 120.0;
    s.color.r = 0.4f, s.color.g = 0.7f, s.color.b = 1.0f;
    ma.markers.push_back(s);
    auto label = makeMarker("team_labels", id++, visualization_msgs::Marker::TEXT_VIEW_FACING, now);
    label.pose.position = point(team_[i].s.p + Eigen::Vector2d(0.0, 180.0));
    label.scale.z = 160.0;
    label.color.r = label.color.g = label.color.b = 1.0f;
    label.text = team_[i].name;
    ma.markers.push_back(label);
  }
  const tracking_planner::TrackerState st = lead_->tracker().state();
  if (st.initialized) {
    auto est = makeMarker("estimate", 0, visualization_msgs::Marker::SPHERE, now);
    est.pose.position = point(st.position);
    est.scale.x = est.scale.y = est.scale.z = 100.0;
    est.color.r = 1.0f, est.color.g = 0.85f, est.color.b = 0.1f;
    ma.markers.push_back(est);
  }
  const tracking_planner::TeamPlan* last = lead_->planner().lastPlan();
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
        const double a = 2.0 * vehicle_sims::kPi * k / 48.0;
        ring.points.push_back(point(lm.target_m + lm.standoff_radius_m * Eigen::Vector2d(std::cos(a), std::sin(a))));
      }
      ma.markers.push_back(ring);
    }
  }
  for (auto& m : ma.markers) m.header.frame_id = frame_;
  markers_pub_.publish(ma);
}

void TrackingMissionRos::publishStatus(const ros::Time& now, const std::string& state, const std::string& message) {
  mrobot_msgs::MissionStatus s;
  s.header.stamp = now;
  s.mission = "tracking";
  s.state = state;
  if (lead_) {
    const double t = lead_->time();
    s.progress = static_cast<float>(duration_s_ > 0.0 ? std::clamp(t / duration_s_, 0.0, 1.0) : 0.0);
    s.replans = static_cast<unsigned>(lead_->counters().plans);
    s.fixes = static_cast<unsigned>(lead_->fixes());
    s.rejected_messages = static_cast<unsigned>(lead_->counters().rejected);
    s.error_m = lead_->rmse();
    s.message = message.empty()
                    ? "trial " + std::to_string(config_.trial_id) + " " + tracking_planner::toString(config_.solution) +
                          ": RMSE so far " + std::to_string(s.error_m) + " m over " +
                          std::to_string(lead_->errorSamples()) + " samples, t " + std::to_string(t) + " s, fixes " +
                          std::to_string(s.fixes) + ", cycles " + std::to_string(lead_->tracker().stats().cycles) +
                          ", reports " + std::to_string(lead_->counters().accepted) + ", rejected " +
                          std::to_string(s.rejected_messages)
                    : message;
  } else {
    s.message = message;
  }
  finishStatus(s);
  status_pub_.publish(s);
}

}  // namespace mrobot
