#pragma once
/**
 * @file lookup_table.h
 * @brief One 1-D lookup table: values on a uniform grid, linearly interpolated, clamped to the
 * end values outside the grid. Used wherever a costly scalar function of one variable (an
 * operating point, a payout) is evaluated many times: the detection model's P_D/P_F(SNR) and
 * the look-ahead payout(SNR).
 */
#include <cstddef>
#include <utility>
#include <vector>

namespace vehicle_sims {

class LookupTable1D {
 public:
  /**
   * Tabulate f at x_i = min_x + i * step, i = 0 .. ceil((max_x - min_x) / step), so the last
   * node is at or just beyond max_x.
   * @throws std::invalid_argument naming `what` if the range or step is not finite, max_x <= min_x
   *         or step <= 0.
   */
  template <typename F>
  static LookupTable1D tabulate(double min_x, double max_x, double step, F&& f, const char* what = "LookupTable1D") {
    const std::size_t n = nodeCount(min_x, max_x, step, what);
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = f(min_x + step * static_cast<double>(i));
    return LookupTable1D(min_x, step, std::move(values), what);
  }

  /** @throws std::invalid_argument naming `what` on a non-finite min_x, step <= 0 or fewer than 2 values. */
  LookupTable1D(double min_x, double step, std::vector<double> values, const char* what = "LookupTable1D");

  /** Linear interpolation between the two nodes around x; the end values outside [minX, maxX].
   *  x must not be NaN (callers decide what NaN means for their quantity). */
  double operator()(double x) const;

  double minX() const { return min_x_; }
  /** Position of the last node. */
  double maxX() const { return min_x_ + step_ * static_cast<double>(values_.size() - 1); }
  double step() const { return step_; }
  std::size_t size() const { return values_.size(); }
  const std::vector<double>& values() const { return values_; }

  /** Nodes needed to cover [min_x, max_x] with spacing step (validated as in tabulate()). */
  static std::size_t nodeCount(double min_x, double max_x, double step, const char* what);

 private:
  double min_x_;
  double step_;
  std::vector<double> values_;
};

}  // namespace vehicle_sims
