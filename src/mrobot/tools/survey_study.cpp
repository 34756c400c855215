// survey_study: batch study of the survey mission's CNA (no ROS, lockstep sim time, seeded).
// Runs every (scenario, USV mode, seed) with the same SurveyMission engine as mrobot_node and
// writes raw CSVs; src/mrobot/scripts/survey_report.py turns them into docs/results/survey.md.
//
//   survey_study [--config DIR] [--out DIR] [--seeds N] [--seed-base N] [--threads N]
//                [--scenarios tank,open_water,open_water_channel] [--modes a,b,...]
//
// Files in --out: runs.csv (one row per run), error_vs_time.csv (UUV error per 10 s of its
// survey, mean over seeds), model_disagreement.csv (ellipse vs EKF heading choice on the
// recorded CNA situations). Results do not depend on --threads (every run is seeded alone).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <boost/program_options.hpp>
#include <ros/package.h>

#include "mrobot/survey_batch.h"
#include "mrobot/survey_config.h"
#include "vehicle_sims/atomic_file.h"
#include "vehicle_sims/cli.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;
namespace cli = vehicle_sims::cli;

namespace {

/** A scenario: a target file and overlay files of config/survey. */
struct Scenario {
  std::string target;
  std::vector<std::string> overlays;
};
const std::map<std::string, Scenario>& scenarios() {
  static const std::map<std::string, Scenario> s{
      {"tank", {"barge", {}}},                                    // thesis conditions (Aquatron)
      {"open_water", {"coaster", {}}},                            // ranges bind, ideal channel
      {"open_water_channel", {"coaster", {"channel_acoustic"}}},  // + acoustic dropouts and delays
  };
  return s;
}
const std::vector<std::string> kModes{"adaptive",         "adaptive_ekf", "adaptive_constrained",
                                      "adaptive_horizon", "station",      "station_start",
                                      "circle",           "none"};

/** Apply a USV mode name to a batch config. */
void applyMode(const std::string& mode, mrobot::BatchConfig* cfg) {
  auto& m = cfg->mission;
  if (mode == "adaptive" || mode == "adaptive_ekf" || mode == "adaptive_constrained" || mode == "adaptive_horizon") {
    m.usv_mode = mrobot::UsvMode::kAdaptive;
    if (mode == "adaptive_ekf") m.cna.error_model = "ekf";
    if (mode == "adaptive_constrained") {  // the earlier variant: hard constraints + look-ahead
      m.cna.hard_constraints = true;
      m.cna.lookahead = true;
      m.cna.cumulative_penalties = true;
    }
    if (mode == "adaptive_horizon") {
      m.cna.planner = "horizon";
      m.cna.error_model = "ekf";
    }
  } else if (mode == "station_start") {  // hold the start position instead of the configured station
    m.usv_mode = mrobot::UsvMode::kStation;
    m.station.reset();
  } else {
    m.usv_mode = mrobot::usvModeFromString(mode);
  }
}

struct Job {
  std::string scenario, mode;
  std::uint64_t seed = 0;
};

std::string num(double v, int prec = 6) {
  if (!std::isfinite(v)) throw std::runtime_error("non-finite value in the results");
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

/** $(find mrobot)/config/survey, found at run time (the package's source folder in a devel
 *  space, share/mrobot in an install space); throws naming the fix when it is not found. */
std::string shippedConfigDir() {
  const std::string pkg = ros::package::getPath("mrobot");
  if (pkg.empty())
    throw std::runtime_error(
        "package mrobot not found (is ROS_PACKAGE_PATH set? source devel/setup.bash or "
        "<prefix>/setup.bash), so the shipped survey configs cannot be located: pass --config DIR");
  const fs::path dir = fs::path(pkg) / "config" / "survey";
  std::error_code ec;
  if (!fs::is_regular_file(dir / "mission.yaml", ec))
    throw std::runtime_error("no mission.yaml in " + dir.string() +
                             " (the shipped config/survey of package mrobot): "
                             "pass --config DIR");
  return dir.string();
}

/** The study's arguments, validated, with each scenario's base config. */
struct StudyArgs {
  std::string config, out = "results/survey_study";
  std::uint64_t seeds = 30, seed_base = 1000, threads = 1;
  std::vector<std::string> scenarios, modes;
  std::map<std::string, mrobot::BatchConfig> base_cfg;  ///< scenario -> config (validated)
  bool check_only = false;                              ///< --help or --check-args: run nothing
};

/** Reads and checks every option and every (scenario, mode) config before anything runs.
 *  Throws naming the option or file; prints the help and sets check_only for --help. */
StudyArgs readArgs(int argc, char** argv) {
  StudyArgs a;
  std::string seeds_s = "30", base_s = "1000", threads_s = "1", scen_s = "tank,open_water,open_water_channel";
  std::string modes_s;
  for (std::size_t i = 0; i < kModes.size(); ++i) modes_s += (i ? "," : "") + kModes[i];
  po::options_description desc("survey_study options");
  auto add = desc.add_options();
  add("help,h", "this help");
  add("config", po::value(&a.config),
      "config directory (default $(find mrobot)/config/survey, the shipped config/survey)");
  add("out", po::value(&a.out), "output directory for the CSVs");
  add("seeds", po::value(&seeds_s), "seeds per (scenario, mode), 1..100000 (default 30)");
  add("seed-base", po::value(&base_s), "first seed (default 1000)");
  add("threads", po::value(&threads_s), "worker threads, 1..64 (results do not depend on it)");
  add("scenarios", po::value(&scen_s), "comma list: tank, open_water, open_water_channel");
  add("modes", po::value(&modes_s),
      "comma list: adaptive, adaptive_ekf, adaptive_constrained, adaptive_horizon, "
      "station, station_start, circle, none");
  add("check-args",
      "validate every argument and the files it names, then exit (0) without running or writing anything");
  const po::variables_map vm = cli::parse(argc, argv, desc);
  if (vm.count("help")) {
    std::cout << desc << "\n";
    a.check_only = true;
    return a;
  }
  a.seeds = cli::parseCount("seeds", seeds_s, 1, 100000);
  a.seed_base = cli::parseCount("seed-base", base_s, 0, 1000000000000ULL);
  a.threads = cli::parseCount("threads", threads_s, 1, 64);
  a.scenarios = cli::splitList("scenarios", scen_s);
  a.modes = cli::splitList("modes", modes_s);
  for (const auto& s : a.scenarios)
    if (!scenarios().count(s)) cli::bad("scenarios", s, "unknown scenario");
  for (const auto& m : a.modes)
    if (std::find(kModes.begin(), kModes.end(), m) == kModes.end()) cli::bad("modes", m, "unknown mode");
  if (a.config.empty()) a.config = shippedConfigDir();
  for (const auto& s : a.scenarios) {
    const Scenario& sc = scenarios().at(s);
    a.base_cfg[s] = mrobot::loadBatchConfig(a.config, sc.target, sc.overlays);
    for (const auto& m : a.modes) {  // every variant must be valid before anything runs
      mrobot::BatchConfig c = a.base_cfg[s];
      applyMode(m, &c);
      c.validate();
    }
  }
  a.check_only = vm.count("check-args") > 0;
  return a;
}

/** Runs every job on `a.threads` workers (each run seeded alone, so the thread count does not
 *  change a result); throws naming the first job that failed. */
std::vector<mrobot::BatchResult> runJobs(const StudyArgs& a, const std::vector<Job>& jobs) {
  std::vector<mrobot::BatchResult> results(jobs.size());
  std::vector<std::string> errors(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex log_mu;
  auto worker = [&]() {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      try {
        mrobot::BatchConfig c = a.base_cfg.at(jobs[i].scenario);
        applyMode(jobs[i].mode, &c);
        c.seed = jobs[i].seed;
        results[i] = mrobot::runSurveyBatch(c);
        std::lock_guard<std::mutex> l(log_mu);
        std::cerr << jobs[i].scenario << " " << jobs[i].mode << " seed " << jobs[i].seed << ": "
                  << results[i].final_state << " in " << results[i].t_complete_s << " s, UUV error rms "
                  << results[i].uuv_err_rms_m << " m, " << results[i].range_fixes << " fixes\n";
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (std::uint64_t k = 1; k < a.threads; ++k) pool.emplace_back(worker);
  } catch (const std::system_error& e) {
    std::cerr << "survey_study: cannot start " << a.threads << " threads (" << e.what() << "); using "
              << pool.size() + 1 << "\n";
  }
  worker();
  for (auto& t : pool) t.join();
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (!errors[i].empty())
      throw std::runtime_error(jobs[i].scenario + "/" + jobs[i].mode + " seed " + std::to_string(jobs[i].seed) + ": " +
                               errors[i]);
  return results;
}

/** runs.csv: one row per run. */
std::string runsCsv(const std::vector<Job>& jobs, const std::vector<mrobot::BatchResult>& results) {
  std::ostringstream runs;
  runs << "scenario,target,mode,seed,complete,mission_s,uuv_survey_s,uuv_err_rms_m,uuv_err_max_m,uuv_err_final_m,"
          "pings,range_fixes,usv_min_standoff_m,usv_max_ship_m,footprint_error_m\n";
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const auto& j = jobs[i];
    const auto& r = results[i];
    runs << j.scenario << "," << scenarios().at(j.scenario).target << "," << j.mode << "," << j.seed << ","
         << (r.complete ? 1 : 0) << "," << num(r.t_complete_s) << "," << num(r.uuv_survey_s) << ","
         << num(r.uuv_err_rms_m) << "," << num(r.uuv_err_max_m) << "," << num(r.uuv_err_final_m) << "," << r.pings
         << "," << r.range_fixes << "," << num(r.usv_min_standoff_m) << "," << num(r.usv_max_ship_m) << ","
         << num(r.footprint_error_m) << "\n";
  }
  return runs.str();
}

/** error_vs_time.csv: the UUV's error per 10 s of its survey, mean and SD over the seeds of
 *  each (scenario, mode). */
std::string errorVsTimeCsv(const std::vector<Job>& jobs, const std::vector<mrobot::BatchResult>& results) {
  struct Acc {
    double n = 0, s = 0, s2 = 0, b = 0;
  };
  std::map<std::pair<std::string, std::string>, std::map<long, Acc>> ser;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    auto& sm = ser[{jobs[i].scenario, jobs[i].mode}];
    for (const auto& e : results[i].error_series) {
      Acc& a = sm[std::lround(e.t_s)];
      a.n += 1;
      a.s += e.error_m;
      a.s2 += e.error_m * e.error_m;
      a.b += e.bound_m;
    }
  }
  std::ostringstream series;
  series << "scenario,mode,t_s,runs,error_mean_m,error_sd_m,bound_mean_m\n";
  for (const auto& [k, m] : ser)
    for (const auto& [t, a] : m) {
      const double mean = a.s / a.n;
      const double sd = a.n > 1 ? std::sqrt(std::max(0.0, (a.s2 - a.n * mean * mean) / (a.n - 1))) : 0.0;
      series << k.first << "," << k.second << "," << t << "," << a.n << "," << num(mean) << "," << num(sd) << ","
             << num(a.b / a.n) << "\n";
    }
  return series.str();
}

/** model_disagreement.csv: how often the ellipse and EKF error models choose different USV
 *  headings on the recorded CNA situations, and what the choice costs (adaptive modes only). */
std::string disagreementCsv(const std::vector<Job>& jobs, const std::vector<mrobot::BatchResult>& results) {
  struct Dis {
    long steps = 0, differ = 0, pen = 0, gated_d = 0, gated_a = 0;
    double rho_d = 0, rho_a = 0, sp_d = 0, sp_a = 0, reg_d = 0;
  };
  std::map<std::pair<std::string, std::string>, Dis> dmap;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (jobs[i].mode != "adaptive" && jobs[i].mode != "adaptive_ekf") continue;
    Dis& d = dmap[{jobs[i].scenario, jobs[i].mode}];
    for (const auto& m : results[i].model_disagreements) {
      ++d.steps;
      if (m.differ) {
        ++d.differ;
        d.pen += m.penalty_fired;
        d.gated_d += m.range_gated;
        d.rho_d += m.correlation;
        d.sp_d += m.spread_m2;
        d.reg_d += m.regret_m2;
      } else {
        d.gated_a += m.range_gated;
        d.rho_a += m.correlation;
        d.sp_a += m.spread_m2;
      }
    }
  }
  std::ostringstream dis;
  dis << "scenario,mode,steps,differ,differ_penalised,differ_range_gated,agree_range_gated,rho_differ,rho_agree,"
         "spread_differ_m2,spread_agree_m2,regret_differ_m2\n";
  for (const auto& [k, d] : dmap) {
    const long ag = d.steps - d.differ;
    dis << k.first << "," << k.second << "," << d.steps << "," << d.differ << "," << d.pen << "," << d.gated_d << ","
        << d.gated_a << "," << num(d.differ ? d.rho_d / d.differ : 0.0) << "," << num(ag ? d.rho_a / ag : 0.0) << ","
        << num(d.differ ? d.sp_d / d.differ : 0.0) << "," << num(ag ? d.sp_a / ag : 0.0) << ","
        << num(d.differ ? d.reg_d / d.differ : 0.0) << "\n";
  }
  return dis.str();
}

}  // namespace

int main(int argc, char** argv) {
  StudyArgs a;
  try {
    a = readArgs(argc, argv);
    if (a.check_only) return 0;
    fs::create_directories(a.out);
  } catch (const std::exception& e) {
    std::cerr << "survey_study: " << e.what() << "\n";
    return 2;
  }
  std::vector<Job> jobs;
  for (const auto& s : a.scenarios)
    for (const auto& m : a.modes)
      for (std::uint64_t k = 0; k < a.seeds; ++k) jobs.push_back({s, m, a.seed_base + k});
  try {
    const std::vector<mrobot::BatchResult> results = runJobs(a, jobs);
    // every file is formatted before the first is written: a non-finite value writes none
    const std::string runs = runsCsv(jobs, results), series = errorVsTimeCsv(jobs, results),
                      dis = disagreementCsv(jobs, results);
    vehicle_sims::writeFileAtomic(fs::path(a.out) / "runs.csv", runs);
    vehicle_sims::writeFileAtomic(fs::path(a.out) / "error_vs_time.csv", series);
    vehicle_sims::writeFileAtomic(fs::path(a.out) / "model_disagreement.csv", dis);
  } catch (const std::exception& e) {
    std::cerr << "survey_study: " << e.what() << "\n";
    return 1;
  }
  std::cout << "survey_study: " << jobs.size() << " runs; wrote " << a.out
            << "/{runs,error_vs_time,model_disagreement}.csv\n";
  return 0;
}
