#include "tracking_planner/trial_world.h"

#include <cmath>
#include <stdexcept>
#include "vehicle_sims/angles.h"

namespace tracking_planner {
namespace {
constexpr double kDeg = vehicle_sims::kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

bool Polygon::contains(const Eigen::Vector2d& p) const {
  bool inside = false;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto& a = vertices[i];
    const auto& b = vertices[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

void Polygon::validate(const std::string& name) const {
  if (vertices.size() < 3) throw std::invalid_argument(name + ": polygon needs >= 3 vertices");
  for (const auto& v : vertices) {
    if (!v.allFinite()) throw std::invalid_argument(name + ": polygon vertex not finite");
  }
}

void TrajectorySpec::validate() const {
  const std::string n = "trajectory '" + name + "'";
  if (!start.allFinite()) throw std::invalid_argument(n + ": start not finite");
  if (!std::isfinite(initial_heading_deg)) throw std::invalid_argument(n + ": initial_heading_deg not finite");
  if (!std::isfinite(heading_change_deg)) throw std::invalid_argument(n + ": heading_change_deg not finite");
  if (!std::isfinite(change_x_m)) throw std::invalid_argument(n + ": change_x_m not finite");
  if (!std::isfinite(end_x_m)) throw std::invalid_argument(n + ": end_x_m not finite");
}

ScriptedTarget::ScriptedTarget(const TrajectorySpec& spec, double speed_mps) : spec_(spec), speed_(speed_mps) {
  spec_.validate();
  if (!(speed_mps > 0.0) || !std::isfinite(speed_mps))
    throw std::invalid_argument("target speed_mps must be > 0, got " + std::to_string(speed_mps));
  h0_ = spec_.initial_heading_deg * kDeg;
  h1_ = h0_ + spec_.heading_change_deg * kDeg;
  const double vx0 = speed_ * std::cos(h0_);
  t_change_ = kInf;
  if (spec_.change_x_m <= spec_.start.x()) {
    t_change_ = 0.0;
  } else if (vx0 > 1e-9) {
    t_change_ = (spec_.change_x_m - spec_.start.x()) / vx0;
  }
  p_change_ = std::isfinite(t_change_)
                  ? Eigen::Vector2d(spec_.start + speed_ * t_change_ * Eigen::Vector2d(std::cos(h0_), std::sin(h0_)))
                  : spec_.start;
  t_end_ = kInf;
  if (std::isfinite(t_change_)) {
    const double vx1 = speed_ * std::cos(h1_);
    if (spec_.end_x_m <= p_change_.x()) {
      // end before the change point: reached on the first leg
      if (vx0 > 1e-9 && spec_.end_x_m > spec_.start.x()) t_end_ = (spec_.end_x_m - spec_.start.x()) / vx0;
    } else if (vx1 > 1e-9) {
      t_end_ = t_change_ + (spec_.end_x_m - p_change_.x()) / vx1;
    }
  } else if (vx0 > 1e-9 && spec_.end_x_m > spec_.start.x()) {
    t_end_ = (spec_.end_x_m - spec_.start.x()) / vx0;
  }
}

Eigen::Vector2d ScriptedTarget::positionAt(double t_s) const {
  const double t = std::max(0.0, t_s);
  if (t <= t_change_) return spec_.start + speed_ * t * Eigen::Vector2d(std::cos(h0_), std::sin(h0_));
  return p_change_ + speed_ * (t - t_change_) * Eigen::Vector2d(std::cos(h1_), std::sin(h1_));
}

double ScriptedTarget::headingAt(double t_s) const { return t_s <= t_change_ ? h0_ : h1_; }

Eigen::Vector2d ScriptedTarget::velocityAt(double t_s) const {
  const double h = headingAt(t_s);
  return speed_ * Eigen::Vector2d(std::cos(h), std::sin(h));
}

}  // namespace tracking_planner
