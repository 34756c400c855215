#include "mrobot/cna_model_comparison.h"

#include <algorithm>
#include <random>

#include <Eigen/Geometry>

namespace mrobot {

namespace {

// One random situation: the USV at the origin with heading yaw [rad], a teammate at mate [m]
// moving with vel [m/s], and the prior navigation covariance P [m^2] with its bearing brg [rad].
struct Scenario {
  double yaw = 0.0;
  Vec2 mate;
  Vec2 vel;
  double brg = 0.0;
  Eigen::Matrix2d P;
};

Scenario drawScenario(const CnaConfig& cfg, std::mt19937_64& rng, std::uniform_real_distribution<double>& U) {
  Scenario sc;
  sc.yaw = 2.0 * kPi * U(rng) - kPi;
  const double rng_m = cfg.acoustic_range_m * (0.2 + 0.7 * U(rng));
  sc.brg = 2.0 * kPi * U(rng) - kPi;
  sc.mate = rng_m * Vec2(std::cos(sc.brg), std::sin(sc.brg));
  const double vm = 1.0 * U(rng), vd = 2.0 * kPi * U(rng);
  sc.vel = vm * Vec2(std::cos(vd), std::sin(vd));
  const double a = 0.05 + 2.95 * U(rng), b = 0.05 + 2.95 * U(rng), phi = kPi * U(rng);
  // Prior: ellipse axes (a along phi, b across) -> covariance.
  const Eigen::Rotation2Dd R(phi);
  sc.P = R.toRotationMatrix() * Eigen::Vector2d(a * a, b * b).asDiagonal() * R.toRotationMatrix().transpose();
  return sc;
}

// Both models' costs over the planner's heading options in one scenario.
struct HeadingCosts {
  int best_el = -1;  ///< option the ellipse model picks
  int best_ek = -1;  ///< option the EKF model picks
  double c_ek_best = 1e18;
  double c_ek_max = -1e18;
  std::vector<double> c_ek_all;  ///< EKF cost of every option
};

// Scores every heading option with both models; adds |ellipse - EKF| / EKF per option to
// rel_sum (rel_n counts them).
HeadingCosts scoreHeadings(const CnaConfig& cfg, const CnaPlanner& planner, const ErrorModelParams& p,
                           const Scenario& sc, double& rel_sum, long& rel_n) {
  const Vec2 usv(0.0, 0.0);
  // The ellipse model sees the prior's radial/tangential variances about the bearing (its
  // diagonal in that frame).
  const Vec2 ur(std::cos(sc.brg), std::sin(sc.brg)), ut(-ur.y(), ur.x());
  EllipseErrorModel el(p);
  el.setState(std::sqrt(ur.dot(sc.P * ur)), std::sqrt(ut.dot(sc.P * ut)), sc.brg);
  EkfErrorModel ek(p);
  ek.setCovariance(sc.P);
  HeadingCosts hc;
  double c_el_best = 1e18;
  const auto deltas = planner.headingOptions();
  for (std::size_t i = 0; i < deltas.size(); ++i) {
    const double h = wrapAngle(sc.yaw + deltas[i]);
    const Vec2 pn = planner.propagate(usv, sc.yaw, h, cfg.period_s);
    const Vec2 mn = sc.mate + cfg.period_s * sc.vel;
    const bool range = (mn - pn).norm() <= cfg.acoustic_range_m;
    const double ce = el.predictCost(pn, mn, range), ck = ek.predictCost(pn, mn, range);
    hc.c_ek_all.push_back(ck);
    rel_sum += std::abs(ce - ck) / std::max(ck, 1e-12);
    ++rel_n;
    if (ce < c_el_best - 1e-12) {
      c_el_best = ce;
      hc.best_el = static_cast<int>(i);
    }
    if (ck < hc.c_ek_best - 1e-12) {
      hc.c_ek_best = ck;
      hc.best_ek = static_cast<int>(i);
    }
    hc.c_ek_max = std::max(hc.c_ek_max, ck);
  }
  return hc;
}

}  // namespace

ModelComparison compareErrorModels(const CnaConfig& cfg_in, int n, std::uint64_t seed) {
  CnaConfig cfg = cfg_in;
  cfg.validate();
  const CnaPlanner planner(cfg);
  ErrorModelParams p;
  p.tau_s = cfg.period_s;
  p.alpha_m2_per_s = cfg.alpha_m2_per_s;
  p.range_sigma_m = cfg.range_sigma_m;
  p.initial_error_m = cfg.initial_error_m;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  ModelComparison out;
  double rel_sum = 0.0;
  long rel_n = 0;
  int agree = 0;
  for (int k = 0; k < n; ++k) {
    const Scenario sc = drawScenario(cfg, rng, U);
    const HeadingCosts hc = scoreHeadings(cfg, planner, p, sc, rel_sum, rel_n);
    if (hc.best_el == hc.best_ek) ++agree;
    const double regret = hc.c_ek_all[hc.best_el] - hc.c_ek_best;
    out.mean_regret_m2 += regret;
    out.max_regret_m2 = std::max(out.max_regret_m2, regret);
    out.mean_cost_spread_ekf += hc.c_ek_max - hc.c_ek_best;
  }
  out.scenarios = n;
  if (n > 0) {
    out.agreement = static_cast<double>(agree) / n;
    out.mean_regret_m2 /= n;
    out.mean_cost_spread_ekf /= n;
    out.mean_rel_diff = rel_sum / std::max(1L, rel_n);
  }
  return out;
}

}  // namespace mrobot
