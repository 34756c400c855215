// survey_study CLI: strict argument parsing, bad configs rejected with a named value and a
// non-zero exit (never an abort), and results independent of --threads.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"

namespace fs = std::filesystem;

namespace {

struct StudyRun {
  int status = -1;  ///< exit status; -1: killed by a signal
  std::string err;
};

/** argv-style process call, stderr captured to a file. */
StudyRun runStudy(const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<std::string> argv{SURVEY_STUDY_BIN};
  argv.insert(argv.end(), args.begin(), args.end());
  const vehicle_sims::testing::CliResult r = vehicle_sims::testing::runCli(
      argv, (dir / "survey_study").string(), vehicle_sims::testing::CliStreams::kErrorOnly);
  return StudyRun{r.code, r.err};
}

class SurveyStudyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("survey_study_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    cfg_ = dir_ / "config";
    fs::copy(MROBOT_CONFIG_DIR, cfg_, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /** Replace `from` by `to` in a copied config file. */
  void edit(const std::string& file, const std::string& from, const std::string& to) {
    std::ifstream in(cfg_ / file);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string s = ss.str();
    const auto p = s.find(from);
    ASSERT_NE(p, std::string::npos) << from << " not in " << file;
    s.replace(p, from.size(), to);
    std::ofstream(cfg_ / file) << s;
  }
  StudyRun study(std::vector<std::string> extra) {
    std::vector<std::string> a{
        "--config", cfg_.string(), "--out", (dir_ / "out").string(), "--scenarios", "tank", "--modes",
        "none",     "--seeds",     "1"};
    a.insert(a.end(), extra.begin(), extra.end());
    return runStudy(a, dir_);
  }
  fs::path dir_, cfg_;
};

}  // namespace

TEST_F(SurveyStudyCli, StrictNumbers) {
  for (const char* bad : {"4294967297", "1x", "-1", "nan", "", "0", "+3", " 2"}) {
    const StudyRun r = study({"--seeds", bad});
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--seeds"), std::string::npos) << r.err;
  }
  for (const char* bad : {"0", "65", "two"}) {
    const StudyRun r = study({"--threads", bad});
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
  }
  EXPECT_EQ(study({"--modes", "teleport"}).status, 2);
  EXPECT_EQ(study({"--scenarios", ","}).status, 2);
  EXPECT_EQ(study({"--bogus"}).status, 2);
  EXPECT_EQ(study({"--scenarios", "tank,"}).status, 2);
}

TEST_F(SurveyStudyCli, StrayWordsRefused) {
  // a word of no option, and one after "--" (which ends the options), are usage errors naming it
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{{{"extra"}, "'extra'"},
                                                                            {{"--", "--seeds", "1x"}, "'--seeds'"}};
  for (const auto& [extra, named] : cases) {
    const StudyRun r = study(extra);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "runs.csv"));
  }
}

TEST_F(SurveyStudyCli, BadConfigsNamedNotAborted) {
  struct Case {
    std::string file, from, to, expect;
  };
  const std::vector<Case> cases{
      {"tank_uuv.yaml", "cruise_speed_mps: 0.3", "cruise_speed_mps: .nan", "uuv.cruise_speed_mps"},
      {"tank_uuv.yaml", "cruise_speed_mps: 0.3", "cruise_speed_mps: 0.0", "uuv.cruise_speed_mps"},
      {"tank_uuv.yaml", "cruise_speed_mps: 0.3", "cruise_speed_mps: -1.0", "uuv.cruise_speed_mps"},
      {"tank_usv.yaml",
       "initial_pose: {x:", "initial_pose: {x: .nan, xx:", "tank_usv.yaml: initial_pose.x: expected a finite number"},
      {"mission.yaml", "width_px: 640", "width_px: 100000", "100000x"},
  };
  for (const auto& c : cases) {
    SetUp();
    edit(c.file, c.from, c.to);
    const StudyRun r = study({});
    EXPECT_GT(r.status, 0) << c.to << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.to << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "runs.csv"));
  }
  SetUp();
  std::ofstream(cfg_ / "mission.yaml", std::ios::trunc).close();
  const StudyRun r = study({});
  EXPECT_GT(r.status, 0);
  EXPECT_NE(r.err.find("empty"), std::string::npos) << r.err;
}

TEST_F(SurveyStudyCli, ResultsIndependentOfThreads) {
  auto csv = [&](const std::string& threads) {
    const StudyRun r = runStudy({"--config", cfg_.string(), "--out", (dir_ / threads).string(), "--scenarios", "tank",
                                 "--modes", "adaptive,station,none", "--seeds", "2", "--threads", threads},
                                dir_);
    EXPECT_EQ(r.status, 0) << r.err;
    std::ifstream f(dir_ / threads / "runs.csv");
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  const std::string one = csv("1"), two = csv("2");
  EXPECT_GT(std::count(one.begin(), one.end(), '\n'), 6);  // header + 6 runs
  EXPECT_EQ(one, two);
}
