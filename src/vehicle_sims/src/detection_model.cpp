#include "vehicle_sims/detection_model.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vehicle_sims {

namespace {

// Both tables over the same nodes, from one evaluation of the inner model per node.
std::pair<LookupTable1D, LookupTable1D> tabulate(const DetectionModel& inner, double min_db, double max_db,
                                                 double step_db) {
  const char* what = "TabulatedDetectionModel";
  const std::size_t n = LookupTable1D::nodeCount(min_db, max_db, step_db, what);
  std::vector<double> p_d(n), p_f(n);
  for (std::size_t i = 0; i < n; ++i) {
    const DetectionOperatingPoint p = inner.operatingPoint(min_db + step_db * static_cast<double>(i));
    p_d[i] = p.p_d;
    p_f[i] = p.p_f;
  }
  return {LookupTable1D(min_db, step_db, std::move(p_d), what), LookupTable1D(min_db, step_db, std::move(p_f), what)};
}

const DetectionModel& nonNull(const std::shared_ptr<const DetectionModel>& inner) {
  if (!inner) throw std::invalid_argument("TabulatedDetectionModel: inner model is null");
  return *inner;
}

}  // namespace

TabulatedDetectionModel::TabulatedDetectionModel(const std::shared_ptr<const DetectionModel>& inner, double min_db,
                                                 double max_db, double step_db)
    : TabulatedDetectionModel(tabulate(nonNull(inner), min_db, max_db, step_db)) {}

TabulatedDetectionModel::TabulatedDetectionModel(std::pair<LookupTable1D, LookupTable1D> tables)
    : p_d_(std::move(tables.first)), p_f_(std::move(tables.second)) {}

DetectionOperatingPoint TabulatedDetectionModel::operatingPoint(double snr_db) const {
  if (std::isnan(snr_db)) throw std::invalid_argument("TabulatedDetectionModel: snr_db is NaN");
  DetectionOperatingPoint p;
  p.p_d = p_d_(snr_db);
  p.p_f = p_f_(snr_db);
  return p;
}

}  // namespace vehicle_sims
