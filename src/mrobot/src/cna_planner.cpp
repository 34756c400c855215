#include "mrobot/cna_planner.h"

#include <algorithm>
#include <functional>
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
  if (planner != "greedy" && planner != "horizon")
    throw std::invalid_argument("cna.planner: unknown planner '" + planner + "' (use 'greedy' or 'horizon')");
  if (horizon_steps < 1 || horizon_steps > 12) bad("horizon_steps must be in [1, 12]", horizon_steps);
  if (horizon_branch < 1 || horizon_branch > 9) bad("horizon_branch must be in [1, 9]", horizon_branch);
  if (!(fix_probability >= 0.0 && fix_probability <= 1.0)) bad("fix_probability must be in [0, 1]", fix_probability);
  if (error_model != "ellipse" && error_model != "ekf")
    throw std::invalid_argument("cna.error_model: unknown model '" + error_model + "' (use 'ellipse' or 'ekf')");
}

Vec3 CnaTeammate::predict(double s) const {
  if (route.empty() || !(route_speed_mps > 0.0)) return position + s * velocity;
  Vec3 p = position;
  double left = s * route_speed_mps;
  for (const Vec3& w : route) {
    const double d = (w - p).norm();
    if (d >= left) return p + (d > 1e-12 ? Vec3((w - p) * (left / d)) : Vec3::Zero());
    left -= d;
    p = w;
  }
  return p;  // route finished: the mate waits at its last waypoint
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
  apply(in.d_mate_min < cfg.min_dist_m, f.too_close, 2.0 * (cfg.min_dist_m - in.d_mate_min));     // Eq. 7
  apply(in.d_mate_max > cfg.max_dist_m, f.too_far, in.d_mate_max - cfg.max_dist_m);               // Eq. 8
  apply(in.d_target < cfg.min_standoff_m, f.standoff, 2.0 * (cfg.min_standoff_m - in.d_target));  // Eq. 9
  apply(in.d_ship > cfg.comms_range_m, f.comms, in.d_ship - cfg.comms_range_m);                   // Eq. 10
  apply(in.boundary_excess > 0.0, f.boundary, 2.0 * in.boundary_excess);                          // tank wall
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
  if (it == models_.end()) {
    it = models_.emplace(name, makeErrorModel(cfg_.error_model, params_)).first;
    shadow_.emplace(name, makeErrorModel(cfg_.error_model == "ekf" ? "ellipse" : "ekf", params_));
    ekf_.emplace(name, EkfErrorModel(params_));
  }
  if (!it->second->initialized()) {
    it->second->initialize(usv, mate);
    shadow_.at(name)->initialize(usv, mate);
    ekf_.at(name).initialize(usv, mate);
  }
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
  Vec2 p_turn = p0 + arc;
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
                              const TargetRegion& target, const Environment& env, bool constrained,
                              bool lookahead) const {
  if (!constrained) return;
  o.violation_m = std::max(0.0, stepViolation(usv.position, usv.yaw_rad, o.heading_rad, mates, 0.0, target, env));
  o.feasible = o.violation_m <= 0.0;
  if (o.feasible && lookahead) {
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
  if (!usv.position.allFinite() || !std::isfinite(usv.yaw_rad)) throw std::invalid_argument("cna: non-finite USV pose");
  for (const auto& m : mates)
    if (!m.position.allFinite() || !m.velocity.allFinite())
      throw std::invalid_argument("cna: non-finite state of team-mate '" + m.name + "'");
  const double tau = cfg_.period_s;
  std::vector<HeadingOption> out;
  const auto deltas = headingOptions();
  for (const double delta : deltas) {
    HeadingOption o;
    o.delta_rad = delta;
    o.heading_rad = wrapAngle(usv.yaw_rad + delta);  // Eq. 1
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
        last_bearing_ = std::atan2(m.position.y() - usv.position.y(), m.position.x() - usv.position.x());
        const bool range = dist <= cfg_.acoustic_range_m;
        o.range_predicted = o.range_predicted || range;
        C += model(m.name, usv.position, m.position.head<2>()).predictCost(o.position, q.head<2>(), range);  // Eqs. 2-6
        o.shadow_error_cost += shadow_.at(m.name)->predictCost(o.position, q.head<2>(), range);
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
    o.shadow_cost = applyPenalties(o.shadow_error_cost, d, cfg_, nullptr);
    finishOption(o, usv, mates, target, env, cfg_.hard_constraints, cfg_.lookahead);
    out.push_back(o);
  }
  return out;
}

const HeadingOption& CnaPlanner::choose(const std::vector<HeadingOption>& options) {
  if (options.empty()) throw std::invalid_argument("cna: no heading options to choose from");
  const bool any_feasible =
      std::any_of(options.begin(), options.end(), [](const HeadingOption& o) { return o.feasible; });
  const HeadingOption* best = nullptr;
  for (const auto& o : options) {
    if (any_feasible && !o.feasible) continue;
    if (!best) {
      best = &o;
      continue;
    }
    if (!any_feasible) {  // least violation first
      if (o.violation_m < best->violation_m - 1e-9) {
        best = &o;
        continue;
      }
      if (o.violation_m > best->violation_m + 1e-9) continue;
    }
    if (o.cost < best->cost - 1e-12 ||
        (std::abs(o.cost - best->cost) <= 1e-12 && std::abs(o.delta_rad) < std::abs(best->delta_rad)))
      best = &o;
  }
  return *best;
}

const HeadingOption& CnaPlanner::chooseShadow(const std::vector<HeadingOption>& options) {
  std::vector<HeadingOption> sh = options;
  for (auto& o : sh) o.cost = o.shadow_cost;
  const HeadingOption& pick = choose(sh);
  return options[static_cast<std::size_t>(&pick - sh.data())];
}

ModelDisagreement CnaPlanner::compareModels(const std::vector<HeadingOption>& options) const {
  ModelDisagreement d;
  if (options.empty()) return d;
  const HeadingOption& a = choose(options);
  const HeadingOption& b = chooseShadow(options);
  d.differ = &a != &b;
  double lo = 1e300, hi = -1e300;
  bool some_range = false, some_no_range = false;
  for (const auto& o : options) {
    d.penalty_fired = d.penalty_fired || o.fired.any();
    lo = std::min(lo, o.error_cost);
    hi = std::max(hi, o.error_cost);
    // A predicted fix removes radial variance: options then differ by far more than alpha tau.
    const bool r = o.range_predicted;
    some_range = some_range || r;
    some_no_range = some_no_range || !r;
  }
  d.range_gated = some_range && some_no_range;
  d.spread_m2 = hi - lo;
  const bool primary_ekf = cfg_.error_model == "ekf";
  const HeadingOption& ell_pick = primary_ekf ? b : a;
  const HeadingOption& ekf_pick = primary_ekf ? a : b;
  d.regret_m2 = (primary_ekf ? ell_pick.error_cost : ell_pick.shadow_error_cost) -
                (primary_ekf ? ekf_pick.error_cost : ekf_pick.shadow_error_cost);
  for (const auto& [name, m] : (primary_ekf ? models_ : shadow_)) {
    const auto* ekf = dynamic_cast<const EkfErrorModel*>(m.get());
    if (!ekf) continue;
    const Eigen::Matrix2d& P = ekf->covariance();
    // The ellipse model keeps only the radial/tangential variances about the bearing: the
    // correlation it drops is rho = P_rt / sqrt(P_rr P_tt) in that frame.
    const Vec2 ur(std::cos(last_bearing_), std::sin(last_bearing_)), ut(-ur.y(), ur.x());
    const double prr = ur.dot(P * ur), ptt = ut.dot(P * ut), prt = ur.dot(P * ut);
    d.correlation = (prr > 0.0 && ptt > 0.0) ? std::abs(prt) / std::sqrt(prr * ptt) : 0.0;
  }
  return d;
}

double CnaPlanner::horizonCost(const Pose2& start, double first_delta, const std::vector<CnaTeammate>& mates,
                               const TargetRegion& target, const Environment& env) const {
  const double tau = cfg_.period_s;
  const int H = cfg_.horizon_steps;
  const double span = std::min(cfg_.max_turn_rate_rad_s * tau, kPi);
  const int B = cfg_.horizon_branch;
  std::vector<double> later(B, 0.0);
  if (B > 1)
    for (int i = 0; i < B; ++i) later[i] = -span + 2.0 * span * i / (B - 1);
  std::vector<Eigen::Matrix2d> P0;
  P0.reserve(mates.size());
  for (const auto& m : mates) P0.push_back(m.dead_reckoning ? ekf_.at(m.name).covariance() : Eigen::Matrix2d::Zero());
  ErrorModelParams p = params_;
  // Depth-first over the heading sequences; returns the least summed cost.
  std::function<double(const Vec2&, double, const std::vector<Eigen::Matrix2d>&, int, double)> dfs =
      [&](const Vec2& pos, double yaw, const std::vector<Eigen::Matrix2d>& P, int k, double delta) -> double {
    const double h = wrapAngle(yaw + delta);
    const Vec2 next = propagate(pos, yaw, h, tau);
    const double t = (k + 1) * tau;
    PenaltyInputs d;
    double C = 0.0;
    std::vector<Eigen::Matrix2d> Pn(P.size());
    for (std::size_t j = 0; j < mates.size(); ++j) {
      const Vec3 q = mates[j].predict(t);
      const double dist = (q - Vec3(next.x(), next.y(), 0.0)).norm();
      d.d_mate_min = std::min(d.d_mate_min, dist);
      d.d_mate_max = std::max(d.d_mate_max, dist);
      if (!mates[j].dead_reckoning) continue;
      const double pf = dist <= cfg_.acoustic_range_m ? cfg_.fix_probability : 0.0;
      const Eigen::Matrix2d Pno = EkfErrorModel::step(P[j], next, q.head<2>(), false, p);
      const Eigen::Matrix2d Pfix = EkfErrorModel::step(P[j], next, q.head<2>(), true, p);
      Pn[j] = pf * Pfix + (1.0 - pf) * Pno;  // expected covariance
      C += Pn[j].trace();
    }
    d.d_target = target.distance(next);
    d.d_ship = (next - cfg_.command_ship).norm();
    d.boundary_excess = env.excess(next);
    const double step_cost = applyPenalties(C, d, cfg_, nullptr);
    if (k + 1 >= H) return step_cost;
    double best = 1e300;
    for (const double d2 : later) best = std::min(best, dfs(next, h, Pn, k + 1, d2));
    return step_cost + best;
  };
  return dfs(start.position, start.yaw_rad, P0, 0, first_delta);
}

HeadingOption CnaPlanner::planHorizon(const Pose2& usv, const std::vector<CnaTeammate>& mates,
                                      const TargetRegion& target, const Environment& env,
                                      std::vector<HeadingOption>* options) {
  std::vector<HeadingOption> opts = evaluate(usv, mates, target, env);  // also initialises the models
  for (auto& o : opts) {
    o.cost = horizonCost(usv, o.delta_rad, mates, target, env);
    o.shadow_cost = o.cost;
  }
  HeadingOption best = choose(opts);
  if (options) *options = std::move(opts);
  return best;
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
    finishOption(o, usv, mates, target, env, true, true);  // goal seeking is always constrained
    opts.push_back(o);
  }
  return choose(opts);
}

void CnaPlanner::commit(const Vec2& usv, const std::vector<CnaTeammate>& mates, const std::vector<bool>& range) {
  for (std::size_t j = 0; j < mates.size(); ++j) {
    if (!mates[j].dead_reckoning) continue;
    auto& m = model(mates[j].name, usv, mates[j].position.head<2>());
    const bool r = j < range.size() && range[j];
    m.advance(usv, mates[j].position.head<2>(), r);
    shadow_.at(mates[j].name)->advance(usv, mates[j].position.head<2>(), r);
    ekf_.at(mates[j].name).advance(usv, mates[j].position.head<2>(), r);
  }
}

double CnaPlanner::modelledError(const std::string& name) const {
  const auto it = models_.find(name);
  return it == models_.end() ? 0.0 : it->second->rms();
}

}  // namespace mrobot
