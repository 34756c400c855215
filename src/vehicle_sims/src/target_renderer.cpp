#include "vehicle_sims/target_renderer.h"

#include <algorithm>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace vehicle_sims {

namespace {
constexpr int kShift = 4;  // sub-pixel bits for the polygon fill
cv::Point toFixed(const Eigen::Vector2d& uv) {
  return cv::Point(static_cast<int>(std::lround(uv.x() * (1 << kShift))),
                   static_cast<int>(std::lround(uv.y() * (1 << kShift))));
}
}  // namespace

cv::Mat renderNadirImage(const CameraModel& camera, const Pose3& cam, const TargetModel& target, std::mt19937_64& rng,
                         const RenderConfig& cfg) {
  cv::Mat img;
  if (cfg.noise_sigma > 0.0) {
    cv::RNG cvrng(rng());
    cv::Mat noise(camera.height_px, camera.width_px, CV_16SC3);
    cvrng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(cfg.noise_sigma));
    // water + noise, saturated to 8 bits, in one pass (the 16-bit sum never overflows)
    cv::add(noise, cfg.water_bgr, img, cv::noArray(), CV_8UC3);
  } else {
    img = cv::Mat(camera.height_px, camera.width_px, CV_8UC3, cfg.water_bgr);
  }
  auto parts = target.effectiveParts();
  // Painter's order: the lowest tops first, so higher decks cover them.
  std::sort(parts.begin(), parts.end(), [](const HullPart& a, const HullPart& b) { return a.z_max_m < b.z_max_m; });
  for (const auto& part : parts) {
    const double a = 0.5 * part.length_m, b = 0.5 * part.width_m;
    const Vec2 loc[4] = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
    std::vector<cv::Point> all, top;
    bool ok = true;
    for (const double z : {std::max(part.z_min_m, 0.0), part.z_max_m}) {  // visible above water
      for (const auto& l : loc) {
        const Vec2 xy = target.pose.position + rotate(part.centre + l, target.pose.yaw_rad);
        Eigen::Vector2d uv;
        if (!camera.project(cam, Vec3(xy.x(), xy.y(), z), &uv)) {
          ok = false;
          break;
        }
        all.push_back(toFixed(uv));
        if (z == part.z_max_m) top.push_back(toFixed(uv));
      }
    }
    if (!ok) continue;
    std::vector<cv::Point> hull;
    cv::convexHull(all, hull);
    cv::fillConvexPoly(img, hull, cfg.side_bgr, cv::LINE_AA, kShift);
    cv::fillConvexPoly(img, top, cfg.deck_bgr, cv::LINE_AA, kShift);
  }
  return img;
}

}  // namespace vehicle_sims
