#pragma once
// Energy-aware Q-learning (beyond the thesis): Algorithm 2 with a heading in the state and the
// EnergyModel's move cost in the reward.

#include "search_planner/energy.h"
#include "search_planner/q_learning.h"

#include <random>
#include <vector>

namespace search_planner {
/**
 * Tabular Q-learning over (cell, heading) states, heading = direction of the last move (one of
 * the 8 neighbour directions), so a turn's energy is a property of the state-action pair.
 * Reward of a move from (s, h) into cell s' with direction a:
 *   r = payout(s') - price * E(h, a)     (reward_gain * payout for the goal; Eq. 4.32 update)
 * where E = |step| + turn_cost * |a - h| [m-equivalent] (EnergyModel) and `price` [bit per
 * m-equivalent] is what a metre-equivalent of energy is worth elsewhere. Payouts are consumed
 * when an episode enters a cell, as in QLearner. Every episode starts at the vehicle's state;
 * exploration, convergence and the loop guard of the path are those of QLearner.
 */
class EnergyQLearner {
 public:
  explicit EnergyQLearner(const QLearningConfig& config = QLearningConfig());
  const QLearningConfig& config() const { return config_; }

  /**
   * Learns Q for one goal and extracts the greedy path start -> goal.
   * @param nx,ny, cell_size_m  grid size and cell edge [m]
   * @param cell_reward   payout of the next look at each cell [bit]
   * @param reward_after  payout of the look after that [bit] (a cell entered twice)
   * @param start,goal    cell indices, start != goal
   * @param start_heading_rad vehicle heading at the start (ENU) [rad]
   * @param energy        move cost model (turn cost)
   * @param price         [bit / m-equivalent] >= 0, value of energy
   * @throws std::invalid_argument / std::out_of_range on bad sizes, cells or price
   */
  QLearningResult learnPath(int nx, int ny, double cell_size_m, const std::vector<double>& cell_reward,
                            const std::vector<double>& reward_after, int start, int goal, double start_heading_rad,
                            const EnergyModel& energy, double price, LearnerRng& rng);

 private:
  QLearningConfig config_;
  std::vector<double> q_;  // (cell, heading) x 8 moves
  std::vector<int> next_;  // cells x 8 successor cell or -1
  int grid_nx_ = -1, grid_ny_ = -1;
  double cost_[8][8] = {};  // move cost [m-equivalent] of move a after heading h
  double cost_cell_size_m_ = -1.0, cost_turn_ = -1.0;
  // scratch reused between calls (no allocation per goal once sized)
  std::vector<double> r_, r_again_, row_max_;
  std::vector<int> row_arg_, entered_;
  std::vector<unsigned> ready_;  // == generation_: the row was written in this call
  unsigned generation_ = 0;
  std::vector<char> seen_;
};

}  // namespace search_planner
