#include "mrobot/uav_spiral_planner.h"

#include <sstream>
#include <stdexcept>

namespace mrobot {

void UavSpiralConfig::validate() const {
  auto bad = [](const std::string& s) { throw std::invalid_argument("uav_spiral." + s); };
  if (!(top_altitude_m > 0.0)) bad("top_altitude_m must be > 0");
  if (!(layer_step_m >= 0.0)) bad("layer_step_m must be >= 0");
  if (layers < 1) bad("layers must be >= 1");
  if (waypoints_per_layer < 4) bad("waypoints_per_layer must be >= 4 (one per side)");
  if (!(fov_fill > 0.0 && fov_fill <= 1.0)) bad("fov_fill must be in (0, 1]");
  if (!(min_wall_offset_m > 0.0)) bad("min_wall_offset_m must be > 0 (camera outside the walls)");
  if (!(max_wall_offset_m >= min_wall_offset_m)) bad("max_wall_offset_m must be >= min_wall_offset_m");
  if (!(standoff_m >= 0.0)) bad("standoff_m must be >= 0");
  if (!(acceptance_diameter_m > 0.0)) bad("acceptance_diameter_m must be > 0");
  if (top_altitude_m - (layers - 1) * layer_step_m <= 0.0) bad("lowest layer altitude must be > 0");
}

double spiralWallOffset(const TargetVolume& t, const CameraModel& camera, double fov_fill, double alt_m) {
  const double depth = alt_m - t.height_m;
  if (depth <= 0.0) return -1.0;
  const double r = fov_fill * depth * std::tan(camera.inscribedHalfFovRad());
  const double L = t.footprint.length(), W = t.footprint.width();
  // (L + m)^2 + (W + m)^2 = r^2 : corner waypoint to the far target corner.
  const double b = L + W, c = L * L + W * W - r * r;
  const double disc = b * b - 2.0 * c;
  if (disc < 0.0) return -1.0;
  return 0.5 * (-b + std::sqrt(disc));
}

bool targetInView(const Vec3& cam_pos, const TargetVolume& t, const CameraModel& camera, double fov_fill) {
  const double tan_h = fov_fill * std::tan(camera.inscribedHalfFovRad());
  for (const auto& c : t.footprint.corners()) {
    for (const double z : {0.0, t.height_m}) {
      const double depth = cam_pos.z() - z;
      if (depth <= 0.0) return false;
      if ((c - cam_pos.head<2>()).norm() > depth * tan_h + 1e-9) return false;
    }
  }
  return true;
}

std::array<int, 5> photoCoverage(const WaypointList& wps, const TargetVolume& t, const CameraModel& camera) {
  std::array<int, 5> n{0, 0, 0, 0, 0};
  const double a = 0.5 * t.footprint.length(), b = 0.5 * t.footprint.width();
  for (const auto& w : wps) {
    if (!w.photo || !targetInView(w.position, t, camera)) continue;
    const Vec2 l = t.footprint.toLocal(w.position.head<2>());
    if (w.position.z() > t.height_m) ++n[static_cast<int>(Face::kTop)];
    if (l.x() > a) ++n[static_cast<int>(Face::kPlusX)];
    if (l.x() < -a) ++n[static_cast<int>(Face::kMinusX)];
    if (l.y() > b) ++n[static_cast<int>(Face::kPlusY)];
    if (l.y() < -b) ++n[static_cast<int>(Face::kMinusY)];
  }
  return n;
}

namespace {
/** Point at perimeter fraction u in [0, 1) of a centred rectangle, CCW from the (+a, -b) corner... */
Vec2 perimeterPoint(double a, double b, double u) {
  const double P = 4.0 * (a + b);
  double s = (u - std::floor(u)) * P;
  // Start at corner (a, -b), go CCW: up the +x side, along +y side, down -x side, along -y side.
  if (s < 2 * b) return Vec2(a, -b + s);
  s -= 2 * b;
  if (s < 2 * a) return Vec2(a - s, b);
  s -= 2 * a;
  if (s < 2 * b) return Vec2(-a, b - s);
  s -= 2 * b;
  return Vec2(-a + s, -b);
}
}  // namespace

WaypointList planUavSpiral(const TargetVolume& t, const CameraModel& camera, const UavSpiralConfig& cfg) {
  cfg.validate();
  camera.validate();
  WaypointList out;
  const int n = cfg.waypoints_per_layer;
  for (int k = 0; k < cfg.layers; ++k) {
    const double alt = cfg.top_altitude_m - k * cfg.layer_step_m;
    const double m_fov = spiralWallOffset(t, camera, cfg.fov_fill, alt);
    if (m_fov < cfg.min_wall_offset_m) {
      std::ostringstream os;
      os << "uav_spiral: layer " << k << " altitude " << alt << " m is too low: the camera FOV cannot "
         << "hold the " << t.footprint.length() << " x " << t.footprint.width() << " x " << t.height_m
         << " m target from " << cfg.min_wall_offset_m << " m outside its walls (raise "
         << "top_altitude_m, reduce layers/layer_step_m or min_wall_offset_m)";
      throw std::invalid_argument(os.str());
    }
    const double m = std::min(m_fov, cfg.max_wall_offset_m);
    const double a = 0.5 * t.footprint.length() + m, b = 0.5 * t.footprint.width() + m;
    for (int i = 0; i < n; ++i) {
      const double u = (i + 0.5 * (k % 2)) / n;
      const Vec2 xy = t.footprint.toMap(perimeterPoint(a, b, u));
      Waypoint w;
      w.vehicle = "uav";
      w.index = static_cast<unsigned>(out.size());
      w.position = Vec3(xy.x(), xy.y(), alt);
      w.acceptance_radius_m = 0.5 * cfg.acceptance_diameter_m;
      w.speed_mps = cfg.speed_mps;
      w.photo = true;
      const double d = distanceToBox(t.footprint, -t.draft_m, t.height_m, w.position);
      if (d < cfg.standoff_m) {
        std::ostringstream os;
        os << "uav_spiral: waypoint " << w.index << " is " << d << " m from the target, inside standoff_m "
           << cfg.standoff_m;
        throw std::invalid_argument(os.str());
      }
      out.push_back(w);
    }
  }
  const auto cov = photoCoverage(out, t, camera);
  static const char* kNames[5] = {"top", "+x", "-x", "+y", "-y"};
  for (int f = 0; f < 5; ++f)
    if (cov[f] == 0)
      throw std::invalid_argument(std::string("uav_spiral: no photo sees the target's ") + kNames[f] + " side");
  return out;
}

}  // namespace mrobot
