#include "search_planner/search_grid.h"

#include "search_planner/roc.h"
#include "vehicle_sims/param_source.h"
#include "vehicle_sims/yaml_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace search_planner {
void validate(const GridConfig& g) {
  if (g.nx < 1 || g.nx > 1000) throw std::invalid_argument("nx = " + std::to_string(g.nx) + ": must be in [1, 1000]");
  if (g.ny < 1 || g.ny > 1000) throw std::invalid_argument("ny = " + std::to_string(g.ny) + ": must be in [1, 1000]");
  if (static_cast<long>(g.nx) * g.ny > kMaxCells)
    throw std::invalid_argument("nx * ny = " + std::to_string(static_cast<long>(g.nx) * g.ny) +
                                " cells: above the planner cap kMaxCells = " + std::to_string(kMaxCells));
  if (g.nx * g.ny < 2) throw std::invalid_argument("nx * ny = 1: a search grid needs at least 2 cells");
  if (!std::isfinite(g.cell_size_m) || g.cell_size_m <= 0.0 || g.cell_size_m > kMaxCellSizeM) {
    std::ostringstream os;
    os << "cell_size_m = " << g.cell_size_m << ": must be in (0, " << kMaxCellSizeM << "] m";
    throw std::invalid_argument(os.str());
  }
  if (!std::isfinite(g.origin_x_m) || !std::isfinite(g.origin_y_m) || std::fabs(g.origin_x_m) > 1e9 ||
      std::fabs(g.origin_y_m) > 1e9)
    throw std::invalid_argument("origin_x_m/origin_y_m: must be finite, |origin| <= 1e9 m");
}

SearchGrid::SearchGrid(const GridConfig& config, std::vector<double> snr) : config_(config), snr_(std::move(snr)) {
  validate(config_);
  if (static_cast<int>(snr_.size()) != cellCount())
    throw std::invalid_argument("snr: map has " + std::to_string(snr_.size()) + " cells, grid has " +
                                std::to_string(cellCount()));
  for (double s : snr_) checkSnr(s, "snr");
}

void SearchGrid::checkCell(int cell) const {
  if (cell < 0 || cell >= cellCount())
    throw std::out_of_range("cell = " + std::to_string(cell) + ": outside the " + std::to_string(nx()) + "x" +
                            std::to_string(ny()) + " grid");
}

double SearchGrid::centreX(int cell) const { return config_.origin_x_m + (ix(cell) + 0.5) * config_.cell_size_m; }

double SearchGrid::centreY(int cell) const { return config_.origin_y_m + (iy(cell) + 0.5) * config_.cell_size_m; }

int SearchGrid::cellAt(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) return -1;
  const double fx = std::floor((x - config_.origin_x_m) / config_.cell_size_m);
  const double fy = std::floor((y - config_.origin_y_m) / config_.cell_size_m);
  if (fx < 0 || fy < 0 || fx >= config_.nx || fy >= config_.ny) return -1;
  return index(static_cast<int>(fx), static_cast<int>(fy));
}

namespace {
bool endsWith(const std::string& s, const std::string& suf) {
  return s.size() >= suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0;
}

std::string yamlAt(const std::string& path, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return "env file " + path + ": row " + std::to_string(m.line + 1) + ", column " + std::to_string(m.column + 1);
}

double checkedSnr(double v, const std::string& at);

std::vector<double> readYaml(const std::string& path, GridConfig& grid) {
  const YAML::Node root = vehicle_sims::loadYamlFile(path, "env file");
  if (!root || root.IsNull()) throw std::invalid_argument("env file " + path + ": empty");
  if (!root.IsMap()) throw std::invalid_argument(yamlAt(path, root) + ": top level must be a map");
  vehicle_sims::readKey(root, "nx", grid.nx, "env file " + path + ":");
  vehicle_sims::readKey(root, "ny", grid.ny, "env file " + path + ":");
  vehicle_sims::readKey(root, "cell_size_m", grid.cell_size_m, "env file " + path + ":");
  vehicle_sims::readKey(root, "origin_x_m", grid.origin_x_m, "env file " + path + ":");
  vehicle_sims::readKey(root, "origin_y_m", grid.origin_y_m, "env file " + path + ":");
  const YAML::Node list = root["snr"];
  if (!list || !list.IsSequence()) throw std::invalid_argument("env file " + path + ": missing list 'snr'");
  std::vector<double> snr;
  for (const auto& v : list) {
    const std::size_t k = snr.size();
    const std::string cell = " (snr[" + std::to_string(k) + "], grid row " +
                             std::to_string(k / static_cast<std::size_t>(std::max(grid.nx, 1)) + 1) + ", column " +
                             std::to_string(k % static_cast<std::size_t>(std::max(grid.nx, 1)) + 1) + ")";
    const double x = vehicle_sims::valueAs<double>(v, "env file " + path + cell + ": SNR");
    snr.push_back(checkedSnr(x, yamlAt(path, v) + cell));
  }
  return snr;
}

std::string where(const std::string& path, int row, int col) {
  return "env file " + path + ": row " + std::to_string(row) + ", column " + std::to_string(col);
}

double checkedSnr(double v, const std::string& at) {
  // (declared above for the YAML reader)
  if (!std::isfinite(v) || v < 0.0)
    throw std::invalid_argument(at + ": SNR " + std::to_string(v) + " must be finite and >= 0");
  return v;
}

std::vector<double> readCsv(const std::string& path, GridConfig& grid) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("env file " + path + ": cannot open");
  std::vector<double> snr;
  std::string line;
  int rows = 0, cols = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    ++rows;  // 1-based data row (comment and blank lines not counted); row 1 = iy 0 = south
    std::stringstream ss(line);
    std::string tok;
    int c = 0;
    while (std::getline(ss, tok, ',')) {
      ++c;
      const std::size_t b = tok.find_first_not_of(" \t\r");
      const std::string t = b == std::string::npos ? "" : tok.substr(b, tok.find_last_not_of(" \t\r") - b + 1);
      char* end = nullptr;
      const double v = t.empty() ? 0.0 : std::strtod(t.c_str(), &end);
      if (t.empty() || end != t.c_str() + t.size())
        throw std::invalid_argument(where(path, rows, c) + ": malformed number '" + tok + "'");
      snr.push_back(checkedSnr(v, where(path, rows, c)));
    }
    if (!line.empty() && line.find_last_not_of(" \t\r") != std::string::npos &&
        line[line.find_last_not_of(" \t\r")] == ',')
      throw std::invalid_argument(where(path, rows, c + 1) + ": empty value after a trailing comma");
    if (cols >= 0 && c != cols)
      throw std::invalid_argument(where(path, rows, std::min(c, cols) + 1) + ": row has " + std::to_string(c) +
                                  " values, row 1 has " + std::to_string(cols));
    cols = c;
  }
  if (rows == 0) throw std::invalid_argument("env file " + path + ": empty (no SNR rows)");
  grid.nx = cols;
  grid.ny = rows;
  return snr;
}
}  // namespace

std::vector<double> makeSnrMap(const std::string& env, GridConfig& grid) {
  validate(grid);
  const int n = grid.nx * grid.ny;
  std::vector<double> snr;
  if (env == "snr3")
    snr.assign(static_cast<std::size_t>(n), 3.0);
  else if (env == "snr1")
    snr.assign(static_cast<std::size_t>(n), 1.0);
  else if (env == "gradient") {
    snr.resize(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      const int ix = c % grid.nx;
      snr[c] = grid.nx > 1 ? 0.3 + 2.7 * ix / (grid.nx - 1.0) : 3.0;
    }
  } else if (env == "zoned") {
    snr.resize(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      const int bx = (c % grid.nx) / 4, by = (c / grid.nx) / 4;
      snr[c] = ((bx + by) % 2 == 0) ? 3.0 : 1.0;
    }
  } else if (env == "stripes" || env == "checker") {
    // Good (SNR 3) and poor (SNR 0.3) seabed alternating: 2-cell-wide columns, or single cells.
    snr.resize(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      const int ix = c % grid.nx, iy = c / grid.nx;
      const bool good = env == "stripes" ? (ix / 2) % 2 == 1 : (ix + iy) % 2 == 1;
      snr[c] = good ? 3.0 : 0.3;
    }
  } else if (env == "random" || env.rfind("random:", 0) == 0) {
    std::uint64_t map_seed = 7;
    if (env.size() > 7) {
      try {
        std::size_t used = 0;
        map_seed = std::stoull(env.substr(7), &used);
        if (used != env.size() - 7) throw std::invalid_argument("trailing characters");
      } catch (const std::exception&) {
        throw std::invalid_argument("env = " + env + ": expected random:SEED with an integer SEED");
      }
    }
    std::mt19937_64 rng(map_seed);
    snr.resize(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) snr[c] = 3.0 * uniform01(rng());
  } else if (endsWith(env, ".yaml") || endsWith(env, ".yml"))
    snr = readYaml(env, grid);
  else if (endsWith(env, ".csv"))
    snr = readCsv(env, grid);
  else
    throw std::invalid_argument("env = '" + env +
                                "': unknown (snr3, snr1, gradient, zoned, stripes, checker, random[:SEED], "
                                "*.yaml, *.csv)");
  validate(grid);
  if (static_cast<int>(snr.size()) != grid.nx * grid.ny)
    throw std::invalid_argument("env " + env + ": snr has " + std::to_string(snr.size()) +
                                " values, grid needs nx*ny = " + std::to_string(grid.nx * grid.ny));
  return snr;
}

SearchGrid makeSearchGrid(const std::string& env, const GridConfig& grid) {
  GridConfig g = grid;
  std::vector<double> snr = makeSnrMap(env, g);
  return SearchGrid(g, std::move(snr));
}

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double uniform01(std::uint64_t draw) { return static_cast<double>(draw >> 11) * 0x1.0p-53; }

std::vector<std::uint8_t> placeTargets(int cell_count, std::uint64_t seed, double occupancy_prior) {
  checkProbability(occupancy_prior, "target_prior");
  if (cell_count < 0) throw std::invalid_argument("cell_count: must be >= 0");
  std::mt19937_64 rng(mixSeed(seed, 0x7a77));
  std::vector<std::uint8_t> truth(static_cast<std::size_t>(cell_count));
  for (auto& t : truth) t = uniform01(rng()) < occupancy_prior ? 1 : 0;
  return truth;
}

std::unique_ptr<SearchGrid> loadSearchGrid(const vehicle_sims::ParamSource& p) {
  GridConfig g;
  p.get("nx", &g.nx);
  p.get("ny", &g.ny);
  p.get("cell_size_m", &g.cell_size_m);
  p.get("origin_x_m", &g.origin_x_m);
  p.get("origin_y_m", &g.origin_y_m);
  std::vector<double> snr;
  if (p.get("snr", &snr)) {
    if (snr.size() == 1) snr.assign(static_cast<std::size_t>(std::max(0, g.nx * g.ny)), snr[0]);
  } else {
    std::string env = "snr3";
    p.get("snr_env", &env);
    snr = makeSnrMap(env, g);
  }
  return std::make_unique<SearchGrid>(g, snr);
}

}  // namespace search_planner
