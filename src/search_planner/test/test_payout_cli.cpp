// payout_table CLI: output format and rejection of bad flags (non-zero exit, flag named).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"

namespace {
using Result = vehicle_sims::testing::CliResult;

// Runs payout_table with the whitespace-separated words of `args` (no shell); stdout and
// stderr captured together.
Result run(const std::string& args) {
  std::vector<std::string> words{PAYOUT_TABLE_EXE};
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  return vehicle_sims::testing::runCli(words, ::testing::TempDir() + "/payout_cli",
                                       vehicle_sims::testing::CliStreams::kMerged);
}
}  // namespace

TEST(PayoutTableCli, CsvFormat) {
  const Result r = run("--snr 3 --prior 0.5 --passes 3 --nu 4 --format csv");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.rfind("n,istar_bits,payout_bits,pf_opt,pd_opt\n", 0), 0u) << r.out;
  double istar[3] = {0, 0, 0}, pf1 = 0;
  int n = 0;
  const char* p = r.out.c_str() + r.out.find('\n') + 1;
  for (int row = 0; row < 3; ++row) {
    double pay, pd;
    ASSERT_EQ(std::sscanf(p, "%d,%lf,%lf,%lf,%lf", &n, &istar[row], &pay, row == 0 ? &pf1 : &pay, &pd), 5) << p;
    EXPECT_EQ(n, row + 1);
    p = std::strchr(p, '\n') + 1;
  }
  EXPECT_NEAR(istar[0], 0.3428, 5e-5);
  EXPECT_NEAR(istar[1], 0.5562, 5e-5);
  EXPECT_NEAR(istar[2], 0.6917, 5e-5);
  EXPECT_NEAR(pf1, 0.0709, 5e-4);
  int lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 4);
}

TEST(PayoutTableCli, CheckArgsAndHelp) {
  EXPECT_EQ(run("--check-args --snr 2 --passes 4").code, 0);
  EXPECT_EQ(run("--check-args --snr-range 0.3:3:5 --out /nonexistent --no-plot").code, 0);
  const Result h = run("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("--snr-range"), std::string::npos) << h.out;
}

TEST(PayoutTableCli, BadFlagsNamed) {
  const std::pair<const char*, const char*> cases[] = {
      {"--snr -1", "--snr"},
      {"--prior 1.5", "--prior"},
      {"--prior -0.1", "--prior"},
      {"--nu 0.5", "--nu"},
      {"--passes 0", "--passes"},
      {"--snr 3x", "--snr"},
      {"--passes two", "--passes"},
      {"--format xml", "--format"},
      {"--snr-range 0.3:3 --out /tmp", "--snr-range"},
      {"--bogus 1", "--bogus"},
      {"--snr", "--snr"},
      {"--passes +3", "--passes"},
      {"--snr nan", "--snr"},
      {"stray", "'stray'"},
      {"--snr 3 -- --snr 3x", "'--snr'"},
      {"--snr-range 0.3:3:1x --out /tmp", "--snr-range"},
      {"--snr 3 --out /tmp/x", "--out: only with --snr-range"},  // never silently ignored
      {"--no-plot", "--no-plot: only with --snr-range"}};
  for (const auto& c : cases) {
    const Result r = run(c.first);
    EXPECT_EQ(r.code, 2) << c.first << " -> " << r.out;  // a usage error
    EXPECT_NE(r.out.find(c.second), std::string::npos) << c.first << " -> " << r.out;
  }
}
