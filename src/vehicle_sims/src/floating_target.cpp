#include "vehicle_sims/floating_target.h"

#include <sstream>
#include <stdexcept>

namespace vehicle_sims {

namespace {
void requirePositive(double v, const std::string& name) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    std::ostringstream os;
    os << name << " must be > 0 and finite, got " << v;
    throw std::invalid_argument(os.str());
  }
}
}  // namespace

std::vector<HullPart> TargetModel::effectiveParts() const {
  if (!parts.empty()) return parts;
  HullPart p;
  p.length_m = length_m;
  p.width_m = width_m;
  p.z_min_m = -draft_m;
  p.z_max_m = height_m;
  return {p};
}

Footprint TargetModel::footprint() const { return Footprint::fromPose(pose.position, pose.yaw_rad, length_m, width_m); }

void TargetModel::validate() const {
  requirePositive(length_m, "target.length_m");
  requirePositive(width_m, "target.width_m");
  requirePositive(height_m, "target.height_m");
  if (!(draft_m >= 0.0) || !std::isfinite(draft_m))
    throw std::invalid_argument("target.draft_m must be >= 0, got " + std::to_string(draft_m));
  if (!pose.position.allFinite() || !std::isfinite(pose.yaw_rad))
    throw std::invalid_argument("target.pose: non-finite position or yaw");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    const std::string n = "target.parts[" + std::to_string(i) + "]";
    requirePositive(p.length_m, n + ".length_m");
    requirePositive(p.width_m, n + ".width_m");
    if (!(p.z_max_m > p.z_min_m)) throw std::invalid_argument(n + ": z_max_m must exceed z_min_m");
    if (std::abs(p.centre.x()) + 0.5 * p.length_m > 0.5 * length_m + 1e-9 ||
        std::abs(p.centre.y()) + 0.5 * p.width_m > 0.5 * width_m + 1e-9)
      throw std::invalid_argument(n + " extends beyond target.length_m x target.width_m");
  }
}

void Environment::validate() const {
  if (!centre.allFinite()) throw std::invalid_argument("environment.centre: non-finite");
  if (!(datum_latitude_deg >= -90.0 && datum_latitude_deg <= 90.0))
    throw std::invalid_argument("environment.datum.latitude_deg must be in [-90, 90]");
  if (!(datum_longitude_deg >= -180.0 && datum_longitude_deg <= 180.0))
    throw std::invalid_argument("environment.datum.longitude_deg must be in [-180, 180]");
  requirePositive(water_depth_m, "environment.water_depth_m");
  if (bounded) {
    requirePositive(tank_radius_m, "environment.tank_radius_m");
    if (!(wall_margin_m >= 0.0) || wall_margin_m >= tank_radius_m)
      throw std::invalid_argument("environment.wall_margin_m must be in [0, tank_radius_m)");
  }
}

double Environment::excess(const Vec2& p) const {
  if (!bounded) return -1e18;
  return (p - centre).norm() - (tank_radius_m - wall_margin_m);
}

void Environment::checkTargetFits(const Footprint& fp, double draft_m) const {
  if (draft_m >= water_depth_m) {
    std::ostringstream os;
    os << "target draft_m " << draft_m << " m exceeds environment.water_depth_m " << water_depth_m << " m";
    throw std::invalid_argument(os.str());
  }
  if (!bounded) return;
  if (fp.circumradius() > tank_radius_m - wall_margin_m) {
    std::ostringstream os;
    os << "target " << fp.length() << " m x " << fp.width() << " m (half-diagonal " << fp.circumradius()
       << " m) is larger than the usable tank radius " << tank_radius_m - wall_margin_m << " m of '" << name << "'";
    throw std::invalid_argument(os.str());
  }
  for (const auto& c : fp.corners()) {
    if (excess(c) > 0.0) {
      std::ostringstream os;
      os << "target footprint corner (" << c.x() << ", " << c.y() << ") lies outside the usable area of '" << name
         << "'";
      throw std::invalid_argument(os.str());
    }
  }
}

TargetModel loadTargetModel(const ParamSource& p) {
  TargetModel t;
  p.get("target.name", &t.name);
  p.get("target_truth.length_m", &t.length_m);
  p.get("target_truth.width_m", &t.width_m);
  p.get("target_truth.height_m", &t.height_m);
  p.get("target_truth.draft_m", &t.draft_m);
  p.get("target_truth.x", &t.pose.position.x());
  p.get("target_truth.y", &t.pose.position.y());
  p.get("target_truth.yaw_rad", &t.pose.yaw_rad);
  std::vector<double> parts;
  if (p.get("target_truth.parts", &parts)) {
    if (parts.size() % 6 != 0)
      throw std::invalid_argument(
          "parameter target_truth.parts must hold 6 numbers per part "
          "(centre_x, centre_y, length_m, width_m, z_min_m, z_max_m)");
    for (std::size_t i = 0; i < parts.size(); i += 6) {
      HullPart h;
      h.centre = Vec2(parts[i], parts[i + 1]);
      h.length_m = parts[i + 2];
      h.width_m = parts[i + 3];
      h.z_min_m = parts[i + 4];
      h.z_max_m = parts[i + 5];
      t.parts.push_back(h);
    }
  }
  t.validate();
  return t;
}

}  // namespace vehicle_sims
