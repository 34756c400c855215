#include "vehicle_sims/camera_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vehicle_sims {

CameraModel CameraModel::fromFov(int width_px, int height_px, double hfov_rad) {
  if (width_px <= 0 || height_px <= 0) throw std::invalid_argument("camera width_px/height_px must be > 0");
  if (!(hfov_rad > 0.0 && hfov_rad < kPi))
    throw std::invalid_argument("camera hfov_rad must be in (0, pi), got " + std::to_string(hfov_rad));
  CameraModel c;
  c.width_px = width_px;
  c.height_px = height_px;
  c.fx = c.fy = 0.5 * width_px / std::tan(0.5 * hfov_rad);
  c.cx = 0.5 * (width_px - 1);
  c.cy = 0.5 * (height_px - 1);
  return c;
}

void CameraModel::validate() const {
  if (width_px <= 0 || height_px <= 0) throw std::invalid_argument("camera width_px/height_px must be > 0");
  if (width_px > 8192 || height_px > 8192)
    throw std::invalid_argument("camera " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                                " px is too large (width_px and height_px must be <= 8192)");
  if (!(fx > 0.0) || !(fy > 0.0) || !std::isfinite(fx) || !std::isfinite(fy))
    throw std::invalid_argument("camera fx/fy must be finite and > 0");
  if (!(cx > 0.0 && cx < width_px && cy > 0.0 && cy < height_px))
    throw std::invalid_argument("camera principal point (cx, cy) must lie inside the image");
}

bool CameraModel::project(const Pose3& cam, const Vec3& p, Eigen::Vector2d* uv) const {
  const double depth = cam.position.z() - p.z();
  if (depth <= 0.01) return false;
  const Vec2 d = rotate(p.head<2>() - cam.position.head<2>(), -cam.yaw_rad);  // body x fwd, y left
  uv->x() = cx - fx * d.y() / depth;
  uv->y() = cy - fy * d.x() / depth;
  return true;
}

Vec3 CameraModel::unproject(const Pose3& cam, const Eigen::Vector2d& uv, double plane_z) const {
  const double depth = cam.position.z() - plane_z;
  const Vec2 d(-(uv.y() - cy) * depth / fy, -(uv.x() - cx) * depth / fx);
  const Vec2 xy = cam.position.head<2>() + rotate(d, cam.yaw_rad);
  return Vec3(xy.x(), xy.y(), plane_z);
}

double CameraModel::inscribedHalfFovRad() const {
  const double px = std::min({cx / fx, (width_px - 1 - cx) / fx, cy / fy, (height_px - 1 - cy) / fy});
  return std::atan(px);
}

bool CameraModel::inImage(const Eigen::Vector2d& uv, double m) const {
  return uv.x() >= m && uv.y() >= m && uv.x() <= width_px - 1 - m && uv.y() <= height_px - 1 - m;
}

CameraModel loadCameraModel(const ParamSource& p) {
  int w = 640, h = 480;
  double hfov = 1.2;
  p.get("camera.width_px", &w);
  p.get("camera.height_px", &h);
  p.get("camera.hfov_rad", &hfov);
  return CameraModel::fromFov(w, h, hfov);
}

}  // namespace vehicle_sims
