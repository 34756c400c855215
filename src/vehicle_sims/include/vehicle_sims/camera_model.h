#pragma once
/** @file camera_model.h  Gimbal-stabilised nadir (downward) pinhole camera of the UAV. */
#include "vehicle_sims/geometry.h"
#include "vehicle_sims/param_source.h"

namespace vehicle_sims {

/**
 * Pinhole camera looking straight down from the UAV (gimbal keeps it nadir; roll/pitch of
 * the airframe are compensated). Image "up" (-v) is the UAV's forward axis (+x body), image
 * right (+u) is the UAV's right (-y body). Lens distortion is not modelled.
 */
struct CameraModel {
  int width_px = 640;
  int height_px = 480;
  double fx = 554.3;  ///< [px]
  double fy = 554.3;  ///< [px]
  double cx = 319.5;  ///< [px]
  double cy = 239.5;  ///< [px]

  /** Square-pixel camera with horizontal field of view hfov_rad [rad], principal point centred.
   *  @throws std::invalid_argument on non-positive size or hfov outside (0, pi). */
  static CameraModel fromFov(int width_px, int height_px, double hfov_rad);
  /** @throws std::invalid_argument naming the bad intrinsic. */
  void validate() const;

  /**
   * Project a `map` point into the image of a camera at pose `cam` [m, rad].
   * @return false if the point is not below the camera (depth <= 1 cm).
   */
  bool project(const Pose3& cam, const Vec3& p_map, Eigen::Vector2d* uv) const;
  /** Intersect the ray through pixel uv with the horizontal plane z = plane_z_m [m]. */
  Vec3 unproject(const Pose3& cam, const Eigen::Vector2d& uv, double plane_z_m) const;
  /** Half-angle [rad] of the largest cone around nadir fully inside the image (yaw-independent). */
  double inscribedHalfFovRad() const;
  /** True if uv lies inside the image with `margin_px` to the border. */
  bool inImage(const Eigen::Vector2d& uv, double margin_px = 0.0) const;
};

/**
 * Camera intrinsics (`camera.width_px`, `height_px`, `hfov_rad`), as the camera simulator and
 * the survey mission read them. @throws std::invalid_argument naming the bad parameter.
 */
CameraModel loadCameraModel(const ParamSource& p);

}  // namespace vehicle_sims
