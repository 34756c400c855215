// Replanning latency (not a test): payout matrix + Q-learning plan of one segment (to
// convergence for every goal) for the 64-cell grid, from mid-mission beliefs.
//   rosrun search_planner bench_replan --benchmark_repetitions=5
#include "search_planner/search_mission.h"

#include <benchmark/benchmark.h>

using namespace search_planner;

namespace
{
// Mission state after the first segment (beliefs updated), ready for a replan.
struct ReplanFixture
{
  explicit ReplanFixture(const std::string& env, const std::string& planner)
    : table(std::make_shared<PayoutTable>())
  {
    cfg.env = env;
    cfg.planner = planner;
    grid = std::make_unique<SearchGrid>(makeSearchGrid(env, cfg.grid));
    table->precompute(0.0, 3.0);
  }
  MissionConfig cfg;
  std::shared_ptr<PayoutTable> table;
  std::unique_ptr<SearchGrid> grid;
};

void replan(benchmark::State& state, const std::string& env, const std::string& planner)
{
  ReplanFixture f(env, planner);
  std::uint64_t seed = 0;
  long looks = 0;
  for (auto _ : state)
  {
    state.PauseTiming();
    SearchMission m(f.cfg, *f.grid, f.table, seed);
    RocSensor sensor(*f.grid, placeTargets(64, seed, 0.5), seed, 4.0, 0.5);
    ++seed;
    const std::vector<int> plan = m.planSegment();
    sensor.beginSegment(plan);
    for (int c : plan)
    {
      const Look l = sensor.look(c);
      m.addDetection({l.cell, l.detected, l.p_d, l.p_f});
    }
    state.ResumeTiming();
    looks += static_cast<long>(m.planSegment().size());  // the replan: payouts + planner
  }
  state.counters["looks_per_segment"] = benchmark::Counter(static_cast<double>(looks), benchmark::Counter::kAvgIterations);
}
}  // namespace

static void BM_ReplanQLearningSnr3(benchmark::State& s) { replan(s, "snr3", "qlearning"); }
static void BM_ReplanQLearningGradient(benchmark::State& s) { replan(s, "gradient", "qlearning"); }
static void BM_ReplanGreedySnr3(benchmark::State& s) { replan(s, "snr3", "greedy"); }
BENCHMARK(BM_ReplanQLearningSnr3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReplanQLearningGradient)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReplanGreedySnr3)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
