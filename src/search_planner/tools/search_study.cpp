// search_study: seeded batch search missions (thesis ch. 4.4) on a thread pool.
//   compare:     3 planners x 4 environments (Figs. 4.16 / 4.17 a, d analogues)
//   sensitivity: Q-learning reward gain 1.5-27 and gamma 0.1-0.9 at gains 6, 24 in SNR 3
//                (Tables 4.3-4.5)
//   paths:       Q-learning paths on the random SNR map, gains 2 / 24, gamma 0.1/0.3/0.7/0.9
//                (Figs. 4.10 / 4.11)
#include "cli_args.h"
#include "search_planner/study.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <sys/stat.h>
#include <thread>

#ifndef SEARCH_PLANNER_SCRIPTS_DIR
#define SEARCH_PLANNER_SCRIPTS_DIR ""
#endif

using namespace search_planner;

namespace
{
void usage(std::ostream& os)
{
  os << "usage: search_study [--study compare|sensitivity|paths|all] [--out DIR] [--seeds N]\n"
        "                    [--env NAME|FILE] [--planner NAME] [--reward-gain X] [--gamma X]\n"
        "                    [--shard i/n] [--threads N] [--config FILE] [--no-plots]\n"
        "  --study     which study (default all)\n"
        "  --out DIR   output directory (default ./search_study): runs.csv, timeseries.csv,\n"
        "              paths.csv, payout_map.csv and PNG plots (scripts/plot_study.py)\n"
        "  --seeds N   missions per configuration (default 100), seeds 0..N-1\n"
        "  --env       restrict compare to one environment (snr3, snr1, gradient, zoned,\n"
        "              random[:SEED], *.yaml, *.csv); sensitivity uses it instead of snr3\n"
        "  --planner   restrict compare to one planner (qlearning, greedy, boustrophedon)\n"
        "  --reward-gain / --gamma  compare: Q-learning values (default 6 / 0.5);\n"
        "              sensitivity: restrict the sweep to this value\n"
        "  --shard i/n run jobs with index % n == i (0 <= i < n); only shard 0 writes CSV headers,\n"
        "              so shard CSVs concatenate (cat) into one table\n"
        "  --threads N worker threads (default: all cores)\n"
        "  --config F  mission YAML overlaid on the defaults (config/search/search_defaults.yaml)\n";
}

void progressBar(std::size_t done, std::size_t total)
{
  const int width = 40;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done << "/"
            << total << std::flush;
  if (done == total)
    std::cerr << "\n";
}
}  // namespace

int main(int argc, char** argv)
{
  std::string study = "all", out = "search_study", env, planner, config_file, shard;
  int seeds = 100;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  double gain = -1.0, gamma = -1.0;
  bool plots = true;
  try
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if (a == "--study")
        study = cli::needValue(i, argc, argv);
      else if (a == "--out")
        out = cli::needValue(i, argc, argv);
      else if (a == "--seeds")
        seeds = static_cast<int>(cli::parseInt(a, cli::needValue(i, argc, argv), 1, 1000000));
      else if (a == "--env")
        env = cli::needValue(i, argc, argv);
      else if (a == "--planner")
        planner = cli::needValue(i, argc, argv);
      else if (a == "--reward-gain")
        gain = cli::parseDouble(a, cli::needValue(i, argc, argv));
      else if (a == "--gamma")
        gamma = cli::parseDouble(a, cli::needValue(i, argc, argv));
      else if (a == "--shard")
        shard = cli::needValue(i, argc, argv);
      else if (a == "--threads")
        threads = static_cast<int>(cli::parseInt(a, cli::needValue(i, argc, argv), 1, 1024));
      else if (a == "--config")
        config_file = cli::needValue(i, argc, argv);
      else if (a == "--no-plots")
        plots = false;
      else if (a == "--help" || a == "-h")
      {
        usage(std::cout);
        return 0;
      }
      else
        throw std::invalid_argument(a + ": unknown flag");
    }
    if (study != "compare" && study != "sensitivity" && study != "paths" && study != "all")
      throw std::invalid_argument("--study: must be compare, sensitivity, paths or all, got '" + study + "'");
    if (!planner.empty() && planner != "qlearning" && planner != "greedy" && planner != "boustrophedon")
      throw std::invalid_argument("--planner: unknown '" + planner + "'");
    if (gain != -1.0 && !(gain > 0.0))
      throw std::invalid_argument("--reward-gain: must be > 0");
    if (gamma != -1.0 && !(gamma >= 0.0 && gamma < 1.0))
      throw std::invalid_argument("--gamma: must be in [0, 1)");
    int shard_i = 0, shard_n = 1;
    if (!shard.empty())
    {
      const auto slash = shard.find('/');
      if (slash == std::string::npos)
        throw std::invalid_argument("--shard: expected i/n, got '" + shard + "'");
      shard_n = static_cast<int>(cli::parseInt("--shard", shard.substr(slash + 1), 1, 100000));
      shard_i = static_cast<int>(cli::parseInt("--shard", shard.substr(0, slash), 0, shard_n - 1));
    }
    const MissionConfig base = config_file.empty() ? MissionConfig() : loadMissionConfig(config_file);
    if (!env.empty())
    {
      try
      {
        makeSearchGrid(env, base.grid);  // fail early naming a bad --env
      }
      catch (const std::exception& e)
      {
        throw std::invalid_argument(std::string("--env: ") + e.what());
      }
    }

    // ---- jobs
    std::vector<StudyJob> jobs;
    const bool do_compare = study == "compare" || study == "all";
    const bool do_sens = study == "sensitivity" || study == "all";
    const bool do_paths = study == "paths" || study == "all";
    auto addSeeds = [&](StudyJob j) {
      for (int s = 0; s < seeds; ++s)
      {
        j.seed = static_cast<std::uint64_t>(s);
        jobs.push_back(j);
      }
    };
    if (do_compare)
    {
      const std::vector<std::string> envs = env.empty() ? std::vector<std::string>{"snr3", "gradient", "snr1", "zoned"}
                                                        : std::vector<std::string>{env};
      const std::vector<std::string> planners = planner.empty()
                                                    ? std::vector<std::string>{"qlearning", "greedy", "boustrophedon"}
                                                    : std::vector<std::string>{planner};
      for (const auto& e : envs)
        for (const auto& p : planners)
          addSeeds({"compare", e, p, gain > 0 ? gain : 6.0, gamma >= 0 ? gamma : 0.5, 0});
    }
    if (do_sens)
    {
      const std::string e = env.empty() ? "snr3" : env;
      std::vector<double> gains = {1.5, 3, 6, 9, 12, 15, 18, 21, 24, 27};
      std::vector<double> gammas = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
      if (gain > 0)
        gains = {gain};
      if (gamma >= 0)
        gammas = {gamma};
      for (double g : gains)
        addSeeds({"sensitivity_gain", e, "qlearning", g, gamma >= 0 ? gamma : 0.5, 0});
      for (double g6 : {6.0, 24.0})
        if (gain <= 0 || gain == g6)
          for (double gm : gammas)
            addSeeds({g6 == 6.0 ? "sensitivity_gamma6" : "sensitivity_gamma24", e, "qlearning", g6, gm, 0});
    }
    std::vector<StudyJob> mine;
    for (std::size_t i = 0; i < jobs.size(); ++i)
      if (static_cast<int>(i % static_cast<std::size_t>(shard_n)) == shard_i)
        mine.push_back(jobs[i]);

    ::mkdir(out.c_str(), 0755);
    const bool header = shard_i == 0;
    if (!mine.empty())
    {
      std::cerr << "search_study: " << mine.size() << " missions on " << threads << " threads\n";
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<StudyResult> res = runStudy(mine, base, threads, progressBar);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << "search_study: " << mine.size() << " missions in " << std::fixed << std::setprecision(1) << wall
                << " s wall\n";
      std::ofstream runs(out + "/runs.csv");
      std::ofstream ts(out + "/timeseries.csv");
      if (!runs || !ts)
        throw std::invalid_argument("--out: cannot write into " + out);
      if (header)
      {
        runs << "study,env,planner,seed,reward_gain,gamma,info_bits,expected_bits,cell_visits,energy,"
                "energy_budget,distance_m,time_s,time_norm,correct_rate,hits,false_alarms,misses,targets,goals,"
                "episodes,unconverged_goals,looping_policies\n";
        ts << "study,env,planner,seed,reward_gain,gamma,t_norm,info_bits\n";
      }
      runs << std::setprecision(8);
      ts << std::setprecision(6);
      const int points = 61;
      const double t_max = 1.5;
      for (const auto& r : res)
      {
        const auto& m = r.metrics;
        const auto& j = r.job;
        runs << j.study << ',' << j.env << ',' << j.planner << ',' << j.seed << ',' << j.reward_gain << ','
             << j.gamma << ',' << m.info_bits << ',' << m.expected_bits << ',' << m.cell_visits << ',' << m.energy
             << ',' << m.energy_budget << ',' << m.distance_m << ',' << m.time_s << ','
             << m.time_s / r.boustrophedon_time_s << ',' << m.correct_rate << ',' << m.hits << ',' << m.false_alarms
             << ',' << m.misses << ',' << m.targets << ',' << m.goals << ',' << m.episodes << ','
             << m.unconverged_goals << ',' << m.looping_policies << '\n';
        if (j.study == "compare")
        {
          const auto curve = infoAtNormalisedTimes(r, points, t_max);
          for (int p = 0; p < points; ++p)
            ts << j.study << ',' << j.env << ',' << j.planner << ',' << j.seed << ',' << j.reward_gain << ','
               << j.gamma << ',' << t_max * p / (points - 1) << ',' << curve[static_cast<std::size_t>(p)] << '\n';
        }
      }
      std::cout << "wrote " << out << "/runs.csv, " << out << "/timeseries.csv\n";
    }
    if (do_paths && shard_i == 0)
    {
      // Figs. 4.10 / 4.11: first Q-learning path on the random map from the start cell.
      // Map seed 13: its highest-payout cell is far from the start, as in Fig. 4.10.
      const std::string e = env.empty() ? "random:13" : env;
      const SearchGrid g = makeSearchGrid(e, base.grid);
      const PayoutTable table(base.payout);
      const PayoutMatrix pm(g, std::vector<double>(static_cast<std::size_t>(g.cellCount()), base.target_prior), table);
      std::vector<double> reward(static_cast<std::size_t>(g.cellCount()));
      int goal = -1;
      for (int c = 0; c < g.cellCount(); ++c)
      {
        reward[static_cast<std::size_t>(c)] = pm.at(c, 1);
        if (c != base.start_cell && (goal < 0 || reward[c] > reward[static_cast<std::size_t>(goal)]))
          goal = c;
      }
      std::ofstream map(out + "/payout_map.csv");
      map << "env,cell,ix,iy,snr,payout_bits,start,goal\n" << std::setprecision(8);
      for (int c = 0; c < g.cellCount(); ++c)
        map << e << ',' << c << ',' << g.ix(c) << ',' << g.iy(c) << ',' << g.snr(c) << ',' << reward[c] << ','
            << (c == base.start_cell) << ',' << (c == goal) << '\n';
      std::ofstream paths(out + "/paths.csv");
      paths << "reward_gain,gamma,step,cell,ix,iy,path_reward_bits,converged,episodes\n";
      for (double gn : {2.0, 24.0})
        for (double gm : {0.1, 0.3, 0.7, 0.9})
        {
          QLearningConfig qc = base.qlearning;
          qc.reward_gain = gn;
          qc.gamma = gm;
          QLearner q(qc);
          std::mt19937_64 rng(mixSeed(1, 0x4a7));
          const QLearningResult r = q.learnPath(g.nx(), g.ny(), reward, base.start_cell, goal, rng);
          std::vector<int> cells{base.start_cell};
          cells.insert(cells.end(), r.path.begin(), r.path.end());
          double sum = 0.0;
          for (std::size_t k = 0; k < cells.size(); ++k)
          {
            if (k)
              sum += reward[static_cast<std::size_t>(cells[k])];
            paths << gn << ',' << gm << ',' << k << ',' << cells[k] << ',' << g.ix(cells[k]) << ',' << g.iy(cells[k])
                  << ',' << sum << ',' << r.converged << ',' << r.episodes << '\n';
          }
        }
      std::cout << "wrote " << out << "/paths.csv, " << out << "/payout_map.csv\n";
    }
    if (plots && shard_n == 1)
    {
      std::string script = std::string(SEARCH_PLANNER_SCRIPTS_DIR) + "/plot_study.py";
      if (const char* envp = std::getenv("SEARCH_PLANNER_SCRIPTS"))
        script = std::string(envp) + "/plot_study.py";
      const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out + "'";
      if (std::system(cmd.c_str()) != 0)
      {
        std::cerr << "search_study: plotting failed (" << cmd << ")\n";
        return 2;
      }
    }
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "search_study: " << e.what() << "\n";
    usage(std::cerr);
    return 1;
  }
}
