#include "camera_seabed_sim.h"

#include <cmath>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include "search_planner/search_grid.h"
#include "vehicle_sims/ros/param_tree.h"

#include "vehicle_sims/angles.h"

namespace sp = search_planner;

namespace world_sims {

// Flat parameter reads (grid, targets, camera) and then the topics: long, not complex.
CameraSeabedSim::CameraSeabedSim(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh) {
  const vehicle_sims::ParamSource p = vehicle_sims::paramSource(pnh);
  p.get("vehicle", &vehicle_);

  grid_ = sp::loadSearchGrid(p);  // throws naming the bad field

  int seed = 1;
  p.get("seed", &seed);
  seed_ = static_cast<std::uint64_t>(seed);
  occupied_.assign(static_cast<std::size_t>(grid_->cellCount()), 0);
  std::vector<int> cells;
  if (p.get("target_cells", &cells)) {
    for (int c : cells) {
      grid_->checkCell(c);  // std::out_of_range naming the cell
      occupied_[static_cast<std::size_t>(c)] = 1;
    }
  } else {
    double prior = 0.5;
    p.get("occupancy_prior", &prior);
    occupied_ = sp::placeTargets(grid_->cellCount(), seed_, prior);
  }

  sp::CameraConfig& c = camera_;
  double hfov_deg = c.hfov_rad * 180.0 / vehicle_sims::kPi;
  p.get("camera.width_px", &c.width_px);
  p.get("camera.height_px", &c.height_px);
  p.get("camera.altitude_m", &c.altitude_m);
  p.get("camera.hfov_deg", &hfov_deg);
  c.hfov_rad = hfov_deg * vehicle_sims::kPi / 180.0;
  p.get("camera.tag_size_m", &c.tag_size_m);
  p.get("camera.noise_sigma_at_snr1", &c.noise_sigma_at_snr1);
  p.get("camera.contrast_snr_half", &c.contrast_snr_half);
  p.get("camera.blur_sigma_max_px", &c.blur_sigma_max_px);
  // Same rendering (and per-look seeding) as the batch harness's CameraSensor.
  sensor_ = std::make_unique<sp::CameraSensor>(*grid_, occupied_, seed_, c, sp::AprilTagDetectorConfig(),
                                               sp::defaultCameraOperatingPoint());

  const sp::GridConfig& g = grid_->config();
  std::string occ;
  for (int i = 0; i < grid_->cellCount(); ++i)
    if (occupied_[static_cast<std::size_t>(i)] != 0) occ += std::to_string(i) + " ";
  ROS_INFO_STREAM("camera_seabed_sim: " << vehicle_ << ", grid " << g.nx << "x" << g.ny << " x " << g.cell_size_m
                                        << " m, footprint " << c.footprintWidthM() << " m, tag " << c.tag_size_m
                                        << " m, targets in cells [ " << occ << "]");

  // relative names (remap to rename); the world renders from the vehicle's true pose
  const std::string& ns = vehicle_;
  image_transport::ImageTransport it(nh_);
  camera_pub_ = it.advertiseCamera(ns + "/camera/image_raw", 10);
  odom_sub_ = nh_.subscribe(ns + "/ground_truth/odom", 50, &CameraSeabedSim::onOdom, this);
  wp_sub_ = nh_.subscribe(ns + "/waypoints", 5, &CameraSeabedSim::onWaypoints, this);
  timer_ = nh_.createTimer(ros::Duration(0.02), &CameraSeabedSim::onTimer, this);
}

void CameraSeabedSim::onWaypoints(const mrobot_msgs::WaypointList& msg) {
  if (!msg.vehicle.empty() && msg.vehicle != vehicle_) {
    ROS_WARN_STREAM_THROTTLE(5.0, "camera_seabed_sim: ignoring waypoints for vehicle '" << msg.vehicle << "'");
    return;
  }
  std::vector<sp::LookWaypoint> wps;
  for (const auto& w : msg.waypoints) wps.push_back({w.position.x, w.position.y, w.position.z, w.acceptance_radius_m});
  try {
    trigger_.setWaypoints(wps);
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("camera_seabed_sim: rejected waypoint list: " << e.what());
  }
}

void CameraSeabedSim::onOdom(const nav_msgs::Odometry& msg) {
  const auto& p = msg.pose.pose.position;
  if (!trigger_.update(p.x, p.y, p.z)) return;
  const int cell = grid_->cellAt(p.x, p.y);
  if (cell < 0) {
    ROS_WARN_STREAM_THROTTLE(5.0, "camera_seabed_sim: look at (" << p.x << ", " << p.y << ") is outside the grid");
    return;
  }
  pending_.push_back({msg.header.stamp, cell});
}

void CameraSeabedSim::onTimer(const ros::TimerEvent&) {
  while (!pending_.empty()) {
    const PendingLook look = pending_.front();
    pending_.pop_front();
    const auto cell = static_cast<std::uint32_t>(look.cell);
    const std::uint32_t pass = ++passes_[cell];
    cv_bridge::CvImage out;
    out.header.stamp = look.stamp;
    out.header.frame_id = vehicle_ + "/camera_optical";
    out.encoding = sensor_msgs::image_encodings::MONO8;
    try {
      out.image = sensor_->renderLook(look.cell, pass);  // the same seed gives the same n-th image of a cell
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM("camera_seabed_sim: render failed for cell " << cell << ": " << e.what());
      continue;
    }
    camera_pub_.publish(*out.toImageMsg(), cameraInfo(out.header));
    ROS_DEBUG_STREAM("camera_seabed_sim: look " << pass << " at cell " << cell << " (snr " << grid_->snr(look.cell)
                                                << (occupied_[cell] != 0 ? ", target)" : ", empty)"));
  }
}

sensor_msgs::CameraInfo CameraSeabedSim::cameraInfo(const std_msgs::Header& header) const {
  const sp::CameraConfig& c = camera_;
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = static_cast<std::uint32_t>(c.width_px);
  info.height = static_cast<std::uint32_t>(c.height_px);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  const double f = c.focalLengthPx();
  info.K = {f, 0.0, c.width_px / 2.0, 0.0, f, c.height_px / 2.0, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {f, 0.0, c.width_px / 2.0, 0.0, 0.0, f, c.height_px / 2.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}

}  // namespace world_sims
