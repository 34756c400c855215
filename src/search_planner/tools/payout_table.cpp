// payout_table: optimal information I*(n) and payouts pi(n) of one cell (Eqs. 4.30, 4.31), or
// the Fig. 4.5 payout-vs-visit-count family for a range of SNRs.
#include "cli_args.h"
#include "search_planner/payout.h"
#include "search_planner/roc.h"
#include "vehicle_sims/atomic_file.h"
#include "vehicle_sims/cli.h"

#include <boost/program_options.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

using namespace search_planner;
namespace po = boost::program_options;
namespace vcli = vehicle_sims::cli;
namespace fs = std::filesystem;

namespace {

po::options_description payoutOptions() {
  po::options_description desc(
      "usage: payout_table [--snr X] [--prior P] [--passes N] [--nu K] [--format csv|text]\n"
      "       payout_table --snr-range LO:HI:COUNT [--prior P] [--passes N] [--nu K] --out DIR [--no-plot]\n"
      "options");
  // values are read as text and parsed strictly (vehicle_sims/cli.h)
  auto add = desc.add_options();
  add("help,h", "this text");
  add("snr", po::value<std::string>()->default_value("3"), "linear SNR >= 0");
  add("prior", po::value<std::string>()->default_value("0.5"), "occupancy prior in [0, 1]");
  add("passes", po::value<std::string>()->default_value("10"), "number of passes n = 1..N, 1 <= N <= 64");
  add("nu", po::value<std::string>()->default_value("4"), "chi-squared degrees of freedom >= 1");
  add("format", po::value<std::string>()->default_value("csv"),
      "csv: n,istar_bits,payout_bits,pf_opt,pd_opt; text: aligned table");
  add("snr-range", po::value<std::string>(),
      "LO:HI:COUNT: COUNT cells with SNR from LO to HI (Fig. 4.5: 0.3:3:100); writes "
      "DIR/payout_vs_visits.csv and DIR/payout_vs_visits.png (python3 matplotlib)");
  add("out", po::value<std::string>(), "DIR of --snr-range");
  add("scripts-dir", po::value<std::string>()->default_value(""),
      "folder of plot_payout.py (default: next to this executable, lib/search_planner/)");
  add("no-plot", "write the CSV only");
  add("check-args", "validate every argument, then exit (0) without computing or writing anything");
  return desc;
}

/// One cell's I*(n) and payouts (Eqs. 4.30, 4.31) on stdout, as CSV or as an aligned table.
void printCell(const OperatingPointOptimizer& opt, double snr, double prior, double nu, int passes,
               const std::string& format) {
  const std::vector<OperatingPoint> ops = opt.optimiseAll(snr, prior, passes);
  const std::vector<double> pay = payoutsFromIstar(ops);
  if (format == "csv") {
    std::cout << "n,istar_bits,payout_bits,pf_opt,pd_opt\n" << std::setprecision(10);
    for (int n = 1; n <= passes; ++n)
      std::cout << n << ',' << ops[n - 1].info_bits << ',' << pay[n - 1] << ',' << ops[n - 1].p_f << ','
                << ops[n - 1].p_d << '\n';
    return;
  }
  std::cout << "SNR " << snr << ", prior " << prior << ", nu " << nu << "\n"
            << "   n   I*(n) [bit]  payout [bit]    P_F*      P_D*\n"
            << std::fixed;
  for (int n = 1; n <= passes; ++n)
    std::cout << std::setw(4) << n << std::setw(13) << std::setprecision(6) << ops[n - 1].info_bits << std::setw(14)
              << pay[n - 1] << std::setw(10) << std::setprecision(5) << ops[n - 1].p_f << std::setw(10)
              << ops[n - 1].p_d << '\n';
}

/// --snr-range LO:HI:COUNT
struct SnrRange {
  double lo = 0.0, hi = 0.0;
  int count = 1;
};
SnrRange parseRange(const std::string& range) {
  std::vector<std::string> parts;
  for (std::string::size_type start = 0;;) {
    const auto colon = range.find(':', start);
    parts.push_back(range.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() != 3) vcli::bad("snr-range", range, "expected LO:HI:COUNT");
  const double inf = std::numeric_limits<double>::infinity();
  SnrRange r;
  r.lo = vcli::parseReal("snr-range", parts[0], 0.0, inf);
  r.hi = vcli::parseReal("snr-range", parts[1], r.lo, inf);
  r.count = static_cast<int>(vcli::parseCount("snr-range", parts[2], 1, 100000));
  return r;
}

/// Fig. 4.5: DIR/payout_vs_visits.csv, one row per (cell, visit); returns the CSV's path.
std::string writeRange(const OperatingPointOptimizer& opt, const SnrRange& r, double prior, int passes,
                       const std::string& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);  // a failure shows as the CSV's error, naming the file
  std::string csv = out_dir + "/payout_vs_visits.csv";
  std::optional<vehicle_sims::AtomicFile> f;
  try {
    f.emplace(csv);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("--out: ") + e.what());
  }
  f->os() << "cell,snr,n,istar_bits,payout_bits,pf_opt,pd_opt\n" << std::setprecision(10);
  for (int c = 0; c < r.count; ++c) {
    const double s = r.count > 1 ? r.lo + (r.hi - r.lo) * c / (r.count - 1.0) : r.lo;
    const std::vector<OperatingPoint> ops = opt.optimiseAll(s, prior, passes);
    const std::vector<double> pay = payoutsFromIstar(ops);
    for (int n = 1; n <= passes; ++n)
      f->os() << c + 1 << ',' << s << ',' << n << ',' << ops[n - 1].info_bits << ',' << pay[n - 1] << ','
              << ops[n - 1].p_f << ',' << ops[n - 1].p_d << '\n';
  }
  f->commit();
  return csv;
}

/// Draws the PNG beside the CSV; false (and a message) when the plot was not written.
bool plotRange(const std::string& script, const std::string& csv, const std::string& out_dir) {
  const std::string png = out_dir + "/payout_vs_visits.png";
  std::error_code ec;
  fs::remove(png, ec);  // a stale PNG must not pass for this run's
  const int rc = vcli::runProgram({"/usr/bin/python3", script, csv, png});
  if (rc != 0 || !fs::is_regular_file(png, ec) || fs::file_size(png, ec) == 0) {
    std::cerr << "payout_table: plotting failed (" << script << " exit " << rc << "); " << png << " not written\n";
    return false;
  }
  std::cout << "wrote " << png << "\n";
  return true;
}
}  // namespace

int main(int argc, char** argv) {
  const po::options_description desc = payoutOptions();
  try {
    const po::variables_map vm = vcli::parse(argc, argv, desc);
    if (vm.count("help")) {
      std::cout << desc << "\n";
      return 0;
    }
    const double inf = std::numeric_limits<double>::infinity();
    const double snr = vcli::parseReal("snr", vm["snr"].as<std::string>(), 0.0, inf);
    const double prior = vcli::parseReal("prior", vm["prior"].as<std::string>(), 0.0, 1.0);
    const double nu = vcli::parseReal("nu", vm["nu"].as<std::string>(), 1.0, inf);
    const int passes = static_cast<int>(vcli::parseCount("passes", vm["passes"].as<std::string>(), 1, 64));
    const std::string format = vm["format"].as<std::string>();
    if (format != "csv" && format != "text") vcli::bad("format", format, "expected csv or text");
    const std::string range = vm.count("snr-range") ? vm["snr-range"].as<std::string>() : "";
    const std::string out_dir = vm.count("out") ? vm["out"].as<std::string>() : "";
    const bool plot = vm.count("no-plot") == 0, check_args = vm.count("check-args") > 0;
    const OperatingPointOptimizer opt(nu);
    for (const char* only_with_range : {"out", "no-plot", "scripts-dir"})  // never silently ignored
      if (range.empty() && vm.count(only_with_range) && !vm[only_with_range].defaulted())
        throw vcli::UsageError(std::string("--") + only_with_range +
                               ": only with --snr-range (one cell's table goes to stdout)");
    if (range.empty()) {
      if (!check_args) printCell(opt, snr, prior, nu, passes, format);
      return 0;
    }
    const SnrRange r = parseRange(range);
    if (out_dir.empty()) throw vcli::UsageError("--out: required with --snr-range");
    const std::string script = plot ? cli::findScript("plot_payout.py", vm["scripts-dir"].as<std::string>()) : "";
    if (check_args) return 0;
    const std::string csv = writeRange(opt, r, prior, passes, out_dir);
    std::cout << "wrote " << csv << "\n";
    return plot && !plotRange(script, csv, out_dir) ? 2 : 0;
  } catch (const vcli::UsageError& e) {
    return vcli::usageError("payout_table", e);
  } catch (const std::exception& e) {
    std::cerr << "payout_table: " << e.what() << "\n";
    return 1;
  }
}
