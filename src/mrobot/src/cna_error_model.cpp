#include "mrobot/cna_error_model.h"

#include <stdexcept>

#include <Eigen/LU>

namespace mrobot {

namespace {
double bearing(const Vec2& from, const Vec2& to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }
}  // namespace

EllipseErrorModel::EllipseErrorModel(const ErrorModelParams& p)
    : p_(p), eps_r_(p.initial_error_m), eps_t_(p.initial_error_m) {}

void EllipseErrorModel::initialize(const Vec2& cna, const Vec2& mate) {
  theta_ = bearing(cna, mate);
  init_ = true;
}

void EllipseErrorModel::setState(double er, double et, double theta) {
  if (!(er > 0.0) || !(et > 0.0) || !std::isfinite(theta))
    throw std::invalid_argument("ellipse error model: eps must be > 0 and theta finite");
  eps_r_ = er;
  eps_t_ = et;
  theta_ = theta;
  init_ = true;
}

std::pair<double, double> EllipseErrorModel::step(double e, double ep, double g, bool range,
                                                  const ErrorModelParams& p) {
  const double c = std::cos(g), s = std::sin(g);
  const double num = (e * ep) * (e * ep);
  // Eq. 4: new tangential = radius of the old ellipse in the new tangential direction.
  double et2 = num / ((e * c) * (e * c) + (ep * s) * (ep * s)) + p.alpha_m2_per_s * p.tau_s;
  double er2 = num / ((ep * c) * (ep * c) + (e * s) * (e * s)) + p.alpha_m2_per_s * p.tau_s;
  if (range) er2 = 1.0 / (1.0 / er2 + 1.0 / (p.range_sigma_m * p.range_sigma_m));
  return {std::sqrt(er2), std::sqrt(et2)};
}

double EllipseErrorModel::predictCost(const Vec2& cna, const Vec2& mate, bool range) const {
  const double g = wrapAngle(bearing(cna, mate) - theta_);  // Eqs. 2-3
  const auto [er, et] = step(eps_r_, eps_t_, g, range, p_);
  return er * er + et * et;  // Eq. 5
}

void EllipseErrorModel::advance(const Vec2& cna, const Vec2& mate, bool range) {
  const double th = bearing(cna, mate);
  const auto [er, et] = step(eps_r_, eps_t_, wrapAngle(th - theta_), range, p_);
  eps_r_ = er;
  eps_t_ = et;
  theta_ = th;
}

std::unique_ptr<TeammateErrorModel> EllipseErrorModel::clone() const {
  return std::make_unique<EllipseErrorModel>(*this);
}

EkfErrorModel::EkfErrorModel(const ErrorModelParams& p) : p_(p) {
  P_ = Eigen::Matrix2d::Identity() * p.initial_error_m * p.initial_error_m;
}

void EkfErrorModel::setCovariance(const Eigen::Matrix2d& P) {
  if (!P.allFinite() || std::abs(P(0, 1) - P(1, 0)) > 1e-9 || P(0, 0) < 0.0 || P.determinant() < -1e-12)
    throw std::invalid_argument("ekf error model: covariance must be finite, symmetric and PSD");
  P_ = P;
  init_ = true;
}

void EkfErrorModel::initialize(const Vec2&, const Vec2&) { init_ = true; }

Eigen::Matrix2d EkfErrorModel::step(const Eigen::Matrix2d& P0, const Vec2& cna, const Vec2& mate, bool range,
                                    const ErrorModelParams& p) {
  Eigen::Matrix2d P = P0 + Eigen::Matrix2d::Identity() * p.alpha_m2_per_s * p.tau_s;
  const Vec2 d = mate - cna;
  if (range && d.norm() > 1e-6) {
    const Eigen::RowVector2d H = d.normalized().transpose();
    const double S = (H * P * H.transpose())(0, 0) + p.range_sigma_m * p.range_sigma_m;
    const Eigen::Vector2d K = P * H.transpose() / S;
    P = (Eigen::Matrix2d::Identity() - K * H) * P;
    P = 0.5 * (P + P.transpose());
  }
  return P;
}

double EkfErrorModel::predictCost(const Vec2& cna, const Vec2& mate, bool range) const {
  return step(P_, cna, mate, range, p_).trace();
}

void EkfErrorModel::advance(const Vec2& cna, const Vec2& mate, bool range) { P_ = step(P_, cna, mate, range, p_); }

std::unique_ptr<TeammateErrorModel> EkfErrorModel::clone() const { return std::make_unique<EkfErrorModel>(*this); }

std::unique_ptr<TeammateErrorModel> makeErrorModel(const std::string& name, const ErrorModelParams& p) {
  if (!(p.tau_s > 0.0)) throw std::invalid_argument("cna.period_s must be > 0");
  if (!(p.alpha_m2_per_s >= 0.0)) throw std::invalid_argument("cna.alpha_m2_per_s must be >= 0");
  if (!(p.range_sigma_m > 0.0)) throw std::invalid_argument("cna.range_sigma_m must be > 0");
  if (!(p.initial_error_m > 0.0)) throw std::invalid_argument("cna.initial_error_m must be > 0");
  if (name == "ellipse") return std::make_unique<EllipseErrorModel>(p);
  if (name == "ekf") return std::make_unique<EkfErrorModel>(p);
  throw std::invalid_argument("cna.error_model: unknown model '" + name + "' (use 'ellipse' or 'ekf')");
}

}  // namespace mrobot
