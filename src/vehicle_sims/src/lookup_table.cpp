#include "vehicle_sims/lookup_table.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace vehicle_sims {

std::size_t LookupTable1D::nodeCount(double min_x, double max_x, double step, const char* what) {
  if (!(std::isfinite(min_x) && std::isfinite(max_x) && max_x > min_x))
    throw std::invalid_argument(std::string(what) + ": the table's upper end must be finite and above its lower end");
  if (!(std::isfinite(step) && step > 0.0)) throw std::invalid_argument(std::string(what) + ": step must be > 0");
  return static_cast<std::size_t>(std::ceil((max_x - min_x) / step)) + 1;
}

LookupTable1D::LookupTable1D(double min_x, double step, std::vector<double> values, const char* what)
    : min_x_(min_x), step_(step), values_(std::move(values)) {
  if (!std::isfinite(min_x)) throw std::invalid_argument(std::string(what) + ": the table's lower end is not finite");
  if (!(std::isfinite(step) && step > 0.0)) throw std::invalid_argument(std::string(what) + ": step must be > 0");
  if (values_.size() < 2) throw std::invalid_argument(std::string(what) + ": needs at least 2 nodes");
}

double LookupTable1D::operator()(double x) const {
  const double u = (x - min_x_) / step_;
  if (u <= 0.0) return values_.front();
  const double last = static_cast<double>(values_.size() - 1);
  if (u >= last) return values_.back();
  const auto i = static_cast<std::size_t>(u);
  const double f = u - static_cast<double>(i);
  return values_[i] + f * (values_[i + 1] - values_[i]);
}

}  // namespace vehicle_sims
