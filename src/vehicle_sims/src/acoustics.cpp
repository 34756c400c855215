#include "vehicle_sims/acoustics.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include "vehicle_sims/angles.h"

namespace vehicle_sims {
namespace {

void requireFinite(double v, const char* name) {
  if (!std::isfinite(v)) {
    std::ostringstream os;
    os << "acoustics: parameter '" << name << "' must be finite, got " << v;
    throw std::invalid_argument(os.str());
  }
}

void requirePositive(double v, const char* name) {
  requireFinite(v, name);
  if (v <= 0.0) {
    std::ostringstream os;
    os << "acoustics: parameter '" << name << "' must be > 0, got " << v;
    throw std::invalid_argument(os.str());
  }
}

void requireNonNegative(double v, const char* name) {
  requireFinite(v, name);
  if (v < 0.0) {
    std::ostringstream os;
    os << "acoustics: parameter '" << name << "' must be >= 0, got " << v;
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

Spreading spreadingFromString(const std::string& name) {
  if (name == "spherical") return Spreading::kSpherical;
  if (name == "cylindrical") return Spreading::kCylindrical;
  if (name == "mixed") return Spreading::kMixed;
  throw std::invalid_argument("acoustics: unknown spreading '" + name + "' (expected spherical | cylindrical | mixed)");
}

std::string toString(Spreading s) {
  switch (s) {
    case Spreading::kSpherical:
      return "spherical";
    case Spreading::kCylindrical:
      return "cylindrical";
    case Spreading::kMixed:
      return "mixed";
  }
  return "unknown";
}

Absorption ainslieMcColm(double f_khz, double temperature_c, double salinity_ppt, double ph, double depth_m) {
  requirePositive(f_khz, "frequency_khz");
  requireFinite(temperature_c, "temperature_c");
  requireNonNegative(salinity_ppt, "salinity_ppt");
  requireFinite(ph, "ph");
  requireNonNegative(depth_m, "depth_m");
  const double f2sq = f_khz * f_khz;
  const double d_km = depth_m / 1000.0;
  const double t = temperature_c;
  const double s = salinity_ppt;
  // Eqs. 5.12, 5.13: relaxation frequencies [kHz].
  const double f1 = 0.78 * std::sqrt(s / 35.0) * std::exp(t / 26.0);
  const double f2 = 42.0 * std::exp(t / 17.0);
  Absorption a;
  // Eq. 5.10 (Ainslie & McColm: exp(+(pH-8)/0.56); the thesis text drops the sign).
  a.boric_db_per_km = 0.106 * f1 * f2sq / (f1 * f1 + f2sq) * std::exp((ph - 8.0) / 0.56);
  // Eq. 5.11 (f2 in the numerator; the thesis text has f1).
  a.mgso4_db_per_km = 0.52 * (1.0 + t / 43.0) * (s / 35.0) * f2 * f2sq / (f2 * f2 + f2sq) * std::exp(-d_km / 6.0);
  // Eq. 5.9.
  a.viscous_db_per_km = 4.9e-4 * f2sq * std::exp(-(t / 27.0 + d_km / 17.0));
  return a;
}

double sourceLevelDb(double power_w) {
  requirePositive(power_w, "power_w");
  return 10.0 * std::log10(power_w) + 170.8;  // Eq. 5.5
}

AspectModel aspectModelFromString(const std::string& name) {
  if (name == "facet") return AspectModel::kFacet;
  if (name == "projected") return AspectModel::kProjected;
  throw std::invalid_argument("acoustics: unknown target aspect_model '" + name + "' (expected facet | projected)");
}

double crossSectionM2(const TargetGeometry& g, double aspect_rad) {
  requireFinite(aspect_rad, "aspect_rad");
  const double s = std::sin(aspect_rad), c = std::cos(aspect_rad);
  if (g.aspect_model == AspectModel::kProjected) {
    return g.draught_m * (g.length_m * std::abs(s) + g.beam_m * std::abs(c));
  }
  return g.draught_m * (g.length_m * s * s + g.beam_m * c * c);
}

double targetStrengthDb(const TargetGeometry& g, double aspect_rad) {
  return 10.0 * std::log10(crossSectionM2(g, aspect_rad) / (4.0 * kPi));  // Eq. 5.6
}

void AcousticConfig::validate() const {
  requirePositive(frequency_khz, "frequency_khz");
  requirePositive(power_w, "power_w");
  requireFinite(temperature_c, "temperature_c");
  requireNonNegative(salinity_ppt, "salinity_ppt");
  requireFinite(ph, "ph");
  requireNonNegative(depth_m, "depth_m");
  requireFinite(noise_level_db, "noise_level_db");
  requirePositive(transition_range_m, "transition_range_m");
  if (!std::isnan(absorption_override_db_per_km)) {
    requireNonNegative(absorption_override_db_per_km, "absorption_override_db_per_km");
  }
  requirePositive(target.length_m, "target.length_m");
  requirePositive(target.beam_m, "target.beam_m");
  requirePositive(target.draught_m, "target.draught_m");
  if (!std::isnan(target.broadside_ts_db)) requireFinite(target.broadside_ts_db, "target.broadside_ts_db");
}

AcousticModel::AcousticModel(const AcousticConfig& config) : config_(config) {
  config_.validate();
  absorption_ =
      ainslieMcColm(config_.frequency_khz, config_.temperature_c, config_.salinity_ppt, config_.ph, config_.depth_m);
  alpha_db_per_km_ =
      std::isnan(config_.absorption_override_db_per_km) ? absorption_.total() : config_.absorption_override_db_per_km;
  sl_db_ = vehicle_sims::sourceLevelDb(config_.power_w);
  if (!std::isnan(config_.target.broadside_ts_db)) {
    ts_offset_db_ = config_.target.broadside_ts_db - vehicle_sims::targetStrengthDb(config_.target, kPi / 2.0);
  }
}

double AcousticModel::transmissionLossDb(double range_m) const {
  requireFinite(range_m, "range_m");
  const double r = std::max(range_m, 1.0);
  double spreading = 0.0;
  switch (config_.spreading) {
    case Spreading::kSpherical:
      spreading = 20.0 * std::log10(r);
      break;  // Eq. 5.7
    case Spreading::kCylindrical:
      spreading = 10.0 * std::log10(r);
      break;  // Eq. 5.8
    case Spreading::kMixed: {
      const double r0 = config_.transition_range_m;
      spreading = r <= r0 ? 20.0 * std::log10(r) : 20.0 * std::log10(r0) + 10.0 * std::log10(r / r0);
      break;
    }
  }
  return spreading + alpha_db_per_km_ * r / 1000.0;
}

double AcousticModel::targetStrengthDb(double aspect_rad) const {
  return vehicle_sims::targetStrengthDb(config_.target, aspect_rad) + ts_offset_db_;
}

double AcousticModel::activeSnrDb(double range_m, double aspect_rad) const {
  return sl_db_ + targetStrengthDb(aspect_rad) - 2.0 * transmissionLossDb(range_m) - config_.noise_level_db;  // Eq. 5.3
}

double AcousticModel::oneWaySnrDb(double range_m) const {
  return sl_db_ - transmissionLossDb(range_m) - config_.noise_level_db;  // Eq. 5.4
}

double aspectAngleRad(double target_x, double target_y, double target_heading_rad, double observer_x,
                      double observer_y) {
  const double dx = observer_x - target_x;
  const double dy = observer_y - target_y;
  if (dx == 0.0 && dy == 0.0) return kPi / 2.0;
  const double los = std::atan2(dy, dx);
  double d = std::remainder(los - target_heading_rad, 2.0 * kPi);  // (-pi, pi]
  return std::abs(d);
}

}  // namespace vehicle_sims
