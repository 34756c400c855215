#include "vehicle_sims/detection_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vehicle_sims {

TabulatedDetectionModel::TabulatedDetectionModel(const std::shared_ptr<const DetectionModel>& inner, double min_db,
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

}  // namespace vehicle_sims
