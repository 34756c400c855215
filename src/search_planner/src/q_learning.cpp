#include "search_planner/q_learning.h"

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include "vehicle_sims/angles.h"

namespace search_planner {

void appendStraightPath(std::vector<int>& path, int from, int goal, int nx, bool eight_connected) {
  int x = from % nx, y = from / nx;
  const int gx = goal % nx, gy = goal / nx;
  while (x != gx || y != gy) {
    const int sx = (gx > x) - (gx < x), sy = (gy > y) - (gy < y);
    if (eight_connected || sx == 0 || sy == 0) {
      x += sx;
      y += sy;
    } else if (std::abs(gx - x) >= std::abs(gy - y))
      x += sx;
    else
      y += sy;
    path.push_back(y * nx + x);
  }
}
namespace {
constexpr int kActions = 8;
constexpr int kDx[kActions] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDy[kActions] = {0, 1, 0, -1, 1, 1, -1, -1};

// Move directions and the turn between them [rad], computed once with the same expressions
// the path extraction used per step (bit-identical values).
struct Directions {
  double dir[kActions];
  double turn[kActions][kActions];  // |heading change| from direction h to direction a
  Directions() {
    for (int a = 0; a < kActions; ++a) dir[a] = std::atan2(static_cast<double>(kDy[a]), static_cast<double>(kDx[a]));
    for (int h = 0; h < kActions; ++h)
      for (int a = 0; a < kActions; ++a) turn[h][a] = std::fabs(vehicle_sims::angleDiff(dir[a], dir[h]));
  }
};
const Directions& directions() {
  static const Directions d;
  return d;
}

inline double unit(std::uint64_t draw) { return static_cast<double>(draw >> 11) * 0x1.0p-53; }

// Largest of the first N values, as a balanced tree (max is exact and order-free, so this equals
// the left-to-right scan; the tree's dependency chain is log2 N long instead of N).
template <int N>
inline double maxOf(const double* v) {
  if constexpr (N == 1)
    return v[0];
  else
    return std::max(maxOf<N / 2>(v), maxOf<N - N / 2>(v + N / 2));
}

// First index of the largest of the first N values (as a left-to-right scan with '>'), without
// data-dependent branches.
template <int N>
inline int argmaxOf(const double* v) {
  const double m = maxOf<N>(v);
  unsigned mask = 0;
  for (int a = 0; a < N; ++a) mask |= static_cast<unsigned>(v[a] == m) << a;
  return __builtin_ctz(mask);
}

// x % m for a move count m in [1, 8], equal to the '%' of the general code; each case divides
// by a constant (a multiply, not a 64-bit division).
inline int modMoves(std::uint64_t x, int m) {
  switch (m) {
    case 1:
      return 0;
    case 2:
      return static_cast<int>(x % 2);
    case 3:
      return static_cast<int>(x % 3);
    case 4:
      return static_cast<int>(x % 4);
    case 5:
      return static_cast<int>(x % 5);
    case 6:
      return static_cast<int>(x % 6);
    case 7:
      return static_cast<int>(x % 7);
    default:
      return static_cast<int>(x % 8);
  }
}
}  // namespace

QLearningConvergence convergenceFromString(const std::string& name) {
  if (name == "policy") return QLearningConvergence::kPolicy;
  if (name == "values") return QLearningConvergence::kValues;
  throw std::invalid_argument("convergence = '" + name + "': unknown (policy, values)");
}

std::string toString(QLearningConvergence c) { return c == QLearningConvergence::kPolicy ? "policy" : "values"; }

void validate(const QLearningConfig& c) {
  auto bad = [](const char* name, double v, const char* why) {
    throw std::invalid_argument(std::string(name) + " = " + std::to_string(v) + ": " + why);
  };
  if (!(c.alpha > 0.0 && c.alpha <= 1.0)) bad("alpha", c.alpha, "must be in (0, 1]");
  if (!(c.gamma >= 0.0 && c.gamma < 1.0)) bad("gamma", c.gamma, "must be in [0, 1) (gamma >= 1 can diverge)");
  if (!(c.epsilon >= 0.0 && c.epsilon <= 1.0)) bad("epsilon", c.epsilon, "must be in [0, 1]");
  if (!(c.reward_gain > 0.0) || !std::isfinite(c.reward_gain))
    bad("reward_gain", c.reward_gain, "must be finite and > 0");
  if (c.min_episodes < 1 || c.max_episodes < c.min_episodes)
    bad("max_episodes", c.max_episodes, "need 1 <= min_episodes <= max_episodes");
  if (c.patience < 1) bad("patience", c.patience, "must be >= 1");
  if (c.policy_patience < 1) bad("policy_patience", c.policy_patience, "must be >= 1");
  if (!(c.tolerance > 0.0)) bad("tolerance", c.tolerance, "must be > 0");
  if (!(c.tie_tolerance >= 0.0)) bad("tie_tolerance", c.tie_tolerance, "must be >= 0");
  if (c.max_steps_factor < 1) bad("max_steps_factor", c.max_steps_factor, "must be >= 1");
  if (c.convergence != QLearningConvergence::kPolicy && c.convergence != QLearningConvergence::kValues)
    bad("convergence", static_cast<double>(c.convergence), "must be policy or values");
}

QLearner::QLearner(const QLearningConfig& config) : config_(config) { validate(config_); }

void QLearner::prepareGrid(int nx, int ny) {
  const int n_act = config_.eight_connected ? 8 : 4;
  if (nx == grid_nx_ && ny == grid_ny_) return;
  const int n = nx * ny;
  next_.assign(static_cast<std::size_t>(n) * kActions, -1);
  valid_.assign(static_cast<std::size_t>(n) * kActions, 0);
  n_valid_.assign(static_cast<std::size_t>(n), 0);
  for (int c = 0; c < n; ++c) {
    const int x = c % nx, y = c / nx;
    for (int a = 0; a < n_act; ++a) {
      const int x2 = x + kDx[a], y2 = y + kDy[a];
      if (x2 >= 0 && y2 >= 0 && x2 < nx && y2 < ny) {
        next_[c * kActions + a] = y2 * nx + x2;
        valid_[c * kActions + n_valid_[c]++] = a;  // the valid moves of c, in action order
      }
    }
  }
  grid_nx_ = nx;
  grid_ny_ = ny;
}

QLearningResult QLearner::learnPath(int nx, int ny, const std::vector<double>& reward, int start, int goal,
                                    LearnerRng& rng, double initial_heading_rad,
                                    const std::vector<double>* reward_after) {
  // The move count as a compile-time constant: the inner loops over the moves unroll.
  return config_.eight_connected ? learn<8>(nx, ny, reward, start, goal, rng, initial_heading_rad, reward_after)
                                 : learn<4>(nx, ny, reward, start, goal, rng, initial_heading_rad, reward_after);
}

template <int kMoves>
void QLearner::initTables(const std::vector<double>& reward, const std::vector<double>* reward_after, LearnerRng& rng) {
  const int n = call_.n;
  const int* next = next_.data();
  q_.assign(static_cast<std::size_t>(n) * kActions, -std::numeric_limits<double>::infinity());
  r_.resize(static_cast<std::size_t>(n));
  r_again_.resize(static_cast<std::size_t>(n));
  double r_max = 0.0;
  for (int c = 0; c < n; ++c) {
    r_[c] = (c == call_.goal ? config_.reward_gain : 1.0) * reward[c];
    r_max = std::max(r_max, r_[c]);
  }
  // Reward of a cell entered again within an episode (its payout consumed by the first entry).
  for (int c = 0; c < n; ++c) r_again_[c] = config_.consume_payouts ? (reward_after ? (*reward_after)[c] : 0.0) : r_[c];
  const double init_scale = 1e-6 * std::max(r_max, 1e-12);
  for (int c = 0; c < n; ++c)
    for (int a = 0; a < kMoves; ++a)
      if (next[c * kActions + a] >= 0) q_[c * kActions + a] = init_scale * unit(rng());
  call_.r_max = r_max;
  call_.tie = config_.tie_tolerance * std::max(r_max, 1e-12);
  // Per state, the largest value of its row and the first move attaining it (what maxOf and
  // argmaxOf of the row give), kept up to date as the row changes: a step then reads one
  // value of the state it leaves and one of the state it enters instead of two whole rows.
  row_max_.resize(static_cast<std::size_t>(n));
  row_arg_.resize(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    row_max_[c] = maxOf<kMoves>(q_.data() + static_cast<std::ptrdiff_t>(c) * kActions);
    row_arg_[c] = argmaxOf<kMoves>(q_.data() + static_cast<std::ptrdiff_t>(c) * kActions);
  }
  // A cell entered in episode k (stamp k + 1) pays r_again for the rest of that episode.
  entered_.assign(static_cast<std::size_t>(n), 0);
  seen_.assign(static_cast<std::size_t>(n), 0);
  on_path_.assign(static_cast<std::size_t>(n), 0);
}

// Greedy policy path. A move's value is Q(s,a) with the entered cell's reward as the path has
// left it (a cell already on the path pays r_again, as in the episodes). Among actions within
// `tie` of the best, the one keeping the heading (least turn) is taken: equal-valued paths
// differ only in the energy the turns cost, and on a homogeneous map this rule, not learning,
// decides the path. The table has no memory of the path, so a policy can still re-enter a cell
// of its own path and cycle: the path stops there (false; the caller completes it with a
// straight line).
template <int kMoves>
bool QLearner::greedyPath(std::vector<int>& path) {
  const double ninf = -std::numeric_limits<double>::infinity();
  const Directions& dirs = directions();
  const int* next = next_.data();
  const double* r = r_.data();
  const double* r_again = r_again_.data();
  char* seen = seen_.data();
  const int start = call_.start, goal = call_.goal;
  path.clear();
  int s = start;
  int h = -1;  // last move direction; -1: the vehicle's own heading
  seen[s] = 1;
  while (s != goal) {
    double m = ninf;
    double val[kActions];
    const double* q = q_.data() + static_cast<std::ptrdiff_t>(s) * kActions;
    for (int a = 0; a < kMoves; ++a) {
      const int s2 = next[s * kActions + a];
      val[a] = ninf;
      if (s2 < 0) continue;
      val[a] = q[a] + (seen[s2] && s2 != goal ? r_again[s2] - r[s2] : 0.0);
      m = std::max(m, val[a]);
    }
    int best = -1;
    double best_turn = 1e9, best_q = ninf;
    for (int a = 0; a < kMoves; ++a) {
      if (val[a] == ninf || val[a] < m - call_.tie) continue;
      const double turn = h >= 0 ? dirs.turn[h][a] : call_.turn0[a];
      if (turn < best_turn - 1e-9 || (std::fabs(turn - best_turn) <= 1e-9 && val[a] > best_q)) {
        best = a;
        best_turn = turn;
        best_q = val[a];
      }
    }
    const int s2 = next[s * kActions + best];
    if (seen[s2] || static_cast<int>(path.size()) >= call_.n) break;
    h = best;
    s = s2;
    seen[s] = 1;
    path.push_back(s);
  }
  seen[start] = 0;
  for (int c : path) seen[c] = 0;
  return s == goal;
}

// One epsilon-greedy episode from state s (Eq. 4.32 per step), stamped `stamp` for the
// payouts it consumes.
template <int kMoves>
QLearner::Episode QLearner::runEpisode(int s, int stamp, LearnerRng& rng) {
  const int* next = next_.data();
  const double* r = r_.data();
  const double* r_again = r_again_.data();
  const int* valid_moves = valid_.data();
  const int* n_valid = n_valid_.data();
  double* Q = q_.data();
  double* row_max = row_max_.data();
  int* row_arg = row_arg_.data();
  int* entered = entered_.data();
  const char* on_path = on_path_.data();
  const int goal = call_.goal;
  const double alpha = config_.alpha, keep = 1.0 - config_.alpha, gamma = config_.gamma;
  const bool by_policy = config_.convergence == QLearningConvergence::kPolicy;
  Episode e;
  bool on_policy = true;  // no exploratory step yet in this episode
  for (int step = 0; step < call_.max_steps && s != goal; ++step) {
    int a;
    const bool explore = (rng() >> 11) < call_.explore_below;
    if (explore)
      a = valid_moves[s * kActions + modMoves(rng(), n_valid[s])];  // exploration
    else
      a = row_arg[s];  // exploitation: the first move of largest value (invalid: -inf)
    const int s2 = next[s * kActions + a];
    const double future = (s2 == goal) ? 0.0 : row_max[s2];
    double* q_s = Q + static_cast<std::ptrdiff_t>(s) * kActions;
    const double q = q_s[a];
    const double r_now = entered[s2] == stamp ? r_again[s2] : r[s2];
    const double updated = keep * q + alpha * (r_now + gamma * future);  // Eq. 4.32
    entered[s2] = stamp;                                                 // the look takes the cell's payout
    if (!by_policy) {
      // Convergence is measured on the episode's greedy prefix (before its first exploratory
      // step): there the consumed rewards repeat from episode to episode.
      on_policy = on_policy && !explore;
      if (on_policy) {
        e.max_dq = std::max(e.max_dq, std::fabs(updated - q));
        ++e.measured;
      }
    }
    q_s[a] = updated;
    // The row's maximum and its first move after the change of q_s[a] (as maxOf/argmaxOf of
    // the row would give): only when the maximum itself fell is the row scanned again.
    if (updated > row_max[s]) {
      row_max[s] = updated;
      row_arg[s] = a;
    } else if (updated == row_max[s])
      row_arg[s] = std::min(row_arg[s], a);
    else if (a == row_arg[s]) {
      row_max[s] = maxOf<kMoves>(q_s);
      row_arg[s] = argmaxOf<kMoves>(q_s);
    }
    e.touched_path |= on_path[s] != 0;
    s = s2;
  }
  return e;
}

// kPolicy's test after an episode: the greedy path from the start reaches the goal and has
// stayed the same for `policy_patience` consecutive episodes (the policy, which is what is
// flown, has settled; long enough that exploration has tried the other moves along the path).
// The greedy path reads only the rows of the states it passes (start and path cells): while no
// episode updated one of them the path is the same, so it is not rebuilt.
template <int kMoves>
bool QLearner::policySettled(int episodes, bool& path_dirty, PolicyWatch& w) {
  if (episodes + config_.policy_patience <= config_.min_episodes) return false;
  if (path_dirty) {
    const bool reached = greedyPath<kMoves>(*w.now);
    if (reached && w.have_last && *w.now == *w.last)
      ++w.quiet;
    else
      w.quiet = reached ? 1 : 0;
    w.have_last = reached;
    std::swap(w.last, w.now);
    // the rows the new path reads
    std::fill(on_path_.begin(), on_path_.end(), 0);
    on_path_[call_.start] = 1;
    for (int c : *w.last) on_path_[c] = 1;
    path_dirty = false;
  } else
    w.quiet = w.have_last ? w.quiet + 1 : 0;  // the same path as last time, reached as then
  return episodes >= config_.min_episodes && w.quiet >= config_.policy_patience;
}

/// Checks the call's arguments and sets up its constants and tables (call_, Q, rewards).
template <int kMoves>
void QLearner::beginCall(int nx, int ny, const std::vector<double>& reward, int start, int goal, LearnerRng& rng,
                         double initial_heading_rad, const std::vector<double>* reward_after) {
  const int n = nx * ny;
  if (nx < 1 || ny < 1 || static_cast<int>(reward.size()) != n)
    throw std::invalid_argument("cell_reward: size must be nx * ny");
  if (start < 0 || start >= n || goal < 0 || goal >= n) throw std::out_of_range("start/goal: cell outside the grid");
  if (start == goal) throw std::invalid_argument("goal: must differ from start");
  if (reward_after && static_cast<int>(reward_after->size()) != n)
    throw std::invalid_argument("reward_after: size must be nx * ny");
  prepareGrid(nx, ny);
  call_.n = n;
  call_.start = start;
  call_.goal = goal;
  call_.max_steps = config_.max_steps_factor * n;
  // unit(x) < epsilon  <=>  (x >> 11) < epsilon * 2^53 (exact: a power-of-two scaling), i.e.
  // (x >> 11) < ceil(epsilon * 2^53) for an integer draw: the test without a conversion.
  call_.explore_below = static_cast<std::uint64_t>(std::ceil(config_.epsilon * 0x1.0p53));
  initTables<kMoves>(reward, reward_after, rng);
  const bool have_heading = std::isfinite(initial_heading_rad);
  for (int a = 0; a < kActions; ++a)  // turn of each first move from the vehicle's heading
    call_.turn0[a] = have_heading ? std::fabs(vehicle_sims::angleDiff(directions().dir[a], initial_heading_rad)) : 0.0;
}

template <int kMoves>
QLearningResult QLearner::learn(int nx, int ny, const std::vector<double>& reward, int start, int goal, LearnerRng& rng,
                                double initial_heading_rad, const std::vector<double>* reward_after) {
  beginCall<kMoves>(nx, ny, reward, start, goal, rng, initial_heading_rad, reward_after);
  const int n = call_.n;
  QLearningResult res;
  const double tol = config_.tolerance * std::max(call_.r_max, 1e-12);
  const bool by_policy = config_.convergence == QLearningConvergence::kPolicy;
  PolicyWatch watch{&path_a_, &path_b_};
  watch.last->clear();
  bool path_dirty = true;
  int quiet = 0;  // kValues: consecutive quiet episodes
  for (int ep = 0; ep < config_.max_episodes; ++ep) {
    // Algorithm 2: "start in state s in S". Every other episode starts in a random non-goal
    // state (coverage of the table), the others at the vehicle's cell (the path we need).
    int s = start;
    if (config_.random_starts && ep % 2 == 1) {
      s = static_cast<int>(rng() % static_cast<std::uint64_t>(n - 1));
      if (s >= goal) ++s;
    }
    const Episode e = runEpisode<kMoves>(s, ep + 1, rng);
    path_dirty = path_dirty || e.touched_path;
    res.episodes = ep + 1;
    if (by_policy) {
      if (policySettled<kMoves>(res.episodes, path_dirty, watch)) {
        res.converged = true;
        res.path = *watch.last;
        return res;
      }
      continue;
    }
    if (e.measured > 0) quiet = (e.max_dq < tol) ? quiet + 1 : 0;
    if (res.episodes >= config_.min_episodes && quiet >= config_.patience) {
      // Settled values count only if their greedy policy reaches the goal: before the goal's
      // value has spread back to the start, the prefix's values are quiet too.
      if (greedyPath<kMoves>(*watch.now)) {
        res.converged = true;
        break;
      }
      quiet = 0;
    }
  }

  res.policy_reached_goal = greedyPath<kMoves>(res.path);
  if (!res.policy_reached_goal)
    appendStraightPath(res.path, res.path.empty() ? start : res.path.back(), goal, nx, config_.eight_connected);
  return res;
}

}  // namespace search_planner
