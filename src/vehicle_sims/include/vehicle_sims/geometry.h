#pragma once
/** @file geometry.h  Small ENU geometry helpers of the survey world and the survey core (ROS-free). */
#include <Eigen/Core>
#include <cmath>
#include "vehicle_sims/angles.h"

namespace vehicle_sims {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/** Planar pose in `map` (ENU): position [m] and yaw [rad, CCW from east]. */
struct Pose2 {
  Vec2 position{0.0, 0.0};
  double yaw_rad = 0.0;
};

/** Vehicle pose: 3D position [m] (z up) and yaw [rad]; roll/pitch are not modelled. */
struct Pose3 {
  Vec3 position{0.0, 0.0, 0.0};
  double yaw_rad = 0.0;
};

/** True if every component is finite. */
template <typename Derived>
inline bool allFinite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

/** Rotate a planar vector by yaw [rad]. */
inline Vec2 rotate(const Vec2& v, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace vehicle_sims
