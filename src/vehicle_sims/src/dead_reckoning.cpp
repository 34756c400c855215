#include "vehicle_sims/dead_reckoning.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>
#include "vehicle_sims/angles.h"

namespace vehicle_sims {

DeadReckoning::DeadReckoning(const DeadReckoningConfig& config, std::mt19937_64 rng) : cfg_(config), rng_(rng) {
  cfg_.validate();
  reset(0.0, 0.0);
}

void DeadReckoning::reset(double x, double y) {
  est_ = Eigen::Vector2d(x, y);
  cov_ = Eigen::Matrix2d::Identity() * cfg_.initial_sigma_m * cfg_.initial_sigma_m;
  last_drift_.setZero();
  std::uniform_real_distribution<double> u(-kPi, kPi);
  phi_ = u(rng_);
}

void DeadReckoning::propagate(double dx, double dy) {
  est_ += Eigen::Vector2d(dx, dy);
  last_drift_.setZero();
  if (!cfg_.enabled) return;
  const double ds = std::sqrt(dx * dx + dy * dy);
  if (ds <= 0.0) return;
  const double grow = cfg_.drift_fraction * ds;
  last_drift_ = grow * Eigen::Vector2d(std::cos(phi_), std::sin(phi_));
  est_ += last_drift_;
  if (cfg_.direction_walk_rad_per_sqrt_m > 0.0)
    phi_ = wrapAngle(phi_ + cfg_.direction_walk_rad_per_sqrt_m * std::sqrt(ds) * normal_(rng_));
  // Each principal 1-sigma axis grows linearly with distance.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es;
  es.computeDirect(cov_);
  Eigen::Vector2d s = es.eigenvalues().cwiseMax(0.0).cwiseSqrt().array() + grow;
  cov_ = es.eigenvectors() * s.cwiseAbs2().asDiagonal() * es.eigenvectors().transpose();
}

double DeadReckoning::applyRangeFix(const Eigen::Vector2d& b, double range_m, double sigma_m) {
  requireFinite(b.x(), "beacon.x");
  requireFinite(b.y(), "beacon.y");
  requireNonNegative(range_m, "range_m");
  requirePositive(sigma_m, "sigma_m");
  const Eigen::Vector2d d = est_ - b;
  const double pred = d.norm();
  if (pred < 1e-9) return 0.0;
  const Eigen::Vector2d u = d / pred;
  const double innov = range_m - pred;
  const double S = u.dot(cov_ * u) + sigma_m * sigma_m;
  const Eigen::Vector2d K = cov_ * u / S;
  est_ += K * innov;
  const Eigen::Matrix2d IKH = Eigen::Matrix2d::Identity() - K * u.transpose();
  cov_ = IKH * cov_;
  cov_ = 0.5 * (cov_ + cov_.transpose());
  return innov;
}

double DeadReckoning::sigma() const {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es;
  es.computeDirect(cov_, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
}

}  // namespace vehicle_sims
