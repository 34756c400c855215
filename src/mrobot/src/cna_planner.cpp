#include "mrobot/cna_planner.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mrobot {

void CnaConfig::validate() const {
  auto bad = [](const std::string& s, double v) {
    std::ostringstream os;
    os << "cna." << s << " (got " << v << ")";
    throw std::invalid_argument(os.str());
  };
  if (!(period_s > 0.0)) bad("period_s must be > 0", period_s);
  if (!(speed_mps > 0.0)) bad("speed_mps must be > 0", speed_mps);
  if (!(max_turn_rate_rad_s >= 0.0)) bad("max_turn_rate_rad_s must be >= 0", max_turn_rate_rad_s);
  if (num_headings < 1) bad("num_headings must be >= 1", num_headings);
  if (!(alpha_m2_per_s >= 0.0)) bad("alpha_m2_per_s must be >= 0", alpha_m2_per_s);
  if (!(range_sigma_m > 0.0)) bad("range_sigma_m must be > 0", range_sigma_m);
  if (!(acoustic_range_m > 0.0)) bad("acoustic_range_m must be > 0", acoustic_range_m);
  if (!(initial_error_m > 0.0)) bad("initial_error_m must be > 0", initial_error_m);
  if (!(min_dist_m >= 0.0)) bad("min_dist_m must be >= 0", min_dist_m);
  if (!(max_dist_m > min_dist_m)) bad("max_dist_m must be > min_dist_m", max_dist_m);
  if (!(min_standoff_m >= 0.0)) bad("min_standoff_m must be >= 0", min_standoff_m);
  if (!(comms_range_m > 0.0)) bad("comms_range_m must be > 0", comms_range_m);
  if (!command_ship.allFinite()) bad("command_ship must be finite", 0.0);
  if (path_samples < 1) bad("path_samples must be >= 1", path_samples);
  if (!(vehicle_turn_rate_rad_s >= 0.0)) bad("vehicle_turn_rate_rad_s must be >= 0", vehicle_turn_rate_rad_s);
  if (!(constraint_margin_m >= 0.0)) bad("constraint_margin_m must be >= 0", constraint_margin_m);
  if (error_model != "ellipse" && error_model != "ekf")
    throw std::invalid_argument("cna.error_model: unknown model '" + error_model + "' (use 'ellipse' or 'ekf')");
}

double TargetRegion::distance(const Vec2& p) const {
  if (has_footprint) return footprint.distanceTo(p);
  return std::max((p - centre).norm() - radius_m, 0.0);
}

double applyPenalties(double C, const PenaltyInputs& in, const CnaConfig& cfg, CnaPenalties* fired) {
  CnaPenalties f;
  const bool chain = !cfg.cumulative_penalties;
  bool done = false;
  auto apply = [&](bool cond, bool& flag, double add) {
    if (!cond || (chain && done)) return;
    C = 2.0 * (C + add);
    flag = true;
    done = true;
  };
  apply(in.d_mate_min < cfg.min_dist_m, f.too_close, 2.0 * (cfg.min_dist_m - in.d_mate_min));      // Eq. 7
  apply(in.d_mate_max > cfg.max_dist_m, f.too_far, in.d_mate_max - cfg.max_dist_m);                // Eq. 8
  apply(in.d_target < cfg.min_standoff_m, f.standoff, 2.0 * (cfg.min_standoff_m - in.d_target));   // Eq. 9
  apply(in.d_ship > cfg.comms_range_m, f.comms, in.d_ship - cfg.comms_range_m);                    // Eq. 10
  apply(in.boundary_excess > 0.0, f.boundary, 2.0 * in.boundary_excess);                           // tank wall
  if (fired) *fired = f;
  return C;
}

CnaPlanner::CnaPlanner(const CnaConfig& cfg) : cfg_(cfg) {
  cfg_.validate();
  params_.tau_s = cfg.period_s;
  params_.alpha_m2_per_s = cfg.alpha_m2_per_s;
  params_.range_sigma_m = cfg.range_sigma_m;
  params_.initial_error_m = cfg.initial_error_m;
}

std::vector<double> CnaPlanner::headingOptions() const {
  const int A = cfg_.num_headings;
  const double span = std::min(cfg_.max_turn_rate_rad_s * cfg_.period_s, kPi);
  std::vector<double> d(A, 0.0);
  if (A == 1) return d;
  for (int i = 0; i < A; ++i) d[i] = -span + 2.0 * span * i / (A - 1);
  return d;
}

TeammateErrorModel& CnaPlanner::model(const std::string& name, const Vec2& usv, const Vec2& mate) {
  auto it = models_.find(name);
  if (it == models_.end()) it = models_.emplace(name, makeErrorModel(cfg_.error_model, params_)).first;
  if (!it->second->initialized()) it->second->initialize(usv, mate);
  return *it->second;
}

Vec2 CnaPlanner::propagate(const Vec2& p0, double yaw0, double heading, double s) const {
  const double v = cfg_.speed_mps;
  const double w = cfg_.vehicle_turn_rate_rad_s;
  const double d = wrapAngle(heading - yaw0);
  if (w <= 0.0 || std::abs(d) < 1e-9) return p0 + s * v * Vec2(std::cos(heading), std::sin(heading));
  const double t_turn = std::abs(d) / w;
  const double sgn = d > 0.0 ? 1.0 : -1.0;
  const double tt = std::min(s, t_turn);
  const double yaw_t = yaw0 + sgn * w * tt;
  // Arc at constant speed and turn rate, then straight.
  const Vec2 arc = (v / w) * Vec2(sgn * (std::sin(yaw_t) - std::sin(yaw0)), -sgn * (std::cos(yaw_t) - std::cos(yaw0)));
  const Vec2 p_turn = p0 + arc;
  if (s <= t_turn) return p_turn;
  return p_turn + (s - t_turn) * v * Vec2(std::cos(heading), std::sin(heading));
}

double CnaPlanner::stepViolation(const Vec2& p0, double yaw0, double heading, const std::vector<CnaTeammate>& mates,
                                 double t0, const TargetRegion& target, const Environment& env) const {
  const double m = cfg_.constraint_margin_m;
  double worst = 0.0;
  for (int k = 1; k <= cfg_.path_samples; ++k) {
    const double s = cfg_.period_s * k / cfg_.path_samples;
    const Vec2 p = propagate(p0, yaw0, heading, s);
    worst = std::max(worst, cfg_.min_standoff_m + m - target.distance(p));
    worst = std::max(worst, (p - cfg_.command_ship).norm() - (cfg_.comms_range_m - m));
    worst = std::max(worst, env.excess(p) + m);
    for (const auto& mt : mates) {
      const Vec3 q = mt.position + (t0 + s) * mt.velocity;
      worst = std::max(worst, cfg_.min_dist_m - (Vec3(p.x(), p.y(), 0.0) - q).norm());
    }
  }
  return worst;
}

void CnaPlanner::finishOption(HeadingOption& o, const Pose2& usv, const std::vector<CnaTeammate>& mates,
                              const TargetRegion& target, const Environment& env) const {
  if (!cfg_.hard_constraints) return;
  o.violation_m = std::max(0.0, stepViolation(usv.position, usv.yaw_rad, o.heading_rad, mates, 0.0, target, env));
  o.feasible = o.violation_m <= 0.0;
  if (o.feasible && cfg_.lookahead) {
    bool any = false;
    for (const double d2 : headingOptions()) {
      if (stepFeasible(o.position, o.heading_rad, wrapAngle(o.heading_rad + d2), mates, cfg_.period_s, target, env)) {
        any = true;
        break;
      }
    }
    o.feasible = any;
  }
}

std::vector<HeadingOption> CnaPlanner::evaluate(const Pose2& usv, const std::vector<CnaTeammate>& mates,
                                                const TargetRegion& target, const Environment& env) {
  if (!usv.position.allFinite() || !std::isfinite(usv.yaw_rad))
    throw std::invalid_argument("cna: non-finite USV pose");
  for (const auto& m : mates)
    if (!m.position.allFinite() || !m.velocity.allFinite())
      throw std::invalid_argument("cna: non-finite state of team-mate '" + m.name + "'");
  const double tau = cfg_.period_s;
  std::vector<HeadingOption> out;
  const auto deltas = headingOptions();
  for (const double delta : deltas) {
    HeadingOption o;
    o.delta_rad = delta;
    o.heading_rad = wrapAngle(usv.yaw_rad + delta);                                        // Eq. 1
    o.position = propagate(usv.position, usv.yaw_rad, o.heading_rad, tau);
    const Vec3 p3(o.position.x(), o.position.y(), 0.0);
    double C = 0.0;
    PenaltyInputs& d = o.distances;
    for (const auto& m : mates) {
      const Vec3 q = m.position + tau * m.velocity;  // team-mate at t+1 (constant velocity)
      const double dist = (q - p3).norm();
      d.d_mate_min = std::min(d.d_mate_min, dist);
      d.d_mate_max = std::max(d.d_mate_max, dist);
      if (m.dead_reckoning) {
        const bool range = dist <= cfg_.acoustic_range_m;
        C += model(m.name, usv.position, m.position.head<2>()).predictCost(o.position, q.head<2>(), range);  // Eqs. 2-6
      }
    }
    d.d_target = target.distance(o.position);
    d.d_ship = (o.position - cfg_.command_ship).norm();
    d.boundary_excess = env.excess(o.position);
    o.error_cost = C;
    CnaPenalties all;
    CnaConfig cum = cfg_;
    cum.cumulative_penalties = true;
    applyPenalties(0.0, d, cum, &all);
    o.violated = all;
    o.cost = applyPenalties(C, d, cfg_, &o.fired);
    finishOption(o, usv, mates, target, env);
    out.push_back(o);
  }
  return out;
}

const HeadingOption& CnaPlanner::choose(const std::vector<HeadingOption>& options) {
  if (options.empty()) throw std::invalid_argument("cna: no heading options to choose from");
  const bool any_feasible = std::any_of(options.begin(), options.end(), [](const HeadingOption& o) { return o.feasible; });
  const HeadingOption* best = nullptr;
  for (const auto& o : options) {
    if (any_feasible && !o.feasible) continue;
    if (!best) {
      best = &o;
      continue;
    }
    if (!any_feasible) {  // least violation first
      if (o.violation_m < best->violation_m - 1e-9) { best = &o; continue; }
      if (o.violation_m > best->violation_m + 1e-9) continue;
    }
    if (o.cost < best->cost - 1e-12 ||
        (std::abs(o.cost - best->cost) <= 1e-12 && std::abs(o.delta_rad) < std::abs(best->delta_rad)))
      best = &o;
  }
  return *best;
}

HeadingOption CnaPlanner::plan(const Pose2& usv, const std::vector<CnaTeammate>& mates, const TargetRegion& target,
                               const Environment& env) {
  const auto opts = evaluate(usv, mates, target, env);
  return choose(opts);
}

HeadingOption CnaPlanner::planToward(const Pose2& usv, const Vec2& goal, const std::vector<CnaTeammate>& mates,
                                     const TargetRegion& target, const Environment& env) const {
  std::vector<HeadingOption> opts;
  const auto deltas = headingOptions();
  for (const double delta : deltas) {
    HeadingOption o;
    o.delta_rad = delta;
    o.heading_rad = wrapAngle(usv.yaw_rad + delta);
    o.position = propagate(usv.position, usv.yaw_rad, o.heading_rad, cfg_.period_s);
    o.cost = o.error_cost = (o.position - goal).norm();
    finishOption(o, usv, mates, target, env);
    opts.push_back(o);
  }
  return choose(opts);
}

void CnaPlanner::commit(const Vec2& usv, const std::vector<CnaTeammate>& mates, const std::vector<bool>& range) {
  for (std::size_t j = 0; j < mates.size(); ++j) {
    if (!mates[j].dead_reckoning) continue;
    auto& m = model(mates[j].name, usv, mates[j].position.head<2>());
    m.advance(usv, mates[j].position.head<2>(), j < range.size() && range[j]);
  }
}

double CnaPlanner::modelledError(const std::string& name) const {
  const auto it = models_.find(name);
  return it == models_.end() ? 0.0 : it->second->rms();
}

}  // namespace mrobot
