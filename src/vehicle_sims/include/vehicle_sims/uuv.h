#pragma once
/**
 * @file uuv.h
 * Kinematic UUV: rate-limited unicycle in the horizontal plane, depth-rate-limited z,
 * navigating (steering and accepting waypoints) on its dead-reckoning estimate.
 */
#include <random>

#include <Eigen/Core>

#include "vehicle_sims/dead_reckoning.h"
#include "vehicle_sims/unicycle.h"
#include "vehicle_sims/vehicle.h"

namespace vehicle_sims {

class Uuv : public Vehicle {
 public:
  /**
   * @param rng injected generator for the dead-reckoning drift.
   * @throws std::invalid_argument if config or initial pose are invalid.
   */
  Uuv(std::string name, const UuvConfig& config, const Pose& initial, std::mt19937_64 rng);

  VehicleType type() const override { return VehicleType::Uuv; }
  /** Dead-reckoning estimate: (x, y) from DR, z from the (perfect) depth sensor, yaw from the gyro (truth). */
  Pose estimatedPose() const override;
  Twist estimatedTwist() const override { return est_twist_; }
  /** [m] 1-sigma of the largest axis of the DR covariance. */
  double estimateSigma() const override { return dr_.sigma(); }
  /** [m^2] 2x2 horizontal covariance of the DR estimate. */
  const Eigen::Matrix2d& estimateCovariance() const { return dr_.covariance(); }
  /** [m] horizontal distance between estimate and truth. */
  double estimateError() const;

  /**
   * Correct the DR estimate with a horizontal range from a beacon (see DeadReckoning::applyRangeFix).
   * @return innovation [m]. @throws std::invalid_argument for bad input.
   */
  double applyRangeFix(const Eigen::Vector2d& beacon_xy, double horizontal_range_m, double sigma_m);
  /**
   * Same with a 3D slant range from a beacon at depth: the horizontal range is
   * sqrt(max(r^2 - dz^2, 0)) with dz from the depth sensor, and its sigma is scaled by
   * r / max(r_h, sigma) (first-order propagation).
   */
  double applyRangeFix3d(const Eigen::Vector3d& beacon, double slant_range_m, double sigma_m);

  /** [m/s] current surge speed. */
  double speed() const { return speed_; }
  const UuvConfig& config() const { return cfg_; }

 protected:
  void doStep(double dt_s) override;
  Pose navigationPose() const override { return estimatedPose(); }
  void checkWaypoint(const Waypoint& wp, const std::string& field) const override;
  void checkPose(const Pose& pose) const override;
  void onReset() override;

 private:
  UuvConfig cfg_;
  UnicycleLimits limits_;
  DeadReckoning dr_;
  double speed_ = 0.0;
  Twist est_twist_;
};

}  // namespace vehicle_sims
