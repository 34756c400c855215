#pragma once
/** @file cna_error_model.h  Team-mate position-error models for the CNA planner (Alg. 1, Eqs. 2-5). */
#include <memory>
#include <string>

#include <Eigen/Core>

#include "mrobot/geometry.h"

namespace mrobot {

/** Common parameters of the error models. */
struct ErrorModelParams {
  double tau_s = 10.0;           ///< [s] planning step (Alg. 1)
  double alpha_m2_per_s = 0.01;  ///< [m^2/s] dead-reckoning variance growth per axis (Eq. 4: alpha tau)
  double range_sigma_m = 0.1;    ///< [m] 1-sigma of a CNA range measurement
  double initial_error_m = 0.5;  ///< [m] 1-sigma initial position error per axis
};

/**
 * Error of one dead-reckoning team-mate as seen by the CNA. The CNA cost of a heading option
 * is the predicted total error variance after one step (Eq. 5: eps^2 + eps_perp^2).
 */
class TeammateErrorModel {
 public:
  virtual ~TeammateErrorModel() = default;
  /** Set the reference geometry (bearing CNA -> mate) before the first step. */
  virtual void initialize(const Vec2& cna, const Vec2& mate) = 0;
  virtual bool initialized() const = 0;
  /** Predicted cost [m^2] (Eq. 5) if CNA and mate are at these positions after one step. */
  virtual double predictCost(const Vec2& cna_next, const Vec2& mate_next, bool range) const = 0;
  /** Advance one step to the actual positions; `range`: a CNA range fix was delivered. */
  virtual void advance(const Vec2& cna_next, const Vec2& mate_next, bool range) = 0;
  /** sqrt of the total error variance [m]. */
  virtual double rms() const = 0;
  virtual std::unique_ptr<TeammateErrorModel> clone() const = 0;
};

/**
 * The thesis's radial/tangential model (Eqs. 2-4), read as in the project notes: the error is
 * an ellipse with semi-axes eps (radial, along CNA->mate) and eps_perp (tangential). When the
 * bearing turns by gamma (Eq. 3) the new axes are the old ellipse's radii in the new
 * directions, eps*eps_perp / sqrt((eps cos g)^2 + (eps_perp sin g)^2) for the tangential one
 * (Eq. 4) and the analogue for the radial one, each grown by alpha*tau in variance. A range
 * fix fuses the radial component with the range sigma (information form).
 */
class EllipseErrorModel : public TeammateErrorModel {
 public:
  explicit EllipseErrorModel(const ErrorModelParams& p);
  void initialize(const Vec2& cna, const Vec2& mate) override;
  bool initialized() const override { return init_; }
  double predictCost(const Vec2& cna_next, const Vec2& mate_next, bool range) const override;
  void advance(const Vec2& cna_next, const Vec2& mate_next, bool range) override;
  double rms() const override { return std::hypot(eps_r_, eps_t_); }
  std::unique_ptr<TeammateErrorModel> clone() const override;
  /** Set the ellipse: radial/tangential 1-sigma [m] about the bearing theta_rad (CNA -> mate). */
  void setState(double eps_r_m, double eps_t_m, double theta_rad);
  double radial() const { return eps_r_; }
  double tangential() const { return eps_t_; }
  /**
   * One step of Eqs. 3-4 (+ range fusion): from (eps_r, eps_t) and bearing change gamma [rad]
   * to the new pair [m].
   */
  static std::pair<double, double> step(double eps_r, double eps_t, double gamma_rad, bool range,
                                        const ErrorModelParams& p);

 private:
  ErrorModelParams p_;
  bool init_ = false;
  double eps_r_, eps_t_;
  double theta_ = 0.0;
};

/** Covariance (EKF) model: P += alpha tau I; range fix: scalar EKF update along CNA->mate. */
class EkfErrorModel : public TeammateErrorModel {
 public:
  explicit EkfErrorModel(const ErrorModelParams& p);
  void initialize(const Vec2& cna, const Vec2& mate) override;
  bool initialized() const override { return init_; }
  double predictCost(const Vec2& cna_next, const Vec2& mate_next, bool range) const override;
  void advance(const Vec2& cna_next, const Vec2& mate_next, bool range) override;
  double rms() const override { return std::sqrt(P_.trace()); }
  std::unique_ptr<TeammateErrorModel> clone() const override;
  const Eigen::Matrix2d& covariance() const { return P_; }
  /** Set the covariance [m^2] (symmetric positive semi-definite). */
  void setCovariance(const Eigen::Matrix2d& P);
  /** Propagate + optional range update of a covariance [m^2]. */
  static Eigen::Matrix2d step(const Eigen::Matrix2d& P, const Vec2& cna, const Vec2& mate, bool range,
                              const ErrorModelParams& p);

 private:
  ErrorModelParams p_;
  bool init_ = false;
  Eigen::Matrix2d P_;
};

/** Factory: "ellipse" | "ekf". @throws std::invalid_argument naming an unknown model. */
std::unique_ptr<TeammateErrorModel> makeErrorModel(const std::string& name, const ErrorModelParams& p);

}  // namespace mrobot
