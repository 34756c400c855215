// search_study: seeded batch search missions (thesis ch. 4.4) on a thread pool.
//   compare:     all planners x 4 environments (Figs. 4.16 / 4.17 a, d analogues)
//   sensitivity: Q-learning reward gain 1.5-27 and gamma 0.1-0.9 at gains 6, 24 in SNR 3
//                (Tables 4.3-4.5)
//   paths:       Q-learning paths on the random SNR map, gains 2 / 24, gamma 0.1/0.3/0.7/0.9
//                (Figs. 4.10 / 4.11)
//   sweep:       the open choices: turn cost x action set (4/8 neighbours) x maps x planners
//   --merge:     joins the output directories of --shard runs into one
#include "cli_args.h"
#include "search_planner/study.h"
#include "vehicle_sims/atomic_file.h"
#include "vehicle_sims/cli.h"

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

using namespace search_planner;
namespace po = boost::program_options;
namespace fs = std::filesystem;
namespace vcli = vehicle_sims::cli;

namespace {
/// Missions one run may start (cap on --seeds x configurations), named in the error.
constexpr std::size_t kMaxMissions = 2000000;

void progressBar(std::size_t done, std::size_t total) {
  const int width = 40;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done << "/" << total
            << std::flush;
  if (done == total) std::cerr << "\n";
}

/// A number for a CSV: finite, or an error naming the column.
double finite(double v, const char* column) {
  if (!std::isfinite(v)) throw std::runtime_error(std::string("result column ") + column + " is not finite");
  return v;
}

const char* kRunsHeader =
    "job,study,env,planner,seed,reward_gain,gamma,turn_cost,neighbours,info_bits,expected_bits,cell_visits,"
    "energy,energy_budget,distance_m,time_s,time_norm,correct_rate,hits,false_alarms,misses,targets,goals,"
    "episodes,unconverged_goals,looping_policies,q_plans_flown\n";
const char* kTsHeader = "job,study,env,planner,seed,reward_gain,gamma,t_norm,info_bits\n";

/// --merge: concatenates the shard directories' per-job CSVs in job order, and copies the path
/// figures' CSVs from the shard that wrote them.
int merge(const std::vector<std::string>& dirs, const std::string& out) {
  for (const auto& d : dirs)
    if (!fs::is_directory(d)) throw std::invalid_argument("--merge: " + d + " is not a directory");
  fs::create_directories(out);
  bool merged = false;
  for (const std::string name : {"runs.csv", "timeseries.csv"}) {
    std::multimap<std::uint64_t, std::string> rows;
    std::string header;
    bool any = false;
    for (const auto& d : dirs) {
      std::ifstream in(d + "/" + name);
      if (!in) continue;
      any = true;
      std::string h, line;
      std::getline(in, h);
      if (header.empty())
        header = h;
      else if (h != header)
        throw std::invalid_argument("--merge: " + d + "/" + name + " has a different header");
      while (std::getline(in, line)) {
        if (line.empty()) continue;
        const std::string id = line.substr(0, line.find(','));
        std::uint64_t job = 0;
        try {
          job = vcli::parseCount("job", id, 0, std::uint64_t(1) << 40);
        } catch (const vcli::UsageError& e)  // a file's content, not a usage error
        {
          throw std::invalid_argument("--merge: " + d + "/" + name + ": " + e.what());
        }
        rows.emplace(job, line);
      }
    }
    if (!any) continue;
    merged = true;
    vehicle_sims::AtomicFile csv(out + "/" + name);
    csv.os() << header << '\n';
    for (const auto& kv : rows) csv.os() << kv.second << '\n';
    csv.commit();
    std::cout << "wrote " << out << "/" << name << " (" << rows.size() << " rows)\n";
  }
  // The path figures' CSVs are not per job: shard 0 writes them (once for the whole study).
  for (const std::string name : {"paths.csv", "payout_map.csv"}) {
    std::vector<std::string> found;
    for (const auto& d : dirs)
      if (fs::exists(d + "/" + name)) found.push_back(d + "/" + name);
    if (found.empty()) continue;
    if (found.size() > 1)
      throw std::invalid_argument("--merge: " + name + " in more than one directory (" + found[0] + ", " + found[1] +
                                  "): only shard 0 writes it");
    std::ifstream in(found[0], std::ios::binary);
    vehicle_sims::AtomicFile csv(out + "/" + name);
    csv.os() << in.rdbuf();
    csv.commit();
    std::cout << "wrote " << out << "/" << name << " (from " << found[0] << ")\n";
    merged = true;
  }
  if (!merged) throw std::invalid_argument("--merge: no runs.csv or paths.csv in the given directories");
  return 0;
}

/// Every option of the tool; values are read as text and parsed strictly (vehicle_sims/cli.h):
/// '1x', 'nan', '-1' for a count are errors naming the option.
po::options_description studyOptions() {
  po::options_description desc(
      "usage: search_study [options]\n"
      "  seeded batch search missions; writes DIR/runs.csv (+ timeseries.csv, paths.csv,\n"
      "  payout_map.csv) and PNG plots (scripts/plot_study.py)");
  auto add = desc.add_options();
  add("help,h", "this text");
  add("study", po::value<std::string>()->default_value("all"),
      "compare|sensitivity|paths|sweep|all (all = the first three)");
  add("out", po::value<std::string>()->default_value("search_study"), "output directory");
  add("seeds", po::value<std::string>()->default_value("100"), "missions per configuration, seeds 0..N-1");
  add("env", po::value<std::string>(),
      "compare/sensitivity/paths: this environment only (snr3, snr1, gradient, "
      "zoned, random[:SEED], stripes, checker, *.yaml, *.csv)");
  add("planner", po::value<std::string>(), "compare: this planner only");
  add("reward-gain", po::value<std::string>(),
      "Q-learning reward gain > 0 (compare default 6; sensitivity: only this)");
  add("gamma", po::value<std::string>(), "Q-learning gamma in [0, 1) (compare default 0.5; sensitivity: only this)");
  add("turn-costs", po::value<std::string>()->default_value("0,5,10,15,20,30"),
      "sweep: turn costs [m/rad], comma list");
  add("neighbours", po::value<std::string>()->default_value("4,8"), "sweep: action sets, comma list of 4/8");
  add("maps", po::value<std::string>()->default_value("snr3,snr1,gradient,zoned,random,stripes,checker"),
      "sweep: maps, comma list; 'random' = a new random:SEED map per seed");
  add("planners", po::value<std::string>()->default_value("qlearning,qlearning_energy,greedy,boustrophedon"),
      "sweep/compare: planners, comma list");
  add("shard", po::value<std::string>(), "i/n: run jobs with index % n == i; join with --merge");
  add("merge", po::value<std::vector<std::string>>()->multitoken(), "DIR...: join shard outputs into --out");
  add("threads", po::value<std::string>(), "worker threads, 1-256 (default: all cores)");
  add("config", po::value<std::string>(), "mission YAML overlaid on the defaults");
  add("no-plots", "skip the PNG plots");
  add("scripts-dir", po::value<std::string>()->default_value(""),
      "folder of plot_study.py (default: next to this executable, lib/search_planner/)");
  add("check-args",
      "validate every argument and the files it names, then exit (0) without running or writing anything");
  return desc;
}

/// The study's arguments, validated.
struct StudyArgs {
  std::string study, out, env, planner;
  int seeds = 100, threads = 1, shard_i = 0, shard_n = 1;
  bool has_gain = false, has_gamma = false, plots = true;
  double gain = 6.0, gamma = 0.5;
  std::vector<std::string> planners, maps;
  std::vector<double> turn_costs;  ///< [m/rad]
  std::vector<int> neighbours;
  std::string plot_script;  ///< empty when no plot is drawn
  MissionConfig base;

  bool doCompare() const { return study == "compare" || study == "all"; }
  bool doSensitivity() const { return study == "sensitivity" || study == "all"; }
  bool doPaths() const { return study == "paths" || study == "all"; }
  bool drawsPlots() const { return plots && shard_n == 1 && study != "sweep"; }
};

void checkPlanner(const std::string& flag, const std::string& p) {
  const auto& names = plannerNames();
  if (std::find(names.begin(), names.end(), p) == names.end()) vcli::bad(flag, p, "unknown planner");
}

/// Fails early, naming the option, when `e` is not a map the study can build.
void checkEnv(const std::string& flag, const std::string& e, const MissionConfig& base) {
  try {
    makeSearchGrid(e, base.grid);
  } catch (const std::exception& ex) {
    throw std::invalid_argument(flag + ": " + ex.what());
  }
}

/// Reads and checks every study option (a flat reader: one block per option, in the order the
/// checks must run, so it stays in one piece).
StudyArgs readArgs(const po::variables_map& vm) {
  StudyArgs a;
  a.out = vm["out"].as<std::string>();
  a.study = vm["study"].as<std::string>();
  a.seeds = static_cast<int>(vcli::parseCount("seeds", vm["seeds"].as<std::string>(), 1, 1000000));
  a.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (vm.count("threads"))
    a.threads = static_cast<int>(vcli::parseCount("threads", vm["threads"].as<std::string>(), 1, 256));
  a.env = vm.count("env") ? vm["env"].as<std::string>() : "";
  a.planner = vm.count("planner") ? vm["planner"].as<std::string>() : "";
  a.has_gain = vm.count("reward-gain") > 0;
  a.has_gamma = vm.count("gamma") > 0;
  if (a.has_gain) a.gain = vcli::parseReal("reward-gain", vm["reward-gain"].as<std::string>());
  if (a.has_gamma) a.gamma = vcli::parseReal("gamma", vm["gamma"].as<std::string>());
  a.plots = vm.count("no-plots") == 0;
  if (a.study != "compare" && a.study != "sensitivity" && a.study != "paths" && a.study != "sweep" && a.study != "all")
    vcli::bad("study", a.study, "expected compare, sensitivity, paths, sweep or all");
  if (!a.planner.empty()) checkPlanner("--planner", a.planner);
  // the defaults pass these checks: a failing one names a value the user gave
  if (!(a.gain > 0.0)) vcli::bad("reward-gain", vm["reward-gain"].as<std::string>(), "must be > 0");
  if (!(a.gamma >= 0.0 && a.gamma < 1.0)) vcli::bad("gamma", vm["gamma"].as<std::string>(), "must be in [0, 1)");
  a.planners = vcli::splitList("planners", vm["planners"].as<std::string>());
  for (const auto& p : a.planners) checkPlanner("--planners", p);
  for (const auto& t : vcli::splitList("turn-costs", vm["turn-costs"].as<std::string>()))
    a.turn_costs.push_back(vcli::parseReal("turn-costs", t, 0.0, 1e6));
  for (const auto& t : vcli::splitList("neighbours", vm["neighbours"].as<std::string>())) {
    a.neighbours.push_back(static_cast<int>(vcli::parseCount("neighbours", t, 4, 8)));
    if (a.neighbours.back() != 4 && a.neighbours.back() != 8) vcli::bad("neighbours", t, "must be 4 or 8");
  }
  a.maps = vcli::splitList("maps", vm["maps"].as<std::string>());
  if (vm.count("shard")) {
    const std::string shard = vm["shard"].as<std::string>();
    const auto slash = shard.find('/');
    if (slash == std::string::npos) vcli::bad("shard", shard, "expected i/n");
    a.shard_n = static_cast<int>(vcli::parseCount("shard", shard.substr(slash + 1), 1, 100000));
    a.shard_i = static_cast<int>(vcli::parseCount("shard", shard.substr(0, slash), 0, a.shard_n - 1));
  }
  // found before the study runs: a missing script fails fast, not after hours of missions
  if (a.drawsPlots()) a.plot_script = cli::findScript("plot_study.py", vm["scripts-dir"].as<std::string>());
  if (vm.count("config")) a.base = loadMissionConfig(vm["config"].as<std::string>());
  if (!a.env.empty()) checkEnv("--env", a.env, a.base);
  return a;
}

/// The study's job list (every shard builds the same list and runs its share of it).
class JobList {
 public:
  explicit JobList(const StudyArgs& a) : a_(a) {
    if (a.doCompare()) addCompare();
    if (a.doSensitivity()) addSensitivity();
    if (a.study == "sweep") addSweep();
  }
  const std::vector<StudyJob>& jobs() const { return jobs_; }

 private:
  void push(const StudyJob& j) {
    jobs_.push_back(j);
    if (jobs_.size() > kMaxMissions)
      throw vcli::UsageError("more than " + std::to_string(kMaxMissions) +
                             " missions (cap kMaxMissions): use fewer --seeds or values");
  }
  void addSeeds(StudyJob j) {
    for (int s = 0; s < a_.seeds; ++s) {
      j.seed = static_cast<std::uint64_t>(s);
      push(j);
    }
  }
  void addCompare() {
    const std::vector<std::string> envs = a_.env.empty() ? std::vector<std::string>{"snr3", "gradient", "snr1", "zoned"}
                                                         : std::vector<std::string>{a_.env};
    const std::vector<std::string> ps = a_.planner.empty() ? a_.planners : std::vector<std::string>{a_.planner};
    for (const auto& e : envs)
      for (const auto& p : ps) addSeeds({"compare", e, p, a_.gain, a_.gamma, 0});
  }
  void addSensitivity() {  // Tables 4.3-4.5
    const std::string e = a_.env.empty() ? "snr3" : a_.env;
    std::vector<double> gains = {1.5, 3, 6, 9, 12, 15, 18, 21, 24, 27};
    std::vector<double> gammas = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
    if (a_.has_gain) gains = {a_.gain};
    if (a_.has_gamma) gammas = {a_.gamma};
    for (double g : gains) addSeeds({"sensitivity_gain", e, "qlearning", g, a_.gamma, 0});
    for (double g6 : {6.0, 24.0})
      if (!a_.has_gain || a_.gain == g6)
        for (double gm : gammas)
          addSeeds({g6 == 6.0 ? "sensitivity_gamma6" : "sensitivity_gamma24", e, "qlearning", g6, gm, 0});
  }
  void addSweep() {
    for (const auto& m : a_.maps)
      if (m != "random") checkEnv("--maps", m, a_.base);
    for (const auto& m : a_.maps)
      for (int nb : a_.neighbours)
        for (double tc : a_.turn_costs)
          for (int s = 0; s < a_.seeds; ++s)
            for (const auto& p : a_.planners) {
              StudyJob j{"sweep",  m == "random" ? "random:" + std::to_string(1000 + s) : m,
                         p,        a_.gain,
                         a_.gamma, static_cast<std::uint64_t>(s)};
              j.turn_cost_m_per_rad = tc;
              j.neighbours = nb;
              push(j);
            }
  }

  const StudyArgs& a_;
  std::vector<StudyJob> jobs_;
};

/// runs.csv, timeseries.csv (compare jobs' information against normalised time) and wall.csv.
void writeRunCsvs(const StudyArgs& a, const std::vector<std::size_t>& ids, const std::vector<StudyResult>& res,
                  int threads_used, double wall_s) {
  vehicle_sims::AtomicFile runs(a.out + "/runs.csv");
  vehicle_sims::AtomicFile ts(a.out + "/timeseries.csv");
  runs.os() << kRunsHeader << std::setprecision(8);
  ts.os() << kTsHeader << std::setprecision(6);
  const int points = 61;
  const double t_max = 1.5;
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& r = res[k];
    const auto& m = r.metrics;
    const auto& j = r.job;
    const MissionConfig c = jobConfig(j, a.base, a.base.grid);
    if (!(r.boustrophedon_time_s > 0.0))
      throw std::runtime_error("env " + j.env + ": the boustrophedon reference takes no time (time_norm undefined)");
    runs.os() << ids[k] << ',' << j.study << ',' << j.env << ',' << j.planner << ',' << j.seed << ',' << j.reward_gain
              << ',' << j.gamma << ',' << c.energy.turn_cost_m_per_rad << ',' << (c.qlearning.eight_connected ? 8 : 4)
              << ',' << finite(m.info_bits, "info_bits") << ',' << finite(m.expected_bits, "expected_bits") << ','
              << m.cell_visits << ',' << finite(m.energy, "energy") << ',' << finite(m.energy_budget, "energy_budget")
              << ',' << finite(m.distance_m, "distance_m") << ',' << finite(m.time_s, "time_s") << ','
              << finite(m.time_s / r.boustrophedon_time_s, "time_norm") << ',' << finite(m.correct_rate, "correct_rate")
              << ',' << m.hits << ',' << m.false_alarms << ',' << m.misses << ',' << m.targets << ',' << m.goals << ','
              << m.episodes << ',' << m.unconverged_goals << ',' << m.looping_policies << ',' << m.q_plans_flown
              << '\n';
    if (j.study != "compare") continue;
    const auto curve = infoAtNormalisedTimes(r, points, t_max);
    for (int p = 0; p < points; ++p)
      ts.os() << ids[k] << ',' << j.study << ',' << j.env << ',' << j.planner << ',' << j.seed << ',' << j.reward_gain
              << ',' << j.gamma << ',' << t_max * p / (points - 1) << ','
              << finite(curve[static_cast<std::size_t>(p)], "info_bits") << '\n';
  }
  runs.commit();
  ts.commit();
  vehicle_sims::AtomicFile w(a.out + "/wall.csv");  // the study's wall time, for the results page
  w.os() << "study,missions,threads,wall_s\n"
         << a.study << ',' << res.size() << ',' << threads_used << ',' << std::fixed << std::setprecision(1) << wall_s
         << '\n';
  w.commit();
  std::cout << "wrote " << a.out << "/runs.csv, " << a.out << "/timeseries.csv\n";
}

/// Runs this shard's missions on the thread pool and writes their CSVs.
void runMissions(const StudyArgs& a, const std::vector<StudyJob>& jobs) {
  std::vector<std::size_t> ids;
  std::vector<StudyJob> mine;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(a.shard_n)) == a.shard_i) {
      ids.push_back(i);
      mine.push_back(jobs[i]);
    }
  if (mine.empty()) return;
  std::cerr << "search_study: " << mine.size() << " missions on " << a.threads << " threads\n";
  const auto t0 = std::chrono::steady_clock::now();
  int started = 0;
  const std::vector<StudyResult> res = runStudy(mine, a.base, a.threads, progressBar, &started);
  if (started < a.threads)
    std::cerr << "search_study: only " << started << " of " << a.threads << " worker threads could start; ran on "
              << std::max(started, 1) << (started == 0 ? " (the main thread)" : "") << "\n";
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "search_study: " << mine.size() << " missions in " << std::fixed << std::setprecision(1) << wall
            << " s wall\n";
  writeRunCsvs(a, ids, res, std::max(started, 1), wall);
}

/// Figs. 4.10 / 4.11: the first Q-learning path on the random map from the start cell, for
/// reward gains 2 / 24 and four gammas (paths.csv), and the map's payouts (payout_map.csv).
void writePathFigures(const StudyArgs& a) {
  // Map seed 13: its highest-payout cell is far from the start, as in Fig. 4.10.
  const MissionConfig& base = a.base;
  const std::string e = a.env.empty() ? "random:13" : a.env;
  const SearchGrid g = makeSearchGrid(e, base.grid);
  const PayoutTable table(base.payout);
  const std::vector<double> prior(static_cast<std::size_t>(g.cellCount()), base.target_prior);
  const PayoutMatrix pm(g, prior, table);
  std::vector<double> reward(static_cast<std::size_t>(g.cellCount())), reward_after(reward);
  int goal = -1;
  for (int c = 0; c < g.cellCount(); ++c) {
    reward[static_cast<std::size_t>(c)] = pm.at(c, 1);
    reward_after[static_cast<std::size_t>(c)] = pm.at(c, 2);
    if (c != base.start_cell && (goal < 0 || reward[c] > reward[static_cast<std::size_t>(goal)])) goal = c;
  }
  vehicle_sims::AtomicFile map(a.out + "/payout_map.csv");
  map.os() << "env,cell,ix,iy,snr,payout_bits,start,goal\n" << std::setprecision(8);
  for (int c = 0; c < g.cellCount(); ++c)
    map.os() << e << ',' << c << ',' << g.ix(c) << ',' << g.iy(c) << ',' << g.snr(c) << ',' << reward[c] << ','
             << (c == base.start_cell) << ',' << (c == goal) << '\n';
  map.commit();
  vehicle_sims::AtomicFile paths(a.out + "/paths.csv");
  paths.os() << "reward_gain,gamma,step,cell,ix,iy,path_reward_bits,converged,episodes,reached_goal\n";
  for (double gn : {2.0, 24.0})
    for (double gm : {0.1, 0.3, 0.7, 0.9}) {
      QLearningConfig qc = base.qlearning;
      qc.reward_gain = gn;
      qc.gamma = gm;
      QLearner q(qc);
      LearnerRng rng(mixSeed(1, 0x4a7));
      const QLearningResult r =
          q.learnPath(g.nx(), g.ny(), reward, base.start_cell, goal, rng, base.start_heading_rad, &reward_after);
      std::vector<int> cells{base.start_cell};
      cells.insert(cells.end(), r.path.begin(), r.path.end());
      double sum = 0.0;
      std::vector<int> seen(static_cast<std::size_t>(g.cellCount()), 0);
      for (std::size_t k = 0; k < cells.size(); ++k) {
        const auto c = static_cast<std::size_t>(cells[k]);
        if (k) sum += seen[c] ? reward_after[c] : reward[c];  // information the looks take
        seen[c] = 1;
        paths.os() << gn << ',' << gm << ',' << k << ',' << cells[k] << ',' << g.ix(cells[k]) << ',' << g.iy(cells[k])
                   << ',' << sum << ',' << r.converged << ',' << r.episodes << ',' << r.policy_reached_goal << '\n';
      }
    }
  paths.commit();
  std::cout << "wrote " << a.out << "/paths.csv, " << a.out << "/payout_map.csv\n";
}

/// --merge DIR...: a study option beside it would be silently ignored, so it is refused.
int mergeShards(const po::variables_map& vm) {
  for (const auto& [name, value] : vm)
    if (!value.defaulted() && name != "merge" && name != "out" && name != "check-args")
      throw vcli::UsageError("--" + name + ": does not apply with --merge (it joins finished shard outputs)");
  if (vm.count("check-args")) return 0;
  return merge(vm["merge"].as<std::vector<std::string>>(), vm["out"].as<std::string>());
}
}  // namespace

int main(int argc, char** argv) {
  const po::options_description desc = studyOptions();
  try {
    const po::variables_map vm = vcli::parse(argc, argv, desc);
    if (vm.count("help")) {
      std::cout << desc << "\n";
      return 0;
    }
    if (vm.count("merge")) return mergeShards(vm);
    const StudyArgs a = readArgs(vm);
    const JobList jobs(a);
    if (vm.count("check-args")) return 0;

    fs::create_directories(a.out);
    runMissions(a, jobs.jobs());
    if (a.doPaths() && a.shard_i == 0) writePathFigures(a);
    if (a.drawsPlots()) {
      const int rc = vcli::runProgram({"/usr/bin/python3", a.plot_script, a.out});
      if (rc != 0) {
        std::cerr << "search_study: plotting failed (" << a.plot_script << " exit " << rc << ")\n";
        return 2;
      }
    }
    return 0;
  } catch (const vcli::UsageError& e) {
    return vcli::usageError("search_study", e);
  } catch (const std::exception& e) {
    std::cerr << "search_study: " << e.what() << "\n";
    return 1;
  }
}
