#pragma once
/**
 * @file uav_camera_sim.h
 * Simulated downward (nadir, gimbal-stabilised) UAV camera: renders the configured floating
 * target against water from the UAV's true pose (<uav>/ground_truth/odom, ~vehicle "uav") and
 * publishes <uav>/camera/image_raw (bgr8, image_transport) and <uav>/camera/camera_info at
 * ~rate_hz (sim time), in frame ~frame_id (default <uav>/camera_optical, REP 103 optical axes).
 *
 * ~lockstep (with vehicle_sims' sim_clock_node listing ~hold_client in ~lockstep_clients):
 * frames are due at the multiples of 1 / rate_hz of sim time; the clock is held at each until
 * the frame of the UAV's pose at that time is rendered and published, whatever the wall time
 * it takes, and the ClockHold's `published` counts the images so a consumer can wait for them.
 * Every due frame is rendered (also without subscribers): the noise stream stays the same.
 * Under lockstep a frame is rendered and published by a worker thread, in order: the clock
 * goes on once the frame's pose is taken (its ClockHold count includes the frame at once), so
 * the rendering overlaps the simulation (at most 4 frames ahead); a consumer that needs the
 * image waits for the count, and must queue enough images not to drop one.
 */
#include "vehicle_sims/ros/clock_hold.h"
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include <image_transport/image_transport.h>
#include <mrobot_msgs/ClockHold.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "vehicle_sims/camera_model.h"
#include "vehicle_sims/floating_target.h"
#include "vehicle_sims/target_renderer.h"

namespace vehicle_sims {

class UavCameraSim {
 public:
  /** @throws std::invalid_argument naming a bad parameter (target_truth.*, camera.*, rate_hz). */
  UavCameraSim(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~UavCameraSim();
  UavCameraSim(const UavCameraSim&) = delete;
  UavCameraSim& operator=(const UavCameraSim&) = delete;

 private:
  void onTimer(const ros::TimerEvent&);
  void renderAndPublish();
  /** Renders the frame of `pose` at `stamp` and publishes it (image and camera_info). */
  void render(const ros::Time& stamp, const Pose3& pose);
  void renderLoop();  ///< the lockstep worker: renders the queued frames in order
  /** Lockstep: renders the frame due at the current sim time once the UAV has stepped to it. */
  void lockstepPoll();
  void publishHold(const ros::Time& until);

  ros::NodeHandle nh_;
  CameraModel camera_;
  TargetModel target_;
  RenderConfig render_;
  std::mt19937_64 rng_;
  ros::Subscriber odom_sub_;
  image_transport::CameraPublisher camera_pub_;
  ros::Timer timer_;
  std::optional<std::pair<ros::Time, Pose3>> pose_;
  ros::Time last_stamp_;
  std::string frame_id_;
  bool lockstep_ = false;
  std::string hold_client_ = "uav_camera_sim";
  double vehicle_step_s_ = 0.05;  ///< [s] the UAV simulator's step (its poses are on this grid)
  std::int64_t period_ns_ = 0;
  ros::Time next_frame_;
  std::uint32_t published_ = 0;
  vehicle_sims::ClockHoldPublisher hold_;  // this client's hold on the sim clock
  ros::WallTimer wall_timer_;

  std::mutex queue_mutex_;  // guards queue_ and stop_ (the worker owns rng_ under lockstep)
  std::condition_variable queue_cv_;
  std::deque<std::pair<ros::Time, Pose3>> queue_;  ///< frames taken, not yet rendered
  bool stop_ = false;
  int unpublished_ = 0;  ///< frames taken, not yet published
  std::thread worker_;
  static constexpr int kMaxFramesInFlight = 4;  ///< the clock waits when the worker is this far behind
  static constexpr int kLockstepQueue = 100;    ///< publisher queue under lockstep (> frames in flight)
};

}  // namespace vehicle_sims
