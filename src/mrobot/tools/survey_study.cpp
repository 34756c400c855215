// survey_study: batch study of the survey mission (no ROS, lockstep sim time, seeded).
// Quantifies the UUV's true position error over the survey with the adaptive CNA
// (Algorithm 1, ellipse and EKF error models) against no CNA (dead reckoning only), a USV
// holding station and a fixed circling pattern, and reports mission durations per target.
//
//   survey_study [--config DIR] [--out DIR] [--seeds N] [--targets barge,usv,planing_craft]
//                [--modes adaptive,adaptive_ekf,station,circle,none] [--md FILE]
// Writes DIR/survey_study.csv (one row per run) and a markdown report (mean +- std) to
// FILE (default DIR/survey_study.md). docs/results/survey.md is produced by
//   survey_study --seeds 10 --out results/survey_study --md docs/results/survey.md
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "mrobot/cna_model_comparison.h"
#include "mrobot/survey_batch.h"
#include "mrobot/survey_config.h"

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ',')) if (!x.empty()) out.push_back(x);
  return out;
}

struct Stat {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? NAN : s / v.size();
  }
  double sd() const {
    if (v.size() < 2) return 0.0;
    const double m = mean();
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / (v.size() - 1));
  }
  std::string str(int prec) const {
    std::ostringstream os;
    os << std::fixed << std::setprecision(prec) << mean() << " ± " << sd();
    return os.str();
  }
};

void usage() {
  std::cerr << "usage: survey_study [--config DIR] [--out DIR] [--seeds N] [--targets a,b] [--modes a,b]\n"
               "  modes: adaptive (Alg. 1, ellipse model), adaptive_ekf, station, circle, none\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string config = MROBOT_CONFIG_DIR, out = "results/survey_study", md_path;
  std::string cmdline = "survey_study";
  for (int i = 1; i < argc; ++i) cmdline += std::string(" ") + argv[i];
  int seeds = 10;
  std::vector<std::string> targets{"barge", "usv", "planing_craft"};
  std::vector<std::string> modes{"adaptive", "adaptive_ekf", "station", "circle", "none"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) { usage(); std::exit(2); }
      return argv[++i];
    };
    if (a == "--config") config = next();
    else if (a == "--out") out = next();
    else if (a == "--seeds") seeds = std::atoi(next().c_str());
    else if (a == "--targets") targets = split(next());
    else if (a == "--modes") modes = split(next());
    else if (a == "--md") md_path = next();
    else if (a == "-h" || a == "--help") { usage(); return 0; }
    else { std::cerr << "survey_study: unknown argument '" << a << "'\n"; usage(); return 2; }
  }
  if (seeds < 1) { std::cerr << "survey_study: --seeds must be >= 1\n"; return 2; }
  ::mkdir(out.c_str(), 0755);
  std::ofstream csv(out + "/survey_study.csv");
  if (!csv) { std::cerr << "survey_study: cannot write " << out << "/survey_study.csv\n"; return 1; }
  csv << "target,mode,seed,complete,mission_s,uav_survey_s,uuv_survey_s,uuv_err_rms_m,uuv_err_max_m,"
         "uuv_err_final_m,range_fixes,usv_min_standoff_m,usv_max_ship_m,footprint_error_m\n";
  struct Row { Stat mission, uav, uuv, rms, max, fin, fixes, standoff, fp; int complete = 0, n = 0; };
  std::map<std::pair<std::string, std::string>, Row> rows;
  std::map<std::string, std::string> notes;
  for (const auto& t : targets) {
    for (const auto& mode : modes) {
      for (int s = 0; s < seeds; ++s) {
        mrobot::BatchConfig cfg;
        try {
          cfg = mrobot::loadBatchConfig(config, t);
          if (mode == "adaptive_ekf") {
            cfg.mission.usv_mode = mrobot::UsvMode::kAdaptive;
            cfg.mission.cna.error_model = "ekf";
          } else {
            cfg.mission.usv_mode = mrobot::usvModeFromString(mode);
          }
        } catch (const std::exception& e) {
          std::cerr << "survey_study: " << t << "/" << mode << ": " << e.what() << "\n";
          return 1;
        }
        cfg.seed = 1000 + static_cast<std::uint64_t>(s);
        const mrobot::BatchResult r = mrobot::runSurveyBatch(cfg);
        csv << t << "," << mode << "," << cfg.seed << "," << r.complete << "," << r.t_complete_s << "," << r.uav_survey_s
            << "," << r.uuv_survey_s << "," << r.uuv_err_rms_m << "," << r.uuv_err_max_m << "," << r.uuv_err_final_m << ","
            << r.range_fixes << "," << r.usv_min_standoff_m << "," << r.usv_max_ship_m << "," << r.footprint_error_m << "\n";
        Row& row = rows[{t, mode}];
        ++row.n;
        if (r.complete) ++row.complete;
        row.mission.add(r.t_complete_s);
        row.uav.add(r.uav_survey_s);
        row.uuv.add(r.uuv_survey_s);
        row.rms.add(r.uuv_err_rms_m);
        row.max.add(r.uuv_err_max_m);
        row.fin.add(r.uuv_err_final_m);
        row.fixes.add(r.range_fixes);
        row.standoff.add(r.usv_min_standoff_m);
        row.fp.add(r.footprint_error_m);
        std::cerr << t << " " << mode << " seed " << cfg.seed << ": " << r.final_state << " in " << r.t_complete_s
                  << " s, UUV error rms " << r.uuv_err_rms_m << " m\n";
      }
    }
  }
  if (md_path.empty()) md_path = out + "/survey_study.md";
  std::ofstream md(md_path);
  if (!md) { std::cerr << "survey_study: cannot write " << md_path << "\n"; return 1; }
  md << "# Survey mission study (thesis ch. 3 future work: the value of the adaptive CNA)\n\n"
        "Generated by `" << cmdline << "` (mrobot/tools/survey_study.cpp; configs " << config << ").\n"
        "Lockstep, ROS-free: the same `SurveyMission` engine as `mrobot_node`, the vehicle_sims kinematic models "
        "(UUV dead reckoning 3 % of distance travelled), the simulated nadir camera + OpenCV footprint, and the "
        "CNA ranging (true USV->UUV slant range + seeded Gaussian noise every 10 s when within acoustic range).\n\n"
        "USV modes: `adaptive` = Algorithm 1 with the ellipse error model (Eqs. 2-4); `adaptive_ekf` = Algorithm 1 "
        "with the covariance model; `station` = USV holds its start position and ranges; `circle` = fixed circle "
        "about the target (config `circle.radius_m`) and ranges; `none` = USV holds, no ranging (dead reckoning "
        "only). Durations are sim time from mission start; UAV/UUV survey = footprint accepted -> last survey "
        "waypoint acquired.\n\n";
  md << "| target | USV mode | complete | mission [s] | UAV survey [s] | UUV survey [s] | UUV err RMS [m] | "
        "UUV err max [m] | UUV err final [m] | range fixes | USV min stand-off [m] | footprint err [m] |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : targets)
    for (const auto& mode : modes) {
      const Row& r = rows[{t, mode}];
      md << "| " << t << " | " << mode << " | " << r.complete << "/" << r.n << " | " << r.mission.str(0) << " | "
         << r.uav.str(0) << " | " << r.uuv.str(0) << " | " << r.rms.str(3) << " | " << r.max.str(3) << " | "
         << r.fin.str(3) << " | " << r.fixes.str(1) << " | " << r.standoff.str(2) << " | " << r.fp.str(3) << " |\n";
    }
  md << "\n" << seeds << " seeds per row (mean ± sample std). UUV error = |true - dead-reckoning estimate| (horizontal), "
        "sampled every step from footprint acceptance to the end of the UUV's boustrophedon.\n";
  // Ellipse (Eqs. 2-4) vs covariance (EKF) error model: rank the heading options of random
  // situations with each target's CNA parameters.
  md << "\n| target | scenarios | same heading chosen | mean regret [m^2] | max regret [m^2] | "
        "mean option cost spread (EKF) [m^2] | mean rel. cost difference |\n|---|---|---|---|---|---|---|\n";
  for (const auto& t : targets) {
    const mrobot::BatchConfig cfg = mrobot::loadBatchConfig(config, t);
    const mrobot::ModelComparison mc = mrobot::compareErrorModels(cfg.mission.cna, 2000, 7);
    md << "| " << t << " | " << mc.scenarios << " | " << std::fixed << std::setprecision(1) << 100.0 * mc.agreement
       << " % | " << std::setprecision(4) << mc.mean_regret_m2 << " | " << mc.max_regret_m2 << " | "
       << mc.mean_cost_spread_ekf << " | " << std::setprecision(3) << mc.mean_rel_diff << " |\n";
  }
  md << "\nRegret: EKF-evaluated error cost (trace P after the step) of the ellipse model's choice minus the "
        "EKF's best option; the two models get the same prior (the ellipse model keeps only its "
        "radial/tangential variances about the bearing).\n";
  md << "\nThesis Fig. 3.8 (Gazebo, for orientation only; different vehicles and scale): target scan times "
        "3/3/6/10 min (UAV) and 9/9/22/91 min (UUV) for its four simulated surveys.\n";
  std::cout << "survey_study: wrote " << out << "/survey_study.csv and " << md_path << "\n";
  return 0;
}
