#include "tracking_planner/trilateration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tracking_planner {

void TrilaterationOptions::validate() const {
  if (!(sigma_m > 0.0) || !std::isfinite(sigma_m))
    throw std::invalid_argument("trilateration: sigma_m must be finite and > 0");
  if (!(max_gdop > 0.0)) throw std::invalid_argument("trilateration: max_gdop must be > 0");
  if (!(min_condition >= 0.0 && min_condition < 1.0))
    throw std::invalid_argument("trilateration: min_condition must be in [0, 1)");
  if (max_iterations < 1) throw std::invalid_argument("trilateration: max_iterations must be >= 1");
  if (!(tolerance_m > 0.0)) throw std::invalid_argument("trilateration: tolerance_m must be > 0");
}

namespace {

void checkInputs(const std::vector<Eigen::Vector2d>& anchors, const std::vector<double>& ranges) {
  if (anchors.size() != ranges.size()) {
    std::ostringstream os;
    os << "trilateration: " << anchors.size() << " anchors but " << ranges.size() << " ranges";
    throw std::invalid_argument(os.str());
  }
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    if (!anchors[i].allFinite()) {
      throw std::invalid_argument("trilateration: anchor " + std::to_string(i) + " is not finite");
    }
    if (!std::isfinite(ranges[i]) || ranges[i] < 0.0) {
      throw std::invalid_argument("trilateration: range " + std::to_string(i) + " must be finite and >= 0, got " +
                                  std::to_string(ranges[i]));
    }
  }
}

// Geometry: singular values of the centred anchor matrix (collinear -> second one ~ 0). Marks
// `res` degenerate (with the ratio in its message) when the anchors are collinear or coincident.
void checkGeometry(const std::vector<Eigen::Vector2d>& anchors, const Eigen::Vector2d& centroid,
                   const TrilaterationOptions& options, TrilaterationResult& res) {
  const int n = static_cast<int>(anchors.size());
  Eigen::MatrixXd c(n, 2);
  for (int i = 0; i < n; ++i) c.row(i) = (anchors[i] - centroid).transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_geom(c);
  const Eigen::Vector2d sv = svd_geom.singularValues();
  if (sv(0) <= 1e-9 || sv(1) / sv(0) < options.min_condition) {
    res.status = TrilaterationStatus::kDegenerate;
    res.message = "anchors are collinear or coincident (singular value ratio " +
                  std::to_string(sv(0) > 0 ? sv(1) / sv(0) : 0.0) + ")";
  }
}

// Linear initial guess: 2 (a_i - a_0)^T x = r_0^2 - r_i^2 + |a_i|^2 - |a_0|^2 (minimum-norm
// solution; the centroid if it is not finite).
Eigen::Vector2d linearGuess(const std::vector<Eigen::Vector2d>& anchors, const std::vector<double>& ranges,
                            const Eigen::Vector2d& centroid) {
  const int n = static_cast<int>(anchors.size());
  Eigen::MatrixXd a(n - 1, 2);
  Eigen::VectorXd b(n - 1);
  for (int i = 1; i < n; ++i) {
    a.row(i - 1) = 2.0 * (anchors[i] - anchors[0]).transpose();
    b(i - 1) = ranges[0] * ranges[0] - ranges[i] * ranges[i] + anchors[i].squaredNorm() - anchors[0].squaredNorm();
  }
  Eigen::Vector2d x = a.completeOrthogonalDecomposition().solve(b);
  if (!x.allFinite()) x = centroid;
  return x;
}

// Gauss-Newton on r_i - |x - a_i| from `x`; returns the iterations run.
int gaussNewton(const std::vector<Eigen::Vector2d>& anchors, const std::vector<double>& ranges,
                const TrilaterationOptions& options, Eigen::Vector2d& x) {
  const int n = static_cast<int>(anchors.size());
  Eigen::MatrixXd j(n, 2);
  Eigen::VectorXd r(n);
  int it = 0;
  for (; it < options.max_iterations; ++it) {
    for (int i = 0; i < n; ++i) {
      Eigen::Vector2d d = x - anchors[i];
      double dist = d.norm();
      if (dist < 1e-9) {
        d = Eigen::Vector2d(1e-9, 0.0);
        dist = 1e-9;
      }
      j.row(i) = (d / dist).transpose();
      r(i) = ranges[i] - dist;
    }
    const Eigen::Vector2d step = (j.transpose() * j).ldlt().solve(j.transpose() * r);
    if (!step.allFinite()) break;
    x += step;
    if (step.norm() < options.tolerance_m) {
      ++it;
      break;
    }
  }
  return it;
}

// Residual, GDOP and covariance (sigma^2 (J^T J)^-1) at the solution res.position.
void finishAtSolution(const std::vector<Eigen::Vector2d>& anchors, const std::vector<double>& ranges,
                      const TrilaterationOptions& options, TrilaterationResult& res) {
  const int n = static_cast<int>(anchors.size());
  Eigen::MatrixXd j(n, 2);
  Eigen::VectorXd r(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d d = res.position - anchors[i];
    const double dist = std::max(d.norm(), 1e-9);
    j.row(i) = (d / dist).transpose();
    r(i) = ranges[i] - dist;
  }
  const Eigen::Matrix2d jtj = j.transpose() * j;
  res.residual_rms_m = std::sqrt(r.squaredNorm() / n);
  const double det = jtj.determinant();
  if (!(std::abs(det) > 1e-12)) {
    res.status = TrilaterationStatus::kDegenerate;
    res.message = "singular range geometry at the solution";
    return;
  }
  const Eigen::Matrix2d inv = jtj.inverse();
  res.gdop = std::sqrt(inv.trace());
  res.covariance = options.sigma_m * options.sigma_m * inv;
  if (!(res.gdop <= options.max_gdop)) {
    res.status = TrilaterationStatus::kDegenerate;
    res.message = "GDOP " + std::to_string(res.gdop) + " above max_gdop " + std::to_string(options.max_gdop);
    return;
  }
  res.status = TrilaterationStatus::kOk;
}

}  // namespace

TrilaterationResult trilaterate(const std::vector<Eigen::Vector2d>& anchors, const std::vector<double>& ranges,
                                const TrilaterationOptions& options) {
  options.validate();
  checkInputs(anchors, ranges);
  TrilaterationResult res;
  const int n = static_cast<int>(anchors.size());
  if (n < 3) {
    res.status = TrilaterationStatus::kInsufficientData;
    res.message = "need >= 3 ranges, got " + std::to_string(n);
    return res;
  }
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& a : anchors) centroid += a;
  centroid /= n;
  checkGeometry(anchors, centroid, options, res);
  Eigen::Vector2d x = linearGuess(anchors, ranges, centroid);
  if (res.status == TrilaterationStatus::kDegenerate) {
    res.position = x;  // minimum-norm linear solution as a best effort; mirror ambiguity is not resolved
    return res;
  }
  res.iterations = gaussNewton(anchors, ranges, options, x);
  res.position = x;
  finishAtSolution(anchors, ranges, options, res);
  return res;
}

std::vector<TrilaterationResult> ringIntersections(const Eigen::Vector2d& anchor_a, double range_a,
                                                   const Eigen::Vector2d& anchor_b, double range_b,
                                                   const TrilaterationOptions& options) {
  options.validate();
  if (!anchor_a.allFinite() || !anchor_b.allFinite())
    throw std::invalid_argument("ringIntersections: an anchor is not finite");
  if (!std::isfinite(range_a) || range_a < 0.0 || !std::isfinite(range_b) || range_b < 0.0)
    throw std::invalid_argument("ringIntersections: ranges must be finite and >= 0");
  std::vector<TrilaterationResult> out;
  const Eigen::Vector2d ab = anchor_b - anchor_a;
  const double d = ab.norm();
  if (!(d > 1e-9) || d > range_a + range_b || d < std::abs(range_a - range_b)) return out;
  // Along the baseline from a: (d^2 + r_a^2 - r_b^2) / 2d; across it: +-h.
  const Eigen::Vector2d u = ab / d;
  const Eigen::Vector2d n(-u.y(), u.x());
  const double along = (d * d + range_a * range_a - range_b * range_b) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, range_a * range_a - along * along));
  for (double sgn : {1.0, -1.0}) {
    TrilaterationResult r;
    r.position = anchor_a + along * u + sgn * h * n;
    Eigen::Matrix2d j;
    const Eigen::Vector2d da = r.position - anchor_a, db = r.position - anchor_b;
    if (!(da.norm() > 1e-9) || !(db.norm() > 1e-9)) return {};
    j.row(0) = (da / da.norm()).transpose();
    j.row(1) = (db / db.norm()).transpose();
    const Eigen::Matrix2d jtj = j.transpose() * j;
    if (!(std::abs(jtj.determinant()) > 1e-12)) return {};
    const Eigen::Matrix2d inv = jtj.inverse();
    r.gdop = std::sqrt(inv.trace());
    if (!(r.gdop <= options.max_gdop)) return {};
    r.covariance = options.sigma_m * options.sigma_m * inv;
    r.residual_rms_m = 0.0;
    r.status = TrilaterationStatus::kOk;
    out.push_back(r);
  }
  return out;
}

}  // namespace tracking_planner
