#include "tracking_planner/tracking_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include "vehicle_sims/angles.h"

namespace tracking_planner {
namespace {
using vehicle_sims::kPi;

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw std::invalid_argument("TrackingPlanner: " + what);
  }
}

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

void validateEstimate(const TargetEstimate& e, const std::string& name) {
  require(finite(e.position_m), name + ".position_m is not finite");
  require(std::isfinite(e.speed_mps) && e.speed_mps >= 0.0, name + ".speed_mps must be finite and >= 0");
  require(std::isfinite(e.heading_rad), name + ".heading_rad is not finite");
}

double wrappedAbsDiff(double a, double b) { return std::abs(vehicle_sims::angleDiff(a, b)); }

int timeLimitLevels(const ReplanConfig& c, int num_levels) {
  return c.time_limit_levels > 0 ? c.time_limit_levels : std::max(1, num_levels - 2);
}
}  // namespace

void ReplanConfig::validate() const {
  require(std::isfinite(speed_change_fraction) && speed_change_fraction > 0.0,
          "replan.speed_change_fraction must be > 0");
  require(std::isfinite(heading_change_fraction) && heading_change_fraction > 0.0,
          "replan.heading_change_fraction must be > 0");
  require(std::isfinite(heading_full_scale_rad) && heading_full_scale_rad > 0.0,
          "replan.heading_full_scale_rad must be > 0");
  require(time_limit_levels >= 0, "replan.time_limit_levels must be >= 0");
  require(std::isfinite(min_reference_speed_mps) && min_reference_speed_mps > 0.0,
          "replan.min_reference_speed_mps must be > 0");
  require(std::isfinite(tolerance) && tolerance >= 0.0 && tolerance < 1e-3, "replan.tolerance must be in [0, 1e-3)");
}

std::string ReplanDecision::describe() const {
  std::string s;
  auto add = [&s](bool on, const char* name) {
    if (on) {
      s += s.empty() ? "" : ",";
      s += name;
    }
  };
  add(no_plan, "no_plan");
  add(speed, "speed");
  add(heading, "heading");
  add(time, "time");
  return s.empty() ? "none" : s;
}

void TrackingPlannerConfig::validate() const {
  lookahead.validate();
  goals.validate();
  qlearning.validate();
  replan.validate();
}

ReplanDecision evaluateReplan(const ReplanConfig& config, const TargetEstimate& reference, double reference_time_s,
                              const TargetEstimate& current, double time_s, double ts_s, int num_levels) {
  config.validate();
  validateEstimate(reference, "reference");
  validateEstimate(current, "estimate");
  require(std::isfinite(reference_time_s) && std::isfinite(time_s), "non-finite time");
  require(std::isfinite(ts_s) && ts_s > 0.0, "ts_s must be > 0");
  require(num_levels >= 1, "num_levels must be >= 1");

  ReplanDecision d;
  // 1. speed estimate change relative to the speed at the last plan ("% difference").
  const double v_ref = std::max(reference.speed_mps, config.min_reference_speed_mps);
  d.speed_change_fraction = std::abs(current.speed_mps - reference.speed_mps) / v_ref;
  d.speed = d.speed_change_fraction >= config.speed_change_fraction - config.tolerance;
  // 2. heading estimate change as a fraction of a half turn (see ReplanConfig).
  d.heading_change_fraction =
      wrappedAbsDiff(current.heading_rad, reference.heading_rad) / config.heading_full_scale_rad;
  const bool heading_defined = std::max(current.speed_mps, reference.speed_mps) >= config.min_reference_speed_mps;
  d.heading = heading_defined && d.heading_change_fraction >= config.heading_change_fraction - config.tolerance;
  // 3. time limit L_(N-2) x ts (Table 5.1).
  d.time_since_plan_s = time_s - reference_time_s;
  d.time_limit_s = timeLimitLevels(config, num_levels) * ts_s;
  d.time = d.time_since_plan_s >= d.time_limit_s - config.tolerance * std::max(1.0, d.time_limit_s);
  return d;
}

TrackingPlanner::TrackingPlanner(const TrackingPlannerConfig& config, SnrFunction snr, PayoutFunction payout)
    : config_(config),
      mapper_((config.validate(), config.lookahead), std::move(snr), std::move(payout)),
      qlearning_(config.qlearning) {}

double TrackingPlanner::replanTimeLimit() const {
  return timeLimitLevels(config_.replan, config_.lookahead.num_levels) * cellCrossingTime();
}

std::vector<LookaheadLevel> TrackingPlanner::predictLevels(const TargetEstimate& estimate, double time_s) const {
  validateEstimate(estimate, "estimate");
  return predictConstantVelocity(estimate.position_m, estimate.speed_mps, estimate.heading_rad, time_s,
                                 cellCrossingTime(), config_.lookahead.num_levels);
}

const TrackingPlan& TrackingPlanner::plan(const TeamPlanRequest& request, std::mt19937_64& rng) {
  require(std::isfinite(request.time_s), "request.time_s is not finite");
  require(!request.uuv_positions_m.empty(), "request.uuv_positions_m is empty");
  for (std::size_t j = 0; j < request.uuv_positions_m.size(); ++j) {
    require(finite(request.uuv_positions_m[j]), "request.uuv_positions_m[" + std::to_string(j) + "] is not finite");
  }
  validateEstimate(request.estimate, "request.estimate");

  TrackingPlan p;
  p.time_s = request.time_s;
  p.ts_s = cellCrossingTime();
  p.estimate = request.estimate;
  p.levels = request.levels.empty() ? predictLevels(request.estimate, request.time_s) : request.levels;
  p.payout_maps = mapper_.computeMaps(p.levels);                                        // Sec. 5.1.3, Fig. 5.3
  p.goals = selectGoals(p.payout_maps.back(), request.uuv_positions_m, config_.goals);  // Fig. 5.4
  std::vector<CellIndex> goal_cells;
  goal_cells.reserve(p.goals.goals.size());
  for (const Goal& g : p.goals.goals) {
    goal_cells.push_back(g.cell);
  }
  p.paths = qlearning_.plan(p.payout_maps, request.uuv_positions_m, goal_cells, rng);  // Algorithm 3
  last_ = std::move(p);
  return *last_;
}

ReplanDecision TrackingPlanner::needsReplan(double time_s, const TargetEstimate& estimate) const {
  if (!last_) {
    ReplanDecision d;
    d.no_plan = true;
    d.time_limit_s = replanTimeLimit();
    return d;
  }
  return evaluateReplan(config_.replan, last_->estimate, last_->time_s, estimate, time_s, last_->ts_s,
                        config_.lookahead.num_levels);
}

const TrackingPlan& TrackingPlanner::lastPlan() const {
  if (!last_) {
    throw std::logic_error("TrackingPlanner::lastPlan: no plan yet");
  }
  return *last_;
}

}  // namespace tracking_planner
