// Replanning latency (not a test): payout matrix + Q-learning plan of one segment (to
// convergence for every goal) for the 64-cell grid, from mid-mission beliefs.
//   rosrun search_planner bench_replan --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Every repetition times the same kReplans replans (mission seeds 0 .. kReplans-1): the
// untimed set-up of a replan (a mission and its first segment) costs far more than a greedy
// or boustrophedon replan, so a time-based iteration count would spend minutes on set-up.
// "Time" is wall clock, "CPU" the benchmark thread's CPU time: on a shared machine the wall
// clock also counts other programs' load, so CPU is the figure to compare.
#include "search_planner/search_mission.h"

#include <benchmark/benchmark.h>

using namespace search_planner;

namespace {
constexpr int kReplans = 200;

// Mission state after the first segment (beliefs updated), ready for a replan.
struct ReplanFixture {
  explicit ReplanFixture(const std::string& env, const std::string& planner) : table(std::make_shared<PayoutTable>()) {
    cfg.env = env;
    cfg.planner = planner;
    grid = std::make_unique<SearchGrid>(makeSearchGrid(env, cfg.grid));
    table->precompute(0.0, 3.0);
  }
  MissionConfig cfg;
  std::shared_ptr<PayoutTable> table;
  std::unique_ptr<SearchGrid> grid;
};

void replan(benchmark::State& state, const std::string& env, const std::string& planner) {
  ReplanFixture f(env, planner);
  std::uint64_t seed = 0;
  long looks = 0;
  for (auto _ : state) {
    state.PauseTiming();
    SearchMission m(f.cfg, *f.grid, f.table, seed);
    RocSensor sensor(*f.grid, placeTargets(64, seed, 0.5), seed, 4.0, 0.5);
    ++seed;
    const std::vector<int> plan = m.planSegment();
    sensor.beginSegment(plan);
    for (int c : plan) {
      const Look l = sensor.look(c);
      m.addDetection({l.cell, l.detected, l.p_d, l.p_f});
    }
    state.ResumeTiming();
    looks += static_cast<long>(m.planSegment().size());  // the replan: payouts + planner
  }
  state.counters["looks_per_segment"] =
      benchmark::Counter(static_cast<double>(looks), benchmark::Counter::kAvgIterations);
}
}  // namespace

// Every planner on the four thesis maps (the study's replans).
#define SP_BENCH(NAME, ENV, PLANNER)                                             \
  static void BM_Replan_##NAME(benchmark::State& s) { replan(s, ENV, PLANNER); } \
  BENCHMARK(BM_Replan_##NAME)->Unit(benchmark::kMillisecond)->Iterations(kReplans)
SP_BENCH(qlearning_snr3, "snr3", "qlearning");
SP_BENCH(qlearning_gradient, "gradient", "qlearning");
SP_BENCH(qlearning_zoned, "zoned", "qlearning");
SP_BENCH(qlearning_energy_snr3, "snr3", "qlearning_energy");
SP_BENCH(qlearning_energy_gradient, "gradient", "qlearning_energy");
SP_BENCH(qlearning_energy_zoned, "zoned", "qlearning_energy");
SP_BENCH(greedy_snr3, "snr3", "greedy");
SP_BENCH(greedy_gradient, "gradient", "greedy");
SP_BENCH(boustrophedon_snr3, "snr3", "boustrophedon");

BENCHMARK_MAIN();
