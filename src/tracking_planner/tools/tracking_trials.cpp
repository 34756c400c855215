// Batch runner for the chapter-5 tracking trials (no ROS master, lockstep time, seeded).
//   rosrun tracking_planner tracking_trials --all --solution lbl,uuv,uuv-ranges --seeds 10 --threads 2
// See --help. Results do not depend on --threads: every run has its own seed-derived random
// streams and the output files are written in run order once all runs are done.
#include <boost/program_options.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "tracking_planner/planners.h"
#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/tracking_mission.h"
#include "tracking_planner/trial_config.h"
#include "vehicle_sims/cli.h"
#include "vehicle_sims/angles.h"

using namespace tracking_planner;
namespace po = boost::program_options;
namespace fs = std::filesystem;
namespace cli = vehicle_sims::cli;

namespace {

/** A cell of the matrix: which team and which estimator. */
struct SolutionSpec {
  std::string name;  ///< lbl | uuv | lbl-ranges | uuv-ranges
  Solution base;     ///< beacons or UUV team
  bool ranges;       ///< tracker.mode ranges (range likelihoods with the detection model)
};

const std::vector<SolutionSpec>& knownSolutions() {
  static const std::vector<SolutionSpec> k = {{"lbl", Solution::kLbl, false},
                                              {"uuv", Solution::kUuv, false},
                                              {"lbl-ranges", Solution::kLbl, true},
                                              {"uuv-ranges", Solution::kUuv, true}};
  return k;
}

/** A trial resolved for one solution. The range-likelihood solutions' filter moves its particles
 *  with `ranges_model`; constant_velocity (the default of --ranges-motion-model) takes the
 *  acceleration spectral density of the trial's PCRLB (pcrlb.accel_psd_m2_s3), so that
 *  RMSE/PCRLB compares the filter with the bound of its own motion model. */
TrackingMissionConfig configFor(const TrialSpec& t, const SolutionSpec& s, MotionModel ranges_model) {
  TrackingMissionConfig c = t.forSolution(s.base);
  if (s.ranges) {
    c.tracker.mode = MeasurementMode::kRangeLikelihood;
    c.tracker.use_sensor_model = true;
    c.tracker.filter.motion_model = ranges_model;
    if (ranges_model == MotionModel::kConstantVelocity) c.tracker.filter.cv_accel_psd_m2_s3 = c.pcrlb.accel_psd_m2_s3;
  }
  return c;
}

std::string fmt(double v, int prec = 3) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

/** Two-sided 95 % Student-t quantile for `df` degrees of freedom. */
double t95(int df) {
  static const double k[] = {0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201, 2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
                             2.074, 2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return NAN;
  return df <= 30 ? k[df] : 1.96 + 2.4 / df;  // within 0.002 of the exact value beyond 30
}

/** Error threshold [m] under which a 1 s sample counts as "tracked". */
constexpr double kTrackedErrorM = 100.0;
/** A side with fewer fixes than this per run (mean over seeds) cannot be compared. */
constexpr double kMinFixesPerRun = 30.0;

struct Run {
  const TrialSpec* trial;
  const SolutionSpec* solution;
  std::uint64_t seed;
  MotionModel ranges_model;  ///< the range-likelihood solutions' filter motion
};

struct RunResult {
  bool ok = false;
  std::string error;
  MissionSummary s;
  double tracked_share = 0.0;
  std::string summary_row;
  std::string samples_csv;  ///< per-run CSV text (empty with --no-runs)
};

RunResult runOne(const Run& run, const std::shared_ptr<const DetectionModel>& det, bool keep_samples) {
  RunResult out;
  try {
    const TrackingMissionConfig cfg = configFor(*run.trial, *run.solution, run.ranges_model);
    TrackingMission mission(cfg, run.seed, makePlanner(cfg.planner, cfg), det);
    mission.run();
    const MissionSummary s = mission.summary();
    std::size_t tracked = 0;
    for (const auto& x : mission.samples())
      if (x.error_m <= kTrackedErrorM) ++tracked;
    out.tracked_share = mission.samples().empty() ? 0.0 : double(tracked) / mission.samples().size();
    for (double v : {s.rmse_m, s.mean_error_m, s.final_error_m, s.pcrlb_rmse_m, s.duration_s})
      if (!std::isfinite(v)) throw std::runtime_error("non-finite result figure");
    std::ostringstream r;
    r << s.trial << "," << run.solution->name << "," << s.seed << "," << fmt(s.rmse_m) << "," << fmt(s.mean_error_m)
      << "," << fmt(s.pcrlb_rmse_m) << "," << fmt(s.pcrlb_rmse_m > 0 ? s.rmse_m / s.pcrlb_rmse_m : NAN) << ","
      << fmt(s.final_error_m) << "," << fmt(s.duration_s, 1) << "," << fmt(s.time_first_fix_s, 1) << "," << s.pings
      << "," << s.target_echoes << "," << s.false_alarms << "," << s.misses << "," << s.dropped << ","
      << s.tracker.cycles << "," << s.tracker.fixes << "," << s.tracker.degenerate << "," << s.tracker.rejected << ","
      << s.tracker.reinits << "," << fmt(out.tracked_share, 4) << "," << s.planner << "," << toString(cfg.tracker.mode)
      << "," << fmt(run.trial->thesis.lbl_rmse_m, 1) << "," << fmt(run.trial->thesis.uuv_rmse_m, 1) << "\n";
    out.summary_row = r.str();
    if (keep_samples) {
      std::ostringstream f;
      f << "t_s,true_x,true_y,est_x,est_y,error_m,pcrlb_m,est_speed_mps,est_heading_rad,fixes";
      for (std::size_t i = 0; i < cfg.sensor_positions.size(); ++i) f << ",s" << i + 1 << "_x,s" << i + 1 << "_y";
      f << "\n" << std::fixed << std::setprecision(3);
      for (const auto& x : mission.samples()) {
        f << x.t_s << "," << x.truth.x() << "," << x.truth.y() << "," << x.estimate.x() << "," << x.estimate.y() << ","
          << x.error_m << "," << x.pcrlb_m << "," << x.est_speed_mps << "," << x.est_heading_rad << "," << x.fixes;
        for (const auto& p : x.sensors) f << "," << p.x() << "," << p.y();
        f << "\n";
      }
      out.samples_csv = f.str();
    }
    out.s = s;
    out.ok = true;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

/** Write `text` to `path` through a temporary file and a rename (no partial file). */
void writeAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".part";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    f << text;
    if (!f.flush()) throw std::runtime_error("write failed for '" + tmp.string() + "'");
  }
  fs::rename(tmp, path);
}

struct Cell {
  std::vector<double> rmse, fixes, tracked, ratio;
  double pcrlb_sum = 0.0;
};

struct Interval {
  int n = 0;
  double mean = NAN, half = NAN;
  double lo() const { return mean - half; }
  double hi() const { return mean + half; }
};

Interval interval(const std::vector<double>& v) {
  Interval i;
  i.n = static_cast<int>(v.size());
  if (v.empty()) return i;
  double s = 0.0;
  for (double x : v) s += x;
  i.mean = s / v.size();
  if (v.size() < 2) return i;
  double ss = 0.0;
  for (double x : v) ss += (x - i.mean) * (x - i.mean);
  i.half = t95(i.n - 1) * std::sqrt(ss / (v.size() - 1) / v.size());
  return i;
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0.0;
  for (double x : v) s += x;
  return s / v.size();
}

/** Verdict of `team` against `beacons` (mobile vs LBL), see --help. */
std::string verdict(const Cell& team, const Cell& beacons, const std::string& team_name,
                    const std::string& beacon_name) {
  if (mean(team.fixes) < kMinFixesPerRun || mean(beacons.fixes) < kMinFixesPerRun) return "untestable";
  const Interval a = interval(team.rmse), b = interval(beacons.rmse);
  if (a.n < 2 || b.n < 2) return "untestable";
  if (a.hi() < b.lo()) return team_name + " better";
  if (b.hi() < a.lo()) return beacon_name + " better";
  return "tie";
}

const char* kUsage =
    "tracking_trials: run the thesis chapter-5 tracking trials in batch.\n"
    "Solutions: lbl (fixed beacons, trilateration; thesis), uuv (3-UUV team, trilateration;\n"
    "thesis), lbl-ranges / uuv-ranges (the same teams with the range-likelihood tracker, the\n"
    "detection model and a per-particle velocity state matched to the PCRLB's motion model;\n"
    "beyond the thesis).\n"
    "Writes DIR/summary.csv (one row per run), DIR/stats.csv (per trial and solution: mean\n"
    "RMSE with its 95 % Student-t interval, fixes per run, share of the mission's 1 s samples\n"
    "with error <= 100 m, mean RMSE/PCRLB), DIR/verdicts.csv (uuv vs lbl, uuv-ranges vs\n"
    "lbl-ranges: '<team> better' only when the intervals are disjoint, 'untestable' when a side\n"
    "averages fewer than 30 fixes per run, else 'tie') and DIR/runs/trial<K>_<solution>_seed<S>.csv.\n"
    "Files are written only when every run succeeded; results do not depend on --threads.\n\n";

}  // namespace

namespace {

/** The command line, checked (see --help). */
struct Options {
  std::vector<int> ids;
  std::vector<const SolutionSpec*> sols;
  int seeds = 1;
  std::uint64_t seed_base = 1;
  int threads = 1;
  int shard_i = 0, shard_n = 1;
  std::string trials_file, out = "tracking_results";
  bool all = false, check_args = false, snr_table = false, detection_table = false;
  bool write_runs = true, show_progress = true;
  MotionModel ranges_model = MotionModel::kConstantVelocity;
};

std::vector<const SolutionSpec*> parseSolutions(std::string s) {
  if (s == "both") s = "lbl,uuv";
  if (s == "all") s = "lbl,uuv,lbl-ranges,uuv-ranges";
  std::vector<const SolutionSpec*> sols;
  for (const auto& tok : cli::splitList("solution", s)) {
    const SolutionSpec* f = nullptr;
    for (const auto& k : knownSolutions())
      if (k.name == tok) f = &k;
    if (!f) cli::bad("solution", tok, "expected lbl | uuv | lbl-ranges | uuv-ranges | both | all");
    if (std::find(sols.begin(), sols.end(), f) == sols.end()) sols.push_back(f);
  }
  return sols;
}

// The option table and the checks of each value: long, flat, one option after the other.
/** False when --help was printed. Throws cli::UsageError / std::invalid_argument on bad values. */
bool parseOptions(int argc, char** argv, Options& o) {
  po::options_description desc("Options");
  std::vector<std::string> trial_opts;
  std::string solution = "lbl", seeds_s = "1", seed_base_s = "1", threads_s = "1", shard_s = "0/1";
  std::string ranges_model = "constant_velocity";
  desc.add_options()("help,h", "this help")("trial", po::value<std::vector<std::string>>(&trial_opts),
                                            "trial id(s) K[,K2,..] (repeatable)")("all", "all trials of the file")(
      "solution", po::value<std::string>(&solution),
      "comma list of lbl | uuv | lbl-ranges | uuv-ranges, or both (= lbl,uuv), all (default lbl)")(
      "ranges-motion-model", po::value<std::string>(&ranges_model),
      "the filter motion of lbl-ranges / uuv-ranges: constant_velocity (default; q of the trial's "
      "PCRLB) | running_average (the thesis's velocity estimate)")("seeds", po::value<std::string>(&seeds_s),
                                                                   "seeds per trial/solution, 1..10000 (default 1)")(
      "seed-base", po::value<std::string>(&seed_base_s), "first seed, 0..2^63 (default 1)")(
      "threads", po::value<std::string>(&threads_s), "worker threads, 1..64 (default 1)")(
      "trials-file", po::value<std::string>(&o.trials_file),
      "trials YAML (default $(find tracking_planner)/config/trials.yaml, the shipped config/tracking)")(
      "shard", po::value<std::string>(&shard_s), "i/n: run only runs with index % n == i")(
      "out", po::value<std::string>(&o.out), "output directory (default tracking_results)")(
      "no-runs", "do not write the per-run CSVs")("no-progress", "no progress bar")(
      "snr-table",
      "print per environment the one-way SNR at 6 km beside the thesis column and the "
      "predicted detection ranges, and exit")(
      "detection-table", "print SNR, P_D, P_F, P(target echo), comm link vs range per environment and exit")(
      "check-args",
      "validate every argument and the files it names, then exit (0) without running or writing anything");
  const po::variables_map vm = cli::parse(argc, argv, desc);
  if (vm.count("help")) {
    std::cout << kUsage << desc << "\n";
    return false;
  }
  o.seeds = static_cast<int>(cli::parseCount("seeds", seeds_s, 1, 10000));
  o.seed_base = cli::parseCount("seed-base", seed_base_s, 0, std::uint64_t(1) << 63);
  o.threads = static_cast<int>(cli::parseCount("threads", threads_s, 1, 64));
  const auto p = shard_s.find('/');
  if (p == std::string::npos) cli::bad("shard", shard_s, "expected i/n");
  o.shard_i = static_cast<int>(cli::parseCount("shard", shard_s.substr(0, p), 0, 1000000));
  o.shard_n = static_cast<int>(cli::parseCount("shard", shard_s.substr(p + 1), 1, 1000000));
  if (o.shard_i >= o.shard_n) cli::bad("shard", shard_s, "needs 0 <= i < n");
  for (const auto& t : trial_opts)
    for (const auto& tok : cli::splitList("trial", t))
      o.ids.push_back(static_cast<int>(cli::parseCount("trial", tok, 0, 1000000)));
  o.sols = parseSolutions(solution);
  try {
    o.ranges_model = motionModelFromString(ranges_model);
  } catch (const std::invalid_argument&) {
    cli::bad("ranges-motion-model", ranges_model, "expected constant_velocity | running_average");
  }
  if (o.trials_file.empty()) o.trials_file = defaultConfigDir() + "/trials.yaml";  // found at run time
  o.all = vm.count("all") > 0;
  o.check_args = vm.count("check-args") > 0;
  o.snr_table = vm.count("snr-table") > 0;
  o.detection_table = vm.count("detection-table") > 0;
  o.write_runs = vm.count("no-runs") == 0;
  o.show_progress = vm.count("no-progress") == 0;
  return true;
}

std::vector<const TrialSpec*> selectTrials(const TrialSet& set, const Options& o) {
  if (!o.all && o.ids.empty()) throw cli::UsageError("give --trial K or --all (see --help)");
  std::vector<const TrialSpec*> trials;
  if (o.all) {
    for (const auto& t : set.trials) trials.push_back(&t);
    return trials;
  }
  for (int id : o.ids) {
    try {
      trials.push_back(&set.byId(id));
    } catch (const std::out_of_range& e) {
      throw std::invalid_argument(std::string("--trial: ") + e.what());
    }
  }
  return trials;
}

using DetectionCache = std::map<std::pair<int, double>, std::shared_ptr<const DetectionModel>>;

/** Resolves every configuration (and its planner) before anything runs or is written; the
 *  detection model of each (dof, prior) once, unless only the arguments are checked. */
DetectionCache resolveConfigs(const std::vector<const TrialSpec*>& trials, const Options& o) {
  DetectionCache cache;
  for (const auto* t : trials)
    for (const auto* s : o.sols) {
      const TrackingMissionConfig c = configFor(*t, *s, o.ranges_model);
      try {
        c.validate();
        makePlanner(c.planner, c);
      } catch (const std::exception& e) {
        throw std::invalid_argument("trial " + std::to_string(t->id) + " (" + s->name + "): " + e.what());
      }
      if (o.check_args) continue;
      auto& det = cache[{c.detection_dof, c.detection_prior}];
      if (!det) det = makeInformationOptimalDetectionModel(c.detection_dof, c.detection_prior);
    }
  return cache;
}

std::vector<Run> makeRuns(const std::vector<const TrialSpec*>& trials, const Options& o) {
  std::vector<Run> runs;
  std::size_t index = 0;
  for (const auto* t : trials)
    for (const auto* s : o.sols)
      for (int k = 0; k < o.seeds; ++k, ++index)
        if (static_cast<int>(index % o.shard_n) == o.shard_i) runs.push_back({t, s, o.seed_base + k, o.ranges_model});
  return runs;
}

/** Every run on o.threads workers (results in run order, whatever the threads). */
std::vector<RunResult> runAll(const std::vector<Run>& runs, const DetectionCache& cache, const Options& o) {
  std::vector<RunResult> results(runs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&]() {
    for (std::size_t r; (r = next.fetch_add(1)) < runs.size();) {
      const TrackingMissionConfig c = configFor(*runs[r].trial, *runs[r].solution, runs[r].ranges_model);
      results[r] = runOne(runs[r], cache.at({c.detection_dof, c.detection_prior}), o.write_runs);
      const std::size_t d = ++done;
      if (o.show_progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cerr << "\r" << d << "/" << runs.size() << " runs, " << std::fixed << std::setprecision(0) << el
                  << " s elapsed, ETA " << (el / d * (runs.size() - d)) << " s   " << std::flush;
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::min<int>(o.threads, std::max<std::size_t>(runs.size(), 1));
  try {
    for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  } catch (const std::system_error& e) {
    next = runs.size();  // stop the started workers after their current run
    for (auto& th : pool) th.join();
    throw std::runtime_error(std::string("--threads: cannot start a worker thread (") + e.what() + ")");
  }
  worker();
  for (auto& th : pool) th.join();
  if (o.show_progress) std::cerr << "\n";
  return results;
}

/** Prints the failed runs; their number. */
int reportFailures(const std::vector<Run>& runs, const std::vector<RunResult>& results) {
  int failures = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (!results[r].ok) {
      ++failures;
      std::cerr << "trial " << runs[r].trial->id << " " << runs[r].solution->name << " seed " << runs[r].seed
                << " failed: " << results[r].error << "\n";
    }
  }
  return failures;
}

using Cells = std::map<std::pair<int, std::string>, Cell>;

/** DIR/summary[_shard].csv (one row per run, the planner's name in column `policy`) and the
 *  per trial and solution cells for the statistics. */
Cells writeSummary(const fs::path& path, const std::vector<Run>& runs, const std::vector<RunResult>& results) {
  std::ostringstream summary;
  summary << "trial,solution,seed,rmse_m,mean_error_m,pcrlb_rmse_m,rmse_over_pcrlb,final_error_m,"
             "duration_s,time_first_fix_s,pings,target_echoes,false_alarms,misses,dropped,cycles,"
             "fixes,degenerate,rejected,reinits,tracked_share,policy,mode,thesis_lbl_rmse_m,"
             "thesis_uuv_rmse_m\n";
  Cells cells;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    summary << results[r].summary_row;
    Cell& c = cells[{runs[r].trial->id, runs[r].solution->name}];
    const MissionSummary& s = results[r].s;
    c.rmse.push_back(s.rmse_m);
    c.fixes.push_back(s.tracker.fixes);
    c.tracked.push_back(results[r].tracked_share);
    if (s.pcrlb_rmse_m > 0) c.ratio.push_back(s.rmse_m / s.pcrlb_rmse_m);
    c.pcrlb_sum += s.pcrlb_rmse_m;
  }
  writeAtomically(path, summary.str());
  return cells;
}

/** DIR/stats.csv and DIR/verdicts.csv, with the table on stdout. */
void writeStatsAndVerdicts(const fs::path& out, const std::vector<const TrialSpec*>& trials, const Options& o,
                           const Cells& cells) {
  std::ostringstream st, vd;
  st << "trial,solution,runs,rmse_mean_m,rmse_ci95_m,fixes_per_run,tracked_share,pcrlb_rmse_m,"
        "rmse_over_pcrlb,thesis_lbl_rmse_m,thesis_uuv_rmse_m\n";
  vd << "trial,comparison,team_rmse_m,team_ci95_m,team_fixes,beacons_rmse_m,beacons_ci95_m,"
        "beacons_fixes,verdict\n";
  std::cout << std::left << std::setw(6) << "trial" << std::setw(12) << "solution" << std::setw(22)
            << "RMSE mean +- 95% (m)" << std::setw(12) << "fixes/run" << std::setw(10) << "tracked"
            << "RMSE/PCRLB\n";
  for (const auto* t : trials) {
    for (const auto* s : o.sols) {
      const Cell& c = cells.at({t->id, s->name});
      const Interval i = interval(c.rmse);
      st << t->id << "," << s->name << "," << i.n << "," << fmt(i.mean) << "," << fmt(i.half) << ","
         << fmt(mean(c.fixes), 1) << "," << fmt(mean(c.tracked), 4) << "," << fmt(c.pcrlb_sum / i.n) << ","
         << fmt(mean(c.ratio)) << "," << fmt(t->thesis.lbl_rmse_m, 1) << "," << fmt(t->thesis.uuv_rmse_m, 1) << "\n";
      std::cout << std::setw(6) << t->id << std::setw(12) << s->name << std::setw(22)
                << (fmt(i.mean, 1) + " +- " + (std::isfinite(i.half) ? fmt(i.half, 1) : "n/a")) << std::setw(12)
                << fmt(mean(c.fixes), 1) << std::setw(10) << fmt(mean(c.tracked), 3) << fmt(mean(c.ratio), 2) << "\n";
    }
    for (const auto& [team, beacons] :
         {std::pair<std::string, std::string>{"uuv", "lbl"}, {"uuv-ranges", "lbl-ranges"}}) {
      const auto a = cells.find({t->id, team}), b = cells.find({t->id, beacons});
      if (a == cells.end() || b == cells.end()) continue;
      const Interval ia = interval(a->second.rmse), ib = interval(b->second.rmse);
      const std::string v =
          verdict(a->second, b->second, team == "uuv" ? "UUV" : "UUV-ranges", team == "uuv" ? "LBL" : "LBL-ranges");
      vd << t->id << "," << team << "_vs_" << beacons << "," << fmt(ia.mean) << "," << fmt(ia.half) << ","
         << fmt(mean(a->second.fixes), 1) << "," << fmt(ib.mean) << "," << fmt(ib.half) << ","
         << fmt(mean(b->second.fixes), 1) << "," << v << "\n";
      std::cout << "      " << team << " vs " << beacons << ": " << v << "\n";
    }
  }
  writeAtomically(out / "stats.csv", st.str());
  writeAtomically(out / "verdicts.csv", vd.str());
}

/** The output files, in run order; the summary's path. */
fs::path writeOutputs(const Options& o, const std::vector<const TrialSpec*>& trials, const std::vector<Run>& runs,
                      const std::vector<RunResult>& results) {
  fs::create_directories(o.out);
  const std::string suffix =
      o.shard_n == 1 ? std::string() : "_shard" + std::to_string(o.shard_i) + "of" + std::to_string(o.shard_n);
  if (o.write_runs) {
    fs::create_directories(fs::path(o.out) / "runs");
    for (std::size_t r = 0; r < runs.size(); ++r)
      writeAtomically(fs::path(o.out) / "runs" /
                          ("trial" + std::to_string(runs[r].trial->id) + "_" + runs[r].solution->name + "_seed" +
                           std::to_string(runs[r].seed) + ".csv"),
                      results[r].samples_csv);
  }
  fs::path summary = fs::path(o.out) / ("summary" + suffix + ".csv");
  const Cells cells = writeSummary(summary, runs, results);
  if (o.shard_n == 1) writeStatsAndVerdicts(fs::path(o.out), trials, o, cells);
  return summary;
}

}  // namespace

int snrTable(const TrialSet& set);
int detectionTable(const TrialSet& set);

int main(int argc, char** argv) {
  try {
    Options o;
    if (!parseOptions(argc, argv, o)) return 0;
    const TrialSet set = loadTrials(o.trials_file);
    if (o.check_args && (o.snr_table || o.detection_table)) return 0;
    if (o.snr_table) return snrTable(set);
    if (o.detection_table) return detectionTable(set);
    const std::vector<const TrialSpec*> trials = selectTrials(set, o);
    const DetectionCache detection_cache = resolveConfigs(trials, o);
    if (o.check_args) return 0;
    const std::vector<Run> runs = makeRuns(trials, o);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<RunResult> results = runAll(runs, detection_cache, o);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int failures = reportFailures(runs, results);
    if (failures) {
      std::cerr << "tracking_trials: " << failures << " of " << runs.size() << " runs failed; nothing written\n";
      return 2;
    }
    const fs::path summary = writeOutputs(o, trials, runs, results);
    std::cerr << "wrote " << summary.string() << " (" << runs.size() << " runs, " << o.threads << " thread(s), "
              << fmt(wall, 1) << " s wall)\n";
    return 0;
  } catch (const cli::UsageError& e) {
    return cli::usageError("tracking_trials", e);
  } catch (const std::exception& e) {
    std::cerr << "tracking_trials: " << e.what() << "\n";
    return 1;
  }
}

namespace {

std::map<std::string, const TrialSpec*> environments(const TrialSet& set) {
  std::map<std::string, const TrialSpec*> envs;
  for (const auto& t : set.trials) envs.emplace(t.environment_name, &t);
  return envs;
}

/** Largest range [m] (25 m steps to 8 km) up to which P(target echo) >= p at aspect `aspect`. */
double detectionRangeM(const AcousticChannel& ch, double aspect, double p) {
  double last = 0.0;
  for (double r = 25.0; r <= 8000.0; r += 25.0) {
    if (ch.targetDetectionProbability(r, aspect) >= p) last = r;
  }
  return last;
}

}  // namespace

int snrTable(const TrialSet& set) {
  std::cout << "environment,noise_level_db,spreading,absorption_db_per_km,broadside_ts_db,"
               "thesis_one_way_snr_6km_db,one_way_snr_6km_db,detection_range_broadside_m,"
               "detection_range_bow_m,comm_range_m\n";
  for (const auto& [name, t] : environments(set)) {
    const TrackingMissionConfig& c = t->base;
    AcousticChannel ch(c.acoustics, c.channel,
                       makeInformationOptimalDetectionModel(c.detection_dof, c.detection_prior));
    const AcousticModel& m = ch.acoustics();
    double comm = 0.0;
    for (double r = 25.0; r <= 20000.0; r += 25.0)
      if (ch.commLinkUp(r)) comm = r;
    std::cout << name << "," << fmt(c.acoustics.noise_level_db, 1) << "," << toString(c.acoustics.spreading) << ","
              << fmt(m.absorptionDbPerKm(), 3) << "," << fmt(m.targetStrengthDb(vehicle_sims::kPi / 2), 2) << ","
              << fmt(t->thesis.one_way_snr_6km_db, 1) << "," << fmt(m.oneWaySnrDb(6000.0), 2) << ","
              << detectionRangeM(ch, vehicle_sims::kPi / 2, 0.5) << "," << detectionRangeM(ch, 0.0, 0.5) << "," << comm
              << "\n";
  }
  return 0;
}

int detectionTable(const TrialSet& set) {
  std::cout << "environment,range_m,snr_broadside_db,snr_bow_db,p_d_broadside,p_f_broadside,"
               "p_target_broadside,p_target_bow,comm_snr_db,comm_up\n";
  for (const auto& [name, t] : environments(set)) {
    const TrackingMissionConfig& c = t->base;
    AcousticChannel ch(c.acoustics, c.channel,
                       makeInformationOptimalDetectionModel(c.detection_dof, c.detection_prior));
    for (double r = 250.0; r <= 6000.0; r += 250.0) {
      const double sb = ch.acoustics().activeSnrDb(r, vehicle_sims::kPi / 2), s0 = ch.acoustics().activeSnrDb(r, 0.0);
      const DetectionOperatingPoint op = ch.detection().operatingPoint(sb);
      std::cout << name << "," << r << "," << fmt(sb, 2) << "," << fmt(s0, 2) << "," << fmt(op.p_d) << ","
                << fmt(op.p_f) << "," << fmt(ch.targetDetectionProbability(r, vehicle_sims::kPi / 2)) << ","
                << fmt(ch.targetDetectionProbability(r, 0.0)) << "," << fmt(ch.acoustics().oneWaySnrDb(r), 2) << ","
                << ch.commLinkUp(r) << "\n";
    }
  }
  return 0;
}
