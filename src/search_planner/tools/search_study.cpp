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

/// A CSV written to NAME.tmp and renamed into place by commit(): never a partial file.
class AtomicCsv {
 public:
  explicit AtomicCsv(const std::string& path) : path_(path), tmp_(path + ".tmp"), out_(tmp_) {
    if (!out_) throw std::invalid_argument("--out: cannot write " + tmp_);
  }
  ~AtomicCsv() {
    if (!committed_) {
      out_.close();
      std::remove(tmp_.c_str());
    }
  }
  std::ostream& os() { return out_; }
  void commit() {
    out_.close();
    if (!out_ || std::rename(tmp_.c_str(), path_.c_str()) != 0)
      throw std::invalid_argument("--out: cannot write " + path_);
    committed_ = true;
  }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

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

/// --merge: concatenates the shard directories' CSVs in job order.
int merge(const std::vector<std::string>& dirs, const std::string& out) {
  fs::create_directories(out);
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
    if (!any) {
      if (name == std::string("runs.csv")) throw std::invalid_argument("--merge: no runs.csv in the given directories");
      continue;
    }
    AtomicCsv csv(out + "/" + name);
    csv.os() << header << '\n';
    for (const auto& kv : rows) csv.os() << kv.second << '\n';
    csv.commit();
    std::cout << "wrote " << out << "/" << name << " (" << rows.size() << " rows)\n";
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  po::options_description desc(
      "usage: search_study [options]\n"
      "  seeded batch search missions; writes DIR/runs.csv (+ timeseries.csv, paths.csv,\n"
      "  payout_map.csv) and PNG plots (scripts/plot_study.py)");
  // Values are read as text and parsed strictly (vehicle_sims/cli.h): '1x', 'nan', '-1' for a
  // count are errors naming the option.
  desc.add_options()("help,h", "this text")("study", po::value<std::string>()->default_value("all"),
                                            "compare|sensitivity|paths|sweep|all (all = the first three)")(
      "out", po::value<std::string>()->default_value("search_study"), "output directory")(
      "seeds", po::value<std::string>()->default_value("100"), "missions per configuration, seeds 0..N-1")(
      "env", po::value<std::string>(),
      "compare/sensitivity/paths: this environment only (snr3, snr1, gradient, "
      "zoned, random[:SEED], stripes, checker, *.yaml, *.csv)")("planner", po::value<std::string>(),
                                                                "compare: this planner only")(
      "reward-gain", po::value<std::string>(),
      "Q-learning reward gain > 0 (compare default 6; sensitivity: only this)")(
      "gamma", po::value<std::string>(), "Q-learning gamma in [0, 1) (compare default 0.5; sensitivity: only this)")(
      "turn-costs", po::value<std::string>()->default_value("0,5,10,15,20,30"),
      "sweep: turn costs [m/rad], comma list")("neighbours", po::value<std::string>()->default_value("4,8"),
                                               "sweep: action sets, comma list of 4/8")(
      "maps", po::value<std::string>()->default_value("snr3,snr1,gradient,zoned,random,stripes,checker"),
      "sweep: maps, comma list; 'random' = a new random:SEED map per seed")(
      "planners", po::value<std::string>()->default_value("qlearning,qlearning_energy,greedy,boustrophedon"),
      "sweep/compare: planners, comma list")("shard", po::value<std::string>(),
                                             "i/n: run jobs with index % n == i; join with --merge")(
      "merge", po::value<std::vector<std::string>>()->multitoken(), "DIR...: join shard outputs into --out")(
      "threads", po::value<std::string>(), "worker threads, 1-256 (default: all cores)")(
      "config", po::value<std::string>(), "mission YAML overlaid on the defaults")("no-plots", "skip the PNG plots")(
      "scripts-dir", po::value<std::string>()->default_value(""),
      "folder of plot_study.py (default: next to this executable, lib/search_planner/)")(
      "check-args",
      "validate every argument and the files it names, then exit (0) without running or writing anything");
  try {
    const po::variables_map vm = vcli::parse(argc, argv, desc);
    if (vm.count("help")) {
      std::cout << desc << "\n";
      return 0;
    }
    const std::string out = vm["out"].as<std::string>();
    const bool check_args = vm.count("check-args") > 0;
    if (vm.count("merge")) {
      // a study option beside --merge would be silently ignored: refuse it, naming it
      for (const auto& [name, value] : vm)
        if (!value.defaulted() && name != "merge" && name != "out" && name != "check-args")
          throw vcli::UsageError("--" + name + ": does not apply with --merge (it joins finished shard outputs)");
      return check_args ? 0 : merge(vm["merge"].as<std::vector<std::string>>(), out);
    }
    const std::string study = vm["study"].as<std::string>();
    const int seeds = static_cast<int>(vcli::parseCount("seeds", vm["seeds"].as<std::string>(), 1, 1000000));
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (vm.count("threads"))
      threads = static_cast<int>(vcli::parseCount("threads", vm["threads"].as<std::string>(), 1, 256));
    const std::string env = vm.count("env") ? vm["env"].as<std::string>() : "";
    const std::string planner = vm.count("planner") ? vm["planner"].as<std::string>() : "";
    const bool has_gain = vm.count("reward-gain") > 0, has_gamma = vm.count("gamma") > 0;
    const double gain = has_gain ? vcli::parseReal("reward-gain", vm["reward-gain"].as<std::string>()) : 6.0;
    const double gamma = has_gamma ? vcli::parseReal("gamma", vm["gamma"].as<std::string>()) : 0.5;
    const bool plots = vm.count("no-plots") == 0;
    if (study != "compare" && study != "sensitivity" && study != "paths" && study != "sweep" && study != "all")
      vcli::bad("study", study, "expected compare, sensitivity, paths, sweep or all");
    const auto& names = plannerNames();
    auto checkPlanner = [&](const std::string& flag, const std::string& p) {
      if (std::find(names.begin(), names.end(), p) == names.end()) vcli::bad(flag, p, "unknown planner");
    };
    if (!planner.empty()) checkPlanner("--planner", planner);
    // the defaults pass these checks: a failing one names a value the user gave
    if (!(gain > 0.0)) vcli::bad("reward-gain", vm["reward-gain"].as<std::string>(), "must be > 0");
    if (!(gamma >= 0.0 && gamma < 1.0)) vcli::bad("gamma", vm["gamma"].as<std::string>(), "must be in [0, 1)");
    std::vector<std::string> planners = vcli::splitList("planners", vm["planners"].as<std::string>());
    for (const auto& p : planners) checkPlanner("--planners", p);
    std::vector<double> turn_costs;
    for (const auto& t : vcli::splitList("turn-costs", vm["turn-costs"].as<std::string>()))
      turn_costs.push_back(vcli::parseReal("turn-costs", t, 0.0, 1e6));  // [m/rad]
    std::vector<int> neighbours;
    for (const auto& t : vcli::splitList("neighbours", vm["neighbours"].as<std::string>())) {
      neighbours.push_back(static_cast<int>(vcli::parseCount("neighbours", t, 4, 8)));
      if (neighbours.back() != 4 && neighbours.back() != 8) vcli::bad("neighbours", t, "must be 4 or 8");
    }
    const std::vector<std::string> maps = vcli::splitList("maps", vm["maps"].as<std::string>());
    int shard_i = 0, shard_n = 1;
    if (vm.count("shard")) {
      const std::string shard = vm["shard"].as<std::string>();
      const auto slash = shard.find('/');
      if (slash == std::string::npos) vcli::bad("shard", shard, "expected i/n");
      shard_n = static_cast<int>(vcli::parseCount("shard", shard.substr(slash + 1), 1, 100000));
      shard_i = static_cast<int>(vcli::parseCount("shard", shard.substr(0, slash), 0, shard_n - 1));
    }
    // found before the study runs: a missing script fails fast, not after hours of missions
    const std::string plot_script = plots && shard_n == 1 && study != "sweep"
                                        ? cli::findScript("plot_study.py", vm["scripts-dir"].as<std::string>())
                                        : "";
    const MissionConfig base = vm.count("config") ? loadMissionConfig(vm["config"].as<std::string>()) : MissionConfig();
    auto checkEnv = [&](const std::string& flag, const std::string& e) {
      try {
        makeSearchGrid(e, base.grid);  // fail early naming a bad map
      } catch (const std::exception& ex) {
        throw std::invalid_argument(flag + ": " + ex.what());
      }
    };
    if (!env.empty()) checkEnv("--env", env);

    // ---- jobs
    std::vector<StudyJob> jobs;
    const bool do_compare = study == "compare" || study == "all";
    const bool do_sens = study == "sensitivity" || study == "all";
    const bool do_paths = study == "paths" || study == "all";
    auto addSeeds = [&](StudyJob j) {
      for (int s = 0; s < seeds; ++s) {
        j.seed = static_cast<std::uint64_t>(s);
        jobs.push_back(j);
        if (jobs.size() > kMaxMissions)
          throw vcli::UsageError("more than " + std::to_string(kMaxMissions) +
                                 " missions (cap kMaxMissions): use fewer --seeds or values");
      }
    };
    if (do_compare) {
      const std::vector<std::string> envs =
          env.empty() ? std::vector<std::string>{"snr3", "gradient", "snr1", "zoned"} : std::vector<std::string>{env};
      const std::vector<std::string> ps = planner.empty() ? planners : std::vector<std::string>{planner};
      for (const auto& e : envs)
        for (const auto& p : ps) addSeeds({"compare", e, p, gain, gamma, 0});
    }
    if (do_sens) {
      const std::string e = env.empty() ? "snr3" : env;
      std::vector<double> gains = {1.5, 3, 6, 9, 12, 15, 18, 21, 24, 27};
      std::vector<double> gammas = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
      if (has_gain) gains = {gain};
      if (has_gamma) gammas = {gamma};
      for (double g : gains) addSeeds({"sensitivity_gain", e, "qlearning", g, gamma, 0});
      for (double g6 : {6.0, 24.0})
        if (!has_gain || gain == g6)
          for (double gm : gammas)
            addSeeds({g6 == 6.0 ? "sensitivity_gamma6" : "sensitivity_gamma24", e, "qlearning", g6, gm, 0});
    }
    if (study == "sweep") {
      for (const auto& m : maps)
        if (m != "random") checkEnv("--maps", m);
      for (const auto& m : maps)
        for (int nb : neighbours)
          for (double tc : turn_costs)
            for (int s = 0; s < seeds; ++s)
              for (const auto& p : planners) {
                StudyJob j{"sweep", m == "random" ? "random:" + std::to_string(1000 + s) : m,
                           p,       gain,
                           gamma,   static_cast<std::uint64_t>(s)};
                j.turn_cost_m_per_rad = tc;
                j.neighbours = nb;
                jobs.push_back(j);
                if (jobs.size() > kMaxMissions)
                  throw vcli::UsageError("more than " + std::to_string(kMaxMissions) +
                                         " missions (cap kMaxMissions): use fewer --seeds or values");
              }
    }
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < jobs.size(); ++i)
      if (static_cast<int>(i % static_cast<std::size_t>(shard_n)) == shard_i) mine.push_back(i);
    std::vector<StudyJob> my_jobs;
    for (std::size_t i : mine) my_jobs.push_back(jobs[i]);
    if (check_args) return 0;

    fs::create_directories(out);
    if (!my_jobs.empty()) {
      std::cerr << "search_study: " << my_jobs.size() << " missions on " << threads << " threads\n";
      const auto t0 = std::chrono::steady_clock::now();
      int started = 0;
      const std::vector<StudyResult> res = runStudy(my_jobs, base, threads, progressBar, &started);
      if (started < threads)
        std::cerr << "search_study: only " << started << " of " << threads << " worker threads could start; ran on "
                  << std::max(started, 1) << (started == 0 ? " (the main thread)" : "") << "\n";
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << "search_study: " << my_jobs.size() << " missions in " << std::fixed << std::setprecision(1) << wall
                << " s wall\n";
      AtomicCsv runs(out + "/runs.csv");
      AtomicCsv ts(out + "/timeseries.csv");
      runs.os() << kRunsHeader << std::setprecision(8);
      ts.os() << kTsHeader << std::setprecision(6);
      const int points = 61;
      const double t_max = 1.5;
      for (std::size_t k = 0; k < res.size(); ++k) {
        const auto& r = res[k];
        const auto& m = r.metrics;
        const auto& j = r.job;
        const MissionConfig c = jobConfig(j, base, base.grid);
        if (!(r.boustrophedon_time_s > 0.0))
          throw std::runtime_error("env " + j.env +
                                   ": the boustrophedon reference takes no time (time_norm undefined)");
        runs.os() << mine[k] << ',' << j.study << ',' << j.env << ',' << j.planner << ',' << j.seed << ','
                  << j.reward_gain << ',' << j.gamma << ',' << c.energy.turn_cost_m_per_rad << ','
                  << (c.qlearning.eight_connected ? 8 : 4) << ',' << finite(m.info_bits, "info_bits") << ','
                  << finite(m.expected_bits, "expected_bits") << ',' << m.cell_visits << ','
                  << finite(m.energy, "energy") << ',' << finite(m.energy_budget, "energy_budget") << ','
                  << finite(m.distance_m, "distance_m") << ',' << finite(m.time_s, "time_s") << ','
                  << finite(m.time_s / r.boustrophedon_time_s, "time_norm") << ','
                  << finite(m.correct_rate, "correct_rate") << ',' << m.hits << ',' << m.false_alarms << ',' << m.misses
                  << ',' << m.targets << ',' << m.goals << ',' << m.episodes << ',' << m.unconverged_goals << ','
                  << m.looping_policies << ',' << m.q_plans_flown << '\n';
        if (j.study == "compare") {
          const auto curve = infoAtNormalisedTimes(r, points, t_max);
          for (int p = 0; p < points; ++p)
            ts.os() << mine[k] << ',' << j.study << ',' << j.env << ',' << j.planner << ',' << j.seed << ','
                    << j.reward_gain << ',' << j.gamma << ',' << t_max * p / (points - 1) << ','
                    << finite(curve[static_cast<std::size_t>(p)], "info_bits") << '\n';
        }
      }
      runs.commit();
      ts.commit();
      AtomicCsv w(out + "/wall.csv");  // the study's wall time, for the results page
      w.os() << "study,missions,threads,wall_s\n"
             << study << ',' << my_jobs.size() << ',' << std::max(started, 1) << ',' << std::fixed
             << std::setprecision(1) << wall << '\n';
      w.commit();
      std::cout << "wrote " << out << "/runs.csv, " << out << "/timeseries.csv\n";
    }
    if (do_paths && shard_i == 0) {
      // Figs. 4.10 / 4.11: first Q-learning path on the random map from the start cell.
      // Map seed 13: its highest-payout cell is far from the start, as in Fig. 4.10.
      const std::string e = env.empty() ? "random:13" : env;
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
      AtomicCsv map(out + "/payout_map.csv");
      map.os() << "env,cell,ix,iy,snr,payout_bits,start,goal\n" << std::setprecision(8);
      for (int c = 0; c < g.cellCount(); ++c)
        map.os() << e << ',' << c << ',' << g.ix(c) << ',' << g.iy(c) << ',' << g.snr(c) << ',' << reward[c] << ','
                 << (c == base.start_cell) << ',' << (c == goal) << '\n';
      map.commit();
      AtomicCsv paths(out + "/paths.csv");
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
            paths.os() << gn << ',' << gm << ',' << k << ',' << cells[k] << ',' << g.ix(cells[k]) << ','
                       << g.iy(cells[k]) << ',' << sum << ',' << r.converged << ',' << r.episodes << ','
                       << r.policy_reached_goal << '\n';
          }
        }
      paths.commit();
      std::cout << "wrote " << out << "/paths.csv, " << out << "/payout_map.csv\n";
    }
    if (plots && shard_n == 1 && study != "sweep") {
      const std::string& script = plot_script;
      const int rc = vcli::runProgram({"/usr/bin/python3", script, out});
      if (rc != 0) {
        std::cerr << "search_study: plotting failed (" << script << " exit " << rc << ")\n";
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
