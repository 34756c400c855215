/**
 * apriltag_detector_node: runs the AprilTag 3 detector (tag36h11 by default) on any
 * sensor_msgs/Image topic (`image`, remap a real camera in) and publishes one
 * mrobot_msgs/CellDetection per image on search/detections: detected = at least one tag found
 * (thesis ch. 4 binary search channel, Eq. 4.1). The looked-at cell is the search-grid cell
 * under the vehicle's navigation solution (<vehicle>/odom) at the image's stamp.
 * p_d / p_f carry the camera's measured operating point at the cell's SNR (calibration/{snr,p_d,p_f}
 * params, from camera_roc_study), so a Bayesian belief update uses the sensor's real rates.
 *
 * look_trigger: `every_image` (default; each image is one look, as camera_seabed_sim_node
 * publishes one image per look) or `waypoints` (for a continuous real camera: only the first
 * image stamped at/after the vehicle enters each waypoint of /<vehicle>/waypoints is a look).
 *
 * Callbacks only store; a timer runs detection (house style: callbacks store, timers plan).
 */
#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <cv_bridge/cv_bridge.h>
#include <mrobot_msgs/CellDetection.h>
#include <image_transport/image_transport.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include "search_planner/search_grid.h"
#include "vehicle_sims/ros/param_tree.h"
#include "search_planner/camera_apriltag_detector.h"
#include "search_planner/camera_look_trigger.h"
#include "search_planner/camera_sensor.h"
#include "search_planner/search_grid.h"
#include <vehicle_sims/process_lifetime.h>
#include <vehicle_sims/master_watch.h>

namespace sp = search_planner;

namespace {
struct StampedPose {
  ros::Time stamp;
  double x = 0.0;
  double y = 0.0;
};

struct QueuedImage {
  sensor_msgs::ImageConstPtr msg;
  ros::Time arrived;
};

class AprilTagDetectorNode {
 public:
  AprilTagDetectorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh) {
    const vehicle_sims::ParamSource p = vehicle_sims::paramSource(pnh);
    p.get("vehicle", &vehicle_);
    // relative names (remap to rename): the vehicle's navigation solution, the detections
    const std::string odom_topic = vehicle_ + "/odom";
    const std::string detections_topic = "search/detections";
    p.get("look_trigger", &look_trigger_);
    if (look_trigger_ != "every_image" && look_trigger_ != "waypoints")
      throw std::invalid_argument("look_trigger = '" + look_trigger_ + "' must be every_image or waypoints");
    p.get("max_pose_wait_s", &max_pose_wait_s_);
    p.get("max_pose_gap_s", &max_pose_gap_s_);
    int queue = 10;
    p.get("queue_size", &queue);
    if (!(max_pose_wait_s_ >= 0.0) || !(max_pose_gap_s_ > 0.0) || queue < 1)
      throw std::invalid_argument("max_pose_wait_s must be >= 0, max_pose_gap_s > 0 and queue_size >= 1");
    queue_size_ = static_cast<std::size_t>(queue);

    grid_ = sp::loadSearchGrid(p);  // throws naming the bad field

    sp::AprilTagDetectorConfig dc;
    p.get("family", &dc.family);
    p.get("max_hamming", &dc.max_hamming);
    p.get("min_decision_margin", &dc.min_decision_margin);
    p.get("quad_decimate", &dc.quad_decimate);
    p.get("quad_sigma", &dc.quad_sigma);
    p.get("refine_edges", &dc.refine_edges);
    p.get("decode_sharpening", &dc.decode_sharpening);
    p.get("nthreads", &dc.nthreads);
    detector_ = std::make_unique<sp::AprilTagDetector>(dc);

    double floor = 1e-3;
    p.get("probability_floor", &floor);
    std::vector<double> cs, cd, cf;
    // all three are read, so that a calibration given in part is an error naming what is missing
    const bool has_snr = p.get("calibration.snr", &cs);
    const bool has_p_d = p.get("calibration.p_d", &cd);
    const bool has_p_f = p.get("calibration.p_f", &cf);
    if (has_snr || has_p_d || has_p_f)
      op_ = std::make_unique<sp::CameraOperatingPoint>(cs, cd, cf, floor);  // all three or a named error
    else
      op_ = std::make_unique<sp::CameraOperatingPoint>(sp::defaultCameraOperatingPoint(floor));

    det_pub_ = nh_.advertise<mrobot_msgs::CellDetection>(detections_topic, 50);
    image_transport::ImageTransport it(nh_);
    image_sub_ = it.subscribe("image", 5, &AprilTagDetectorNode::onImage, this);
    odom_sub_ = nh_.subscribe(odom_topic, 100, &AprilTagDetectorNode::onOdom, this);
    if (look_trigger_ == "waypoints")
      wp_sub_ = nh_.subscribe(vehicle_ + "/waypoints", 5, &AprilTagDetectorNode::onWaypoints, this);
    timer_ = nh_.createTimer(ros::Duration(0.02), &AprilTagDetectorNode::onTimer, this);
    ROS_INFO_STREAM("apriltag_detector_node: " << dc.family << " on '" << image_sub_.getTopic() << "', poses from "
                                               << odom_topic << ", publishing " << detections_topic
                                               << ", looks: " << look_trigger_);
  }

 private:
  void onImage(const sensor_msgs::ImageConstPtr& msg) {
    if (queue_.size() >= queue_size_) {
      ROS_WARN_THROTTLE(5.0, "apriltag_detector_node: image queue full, dropping the oldest image");
      queue_.pop_front();
    }
    queue_.push_back({msg, ros::Time::now()});
  }

  void onWaypoints(const mrobot_msgs::WaypointList& msg) {
    std::vector<sp::LookWaypoint> wps;
    for (const auto& w : msg.waypoints)
      wps.push_back({w.position.x, w.position.y, w.position.z, w.acceptance_radius_m});
    try {
      trigger_.setWaypoints(wps);
      armed_.clear();
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM("apriltag_detector_node: rejected waypoint list: " << e.what());
    }
  }

  void onOdom(const nav_msgs::Odometry& msg) {
    const auto& p = msg.pose.pose.position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      ROS_WARN_THROTTLE(5.0, "apriltag_detector_node: ignoring a non-finite odom pose");
      return;
    }
    if (!poses_.empty() && msg.header.stamp < poses_.back().stamp) poses_.clear();  // time jumped back (sim reset)
    poses_.push_back({msg.header.stamp, p.x, p.y});
    if (look_trigger_ == "waypoints" && trigger_.update(p.x, p.y, p.z))
      armed_.push_back(msg.header.stamp);  // the next image at/after this stamp is a look
    while (poses_.size() > 2 && (poses_.back().stamp - poses_.front().stamp).toSec() > 30.0) poses_.pop_front();
  }

  /** Pose at stamp t: interpolated if bracketed, else the nearest within max_pose_gap_s. */
  bool poseAt(const ros::Time& t, double* x, double* y) const {
    if (poses_.empty()) return false;
    auto it = std::lower_bound(poses_.begin(), poses_.end(), t,
                               [](const StampedPose& p, const ros::Time& s) { return p.stamp < s; });
    if (it != poses_.end() && it != poses_.begin()) {
      const StampedPose& b = *it;
      const StampedPose& a = *(it - 1);
      const double span = (b.stamp - a.stamp).toSec();
      const double w = span > 0.0 ? (t - a.stamp).toSec() / span : 0.0;
      if (span <= max_pose_gap_s_) {
        *x = a.x + w * (b.x - a.x);
        *y = a.y + w * (b.y - a.y);
        return true;
      }
    }
    const StampedPose& n = it == poses_.end() ? poses_.back() : *it;
    if (std::fabs((n.stamp - t).toSec()) > max_pose_gap_s_) return false;
    *x = n.x;
    *y = n.y;
    return true;
  }

  void onTimer(const ros::TimerEvent&) {
    while (!queue_.empty()) {
      const QueuedImage& q = queue_.front();
      const ros::Time stamp = q.msg->header.stamp;
      const bool pose_after = !poses_.empty() && poses_.back().stamp >= stamp;
      if (!pose_after && (ros::Time::now() - q.arrived).toSec() < max_pose_wait_s_)
        return;  // wait for the pose at the image's stamp
      process(*q.msg);
      queue_.pop_front();
    }
  }

  void process(const sensor_msgs::Image& msg) {
    if (look_trigger_ == "waypoints") {
      // A continuous camera: only the first image at/after each waypoint arrival is a look.
      if (armed_.empty() || msg.header.stamp < armed_.front()) return;
      while (!armed_.empty() && armed_.front() <= msg.header.stamp) armed_.pop_front();
    }
    double x = 0.0, y = 0.0;
    if (!poseAt(msg.header.stamp, &x, &y)) {
      ROS_WARN_STREAM_THROTTLE(5.0, "apriltag_detector_node: no vehicle pose within "
                                        << max_pose_gap_s_ << " s of the image stamp; dropped");
      return;
    }
    const int cell = grid_->cellAt(x, y);
    if (cell < 0) {
      ROS_WARN_STREAM_THROTTLE(
          5.0, "apriltag_detector_node: image taken at (" << x << ", " << y << ") outside the search grid; dropped");
      return;
    }
    cv_bridge::CvImageConstPtr cv;
    std::vector<sp::TagDetection> tags;
    try {
      cv = cv_bridge::toCvShare(msg, nullptr, sensor_msgs::image_encodings::MONO8);
      tags = detector_->detect(cv->image);
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM_THROTTLE(5.0, "apriltag_detector_node: bad image (encoding '" << msg.encoding << "', "
                                                                                     << msg.width << "x" << msg.height
                                                                                     << "): " << e.what());
      return;
    }
    mrobot_msgs::CellDetection d;
    d.header.stamp = msg.header.stamp;
    d.header.frame_id = "map";
    d.vehicle = vehicle_;
    d.cell_index = static_cast<std::uint32_t>(cell);
    d.ix = static_cast<std::uint32_t>(grid_->ix(cell));
    d.iy = static_cast<std::uint32_t>(grid_->iy(cell));
    d.detected = !tags.empty();
    d.pass_count = ++passes_[d.cell_index];
    d.snr = grid_->snr(cell);
    d.p_d = op_->pD(d.snr);
    d.p_f = op_->pF(d.snr);
    det_pub_.publish(d);
    std::string ids;
    for (const auto& t : tags) ids += " " + std::to_string(t.id);
    ROS_DEBUG_STREAM("apriltag_detector_node: cell " << cell << " pass " << d.pass_count
                                                     << (d.detected ? " tags:" + ids : std::string(" no tag")));
  }

  ros::NodeHandle nh_;
  std::string vehicle_ = "uuv1";
  std::string look_trigger_ = "every_image";
  sp::WaypointLookTrigger trigger_;
  std::deque<ros::Time> armed_;
  double max_pose_wait_s_ = 0.5;
  double max_pose_gap_s_ = 1.0;
  std::size_t queue_size_ = 10;
  std::unique_ptr<sp::SearchGrid> grid_;
  std::unique_ptr<sp::AprilTagDetector> detector_;
  std::unique_ptr<sp::CameraOperatingPoint> op_;
  std::deque<StampedPose> poses_;
  std::deque<QueuedImage> queue_;
  std::map<std::uint32_t, std::uint32_t> passes_;
  ros::Publisher det_pub_;
  image_transport::Subscriber image_sub_;
  ros::Subscriber odom_sub_, wp_sub_;
  ros::Timer timer_;
};
}  // namespace

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();  // roslaunch killed (even -9): this node shuts down too
  vehicle_sims::watchMaster();    // a restarted master: this node registers again
  ros::init(argc, argv, "apriltag_detector_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::unique_ptr<AprilTagDetectorNode> node;
  try {
    node = std::make_unique<AprilTagDetectorNode>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("apriltag_detector_node: bad configuration: " << e.what());
    ros::requestShutdown();
    return 1;
  }
  ros::spin();
  return 0;
}
