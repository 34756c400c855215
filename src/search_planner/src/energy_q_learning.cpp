#include "search_planner/energy_q_learning.h"

#include "search_planner/search_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include "vehicle_sims/angles.h"

namespace search_planner {
namespace {
constexpr int kActions = 8;
constexpr int kDx[kActions] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDy[kActions] = {0, 1, 0, -1, 1, 1, -1, -1};

inline double unit(std::uint64_t draw) { return static_cast<double>(draw >> 11) * 0x1.0p-53; }  // = uniform01

double direction(int a) { return std::atan2(static_cast<double>(kDy[a]), static_cast<double>(kDx[a])); }

// The move direction closest to a heading (the start heading of the vehicle).
int nearestDirection(double heading) {
  int best = 0;
  double best_d = 1e9;
  for (int a = 0; a < kActions; ++a) {
    const double d = std::fabs(vehicle_sims::angleDiff(direction(a), heading));
    if (d < best_d - 1e-12) {
      best = a;
      best_d = d;
    }
  }
  return best;
}
}  // namespace

EnergyQLearner::EnergyQLearner(const QLearningConfig& config) : config_(config) { validate(config_); }

// Kept whole: the episode loop and the greedy rollout share this call's lazily drawn Q rows
// (row, row_max, row_arg, the 16-bit draw buffer) and run per replan; split, they would pass
// that state on every step.
// NOLINTNEXTLINE(readability-function-size)
QLearningResult EnergyQLearner::learnPath(int nx, int ny, double cell_size_m, const std::vector<double>& reward,
                                          const std::vector<double>& reward_after, int start, int goal,
                                          double start_heading_rad, const EnergyModel& energy, double price,
                                          LearnerRng& rng) {
  const int n = nx * ny;
  if (nx < 1 || ny < 1 || static_cast<int>(reward.size()) != n || static_cast<int>(reward_after.size()) != n)
    throw std::invalid_argument("cell_reward/reward_after: size must be nx * ny");
  if (start < 0 || start >= n || goal < 0 || goal >= n) throw std::out_of_range("start/goal: cell outside the grid");
  if (start == goal) throw std::invalid_argument("goal: must differ from start");
  if (!(price >= 0.0) || !std::isfinite(price)) throw std::invalid_argument("price: must be finite and >= 0");
  if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m))
    throw std::invalid_argument("cell_size_m: must be finite and > 0");
  const int n_act = config_.eight_connected ? 8 : 4;
  const double ninf = -std::numeric_limits<double>::infinity();
  const int n_states = n * kActions;  // (cell, heading)

  // Move cost [m-equivalent] of action a after heading h (kept while the cell size and the
  // turn cost are unchanged).
  const double turn = energy.config().turn_cost_m_per_rad;
  if (!(cost_cell_size_m_ == cell_size_m && cost_turn_ == turn)) {
    for (int h = 0; h < kActions; ++h)
      for (int a = 0; a < kActions; ++a)
        cost_[h][a] = cell_size_m * std::hypot(kDx[a], kDy[a]) +
                      turn * std::fabs(vehicle_sims::angleDiff(direction(a), direction(h)));
    cost_cell_size_m_ = cell_size_m;
    cost_turn_ = turn;
  }
  const auto& cost = cost_;

  r_.resize(static_cast<std::size_t>(n));
  r_again_.resize(static_cast<std::size_t>(n));
  double* r = r_.data();
  double* r_again = r_again_.data();
  double r_max = 0.0;
  for (int c = 0; c < n; ++c) {
    r[c] = (c == goal ? config_.reward_gain : 1.0) * reward[c];
    r_again[c] = reward_after[c];
    r_max = std::max(r_max, r[c]);
  }
  if (nx != grid_nx_ || ny != grid_ny_) {
    next_.assign(static_cast<std::size_t>(n) * kActions, -1);
    for (int c = 0; c < n; ++c) {
      const int x = c % nx, y = c / nx;
      for (int a = 0; a < n_act; ++a) {
        const int x2 = x + kDx[a], y2 = y + kDy[a];
        if (x2 >= 0 && y2 >= 0 && x2 < nx && y2 < ny) next_[c * kActions + a] = y2 * nx + x2;
      }
    }
    grid_nx_ = nx;
    grid_ny_ = ny;
  }
  const int* next = next_.data();
  const double init_scale = 1e-6 * std::max(r_max, 1e-12);
  // Random initial values (Algorithm 2), drawn when a state is first touched (most of the
  // (cell, heading) states are never entered from a given start), four 16-bit uniforms per
  // draw: they only break ties.
  // A row is written whole when first touched (invalid moves -inf), so the table needs no
  // clearing between goals: ready_[st] == this call's generation marks the rows written. Each
  // row keeps its largest value and the first move attaining it (what a scan of the row
  // gives), updated as its values change.
  q_.resize(static_cast<std::size_t>(n_states) * kActions);
  row_max_.resize(static_cast<std::size_t>(n_states));
  row_arg_.resize(static_cast<std::size_t>(n_states));
  if (ready_.size() != static_cast<std::size_t>(n_states) || generation_ == std::numeric_limits<unsigned>::max()) {
    ready_.assign(static_cast<std::size_t>(n_states), 0u);
    generation_ = 0;
  }
  const unsigned generation = ++generation_;
  unsigned* ready = ready_.data();
  double* row_max = row_max_.data();
  int* row_arg = row_arg_.data();
  std::uint64_t bits = 0;
  int left_bits = 0;
  auto row = [&](int st) -> double* {
    double* q = &q_[static_cast<std::size_t>(st) * kActions];
    if (ready[st] != generation) {
      ready[st] = generation;
      const int c = st / kActions;
      double m = ninf;
      int best = -1;
      for (int a = 0; a < kActions; ++a) {
        q[a] = ninf;
        if (a < n_act && next[c * kActions + a] >= 0) {
          if (left_bits == 0) {
            bits = rng();
            left_bits = 4;
          }
          q[a] = init_scale * static_cast<double>(bits & 0xffff) * 0x1.0p-16;
          bits >>= 16;
          --left_bits;
        }
        if (q[a] > m) {
          m = q[a];
          best = a;
        }
      }
      row_max[st] = m;
      row_arg[st] = best;
    }
    return q;
  };

  const int h0 = nearestDirection(start_heading_rad);
  // Greedy path from the start; a cell already on the path pays its consumed reward (as in
  // the episodes); a policy that re-enters its own path is completed with a straight line.
  seen_.assign(static_cast<std::size_t>(n), 0);
  std::vector<char>& seen = seen_;
  auto greedyPath = [&](bool& reached) {
    std::vector<int> path;
    std::fill(seen.begin(), seen.end(), 0);
    int s = start, h = h0;
    seen[s] = 1;
    while (s != goal) {
      int best = -1;
      double m = ninf;
      for (int a = 0; a < n_act; ++a) {
        const int s2 = next[s * kActions + a];
        if (s2 < 0) continue;
        const double v = row(s * kActions + h)[a] + (seen[s2] && s2 != goal ? r_again[s2] - r[s2] : 0.0);
        if (v > m) {
          m = v;
          best = a;
        }
      }
      const int s2 = next[s * kActions + best];
      if (seen[s2] || static_cast<int>(path.size()) >= n) break;
      s = s2;
      h = best;
      seen[s] = 1;
      path.push_back(s);
    }
    reached = (s == goal);
    if (!reached) appendStraightPath(path, s, goal, nx, config_.eight_connected);
    return path;
  };
  QLearningResult res;
  const int max_steps = config_.max_steps_factor * n;
  const double tol = config_.tolerance * std::max(r_max, 1e-12);
  int quiet = 0;
  int valid[kActions];
  // A cell entered in episode k (stamp k + 1) pays r_again for the rest of that episode.
  entered_.assign(static_cast<std::size_t>(n), 0);
  int* entered = entered_.data();
  for (int ep = 0; ep < config_.max_episodes; ++ep) {
    // Every episode starts at the vehicle's state (Algorithm 2: "start in state s"); the
    // epsilon-greedy moves explore around the paths that matter, and random starts would
    // spend most steps on (cell, heading) states no path from here enters.
    int s = start, h = h0;
    const int stamp = ep + 1;
    double max_dq = 0.0;
    int measured = 0;
    bool on_policy = true;  // no exploratory step yet in this episode
    for (int step = 0; step < max_steps && s != goal; ++step) {
      const int st = s * kActions + h;
      int a;
      const bool explore = unit(rng()) < config_.epsilon;
      if (explore) {
        int nv = 0;
        for (int b = 0; b < n_act; ++b)
          if (next[s * kActions + b] >= 0) valid[nv++] = b;
        a = valid[rng() % static_cast<std::uint64_t>(nv)];
      } else {
        row(st);  // (the rows are first touched in the order of a scan-based step)
        a = row_arg[st];
      }
      const int s2 = next[s * kActions + a];
      const int st2 = s2 * kActions + a;
      double future = 0.0;
      if (s2 != goal) {
        row(st2);
        future = row_max[st2];
      }
      double* q_row = row(st);
      double& q = q_row[a];
      const double rew = (entered[s2] == stamp ? r_again[s2] : r[s2]) - price * cost[h][a];
      const double updated = (1.0 - config_.alpha) * q + config_.alpha * (rew + config_.gamma * future);  // Eq. 4.32
      // Convergence is measured on the episode's greedy prefix (before its first exploratory
      // step): there the consumed rewards repeat from episode to episode, so its values settle.
      on_policy = on_policy && !explore;
      if (on_policy) {
        max_dq = std::max(max_dq, std::fabs(updated - q));
        ++measured;
      }
      q = updated;
      if (updated > row_max[st]) {
        row_max[st] = updated;
        row_arg[st] = a;
      } else if (updated == row_max[st])
        row_arg[st] = std::min(row_arg[st], a);
      else if (a == row_arg[st]) {
        double m = ninf;
        int best = -1;
        for (int b = 0; b < n_act; ++b)
          if (q_row[b] > m) {
            m = q_row[b];
            best = b;
          }
        row_max[st] = m;
        row_arg[st] = best;
      }
      entered[s2] = stamp;
      s = s2;
      h = a;
    }
    res.episodes = ep + 1;
    if (measured > 0) quiet = (max_dq < tol) ? quiet + 1 : 0;
    if (res.episodes >= config_.min_episodes && quiet >= config_.patience) {
      // Settled values count only if their greedy policy reaches the goal: before the goal's
      // value has spread back to the start, the prefix's values are quiet too.
      bool reached = false;
      greedyPath(reached);
      if (reached) {
        res.converged = true;
        break;
      }
      quiet = 0;
    }
  }

  res.path = greedyPath(res.policy_reached_goal);
  return res;
}

}  // namespace search_planner
