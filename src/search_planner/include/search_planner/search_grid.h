#pragma once
// Search area: an nx x ny grid of square cells with a per-cell SNR map (thesis ch. 4.3).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vehicle_sims/param_source.h"

namespace search_planner {
/// Cap on the grid's cell count (64 x 64): the planners' tables grow with cells^2 per replan.
constexpr long kMaxCells = 4096;
/// [m] cap on the cell edge, so cell centres and energies stay finite.
constexpr double kMaxCellSizeM = 1e6;

/// Geometry of the search grid. Cell (ix, iy) has row-major index iy * nx + ix; x = east.
struct GridConfig {
  int nx = 8;                 ///< cells along x (east)
  int ny = 8;                 ///< cells along y (north)
  double cell_size_m = 40.0;  ///< [m] cell edge (thesis: 40 m x 40 m)
  double origin_x_m = 0.0;    ///< [m] `map` x of the grid's south-west corner
  double origin_y_m = 0.0;    ///< [m] `map` y of the grid's south-west corner
};

/// Throws std::invalid_argument naming the bad field (caps: kMaxCells, kMaxCellSizeM, >= 2 cells).
void validate(const GridConfig& g);

/// Grid geometry plus the per-cell linear SNR.
class SearchGrid {
 public:
  /** @throws std::invalid_argument if the config is invalid or snr has the wrong size/values */
  SearchGrid(const GridConfig& config, std::vector<double> snr_linear);

  const GridConfig& config() const { return config_; }
  int nx() const { return config_.nx; }
  int ny() const { return config_.ny; }
  int cellCount() const { return config_.nx * config_.ny; }
  int index(int ix, int iy) const { return iy * config_.nx + ix; }
  int ix(int cell) const { return cell % config_.nx; }
  int iy(int cell) const { return cell / config_.nx; }
  /** @throws std::out_of_range if cell is not in [0, cellCount) */
  void checkCell(int cell) const;
  /// [m] `map` x of a cell centre
  double centreX(int cell) const;
  /// [m] `map` y of a cell centre
  double centreY(int cell) const;
  /// Cell containing the `map` point (x, y) [m], or -1 outside the grid.
  int cellAt(double x_m, double y_m) const;
  double snr(int cell) const { return snr_[static_cast<std::size_t>(cell)]; }
  const std::vector<double>& snrMap() const { return snr_; }

 private:
  GridConfig config_;
  std::vector<double> snr_;
};

/**
 * Named SNR environments (thesis Figs. 4.10, 4.16, 4.17):
 *  - "snr3", "snr1": homogeneous SNR 3 / SNR 1
 *  - "gradient": 0.3 at ix = 0 rising linearly to 3 at ix = nx-1 (along x)
 *  - "zoned": 4 x 4-cell blocks in a checkerboard, SNR 3 in the south-west block, SNR 1 next
 *    (quadrants for the 8 x 8 grid)
 *  - "stripes": 2-cell-wide columns alternating poor (SNR 0.3, ix = 0, 1) and good (SNR 3)
 *  - "checker": single cells alternating poor (SNR 0.3 at cell 0) and good (SNR 3)
 *  - "random" or "random:SEED": i.i.d. uniform SNR in [0, 3] from std::mt19937_64(SEED)
 *    (default SEED 7; Fig. 4.10's random map)
 *  - otherwise a file path: *.yaml / *.yml (keys nx, ny, cell_size_m, origin_x_m, origin_y_m,
 *    snr: row-major list, iy = 0 first) or *.csv (ny lines of nx comma-separated SNR values,
 *    first line = row iy = 0 = south; '#' comment lines ignored). A file's nx/ny override the
 *    grid's.
 * @param grid in: the grid geometry; out: geometry from the file if one was read
 * @throws std::invalid_argument naming the environment / file / field on bad input
 */
std::vector<double> makeSnrMap(const std::string& env, GridConfig& grid);

/// makeSnrMap() wrapped into a SearchGrid.
SearchGrid makeSearchGrid(const std::string& env, const GridConfig& grid = GridConfig());

/**
 * The search grid of a camera node from its parameters (the ROS layer's private tree,
 * vehicle_sims/ros/param_tree.h): nx, ny, cell_size_m, origin_x_m, origin_y_m, and the
 * per-cell SNR as `snr` (a list of nx * ny values, or of one value for every cell) or `snr_env` (an environment
 * name for makeSnrMap, default snr3).
 * @throws std::invalid_argument naming the mistyped key or the bad field
 */
std::unique_ptr<SearchGrid> loadSearchGrid(const vehicle_sims::ParamSource& p);

/**
 * Seeded hidden-target placement: each cell is occupied independently with probability
 * `occupancy_prior` (the prior the information measure assumes, default 0.5). The draw uses
 * std::mt19937_64 seeded with mixSeed(seed, 0x7a77), one uniform per cell in index order, so
 * the batch harness and the ROS sensor node place the same targets for the same seed.
 * @return 1 = occupied, 0 = empty, per cell
 */
std::vector<std::uint8_t> placeTargets(int cell_count, std::uint64_t seed, double occupancy_prior);

/// Deterministic 64-bit mix of a seed and a stream id (splitmix64), for derived RNG streams.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream);

/// Uniform double in [0, 1) from one mt19937_64 draw (53 bits; portable, unlike std distributions).
double uniform01(std::uint64_t draw);

}  // namespace search_planner
