#include "ros/uav_camera_sim.h"

#include <cmath>
#include <stdexcept>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include "vehicle_sims/ros/conversions.h"
#include "vehicle_sims/ros/param_tree.h"

namespace vehicle_sims {

UavCameraSim::UavCameraSim(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh) {
  const ParamSource p = paramSource(pnh);
  camera_ = loadCameraModel(p);
  target_ = loadTargetModel(p);
  int seed = 7;
  double rate_hz = 2.0, noise = render_.noise_sigma;
  p.get("seed", &seed);
  p.get("rate_hz", &rate_hz);
  p.get("noise_sigma", &noise);
  p.get("frame_id", &frame_id_);
  if (!(rate_hz > 0.0)) throw std::invalid_argument("parameter " + pnh.resolveName("rate_hz") + " must be > 0");
  if (!(noise >= 0.0)) throw std::invalid_argument("parameter " + pnh.resolveName("noise_sigma") + " must be >= 0");
  render_.noise_sigma = noise;
  rng_.seed(static_cast<std::uint64_t>(seed));
  std::string vehicle = "uav";
  p.get("vehicle", &vehicle);
  if (frame_id_.empty()) frame_id_ = vehicle + "/camera_optical";
  p.get("lockstep", &lockstep_);
  p.get("hold_client", &hold_client_);
  p.get("vehicle_step_s", &vehicle_step_s_);
  if (!(vehicle_step_s_ > 0.0) || !std::isfinite(vehicle_step_s_))
    throw std::invalid_argument("parameter " + pnh.resolveName("vehicle_step_s") + " must be > 0");
  if (lockstep_ && hold_client_.empty())
    throw std::invalid_argument("parameter " + pnh.resolveName("hold_client") + " must not be empty");
  // the world renders what the camera sees from where the UAV truly is
  odom_sub_ = nh_.subscribe<nav_msgs::Odometry>(
      vehicle + "/ground_truth/odom", 10,
      [this](const nav_msgs::OdometryConstPtr& m) {
        Pose3 pose;
        if (poseFromOdom(*m, &pose)) pose_ = std::make_pair(m->header.stamp, pose);
        if (lockstep_) lockstepPoll();  // a frame waiting for this pose goes out at once
      },
      ros::VoidConstPtr(), lockstep_ ? ros::TransportHints().tcpNoDelay() : ros::TransportHints());
  image_transport::ImageTransport it(nh_);
  // under lockstep every frame counts (a consumer waits for it): room for all in flight
  camera_pub_ = it.advertiseCamera(vehicle + "/camera/image_raw", lockstep_ ? kLockstepQueue : 2);
  if (lockstep_) {
    period_ns_ = std::llround(1e9 / rate_hz);
    next_frame_.fromNSec(static_cast<std::uint64_t>(period_ns_));
    hold_.advertise(nh_, hold_client_);
    worker_ = std::thread(&UavCameraSim::renderLoop, this);
    // Polls on wall time: the clock waits for this node, so a sim-time timer would never fire.
    wall_timer_ = nh_.createWallTimer(ros::WallDuration(0.001), [this](const ros::WallTimerEvent&) { lockstepPoll(); });
  } else {
    timer_ = nh_.createTimer(ros::Duration(1.0 / rate_hz), &UavCameraSim::onTimer, this);
  }
  ROS_INFO_STREAM("uav_camera_sim: " << camera_.width_px << "x" << camera_.height_px << " px, target '" << target_.name
                                     << "' " << target_.length_m << " x " << target_.width_m << " m at ("
                                     << target_.pose.position.x() << ", " << target_.pose.position.y() << ")");
}

UavCameraSim::~UavCameraSim() {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stop_ = true;
  }
  queue_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void UavCameraSim::renderLoop() {
  for (;;) {
    std::pair<ros::Time, Pose3> frame;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      queue_cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      frame = queue_.front();
      queue_.pop_front();
    }
    render(frame.first, frame.second);
    std::lock_guard<std::mutex> lock(queue_mutex_);
    --unpublished_;
  }
}

void UavCameraSim::onTimer(const ros::TimerEvent&) {
  if (!pose_ || pose_->first <= last_stamp_) return;
  if (camera_pub_.getNumSubscribers() == 0) return;
  renderAndPublish();
}

void UavCameraSim::publishHold(const ros::Time& until) { hold_.hold(until, published_); }

void UavCameraSim::lockstepPoll() {
  const ros::Time now = ros::Time::now();
  if (now.isZero()) return;
  while (now >= next_frame_) {
    // the UAV's state at the frame time: the last step of its grid at or before it
    const auto step_ns = static_cast<std::uint64_t>(std::llround(vehicle_step_s_ * 1e9));
    ros::Time grid;
    grid.fromNSec(next_frame_.toNSec() / step_ns * step_ns);
    if (!pose_ || pose_->first < grid) break;  // not stepped there yet: hold on
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      if (unpublished_ >= kMaxFramesInFlight) break;  // the worker is behind: hold on
    }
    if (pose_->first > last_stamp_) {
      last_stamp_ = pose_->first;
      if (pose_->second.position.z() > target_.height_m + 0.05) {  // else the camera is at or below the deck
        {
          std::lock_guard<std::mutex> lock(queue_mutex_);
          queue_.push_back(*pose_);
          ++unpublished_;
        }
        queue_cv_.notify_one();
        ++published_;  // counted now: the clock may go on while the worker renders it
      }
    }
    next_frame_.fromNSec(next_frame_.toNSec() + static_cast<std::uint64_t>(period_ns_));
  }
  publishHold(next_frame_);
}

void UavCameraSim::renderAndPublish() {
  last_stamp_ = pose_->first;
  if (pose_->second.position.z() <= target_.height_m + 0.05) return;  // camera at or below the deck
  render(pose_->first, pose_->second);
  ++published_;
}

void UavCameraSim::render(const ros::Time& stamp, const Pose3& pose) {
  cv_bridge::CvImage img;
  img.header.stamp = stamp;
  img.header.frame_id = frame_id_;
  img.encoding = sensor_msgs::image_encodings::BGR8;
  img.image = renderNadirImage(camera_, pose, target_, rng_, render_);
  camera_pub_.publish(*img.toImageMsg(), toCameraInfo(camera_, stamp, frame_id_));
}

}  // namespace vehicle_sims
