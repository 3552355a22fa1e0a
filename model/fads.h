#pragma once
// Fads: the flush air data system of paper section 3.9, as a sensor error
// model on the true air data: it returns sensed Mach number, angle of attack,
// sideslip and dynamic pressure with a bias, a scale-factor error and optional
// smooth noise per quantity.
//
// Equations, for each quantity x in (Mach, alpha, beta, q):
//   x_s = (1 + s_x) x + b_x + sigma_x n_x(t)
// n_x is a unit-variance channel of one SeededNoise with 4 channels, in the
// order Mach, alpha, beta, q (model/seeded_noise.h).
//
// Inputs: true Mach [-], alpha [rad], beta [rad], dynamic pressure [Pa] (as
// from model/air_data.h) and t [s] for the noise. Output: FadsMeasurement.
// Parameters (FadsParameters, config /fads/..., see sim/config/navigation_config.h):
// per quantity bias b [unit of x], scale factor s > -1 [-] (fractional error,
// 0 = perfect), noise standard deviation sigma >= 0 [unit of x]; the noise
// generator (required if any sigma > 0).
//
// Assumptions and limits: the real FADS estimates air data from a matrix of
// nose-cap pressure ports through an onboard algorithm; that algorithm, its
// pressure model and its validity range (FADS is used in re-entry only,
// section 3.9) are not modelled: this is an output-error model. There is no
// state and no discrete logic; switching between INS-only and FADS+INS air
// data belongs to the caller's phase logic. Pure and const.

#include <cstddef>
#include <optional>

#include "model/seeded_noise.h"

namespace rlvsim {

/// Error model of one air-data quantity.
struct FadsChannelParameters {
  double bias = 0.0;                      ///< [unit of the quantity] b
  double scale_factor = 0.0;              ///< [-] s, fractional
  double noise_standard_deviation = 0.0;  ///< [unit of the quantity] sigma
};

struct FadsParameters {
  FadsChannelParameters mach;               ///< units [-]
  FadsChannelParameters alpha;              ///< units [rad]
  FadsChannelParameters beta;               ///< units [rad]
  FadsChannelParameters dynamic_pressure;   ///< units [Pa]
  std::optional<SeededNoiseParameters> noise;  ///< generator (channels set to 4)
};

struct FadsMeasurement {
  double mach = 0.0;                 ///< [-] sensed Mach number
  double alpha_rad = 0.0;            ///< [rad] sensed angle of attack
  double beta_rad = 0.0;             ///< [rad] sensed sideslip
  double dynamic_pressure_Pa = 0.0;  ///< [Pa] sensed dynamic pressure
};

class Fads {
 public:
  /// Noise channel indices.
  static constexpr std::size_t kMachChannel = 0, kAlphaChannel = 1, kBetaChannel = 2, kDynamicPressureChannel = 3;

  /// Validates (std::invalid_argument naming the quantity and parameter) and
  /// draws the noise record.
  explicit Fads(const FadsParameters& parameters);

  /// Sensed air data at t [s] from the true values.
  FadsMeasurement measure(double t_s, double true_mach, double true_alpha_rad, double true_beta_rad,
                          double true_dynamic_pressure_Pa) const;

  const FadsParameters& parameters() const { return parameters_; }

 private:
  double channel(double t_s, std::size_t index, const FadsChannelParameters& c, double true_value) const;

  FadsParameters parameters_;
  std::optional<SeededNoise> noise_;
};

}  // namespace rlvsim
