// Batch runner for the chapter-5 tracking trials (no ROS master, lockstep time, seeded).
//   rosrun tracking_planner tracking_trials --all --solution lbl --seeds 5 --out /tmp/tr
// See --help.
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tracking_planner/acoustics.h"
#include "tracking_planner/policy.h"
#include "tracking_planner/tracking_mission.h"
#include "tracking_planner/trial_config.h"

using namespace tracking_planner;

namespace {

void usage() {
  std::cout <<
      "tracking_trials: run the thesis chapter-5 tracking trials in batch.\n"
      "  --trial K[,K2,..]   trial id(s) (repeatable)\n"
      "  --all               all trials of the file\n"
      "  --solution S        lbl | uuv | both (default lbl)\n"
      "  --seeds N           seeds 1..N per trial/solution (default 1)\n"
      "  --seed-base B       first seed (default 1)\n"
      "  --trials-file F     trials YAML (default <repo>/config/tracking/trials.yaml)\n"
      "  --shard i/n         run only runs with index % n == i (0-based)\n"
      "  --out DIR           output directory (default tracking_results)\n"
      "  --no-runs           do not write the per-run CSVs (summary only)\n"
      "  --no-progress       no progress bar\n"
      "  --snr-table         print the one-way SNR at 6 km per environment beside the thesis\n"
      "                      columns and exit\n"
      "  --detection-table   print SNR, P_D, P_F, P(target echo) and comm link vs range per\n"
      "                      environment and exit\n"
      "Writes DIR/runs/trial<K>_<solution>_seed<S>.csv (time, truth, estimate, error, PCRLB at\n"
      "each sample) and DIR/summary.csv (DIR/summary_shard<i>of<n>.csv when sharded).\n";
}

void mkdirs(const std::string& d) {
  std::string cur;
  std::stringstream ss(d);
  std::string part;
  if (!d.empty() && d[0] == '/') cur = "/";
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    cur += part + "/";
    ::mkdir(cur.c_str(), 0755);
  }
}

struct Run {
  const TrialSpec* trial;
  Solution solution;
  std::uint64_t seed;
};

void progress(std::size_t done, std::size_t total, double elapsed_s) {
  const int width = 40;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  const double eta = done ? elapsed_s / done * (total - done) : 0.0;
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] "
            << done << "/" << total << " runs, " << std::fixed << std::setprecision(0)
            << elapsed_s << " s elapsed, ETA " << eta << " s   " << std::flush;
  if (done == total) std::cerr << "\n";
}

std::string fmt(double v, int prec = 3) {
  if (std::isnan(v)) return "";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

int snrTable(const TrialSet& set) {
  std::map<std::string, const TrialSpec*> envs;
  for (const auto& t : set.trials) envs.emplace(t.environment_name, &t);
  std::cout << "environment,noise_level_db,spreading,thesis_one_way_snr_6km_db,ours_spherical_db,"
               "ours_cylindrical_db,ours_mixed_db,ours_configured_db,absorption_db_per_km\n";
  for (const auto& [name, t] : envs) {
    AcousticConfig a = t->base.acoustics;
    std::vector<double> v;
    for (auto s : {Spreading::kSpherical, Spreading::kCylindrical, Spreading::kMixed}) {
      AcousticConfig b = a;
      b.spreading = s;
      v.push_back(AcousticModel(b).oneWaySnrDb(6000.0));
    }
    AcousticModel m(a);
    std::cout << name << "," << fmt(a.noise_level_db, 1) << "," << toString(a.spreading) << ","
              << fmt(t->thesis.one_way_snr_6km_db, 1) << "," << fmt(v[0], 2) << "," << fmt(v[1], 2)
              << "," << fmt(v[2], 2) << "," << fmt(m.oneWaySnrDb(6000.0), 2) << ","
              << fmt(m.absorptionDbPerKm(), 3) << "\n";
  }
  return 0;
}

int detectionTable(const TrialSet& set) {
  std::map<std::string, const TrialSpec*> envs;
  for (const auto& t : set.trials) envs.emplace(t.environment_name, &t);
  std::cout << "environment,range_m,snr_broadside_db,snr_bow_db,p_d_broadside,p_f_broadside,"
               "p_target_broadside,p_target_bow,comm_snr_db,comm_up\n";
  for (const auto& [name, t] : envs) {
    const MissionConfig& c = t->base;
    AcousticChannel ch(c.acoustics, c.channel,
                       makeInformationOptimalDetectionModel(c.detection_dof, c.detection_prior));
    for (double r = 250.0; r <= 6000.0; r += 250.0) {
      const double sb = ch.acoustics().activeSnrDb(r, M_PI / 2), s0 = ch.acoustics().activeSnrDb(r, 0.0);
      const OperatingPoint op = ch.detection().operatingPoint(sb);
      std::cout << name << "," << r << "," << fmt(sb, 2) << "," << fmt(s0, 2) << "," << fmt(op.p_d)
                << "," << fmt(op.p_f) << "," << fmt(ch.targetDetectionProbability(r, M_PI / 2)) << ","
                << fmt(ch.targetDetectionProbability(r, 0.0)) << ","
                << fmt(ch.acoustics().oneWaySnrDb(r), 2) << "," << ch.commLinkUp(r) << "\n";
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> ids;
  bool all = false, show_progress = true, write_runs = true, snr_only = false, det_only = false;
  std::string solution = "lbl", trials_file = defaultConfigDir() + "/trials.yaml", out = "tracking_results";
  int seeds = 1, shard_i = 0, shard_n = 1;
  std::uint64_t seed_base = 1;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument("missing value after " + a);
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        usage();
        return 0;
      } else if (a == "--trial") {
        std::stringstream ss(next());
        std::string tok;
        while (std::getline(ss, tok, ',')) ids.push_back(std::stoi(tok));
      } else if (a == "--all") {
        all = true;
      } else if (a == "--solution") {
        solution = next();
        if (solution != "lbl" && solution != "uuv" && solution != "both")
          throw std::invalid_argument("--solution must be lbl | uuv | both, got '" + solution + "'");
      } else if (a == "--seeds") {
        seeds = std::stoi(next());
        if (seeds < 1) throw std::invalid_argument("--seeds must be >= 1");
      } else if (a == "--seed-base") {
        seed_base = std::stoull(next());
      } else if (a == "--trials-file") {
        trials_file = next();
      } else if (a == "--shard") {
        const std::string s = next();
        const auto p = s.find('/');
        if (p == std::string::npos) throw std::invalid_argument("--shard expects i/n, got '" + s + "'");
        shard_i = std::stoi(s.substr(0, p));
        shard_n = std::stoi(s.substr(p + 1));
        if (shard_n < 1 || shard_i < 0 || shard_i >= shard_n)
          throw std::invalid_argument("--shard i/n needs 0 <= i < n, got '" + s + "'");
      } else if (a == "--out") {
        out = next();
      } else if (a == "--no-progress") {
        show_progress = false;
      } else if (a == "--no-runs") {
        write_runs = false;
      } else if (a == "--snr-table") {
        snr_only = true;
      } else if (a == "--detection-table") {
        det_only = true;
      } else {
        throw std::invalid_argument("unknown argument '" + a + "' (see --help)");
      }
    }
    const TrialSet set = loadTrials(trials_file);
    if (snr_only) return snrTable(set);
    if (det_only) return detectionTable(set);
    if (!all && ids.empty()) throw std::invalid_argument("give --trial K or --all (see --help)");

    std::vector<const TrialSpec*> trials;
    if (all) {
      for (const auto& t : set.trials) trials.push_back(&t);
    } else {
      for (int id : ids) trials.push_back(&set.byId(id));
    }
    std::vector<Solution> sols;
    if (solution == "lbl" || solution == "both") sols.push_back(Solution::kLbl);
    if (solution == "uuv" || solution == "both") sols.push_back(Solution::kUuv);
    std::vector<Run> runs;
    std::size_t index = 0;
    for (const auto* t : trials)
      for (auto s : sols)
        for (int k = 0; k < seeds; ++k, ++index)
          if (static_cast<int>(index % shard_n) == shard_i) runs.push_back({t, s, seed_base + k});

    mkdirs(out);
    if (write_runs) mkdirs(out + "/runs");
    const std::string summary_path =
        out + (shard_n == 1 ? std::string("/summary.csv")
                            : "/summary_shard" + std::to_string(shard_i) + "of" + std::to_string(shard_n) + ".csv");
    std::ofstream summary(summary_path);
    if (!summary) throw std::invalid_argument("cannot write '" + summary_path + "'");
    summary << "trial,solution,seed,rmse_m,mean_error_m,pcrlb_rmse_m,rmse_over_pcrlb,final_error_m,"
               "duration_s,time_first_fix_s,pings,target_echoes,false_alarms,misses,dropped,cycles,"
               "fixes,degenerate,rejected,reinits,policy,mode,thesis_lbl_rmse_m,thesis_uuv_rmse_m,wall_s\n";
    std::map<std::pair<int, double>, std::shared_ptr<const DetectionModel>> detection_cache;
    const auto t0 = std::chrono::steady_clock::now();
    int failures = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const Run& run = runs[r];
      const auto w0 = std::chrono::steady_clock::now();
      try {
        const MissionConfig cfg = run.trial->forSolution(run.solution);
        auto& det = detection_cache[{cfg.detection_dof, cfg.detection_prior}];
        if (!det) det = makeInformationOptimalDetectionModel(cfg.detection_dof, cfg.detection_prior);
        TrackingMission mission(cfg, run.seed, makePolicy(cfg.policy, cfg), det);
        mission.run();
        const MissionSummary s = mission.summary();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        summary << s.trial << "," << s.solution << "," << s.seed << "," << fmt(s.rmse_m) << ","
                << fmt(s.mean_error_m) << "," << fmt(s.pcrlb_rmse_m) << ","
                << fmt(s.pcrlb_rmse_m > 0 ? s.rmse_m / s.pcrlb_rmse_m : NAN) << ","
                << fmt(s.final_error_m) << "," << fmt(s.duration_s, 1) << "," << fmt(s.time_first_fix_s, 1)
                << "," << s.pings << "," << s.target_echoes << "," << s.false_alarms << "," << s.misses
                << "," << s.dropped << "," << s.tracker.cycles << "," << s.tracker.fixes << ","
                << s.tracker.degenerate << "," << s.tracker.rejected << "," << s.tracker.reinits << ","
                << s.policy << "," << toString(cfg.tracker.mode) << ","
                << fmt(run.trial->thesis.lbl_rmse_m, 1) << "," << fmt(run.trial->thesis.uuv_rmse_m, 1)
                << "," << fmt(wall, 3) << "\n";
        summary.flush();
        if (write_runs) {
          const std::string path = out + "/runs/trial" + std::to_string(s.trial) + "_" + s.solution +
                                   "_seed" + std::to_string(s.seed) + ".csv";
          std::ofstream f(path);
          f << "t_s,true_x,true_y,est_x,est_y,error_m,pcrlb_m,est_speed_mps,est_heading_rad,fixes";
          for (std::size_t i = 0; i < cfg.sensor_positions.size(); ++i)
            f << ",s" << i + 1 << "_x,s" << i + 1 << "_y";
          f << "\n" << std::fixed << std::setprecision(3);
          for (const auto& x : mission.samples()) {
            f << x.t_s << "," << x.truth.x() << "," << x.truth.y() << "," << x.estimate.x() << ","
              << x.estimate.y() << "," << x.error_m << "," << x.pcrlb_m << "," << x.est_speed_mps
              << "," << x.est_heading_rad << "," << x.fixes;
            for (const auto& p : x.sensors) f << "," << p.x() << "," << p.y();
            f << "\n";
          }
        }
      } catch (const std::exception& e) {
        ++failures;
        std::cerr << "\ntrial " << run.trial->id << " " << toString(run.solution) << " seed "
                  << run.seed << " failed: " << e.what() << "\n";
      }
      if (show_progress)
        progress(r + 1, runs.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::cerr << "wrote " << summary_path << " (" << runs.size() - failures << " runs";
    if (failures) std::cerr << ", " << failures << " FAILED";
    std::cerr << ")\n";
    return failures ? 2 : 0;
  } catch (const std::exception& e) {
    std::cerr << "tracking_trials: " << e.what() << "\n";
    return 1;
  }
}
