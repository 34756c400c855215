#include "search_sensor.h"

#include <mrobot_msgs/CellDetection.h>
#include <vehicle_sims/ros/param_tree.h>
#include <vehicle_sims/waypoint_validation.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <stdexcept>

namespace world_sims {
SearchSensorNode::SearchSensorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  const vehicle_sims::ParamSource p = vehicle_sims::paramSource(pnh);
  uuv_ = "uuv1";
  frame_id_ = "map";
  default_radius_m_ = 5.0;
  p.get("uuv", &uuv_);
  p.get("frame_id", &frame_id_);
  p.get("default_acceptance_radius_m", &default_radius_m_);
  if (!(default_radius_m_ > 0.0)) vehicle_sims::configError(p.where("default_acceptance_radius_m"), "must be > 0");
  int seed = 0;
  p.get("seed", &seed);
  if (seed < 0) vehicle_sims::configError(p.where("seed"), "must be >= 0");
  std::string config_file;
  p.get("config", &config_file);
  config_ = config_file.empty() ? search_planner::MissionConfig() : search_planner::loadMissionConfig(config_file);
  std::string overlay_file;  // a second file laid over ~config (e.g. a smaller test grid)
  p.get("overlay", &overlay_file);
  if (!overlay_file.empty()) config_ = search_planner::loadMissionConfig(overlay_file, config_);
  p.get("env", &config_.env);
  p.get("target_prior", &config_.target_prior);
  search_planner::validate(config_);
  grid_ = std::make_unique<search_planner::SearchGrid>(search_planner::makeSearchGrid(config_.env, config_.grid));
  const std::uint64_t s = static_cast<std::uint64_t>(seed);
  sensor_ = std::make_unique<search_planner::RocSensor>(
      *grid_, search_planner::placeTargets(grid_->cellCount(), s, config_.target_prior), s, config_.payout.nu,
      config_.target_prior);
  // relative names (remap to rename); the world's sensor looks from the vehicle's true pose
  det_pub_ = nh.advertise<mrobot_msgs::CellDetection>("search/detections", 100);
  truth_pub_ = nh.advertise<visualization_msgs::MarkerArray>("search/truth", 1, true);
  odom_sub_ = nh.subscribe(uuv_ + "/ground_truth/odom", 50, &SearchSensorNode::onOdom, this);
  wp_sub_ = nh.subscribe(uuv_ + "/waypoints", 10, &SearchSensorNode::onWaypoints, this);
  // The look happens when the vehicle reaches the cell centre: from its waypoint_reached echo
  // (exact, even when odometry is published less often than the vehicle steps) or, for a
  // vehicle without the echo, from the odometry entering the acceptance radius.
  reached_sub_ = nh.subscribe(uuv_ + "/waypoint_reached", 100, &SearchSensorNode::onReached, this);
  publishTruth();
  int targets = 0;
  for (auto t : sensor_->truth()) targets += t;
  ROS_INFO_STREAM("search_sensor: env " << config_.env << ", " << grid_->nx() << "x" << grid_->ny() << " cells, seed "
                                        << seed << ", " << targets << " targets");
}

void SearchSensorNode::onWaypoints(const mrobot_msgs::WaypointList::ConstPtr& msg) {
  if (!msg->vehicle.empty() && msg->vehicle != uuv_) return;
  std::vector<int> cells;
  // The simulator's own check of a waypoint list (vehicle_sims::validateWaypoint): a list the
  // vehicle refuses is refused here too, so the sensor never waits for looks that cannot come.
  for (std::size_t i = 0; i < msg->waypoints.size(); ++i) {
    const auto& m = msg->waypoints[i];
    vehicle_sims::Waypoint w;
    w.x = m.position.x;
    w.y = m.position.y;
    w.z = m.position.z;
    w.acceptance_radius_m = m.acceptance_radius_m;
    w.speed_mps = m.speed_mps;
    try {
      vehicle_sims::validateWaypoint(w, "waypoints[" + std::to_string(i) + "]");
    } catch (const std::invalid_argument& e) {
      ROS_ERROR_STREAM("search_sensor: waypoint list rejected: " << e.what());
      return;
    }
  }
  for (const auto& w : msg->waypoints) {
    const int c = grid_->cellAt(w.position.x, w.position.y);
    if (c < 0) {
      ROS_ERROR_STREAM("search_sensor: waypoint " << w.index << " at (" << w.position.x << ", " << w.position.y
                                                  << ") is outside the search grid; list rejected");
      return;
    }
    cells.push_back(c);
  }
  list_ = *msg;
  cells_ = cells;
  next_ = 0;
  sensor_->beginSegment(cells_);  // one list = one planning segment
}

void SearchSensorNode::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  const auto& p = msg->pose.pose.position;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
    ROS_WARN_THROTTLE(5.0, "search_sensor: non-finite odometry ignored");
    return;
  }
  while (next_ < cells_.size()) {
    const auto& w = list_.waypoints[next_];
    const double r = w.acceptance_radius_m > 0.0 ? w.acceptance_radius_m : default_radius_m_;
    const double d =
        std::sqrt((p.x - w.position.x) * (p.x - w.position.x) + (p.y - w.position.y) * (p.y - w.position.y) +
                  (p.z - w.position.z) * (p.z - w.position.z));
    if (d > r) break;
    takeLooks(next_, msg->header.stamp);
  }
}

void SearchSensorNode::onReached(const mrobot_msgs::Waypoint::ConstPtr& msg) {
  if (!msg->vehicle.empty() && msg->vehicle != uuv_) return;
  const std::size_t k = msg->index;
  if (k < next_ || k >= cells_.size()) return;  // already looked at, or an echo of an older list
  const auto& w = list_.waypoints[k];
  if (std::abs(w.position.x - msg->position.x) > 1e-3 || std::abs(w.position.y - msg->position.y) > 1e-3)
    return;  // an echo of an older list with the same index
  takeLooks(k, msg->header.stamp);
}

void SearchSensorNode::takeLooks(std::size_t last, const ros::Time& stamp) {
  while (next_ <= last && next_ < cells_.size()) {
    const int cell = cells_[next_++];
    const search_planner::Look l = sensor_->look(cell);
    mrobot_msgs::CellDetection out;
    out.header.stamp = stamp;
    out.header.frame_id = frame_id_;
    out.vehicle = uuv_;
    out.cell_index = static_cast<std::uint32_t>(cell);
    out.ix = static_cast<std::uint32_t>(grid_->ix(cell));
    out.iy = static_cast<std::uint32_t>(grid_->iy(cell));
    out.detected = l.detected;
    out.pass_count = static_cast<std::uint32_t>(l.pass_count);
    out.p_d = l.p_d;
    out.p_f = l.p_f;
    out.snr = l.snr;
    det_pub_.publish(out);
  }
}

void SearchSensorNode::publishTruth() {
  visualization_msgs::MarkerArray arr;
  const auto& truth = sensor_->truth();
  for (int c = 0; c < grid_->cellCount(); ++c) {
    if (!truth[static_cast<std::size_t>(c)]) continue;
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id_;
    m.header.stamp = ros::Time(0);
    m.ns = "search_truth";
    m.id = c;
    m.type = visualization_msgs::Marker::CUBE;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = grid_->centreX(c);
    m.pose.position.y = grid_->centreY(c);
    m.pose.position.z = 0.0;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = 0.3 * grid_->config().cell_size_m;
    m.scale.z = 1.0;
    m.color.r = 1.0;
    m.color.a = 0.8;
    arr.markers.push_back(m);
  }
  truth_pub_.publish(arr);
}

}  // namespace world_sims
