/**
 * camera_roc_study: empirical P_D / P_F of the simulated seabed camera + real AprilTag detector
 * against linear SNR, compared with the thesis ROC model (Eqs. 4.2-4.4):
 *   P_D = Q_chi2_nu( Q_chi2_nu^-1(P_F) / (SNR + 1) ),  Q = chi-squared survival function (Eq. 4.3).
 *
 * For each SNR it renders N seeded looks with a tag (target cell) and N without (empty cell),
 * runs the detector, and prints SNR, P_D, P_F (+ Wilson 95 % intervals) and the ROC model's P_D
 * at the measured P_F and at the P_F upper bound. --out DIR also writes DIR/camera_roc_study.csv.
 */
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "search_planner/camera_apriltag_detector.h"
#include "search_planner/camera_seabed_renderer.h"
#include "search_planner/roc.h"
#include "vehicle_sims/atomic_file.h"
#include "vehicle_sims/cli.h"

#include <boost/program_options.hpp>

namespace sp = search_planner;
namespace po = boost::program_options;
namespace vcli = vehicle_sims::cli;

namespace {
struct Options {
  int n = 200;
  double snr_min = 0.0;
  double snr_max = 3.0;
  double snr_step = 0.25;
  std::uint64_t seed = 1;
  double nu = 4.0;
  std::string out_dir;
  std::string dump_dir;  ///< write the first look of each class per SNR as PNG
  bool help = false;
  bool check_args = false;  ///< validate the arguments, run and write nothing
  sp::CameraConfig camera;
  sp::AprilTagDetectorConfig detector;
};

/** The options of the tool; the values are read as text and parsed strictly (vehicle_sims/cli.h). */
po::options_description optionsDescription() {
  po::options_description d("usage: camera_roc_study [options]\noptions");
  const auto text = [] { return po::value<std::string>(); };
  d.add_options()("help,h", "this text")("n", text(), "looks per class per SNR, 1..1e8 (default 200)")(
      "snr-min", text(), "first linear SNR >= 0 (default 0)")("snr-max", text(), "last linear SNR <= 1e6 (default 3)")(
      "snr-step", text(), "SNR step > 0 (default 0.25; at most 10000 SNR points)")(
      "seed", text(), "seed of the looks, 0..2^63-1 (default 1)")(
      "nu", text(), "ROC model degrees of freedom > 0 (default 4)")("out", text(),
                                                                    "also write DIR/camera_roc_study.csv")(
      "dump", text(), "write the first look of each class per SNR as PNG into DIR")(
      "tag-size-m", text(), "tag edge [m]")("altitude-m", text(), "camera altitude [m]")(
      "noise-sigma-at-snr1", text(), "noise std at SNR 1 [grey levels]")(
      "contrast-snr-half", text(), "SNR at which the contrast halves")("blur-sigma-max-px", text(),
                                                                       "blur std at SNR 0 [px]")(
      "max-hamming", text(), "bit errors the decoder may correct, 0..1000 (the detector's config bounds it)")(
      "quad-sigma", text(), "blur before segmentation [px]")("quad-decimate", text(), "segmentation decimation >= 1")(
      "min-decision-margin", text(), "smallest decision margin [grey levels]")(
      "check-args", "validate every argument, then exit (0) without running or writing anything");
  return d;
}

Options parse(int argc, char** argv, const po::options_description& desc) {
  const po::variables_map vm = vcli::parse(argc, argv, desc);
  Options o;
  o.help = vm.count("help") > 0;
  o.check_args = vm.count("check-args") > 0;
  if (o.help) return o;
  const double inf = std::numeric_limits<double>::infinity();
  const auto real = [&](const char* option, double* v, double lo = -std::numeric_limits<double>::infinity(),
                        double hi = std::numeric_limits<double>::infinity()) {
    if (vm.count(option)) *v = vcli::parseReal(option, vm[option].as<std::string>(), lo, hi);
  };
  const auto text = [&](const char* option, std::string* v) {
    if (vm.count(option)) *v = vm[option].as<std::string>();
  };
  if (vm.count("n")) o.n = static_cast<int>(vcli::parseCount("n", vm["n"].as<std::string>(), 1, 100000000));
  real("snr-min", &o.snr_min, 0.0, inf);
  real("snr-max", &o.snr_max, -inf, 1e6);
  real("snr-step", &o.snr_step);
  if (vm.count("seed"))
    o.seed = vcli::parseCount("seed", vm["seed"].as<std::string>(), 0,
                              static_cast<std::uint64_t>(std::numeric_limits<long long>::max()));
  real("nu", &o.nu);
  text("out", &o.out_dir);
  text("dump", &o.dump_dir);
  real("tag-size-m", &o.camera.tag_size_m);
  real("altitude-m", &o.camera.altitude_m);
  real("noise-sigma-at-snr1", &o.camera.noise_sigma_at_snr1);
  real("contrast-snr-half", &o.camera.contrast_snr_half);
  real("blur-sigma-max-px", &o.camera.blur_sigma_max_px);
  if (vm.count("max-hamming"))
    o.detector.max_hamming =
        static_cast<int>(vcli::parseCount("max-hamming", vm["max-hamming"].as<std::string>(), 0, 1000));
  real("quad-sigma", &o.detector.quad_sigma);
  real("quad-decimate", &o.detector.quad_decimate);
  real("min-decision-margin", &o.detector.min_decision_margin);
  // the defaults pass these checks: a failing one names an option the user gave
  if (o.snr_max < o.snr_min)
    throw vcli::UsageError("--snr-max: must be >= --snr-min (" + vcli::boundText(o.snr_min) + ")");
  if (o.snr_step <= 0.0) vcli::bad("snr-step", vm["snr-step"].as<std::string>(), "must be > 0");
  if ((o.snr_max - o.snr_min) / o.snr_step > 10000.0)
    throw vcli::UsageError("--snr-min/--snr-max/--snr-step: more than 10000 SNR points (cap)");
  if (o.nu <= 0.0) vcli::bad("nu", vm["nu"].as<std::string>(), "must be > 0");
  return o;
}

/** Wilson score 95 % interval for k successes of n. */
void wilson(int k, int n, double* lo, double* hi) {
  const double z = 1.959963984540054;
  const double p = static_cast<double>(k) / n;
  const double den = 1.0 + z * z / n;
  const double c = (p + z * z / (2.0 * n)) / den;
  const double h = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / den;
  *lo = std::max(0.0, c - h);
  *hi = std::min(1.0, c + h);
}

/** ROC model P_D at a given P_F (Eq. 4.4 with Q of Eq. 4.3), search_planner/roc.h. */
double rocPd(double p_f, double snr, double nu) { return sp::rocDetectionProbability(p_f, snr, nu); }

/** Per-look seed from (seed, SNR in milli-units, class, look): independent of N, of the SNR range and of order. */
std::mt19937_64 lookRng(std::uint64_t seed, double snr, int with_tag, int look) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(std::lround(snr * 1000.0)), static_cast<std::uint32_t>(with_tag),
                    static_cast<std::uint32_t>(look)};
  return std::mt19937_64(seq);
}
/** One SNR's measured rates (Wilson 95 % intervals) beside the ROC model's. */
struct SnrRow {
  double snr = 0.0, p_d = 0.0, d_lo = 0.0, d_hi = 0.0, p_f = 0.0, f_lo = 0.0, f_hi = 0.0, id_rate = 0.0;
  double roc = 0.0, roc_hi = 0.0;  ///< model P_D at the measured P_F and at its upper bound
  sp::SnrDegradation deg;
};

/** Renders and detects N looks with a tag and N without at `snr` (the si-th SNR). */
SnrRow measureSnr(const Options& o, const sp::SeabedRenderer& renderer, const sp::AprilTagDetector& detector,
                  std::size_t si, double snr) {
  int hits = 0, correct_id = 0, false_alarms = 0;
  const auto dump = [&](int i, const char* what, const cv::Mat& img) {
    if (i == 0 && !o.dump_dir.empty())
      cv::imwrite(o.dump_dir + "/look_snr" + std::to_string(si) + "_" + what + ".png", img);
  };
  for (int i = 0; i < o.n; ++i) {
    sp::LookSpec spec;
    spec.snr = snr;
    spec.tag_present = true;
    spec.tag_id = i % renderer.tagCount();
    auto rng = lookRng(o.seed, snr, 1, i);
    const cv::Mat img = renderer.render(spec, rng);
    const auto dets = detector.detect(img);
    dump(i, "tag", img);
    if (!dets.empty()) {
      ++hits;
      if (std::any_of(dets.begin(), dets.end(), [&](const auto& d) { return d.id == spec.tag_id; })) ++correct_id;
    }
    spec.tag_present = false;
    auto rng0 = lookRng(o.seed, snr, 0, i);
    const cv::Mat img0 = renderer.render(spec, rng0);
    dump(i, "empty", img0);
    if (detector.decide(img0)) ++false_alarms;
  }
  SnrRow r;
  r.snr = snr;
  wilson(hits, o.n, &r.d_lo, &r.d_hi);
  wilson(false_alarms, o.n, &r.f_lo, &r.f_hi);
  r.p_d = static_cast<double>(hits) / o.n;
  r.p_f = static_cast<double>(false_alarms) / o.n;
  r.id_rate = hits > 0 ? static_cast<double>(correct_id) / hits : 0.0;
  r.roc = rocPd(r.p_f, snr, o.nu);
  r.roc_hi = rocPd(r.f_hi, snr, o.nu);
  r.deg = sp::degradationForSnr(snr, o.camera);
  return r;
}

void printHeader(const Options& o) {
  std::printf(
      "# camera_roc_study: N = %d looks per class per SNR, seed %llu, nu = %.0f, image %dx%d,\n"
      "# altitude %.2f m, footprint %.2f m, %.4f m/px, tag %.2f m (%.1f px), family %s, max_hamming %d\n",
      o.n, static_cast<unsigned long long>(o.seed), o.nu, o.camera.width_px, o.camera.height_px, o.camera.altitude_m,
      o.camera.footprintWidthM(), o.camera.metresPerPixel(), o.camera.tag_size_m,
      o.camera.tag_size_m / o.camera.metresPerPixel(), o.detector.family.c_str(), o.detector.max_hamming);
  std::printf("%5s %6s %6s %6s %6s %6s %6s %6s %9s %9s %6s %6s\n", "SNR", "P_D", "PD_lo", "PD_hi", "P_F", "PF_lo",
              "PF_hi", "id_ok", "ROC_PD@PF", "ROC_PD@hi", "sigma", "contr");
}

/** Measures every SNR, printing each row as it is done; --out's CSV appears only when all are. */
void runStudy(const Options& o, const std::vector<double>& snrs, const sp::SeabedRenderer& renderer,
              const sp::AprilTagDetector& detector) {
  printHeader(o);
  std::optional<vehicle_sims::AtomicFile> csv;
  if (!o.out_dir.empty()) {
    try {
      csv.emplace(o.out_dir + "/camera_roc_study.csv");
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("--out: ") + e.what());
    }
    csv->os() << "snr,n,p_d,p_d_lo,p_d_hi,p_f,p_f_lo,p_f_hi,correct_id_rate,roc_p_d_at_p_f,roc_p_d_at_p_f_hi,"
                 "noise_sigma,contrast,blur_sigma_px\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t si = 0; si < snrs.size(); ++si) {
    const SnrRow r = measureSnr(o, renderer, detector, si, snrs[si]);
    std::printf("%5.2f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %9.4f %9.4f %6.1f %6.3f\n", r.snr, r.p_d, r.d_lo,
                r.d_hi, r.p_f, r.f_lo, r.f_hi, r.id_rate, r.roc, r.roc_hi, r.deg.noise_sigma, r.deg.contrast);
    std::fflush(stdout);
    if (csv)
      csv->os() << r.snr << ',' << o.n << ',' << r.p_d << ',' << r.d_lo << ',' << r.d_hi << ',' << r.p_f << ','
                << r.f_lo << ',' << r.f_hi << ',' << r.id_rate << ',' << r.roc << ',' << r.roc_hi << ','
                << r.deg.noise_sigma << ',' << r.deg.contrast << ',' << r.deg.blur_sigma_px << '\n';
  }
  if (csv) csv->commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("# %zu looks rendered + detected in %.1f s (%.2f ms per look)\n", snrs.size() * 2 * o.n, secs,
              1000.0 * secs / (snrs.size() * 2.0 * o.n));
  if (!o.out_dir.empty()) std::printf("# wrote %s/camera_roc_study.csv\n", o.out_dir.c_str());
}
}  // namespace

int main(int argc, char** argv) {
  const po::options_description desc = optionsDescription();
  try {
    const Options o = parse(argc, argv, desc);
    if (o.help) {
      std::cout << desc << '\n';
      return 0;
    }
    const sp::SeabedRenderer renderer(o.camera);  // both check their configs here
    const sp::AprilTagDetector detector(o.detector);
    std::vector<double> snrs;
    for (int k = 0;; ++k) {
      const double s = o.snr_min + k * o.snr_step;
      if (s > o.snr_max + 1e-9) break;
      snrs.push_back(s);
    }
    if (o.check_args) return 0;
    runStudy(o, snrs, renderer, detector);
  } catch (const vcli::UsageError& e) {
    return vcli::usageError("camera_roc_study", e);
  } catch (const std::exception& e) {
    std::cerr << "camera_roc_study: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
