#include "search_planner/search_mission.h"

#include "search_planner/information.h"
#include "search_planner/roc.h"
#include "vehicle_sims/param_source.h"
#include "vehicle_sims/yaml_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

namespace search_planner {
void validate(const MissionConfig& c) {
  if (!(c.datum.latitude_deg >= -90.0 && c.datum.latitude_deg <= 90.0))
    throw std::invalid_argument("datum.latitude_deg must be in [-90, 90]");
  if (!(c.datum.longitude_deg >= -180.0 && c.datum.longitude_deg <= 180.0))
    throw std::invalid_argument("datum.longitude_deg must be in [-180, 180]");
  if (!std::isfinite(c.datum.altitude_m)) throw std::invalid_argument("datum.altitude_m must be finite");
  validate(c.grid);
  validate(c.qlearning);
  validate(c.energy);
  checkProbability(c.target_prior, "target_prior");
  checkNu(c.payout.nu, "payout.nu");
  if (c.sweeps < 1 || c.sweeps > 1000)
    throw std::invalid_argument("sweeps = " + std::to_string(c.sweeps) + ": must be in [1, 1000]");
  if (c.segments < 1 || c.segments > 1000)
    throw std::invalid_argument("segments = " + std::to_string(c.segments) + ": must be in [1, 1000]");
  if (c.start_cell < 0 || c.start_cell >= c.grid.nx * c.grid.ny)
    throw std::invalid_argument("start_cell = " + std::to_string(c.start_cell) + ": outside the grid");
  if (!std::isfinite(c.start_heading_rad)) throw std::invalid_argument("start_heading_rad: must be finite");
  const auto& names = plannerNames();
  if (std::find(names.begin(), names.end(), c.planner) == names.end())
    throw std::invalid_argument("planner = '" + c.planner +
                                "': unknown (qlearning, qlearning_energy, greedy, boustrophedon)");
}

namespace {
using vehicle_sims::checkKeys;
using vehicle_sims::readKey;

void readQLearning(const YAML::Node& q, QLearningConfig& c) {
  const std::string w = "qlearning";
  checkKeys(q, w,
            {"alpha", "gamma", "epsilon", "reward_gain", "eight_connected", "min_episodes", "max_episodes", "patience",
             "policy_patience", "random_starts", "tolerance", "max_steps_factor", "tie_tolerance", "consume_payouts",
             "convergence"});
  readKey(q, "alpha", c.alpha, w);
  readKey(q, "gamma", c.gamma, w);
  readKey(q, "epsilon", c.epsilon, w);
  readKey(q, "reward_gain", c.reward_gain, w);
  readKey(q, "eight_connected", c.eight_connected, w);
  readKey(q, "min_episodes", c.min_episodes, w);
  readKey(q, "max_episodes", c.max_episodes, w);
  readKey(q, "patience", c.patience, w);
  readKey(q, "policy_patience", c.policy_patience, w);
  readKey(q, "random_starts", c.random_starts, w);
  readKey(q, "tolerance", c.tolerance, w);
  readKey(q, "max_steps_factor", c.max_steps_factor, w);
  readKey(q, "tie_tolerance", c.tie_tolerance, w);
  readKey(q, "consume_payouts", c.consume_payouts, w);
  std::string convergence = toString(c.convergence);
  if (readKey(q, "convergence", convergence, w)) {
    try {
      c.convergence = convergenceFromString(convergence);
    } catch (const std::invalid_argument& e) {
      vehicle_sims::configError(w, e.what());
    }
  }
}

// One flat table of key reads per YAML section, each section checked for unknown keys first: long, not complex.
// NOLINTNEXTLINE(readability-function-size)
MissionConfig overlay(const YAML::Node& root, const MissionConfig& base) {
  MissionConfig c = base;
  if (!root || root.IsNull()) return c;
  if (!root.IsMap())
    vehicle_sims::configError("", "top level: expected a map, got " + vehicle_sims::describeYaml(root));
  checkKeys(root, "",
            {"env", "target_prior", "planner", "sweeps", "segments", "start_cell", "start_heading_rad", "datum", "grid",
             "qlearning", "energy", "payout"});
  readKey(root, "env", c.env, "");
  readKey(root, "target_prior", c.target_prior, "");
  readKey(root, "planner", c.planner, "");
  readKey(root, "sweeps", c.sweeps, "");
  readKey(root, "segments", c.segments, "");
  readKey(root, "start_cell", c.start_cell, "");
  readKey(root, "start_heading_rad", c.start_heading_rad, "");
  if (const YAML::Node d = root["datum"]) {
    checkKeys(d, "datum", {"latitude_deg", "longitude_deg", "altitude_m"});
    readKey(d, "latitude_deg", c.datum.latitude_deg, "datum");
    readKey(d, "longitude_deg", c.datum.longitude_deg, "datum");
    readKey(d, "altitude_m", c.datum.altitude_m, "datum");
  }
  if (const YAML::Node g = root["grid"]) {
    checkKeys(g, "grid", {"nx", "ny", "cell_size_m", "origin_x_m", "origin_y_m"});
    readKey(g, "nx", c.grid.nx, "grid");
    readKey(g, "ny", c.grid.ny, "grid");
    readKey(g, "cell_size_m", c.grid.cell_size_m, "grid");
    readKey(g, "origin_x_m", c.grid.origin_x_m, "grid");
    readKey(g, "origin_y_m", c.grid.origin_y_m, "grid");
  }
  if (const YAML::Node q = root["qlearning"]) readQLearning(q, c.qlearning);
  if (const YAML::Node e = root["energy"]) {
    checkKeys(e, "energy", {"turn_cost_m_per_rad", "speed_mps", "turn_time_s_per_rad"});
    readKey(e, "turn_cost_m_per_rad", c.energy.turn_cost_m_per_rad, "energy");
    readKey(e, "speed_mps", c.energy.speed_mps, "energy");
    readKey(e, "turn_time_s_per_rad", c.energy.turn_time_s_per_rad, "energy");
  }
  if (const YAML::Node p = root["payout"]) {
    checkKeys(p, "payout", {"nu", "max_passes", "snr_max", "snr_step", "prior_nodes"});
    readKey(p, "nu", c.payout.nu, "payout");
    readKey(p, "max_passes", c.payout.max_passes, "payout");
    readKey(p, "snr_max", c.payout.snr_max, "payout");
    readKey(p, "snr_step", c.payout.snr_step, "payout");
    readKey(p, "prior_nodes", c.payout.prior_nodes, "payout");
  }
  validate(c);
  return c;
}
}  // namespace

MissionConfig parseMissionConfig(const std::string& text, const MissionConfig& base) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("search config: malformed YAML: ") + e.what());
  }
  try {
    return overlay(root, base);
  } catch (const YAML::Exception& e)  // e.g. a scalar where a section (energy, payout, ...) goes
  {
    throw std::invalid_argument(std::string("search config: ") + e.what());
  }
}

MissionConfig loadMissionConfig(const std::string& path, const MissionConfig& base) {
  const YAML::Node root = vehicle_sims::loadYamlFile(path, "search config");
  try {
    return overlay(root, base);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("search config " + path + ": " + e.what());
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("search config " + path + ": " + e.what());
  }
}

namespace {
/// Shortest round-trip text of a finite double, with a decimal point (a YAML float, not an int).
std::string realText(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
}  // namespace

std::string dumpMissionConfig(const MissionConfig& c) {
  YAML::Emitter em;
  auto real = [&](const char* k, double v) { em << YAML::Key << k << YAML::Value << realText(v); };
  auto integer = [&](const char* k, int v) { em << YAML::Key << k << YAML::Value << v; };
  auto boolean = [&](const char* k, bool v) { em << YAML::Key << k << YAML::Value << v; };
  auto text = [&](const char* k, const std::string& v) {
    em << YAML::Key << k << YAML::Value << YAML::DoubleQuoted << v;
  };
  em << YAML::BeginMap;
  text("env", c.env);
  real("target_prior", c.target_prior);
  text("planner", c.planner);
  integer("sweeps", c.sweeps);
  integer("segments", c.segments);
  integer("start_cell", c.start_cell);
  real("start_heading_rad", c.start_heading_rad);
  em << YAML::Key << "grid" << YAML::Value << YAML::BeginMap;
  integer("nx", c.grid.nx);
  integer("ny", c.grid.ny);
  real("cell_size_m", c.grid.cell_size_m);
  real("origin_x_m", c.grid.origin_x_m);
  real("origin_y_m", c.grid.origin_y_m);
  em << YAML::EndMap << YAML::Key << "qlearning" << YAML::Value << YAML::BeginMap;
  real("alpha", c.qlearning.alpha);
  real("gamma", c.qlearning.gamma);
  real("epsilon", c.qlearning.epsilon);
  real("reward_gain", c.qlearning.reward_gain);
  boolean("eight_connected", c.qlearning.eight_connected);
  integer("min_episodes", c.qlearning.min_episodes);
  integer("max_episodes", c.qlearning.max_episodes);
  integer("patience", c.qlearning.patience);
  real("tolerance", c.qlearning.tolerance);
  integer("max_steps_factor", c.qlearning.max_steps_factor);
  real("tie_tolerance", c.qlearning.tie_tolerance);
  boolean("consume_payouts", c.qlearning.consume_payouts);
  em << YAML::EndMap << YAML::Key << "energy" << YAML::Value << YAML::BeginMap;
  real("turn_cost_m_per_rad", c.energy.turn_cost_m_per_rad);
  real("speed_mps", c.energy.speed_mps);
  real("turn_time_s_per_rad", c.energy.turn_time_s_per_rad);
  em << YAML::EndMap << YAML::Key << "payout" << YAML::Value << YAML::BeginMap;
  real("nu", c.payout.nu);
  integer("max_passes", c.payout.max_passes);
  real("snr_max", c.payout.snr_max);
  real("snr_step", c.payout.snr_step);
  integer("prior_nodes", c.payout.prior_nodes);
  em << YAML::EndMap << YAML::EndMap;
  return em.c_str();
}

// ---------------------------------------------------------------------------------------------
SearchMission::SearchMission(const MissionConfig& config, SearchGrid grid, std::shared_ptr<const PayoutTable> table,
                             std::uint64_t seed)
    : config_(config),
      grid_(std::move(grid)),
      table_(std::move(table)),
      optimizer_(config.payout.nu),
      energy_model_(config.energy) {
  validate(config_);
  if (!table_) throw std::invalid_argument("table: payout table must not be null");
  if (table_->config().nu != config_.payout.nu) throw std::invalid_argument("table: nu differs from payout.nu");
  if (config_.start_cell >= grid_.cellCount()) throw std::invalid_argument("start_cell: outside the SNR map's grid");
  planner_ = makePlanner(config_.planner, config_.qlearning, mixSeed(seed, 0x91a));
  const std::size_t n = static_cast<std::size_t>(grid_.cellCount());
  belief_.assign(n, config_.target_prior);
  segment_prior_ = belief_;
  planned_.assign(n, 0);
  segment_looks_.assign(n, 0);
  total_looks_.assign(n, 0);
  pose_.x_m = grid_.centreX(config_.start_cell);
  pose_.y_m = grid_.centreY(config_.start_cell);
  pose_.heading_rad = config_.start_heading_rad;
  // The budget is the boustrophedon sweeps from cell 0 heading east (the thesis study).
  budget_ = boustrophedonBudget(grid_, energy_model_, config_.sweeps);
  samples_.emplace_back();
}

bool SearchMission::segmentComplete() const { return plan_pos_ >= plan_.size(); }

bool SearchMission::finished() const { return segmentComplete() && (segment_ >= config_.segments || empty_plan_); }

int SearchMission::nextCell() const { return segmentComplete() ? -1 : plan_[plan_pos_]; }

const std::vector<int>& SearchMission::planSegment() {
  if (finished()) throw std::logic_error("planSegment: the mission has finished");
  if (!segmentComplete())
    throw std::logic_error("planSegment: the current segment has " + std::to_string(plan_.size() - plan_pos_) +
                           " looks outstanding");
  segment_prior_ = belief_;
  payout_ = PayoutMatrix(grid_, belief_, *table_);  // replan: payouts from updated beliefs
  std::fill(segment_looks_.begin(), segment_looks_.end(), 0);
  PlanRequest req;
  req.grid = &grid_;
  req.energy = &energy_model_;
  req.payout = &payout_;
  req.looks.assign(belief_.size(), 0);
  req.pose = pose_;
  req.current_cell = grid_.cellAt(pose_.x_m, pose_.y_m);
  if (req.current_cell < 0) req.current_cell = config_.start_cell;
  const double cum_allowance = budget_ * (segment_ + 1) / config_.segments;
  req.energy_allowance = std::max(0.0, cum_allowance - energy_);
  req.energy_horizon = std::max(0.0, budget_ - energy_);
  std::vector<int> plan;
  if (segment_ == 0) {
    plan.push_back(config_.start_cell);  // first look where the vehicle starts
    req.looks[static_cast<std::size_t>(config_.start_cell)] = 1;
  }
  const std::vector<int> more = planner_->plan(req);
  plan.insert(plan.end(), more.begin(), more.end());
  const PlanStats& st = planner_->stats();
  stats_total_.goals += st.goals;
  stats_total_.episodes += st.episodes;
  stats_total_.unconverged_goals += st.unconverged_goals;
  stats_total_.looping_policies += st.looping_policies;
  stats_total_.q_plans_flown += st.q_plans_flown;
  ++segment_;
  plan_ = std::move(plan);
  plan_pos_ = 0;
  empty_plan_ = plan_.empty();
  std::fill(planned_.begin(), planned_.end(), 0);
  for (int c : plan_) ++planned_[static_cast<std::size_t>(c)];
  return plan_;
}

OperatingPoint SearchMission::operatingPoint(int cell) const {
  grid_.checkCell(cell);
  const std::size_t c = static_cast<std::size_t>(cell);
  return lookOperatingPoint(optimizer_, grid_.snr(cell), segment_prior_[c], planned_[c], segment_looks_[c]);
}

void SearchMission::addDetection(const Detection& d) {
  grid_.checkCell(d.cell);
  checkProbability(d.p_d, "p_d");
  checkProbability(d.p_f, "p_f");
  const std::size_t c = static_cast<std::size_t>(d.cell);
  if (!segmentComplete() && plan_[plan_pos_] == d.cell)
    ++plan_pos_;
  else
    ++off_plan_;
  VehiclePose q;
  const MoveCost m = energy_model_.move(pose_, grid_.centreX(d.cell), grid_.centreY(d.cell), q);
  pose_ = q;
  energy_ += m.energy;
  distance_ += m.distance_m;
  time_ += m.time_s;
  ++segment_looks_[c];
  ++total_looks_[c];
  ++visits_;
  if (payout_.cells() == grid_.cellCount()) expected_ += payout_.at(d.cell, segment_looks_[c]);
  belief_[c] = bayesUpdate(belief_[c], d.detected, d.p_d, d.p_f);
  MissionSample s;
  s.time_s = time_;
  s.energy = energy_;
  s.info_bits = infoBits();
  s.expected_bits = expected_;
  s.visits = visits_;
  samples_.push_back(s);
}

double SearchMission::infoBits() const {
  const double h0 = binaryEntropy(config_.target_prior);
  double sum = 0.0;
  for (double b : belief_) sum += h0 - binaryEntropy(b);
  return sum;
}

std::vector<double> SearchMission::nextLookPayouts() const {
  std::vector<double> out(belief_.size(), 0.0);
  if (payout_.cells() != grid_.cellCount()) return out;
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = payout_.at(static_cast<int>(c), segment_looks_[c] + 1);
  return out;
}

MissionMetrics SearchMission::metrics(const std::vector<std::uint8_t>* truth) const {
  MissionMetrics m;
  m.info_bits = infoBits();
  m.expected_bits = expected_;
  m.cell_visits = visits_;
  m.energy = energy_;
  m.energy_budget = budget_;
  m.distance_m = distance_;
  m.time_s = time_;
  m.segments = segment_;
  m.off_plan_looks = off_plan_;
  m.goals = stats_total_.goals;
  m.episodes = stats_total_.episodes;
  m.unconverged_goals = stats_total_.unconverged_goals;
  m.looping_policies = stats_total_.looping_policies;
  m.q_plans_flown = stats_total_.q_plans_flown;
  if (truth) {
    if (truth->size() != belief_.size()) throw std::invalid_argument("truth: size must equal the grid's cell count");
    int correct = 0;
    for (std::size_t c = 0; c < belief_.size(); ++c) {
      const bool occ = (*truth)[c] != 0;
      const bool say = belief_[c] > 0.5;
      m.targets += occ;
      m.hits += occ && say;
      m.misses += occ && !say;
      m.false_alarms += !occ && say;
      correct += (occ == say);
    }
    m.correct_rate = belief_.empty() ? 0.0 : static_cast<double>(correct) / belief_.size();
  }
  return m;
}

MissionRun runBatchMission(const MissionConfig& config, const SearchGrid& grid,
                           std::shared_ptr<const PayoutTable> table, std::uint64_t seed) {
  SearchMission mission(config, grid, std::move(table), seed);
  RocSensor sensor(grid, placeTargets(grid.cellCount(), seed, config.target_prior), seed, config.payout.nu,
                   config.target_prior);
  MissionRun run;
  while (!mission.finished()) {
    const std::vector<int> plan = mission.planSegment();
    sensor.beginSegment(plan);
    for (int cell : plan) {
      const Look l = sensor.look(cell);
      mission.addDetection(Detection{l.cell, l.detected, l.p_d, l.p_f});
      run.visit_order.push_back(cell);
    }
  }
  run.metrics = mission.metrics(&sensor.truth());
  run.samples = mission.samples();
  return run;
}

}  // namespace search_planner
