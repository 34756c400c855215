// Google Benchmark of one tracking replan (thesis Sec. 5.1.3, Table 5.1): 3 UUVs, L_N = 7
// look-ahead levels, 75 x 75 payout maps of 40 m cells, goal selection and Algorithm 3
// Q-learning per UUV, with the project's sonar equation (Eq. 5.3) and search_planner's
// single-pass payout I*(1) (Eq. 4.24/4.30). Target: <= 200 ms median on one core.
//
//   tracking_planner_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true

#include "tracking_planner/collaborative_qlearning_planner.h"
#include "tracking_planner/world_acoustics.h"

#include "search_planner/payout.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <random>
#include "vehicle_sims/angles.h"

namespace tp = tracking_planner;

namespace {
struct Fixture {
  explicit Fixture(double noise_db) {
    tp::AcousticConfig ac;
    ac.noise_level_db = noise_db;
    ac.spreading = tp::Spreading::kSpherical;
    auto acoustic = std::make_shared<tp::AcousticModel>(ac);
    auto optimizer = std::make_shared<search_planner::OperatingPointOptimizer>(4.0);
    snr = [acoustic](const Eigen::Vector2d& uuv, const Eigen::Vector2d& tgt, double heading) {
      return acoustic->activeSnrDb((uuv - tgt).norm(), tp::aspectAngleRad(tgt.x(), tgt.y(), heading, uuv.x(), uuv.y()));
    };
    payout = [optimizer](double s, double prior) { return optimizer->optimise(s, prior, 1).info_bits; };
    planner = std::make_unique<tp::CollaborativeQLearningPlanner>(tp::CollaborativeQLearningConfig(), payout);
    request.t_s = 0.0;
    request.uuv_positions = {{700, 700}, {700, 2700}, {2000, 2000}};  // Table 5.2 conf. 1
    request.target.position = Eigen::Vector2d(1000.0, 1500.0);
    request.target.speed_mps = 2.0 * 0.5144;
    request.target.heading_rad = 9.0 * vehicle_sims::kPi / 180.0;  // T1
  }
  tp::SnrFunction snr;
  tp::PayoutFunction payout;
  std::unique_ptr<tp::CollaborativeQLearningPlanner> planner;
  tp::TeamPlanRequest request;
};

Fixture& fixture() {
  static Fixture f(80.0);
  return f;
}

void BM_Replan(benchmark::State& state) {
  Fixture& f = fixture();
  std::mt19937_64 rng(1);
  int reached = 0;
  int episodes = 0;
  for (auto _ : state) {
    const auto& plan = f.planner->makePlan(f.request, {}, f.snr, rng);
    for (const auto& p : plan.paths) {
      reached += p.reached_goal_by_policy ? 1 : 0;
      episodes += p.episodes;
    }
    benchmark::DoNotOptimize(plan.paths.data());
  }
  state.counters["goals_reached_by_policy_per_plan"] = benchmark::Counter(reached, benchmark::Counter::kAvgIterations);
  state.counters["episodes_per_plan"] = benchmark::Counter(episodes, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_Replan)->Unit(benchmark::kMillisecond);

void BM_PayoutMaps(benchmark::State& state) {
  Fixture& f = fixture();
  tp::LookaheadMapper mapper(tp::LookaheadConfig(), f.snr, f.payout);
  const auto levels = f.planner->predictLevels(f.request.target, 0.0);
  for (auto _ : state) {
    auto maps = mapper.computeMaps(levels);
    benchmark::DoNotOptimize(maps.data());
  }
}
BENCHMARK(BM_PayoutMaps)->Unit(benchmark::kMillisecond);

void BM_QLearningThreeUuvs(benchmark::State& state) {
  Fixture& f = fixture();
  tp::LookaheadMapper mapper(tp::LookaheadConfig(), f.snr, f.payout);
  const auto maps = mapper.computeMaps(f.planner->predictLevels(f.request.target, 0.0));
  const auto sel = tp::selectGoals(maps.back(), f.request.uuv_positions, tp::GoalSelectionConfig());
  std::vector<tp::CellIndex> goals;
  for (const auto& g : sel.goals) {
    goals.push_back(g.cell);
  }
  tp::MultiQLearner q{tp::MultiQLearningConfig()};
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    auto paths = q.plan(maps, f.request.uuv_positions, goals, rng);
    benchmark::DoNotOptimize(paths.data());
  }
}
BENCHMARK(BM_QLearningThreeUuvs)->Unit(benchmark::kMillisecond);

void BM_PlannerConstruction(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    tp::CollaborativeQLearningPlanner p(tp::CollaborativeQLearningConfig(),
                                        f.payout);  // builds the SNR -> payout table
    benchmark::DoNotOptimize(&p);
  }
}
BENCHMARK(BM_PlannerConstruction)->Unit(benchmark::kMillisecond)->Iterations(3);

// Not a timing: how often the greedy Q policy reaches its goal (else the path is completed by
// the geodesic) over 8 seeded scenarios x 3 UUVs, for progress_reward_bits = arg / 100
// (0 = the thesis's reward exactly). Reported as counters; see the fidelity doc.
void BM_ReachRateVsProgressReward(benchmark::State& state) {
  Fixture& f = fixture();
  tp::CollaborativeQLearningConfig cfg;
  cfg.qlearning.progress_reward_bits = static_cast<double>(state.range(0)) / 100.0;
  tp::CollaborativeQLearningPlanner planner(cfg, f.payout);
  int reached = 0;
  int total = 0;
  double extra_cells = 0.0;
  for (auto _ : state) {
    for (int sc = 0; sc < 8; ++sc) {
      tp::TeamPlanRequest r;
      r.uuv_positions = {{700, 700}, {700, 2700}, {2000, 2000}};
      if (sc % 2 != 0) {
        r.uuv_positions = {{1500, 700}, {1500, 2700}, {5700, 3000}};  // Table 5.2 conf. 2
      }
      r.target.position = Eigen::Vector2d(300.0 * sc, 1500.0 + 100.0 * (sc % 3));
      r.target.speed_mps = 1.0 + 0.5 * (sc % 3);
      r.target.heading_rad = 0.15 * (sc - 3);
      std::mt19937_64 rng(static_cast<std::uint64_t>(sc));
      const auto& p = planner.makePlan(r, {}, f.snr, rng);
      for (const auto& u : p.paths) {
        ++total;
        reached += u.reached_goal_by_policy ? 1 : 0;
        const auto d = tp::geodesicDistanceToGoal(p.payout_maps.back(), u.goal, 10.0);
        extra_cells += static_cast<double>(u.cells.size() - 1) - d[p.payout_maps.back().grid.linear(u.start)];
      }
    }
  }
  state.counters["reached_fraction"] = static_cast<double>(reached) / total;
  state.counters["extra_cells_vs_geodesic"] = extra_cells / total;
}
BENCHMARK(BM_ReachRateVsProgressReward)
    ->Arg(0)
    ->Arg(5)
    ->Arg(10)
    ->Arg(25)
    ->Arg(50)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
