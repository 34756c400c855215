#include "tracking_planner/lookahead.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tracking_planner {
namespace {
void require(bool ok, const std::string& what) {
  if (!ok) {
    throw std::invalid_argument("tracking_planner lookahead: " + what);
  }
}

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
}  // namespace

CellIndex MapGrid::nearestCell(const Eigen::Vector2d& p_m) const {
  if (!finite(p_m)) {
    throw std::invalid_argument("MapGrid::nearestCell: non-finite point");
  }
  const Eigen::Vector2d rel = (p_m - origin_m) / cell_size_m;
  const int ix = static_cast<int>(std::floor(std::clamp(rel.x(), -1.0, static_cast<double>(nx) + 1.0)));
  const int iy = static_cast<int>(std::floor(std::clamp(rel.y(), -1.0, static_cast<double>(ny) + 1.0)));
  return CellIndex{std::clamp(ix, 0, nx - 1), std::clamp(iy, 0, ny - 1)};
}

double PayoutMap::at(const CellIndex& c) const {
  if (!grid.contains(c)) {
    std::ostringstream os;
    os << "PayoutMap::at: cell (" << c.ix << ", " << c.iy << ") outside " << grid.nx << " x " << grid.ny;
    throw std::out_of_range(os.str());
  }
  return payout_bits[grid.linear(c)];
}

bool PayoutMap::insideStandoff(const CellIndex& c) const {
  return (grid.cellCenter(c) - target_m).norm() < standoff_radius_m;
}

double PayoutMap::maxPayout() const {
  return payout_bits.empty() ? 0.0 : *std::max_element(payout_bits.begin(), payout_bits.end());
}

void LookaheadConfig::validate() const {
  require(num_levels >= 1, "num_levels must be >= 1 (got " + std::to_string(num_levels) + ")");
  require(std::isfinite(cell_size_m) && cell_size_m > 0.0, "cell_size_m must be > 0");
  require(std::isfinite(map_size_m) && map_size_m >= cell_size_m, "map_size_m must be >= cell_size_m");
  require(std::isfinite(uuv_speed_mps) && uuv_speed_mps > 0.0, "uuv_speed_mps must be > 0");
  require(std::isfinite(standoff_radius_m) && standoff_radius_m >= 0.0, "standoff_radius_m must be >= 0");
  require(std::isfinite(prior) && prior > 0.0 && prior < 1.0, "prior must be in (0, 1)");
  require(particles_per_level >= 0, "particles_per_level must be >= 0");
  require(std::isfinite(table_min_snr_db) && std::isfinite(table_max_snr_db) && table_max_snr_db > table_min_snr_db,
          "table_max_snr_db must be > table_min_snr_db");
  require(std::isfinite(table_step_db) && table_step_db > 0.0, "table_step_db must be > 0");
}

int LookaheadConfig::cellsPerEdge() const {
  return std::max(1, static_cast<int>(std::lround(map_size_m / cell_size_m)));
}

SnrPayoutTable::SnrPayoutTable(const PayoutFunction& payout, double prior, double min_snr_db, double max_snr_db,
                               double step_db)
    : min_db_(min_snr_db), step_db_(step_db) {
  require(static_cast<bool>(payout), "SnrPayoutTable: empty payout function");
  require(std::isfinite(prior) && prior > 0.0 && prior < 1.0, "SnrPayoutTable: prior must be in (0, 1)");
  require(std::isfinite(min_snr_db) && std::isfinite(max_snr_db) && max_snr_db > min_snr_db,
          "SnrPayoutTable: max_snr_db must be > min_snr_db");
  require(std::isfinite(step_db) && step_db > 0.0, "SnrPayoutTable: step_db must be > 0");
  const auto n = static_cast<std::size_t>(std::ceil((max_snr_db - min_snr_db) / step_db)) + 1;
  values_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double db = min_db_ + step_db_ * static_cast<double>(i);
    const double v = payout(std::pow(10.0, db / 10.0), prior);
    require(std::isfinite(v),
            "SnrPayoutTable: payout function returned a non-finite value at SNR " + std::to_string(db) + " dB");
    values_[i] = std::max(0.0, v);
  }
}

double SnrPayoutTable::operator()(double snr_db) const {
  if (std::isnan(snr_db)) {
    return 0.0;
  }
  const double u = (snr_db - min_db_) / step_db_;
  if (u <= 0.0) {
    return values_.front();
  }
  const double last = static_cast<double>(values_.size() - 1);
  if (u >= last) {
    return values_.back();
  }
  const auto i = static_cast<std::size_t>(u);
  const double f = u - static_cast<double>(i);
  return values_[i] + f * (values_[i + 1] - values_[i]);
}

std::vector<LookaheadLevel> predictConstantVelocity(const Eigen::Vector2d& position_m, double speed_mps,
                                                    double heading_rad, double time_s, double ts_s, int num_levels) {
  require(finite(position_m), "predictConstantVelocity: non-finite position_m");
  require(std::isfinite(speed_mps) && speed_mps >= 0.0, "predictConstantVelocity: speed_mps must be >= 0");
  require(std::isfinite(heading_rad), "predictConstantVelocity: non-finite heading_rad");
  require(std::isfinite(time_s), "predictConstantVelocity: non-finite time_s");
  require(std::isfinite(ts_s) && ts_s > 0.0, "predictConstantVelocity: ts_s must be > 0");
  require(num_levels >= 1, "predictConstantVelocity: num_levels must be >= 1");
  std::vector<LookaheadLevel> out(static_cast<std::size_t>(num_levels));
  const Eigen::Vector2d dir(std::cos(heading_rad), std::sin(heading_rad));
  for (int n = 1; n <= num_levels; ++n) {
    LookaheadLevel& l = out[static_cast<std::size_t>(n - 1)];
    l.time_s = time_s + n * ts_s;
    l.position_m = position_m + (n * ts_s * speed_mps) * dir;  // Eqs. 5.1-5.2 applied n times
    l.speed_mps = speed_mps;
    l.heading_rad = heading_rad;
  }
  return out;
}

std::vector<LookaheadLevel> predictLevels(const MeanPredictor& predict_mean, const ParticlePredictor& predict_particles,
                                          double speed_mps, double heading_rad, double time_s, double ts_s,
                                          int num_levels) {
  require(static_cast<bool>(predict_mean), "predictLevels: empty mean predictor");
  require(std::isfinite(speed_mps) && speed_mps >= 0.0, "predictLevels: speed_mps must be >= 0");
  require(std::isfinite(heading_rad), "predictLevels: non-finite heading_rad");
  require(std::isfinite(time_s), "predictLevels: non-finite time_s");
  require(std::isfinite(ts_s) && ts_s > 0.0, "predictLevels: ts_s must be > 0");
  require(num_levels >= 1, "predictLevels: num_levels must be >= 1");
  std::vector<LookaheadLevel> out(static_cast<std::size_t>(num_levels));
  for (int n = 1; n <= num_levels; ++n) {
    LookaheadLevel& l = out[static_cast<std::size_t>(n - 1)];
    const double h = n * ts_s;
    l.time_s = time_s + h;
    l.position_m = predict_mean(h);
    require(finite(l.position_m), "predictLevels: mean predictor returned a non-finite position");
    l.speed_mps = speed_mps;
    l.heading_rad = heading_rad;
    if (predict_particles) {
      l.particles_m = predict_particles(h);
    }
  }
  return out;
}

MapGrid makeCentredGrid(const LookaheadConfig& config, const Eigen::Vector2d& centre_m) {
  require(finite(centre_m), "makeCentredGrid: non-finite centre_m");
  MapGrid g;
  g.cell_size_m = config.cell_size_m;
  g.nx = config.cellsPerEdge();
  g.ny = g.nx;
  g.origin_m = centre_m - 0.5 * g.cell_size_m * Eigen::Vector2d(g.nx, g.ny);
  return g;
}

LookaheadMapper::LookaheadMapper(const LookaheadConfig& config, SnrFunction snr, PayoutFunction payout)
    : LookaheadMapper(config, std::move(payout)) {
  require(static_cast<bool>(snr), "empty SNR function");
  snr_ = std::move(snr);
}

LookaheadMapper::LookaheadMapper(const LookaheadConfig& config, PayoutFunction payout)
    : config_(config), payout_(std::move(payout)) {
  config_.validate();
  require(static_cast<bool>(payout_), "empty payout function");
  if (config_.use_payout_table) {
    table_.emplace(payout_, config_.prior, config_.table_min_snr_db, config_.table_max_snr_db, config_.table_step_db);
  }
}

double LookaheadMapper::payoutForSnrDb(double snr_db) const {
  if (table_) {
    return (*table_)(snr_db);
  }
  if (std::isnan(snr_db)) {
    return 0.0;
  }
  return std::max(0.0, payout_(std::pow(10.0, snr_db / 10.0), config_.prior));
}

namespace {
struct WeightedParticle {
  Eigen::Vector2d p;
  double heading;
};

// Deterministic systematic subsample of `k` particles (equal weight each afterwards).
std::vector<WeightedParticle> subsample(const LookaheadLevel& l, int k) {
  const std::size_t n = l.particles_m.size();
  require(l.particle_weights.empty() || l.particle_weights.size() == n,
          "particle_weights size must equal particles_m size");
  require(l.particle_headings_rad.empty() || l.particle_headings_rad.size() == n,
          "particle_headings_rad size must equal particles_m size");
  std::vector<double> cdf(n);
  double acc = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = l.particle_weights.empty() ? 1.0 : l.particle_weights[i];
    require(std::isfinite(w) && w >= 0.0, "particle weights must be finite and >= 0");
    acc += w;
    cdf[i] = acc;
  }
  require(acc > 0.0, "particle weights sum to zero");
  std::vector<WeightedParticle> out;
  out.reserve(static_cast<std::size_t>(k));
  std::size_t j = 0;
  for (int m = 0; m < k; ++m) {
    const double u = acc * (m + 0.5) / k;
    while (j + 1 < n && cdf[j] < u) {
      ++j;
    }
    require(finite(l.particles_m[j]), "non-finite particle position");
    out.push_back({l.particles_m[j], l.particle_headings_rad.empty() ? l.heading_rad : l.particle_headings_rad[j]});
  }
  return out;
}
}  // namespace

std::vector<PayoutMap> LookaheadMapper::computeMaps(const std::vector<LookaheadLevel>& levels) const {
  require(static_cast<bool>(snr_), "computeMaps(levels) needs a mapper built with an SNR function");
  return computeMaps(levels, snr_);
}

std::vector<PayoutMap> LookaheadMapper::computeMaps(const std::vector<LookaheadLevel>& levels,
                                                    const SnrFunction& snr) const {
  require(static_cast<bool>(snr), "empty SNR function");
  require(static_cast<int>(levels.size()) == config_.num_levels,
          "levels: expected " + std::to_string(config_.num_levels) + " look-ahead levels, got " +
              std::to_string(levels.size()));
  for (std::size_t i = 0; i < levels.size(); ++i) {
    require(finite(levels[i].position_m) && std::isfinite(levels[i].heading_rad) && std::isfinite(levels[i].time_s),
            "levels[" + std::to_string(i) + "]: non-finite state");
  }
  const MapGrid grid = makeCentredGrid(config_, levels.back().position_m);
  const double r2 = config_.standoff_radius_m * config_.standoff_radius_m;

  std::vector<PayoutMap> maps(levels.size());
  for (std::size_t li = 0; li < levels.size(); ++li) {
    const LookaheadLevel& l = levels[li];
    PayoutMap& m = maps[li];
    m.grid = grid;
    m.level = static_cast<int>(li) + 1;
    m.time_s = l.time_s;
    m.target_m = l.position_m;
    m.target_heading_rad = l.heading_rad;
    m.standoff_radius_m = config_.standoff_radius_m;
    m.snr_db.assign(grid.size(), 0.0);
    m.payout_bits.assign(grid.size(), 0.0);

    std::vector<WeightedParticle> particles;
    if (config_.particles_per_level > 0 && !l.particles_m.empty()) {
      particles = subsample(l, config_.particles_per_level);
    }
    for (int iy = 0; iy < grid.ny; ++iy) {
      for (int ix = 0; ix < grid.nx; ++ix) {
        const CellIndex c{ix, iy};
        const std::size_t k = grid.linear(c);
        const Eigen::Vector2d x = grid.cellCenter(c);
        const double snr_db = snr(x, l.position_m, l.heading_rad);  // Eq. 5.3
        m.snr_db[k] = snr_db;
        if ((x - l.position_m).squaredNorm() < r2) {
          continue;  // stand-off constraint: zero payout (Sec. 5.1.3)
        }
        if (particles.empty()) {
          m.payout_bits[k] = payoutForSnrDb(snr_db);  // Eq. 4.24 (n = 1)
        } else {
          double sum = 0.0;
          for (const auto& p : particles) {
            sum += payoutForSnrDb(snr(x, p.p, p.heading));
          }
          m.payout_bits[k] = sum / static_cast<double>(particles.size());
        }
      }
    }
  }
  return maps;
}

}  // namespace tracking_planner
