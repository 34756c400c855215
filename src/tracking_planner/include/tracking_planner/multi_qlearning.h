#pragma once
/**
 * @file multi_qlearning.h
 * Algorithm 3 (thesis Fig. 5.5): Q-learning per UUV with a reward map that changes with the
 * look-ahead level: step t of an episode (t = 1, 2, ...) is rewarded from the payout map of
 * level min(t, N); once L_N is reached it is used for the rest of the episode.
 */

#include "tracking_planner/lookahead.h"

#include <Eigen/Core>

#include <random>
#include <vector>

namespace tracking_planner {

/** Q-learning parameters; defaults are Table 5.1 except where marked as a project choice. */
struct MultiQLearningConfig {
  double gamma = 0.5;        ///< discount factor (Table 5.1)
  double reward_gain = 6.0;  ///< goal reward = reward_gain * payout_N(goal) (Table 5.1, Table 4.2)
  double epsilon = 0.4;      ///< exploration probability (Table 5.1)
  double alpha = 0.1;        ///< learning rate (Table 5.1)
  /**
   * Project choice (deviation): reward per cell of progress along the geodesic (stand-off
   * avoiding) distance to the goal, in bits per cell. With gamma = 0.5 the goal reward is
   * worth 6 * 0.5^d after d cells, i.e. nothing on a 75 x 75 map, so a pure payout reward
   * does not lead the UUV to a goal tens of cells away. 0 = the thesis's reward exactly.
   */
  double progress_reward_bits = 0.25;
  /** Project choice: moves into a cell inside the stand-off of the step's level are not allowed. */
  bool forbid_standoff = true;
  /** Q-table initialised uniformly in [0, q_init_max] ("initialize Q randomly"). */
  double q_init_max = 0.01;
  int min_episodes = 20;          ///< episodes before the convergence test starts
  int max_episodes = 400;         ///< hard cap ("while Q is not converged")
  int check_interval = 10;        ///< greedy-rollout convergence test every this many episodes
  int stable_checks = 2;          ///< converged = this many consecutive identical rollouts reaching the goal
  int max_steps_per_episode = 0;  ///< 0 = 4 * (nx + ny)
  /** Throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/** Result for one UUV. */
struct UuvPath {
  CellIndex start;                           ///< start cell (UUV position clamped to the map)
  CellIndex goal;                            ///< goal cell
  std::vector<CellIndex> cells;              ///< start, ..., goal (8-connected)
  std::vector<Eigen::Vector2d> waypoints_m;  ///< cell centres after the start (start kept if the UUV is off-map)
  bool reached_goal_by_policy = false;       ///< greedy policy reached the goal (else completed by the geodesic)
  int episodes = 0;                          ///< learning episodes run
  bool converged = false;                    ///< convergence test passed before max_episodes
  double collected_payout_bits = 0.0;        ///< sum over path steps of payout_{min(t,N)}(cell_t)
};

/**
 * Algorithm 3 for several UUVs (independent Q-tables, j = 1..N UUVs).
 * Actions: the 8 neighbouring cells. Bellman update on Q(s, a) (the thesis's "Q(s', a)" on
 * the left is a typo, see thesis-notes.md):
 *   Q(s,a) <- (1 - alpha) Q(s,a) + alpha (r + gamma max_a' Q(s',a')), Eq. 4.32,
 * r = payout_{l}(s') [+ progress], r(goal) = reward_gain * payout_N(goal), goal terminal.
 */
class MultiQLearner {
 public:
  explicit MultiQLearner(const MultiQLearningConfig& config);

  /**
   * Learns one policy per UUV and extracts its greedy path.
   * @param maps payout maps of levels 1..N on one grid (LookaheadMapper::computeMaps)
   * @param uuv_positions_m current UUV positions [m]; @param goals goal cells, one per UUV
   * @param rng seeded generator (consumed UUV by UUV, so same seed -> same plans)
   * Throws std::invalid_argument on empty maps, mismatched sizes, off-grid goals.
   */
  std::vector<UuvPath> plan(const std::vector<PayoutMap>& maps, const std::vector<Eigen::Vector2d>& uuv_positions_m,
                            const std::vector<CellIndex>& goals, std::mt19937_64& rng) const;

  /** Single-UUV version of plan(). */
  UuvPath planOne(const std::vector<PayoutMap>& maps, const Eigen::Vector2d& uuv_position_m, const CellIndex& goal,
                  std::mt19937_64& rng) const;

  const MultiQLearningConfig& config() const { return config_; }

 private:
  MultiQLearningConfig config_;
};

/**
 * Geodesic (8-connected, diagonal = sqrt 2) distance in cells from every cell to @p goal on
 * @p map, where cells inside the map's stand-off cost @p standoff_cost_factor times more.
 */
std::vector<double> geodesicDistanceToGoal(const PayoutMap& map, const CellIndex& goal, double standoff_cost_factor);

/**
 * Drops the interior waypoints of straight runs (same step direction), keeping the first,
 * the last and every turn point; e.g. to send fewer waypoints to a vehicle. Exact
 * collinearity test on the step vectors (cell-centre paths are exactly collinear).
 */
std::vector<Eigen::Vector2d> removeCollinearWaypoints(const std::vector<Eigen::Vector2d>& waypoints_m);

}  // namespace tracking_planner
