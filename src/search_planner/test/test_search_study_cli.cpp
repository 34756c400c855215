// search_study CLI: strict values, named errors, no partial output, no shell on paths.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "cli_run.h"

namespace {
using Result = vehicle_sims::testing::CliResult;

// Runs search_study with argv (no shell); stdout and stderr captured together.
Result run(std::vector<std::string> args) {
  args.insert(args.begin(), SEARCH_STUDY_EXE);
  return vehicle_sims::testing::runCli(args, ::testing::TempDir() + "/search_study_cli",
                                       vehicle_sims::testing::CliStreams::kMerged);
}

bool exists(const std::string& p) {
  struct stat s;
  return ::stat(p.c_str(), &s) == 0;
}
/** The whole file as a string ("" when it cannot be read). */
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/** `common` followed by `extra`: one shard's or the full run's command line. */
std::vector<std::string> with(std::vector<std::string> common, const std::vector<std::string>& extra) {
  common.insert(common.end(), extra.begin(), extra.end());
  return common;
}

}  // namespace

TEST(SearchStudyCli, BadValuesAreNamedErrors) {
  const std::string out = ::testing::TempDir() + "/ss_bad";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--reward-gain", "-1"}, "--reward-gain"},
      {{"--gamma", "-1"}, "--gamma"},
      {{"--gamma", "nan"}, "--gamma"},
      {{"--seeds", "1x"}, "--seeds"},
      {{"--seeds", "-1"}, "--seeds"},
      {{"--threads", "400"}, "--threads"},
      {{"--planners", ""}, "--planners"},
      {{"--study", "sweep", "--maps", "snr3,,zoned"}, "--maps"},
      {{"--study", "sweep", "--turn-costs", "5,x"}, "--turn-costs"},
      {{"--study", "sweep", "--neighbours", "6"}, "--neighbours"},
      {{"--planner", "astar"}, "--planner"},
      {{"--bogus"}, "bogus"},
      {{"--study", "everything"}, "--study"},
      {{"--shard", "2/2"}, "--shard"},
      {{"stray"}, "'stray'"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = c.first;
    args.insert(args.end(), {"--out", out, "--no-plots", "--seeds", "1"});
    if (c.second == "--seeds") args.resize(args.size() - 2);  // keep the bad --seeds value the case gives
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << c.second << ": " << r.out;  // a usage error
    EXPECT_NE(r.out.find(c.second), std::string::npos) << r.out;
    EXPECT_FALSE(exists(out + "/runs.csv")) << c.second;
  }
}

TEST(SearchStudyCli, StrayWordsAndWordsAfterDoubleDashAreRefused) {
  // boost's parse_command_line drops positional words silently: each of these once exited 0
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"foo"}, "'foo'"},
      {{"--", "--seeds", "1x"}, "'--seeds'"},
      {{"--seeds", "1", "--", "--no-plots"}, "'--no-plots'"},
      // the fuzzer's reproducer (one argv word each)
      {{"\x98\xdc-@@", "t\x05Jn", "--", "2-th@-n", "eeds", "1x40", "--sr", "--seeds", "12-th@-n", "40", "--sr",
        "--seeds", "1x"},
       "unexpected word"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> words = {"--check-args", "--no-plots"};
    words.insert(words.end(), c.first.begin(), c.first.end());
    const Result r = run(words);
    EXPECT_EQ(r.code, 2) << c.second << ": " << r.out;
    EXPECT_NE(r.out.find(c.second), std::string::npos) << r.out;
  }
  EXPECT_EQ(run({"--check-args", "--no-plots", "--seeds", "1"}).code, 0);
}

TEST(SearchStudyCli, BadMapFileNamesFileRowColumnAndLeavesNoRunsCsv) {
  const std::string dir = ::testing::TempDir();
  const std::string map = dir + "/ss_ragged.csv";
  std::ofstream(map) << "1,2,3\n1,2\n";
  const Result r = run({"--study", "compare", "--env", map, "--seeds", "1", "--out", dir + "/ss_map", "--no-plots"});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("ss_ragged.csv: row 2, column 3"), std::string::npos) << r.out;
  EXPECT_FALSE(exists(dir + "/ss_map/runs.csv"));
  const std::string one = dir + "/ss_one.csv";
  std::ofstream(one) << "3\n";
  const Result r1 = run({"--study", "compare", "--env", one, "--seeds", "1", "--out", dir + "/ss_one", "--no-plots"});
  EXPECT_NE(r1.code, 0);
  EXPECT_NE(r1.out.find("at least 2 cells"), std::string::npos) << r1.out;
}

TEST(SearchStudyCli, PathIsNeverShellParsed) {
  // A quote-and-semicolon path is one directory name; nothing it spells runs.
  const std::string dir = ::testing::TempDir();
  const std::string marker = dir + "/PWNED";
  std::remove(marker.c_str());
  const std::string out = dir + "/x';touch " + marker + ";echo '";
  const Result r = run({"--study", "compare", "--env", "snr3", "--planner", "greedy", "--seeds", "1", "--out", out});
  EXPECT_FALSE(exists(marker)) << r.out;
  EXPECT_TRUE(exists(out + "/runs.csv")) << r.out;
}

TEST(SearchStudyCli, MergeCarriesThePathFiguresOfShardZero) {
  // paths.csv and payout_map.csv are written once per study (by shard 0): the merged directory
  // holds the same files as one unsharded run
  const std::string dir = ::testing::TempDir();
  const std::vector<std::string> common = {"--study", "paths", "--seeds", "1", "--no-plots", "--threads", "1"};
  ASSERT_EQ(run(with(common, {"--out", dir + "/sp_full"})).code, 0);
  ASSERT_EQ(run(with(common, {"--out", dir + "/sp_s0", "--shard", "0/2"})).code, 0);
  ASSERT_EQ(run(with(common, {"--out", dir + "/sp_s1", "--shard", "1/2"})).code, 0);
  const Result m = run({"--merge", dir + "/sp_s1", dir + "/sp_s0", "--out", dir + "/sp_merged"});
  ASSERT_EQ(m.code, 0) << m.out;
  for (const std::string f : {"paths.csv", "payout_map.csv"}) {
    const std::string full = slurp(dir + "/sp_full/" + f);
    EXPECT_FALSE(full.empty()) << f;
    EXPECT_EQ(slurp(dir + "/sp_merged/" + f), full) << f;
  }
  // the same figure twice (two shard-0 outputs) is refused, named
  const Result twice = run({"--merge", dir + "/sp_s0", dir + "/sp_full", "--out", dir + "/sp_twice"});
  EXPECT_NE(twice.code, 0) << twice.out;
  EXPECT_NE(twice.out.find("paths.csv in more than one directory"), std::string::npos) << twice.out;
}

TEST(SearchStudyCli, ShardsMergeToTheUnshardedTable) {
  const std::string dir = ::testing::TempDir();
  const std::vector<std::string> common = {"--study", "compare",    "--env",     "snr3", "--seeds",
                                           "2",       "--no-plots", "--threads", "1"};
  ASSERT_EQ(run(with(common, {"--out", dir + "/ss_full"})).code, 0);
  ASSERT_EQ(run(with(common, {"--out", dir + "/ss_s0", "--shard", "0/2"})).code, 0);
  ASSERT_EQ(run(with(common, {"--out", dir + "/ss_s1", "--shard", "1/2"})).code, 0);
  // a study option beside --merge would be ignored: it is refused, named
  const Result bad = run({"--merge", dir + "/ss_s1", dir + "/ss_s0", "--out", dir + "/ss_bad", "--reward-gain", "-1"});
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--reward-gain: does not apply with --merge"), std::string::npos) << bad.out;
  const Result m = run({"--merge", dir + "/ss_s1", dir + "/ss_s0", "--out", dir + "/ss_merged"});
  ASSERT_EQ(m.code, 0) << m.out;
  const std::string full = slurp(dir + "/ss_full/runs.csv");
  EXPECT_FALSE(full.empty());
  EXPECT_EQ(slurp(dir + "/ss_merged/runs.csv"), full);
}
