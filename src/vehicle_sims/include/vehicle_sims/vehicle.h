#pragma once
/**
 * @file vehicle.h
 * Common base of all kinematic vehicle models: time keeping, the waypoint plan, acceptance
 * events and the step() entry point. ROS-free; time is double seconds.
 */
#include <cstddef>
#include <string>
#include <vector>

#include "vehicle_sims/config.h"
#include "vehicle_sims/types.h"

namespace vehicle_sims {

/**
 * A simulated vehicle. Sequence of one step(dt): the model computes its command from the
 * current waypoint (or its own command mode), integrates its kinematics over dt with its
 * rate limits, then every waypoint whose acceptance radius contains the navigation pose
 * (the dead-reckoning estimate for a UUV, the truth otherwise) is reported and skipped
 * (mRobot's "acquired" rule, thesis ch. 3 Fig. 3.2).
 */
class Vehicle {
 public:
  virtual ~Vehicle() = default;
  Vehicle(const Vehicle&) = delete;
  Vehicle& operator=(const Vehicle&) = delete;

  /** Vehicle name (tf prefix, ROS namespace). */
  const std::string& name() const { return name_; }
  /** Model kind. */
  virtual VehicleType type() const = 0;

  /**
   * Advance the model by dt_s seconds.
   * @throws std::invalid_argument if dt_s is not finite and > 0.
   */
  void step(double dt_s);

  /** True pose in `map`. */
  const Pose& truePose() const { return pose_; }
  /** True world-frame velocity during the last step. */
  const Twist& trueTwist() const { return twist_; }
  /** The vehicle's own navigation estimate (UUV: dead reckoning; others: the truth). */
  virtual Pose estimatedPose() const { return pose_; }
  /** Velocity of the navigation estimate during the last step (UUV adds the DR drift). */
  virtual Twist estimatedTwist() const { return twist_; }
  /** [m] 1-sigma horizontal uncertainty of estimatedPose() (0 for perfectly navigated vehicles). */
  virtual double estimateSigma() const { return 0.0; }

  /** [s] simulated time since construction (reset() does not rewind it). */
  double time() const { return time_s_; }
  /** [m] length of the true path travelled (3D) since construction. */
  double distanceTravelled() const { return distance_m_; }

  /**
   * Replace the plan by `waypoints` (an empty list clears it). Speeds above the vehicle's
   * maximum are clamped when flown.
   * @throws std::invalid_argument naming the waypoint index and field for NaN/inf
   *         coordinates, a z outside the vehicle's envelope, or an unsupported vehicle.
   *         On throw the previous plan is kept.
   */
  void setWaypoints(std::vector<Waypoint> waypoints);
  /** Drop the plan; the vehicle slows to its minimum speed and holds. */
  void clearWaypoints();
  /** The current plan (as set, including already reached waypoints). */
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  /** Position in waypoints() of the waypoint being pursued; == waypoints().size() when done. */
  std::size_t currentWaypointIndex() const { return wp_index_; }
  /** True while a waypoint remains to be reached. */
  bool hasActiveWaypoint() const { return wp_index_ < waypoints_.size(); }
  /** The waypoint being pursued. @throws std::out_of_range if none. */
  const Waypoint& currentWaypoint() const;
  /** Effective acceptance radius [m] of `wp` (its own if > 0, else the vehicle default). */
  double acceptanceRadius(const Waypoint& wp) const;
  /** [m] distance used for acceptance between the navigation pose and wp (3D or planar). */
  virtual double acceptanceDistance(const Pose& nav, const Waypoint& wp) const;

  /** Reached events since the last call (oldest first); clears the queue. */
  std::vector<WaypointReached> takeReachedEvents();
  /** Number of events waiting in the queue. */
  std::size_t pendingReachedEvents() const { return events_.size(); }

  /**
   * Teleport to `pose`, stop, clear the plan and re-initialise the navigation estimate
   * (UUV: estimate = truth, sigma = initial sigma).
   * @throws std::invalid_argument for non-finite values or a z outside the envelope.
   */
  void reset(const Pose& pose);

 protected:
  Vehicle(std::string name, const Pose& initial, double default_acceptance_radius_m);

  /** Integrate the model over dt (> 0) and set pose_ / twist_. */
  virtual void doStep(double dt_s) = 0;
  /** Pose used for waypoint acceptance and steering (UUV: its estimate). */
  virtual Pose navigationPose() const { return pose_; }
  /** Throws std::invalid_argument (field prefix given) if wp is outside this vehicle's envelope. */
  virtual void checkWaypoint(const Waypoint& wp, const std::string& field) const;
  /** Throws if the pose is not acceptable for reset(). */
  virtual void checkPose(const Pose& pose) const;
  /** Called after the plan changed (new list or cleared). */
  virtual void onPlanChanged() {}
  /** Called by reset() after the pose was set and the plan cleared. */
  virtual void onReset() {}

  Pose pose_;
  Twist twist_;

 private:
  void acceptWaypoints();

  std::string name_;
  double default_radius_m_;
  double time_s_ = 0.0;
  double distance_m_ = 0.0;
  std::vector<Waypoint> waypoints_;
  std::size_t wp_index_ = 0;
  std::vector<WaypointReached> events_;
};

}  // namespace vehicle_sims
