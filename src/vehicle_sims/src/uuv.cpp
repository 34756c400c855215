#include "vehicle_sims/uuv.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace vehicle_sims {

Uuv::Uuv(std::string name, const UuvConfig& config, const Pose& initial, std::mt19937_64 rng)
    : Vehicle(std::move(name), initial, validated(config).acceptance_radius_m),
      cfg_(config),
      limits_{config.max_speed_mps, config.min_speed_mps, config.max_turn_rate_rad_s, config.max_accel_mps2},
      dr_(config.dead_reckoning, rng) {
  checkPose(initial);
  dr_.reset(pose_.x, pose_.y);
}

Pose Uuv::estimatedPose() const {
  Pose p = pose_;
  p.x = dr_.estimate().x();
  p.y = dr_.estimate().y();
  return p;
}

double Uuv::estimateError() const { return std::hypot(dr_.estimate().x() - pose_.x, dr_.estimate().y() - pose_.y); }

void Uuv::doStep(double dt) {
  const Pose nav = estimatedPose();
  double heading_cmd = pose_.yaw;
  double speed_cmd = 0.0;
  double z_cmd = pose_.z;
  if (hasActiveWaypoint()) {
    const Waypoint& wp = currentWaypoint();
    const double dx = wp.x - nav.x, dy = wp.y - nav.y;
    const double dist = std::hypot(dx, dy);
    if (dist > 1e-9) heading_cmd = std::atan2(dy, dx);
    speed_cmd = wp.speed_mps > 0.0 ? std::min(wp.speed_mps, cfg_.max_speed_mps) : cfg_.cruise_speed_mps;
    speed_cmd = std::min(speed_cmd, pursuitSpeedCap(cfg_.max_turn_rate_rad_s, heading_cmd - pose_.yaw, dist));
    // Arrive at a purely vertical waypoint without circling: no surge when horizontally there.
    if (dist <= 1e-9) speed_cmd = 0.0;
    z_cmd = std::max(wp.z, -cfg_.max_depth_m);
  }
  const double x0 = pose_.x, y0 = pose_.y;
  twist_ = unicycleStep(limits_, heading_cmd, speed_cmd, dt, pose_, speed_);
  const double vz =
      clampValue((std::min(z_cmd, 0.0) - pose_.z) / dt, -cfg_.max_depth_rate_mps, cfg_.max_depth_rate_mps);
  pose_.z += vz * dt;
  twist_.vz = vz;

  dr_.propagate(pose_.x - x0, pose_.y - y0);
  est_twist_ = twist_;
  est_twist_.vx += dr_.lastDrift().x() / dt;
  est_twist_.vy += dr_.lastDrift().y() / dt;
}

void Uuv::checkWaypoint(const Waypoint& wp, const std::string& f) const {
  Vehicle::checkWaypoint(wp, f);
  if (wp.z > 0.0)
    throw std::invalid_argument(f + ".z = " + std::to_string(wp.z) +
                                " is above the surface (UUV waypoints need z <= 0)");
  if (wp.z < -cfg_.max_depth_m)
    throw std::invalid_argument(f + ".z = " + std::to_string(wp.z) +
                                " is deeper than uuv.max_depth_m = " + std::to_string(cfg_.max_depth_m));
}

void Uuv::checkPose(const Pose& p) const {
  Vehicle::checkPose(p);
  if (p.z > 0.0) throw std::invalid_argument("pose.z = " + std::to_string(p.z) + " is above the surface (UUV)");
}

void Uuv::onReset() {
  speed_ = 0.0;
  est_twist_ = Twist{};
  dr_.reset(pose_.x, pose_.y);
}

double Uuv::applyRangeFix(const Eigen::Vector2d& beacon_xy, double horizontal_range_m, double sigma_m) {
  return dr_.applyRangeFix(beacon_xy, horizontal_range_m, sigma_m);
}

double Uuv::applyRangeFix3d(const Eigen::Vector3d& beacon, double slant_range_m, double sigma_m) {
  requireFinite(beacon.z(), "beacon.z");
  requireNonNegative(slant_range_m, "range_m");
  requirePositive(sigma_m, "sigma_m");
  const double dz = pose_.z - beacon.z();
  const double rh = std::sqrt(std::max(slant_range_m * slant_range_m - dz * dz, 0.0));
  const double sigma_h = sigma_m * slant_range_m / std::max(rh, sigma_m);
  return dr_.applyRangeFix(beacon.head<2>(), rh, std::max(sigma_h, sigma_m));
}

}  // namespace vehicle_sims
