#pragma once
/**
 * @file trilateration.h
 * @brief Least-squares planar trilateration from ranges to known anchors (thesis Sec. 5.1,
 *        "the principle of trilateration [66]"), with a geometry (GDOP) check.
 */

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace tracking_planner {

enum class TrilaterationStatus {
  kOk,                ///< unique, well-conditioned solution
  kDegenerate,        ///< anchors (nearly) collinear/coincident or GDOP above the limit
  kInsufficientData,  ///< fewer than 3 anchors/ranges
};

struct TrilaterationOptions {
  double sigma_m = 1.0;         ///< 1-sigma range noise [m] (scales the covariance)
  double max_gdop = 20.0;       ///< GDOP above this -> kDegenerate
  double min_condition = 1e-3;  ///< min ratio of singular values of the anchor geometry
  int max_iterations = 20;      ///< Gauss-Newton iterations
  double tolerance_m = 1e-6;    ///< GN step norm for convergence [m]
  /** Throws std::invalid_argument naming the bad field. */
  void validate() const;
};

struct TrilaterationResult {
  TrilaterationStatus status = TrilaterationStatus::kInsufficientData;
  Eigen::Vector2d position = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< sigma^2 (J^T J)^-1 [m^2]
  double gdop = std::numeric_limits<double>::infinity();     ///< sqrt(trace (J^T J)^-1)
  double residual_rms_m = 0.0;                               ///< RMS of range residuals at the solution [m]
  int iterations = 0;
  std::string message;  ///< why the result is not kOk
  bool ok() const { return status == TrilaterationStatus::kOk; }
};

/**
 * Trilaterate: linear least squares (differences of the squared range equations) as the
 * initial guess, then Gauss-Newton on the range residuals.
 * @param anchors positions [m] of the ranging sources (>= 3)
 * @param ranges measured ranges [m], same order (finite, >= 0)
 * @throws std::invalid_argument if the sizes differ or a value is not finite/negative.
 */
TrilaterationResult trilaterate(const std::vector<Eigen::Vector2d>& anchors, const std::vector<double>& ranges,
                                const TrilaterationOptions& options = TrilaterationOptions());

/**
 * The intersection points of two range rings: the two position solutions of two ranges, mirror
 * images of each other about the line through the anchors. Each point comes with its
 * covariance sigma^2 (J^T J)^-1 (J = the unit vectors from the anchors to the point) and GDOP;
 * points whose GDOP exceeds options.max_gdop (near-tangent rings: the target near the line
 * through the anchors, where the two solutions merge) are left out, as are rings that do not
 * meet (|r_a - r_b| > d or r_a + r_b < d, d the anchor distance) or coincident anchors.
 * @return 0 or 2 results, each with status kOk and residual 0
 * @throws std::invalid_argument for a non-finite anchor or a non-finite / negative range
 */
std::vector<TrilaterationResult> ringIntersections(const Eigen::Vector2d& anchor_a, double range_a,
                                                   const Eigen::Vector2d& anchor_b, double range_b,
                                                   const TrilaterationOptions& options = TrilaterationOptions());

}  // namespace tracking_planner
