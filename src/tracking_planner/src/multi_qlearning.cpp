#include "tracking_planner/multi_qlearning.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace tracking_planner {
namespace {
constexpr int kNumActions = 8;
constexpr std::array<int, kNumActions> kDx{1, 1, 0, -1, -1, -1, 0, 1};
constexpr std::array<int, kNumActions> kDy{0, 1, 1, 1, 0, -1, -1, -1};
constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kStandoffCostFactor = 10.0;

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw std::invalid_argument("tracking_planner Q-learning: " + what);
  }
}

// Per-plan precomputation shared by learning and rollout for one UUV.
struct Problem {
  const std::vector<PayoutMap>* maps = nullptr;
  MapGrid grid;
  int levels = 0;
  std::vector<std::vector<std::uint8_t>> blocked;  // per level, per cell
  std::vector<double> dist;                        // geodesic distance to goal [cells]
  std::size_t start = 0;
  std::size_t goal = 0;
  double goal_reward = 0.0;
  int max_steps = 0;

  int levelIndex(int t) const { return std::min(t, levels) - 1; }  // t = 1, 2, ...

  bool neighbour(std::size_t s, int a, std::size_t& out) const {
    const CellIndex c = grid.cell(s);
    const CellIndex n{c.ix + kDx[static_cast<std::size_t>(a)], c.iy + kDy[static_cast<std::size_t>(a)]};
    if (!grid.contains(n)) {
      return false;
    }
    out = grid.linear(n);
    return true;
  }

  // Actions allowed at s when the move is made at look-ahead level index li.
  int allowedActions(std::size_t s, int li, bool forbid, std::array<int, kNumActions>& acts,
                     std::array<std::size_t, kNumActions>& next) const {
    int count = 0;
    int on_grid = 0;
    std::array<int, kNumActions> all_acts{};
    std::array<std::size_t, kNumActions> all_next{};
    const auto& blk = blocked[static_cast<std::size_t>(li)];
    const Eigen::Vector2d tgt = (*maps)[static_cast<std::size_t>(li)].target_m;
    for (int a = 0; a < kNumActions; ++a) {
      std::size_t sn = 0;
      if (!neighbour(s, a, sn)) {
        continue;
      }
      all_acts[static_cast<std::size_t>(on_grid)] = a;
      all_next[static_cast<std::size_t>(on_grid)] = sn;
      ++on_grid;
      if (forbid && sn != goal && blk[sn]) {
        // Inside the stand-off: only moves that leave it (increase the target distance) are allowed.
        const bool escaping =
            blk[s] && (grid.cellCenter(grid.cell(sn)) - tgt).norm() > (grid.cellCenter(grid.cell(s)) - tgt).norm();
        if (!escaping) {
          continue;
        }
      }
      acts[static_cast<std::size_t>(count)] = a;
      next[static_cast<std::size_t>(count)] = sn;
      ++count;
    }
    if (count == 0) {
      acts = all_acts;
      next = all_next;
      count = on_grid;
    }
    return count;
  }
};

using QTable = std::vector<double>;  // Q(s, a) at s * kNumActions + a

double qValue(const QTable& Q, std::size_t s, int a) { return Q[s * kNumActions + static_cast<std::size_t>(a)]; }

// Index (into acts) of the first of the n allowed actions with the largest Q(s, a).
int greedyChoice(const QTable& Q, std::size_t s, int n, const std::array<int, kNumActions>& acts) {
  int best = 0;
  for (int i = 1; i < n; ++i) {
    if (qValue(Q, s, acts[static_cast<std::size_t>(i)]) > qValue(Q, s, acts[static_cast<std::size_t>(best)])) {
      best = i;
    }
  }
  return best;
}

// All payout maps share one grid; the goal is on it; the UUV position is finite.
void checkPlanInputs(const std::vector<PayoutMap>& maps, const Eigen::Vector2d& uuv_position_m, const CellIndex& goal) {
  require(!maps.empty(), "maps must not be empty");
  const MapGrid& grid = maps.front().grid;
  for (const auto& m : maps) {
    require(m.grid.nx == grid.nx && m.grid.ny == grid.ny && m.grid.origin_m == grid.origin_m &&
                m.grid.cell_size_m == grid.cell_size_m && m.payout_bits.size() == grid.size(),
            "all payout maps must share one grid");
  }
  require(grid.contains(goal), "goal cell off the grid");
  require(std::isfinite(uuv_position_m.x()) && std::isfinite(uuv_position_m.y()), "non-finite UUV position");
}

Problem makeProblem(const std::vector<PayoutMap>& maps, const Eigen::Vector2d& uuv_position_m, const CellIndex& goal,
                    const MultiQLearningConfig& config) {
  const MapGrid& grid = maps.front().grid;
  Problem P;
  P.maps = &maps;
  P.grid = grid;
  P.levels = static_cast<int>(maps.size());
  P.blocked.resize(maps.size());
  for (std::size_t l = 0; l < maps.size(); ++l) {
    P.blocked[l].assign(grid.size(), 0);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      P.blocked[l][k] = maps[l].insideStandoff(grid.cell(k)) ? 1 : 0;
    }
  }
  const PayoutMap& final_map = maps.back();
  P.dist = geodesicDistanceToGoal(final_map, goal, kStandoffCostFactor);
  P.start = grid.linear(grid.nearestCell(uuv_position_m));  // Sec. 5.1.3: clamp to the nearest cell
  P.goal = grid.linear(goal);
  P.goal_reward = config.reward_gain * final_map.payout_bits[P.goal];
  P.max_steps = config.max_steps_per_episode > 0 ? config.max_steps_per_episode : 4 * (grid.nx + grid.ny);
  return P;
}

// R(s, a, l): payout of the cell entered (the goal's reward at the goal) plus the progress shaping term.
double reward(const Problem& P, double beta, std::size_t s, std::size_t sn, int li) {
  const double progress = beta * (P.dist[s] - P.dist[sn]);
  if (sn == P.goal) {
    return P.goal_reward + progress;
  }
  return (*P.maps)[static_cast<std::size_t>(li)].payout_bits[sn] + progress;
}

// Greedy rollout of the current Q-table into path; returns true if it reaches the goal.
bool greedyRollout(const Problem& P, const QTable& Q, bool forbid, std::vector<std::size_t>& path) {
  std::array<int, kNumActions> acts{};
  std::array<std::size_t, kNumActions> next{};
  path.assign(1, P.start);
  std::vector<std::uint8_t> visited(P.grid.size(), 0);
  visited[P.start] = 1;
  std::size_t s = P.start;
  for (int t = 1; t <= P.max_steps; ++t) {
    if (s == P.goal) {
      return true;
    }
    const int n = P.allowedActions(s, P.levelIndex(t), forbid, acts, next);
    s = next[static_cast<std::size_t>(greedyChoice(Q, s, n, acts))];
    path.push_back(s);
    if (visited[s]) {
      return false;  // the deterministic greedy policy cycles
    }
    visited[s] = 1;
  }
  return s == P.goal;
}

// max_a' Q(s', a') over the actions allowed at s' when moving at look-ahead step t.
double maxAllowedQ(const Problem& P, const QTable& Q, bool forbid, std::size_t sn, int t) {
  std::array<int, kNumActions> acts2{};
  std::array<std::size_t, kNumActions> next2{};
  const int n2 = P.allowedActions(sn, P.levelIndex(t), forbid, acts2, next2);
  double qmax = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n2; ++i) {
    qmax = std::max(qmax, qValue(Q, sn, acts2[static_cast<std::size_t>(i)]));
  }
  return qmax;
}

// One epsilon-greedy episode of Algorithm 3 from the start cell, updating Q by Eq. 4.32.
void runEpisode(const Problem& P, const MultiQLearningConfig& config, QTable& Q, std::mt19937_64& rng,
                std::uniform_real_distribution<double>& unit) {
  const bool forbid = config.forbid_standoff;
  std::array<int, kNumActions> acts{};
  std::array<std::size_t, kNumActions> next{};
  std::size_t s = P.start;  // "start in state s"; l = L_1
  for (int t = 1; t <= P.max_steps && s != P.goal; ++t) {
    const int li = P.levelIndex(t);
    const int n = P.allowedActions(s, li, forbid, acts, next);
    int choice = 0;
    if (unit(rng) < config.epsilon) {
      choice = std::uniform_int_distribution<int>(0, n - 1)(rng);  // exploration
    } else {
      choice = greedyChoice(Q, s, n, acts);  // exploitation: argmax_a Q(s, a)
    }
    const int a = acts[static_cast<std::size_t>(choice)];
    const std::size_t sn = next[static_cast<std::size_t>(choice)];
    const double r = reward(P, config.progress_reward_bits, s, sn, li);  // r <- R(s, a, l)
    double target = r;
    if (sn != P.goal) {
      target += config.gamma * maxAllowedQ(P, Q, forbid, sn, t + 1);
    }
    double& q = Q[s * kNumActions + static_cast<std::size_t>(a)];
    q = (1.0 - config.alpha) * q + config.alpha * target;  // Eq. 4.32
    s = sn;                                                // s <- s'; l <- l + 1
  }
}

// Learns Q from a random start table until the greedy path is stable over stable_checks
// checks (or max_episodes); sets result.episodes and result.converged.
QTable learnQ(const Problem& P, const MultiQLearningConfig& config, std::mt19937_64& rng, UuvPath& result) {
  std::uniform_real_distribution<double> init(0.0, config.q_init_max);
  QTable Q(P.grid.size() * kNumActions);
  for (double& q : Q) {
    q = init(rng);  // "initialize Q : S x A randomly"
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::size_t> prev_path;
  std::vector<std::size_t> cur_path;
  int stable = 0;
  int episode = 0;
  for (; episode < config.max_episodes && !result.converged; ++episode) {
    runEpisode(P, config, Q, rng, unit);
    const int done = episode + 1;
    if (done >= config.min_episodes && done % config.check_interval == 0) {
      if (greedyRollout(P, Q, config.forbid_standoff, cur_path)) {
        stable = (cur_path == prev_path) ? stable + 1 : 1;
        prev_path = cur_path;
        result.converged = stable >= config.stable_checks;
      } else {
        stable = 0;
        prev_path.clear();
      }
    }
  }
  result.episodes = episode;
  return Q;
}

// Cuts the cycle (if any) off a failed greedy path and completes it to the goal by steepest
// descent of the geodesic distance.
void completeByDescent(const Problem& P, std::vector<std::size_t>& path) {
  auto first = std::find(path.begin(), path.end(), path.back());
  path.erase(first + 1, path.end());
  std::size_t s = path.back();
  while (s != P.goal) {
    std::size_t best = s;
    for (int a = 0; a < kNumActions; ++a) {
      std::size_t sn = 0;
      if (P.neighbour(s, a, sn) && P.dist[sn] < P.dist[best]) {
        best = sn;
      }
    }
    if (best == s) {
      break;  // cannot happen on a connected grid; guard against an infinite loop
    }
    s = best;
    path.push_back(s);
  }
}

// Fills result's cells, collected payout and waypoints from the linear-index path.
void describePath(const Problem& P, const Eigen::Vector2d& uuv_position_m, const std::vector<std::size_t>& path,
                  UuvPath& result) {
  const MapGrid& grid = P.grid;
  const std::vector<PayoutMap>& maps = *P.maps;
  result.cells.reserve(path.size());
  for (std::size_t k : path) {
    result.cells.push_back(grid.cell(k));
  }
  for (std::size_t t = 1; t < path.size(); ++t) {
    result.collected_payout_bits +=
        maps[static_cast<std::size_t>(P.levelIndex(static_cast<int>(t)))].payout_bits[path[t]];
  }
  const bool on_map = (uuv_position_m - grid.origin_m).minCoeff() >= 0.0 &&
                      uuv_position_m.x() < grid.origin_m.x() + grid.nx * grid.cell_size_m &&
                      uuv_position_m.y() < grid.origin_m.y() + grid.ny * grid.cell_size_m;
  for (std::size_t t = on_map ? 1 : 0; t < path.size(); ++t) {
    result.waypoints_m.push_back(grid.cellCenter(grid.cell(path[t])));
  }
  if (result.waypoints_m.empty()) {
    result.waypoints_m.push_back(grid.cellCenter(result.goal));  // already at the goal: hold it
  }
}

}  // namespace

void MultiQLearningConfig::validate() const {
  require(std::isfinite(gamma) && gamma >= 0.0 && gamma < 1.0, "gamma must be in [0, 1)");
  require(std::isfinite(reward_gain) && reward_gain > 0.0, "reward_gain must be > 0");
  require(std::isfinite(epsilon) && epsilon >= 0.0 && epsilon <= 1.0, "epsilon must be in [0, 1]");
  require(std::isfinite(alpha) && alpha > 0.0 && alpha <= 1.0, "alpha must be in (0, 1]");
  require(std::isfinite(progress_reward_bits) && progress_reward_bits >= 0.0, "progress_reward_bits must be >= 0");
  require(std::isfinite(q_init_max) && q_init_max >= 0.0, "q_init_max must be >= 0");
  require(min_episodes >= 0, "min_episodes must be >= 0");
  require(max_episodes >= 1, "max_episodes must be >= 1");
  require(check_interval >= 1, "check_interval must be >= 1");
  require(stable_checks >= 1, "stable_checks must be >= 1");
  require(max_steps_per_episode >= 0, "max_steps_per_episode must be >= 0");
}

std::vector<double> geodesicDistanceToGoal(const PayoutMap& map, const CellIndex& goal, double standoff_cost_factor) {
  const MapGrid& g = map.grid;
  require(g.contains(goal), "geodesicDistanceToGoal: goal off the grid");
  require(std::isfinite(standoff_cost_factor) && standoff_cost_factor >= 1.0,
          "geodesicDistanceToGoal: standoff_cost_factor must be >= 1");
  std::vector<double> d(g.size(), std::numeric_limits<double>::infinity());
  std::vector<double> factor(g.size(), 1.0);
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (map.insideStandoff(g.cell(k))) {
      factor[k] = standoff_cost_factor;
    }
  }
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  const std::size_t gk = g.linear(goal);
  d[gk] = 0.0;
  pq.push({0.0, gk});
  while (!pq.empty()) {
    const auto [dk, k] = pq.top();
    pq.pop();
    if (dk > d[k]) {
      continue;
    }
    const CellIndex c = g.cell(k);
    for (int a = 0; a < kNumActions; ++a) {
      const CellIndex n{c.ix + kDx[static_cast<std::size_t>(a)], c.iy + kDy[static_cast<std::size_t>(a)]};
      if (!g.contains(n)) {
        continue;
      }
      const std::size_t nk = g.linear(n);
      // Edge cost: step length times the mean cost factor of its end cells (symmetric).
      const double step =
          (kDx[static_cast<std::size_t>(a)] != 0 && kDy[static_cast<std::size_t>(a)] != 0) ? kSqrt2 : 1.0;
      const double nd = dk + step * 0.5 * (factor[k] + factor[nk]);
      if (nd < d[nk]) {
        d[nk] = nd;
        pq.push({nd, nk});
      }
    }
  }
  return d;
}

MultiQLearner::MultiQLearner(const MultiQLearningConfig& config) : config_(config) { config_.validate(); }

std::vector<UuvPath> MultiQLearner::plan(const std::vector<PayoutMap>& maps,
                                         const std::vector<Eigen::Vector2d>& uuv_positions_m,
                                         const std::vector<CellIndex>& goals, std::mt19937_64& rng) const {
  require(uuv_positions_m.size() == goals.size(), "uuv_positions_m and goals differ in size");
  std::vector<UuvPath> out;
  out.reserve(goals.size());
  for (std::size_t j = 0; j < goals.size(); ++j)  // Algorithm 3: for j = 1..N UUVs
  {
    out.push_back(planOne(maps, uuv_positions_m[j], goals[j], rng));
  }
  return out;
}

UuvPath MultiQLearner::planOne(const std::vector<PayoutMap>& maps, const Eigen::Vector2d& uuv_position_m,
                               const CellIndex& goal, std::mt19937_64& rng) const {
  checkPlanInputs(maps, uuv_position_m, goal);
  const Problem P = makeProblem(maps, uuv_position_m, goal, config_);
  UuvPath result;
  result.start = P.grid.cell(P.start);
  result.goal = goal;
  std::vector<std::size_t> path;
  if (P.start == P.goal) {
    path.assign(1, P.start);
    result.reached_goal_by_policy = true;
    result.converged = true;
  } else {
    const QTable Q = learnQ(P, config_, rng, result);
    result.reached_goal_by_policy = greedyRollout(P, Q, config_.forbid_standoff, path);
    if (!result.reached_goal_by_policy) {
      completeByDescent(P, path);
    }
  }
  describePath(P, uuv_position_m, path, result);
  return result;
}

std::vector<Eigen::Vector2d> removeCollinearWaypoints(const std::vector<Eigen::Vector2d>& waypoints_m) {
  if (waypoints_m.size() <= 2) {
    return waypoints_m;
  }
  std::vector<Eigen::Vector2d> out{waypoints_m.front()};
  for (std::size_t i = 1; i + 1 < waypoints_m.size(); ++i) {
    const Eigen::Vector2d a = waypoints_m[i] - waypoints_m[i - 1];
    const Eigen::Vector2d b = waypoints_m[i + 1] - waypoints_m[i];
    const double cross = a.x() * b.y() - a.y() * b.x();
    const double tol = 1e-9 * std::max(1.0, a.norm() * b.norm());
    if (std::abs(cross) > tol || a.dot(b) <= 0.0) {
      out.push_back(waypoints_m[i]);
    }
  }
  out.push_back(waypoints_m.back());
  return out;
}

}  // namespace tracking_planner
