#include "tracking_planner/world_acoustics.h"

#include <search_planner/payout.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tracking_planner {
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
