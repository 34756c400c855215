#include "tracking_planner/detection_model.h"

#include <search_planner/payout.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tracking_planner {

TabulatedDetectionModel::TabulatedDetectionModel(std::shared_ptr<const DetectionModel> inner, double min_db,
                                                 double max_db, double step_db)
    : min_db_(min_db), max_db_(max_db), step_db_(step_db) {
  if (!inner) throw std::invalid_argument("TabulatedDetectionModel: inner model is null");
  if (!(min_db < max_db)) throw std::invalid_argument("TabulatedDetectionModel: min_db must be < max_db");
  if (!(step_db > 0.0)) throw std::invalid_argument("TabulatedDetectionModel: step_db must be > 0");
  const int n = static_cast<int>(std::ceil((max_db - min_db) / step_db)) + 1;
  table_.reserve(n);
  for (int i = 0; i < n; ++i) table_.push_back(inner->operatingPoint(min_db + i * step_db));
}

DetectionOperatingPoint TabulatedDetectionModel::operatingPoint(double snr_db) const {
  if (std::isnan(snr_db)) throw std::invalid_argument("TabulatedDetectionModel: snr_db is NaN");
  const double u = (std::clamp(snr_db, min_db_, max_db_) - min_db_) / step_db_;
  const int i = std::min(static_cast<int>(u), static_cast<int>(table_.size()) - 2);
  const double f = std::clamp(u - i, 0.0, 1.0);
  DetectionOperatingPoint p;
  p.p_d = (1.0 - f) * table_[i].p_d + f * table_[i + 1].p_d;
  p.p_f = (1.0 - f) * table_[i].p_f + f * table_[i + 1].p_f;
  return p;
}

namespace {

/** search_planner's single-pass information-optimal operating point (Eqs. 4.4, 4.30). */
class SearchPlannerDetectionModel : public DetectionModel {
 public:
  SearchPlannerDetectionModel(int dof, double prior) : optimizer_(dof), prior_(prior) {}
  DetectionOperatingPoint operatingPoint(double snr_db) const override {
    if (std::isnan(snr_db)) throw std::invalid_argument("detection model: snr_db is NaN");
    // Linear SNR of the ping (Eq. 5.3 gives dB); the ROC saturates long before 1e6.
    const double snr_linear = std::min(std::pow(10.0, snr_db / 10.0), 1e6);
    const search_planner::OperatingPoint op = optimizer_.optimise(snr_linear, prior_, 1);
    DetectionOperatingPoint out;
    out.p_d = op.p_d;
    out.p_f = op.p_f;
    return out;
  }

 private:
  search_planner::OperatingPointOptimizer optimizer_;
  double prior_;
};

}  // namespace

std::shared_ptr<const DetectionModel> makeInformationOptimalDetectionModel(int dof, double prior) {
  if (dof <= 0) throw std::invalid_argument("detection model: dof must be >= 1, got " + std::to_string(dof));
  if (!(prior > 0.0 && prior < 1.0))
    throw std::invalid_argument("detection model: prior must be in (0, 1), got " + std::to_string(prior));
  auto inner = std::make_shared<SearchPlannerDetectionModel>(dof, prior);
  return std::make_shared<TabulatedDetectionModel>(inner);
}

}  // namespace tracking_planner
