#pragma once
/**
 * @file lookahead.h
 * Predictive look-ahead information payout maps (thesis Sec. 5.1.3, Fig. 5.3).
 *
 * The particle filter (or the constant-velocity model of Eqs. 5.1-5.2) predicts the target
 * state at look-ahead levels L_1..L_N, one UUV cell-crossing time ts apart. For every level
 * and every cell of a square map centred on the last level's predicted target position, the
 * active-sonar SNR (Eq. 5.3) of a UUV in that cell is turned into the single-pass
 * information payout (Eq. 4.24 with n = 1, maximised over P_F per Eq. 4.30). Cells inside
 * the stand-off radius around that level's target position get zero payout.
 *
 * ROS-free; depends on Eigen only.
 */

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace tracking_planner {

/**
 * Active-ranging SNR model: SNR [dB] received by a UUV at @p uuv_m [m, map ENU] from a
 * target at @p target_m [m] whose heading is @p target_heading_rad [rad, ENU from +x].
 * Normally the acoustics model's sonar equation (Eq. 5.3) with aspect-dependent TS.
 */
using SnrFunction =
    std::function<double(const Eigen::Vector2d& uuv_m, const Eigen::Vector2d& target_m, double target_heading_rad)>;

/**
 * Single-pass information payout I*(1) [bits] for a cell (Eq. 4.24 with n = 1, optimised
 * over P_F per Eq. 4.30) as a function of the *linear* SNR and the prior occupancy P_M.
 * Normally search_planner's information measure.
 */
using PayoutFunction = std::function<double(double snr_linear, double prior)>;

/** A 2-D grid index (column ix along x, row iy along y). */
struct CellIndex {
  int ix = 0;
  int iy = 0;
  bool operator==(const CellIndex& o) const { return ix == o.ix && iy == o.iy; }
  bool operator!=(const CellIndex& o) const { return !(*this == o); }
};

/**
 * Geometry of a square-celled map in the `map` frame. Cell (ix, iy) covers
 * [origin.x + ix*cell, origin.x + (ix+1)*cell) x [origin.y + iy*cell, ...).
 */
struct MapGrid {
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  ///< lower-left corner of cell (0,0) [m]
  double cell_size_m = 40.0;                           ///< cell edge [m]
  int nx = 0;                                          ///< cells along x
  int ny = 0;                                          ///< cells along y

  /** Number of cells. */
  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  /** Row-major linear index iy*nx + ix. */
  std::size_t linear(const CellIndex& c) const {
    return static_cast<std::size_t>(c.iy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(c.ix);
  }
  /** Inverse of linear(). */
  CellIndex cell(std::size_t linear_index) const {
    return CellIndex{static_cast<int>(linear_index % static_cast<std::size_t>(nx)),
                     static_cast<int>(linear_index / static_cast<std::size_t>(nx))};
  }
  /** True if @p c lies on the grid. */
  bool contains(const CellIndex& c) const { return c.ix >= 0 && c.iy >= 0 && c.ix < nx && c.iy < ny; }
  /** Centre of cell @p c [m]. */
  Eigen::Vector2d cellCenter(const CellIndex& c) const {
    return origin_m + cell_size_m * Eigen::Vector2d(c.ix + 0.5, c.iy + 0.5);
  }
  /**
   * Cell containing @p p_m, clamped to the nearest map cell if @p p_m is outside the map
   * (Sec. 5.1.3: "if a UUV is located outside of the focused payout map, then the starting
   * state s is set to the nearest cell"). Throws std::invalid_argument on a non-finite point.
   */
  CellIndex nearestCell(const Eigen::Vector2d& p_m) const;
};

/** Predicted target state at one look-ahead level (e.g. from the particle filter). */
struct LookaheadLevel {
  double time_s = 0.0;                                   ///< absolute time of this prediction [s]
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< predicted target mean position [m]
  double speed_mps = 0.0;                                ///< predicted speed [m/s]
  double heading_rad = 0.0;                              ///< predicted heading [rad, ENU from +x]
  /** Optional predicted particle positions [m]; used when LookaheadConfig::particles_per_level > 0. */
  std::vector<Eigen::Vector2d> particles_m;
  /** Optional particle headings [rad] (same size as particles_m, or empty = use heading_rad). */
  std::vector<double> particle_headings_rad;
  /** Optional particle weights (same size as particles_m, or empty = uniform). */
  std::vector<double> particle_weights;
};

/** Payout map of one look-ahead level. */
struct PayoutMap {
  MapGrid grid;                                        ///< shared by all levels of one plan
  int level = 0;                                       ///< 1..N
  double time_s = 0.0;                                 ///< time of the level [s]
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  ///< predicted target mean [m]
  double target_heading_rad = 0.0;                     ///< predicted heading [rad]
  double standoff_radius_m = 0.0;                      ///< zero-payout radius around target_m [m]
  std::vector<double> snr_db;                          ///< per cell (row-major), SNR [dB] at the mean state
  std::vector<double> payout_bits;                     ///< per cell (row-major), payout [bits]

  /** Payout of cell @p c [bits]; throws std::out_of_range off the map. */
  double at(const CellIndex& c) const;
  /** True if the centre of @p c is strictly inside the stand-off radius. */
  bool insideStandoff(const CellIndex& c) const;
  /** Largest payout [bits]. */
  double maxPayout() const;
};

/** Configuration of the look-ahead payout maps (defaults: Table 5.1 where given). */
struct LookaheadConfig {
  int num_levels = 7;                   ///< L_N (Table 5.1)
  double map_size_m = 3000.0;           ///< square map edge [m] (Table 5.1: 3 km x 3 km)
  double cell_size_m = 40.0;            ///< cell edge [m] (Sec. 5.1.3, as ch. 4)
  double uuv_speed_mps = 2.0 * 0.5144;  ///< UUV speed used for ts = cell / speed [m/s] (2 kn)
  double standoff_radius_m = 300.0;     ///< zero payout inside this radius [m] (not given in the thesis)
  double prior = 0.5;                   ///< prior P_M passed to the payout function
  /**
   * Particles per level used for the expected payout; 0 = evaluate the SNR at the level's
   * mean state only. When > 0 and a level carries particles, the payout of a cell is the
   * weighted mean payout over a deterministic systematic subsample of that many particles.
   */
  int particles_per_level = 0;
  /** Tabulate payout(SNR dB) once (linear interpolation) instead of calling it per cell. */
  bool use_payout_table = true;
  double table_min_snr_db = -40.0;  ///< table range lower end [dB]
  double table_max_snr_db = 80.0;   ///< table range upper end [dB]
  double table_step_db = 0.05;      ///< table resolution [dB]

  /** Throws std::invalid_argument naming the first bad field. */
  void validate() const;
  /** Cell-crossing time ts = cell_size_m / uuv_speed_mps [s] (Sec. 5.1.3). */
  double cellCrossingTime() const { return cell_size_m / uuv_speed_mps; }
  /** Cells per map edge = round(map_size_m / cell_size_m) (75 for the defaults). */
  int cellsPerEdge() const;
};

/**
 * payout(SNR) tabulated on a uniform dB grid for one prior, linearly interpolated; values
 * beyond the table range are clamped to the end values. Built once because Eq. 4.24/4.30
 * involves an optimisation over P_F per evaluation.
 */
class SnrPayoutTable {
 public:
  /** Throws std::invalid_argument on an empty function or a bad range/step/prior. */
  SnrPayoutTable(const PayoutFunction& payout, double prior, double min_snr_db, double max_snr_db, double step_db);
  /** Interpolated payout [bits] at @p snr_db [dB]. NaN input yields 0. */
  double operator()(double snr_db) const;
  double minSnrDb() const { return min_db_; }
  double maxSnrDb() const { return min_db_ + step_db_ * static_cast<double>(values_.size() - 1); }

 private:
  double min_db_;
  double step_db_;
  std::vector<double> values_;
};

/**
 * Constant-velocity prediction of the look-ahead levels (Eqs. 5.1-5.2):
 * level n (1..N) at time t0 + n*ts, position p0 + n*ts*v*(cos h, sin h).
 * Used when the particle filter's per-level predictions are not supplied.
 * @param position_m  current target estimate [m]; @param speed_mps [m/s]; @param heading_rad [rad]
 * @param time_s current time t0 [s]; @param ts_s level spacing [s]; @param num_levels N.
 */
std::vector<LookaheadLevel> predictConstantVelocity(const Eigen::Vector2d& position_m, double speed_mps,
                                                    double heading_rad, double time_s, double ts_s, int num_levels);

/** Predicted target mean position [m] @p horizon_s [s] ahead (e.g. ParticleFilter::predictMean). */
using MeanPredictor = std::function<Eigen::Vector2d(double horizon_s)>;
/** Predicted particle positions [m] @p horizon_s [s] ahead (e.g. ParticleFilter::predictParticles). */
using ParticlePredictor = std::function<std::vector<Eigen::Vector2d>(double horizon_s)>;

/**
 * Look-ahead levels from a state estimator's prediction (Sec. 5.1.3: "the particle filter
 * predicts the target state at levels L_1..L_N"): level n at time_s + n*ts_s with mean
 * @p predict_mean(n*ts_s) and, if @p predict_particles is non-empty, its particles (uniform
 * weights). Speed/heading are the estimator's current running averages (the same for all
 * levels, as in the constant-velocity prediction of Eqs. 5.1-5.2).
 * Throws std::invalid_argument on an empty mean predictor, bad ts/levels, non-finite output.
 */
std::vector<LookaheadLevel> predictLevels(const MeanPredictor& predict_mean, const ParticlePredictor& predict_particles,
                                          double speed_mps, double heading_rad, double time_s, double ts_s,
                                          int num_levels);

/**
 * The map grid of one plan: cellsPerEdge() x cellsPerEdge() cells of cell_size_m centred on
 * @p centre_m (the last level's predicted target position, Sec. 5.1.3).
 */
MapGrid makeCentredGrid(const LookaheadConfig& config, const Eigen::Vector2d& centre_m);

/**
 * Builds the predictive payout maps, one per level (Sec. 5.1.3, Fig. 5.3).
 * The grid is centred on levels.back().position_m. For each level l and cell c:
 *   SNR_dB = snr(centre(c), target_l, heading_l)          (Eq. 5.3, via @p snr)
 *   payout = I*(1)(10^(SNR_dB/10), prior)                  (Eq. 4.24/4.30, via @p payout)
 * and payout = 0 where |centre(c) - target_l| < standoff_radius_m.
 * Throws std::invalid_argument on an invalid config, empty functions, or a level count
 * different from config.num_levels, or non-finite level states.
 */
class LookaheadMapper {
 public:
  /** A mapper with its own SNR model, used by computeMaps(levels). */
  LookaheadMapper(const LookaheadConfig& config, SnrFunction snr, PayoutFunction payout);
  /** A mapper whose SNR model is given with each call, computeMaps(levels, snr). */
  LookaheadMapper(const LookaheadConfig& config, PayoutFunction payout);
  /** Maps for @p levels (size must equal config.num_levels) with the mapper's own SNR model. */
  std::vector<PayoutMap> computeMaps(const std::vector<LookaheadLevel>& levels) const;
  /** Maps for @p levels with the SNR model @p snr (e.g. the acoustic channel of this plan). */
  std::vector<PayoutMap> computeMaps(const std::vector<LookaheadLevel>& levels, const SnrFunction& snr) const;
  /** Payout [bits] for an SNR in dB (table or direct call, as configured). */
  double payoutForSnrDb(double snr_db) const;
  const LookaheadConfig& config() const { return config_; }

 private:
  LookaheadConfig config_;
  SnrFunction snr_;
  PayoutFunction payout_;
  std::optional<SnrPayoutTable> table_;  ///< set when config_.use_payout_table
};

}  // namespace tracking_planner
