#pragma once
/**
 * @file pcrlb.h
 * @brief Posterior Cramer-Rao lower bound (Tichavsky et al. 1998) for planar range-only
 *        tracking along the true trajectory (beyond the thesis).
 *
 * State (x, y, vx, vy), nearly-constant-velocity model with white acceleration of spectral
 * density q [m^2/s^3]. Information recursion at each ping cycle:
 *   J_k = (Q + F J_{k-1}^{-1} F^T)^{-1} + sum_i p_i H_i^T H_i / sigma^2,
 * H_i = [(x - s_i)^T / |x - s_i|, 0, 0] at the true target position, p_i the probability the
 * range is a delivered target echo (information-reduction factor for missed detections,
 * Niu et al.; false alarms are not modelled, so the bound is slightly optimistic).
 */

#include <Eigen/Core>
#include <vector>

namespace tracking_planner {

struct PcrlbConfig {
  double accel_psd_m2_s3 = 1e-4;  ///< q [m^2/s^3]
  double prior_position_sigma_m = 300.0;
  double prior_velocity_sigma_mps = 1.0;
  void validate() const;
};

/** One range contribution to the bound. */
struct PcrlbRange {
  Eigen::Vector2d source = Eigen::Vector2d::Zero();  ///< [m]
  double probability = 1.0;                          ///< p_i in [0, 1]
  double sigma_m = 1.0;                              ///< [m]
};

class Pcrlb {
 public:
  explicit Pcrlb(const PcrlbConfig& config);
  void reset();
  /** Propagate the bound by dt [s] (P <- F P F^T + Q). */
  void predict(double dt_s);
  /** Add the information of ranges taken at the true target position `target` [m]. */
  void update(const Eigen::Vector2d& target, const std::vector<PcrlbRange>& ranges);
  /** sqrt(P_xx + P_yy) [m]: lower bound on the position RMSE. */
  double positionBoundM() const;
  const Eigen::Matrix4d& covariance() const { return p_; }

 private:
  PcrlbConfig config_;
  Eigen::Matrix4d p_;  // inverse of the Fisher information J
};

}  // namespace tracking_planner
