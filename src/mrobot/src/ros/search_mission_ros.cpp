#include "mrobot/ros/search_mission_ros.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include <geometry_msgs/PoseStamped.h>
#include <mrobot_msgs/MissionStatus.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>

#include "vehicle_sims/ros/param_tree.h"

namespace mrobot {
namespace {

nav_msgs::OccupancyGrid gridMessage(const search_planner::SearchGrid& grid, const ros::Time& now) {
  nav_msgs::OccupancyGrid g;
  g.header.stamp = now;
  g.header.frame_id = "map";
  g.info.map_load_time = now;
  g.info.resolution = static_cast<float>(grid.config().cell_size_m);
  g.info.width = static_cast<unsigned>(grid.nx());
  g.info.height = static_cast<unsigned>(grid.ny());
  g.info.origin.position.x = grid.config().origin_x_m;
  g.info.origin.position.y = grid.config().origin_y_m;
  g.info.origin.orientation.w = 1.0;
  g.data.assign(static_cast<std::size_t>(grid.cellCount()), 0);
  return g;
}

std::int8_t percent(double v) { return static_cast<std::int8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 100.0)); }

}  // namespace

SearchMissionRos::SearchMissionRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
  status_pub_ = pnh_.advertise<mrobot_msgs::MissionStatus>("status", 10, true);
  initRunState(pnh_);
  // the node's own timing and lockstep wiring (a mistyped or out-of-range one: mrobot_node exits 1)
  const vehicle_sims::ParamSource node = vehicle_sims::paramSource(pnh_);
  double period_s = 0.5;
  node.get("timer_period_s", &period_s);
  if (!(std::isfinite(period_s) && period_s > 0.0))
    vehicle_sims::configError(node.where("timer_period_s"), "must be finite and > 0");
  node.get("progress_timeout_s", &progress_timeout_s_);
  if (!(std::isfinite(progress_timeout_s_) && progress_timeout_s_ > 0.0))
    vehicle_sims::configError(node.where("progress_timeout_s"), "must be finite and > 0");
  node.get("lockstep", &lockstep_);
  node.get("hold_client", &hold_client_);
  if (lockstep_ && hold_client_.empty()) vehicle_sims::configError(node.where("hold_client"), "must not be empty");
  try {
    params_ = loadSearchParams(pnh_);
    publishSearchParams(pnh_, params_);
    search_planner::SearchGrid grid = search_planner::makeSearchGrid(params_.config.env, params_.config.grid);
    auto table = std::make_shared<const search_planner::PayoutTable>(params_.config.payout);
    mission_ = std::make_unique<search_planner::SearchMission>(params_.config, grid, table, params_.seed);
    entered_.assign(static_cast<std::size_t>(grid.cellCount()), kNotReached);
  } catch (const std::exception& e) {
    fault_ = e.what();
    ROS_ERROR_STREAM_NAMED("search", "mrobot search: rejected configuration: " << fault_);
    publishStatus(ros::Time::now(), "FAULT", "configuration rejected: " + fault_);  // at once, latched
  }
  // relative names: the mission runs inside any namespace (the vehicle's name from ~vehicle)
  const std::string& v = params_.vehicle;
  waypoints_pub_ = nh_.advertise<mrobot_msgs::WaypointList>(v + "/waypoints", 1, true);
  belief_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("search/belief", 1, true);
  payout_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("search/payout", 1, true);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("search/plan", 1, true);
  detection_sub_ = nh_.subscribe("search/detections", 1000, &SearchMissionRos::onDetection, this);
  // the vehicle's navigation solution; every estimate counts (a look is accepted only in a cell
  // the estimate has been in): a deep queue, so that none is dropped while a segment is planned
  odom_sub_ = nh_.subscribe(v + "/odom", 2000, &SearchMissionRos::onOdom, this);
  period_ = ros::Duration(period_s);
  if (lockstep_) {
    hold_.advertise(nh_, hold_client_);
    // Polls on wall time: the clock waits for this node, so a sim-time timer could not wake it.
    lockstep_timer_ = nh_.createWallTimer(ros::WallDuration(0.001), &SearchMissionRos::onLockstep, this);
  } else {
    timer_ = nh_.createTimer(period_, &SearchMissionRos::onTimer, this);
  }
  if (mission_) {
    ROS_INFO_STREAM_NAMED("search", "mrobot search: env " << params_.config.env << ", planner "
                                                          << params_.config.planner << ", seed " << params_.seed << ", "
                                                          << mission_->grid().cellCount() << " cells, energy budget "
                                                          << mission_->energyBudget());
  }
}

void SearchMissionRos::onDetection(const mrobot_msgs::CellDetection::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  // whether the vehicle has reached the cell is decided now, at arrival: by the next timer
  // tick the vehicle may be inside a cell it had not reached when the look was reported
  const bool reached = msg->cell_index < entered_.size() && entered_[msg->cell_index] != kNotReached;
  pending_.push_back({*msg, reached});
}

void SearchMissionRos::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  const auto& p = msg->pose.pose.position;
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    ROS_WARN_THROTTLE_NAMED(5.0, "search", "mrobot search: ignoring odometry with a non-finite position");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  have_odom_ = true;
  if (mission_) {
    const int cell = mission_->grid().cellAt(p.x, p.y);
    if (cell != current_cell_ && current_cell_ >= 0 &&
        entered_[static_cast<std::size_t>(current_cell_)] == kLookedInside)
      entered_[static_cast<std::size_t>(current_cell_)] = kNotReached;  // left the cell after its look
    current_cell_ = cell;
    // the cells on the straight line from the previous estimate count too: an estimate lost on
    // the way (a dropped message) must not make a cell the vehicle crossed look unreached
    const auto& grid = mission_->grid();
    const double dx = p.x - last_x_, dy = p.y - last_y_;
    const int steps =
        have_last_ ? static_cast<int>(std::min(1000.0, std::ceil(4.0 * std::hypot(dx, dy) / grid.config().cell_size_m)))
                   : 0;
    for (int k = 0; k <= steps; ++k) {
      const double f = steps > 0 ? static_cast<double>(k) / steps : 1.0;
      const int c = grid.cellAt(last_x_ + f * dx, last_y_ + f * dy);
      if (c >= 0 && entered_[static_cast<std::size_t>(c)] == kNotReached)
        entered_[static_cast<std::size_t>(c)] = kReached;
    }
    if (cell >= 0 && entered_[static_cast<std::size_t>(cell)] == kNotReached)
      entered_[static_cast<std::size_t>(cell)] = kReached;
    last_x_ = p.x;
    last_y_ = p.y;
    have_last_ = true;
  }
}

void SearchMissionRos::onTimer(const ros::TimerEvent&) { tick(); }

void SearchMissionRos::publishHold(const ros::Time& until) { hold_.hold(until); }

void SearchMissionRos::onLockstep(const ros::WallTimerEvent&) {
  const ros::Time now = ros::Time::now();
  if (now.isZero()) return;  // no clock yet (the barrier holds it at its first tick)
  if (next_tick_.isZero()) next_tick_ = now;
  if (now >= next_tick_) {
    tick();
    // The next tick on the grid of periods after this one; the clock may run up to it.
    while (next_tick_ <= now) next_tick_ += period_;
  }
  const bool done = !mission_ || state_ == "COMPLETE" || state_ == "FAULT" || state_ == "FAILED";
  publishHold(done ? ros::TIME_MAX : next_tick_);
}

bool SearchMissionRos::detectionAcceptable(const PendingDetection& pd, int current_cell) {
  const mrobot_msgs::CellDetection& d = pd.msg;
  if (!d.vehicle.empty() && d.vehicle != params_.vehicle) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "search",
                                   "mrobot search: ignoring a detection from unknown vehicle '" << d.vehicle << "'");
    ++rejected_;
    return false;
  }
  const auto& grid = mission_->grid();
  if (static_cast<int>(d.cell_index) >= grid.cellCount() || static_cast<int>(d.ix) >= grid.nx() ||
      static_cast<int>(d.iy) >= grid.ny() ||
      grid.index(static_cast<int>(d.ix), static_cast<int>(d.iy)) != static_cast<int>(d.cell_index)) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "search",
                                   "mrobot search: rejecting a detection for cell "
                                       << d.cell_index << " (ix " << d.ix << ", iy " << d.iy
                                       << ") outside or inconsistent with the " << grid.nx() << " x " << grid.ny()
                                       << " grid");
    ++rejected_;
    return false;
  }
  if (mission_->finished()) {
    ++rejected_;
    return false;
  }
  if (static_cast<int>(d.cell_index) != mission_->nextCell()) {
    // Looks come in plan order as the vehicle reaches each cell: any other cell has not been
    // reached (a forged or stale detection).
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "search",
                                   "mrobot search: rejecting a detection for cell "
                                       << d.cell_index << ", which the vehicle has not reached (next planned cell "
                                       << mission_->nextCell() << ")");
    ++rejected_;
    return false;
  }
  if (!pd.reached) {
    // The planned cell, but the vehicle's own position estimate has not been inside it since
    // its last accepted look there: a look that cannot have happened yet.
    ROS_WARN_STREAM_THROTTLE(5.0, "mrobot search: rejecting a detection for cell "
                                      << d.cell_index
                                      << ", which the vehicle has not reached (its position estimate had not been "
                                         "inside it since its last look there; now in cell "
                                      << current_cell << ")");
    ++rejected_;
    return false;
  }
  return true;
}

bool SearchMissionRos::applyDetections(const std::deque<PendingDetection>& batch, int current_cell,
                                       const ros::Time& now) {
  bool changed = false;
  std::vector<int> looked;  // cells whose look was accepted in this batch
  for (const auto& pd : batch) {
    if (!detectionAcceptable(pd, current_cell)) continue;
    const mrobot_msgs::CellDetection& d = pd.msg;
    try {
      mission_->addDetection({static_cast<int>(d.cell_index), static_cast<bool>(d.detected), d.p_d, d.p_f});
      changed = true;
      last_progress_ = now;
      looked.push_back(static_cast<int>(d.cell_index));
    } catch (const std::exception& e) {
      ROS_WARN_STREAM_NAMED("search",
                            "mrobot search: rejecting a detection for cell " << d.cell_index << ": " << e.what());
      ++rejected_;
    }
  }
  if (!looked.empty()) {  // another look at a cell needs the vehicle inside it again
    std::lock_guard<std::mutex> lock(mutex_);
    for (int c : looked) entered_[static_cast<std::size_t>(c)] = c == current_cell_ ? kLookedInside : kNotReached;
  }
  return changed;
}

bool SearchMissionRos::planNextSegment(const ros::Time& now) {
  try {
    const auto& plan = mission_->planSegment();
    ++plans_sent_;
    last_progress_ = now;
    ROS_INFO_STREAM_NAMED("search", "mrobot search: segment " << mission_->segmentIndex() << " planned, " << plan.size()
                                                              << " looks (energy used " << mission_->energyUsed()
                                                              << " of " << mission_->energyBudget() << ")");
    if (mission_->finished()) {
      state_ = "COMPLETE";
    } else {
      state_ = "SEARCHING";
      publishPlan(now);
    }
    return true;
  } catch (const std::exception& e) {
    fault_ = e.what();
    ROS_ERROR_STREAM_NAMED("search", "mrobot search: planning failed: " << fault_);
    state_ = "FAILED";
  }
  return false;
}

void SearchMissionRos::tick() {
  const ros::Time now = ros::Time::now();
  if (!mission_) {
    publishStatus(now, "FAULT", "configuration rejected: " + fault_);
    return;
  }
  if (state_ == "FAULT") {  // terminal
    publishStatus(now, state_, fault_);
    return;
  }
  if (!stepping()) {  // waiting for a start, paused or aborted: no looks taken, nothing planned
    publishStatus(now, state_, "");
    return;
  }
  std::deque<PendingDetection> batch;
  bool have_odom = false;
  int current_cell = -1;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(pending_);
    have_odom = have_odom_;
    current_cell = current_cell_;
  }
  bool changed = applyDetections(batch, current_cell, now);
  // The first plan waits for the vehicle's odometry and for its sensor's detections link: a
  // look reported before the link is up would be lost, and the segment could not go on.
  if ((!have_odom || detection_sub_.getNumPublishers() == 0) && plans_sent_ == 0) {
    state_ = "WAIT_FOR_VEHICLE";
  } else if (mission_->finished()) {
    state_ = "COMPLETE";
  } else if (mission_->segmentComplete()) {
    changed = planNextSegment(now) || changed;
  }
  if (state_ == "SEARCHING" && !last_progress_.isZero() && (now - last_progress_).toSec() > progress_timeout_s_) {
    fault_ = "no progress: no look accepted for " + std::to_string((now - last_progress_).toSec()) +
             " s while SEARCHING (progress_timeout_s " + std::to_string(progress_timeout_s_) + ")";
    ROS_ERROR_STREAM_NAMED("search", "mrobot search: " << fault_);
    state_ = "FAULT";
    publishStatus(now, state_, fault_);
    return;
  }
  if (resend_ && state_ == "SEARCHING") {  // resumed: the rest of the segment, from the next look
    resend_ = false;
    last_progress_ = now;
    publishPlan(now, mission_->planProgress());
  }
  if (changed) publishGrids(now);
  publishStatus(now, state_, "");
}

void SearchMissionRos::stopVehicles() {
  mrobot_msgs::WaypointList stop;  // an empty list: the vehicle stops where it is
  stop.header.stamp = ros::Time::now();
  stop.header.frame_id = "map";
  stop.vehicle = params_.vehicle;
  waypoints_pub_.publish(stop);
}

void SearchMissionRos::resumeVehicles() { resend_ = true; }

void SearchMissionRos::publishStatusNow() { publishStatus(ros::Time::now(), state_, fault_); }

void SearchMissionRos::publishPlan(const ros::Time& now, std::size_t from) {
  const auto& grid = mission_->grid();
  mrobot_msgs::WaypointList list;
  list.header.stamp = now;
  list.header.frame_id = "map";
  list.vehicle = params_.vehicle;
  nav_msgs::Path path;
  path.header = list.header;
  unsigned index = 0;
  const std::vector<int>& plan = mission_->plan();
  for (std::size_t k = from; k < plan.size(); ++k) {
    const int cell = plan[k];
    mrobot_msgs::Waypoint w;
    w.header = list.header;
    w.vehicle = params_.vehicle;
    w.index = index++;
    w.position.x = grid.centreX(cell);
    w.position.y = grid.centreY(cell);
    w.position.z = -params_.depth_m;
    w.acceptance_radius_m = params_.acceptance_radius_m;
    w.speed_mps = 0.0;
    list.waypoints.push_back(w);
    geometry_msgs::PoseStamped ps;
    ps.header = list.header;
    ps.pose.position = w.position;
    ps.pose.orientation.w = 1.0;
    path.poses.push_back(ps);
  }
  waypoints_pub_.publish(list);
  plan_pub_.publish(path);
}

void SearchMissionRos::publishGrids(const ros::Time& now) {
  const auto& grid = mission_->grid();
  nav_msgs::OccupancyGrid belief = gridMessage(grid, now);
  const auto& b = mission_->belief();
  for (std::size_t i = 0; i < b.size(); ++i) belief.data[i] = percent(b[i]);
  belief_pub_.publish(belief);

  // Payout of the next look per cell, scaled so that the largest payout shows as 100.
  nav_msgs::OccupancyGrid payout = gridMessage(grid, now);
  const std::vector<double> pay = mission_->nextLookPayouts();
  const double max_pay = pay.empty() ? 0.0 : *std::max_element(pay.begin(), pay.end());
  for (std::size_t i = 0; i < pay.size(); ++i) payout.data[i] = max_pay > 0.0 ? percent(pay[i] / max_pay) : 0;
  payout_pub_.publish(payout);
}

void SearchMissionRos::publishStatus(const ros::Time& now, const std::string& state, const std::string& message) {
  mrobot_msgs::MissionStatus s;
  s.header.stamp = now;
  s.mission = "search";
  s.state = state;
  if (mission_) {
    const double budget = mission_->energyBudget();
    s.progress = state == "COMPLETE"
                     ? 1.0f
                     : static_cast<float>(budget > 0.0 ? std::min(1.0, mission_->energyUsed() / budget) : 0.0);
    s.waypoint_index = static_cast<unsigned>(mission_->planProgress());
    s.waypoint_count = static_cast<unsigned>(mission_->plan().size());
    s.replans = static_cast<unsigned>(mission_->replans());
    s.info_bits = mission_->infoBits();
    s.energy = mission_->energyUsed();
    s.energy_budget = budget;
    s.message = message.empty() ? "looks " + std::to_string(mission_->metrics().cell_visits) + ", expected " +
                                      std::to_string(mission_->expectedBits()) + " bit, rejected detections " +
                                      std::to_string(rejected_)
                                : message;
  } else {
    s.message = message;
  }
  s.rejected_messages = static_cast<unsigned>(rejected_);
  finishStatus(s);
  status_pub_.publish(s);
}

}  // namespace mrobot
