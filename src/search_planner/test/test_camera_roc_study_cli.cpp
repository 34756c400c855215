// camera_roc_study CLI: --check-args accepts the defaults; bad values, unknown options and
// stray words are usage errors (exit 2) naming the option or word.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"

namespace {
using Result = vehicle_sims::testing::CliResult;

// Runs camera_roc_study with argv (no shell); stdout and stderr captured together.
Result run(std::vector<std::string> args) {
  args.insert(args.begin(), CAMERA_ROC_STUDY_EXE);
  return vehicle_sims::testing::runCli(args, ::testing::TempDir() + "/camera_roc_study_cli",
                                       vehicle_sims::testing::CliStreams::kMerged);
}
}  // namespace

TEST(CameraRocStudyCli, CheckArgsAndHelp) {
  EXPECT_EQ(run({"--check-args"}).code, 0);
  EXPECT_EQ(run({"--check-args", "--n", "5", "--snr-min", "1", "--snr-max", "2", "--snr-step", "0.5", "--seed", "7",
                 "--quad-decimate", "2"})
                .code,
            0);
  const Result h = run({"--help"});
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("--min-decision-margin"), std::string::npos) << h.out;
}

TEST(CameraRocStudyCli, UsageErrorsNamed) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--n", "0"}, "--n '0'"},
      {{"--n", "1x"}, "--n '1x'"},
      {{"--seed", "-1"}, "--seed '-1'"},
      {{"--snr-min", "-1"}, "--snr-min '-1'"},
      {{"--snr-max", "nan"}, "--snr-max 'nan'"},
      {{"--snr-min", "5"}, "--snr-max"},
      {{"--snr-step", "0"}, "--snr-step '0'"},
      {{"--snr-step", "0.00001"}, "10000 SNR points"},
      {{"--nu", "0"}, "--nu '0'"},
      {{"--max-hamming", "+1"}, "--max-hamming '+1'"},
      {{"--quad-sigma", "1e400"}, "--quad-sigma '1e400'"},
      {{"--bogus", "1"}, "'--bogus'"},
      {{"--n"}, "--n"},
      {{"stray"}, "'stray'"},
      {{"--", "--n", "0"}, "'--n'"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> words = {"--check-args"};
    words.insert(words.end(), c.first.begin(), c.first.end());
    const Result r = run(words);
    EXPECT_EQ(r.code, 2) << c.second << ": " << r.out;
    EXPECT_EQ(r.out.rfind("camera_roc_study: ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find(c.second), std::string::npos) << r.out;
  }
}
