#include "tracking_planner/pcrlb.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace tracking_planner {

void PcrlbConfig::validate() const {
  if (!(accel_psd_m2_s3 >= 0.0)) throw std::invalid_argument("pcrlb: accel_psd_m2_s3 must be >= 0");
  if (!(prior_position_sigma_m > 0.0)) throw std::invalid_argument("pcrlb: prior_position_sigma_m must be > 0");
  if (!(prior_velocity_sigma_mps > 0.0)) throw std::invalid_argument("pcrlb: prior_velocity_sigma_mps must be > 0");
}

Pcrlb::Pcrlb(const PcrlbConfig& config) : config_(config) {
  config_.validate();
  reset();
}

void Pcrlb::reset() {
  p_.setZero();
  const double sp = config_.prior_position_sigma_m, sv = config_.prior_velocity_sigma_mps;
  p_.diagonal() << sp * sp, sp * sp, sv * sv, sv * sv;
}

void Pcrlb::predict(double dt) {
  if (!(dt >= 0.0)) throw std::invalid_argument("pcrlb: dt must be >= 0");
  if (dt == 0.0) return;
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = dt;
  f(1, 3) = dt;
  const double q = config_.accel_psd_m2_s3;
  Eigen::Matrix4d qm = Eigen::Matrix4d::Zero();
  for (int a = 0; a < 2; ++a) {
    qm(a, a) = q * dt * dt * dt / 3.0;
    qm(a, a + 2) = qm(a + 2, a) = q * dt * dt / 2.0;
    qm(a + 2, a + 2) = q * dt;
  }
  p_ = f * p_ * f.transpose() + qm;
}

void Pcrlb::update(const Eigen::Vector2d& target, const std::vector<PcrlbRange>& ranges) {
  Eigen::Matrix4d j = p_.inverse();
  bool any = false;
  for (const auto& r : ranges) {
    if (r.probability <= 0.0) continue;
    const Eigen::Vector2d d = target - r.source;
    const double n = d.norm();
    if (n < 1e-6) continue;
    Eigen::Vector4d h = Eigen::Vector4d::Zero();
    h.head<2>() = d / n;
    j += r.probability / (r.sigma_m * r.sigma_m) * h * h.transpose();
    any = true;
  }
  if (any) p_ = j.inverse();
}

double Pcrlb::positionBoundM() const { return std::sqrt(std::max(0.0, p_(0, 0) + p_(1, 1))); }

}  // namespace tracking_planner
