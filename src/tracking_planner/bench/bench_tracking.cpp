// Benchmarks (figures, not tests):
//   rosrun tracking_planner bench_tracking [--benchmark_repetitions=5]
// BM_ParticleFilterUpdate*: one predict + update with 1000 particles (thesis size).
// BM_LblTrial: one full LBL trial in batch (trial 0 and 19, whole mission).
#include <benchmark/benchmark.h>

#include <random>

#include "tracking_planner/particle_filter.h"
#include "tracking_planner/tracking_mission.h"
#include "tracking_planner/trial_config.h"
#include "tracking_planner/trilateration.h"

using namespace tracking_planner;

static void BM_ParticleFilterUpdatePosition(benchmark::State& st) {
  ParticleFilterConfig cfg;
  cfg.num_particles = static_cast<int>(st.range(0));
  ParticleFilter pf(cfg, 1);
  pf.initialize(Eigen::Vector2d(1000, 1000), 10.0, 0.0);
  double t = 0.0;
  Eigen::Vector2d z(1000, 1000);
  for (auto _ : st) {
    t += 10.0;
    z += Eigen::Vector2d(10.0, 2.0);
    pf.predictTo(t);
    pf.updatePosition(z, 2.0 * Eigen::Matrix2d::Identity());
    benchmark::DoNotOptimize(pf.mean());
  }
}
BENCHMARK(BM_ParticleFilterUpdatePosition)->Arg(1000)->Unit(benchmark::kMicrosecond);

static void BM_ParticleFilterUpdateRanges(benchmark::State& st) {
  ParticleFilterConfig cfg;
  cfg.num_particles = static_cast<int>(st.range(0));
  ParticleFilter pf(cfg, 1);
  pf.initialize(Eigen::Vector2d(1000, 1000), 10.0, 0.0);
  const std::vector<Eigen::Vector2d> s{{700, 700}, {700, 2700}, {2000, 2000}};
  double t = 0.0;
  Eigen::Vector2d z(1000, 1000);
  for (auto _ : st) {
    t += 10.0;
    z += Eigen::Vector2d(10.0, 2.0);
    std::vector<RangeObservation> obs;
    obs.reserve(s.size());
    for (const auto& a : s) obs.push_back({a, (z - a).norm(), 1.0});
    pf.predictTo(t);
    pf.updateRanges(obs);
    benchmark::DoNotOptimize(pf.mean());
  }
}
BENCHMARK(BM_ParticleFilterUpdateRanges)->Arg(1000)->Unit(benchmark::kMicrosecond);

static void BM_Trilaterate(benchmark::State& st) {
  const std::vector<Eigen::Vector2d> s{{700, 700}, {700, 2700}, {2000, 2000}};
  const Eigen::Vector2d t(1200, 1500);
  std::vector<double> r;
  r.reserve(s.size());
  for (const auto& a : s) r.push_back((t - a).norm() + 0.5);
  for (auto _ : st) benchmark::DoNotOptimize(trilaterate(s, r));
}
BENCHMARK(BM_Trilaterate)->Unit(benchmark::kMicrosecond);

static void BM_LblTrial(benchmark::State& st) {
  static const TrialSet set = loadTrials(defaultConfigDir() + "/trials.yaml");
  static const auto det = makeInformationOptimalDetectionModel(4, 0.5);
  const TrackingMissionConfig cfg = set.byId(static_cast<int>(st.range(0))).forSolution(Solution::kLbl);
  std::uint64_t seed = 1;
  for (auto _ : st) {
    TrackingMission m(cfg, seed++, nullptr, det);
    m.run();
    benchmark::DoNotOptimize(m.summary().rmse_m);
  }
}
BENCHMARK(BM_LblTrial)->Arg(0)->Arg(19)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
