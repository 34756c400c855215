#pragma once
// Search planners behind one interface (Q-learning, greedy, boustrophedon), chosen by name.

#include "search_planner/energy.h"
#include "search_planner/energy_q_learning.h"
#include "search_planner/q_learning.h"

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace search_planner {
class SearchGrid;
class PayoutTable;

/**
 * Payout matrix pi(n, l) of one planning segment (Eq. 4.31), each cell's row computed from its
 * belief at the segment start. Looks beyond the tabulated pass count pay 0.
 */
class PayoutMatrix {
 public:
  PayoutMatrix() = default;
  /** @throws std::invalid_argument if belief.size() != grid.cellCount() */
  PayoutMatrix(const SearchGrid& grid, const std::vector<double>& belief, const PayoutTable& table);
  int cells() const { return cells_; }
  int passes() const { return passes_; }
  /// Payout [bit] of the k-th look (k >= 1) of `cell` within the segment.
  double at(int cell, int k) const {
    return (k >= 1 && k <= passes_) ? values_[static_cast<std::size_t>(cell * passes_ + k - 1)] : 0.0;
  }
  /// Expected information of k looks, I*(k) = sum of the first k payouts [bit].
  double cumulative(int cell, int k) const;

 private:
  int cells_ = 0;
  int passes_ = 0;
  std::vector<double> values_;
};

/// Everything a planner may use to plan one segment.
struct PlanRequest {
  const SearchGrid* grid = nullptr;
  const EnergyModel* energy = nullptr;
  const PayoutMatrix* payout = nullptr;
  std::vector<int> looks;         ///< looks per cell already planned in this segment
  int current_cell = 0;           ///< cell the vehicle is at (its centre)
  VehiclePose pose;               ///< vehicle pose at the segment start
  double energy_allowance = 0.0;  ///< [m-equivalent] energy the segment may use
  double energy_horizon = 0.0;    ///< [m-equivalent] energy left in the mission (>= allowance;
                                  ///< below the allowance: the allowance)
};

/// Statistics of the last plan() call.
struct PlanStats {
  int goals = 0;              ///< Q-learning goals planned (greedy: selections)
  int episodes = 0;           ///< Q-learning episodes run in total
  int unconverged_goals = 0;  ///< goals whose learning hit max_episodes
  int looping_policies = 0;   ///< goals whose greedy policy had to be completed
  int q_plans_flown = 0;      ///< qlearning_energy: segments whose Q-learning plan was flown
};

/**
 * A search planner: returns the ordered cells to visit (a look at each) in one segment, whose
 * total move energy from request.pose does not exceed request.energy_allowance.
 * Planners may keep state between segments (boustrophedon progress); one instance per mission.
 */
class SearchPlanner {
 public:
  virtual ~SearchPlanner() = default;
  virtual std::string name() const = 0;
  virtual std::vector<int> plan(const PlanRequest& request) = 0;
  const PlanStats& stats() const { return stats_; }

 protected:
  PlanStats stats_;
};

/// Lawnmower rows along x, repeated back and forth (order of boustrophedonOrder()).
class BoustrophedonPlanner : public SearchPlanner {
 public:
  std::string name() const override { return "boustrophedon"; }
  std::vector<int> plan(const PlanRequest& request) override;

 private:
  std::vector<int> order_;
  std::size_t next_ = 0;
  bool started_ = false;
};

/**
 * Greedy (Baylog & Wettergren): repeatedly go straight to the cell with the highest next-look
 * payout (ties: least energy, then lowest index), never the current cell; only that cell is
 * looked at. When the best cell is unaffordable the best affordable one is taken.
 */
class GreedyPlanner : public SearchPlanner {
 public:
  std::string name() const override { return "greedy"; }
  std::vector<int> plan(const PlanRequest& request) override;
};

/**
 * Q-learning planner (Algorithm 2): goal = the cell with the highest next-look payout (ties as
 * greedy), its reward multiplied by reward_gain; Q-learning finds the path of neighbour moves
 * there; every cell on the path is looked at; pass counts and rewards are then updated and
 * the next goal is chosen, until the segment's energy is spent.
 */
class QLearningPlanner : public SearchPlanner {
 public:
  QLearningPlanner(const QLearningConfig& config, std::uint64_t seed);
  std::string name() const override { return "qlearning"; }
  std::vector<int> plan(const PlanRequest& request) override;

 private:
  QLearner learner_;
  LearnerRng rng_;
};

/**
 * Energy-aware Q-learning (beyond the thesis). Goal = the cell with the most next-look
 * information per metre-equivalent of the straight move there (ties: least energy, then index);
 * EnergyQLearner finds the path of neighbour moves, with each move's energy priced at that
 * goal's rate (bit per m-equivalent), so the path trades the payouts it collects against the
 * turns and distance it costs. Every cell on the path is looked at; when the path's next step
 * is unaffordable, the goal is chosen again among the cells the remaining energy reaches.
 * The Q-learning plan is compared with the lawnmower continuation and the greedy plan from the
 * same pose, each planned for all the energy the mission has left (energy_horizon): the plan
 * whose looks take the most expected information (sum of payouts, Eq. 4.31, from the current
 * beliefs) is flown for this segment's allowance, ties to Q-learning.
 */
class QLearningEnergyPlanner : public SearchPlanner {
 public:
  QLearningEnergyPlanner(const QLearningConfig& config, std::uint64_t seed);
  std::string name() const override { return "qlearning_energy"; }
  std::vector<int> plan(const PlanRequest& request) override;

 private:
  std::vector<int> qPlan(const PlanRequest& request);
  EnergyQLearner learner_;
  LearnerRng rng_;
};

/// Planner names makePlanner() accepts.
const std::vector<std::string>& plannerNames();

/**
 * Factory by name: "qlearning", "qlearning_energy", "greedy" or "boustrophedon".
 * @throws std::invalid_argument naming an unknown planner
 */
std::unique_ptr<SearchPlanner> makePlanner(const std::string& name, const QLearningConfig& q, std::uint64_t seed);

/// Best next cell (highest payout of its next look; ties: least move energy, then index).
int bestPayoutCell(const PlanRequest& request, const VehiclePose& pose, int current_cell, const std::vector<int>& looks,
                   double max_energy);

}  // namespace search_planner
