#pragma once
/**
 * @file camera_seabed_sim.h
 * CameraSeabedSim, the class of camera_seabed_sim_node: simulated downward UUV camera for the
 * search mission's `camera` sensor mode (thesis section 4.3: AprilTags label the targets in the camera's FOV).
 *
 * When the UUV (truth <vehicle>/ground_truth/odom) enters the acceptance radius of the next waypoint of
 * its current /<vehicle>/waypoints list it takes one look: it renders the seabed footprint
 * under the vehicle with the cell's target tag (tag36h11 id = cell_index mod 587) if the cell
 * is occupied, degraded by the cell's SNR, and publishes it as sensor_msgs/Image (mono8) on
 * /<vehicle>/camera/image_raw with header.stamp = the odom stamp of the look and
 * header.frame_id = <vehicle>/camera_optical, plus a matching camera_info. apriltag_detector_node turns
 * each image into a mrobot_msgs/CellDetection.
 *
 * Params (private): vehicle, nx, ny, cell_size_m, origin_x_m, origin_y_m, snr_env, snr,
 * target_cells, seed, occupancy_prior, camera/{width_px, height_px, altitude_m, hfov_deg,
 * tag_size_m, noise_sigma_at_snr1, contrast_snr_half, blur_sigma_max_px}. See
 * docs/fidelity/search_planner.md, "Camera sensor mode".
 */
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <image_transport/image_transport.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <std_msgs/Header.h>

#include "search_planner/camera_look_trigger.h"
#include "search_planner/camera_seabed_renderer.h"
#include "search_planner/camera_sensor.h"
#include "search_planner/search_grid.h"

namespace world_sims {

/** A look taken at a waypoint, rendered on the next timer tick. */
struct PendingLook {
  ros::Time stamp;
  int cell = -1;
};

class CameraSeabedSim {
 public:
  /** @throws std::invalid_argument / std::out_of_range naming a bad parameter. */
  explicit CameraSeabedSim(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  void onWaypoints(const mrobot_msgs::WaypointList& msg);
  void onOdom(const nav_msgs::Odometry& msg);
  void onTimer(const ros::TimerEvent&);
  sensor_msgs::CameraInfo cameraInfo(const std_msgs::Header& header) const;

  ros::NodeHandle nh_;
  std::string vehicle_ = "uuv1";
  std::unique_ptr<search_planner::SearchGrid> grid_;
  search_planner::CameraConfig camera_;
  std::unique_ptr<search_planner::CameraSensor> sensor_;
  std::vector<std::uint8_t> occupied_;
  std::uint64_t seed_ = 1;
  search_planner::WaypointLookTrigger trigger_;
  std::deque<PendingLook> pending_;
  std::map<std::uint32_t, std::uint32_t> passes_;
  image_transport::CameraPublisher camera_pub_;
  ros::Subscriber odom_sub_, wp_sub_;
  ros::Timer timer_;
};

}  // namespace world_sims
