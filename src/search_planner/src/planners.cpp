#include "search_planner/planners.h"

#include "search_planner/payout.h"
#include "search_planner/search_grid.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include "vehicle_sims/angles.h"

namespace search_planner {
PayoutMatrix::PayoutMatrix(const SearchGrid& grid, const std::vector<double>& belief, const PayoutTable& table)
    : cells_(grid.cellCount()), passes_(table.maxPasses()) {
  if (static_cast<int>(belief.size()) != cells_)
    throw std::invalid_argument("belief: size must equal the grid's cell count");
  values_.resize(static_cast<std::size_t>(cells_) * passes_);
  for (int c = 0; c < cells_; ++c)
    table.payouts(grid.snr(c), belief[c], &values_[static_cast<std::size_t>(c) * passes_]);
}

double PayoutMatrix::cumulative(int cell, int k) const {
  double s = 0.0;
  for (int i = 1; i <= std::min(k, passes_); ++i) s += at(cell, i);
  return s;
}

namespace {
void checkRequest(const PlanRequest& r) {
  if (!r.grid || !r.energy || !r.payout)
    throw std::invalid_argument("PlanRequest: grid, energy and payout must be set");
  if (static_cast<int>(r.looks.size()) != r.grid->cellCount() || r.payout->cells() != r.grid->cellCount())
    throw std::invalid_argument("PlanRequest: looks/payout sizes must equal the cell count");
  r.grid->checkCell(r.current_cell);
}

bool better(double pay, double e, int c, double best_pay, double best_e, int best_c) {
  const double tol = 1e-12 * std::max(1.0, std::fabs(best_pay));
  if (pay > best_pay + tol) return true;
  if (pay < best_pay - tol) return false;
  if (e < best_e - 1e-9) return true;
  if (e > best_e + 1e-9) return false;
  return c < best_c;
}
}  // namespace

int bestPayoutCell(const PlanRequest& req, const VehiclePose& pose, int current, const std::vector<int>& looks,
                   double max_energy) {
  int best = -1;
  double best_pay = -1.0, best_e = std::numeric_limits<double>::infinity();
  for (int c = 0; c < req.grid->cellCount(); ++c) {
    if (c == current) continue;
    VehiclePose q;
    const double e = req.energy->move(pose, req.grid->centreX(c), req.grid->centreY(c), q).energy;
    if (e > max_energy) continue;
    const double pay = req.payout->at(c, looks[c] + 1);
    if (best < 0 || better(pay, e, c, best_pay, best_e, best)) {
      best = c;
      best_pay = pay;
      best_e = e;
    }
  }
  return best;
}

std::vector<int> BoustrophedonPlanner::plan(const PlanRequest& req) {
  checkRequest(req);
  stats_ = PlanStats();
  const SearchGrid& g = *req.grid;
  if (!started_) {
    // Sweep order re-based so that it starts at the current cell (cell 0 in the study).
    order_ = boustrophedonOrder(g.nx(), g.ny(), 2);
    order_.pop_back();  // back at the first cell's neighbour; the cycle continues forwards
    started_ = true;
    next_ = 1;  // order_[0] is the start cell, looked at by the mission's first look
    if (order_[0] != req.current_cell) next_ = 0;
  }
  std::vector<int> out;
  VehiclePose pose = req.pose;
  double used = 0.0;
  const std::size_t period = order_.size();
  while (true) {
    const int c = order_[next_ % period];
    VehiclePose q;
    const double e = req.energy->move(pose, g.centreX(c), g.centreY(c), q).energy;
    if (used + e > req.energy_allowance + 1e-6) break;
    used += e;
    pose = q;
    out.push_back(c);
    ++next_;
    if (out.size() > 100000) break;
  }
  return out;
}

std::vector<int> GreedyPlanner::plan(const PlanRequest& req) {
  checkRequest(req);
  stats_ = PlanStats();
  std::vector<int> looks = req.looks;
  std::vector<int> out;
  VehiclePose pose = req.pose;
  int current = req.current_cell;
  double left = req.energy_allowance + 1e-6;
  while (true) {
    const int c = bestPayoutCell(req, pose, current, looks, left);
    if (c < 0 || req.payout->at(c, looks[c] + 1) <= 0.0) break;
    VehiclePose q;
    left -= req.energy->move(pose, req.grid->centreX(c), req.grid->centreY(c), q).energy;
    pose = q;
    current = c;
    ++looks[c];
    out.push_back(c);
    ++stats_.goals;
  }
  return out;
}

QLearningPlanner::QLearningPlanner(const QLearningConfig& config, std::uint64_t seed) : learner_(config), rng_(seed) {}

std::vector<int> QLearningPlanner::plan(const PlanRequest& req) {
  checkRequest(req);
  stats_ = PlanStats();
  const SearchGrid& g = *req.grid;
  const int n = g.cellCount();
  std::vector<int> looks = req.looks;
  std::vector<int> out;
  std::vector<double> reward(static_cast<std::size_t>(n)), reward_after(reward);
  VehiclePose pose = req.pose;
  int current = req.current_cell;
  double left = req.energy_allowance + 1e-6;
  while (n > 1) {
    // Goal: highest next-look payout anywhere (reachability is the path's business).
    const int goal = bestPayoutCell(req, pose, current, looks, std::numeric_limits<double>::infinity());
    if (goal < 0 || req.payout->at(goal, looks[goal] + 1) <= 0.0) break;
    for (int c = 0; c < n; ++c) {
      reward[c] = req.payout->at(c, looks[c] + 1);
      reward_after[c] = req.payout->at(c, looks[c] + 2);
    }
    const QLearningResult res =
        learner_.learnPath(g.nx(), g.ny(), reward, current, goal, rng_, pose.heading_rad, &reward_after);
    ++stats_.goals;
    stats_.episodes += res.episodes;
    stats_.unconverged_goals += res.converged ? 0 : 1;
    stats_.looping_policies += res.policy_reached_goal ? 0 : 1;
    bool truncated = false;
    for (int c : res.path) {
      VehiclePose q;
      const double e = req.energy->move(pose, g.centreX(c), g.centreY(c), q).energy;
      if (e > left) {
        truncated = true;
        break;
      }
      left -= e;
      pose = q;
      current = c;
      ++looks[c];
      out.push_back(c);
    }
    if (truncated) break;
  }
  return out;
}

QLearningEnergyPlanner::QLearningEnergyPlanner(const QLearningConfig& config, std::uint64_t seed)
    : learner_(config), rng_(seed) {}

namespace {
// Sum of the payouts the looks of `plan` take [bit] (each look the next pass of its cell).
double planInformation(const PlanRequest& req, const std::vector<int>& plan) {
  std::vector<int> looks = req.looks;
  double sum = 0.0;
  for (int c : plan) sum += req.payout->at(c, ++looks[static_cast<std::size_t>(c)]);
  return sum;
}

// Lawnmower continuation from the current cell: the repeated boustrophedon cycle entered at the
// current cell (where its next step keeps the heading, if such an entry exists), flown until the
// energy allowance is spent.
std::vector<int> lawnmowerFrom(const PlanRequest& req) {
  const SearchGrid& g = *req.grid;
  std::vector<int> cycle = boustrophedonOrder(g.nx(), g.ny(), 2);
  cycle.pop_back();
  const std::size_t period = cycle.size();
  std::size_t entry = period;
  for (std::size_t k = 0; k < period; ++k) {
    if (cycle[k] != req.current_cell) continue;
    const int nxt = cycle[(k + 1) % period];
    const double dir =
        std::atan2(g.centreY(nxt) - g.centreY(req.current_cell), g.centreX(nxt) - g.centreX(req.current_cell));
    if (entry == period || std::fabs(vehicle_sims::angleDiff(dir, req.pose.heading_rad)) < 1e-6) entry = k;
  }
  std::vector<int> out;
  if (entry == period) return out;
  VehiclePose pose = req.pose;
  double used = 0.0;
  for (std::size_t k = entry + 1; out.size() < 100000; ++k) {
    const int c = cycle[k % period];
    VehiclePose q;
    const double e = req.energy->move(pose, g.centreX(c), g.centreY(c), q).energy;
    if (used + e > req.energy_allowance + 1e-6) break;
    used += e;
    pose = q;
    out.push_back(c);
  }
  return out;
}
}  // namespace

std::vector<int> QLearningEnergyPlanner::plan(const PlanRequest& req) {
  checkRequest(req);
  // The Q-learning plan competes with the lawnmower and greedy plans of the same segment, from
  // the same pose and energy: the one whose looks take the most expected information is flown
  // (ties: Q-learning). Expected information is the payout sum of Eq. 4.31, the quantity every
  // planner here maximises, so the choice needs no knowledge the others lack.
  PlanRequest whole = req;  // the proposals are compared over the rest of the mission
  whole.energy_allowance = std::max(req.energy_allowance, req.energy_horizon);
  std::vector<int> best = qPlan(whole);
  const PlanStats q_stats = stats_;
  double best_info = planInformation(req, best);
  int chosen = 0;
  std::vector<int> lawn = lawnmowerFrom(whole);
  const double lawn_info = planInformation(req, lawn);
  if (lawn_info > best_info + 1e-9) {
    best.swap(lawn);
    best_info = lawn_info;
    chosen = 1;
  }
  GreedyPlanner greedy;
  std::vector<int> gr = greedy.plan(whole);
  if (planInformation(req, gr) > best_info + 1e-9) {
    best.swap(gr);
    chosen = 2;
  }
  stats_ = q_stats;
  stats_.q_plans_flown = chosen == 0 ? 1 : 0;
  // This segment flies the prefix its allowance pays for.
  std::vector<int> out;
  VehiclePose pose = req.pose;
  double left = req.energy_allowance + 1e-6;
  for (int c : best) {
    VehiclePose q;
    const double e = req.energy->move(pose, req.grid->centreX(c), req.grid->centreY(c), q).energy;
    if (e > left) break;
    left -= e;
    pose = q;
    out.push_back(c);
  }
  return out;
}

std::vector<int> QLearningEnergyPlanner::qPlan(const PlanRequest& req) {
  stats_ = PlanStats();
  const SearchGrid& g = *req.grid;
  const int n = g.cellCount();
  std::vector<int> looks = req.looks;
  std::vector<int> out;
  std::vector<double> reward(static_cast<std::size_t>(n)), reward_after(reward);
  VehiclePose pose = req.pose;
  int current = req.current_cell;
  double left = req.energy_allowance + 1e-6;
  while (n > 1) {
    // Goal: most information per metre-equivalent among the cells the energy left reaches.
    int goal = -1;
    double best_rate = 0.0, best_e = 0.0;
    for (int c = 0; c < n; ++c) {
      if (c == current) continue;
      VehiclePose q;
      const double e = req.energy->move(pose, g.centreX(c), g.centreY(c), q).energy;
      const double pay = req.payout->at(c, looks[c] + 1);
      if (e > left || e <= 1e-9 || pay <= 0.0) continue;
      const double rate = pay / e;
      const double tol = 1e-12 * std::max(best_rate, 1e-300);
      if (goal < 0 || rate > best_rate + tol || (rate >= best_rate - tol && e < best_e - 1e-9)) {
        goal = c;
        best_rate = rate;
        best_e = e;
      }
    }
    if (goal < 0) break;
    for (int c = 0; c < n; ++c) {
      reward[c] = req.payout->at(c, looks[c] + 1);
      reward_after[c] = req.payout->at(c, looks[c] + 2);
    }
    const QLearningResult res = learner_.learnPath(g.nx(), g.ny(), g.config().cell_size_m, reward, reward_after,
                                                   current, goal, pose.heading_rad, *req.energy, best_rate, rng_);
    ++stats_.goals;
    stats_.episodes += res.episodes;
    stats_.unconverged_goals += res.converged ? 0 : 1;
    stats_.looping_policies += res.policy_reached_goal ? 0 : 1;
    std::size_t taken = 0;
    for (int c : res.path) {
      VehiclePose q;
      const double e = req.energy->move(pose, g.centreX(c), g.centreY(c), q).energy;
      if (e > left) break;
      left -= e;
      pose = q;
      current = c;
      ++looks[c];
      out.push_back(c);
      ++taken;
    }
    if (taken == 0) break;  // not even the path's first step is affordable
  }
  return out;
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"qlearning", "qlearning_energy", "greedy", "boustrophedon"};
  return names;
}

std::unique_ptr<SearchPlanner> makePlanner(const std::string& name, const QLearningConfig& q, std::uint64_t seed) {
  if (name == "qlearning") return std::make_unique<QLearningPlanner>(q, seed);
  if (name == "qlearning_energy") return std::make_unique<QLearningEnergyPlanner>(q, seed);
  if (name == "greedy") return std::make_unique<GreedyPlanner>();
  if (name == "boustrophedon") return std::make_unique<BoustrophedonPlanner>();
  throw std::invalid_argument("planner = '" + name + "': unknown (qlearning, qlearning_energy, greedy, boustrophedon)");
}

}  // namespace search_planner
