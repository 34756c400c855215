#include "tracking_planner/goal_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include "vehicle_sims/angles.h"

namespace tracking_planner {
using vehicle_sims::kPi;

void GoalSelectionConfig::validate() const {
  if (!(std::isfinite(min_goal_spacing_m) && min_goal_spacing_m >= 0.0)) {
    throw std::invalid_argument("GoalSelectionConfig: min_goal_spacing_m must be >= 0");
  }
  if (!(std::isfinite(min_bearing_separation_rad) && min_bearing_separation_rad >= 0.0 &&
        min_bearing_separation_rad <= kPi)) {
    throw std::invalid_argument("GoalSelectionConfig: min_bearing_separation_rad must be in [0, pi]");
  }
}

namespace {

void checkSelectGoalsInputs(const PayoutMap& final_map, const std::vector<Eigen::Vector2d>& uuv_positions_m) {
  const std::size_t n = uuv_positions_m.size();
  if (n == 0 || n > 8) {
    throw std::invalid_argument("selectGoals: uuv_positions_m must hold 1..8 UUVs (got " + std::to_string(n) + ")");
  }
  for (const auto& p : uuv_positions_m) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      throw std::invalid_argument("selectGoals: non-finite UUV position");
    }
  }
  if (final_map.payout_bits.size() != final_map.grid.size()) {
    throw std::invalid_argument("selectGoals: final_map payout size does not match its grid");
  }
}

// Cells with positive payout outside the stand-off, highest payout first (ties in cell order).
std::vector<std::size_t> rankedCandidates(const PayoutMap& final_map) {
  const MapGrid& g = final_map.grid;
  std::vector<std::size_t> order;
  order.reserve(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (final_map.payout_bits[k] > 0.0 && !final_map.insideStandoff(g.cell(k))) {
      order.push_back(k);
    }
  }
  if (order.empty()) {
    throw std::invalid_argument("selectGoals: final_map has no positive-payout cell outside the stand-off");
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return final_map.payout_bits[a] > final_map.payout_bits[b]; });
  return order;
}

Goal makeGoal(const PayoutMap& final_map, std::size_t k) {
  const MapGrid& g = final_map.grid;
  Goal goal;
  goal.cell = g.cell(k);
  goal.position_m = g.cellCenter(goal.cell);
  goal.payout_bits = final_map.payout_bits[k];
  const Eigen::Vector2d d = goal.position_m - final_map.target_m;
  goal.bearing_from_target_rad = std::atan2(d.y(), d.x());
  return goal;
}

// True when cand keeps the (enabled) spacing and bearing separation from every chosen goal.
bool keepsApart(const Goal& cand, const std::vector<Goal>& chosen, const GoalSelectionConfig& config, bool use_spacing,
                bool use_bearing) {
  for (const Goal& c : chosen) {
    if (use_spacing && (cand.position_m - c.position_m).norm() < config.min_goal_spacing_m) {
      return false;
    }
    if (use_bearing && std::abs(vehicle_sims::angleDiff(cand.bearing_from_target_rad, c.bearing_from_target_rad)) <
                           config.min_bearing_separation_rad) {
      return false;
    }
  }
  return true;
}

// n goals taken greedily down the ranking; sets relaxation to the last pass that added one.
std::vector<Goal> pickSpreadGoals(const PayoutMap& final_map, const std::vector<std::size_t>& order, std::size_t n,
                                  const GoalSelectionConfig& config, int& relaxation) {
  std::vector<Goal> chosen;
  std::vector<std::size_t> chosen_k;
  // Pass 0: all constraints; pass 1: no bearing separation; pass 2: no spacing either.
  for (int pass = 0; pass < 3 && chosen.size() < n; ++pass) {
    const bool use_bearing = pass == 0;
    const bool use_spacing = pass <= 1;
    for (std::size_t k : order) {
      if (chosen.size() >= n) {
        break;
      }
      if (std::find(chosen_k.begin(), chosen_k.end(), k) != chosen_k.end()) {
        continue;
      }
      const Goal cand = makeGoal(final_map, k);
      if (keepsApart(cand, chosen, config, use_spacing, use_bearing)) {
        chosen.push_back(cand);
        chosen_k.push_back(k);
        if (pass > 0) {
          relaxation = pass;
        }
      }
    }
  }
  if (chosen.size() < n) {
    throw std::invalid_argument("selectGoals: fewer positive-payout cells than UUVs");
  }
  return chosen;
}

// Assignment minimising the summed UUV -> goal distance (exhaustive over n! <= 40320):
// best[j] is the index into goals of UUV j's goal.
std::vector<std::size_t> cheapestAssignment(const std::vector<Eigen::Vector2d>& uuv_positions_m,
                                            const std::vector<Goal>& goals) {
  const std::size_t n = uuv_positions_m.size();
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<std::size_t> best = perm;
  double best_cost = std::numeric_limits<double>::infinity();
  do {
    double cost = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      cost += (uuv_positions_m[j] - goals[perm[j]].position_m).norm();
    }
    if (cost < best_cost - 1e-9) {
      best_cost = cost;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace

GoalSelection selectGoals(const PayoutMap& final_map, const std::vector<Eigen::Vector2d>& uuv_positions_m,
                          const GoalSelectionConfig& config) {
  config.validate();
  checkSelectGoalsInputs(final_map, uuv_positions_m);
  const std::size_t n = uuv_positions_m.size();
  GoalSelection result;
  const std::vector<Goal> chosen =
      pickSpreadGoals(final_map, rankedCandidates(final_map), n, config, result.relaxation);
  const std::vector<std::size_t> best = cheapestAssignment(uuv_positions_m, chosen);
  result.goals.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    result.goals[j] = chosen[best[j]];
  }
  return result;
}

}  // namespace tracking_planner
