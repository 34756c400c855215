#pragma once
/**
 * @file acoustics.h
 * @brief Sonar equation for active ranging and one-way acoustic communication
 *        (thesis Sec. 5.1.2, Eqs. 5.3-5.13). ROS-free.
 *
 * Units: ranges in metres at the API (converted to km inside the absorption term),
 * levels in dB (re 1 uPa @ 1 m), frequency in kHz, temperature in deg C, salinity in ppt,
 * depth in metres at the API (km inside the Ainslie & McColm formulas), angles in radians.
 */

#include <cmath>
#include <limits>
#include <string>

namespace vehicle_sims {

/** Geometric spreading law used in the transmission loss. */
enum class Spreading {
  kSpherical,    ///< Eq. 5.7: 20 log10 R
  kCylindrical,  ///< Eq. 5.8: 10 log10 R (pure, from 1 m)
  kMixed,        ///< spherical to `transition_range_m` (water depth), cylindrical beyond
};

/** Parse "spherical" | "cylindrical" | "mixed"; throws std::invalid_argument naming the value. */
Spreading spreadingFromString(const std::string& name);
/** Inverse of spreadingFromString(). */
std::string toString(Spreading s);

/** Ainslie & McColm (1998) absorption components [dB/km] (Eqs. 5.9-5.11, notes' corrections). */
struct Absorption {
  double viscous_db_per_km = 0.0;  ///< Eq. 5.9
  double boric_db_per_km = 0.0;    ///< Eq. 5.10 (exp(+(pH-8)/0.56), see thesis notes)
  double mgso4_db_per_km = 0.0;    ///< Eq. 5.11 (f2 in the numerator, see thesis notes)
  double total() const { return viscous_db_per_km + boric_db_per_km + mgso4_db_per_km; }
};

/**
 * Ainslie & McColm absorption, Eqs. 5.9-5.13.
 * @param f_khz frequency [kHz] (> 0)
 * @param temperature_c water temperature T [deg C]
 * @param salinity_ppt salinity S [ppt] (>= 0)
 * @param ph acidity pH
 * @param depth_m depth D [m] (>= 0; converted to km)
 * @throws std::invalid_argument for a non-positive frequency, negative salinity/depth or NaN.
 */
Absorption ainslieMcColm(double f_khz, double temperature_c, double salinity_ppt, double ph, double depth_m);

/** Source level [dB re 1 uPa @ 1 m] of a projector of electrical power `power_w` [W], Eq. 5.5. */
double sourceLevelDb(double power_w);

/** How the effective cross-section sigma of Eq. 5.6 depends on the aspect angle a. */
enum class AspectModel {
  /** Facet (specular) weighting: each vertical face of area A_f at incidence theta_f adds
   *  A_f cos^2(theta_f): sigma = D (L sin^2 a + B cos^2 a). Maximum exactly broadside. */
  kFacet,
  /** Silhouette: sigma = D (L |sin a| + B |cos a|); maximum slightly off broadside
   *  (tan a = L / B, +0.03 dB for the Victoria class). */
  kProjected,
};

/** Parse "facet" | "projected"; throws std::invalid_argument naming the value. */
AspectModel aspectModelFromString(const std::string& name);

/** Box-shaped target (thesis: Victoria-class submarine as a 70.86 x 7.6 x 5.5 m prism). */
struct TargetGeometry {
  AspectModel aspect_model = AspectModel::kFacet;
  double length_m = 70.86;
  double beam_m = 7.6;
  double draught_m = 5.5;
  /**
   * If finite, the whole TS(aspect) curve is shifted so that its broadside value equals
   * this [dB] (the thesis quotes 25 dB as typical broadside TS for Fig. 5.7). NaN (default):
   * Eq. 5.6 with the prism's projected area, ~14.9 dB broadside.
   */
  double broadside_ts_db = std::numeric_limits<double>::quiet_NaN();
};

/**
 * Effective cross-section sigma [m^2] of the prism seen horizontally at `aspect_rad`, the angle
 * between the target's longitudinal axis and the line of sight (0 = bow-on, pi/2 = broadside),
 * per `g.aspect_model` (see AspectModel). Broadside both models give L D, bow-on B D.
 */
double crossSectionM2(const TargetGeometry& g, double aspect_rad);

/** Target strength [dB], Eq. 5.6: TS = 10 log10(sigma / 4 pi) with sigma = crossSectionM2(). */
double targetStrengthDb(const TargetGeometry& g, double aspect_rad);

/** Full acoustic environment of one trial (defaults: thesis Sec. 5.2.1, WHOI micromodem). */
struct AcousticConfig {
  double frequency_khz = 24.0;   ///< carrier f_c [kHz]
  double power_w = 100.0;        ///< transmit power P [W] -> SL 190.8 dB
  double temperature_c = 10.0;   ///< T [deg C]
  double salinity_ppt = 35.0;    ///< S [ppt]
  double ph = 8.0;               ///< pH
  double depth_m = 40.0;         ///< depth D used in the absorption [m]
  double noise_level_db = 55.0;  ///< ambient NL [dB]
  Spreading spreading = Spreading::kSpherical;
  double transition_range_m = 40.0;  ///< kMixed: spherical->cylindrical range [m] (water depth)
  /** If finite, overrides the Ainslie & McColm absorption [dB/km] (sensitivity studies). */
  double absorption_override_db_per_km = std::numeric_limits<double>::quiet_NaN();
  TargetGeometry target;
  /** Throws std::invalid_argument naming the first bad field. */
  void validate() const;
};

/** Sonar equation, Eqs. 5.3-5.8, with the absorption cached at construction. */
class AcousticModel {
 public:
  /** @throws std::invalid_argument if the config is invalid. */
  explicit AcousticModel(const AcousticConfig& config);

  const AcousticConfig& config() const { return config_; }
  /** SL [dB], Eq. 5.5. */
  double sourceLevelDb() const { return sl_db_; }
  /** Total absorption coefficient alpha [dB/km] (Eqs. 5.9-5.13 or the override). */
  double absorptionDbPerKm() const { return alpha_db_per_km_; }
  /** Absorption components [dB/km]. */
  const Absorption& absorption() const { return absorption_; }
  /** Transmission loss [dB] one way over `range_m` [m], Eqs. 5.7/5.8; ranges < 1 m clamp to 1 m. */
  double transmissionLossDb(double range_m) const;
  /** Target strength [dB] at aspect `aspect_rad`, Eq. 5.6 (+ optional broadside calibration). */
  double targetStrengthDb(double aspect_rad) const;
  /** Active (two-way) SNR [dB], Eq. 5.3: SL + TS - 2 TL - NL. */
  double activeSnrDb(double range_m, double aspect_rad) const;
  /** One-way communication SNR [dB], Eq. 5.4: SL - TL - NL. */
  double oneWaySnrDb(double range_m) const;

 private:
  AcousticConfig config_;
  Absorption absorption_;
  double alpha_db_per_km_ = 0.0;
  double sl_db_ = 0.0;
  double ts_offset_db_ = 0.0;
};

/**
 * Aspect angle [rad, 0..pi] of a target with heading `target_heading_rad` (ENU) seen from
 * `observer` at `target`: the angle between the target's axis and the line of sight.
 */
double aspectAngleRad(double target_x, double target_y, double target_heading_rad, double observer_x,
                      double observer_y);

/** dB -> linear power ratio. */
inline double dbToLinear(double db) { return std::pow(10.0, db / 10.0); }

}  // namespace vehicle_sims
