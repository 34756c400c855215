#pragma once
/**
 * @file dead_reckoning.h
 * Dead-reckoning (DR) navigation estimate of a UUV: an error that grows with the distance
 * travelled plus an EKF-style horizontal covariance, corrected by acoustic range fixes.
 */
#include <random>

#include <Eigen/Core>

#include "vehicle_sims/config.h"

namespace vehicle_sims {

/**
 * Horizontal DR estimate. Error model per step with true horizontal displacement d
 * (|d| = ds): estimate += d + drift_fraction * ds * [cos phi, sin phi];
 * phi += direction_walk * sqrt(ds) * N(0,1). On a path along which phi stays constant the
 * error is exactly drift_fraction * distance (thesis ch. 1: INS drift 2-5 % of distance).
 * Uncertainty: each principal 1-sigma axis of the 2x2 covariance P grows by
 * drift_fraction * ds (linear-in-distance sigma, matching the error model's growth rate).
 */
class DeadReckoning {
 public:
  /** @param rng injected generator (seeded by the caller; same seed -> same drift). */
  DeadReckoning(const DeadReckoningConfig& config, std::mt19937_64 rng);

  /** Estimate := (x, y), P := initial_sigma^2 I; draws a new drift direction phi ~ U(-pi, pi]. */
  void reset(double x, double y);
  /** Add the true horizontal displacement (dx, dy) [m] of one step plus the DR drift. */
  void propagate(double dx_m, double dy_m);

  /**
   * EKF update with a horizontal range from a beacon: h(p) = |p - b|, H = u^T with
   * u = (p - b)/|p - b|; S = u^T P u + sigma^2, K = P u / S, p += K (r - h(p)),
   * P = (I - K u^T) P. With isotropic P this moves the estimate along the beacon->estimate
   * line towards the measured range circle by the fraction P/(P + sigma^2).
   * @param beacon_xy [m] beacon position (map)
   * @param range_m   [m] measured horizontal range (>= 0)
   * @param sigma_m   [m] 1-sigma range noise (> 0)
   * @return the innovation r - h(p) [m]; 0 if the estimate sits on the beacon (no update).
   * @throws std::invalid_argument for non-finite inputs, negative range or sigma <= 0.
   */
  double applyRangeFix(const Eigen::Vector2d& beacon_xy, double range_m, double sigma_m);

  /** [m] current horizontal estimate. */
  const Eigen::Vector2d& estimate() const { return est_; }
  /** [m^2] horizontal covariance of the estimate. */
  const Eigen::Matrix2d& covariance() const { return cov_; }
  /** [m] 1-sigma of the largest principal axis of covariance(). */
  double sigma() const;
  /** [rad] current drift direction phi (world frame). */
  double driftDirection() const { return phi_; }
  /** [m] drift (estimate error increment) added by the last propagate() call. */
  const Eigen::Vector2d& lastDrift() const { return last_drift_; }
  const DeadReckoningConfig& config() const { return cfg_; }

 private:
  DeadReckoningConfig cfg_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector2d est_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_ = Eigen::Matrix2d::Zero();
  Eigen::Vector2d last_drift_ = Eigen::Vector2d::Zero();
  double phi_ = 0.0;
};

}  // namespace vehicle_sims
