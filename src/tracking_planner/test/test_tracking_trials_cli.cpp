// tracking_trials as a user runs it: results independent of --threads, strict numbers, and bad
// trial files (unknown trajectory, negative speed, NaN position, unknown trial id, base include
// cycles) rejected with an error naming the field, a non-zero exit and no summary written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"
#include "tracking_planner/trial_config.h"
#include "vehicle_sims/angles.h"

namespace fs = std::filesystem;

namespace {

using Result = vehicle_sims::testing::CliResult;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tracking_trials_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    repo_trials_ = tracking_planner::defaultConfigDir() + "/trials.yaml";
    // Shortened trials (400 s) so that the runs are quick.
    spit(dir_ / "short.yaml", "base: " + repo_trials_ + "\noverrides:\n  mission: {max_duration_s: 400}\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(std::vector<std::string> args) {
    args.insert(args.begin(), TRACKING_TRIALS_BIN);
    const Result r = vehicle_sims::testing::runCli(args, (dir_ / "tracking_trials").string());
    if (r.code < 0 && r.signal == 0) ADD_FAILURE() << r.err;
    return r;
  }

  /** Runs a bad invocation and checks: exit `code` (2 for a usage error, 1 for a bad file; an
   *  error, not a crash), the message names `field`, and no summary exists. */
  void expectRejected(std::vector<std::string> args, const std::string& field, int code = 1) {
    const fs::path out = dir_ / "out_bad";
    args.push_back("--out");
    args.push_back(out.string());
    const Result r = run(args);
    EXPECT_EQ(r.code, code) << r.err;
    EXPECT_NE(r.err.find(field), std::string::npos) << "stderr does not name '" << field << "': " << r.err;
    EXPECT_FALSE(fs::exists(out / "summary.csv"));
    EXPECT_TRUE(r.out.empty()) << r.out;
  }

  /** A trials file whose world is bedford_basin.yaml with `from` replaced by `to`. */
  std::string worldVariant(const std::string& from, const std::string& to) {
    std::string w = slurp(tracking_planner::defaultConfigDir() + "/bedford_basin.yaml");
    const auto p = w.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) w.replace(p, from.size(), to);
    spit(dir_ / "world.yaml", w);
    const std::string t = (dir_ / "trials_bad.yaml").string();
    spit(t,
         "world: world.yaml\ntrials:\n  - {id: 1, configuration: \"1\", trajectory: T1, environment: spherical_55,"
         " target_speed_kn: 2, uuv_speed_kn: 2}\n");
    return t;
  }

  fs::path dir_;
  std::string repo_trials_;
};

TEST_F(Cli, ResultsDoNotDependOnThreadCount) {
  const std::vector<std::string> common = {
      "--trial", "1,21",          "--solution",    "lbl,uuv,uuv-ranges,lbl-ranges", "--seeds",
      "2",       "--no-progress", "--trials-file", (dir_ / "short.yaml").string()};
  auto a1 = common, a2 = common;
  a1.insert(a1.end(), {"--threads", "1", "--out", (dir_ / "t1").string()});
  a2.insert(a2.end(), {"--threads", "2", "--out", (dir_ / "t2").string()});
  const Result r1 = run(a1), r2 = run(a2);
  ASSERT_EQ(r1.code, 0) << r1.err;
  ASSERT_EQ(r2.code, 0) << r2.err;
  for (const char* f : {"summary.csv", "stats.csv", "verdicts.csv", "runs/trial21_uuv-ranges_seed2.csv"}) {
    const std::string x = slurp(dir_ / "t1" / f), y = slurp(dir_ / "t2" / f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_EQ(x, y) << f << " differs between --threads 1 and --threads 2";
  }
  // 2 trials x 4 solutions x 2 seeds, one row each, and a verdict per trial and pair.
  const std::string s = slurp(dir_ / "t1" / "summary.csv");
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1 + 16);
  const std::string v = slurp(dir_ / "t1" / "verdicts.csv");
  EXPECT_EQ(std::count(v.begin(), v.end(), '\n'), 1 + 4);
  EXPECT_EQ(s.find("nan"), std::string::npos);
  EXPECT_EQ(s.find("inf"), std::string::npos);
}

// The range-likelihood solutions take their filter motion from --ranges-motion-model; the
// thesis's trilateration solutions never do.
TEST_F(Cli, RangesMotionModelChangesOnlyTheRangeSolutions) {
  auto runWith = [&](const std::string& name, const std::vector<std::string>& extra) {
    std::vector<std::string> a = {"--trial",
                                  "1",
                                  "--solution",
                                  "uuv,uuv-ranges",
                                  "--seeds",
                                  "1",
                                  "--no-progress",
                                  "--trials-file",
                                  (dir_ / "short.yaml").string(),
                                  "--no-runs",
                                  "--out",
                                  (dir_ / name).string()};
    a.insert(a.end(), extra.begin(), extra.end());
    const Result r = run(a);
    EXPECT_EQ(r.code, 0) << r.err;
    std::map<std::string, std::string> rows;  // solution -> the row's figures
    std::istringstream in(slurp(dir_ / name / "summary.csv"));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
      rows[line.substr(c1 + 1, c2 - c1 - 1)] = line;
    }
    return rows;
  };
  const auto cv = runWith("cv", {});
  const auto cv2 = runWith("cv2", {"--ranges-motion-model", "constant_velocity"});
  const auto ra = runWith("ra", {"--ranges-motion-model", "running_average"});
  ASSERT_EQ(cv.size(), 2U);
  ASSERT_EQ(ra.size(), 2U);
  EXPECT_EQ(cv, cv2);                     // constant_velocity is the default
  EXPECT_EQ(cv.at("uuv"), ra.at("uuv"));  // trilateration: the thesis's velocity either way
  EXPECT_NE(cv.at("uuv-ranges"), ra.at("uuv-ranges"));
  expectRejected({"--trial", "1", "--ranges-motion-model", "cv", "--trials-file", (dir_ / "short.yaml").string()},
                 "--ranges-motion-model", 2);
}

TEST_F(Cli, NumbersParseStrictly) {
  const std::string tf = (dir_ / "short.yaml").string();
  for (const char* v : {"1x", "-1", "nan", "ten", "0", "", "1e3", "+3", "99999999999999999999999"})
    expectRejected({"--trial", "1", "--seeds", v, "--trials-file", tf}, "--seeds", 2);
  for (const char* v : {"0", "-2", "2.5", "1000"})
    expectRejected({"--trial", "1", "--threads", v, "--trials-file", tf}, "--threads", 2);
  expectRejected({"--trial", "1", "--seed-base", "-1", "--trials-file", tf}, "--seed-base", 2);
  expectRejected({"--trial", "1x", "--trials-file", tf}, "--trial", 2);
  expectRejected({"--trial", "1,,2", "--trials-file", tf}, "--trial", 2);
  expectRejected({"--trial", "1", "--shard", "2/2", "--trials-file", tf}, "--shard", 2);
  expectRejected({"--trial", "1", "--solution", "uuv,sonar", "--trials-file", tf}, "--solution", 2);
  expectRejected({"--trial", "1", "--bogus", "--trials-file", tf}, "bogus", 2);
  expectRejected({"--trials-file", tf}, "--all", 2);
}

TEST_F(Cli, StrayWordsAreRefused) {
  const std::string tf = (dir_ / "short.yaml").string();
  expectRejected({"--trial", "1", "--trials-file", tf, "extra"}, "'extra'", 2);
  // "--" ends the options: what follows is a stray word, never an unchecked option
  expectRejected({"--trial", "1", "--trials-file", tf, "--", "--seeds", "1x"}, "'--seeds'", 2);
  const Result r = run({"--check-args", "--trial", "1", "--trials-file", tf, "--", "--seeds", "1x"});
  EXPECT_EQ(r.code, 2) << r.err;
}

TEST_F(Cli, NonExistentTrialId) {
  expectRejected({"--trial", "1,99", "--trials-file", (dir_ / "short.yaml").string()}, "trial 99");
}

TEST_F(Cli, UnknownTrajectory) {
  const std::string t = (dir_ / "t.yaml").string();
  spit(t, "world: " + tracking_planner::defaultConfigDir() +
              "/bedford_basin.yaml\ntrials:\n  - {id: 1, configuration: \"1\", trajectory: T9, environment: "
              "spherical_55, target_speed_kn: 2, uuv_speed_kn: 2}\n");
  expectRejected({"--all", "--trials-file", t}, "unknown trajectory 'T9'");
}

TEST_F(Cli, NegativeSpeed) {
  const std::string t = (dir_ / "t.yaml").string();
  spit(t, "world: " + tracking_planner::defaultConfigDir() +
              "/bedford_basin.yaml\ntrials:\n  - {id: 1, configuration: \"1\", trajectory: T1, environment: "
              "spherical_55, target_speed_kn: -2, uuv_speed_kn: 2}\n");
  expectRejected({"--all", "--trials-file", t}, "target_speed_kn");
  spit(t, "world: " + tracking_planner::defaultConfigDir() +
              "/bedford_basin.yaml\ntrials:\n  - {id: 1, configuration: \"1\", trajectory: T1, environment: "
              "spherical_55, target_speed_kn: 2, uuv_speed_kn: -1}\n");
  expectRejected({"--all", "--trials-file", t}, "uuv_speed_kn");
}

TEST_F(Cli, NanPositions) {
  expectRejected({"--all", "--trials-file", worldVariant("[[700, 700]", "[[.nan, 700]")}, "configurations.1[0]");
  expectRejected(
      {"--all", "--trials-file",
       worldVariant("start: [0, 1000], initial_heading_deg: 9.0", "start: [0, .inf], initial_heading_deg: 9.0")},
      "trajectories.T1.start");
  expectRejected({"--all", "--trials-file", worldVariant("noise_level_db: 55.0", "noise_level_db: .nan")},
                 "noise_level_db");
}

TEST_F(Cli, WorldDatum) {
  // the shipped world: ENU map at the Narrows, the thesis's coordinates in frame `basin`
  const tracking_planner::TrialSet set = tracking_planner::loadTrials(repo_trials_);
  EXPECT_EQ(set.datum.frame, "basin");
  EXPECT_NEAR(set.datum.latitude_deg, 44.68, 0.05);
  EXPECT_NEAR(set.datum.longitude_deg, -63.62, 0.05);
  EXPECT_NEAR(set.datum.yawInMapRad(), (90.0 - set.datum.x_bearing_deg) * vehicle_sims::kPi / 180.0, 1e-12);
  tracking_planner::WorldDatum east;
  EXPECT_NEAR(east.yawInMapRad(), 0.0, 1e-12);  // a world along east is map itself
  // bad datums: named errors, no output
  expectRejected({"--all", "--trials-file", worldVariant("latitude_deg: 44.6815", "latitude_deg: 95.0")},
                 "datum.latitude_deg");
  expectRejected({"--all", "--trials-file", worldVariant("x_bearing_deg: 330.0", "x_bearing_deg: 400.0")},
                 "datum.x_bearing_deg");
  expectRejected({"--all", "--trials-file", worldVariant("frame: basin", "frame: map")}, "datum.frame");
  expectRejected({"--all", "--trials-file", worldVariant("datum:\n", "no_datum:\n")}, "no_datum");
}

TEST_F(Cli, BaseIncludeCyclesAreErrors) {
  spit(dir_ / "a.yaml", "base: b.yaml\n");
  spit(dir_ / "b.yaml", "base: a.yaml\n");
  expectRejected({"--all", "--trials-file", (dir_ / "a.yaml").string()}, "include cycle");
  spit(dir_ / "self.yaml", "base: ./self.yaml\n");
  expectRejected({"--all", "--trials-file", (dir_ / "self.yaml").string()}, "include cycle");
  // The library call reports it too (no recursion into a stack overflow).
  EXPECT_THROW(tracking_planner::loadTrials((dir_ / "self.yaml").string()), std::invalid_argument);
}

}  // namespace
