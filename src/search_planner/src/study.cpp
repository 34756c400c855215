#include "search_planner/study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace search_planner {
MissionConfig jobConfig(const StudyJob& j, const MissionConfig& base, const GridConfig& grid) {
  MissionConfig c = base;
  c.env = j.env;
  c.planner = j.planner;
  c.qlearning.reward_gain = j.reward_gain;
  c.qlearning.gamma = j.gamma;
  if (j.turn_cost_m_per_rad >= 0.0) c.energy.turn_cost_m_per_rad = j.turn_cost_m_per_rad;
  if (j.neighbours == 4 || j.neighbours == 8)
    c.qlearning.eight_connected = j.neighbours == 8;
  else if (j.neighbours != 0)
    throw std::invalid_argument("neighbours = " + std::to_string(j.neighbours) + ": must be 4 or 8");
  c.grid = grid;
  return c;
}

namespace {

// Grids and normalisers per environment of a study, built before the workers start.
struct StudyEnvironments {
  std::map<std::string, std::shared_ptr<SearchGrid>> grids;
  std::map<std::string, double> boust_time;  ///< [s] boustrophedon sweep time per environment
  double snr_lo = 1e300;                     ///< lowest SNR of any cell of any environment
  double snr_hi = 0.0;                       ///< highest SNR
};

StudyEnvironments prepareEnvironments(const std::vector<StudyJob>& jobs, const MissionConfig& base) {
  StudyEnvironments envs;
  const EnergyModel em(base.energy);
  for (const auto& j : jobs) {
    if (envs.grids.count(j.env)) continue;
    auto g = std::make_shared<SearchGrid>(makeSearchGrid(j.env, base.grid));
    VehiclePose start;
    start.x_m = g->centreX(0);
    start.y_m = g->centreY(0);
    envs.boust_time[j.env] = em.pathCost(*g, start, boustrophedonOrder(g->nx(), g->ny(), base.sweeps)).time_s;
    for (double s : g->snrMap()) {
      envs.snr_lo = std::min(envs.snr_lo, s);
      envs.snr_hi = std::max(envs.snr_hi, s);
    }
    envs.grids[j.env] = g;
  }
  return envs;
}

// Runs worker on up to `threads` threads (here when none can start) and reports progress
// until `done` reaches total.
void runOnThreads(int threads, const std::function<void()>& worker, const std::atomic<std::size_t>& done,
                  std::size_t total, const std::function<void(std::size_t, std::size_t)>& progress,
                  int* threads_started) {
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // the system refused another thread: run on those that started
    }
  }
  if (threads_started) *threads_started = static_cast<int>(pool.size());
  if (pool.empty()) worker();  // no thread could start: run every job here
  while (done.load() < total) {
    if (progress) progress(done.load(), total);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  for (auto& t : pool) t.join();
  if (progress) progress(total, total);
}

}  // namespace

std::vector<StudyResult> runStudy(const std::vector<StudyJob>& jobs, const MissionConfig& base, int threads,
                                  const std::function<void(std::size_t, std::size_t)>& progress, int* threads_started) {
  validate(base);
  if (threads < 1) throw std::invalid_argument("threads: must be >= 1");
  const StudyEnvironments envs = prepareEnvironments(jobs, base);
  auto table = std::make_shared<PayoutTable>(base.payout);
  std::vector<StudyResult> results(jobs.size());
  if (jobs.empty()) return results;
  // Check the configs once up front, so a bad value fails before any work.
  for (const auto& j : jobs) validate(jobConfig(j, base, envs.grids.at(j.env)->config()));
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    // Each worker fills rows lazily; PayoutTable rows are built under std::call_once.
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      try {
        const StudyJob& j = jobs[i];
        const MissionConfig c = jobConfig(j, base, envs.grids.at(j.env)->config());
        MissionRun run = runBatchMission(c, *envs.grids.at(j.env), table, j.seed);
        results[i].job = j;
        results[i].metrics = run.metrics;
        results[i].samples = std::move(run.samples);
        results[i].boustrophedon_time_s = envs.boust_time.at(j.env);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
      done.fetch_add(1);
    }
  };
  table->precompute(std::min(envs.snr_lo, envs.snr_hi), envs.snr_hi);  // rows of the study's SNR range, once
  runOnThreads(threads, worker, done, jobs.size(), progress, threads_started);
  if (error) std::rethrow_exception(error);
  return results;
}

std::vector<double> infoAtNormalisedTimes(const StudyResult& r, int points, double t_max) {
  std::vector<double> out(static_cast<std::size_t>(std::max(points, 0)), 0.0);
  if (points < 2 || r.samples.empty() || r.boustrophedon_time_s <= 0.0) return out;
  std::size_t k = 0;
  for (int p = 0; p < points; ++p) {
    const double t = t_max * p / (points - 1) * r.boustrophedon_time_s;
    while (k + 1 < r.samples.size() && r.samples[k + 1].time_s <= t + 1e-9) ++k;
    out[static_cast<std::size_t>(p)] = r.samples[k].info_bits;
  }
  return out;
}

}  // namespace search_planner
