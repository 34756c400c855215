#include "vehicle_sims/footprint.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace vehicle_sims {

namespace {
/** A rectangle is symmetric under a half turn: report its length axis in (-pi/2, pi/2]. */
double normalizeRectYaw(double yaw) {
  yaw = wrapAngle(yaw);
  if (yaw > 0.5 * kPi) yaw -= kPi;
  if (yaw <= -0.5 * kPi) yaw += kPi;
  return yaw;
}
}  // namespace

Footprint Footprint::fromCorners(const Vec2& c0, const Vec2& c1, const Vec2& c2, double max_skew_rad) {
  if (!c0.allFinite() || !c1.allFinite() || !c2.allFinite())
    throw std::invalid_argument("footprint corners: non-finite coordinate");
  const Vec2 u = c1 - c0, v = c2 - c1;
  const double lu = u.norm(), lv = v.norm();
  if (lu < 1e-3 || lv < 1e-3) {
    std::ostringstream os;
    os << "footprint corners: coincident points (|c1-c0| = " << lu << " m, |c2-c1| = " << lv << " m)";
    throw std::invalid_argument(os.str());
  }
  const double cross = u.x() * v.y() - u.y() * v.x();
  const double sin_angle = std::abs(cross) / (lu * lv);
  if (sin_angle < 1e-3) throw std::invalid_argument("footprint corners: collinear points (degenerate footprint)");
  const double skew = std::abs(std::asin(std::clamp(u.dot(v) / (lu * lv), -1.0, 1.0)));
  if (skew > max_skew_rad) {
    std::ostringstream os;
    os << "footprint corners: angle at c1 deviates " << skew << " rad from 90 deg (max " << max_skew_rad << ")";
    throw std::invalid_argument(os.str());
  }
  Footprint f;
  f.centre_ = 0.5 * (c0 + c2);
  f.length_m_ = lu;
  f.width_m_ = lv;
  f.yaw_rad_ = normalizeRectYaw(std::atan2(u.y(), u.x()));
  return f;
}

Footprint Footprint::fromPose(const Vec2& centre, double yaw_rad, double length_m, double width_m) {
  if (!centre.allFinite() || !std::isfinite(yaw_rad))
    throw std::invalid_argument("footprint pose: non-finite centre or yaw");
  if (!(length_m > 0.0) || !std::isfinite(length_m))
    throw std::invalid_argument("footprint length_m must be > 0, got " + std::to_string(length_m));
  if (!(width_m > 0.0) || !std::isfinite(width_m))
    throw std::invalid_argument("footprint width_m must be > 0, got " + std::to_string(width_m));
  Footprint f;
  f.centre_ = centre;
  f.yaw_rad_ = normalizeRectYaw(yaw_rad);
  f.length_m_ = length_m;
  f.width_m_ = width_m;
  return f;
}

std::array<Vec2, 4> Footprint::corners() const {
  const double a = 0.5 * length_m_, b = 0.5 * width_m_;
  return {toMap(Vec2(-a, -b)), toMap(Vec2(a, -b)), toMap(Vec2(a, b)), toMap(Vec2(-a, b))};
}

std::array<Vec2, 3> Footprint::threeCorners() const {
  const auto c = corners();
  return {c[0], c[1], c[2]};
}

Vec2 Footprint::toLocal(const Vec2& p) const { return rotate(p - centre_, -yaw_rad_); }
Vec2 Footprint::toMap(const Vec2& p) const { return centre_ + rotate(p, yaw_rad_); }

double Footprint::distanceTo(const Vec2& p) const {
  const Vec2 l = toLocal(p);
  const double dx = std::max(std::abs(l.x()) - 0.5 * length_m_, 0.0);
  const double dy = std::max(std::abs(l.y()) - 0.5 * width_m_, 0.0);
  return std::hypot(dx, dy);
}

double Footprint::circumradius() const { return 0.5 * std::hypot(length_m_, width_m_); }

double distanceToBox(const Footprint& fp, double z_min_m, double z_max_m, const Vec3& p) {
  const double dh = fp.distanceTo(p.head<2>());
  const double dz = std::max({z_min_m - p.z(), p.z() - z_max_m, 0.0});
  return std::hypot(dh, dz);
}

}  // namespace vehicle_sims
