#include "search_planner/payout.h"

#include "search_planner/information.h"
#include "search_planner/roc.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include "vehicle_sims/angles.h"

namespace search_planner {
namespace {
constexpr int kScanPoints = 40;

struct Objective {
  double snr;
  double prior;
  int n;
  double nu;
  double scale = 1.0;
};

double evalThreshold(double x, const Objective& o) {
  const RocPoint r = rocFromThreshold(x, o.snr, o.nu);
  return multiPassInformationCount(r.p_d, r.p_f, o.prior, o.n);
}

double nloptObjective(unsigned /*n*/, const double* x, double* /*grad*/, void* data) {
  const Objective* o = static_cast<const Objective*>(data);
  return o->scale * evalThreshold(x[0], *o);
}

void checkPasses(int n, const char* name) {
  if (n < 1 || n > 64) {
    std::ostringstream os;
    os << name << " = " << n << ": pass count must be in [1, 64]";
    throw std::invalid_argument(os.str());
  }
}
}  // namespace

OperatingPointOptimizer::OperatingPointOptimizer(double nu) : nu_(nu) {
  checkNu(nu, "nu");
  const double lo = std::log(1e-12), hi = std::log(1.0 - 1e-9);
  scan_pf_.resize(kScanPoints);
  scan_threshold_.resize(kScanPoints);
  for (int i = 0; i < kScanPoints; ++i) {
    // i = 0 is the largest P_F (smallest threshold); thresholds increase with i.
    const double pf = std::exp(hi + (lo - hi) * i / (kScanPoints - 1));
    scan_pf_[i] = pf;
    scan_threshold_[i] = chiSquaredQInverse(pf, nu_);
  }
}

OperatingPoint OperatingPointOptimizer::polish(double snr, double prior, int n, const double* scan_pd) const {
  const Objective obj{snr, prior, n, nu_};
  int best = 0;
  double best_val = -1.0;
  for (int i = 0; i < kScanPoints; ++i) {
    const double v = multiPassInformationCount(scan_pd[i], scan_pf_[i], prior, n);
    if (v > best_val) {
      best_val = v;
      best = i;
    }
  }
  OperatingPoint op;
  op.threshold = scan_threshold_[best];
  op.p_f = scan_pf_[best];
  op.p_d = scan_pd[best];
  op.info_bits = best_val;
  if (best_val <= 0.0) return op;  // SNR 0 or a certain prior: no information at any operating point
  const double lb = scan_threshold_[std::max(0, best - 1)];
  const double ub = scan_threshold_[std::min(kScanPoints - 1, best + 1)];
  // The objective is scaled to O(1) (I* can be ~1e-3 bit at low SNR, where unscaled tolerances
  // end in NLopt round-off failures). BOBYQA first; COBYLA if BOBYQA reports a failure.
  Objective scaled = obj;
  scaled.scale = 1.0 / best_val;
  for (const nlopt::algorithm alg : {nlopt::LN_BOBYQA, nlopt::LN_COBYLA}) {
    try {
      nlopt::opt opt(alg, 1);
      opt.set_lower_bounds(std::vector<double>{lb});
      opt.set_upper_bounds(std::vector<double>{ub});
      opt.set_max_objective(nloptObjective, &scaled);
      opt.set_xtol_rel(1e-8);
      opt.set_maxeval(200);
      opt.set_initial_step(std::vector<double>{0.25 * (ub - lb)});
      std::vector<double> x{op.threshold};
      double f = 1.0;
      opt.optimize(x, f);
      const double v = evalThreshold(x[0], obj);
      if (v > op.info_bits) {
        const RocPoint r = rocFromThreshold(x[0], snr, nu_);
        op.threshold = x[0];
        op.p_f = r.p_f;
        op.p_d = r.p_d;
        op.info_bits = v;
      }
      break;
    } catch (const std::exception&) {
      // round-off limited: try the next algorithm; the scan optimum is the floor
    }
  }
  return op;
}

OperatingPoint OperatingPointOptimizer::optimise(double snr, double prior, int n) const {
  checkSnr(snr, "snr");
  checkProbability(prior, "prior");
  checkPasses(n, "passes");
  double scan_pd[kScanPoints];
  for (int i = 0; i < kScanPoints; ++i) scan_pd[i] = chiSquaredQ(scan_threshold_[i] / (snr + 1.0), nu_);
  return polish(snr, prior, n, scan_pd);
}

std::vector<OperatingPoint> OperatingPointOptimizer::optimiseAll(double snr, double prior, int max_passes) const {
  checkSnr(snr, "snr");
  checkProbability(prior, "prior");
  checkPasses(max_passes, "passes");
  double scan_pd[kScanPoints];
  for (int i = 0; i < kScanPoints; ++i) scan_pd[i] = chiSquaredQ(scan_threshold_[i] / (snr + 1.0), nu_);
  std::vector<OperatingPoint> out;
  out.reserve(static_cast<std::size_t>(max_passes));
  for (int n = 1; n <= max_passes; ++n) out.push_back(polish(snr, prior, n, scan_pd));
  return out;
}

std::vector<double> payoutsFromIstar(const std::vector<OperatingPoint>& istar) {
  std::vector<double> p(istar.size());
  double prev = 0.0;
  for (std::size_t i = 0; i < istar.size(); ++i) {
    p[i] = istar[i].info_bits - prev;  // Eq. 4.31
    prev = istar[i].info_bits;
  }
  return p;
}

std::vector<double> exactPayouts(double snr, double prior, int max_passes, double nu) {
  return payoutsFromIstar(OperatingPointOptimizer(nu).optimiseAll(snr, prior, max_passes));
}

// ---------------------------------------------------------------------------------------------
PayoutTable::PayoutTable(const PayoutTableConfig& config) : config_(config), optimizer_(config.nu) {
  if (config_.max_passes < 1 || config_.max_passes > 64)
    throw std::invalid_argument("max_passes = " + std::to_string(config_.max_passes) + ": must be in [1, 64]");
  if (!(config_.snr_max > 0.0) || !std::isfinite(config_.snr_max))
    throw std::invalid_argument("snr_max: must be finite and > 0");
  if (!(config_.snr_step > 0.0) || config_.snr_step > 1.0) throw std::invalid_argument("snr_step: must be in (0, 1]");
  if (config_.prior_nodes < 3 || config_.prior_nodes > 100000)
    throw std::invalid_argument("prior_nodes: must be in [3, 100000]");
  snr_nodes_ = static_cast<int>(std::ceil(std::log1p(config_.snr_max) / config_.snr_step)) + 1;
  rows_.reset(new Row[static_cast<std::size_t>(snr_nodes_)]);
  prior_node_.resize(static_cast<std::size_t>(config_.prior_nodes));
  for (int j = 0; j < config_.prior_nodes; ++j) {
    const double t = static_cast<double>(j) / (config_.prior_nodes - 1);
    prior_node_[j] = 0.5 * (1.0 - std::cos(vehicle_sims::kPi * t));
  }
  prior_node_.front() = 0.0;
  prior_node_.back() = 1.0;
}

const double* PayoutTable::row(int i) const {
  Row& r = rows_[static_cast<std::size_t>(i)];
  if (r.ready.load(std::memory_order_acquire)) return r.istar.data();
  std::call_once(r.once, [&] {
    const int N = config_.max_passes;
    const double snr = std::expm1(i * config_.snr_step);
    r.istar.assign(static_cast<std::size_t>(config_.prior_nodes) * N, 0.0);
    double scan_pd[kScanPoints];
    for (int s = 0; s < kScanPoints; ++s)
      scan_pd[s] = chiSquaredQ(optimizer_.scan_threshold_[s] / (snr + 1.0), config_.nu);
    for (int j = 1; j + 1 < config_.prior_nodes; ++j) {
      double prev = 0.0;
      for (int n = 1; n <= N; ++n) {
        double v = optimizer_.polish(snr, prior_node_[j], n, scan_pd).info_bits;
        v = std::max(v, prev);  // I* is non-decreasing in n; guard against optimiser round-off
        r.istar[static_cast<std::size_t>(j * N + n - 1)] = v;
        prev = v;
      }
    }
    r.ready.store(true, std::memory_order_release);
  });
  return r.istar.data();
}

void PayoutTable::locate(double snr, double prior, int& i0, double& wu, int& j0, double& wt) const {
  checkSnr(snr, "snr");
  checkProbability(prior, "prior");
  double u = std::log1p(std::min(snr, config_.snr_max)) / config_.snr_step;
  i0 = std::min(static_cast<int>(u), snr_nodes_ - 2);
  wu = u - i0;
  const double t = std::acos(std::clamp(1.0 - 2.0 * prior, -1.0, 1.0)) / vehicle_sims::kPi * (config_.prior_nodes - 1);
  j0 = std::min(static_cast<int>(t), config_.prior_nodes - 2);
  wt = t - j0;
}

void PayoutTable::istar(double snr, double prior, double* out) const {
  int i0, j0;
  double wu, wt;
  locate(snr, prior, i0, wu, j0, wt);
  const std::ptrdiff_t N = config_.max_passes;  // an index stride: products of it are pointer offsets
  const double* a = row(i0);
  const double* b = row(i0 + 1);
  const double w00 = (1 - wu) * (1 - wt), w01 = (1 - wu) * wt, w10 = wu * (1 - wt), w11 = wu * wt;
  const double* a0 = a + j0 * N;
  const double* a1 = a0 + N;
  const double* b0 = b + j0 * N;
  const double* b1 = b0 + N;
  for (int n = 0; n < N; ++n) out[n] = w00 * a0[n] + w01 * a1[n] + w10 * b0[n] + w11 * b1[n];
}

void PayoutTable::payouts(double snr, double prior, double* out) const {
  istar(snr, prior, out);
  for (int n = config_.max_passes - 1; n >= 1; --n) out[n] = std::max(0.0, out[n] - out[n - 1]);  // Eq. 4.31
}

double PayoutTable::payout(double snr, double prior, int k) const {
  if (k < 1) throw std::invalid_argument("k = " + std::to_string(k) + ": look number must be >= 1");
  if (k > config_.max_passes) return 0.0;
  double buf[64];
  payouts(snr, prior, buf);
  return buf[k - 1];
}

double PayoutTable::singlePassPayout(double snr, double prior) const {
  int i0, j0;
  double wu, wt;
  locate(snr, prior, i0, wu, j0, wt);
  const std::ptrdiff_t N = config_.max_passes;  // an index stride: products of it are pointer offsets
  const double* a = row(i0);
  const double* b = row(i0 + 1);
  return (1 - wu) * ((1 - wt) * a[j0 * N] + wt * a[(j0 + 1) * N]) + wu * ((1 - wt) * b[j0 * N] + wt * b[(j0 + 1) * N]);
}

void PayoutTable::singlePassPayoutMap(const std::vector<double>& snr, const std::vector<double>& prior,
                                      std::vector<double>& out) const {
  if (snr.size() != prior.size()) throw std::invalid_argument("prior: map size must equal the snr map size");
  const std::size_t n = snr.size();
  // Validation in one branch-free pass; on a bad element the per-element checks name the first.
  unsigned ok = 1u;  // unsigned, not bool: a bitwise and of comparisons, no short-circuit branch
  for (std::size_t i = 0; i < n; ++i)
    ok &= static_cast<unsigned>(snr[i] >= 0.0) & static_cast<unsigned>(snr[i] <= std::numeric_limits<double>::max()) &
          static_cast<unsigned>(prior[i] >= 0.0) & static_cast<unsigned>(prior[i] <= 1.0);
  if (ok == 0u)
    for (std::size_t i = 0; i < n; ++i) {
      checkSnr(snr[i], "snr");
      checkProbability(prior[i], "prior");
    }
  out.resize(n);
  if (n == 0) return;
  // The same arithmetic as singlePassPayout() (bit-identical values), in two passes: the SNR
  // coordinate of every cell first (so the rows the map needs are looked up once, not twice
  // per cell), then the prior coordinate and the bilinear interpolation.
  const double snr_max = config_.snr_max, step = config_.snr_step;
  const int last_i0 = snr_nodes_ - 2;
  int i_lo = last_i0, i_hi = 0;
  const double* snr_v = snr.data();
  const double* prior_v = prior.data();
  double* out_v = out.data();  // (local pointers: the math calls cannot alias them)
  for (std::size_t k = 0; k < n; ++k) {
    const double u = std::log1p(std::min(snr_v[k], snr_max)) / step;
    out_v[k] = u;
    const int i0 = std::min(static_cast<int>(u), last_i0);
    i_lo = std::min(i_lo, i0);
    i_hi = std::max(i_hi, i0);
  }
  for (int i = i_lo; i <= i_hi + 1; ++i) row(i);  // built (from here on, rows_[i].istar is read directly)
  const Row* rows = rows_.get();
  const std::ptrdiff_t N = config_.max_passes;  // an index stride: products of it are pointer offsets
  const double t_scale = config_.prior_nodes - 1;
  const int last_j0 = config_.prior_nodes - 2;
  for (std::size_t k = 0; k < n; ++k) {
    const double u = out_v[k];
    const int i0 = std::min(static_cast<int>(u), last_i0);
    const double wu = u - i0;
    const double t = std::acos(std::clamp(1.0 - 2.0 * prior_v[k], -1.0, 1.0)) / vehicle_sims::kPi * t_scale;
    const int j0 = std::min(static_cast<int>(t), last_j0);
    const double wt = t - j0;
    const double* a = rows[i0].istar.data();
    const double* b = rows[i0 + 1].istar.data();
    out_v[k] =
        (1 - wu) * ((1 - wt) * a[j0 * N] + wt * a[(j0 + 1) * N]) + wu * ((1 - wt) * b[j0 * N] + wt * b[(j0 + 1) * N]);
  }
}

void PayoutTable::precompute(double snr_lo, double snr_hi) const {
  checkSnr(snr_lo, "snr_lo");
  checkSnr(snr_hi, "snr_hi");
  const int a = static_cast<int>(std::log1p(std::min(snr_lo, config_.snr_max)) / config_.snr_step);
  const int b =
      std::min(snr_nodes_ - 1, static_cast<int>(std::log1p(std::min(snr_hi, config_.snr_max)) / config_.snr_step) + 1);
  for (int i = a; i <= b; ++i) row(i);
}

}  // namespace search_planner
