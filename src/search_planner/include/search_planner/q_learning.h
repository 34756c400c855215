#pragma once
// Q-learning with information-gain rewards (thesis Algorithm 2, Eq. 4.32).

#include <pcg_random.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace search_planner {

/**
 * The learners' random generator (Q initialisation, random starts, exploration): PCG64
 * (O'Neill, pcg-random.org; Debian libpcg-cpp-dev), seeded by the planner's seed. A replan
 * draws one or two numbers per Q-learning step; PCG64 is one 128-bit multiply-add per draw,
 * where std::mt19937_64's draws and block regeneration were about a quarter of a replan
 * (perf record on bench_replan). The world's generators (targets, sensor looks, maps) stay
 * std::mt19937_64.
 */
using LearnerRng = pcg64;

/**
 * Appends to `path` the cells of a straight grid line from cell `from` to cell `goal`
 * (row-major, `nx` columns), `from` excluded: diagonal steps when `eight_connected`, else the
 * longer axis first. Completes a learned path whose greedy policy stopped short of its goal.
 */
void appendStraightPath(std::vector<int>& path, int from, int goal, int nx, bool eight_connected);
/**
 * When Algorithm 2's "while Q is not converged" ends (the thesis gives no criterion).
 * kPolicy: the greedy path from the start (what is flown) reaches the goal and is the same
 * after `policy_patience` consecutive episodes. kValues: `patience` consecutive episodes whose largest
 * |dQ| over the greedy prefix is below tolerance x max reward, and the policy reaches the goal
 * (with consumed payouts a revisited cell's target changes with the episode's history, so with a
 * constant alpha this rarely happens before max_episodes).
 */
enum class QLearningConvergence { kPolicy, kValues };
/// "policy" | "values"; throws std::invalid_argument naming the value.
QLearningConvergence convergenceFromString(const std::string& name);
std::string toString(QLearningConvergence c);

/// Q-learning parameters (thesis Table 4.2; defaults = the thesis's chosen gain 6, gamma 0.5).
struct QLearningConfig {
  double alpha = 0.5;           ///< learning rate (thesis: mid-range 0.5)
  double gamma = 0.5;           ///< discount factor, [0, 1)
  double epsilon = 0.2;         ///< exploration probability of the epsilon-greedy strategy
  double reward_gain = 6.0;     ///< multiplies the goal cell's reward (Table 4.2)
  bool eight_connected = true;  ///< actions: moves to the 8 (true) or 4 neighbour cells
  int min_episodes = 20;        ///< learn at least this many episodes
  int max_episodes = 5000;      ///< stop learning after this many episodes (not converged)
  int patience = 30;            ///< converged after this many consecutive quiet episodes
  double tolerance = 1e-3;      ///< kValues: quiet episode: max greedy-step |dQ| < tolerance * max reward
  int policy_patience = 300;    ///< kPolicy: converged after the greedy path stayed the same for this
                                ///< many consecutive episodes (with epsilon 0.2 over 8 moves, each
                                ///< other move of a state the path passes is tried with p ~ 0.98)
  bool random_starts = true;    ///< QLearner: every other episode starts at a random non-goal cell
                                ///< ("start in state s in S"); false: every episode at the vehicle's
  QLearningConvergence convergence =
      QLearningConvergence::kPolicy;  ///< QLearner (Algorithm 2); the
                                      ///< energy-aware learner always uses kValues (its values settle)
  int max_steps_factor = 2;           ///< an episode ends after max_steps_factor * cells steps
  double tie_tolerance = 1e-3;        ///< path extraction: actions within this x max reward of the best
                                      ///< value count as equal; the one keeping the heading is taken
                                      ///< (the tie-break that decides paths on homogeneous maps)
  bool consume_payouts = true;        ///< a cell's payout is consumed when an episode enters it (the next
                                      ///< entry earns the payout of the following look), so a loop earns
                                      ///< nothing new; false: the stationary reward matrix (literal reading)
};

/// Throws std::invalid_argument naming the bad field.
void validate(const QLearningConfig& c);

/// Result of learning the policy to one goal.
struct QLearningResult {
  std::vector<int> path;            ///< cells entered from the start to the goal (start excluded)
  int episodes = 0;                 ///< episodes run
  bool converged = false;           ///< the convergence criterion was met
  bool policy_reached_goal = true;  ///< false: the greedy policy revisited a cell (a loop) and the
                                    ///< path was completed with a straight line to the goal
};

/**
 * Tabular Q-learning over the grid cells (states) and neighbour moves (actions). The reward of
 * an action is the payout of the cell it enters (reward_gain times that for the goal cell);
 * the goal is terminal. With consume_payouts, entering a cell within an episode takes its
 * payout: a later entry in the same episode earns `reward_after` (the payout of the next look),
 * as the look would in the mission, so a loop never pays r / (1 - gamma). Bellman update as corrected in docs
 * (Eq. 4.32): Q(s,a) <- (1-alpha) Q(s,a) + alpha (r + gamma max_a' Q(s',a')). Episodes alternate between starting at
 * the start cell and at a uniformly random non-goal state, and end at the goal or after max_steps_factor * cells steps.
 * Convergence (after min_episodes): config.convergence (default: the greedy path unchanged for `policy_patience`
 * consecutive episodes); else stop at max_episodes.
 */
class QLearner {
 public:
  explicit QLearner(const QLearningConfig& config = QLearningConfig());
  const QLearningConfig& config() const { return config_; }

  /**
   * Learns Q for one goal and extracts the greedy path start -> goal.
   * @param nx,ny        grid size
   * @param cell_reward  reward of entering each cell [bit] (the next-look payout)
   * @param start,goal   cell indices, start != goal
   * @param rng          injected RNG (random Q initialisation, exploration)
   * @param initial_heading_rad vehicle heading (ENU) at the start, for the tie-break of
   *                     equal-valued actions (NaN: none)
   * @param reward_after reward of entering each cell again after its payout was consumed
   *                     [bit] (the payout of the look after next); nullptr: 0
   * @throws std::invalid_argument / std::out_of_range on bad sizes or cells
   */
  QLearningResult learnPath(int nx, int ny, const std::vector<double>& cell_reward, int start, int goal,
                            LearnerRng& rng, double initial_heading_rad = std::numeric_limits<double>::quiet_NaN(),
                            const std::vector<double>* reward_after = nullptr);

  /// Q table of the last learnPath(), cells x 8 actions (invalid actions -inf).
  const std::vector<double>& qTable() const { return q_; }

 private:
  void prepareGrid(int nx, int ny);  // successor table, kept while the grid size is unchanged
  template <int kMoves>
  QLearningResult learn(int nx, int ny, const std::vector<double>& cell_reward, int start, int goal, LearnerRng& rng,
                        double initial_heading_rad, const std::vector<double>* reward_after);
  // The steps of learn(), on the tables of the current call.
  struct Episode {              // what one episode measured
    double max_dq = 0.0;        // largest |dQ| on its greedy prefix (kValues)
    int measured = 0;           // steps on that prefix
    bool touched_path = false;  // it updated a row the last greedy path reads
  };
  struct PolicyWatch {  // kPolicy's state between episodes
    std::vector<int>* last;
    std::vector<int>* now;
    bool have_last = false;
    int quiet = 0;
  };
  template <int kMoves>
  void beginCall(int nx, int ny, const std::vector<double>& cell_reward, int start, int goal, LearnerRng& rng,
                 double initial_heading_rad, const std::vector<double>* reward_after);
  template <int kMoves>
  void initTables(const std::vector<double>& cell_reward, const std::vector<double>* reward_after, LearnerRng& rng);
  template <int kMoves>
  bool greedyPath(std::vector<int>& path);
  template <int kMoves>
  Episode runEpisode(int s, int stamp, LearnerRng& rng);
  template <int kMoves>
  bool policySettled(int episodes, bool& path_dirty, PolicyWatch& w);

  struct Call {  // the constants of one learnPath() call
    int n = 0, start = 0, goal = 0, max_steps = 0;
    std::uint64_t explore_below = 0;  // a draw explores when (draw >> 11) < this
    double r_max = 0.0, tie = 0.0;    // largest reward; tie tolerance of the greedy path
    double turn0[8] = {};             // turn of each first move from the vehicle's heading
  };
  Call call_;

  QLearningConfig config_;
  std::vector<double> q_;
  std::vector<int> next_;     // cells x 8 successor cell or -1
  std::vector<int> valid_;    // cells x 8: the cell's valid moves first, in action order
  std::vector<int> n_valid_;  // per cell: how many
  int grid_nx_ = -1, grid_ny_ = -1;
  // scratch reused between calls (no allocation per goal once sized)
  std::vector<double> r_, r_again_;
  std::vector<char> seen_;
  std::vector<int> path_a_, path_b_;
  std::vector<double> row_max_;  // per cell: largest Q of its row
  std::vector<int> row_arg_;     // per cell: first move of that value
  std::vector<int> entered_;     // per cell: 1 + the episode that last entered it
  std::vector<char> on_path_;    // per cell: read by the last greedy path
};

}  // namespace search_planner
