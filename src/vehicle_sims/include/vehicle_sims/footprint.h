#pragma once
/** @file footprint.h  Water-plane footprint of a floating target (three corners, Fig. 3.2). */
#include <array>

#include "vehicle_sims/geometry.h"

namespace vehicle_sims {

/**
 * Rectangular water-plane footprint given by three consecutive corners c0, c1, c2
 * (c0->c1 = length side, c1->c2 = width side), as returned by the initial UAV survey.
 */
class Footprint {
 public:
  Footprint() = default;

  /**
   * Build from three consecutive corners [m, `map`].
   * @param max_skew_rad allowed deviation of the corner angle at c1 from 90 deg [rad]
   * @throws std::invalid_argument on non-finite, coincident, collinear or non-rectangular
   *         corners (the message names the problem).
   */
  static Footprint fromCorners(const Vec2& c0, const Vec2& c1, const Vec2& c2, double max_skew_rad = 0.1);

  /**
   * Build from centre [m], yaw of the length axis [rad], length and width [m].
   * @throws std::invalid_argument if length_m or width_m is not > 0 or not finite.
   */
  static Footprint fromPose(const Vec2& centre, double yaw_rad, double length_m, double width_m);

  const Vec2& centre() const { return centre_; }
  /** Yaw of the length axis [rad], in (-pi/2, pi/2] (a rectangle is symmetric under a half turn). */
  double yaw() const { return yaw_rad_; }
  double length() const { return length_m_; }
  double width() const { return width_m_; }
  /** The three defining corners c0, c1, c2 [m]. */
  std::array<Vec2, 3> threeCorners() const;
  /** All four corners, counter-clockwise [m]. */
  std::array<Vec2, 4> corners() const;
  /** Point in the target frame (x along the length axis) [m]. */
  Vec2 toLocal(const Vec2& p_map) const;
  Vec2 toMap(const Vec2& p_local) const;
  /** Horizontal distance from p to the rectangle [m]; 0 inside. */
  double distanceTo(const Vec2& p_map) const;
  bool contains(const Vec2& p_map) const { return distanceTo(p_map) <= 0.0; }
  /** Half the diagonal [m]. */
  double circumradius() const;

 private:
  Vec2 centre_{0.0, 0.0};
  double yaw_rad_ = 0.0;
  double length_m_ = 0.0;
  double width_m_ = 0.0;
};

/** Horizontal 3D distance helper: distance [m] from point p to the box footprint x [z_min, z_max]. */
double distanceToBox(const Footprint& fp, double z_min_m, double z_max_m, const Vec3& p);

}  // namespace vehicle_sims
