#pragma once
// Config parsers of the navigation sensors (model/ins.h, model/fads.h), their
// noise generators (model/seeded_noise.h) and the nose-cap heating
// (model/heating.h). Every object is checked with expect_only; every error is
// a ConfigError naming the JSON path, e.g.
//     config error: /ins/gyro/damping_ratio/2: expected a number in [1e-06, 10], got 0
// No section reads a data file; base_directory is taken for the common
// parser signature and is unused.
//
// Per-axis values ("per axis" below) are a number (same on every axis) or an
// array of 3 numbers [x, y, z] in body axes.
//
// Noise generator object (parse_seeded_noise):
//   seed               integer in [0, 2^63 - 1]     required
//   sample_interval_s  [s] in [1e-5, 1e3]           required
//   duration_s         [s] in [sample_interval_s, 1e7], at most 2.5e7 samples (duration / interval)   required
//
// INS section (parse_ins), every key optional, defaults of InsParameters:
//   gyro {
//     natural_frequency_rad_s  per axis, [1e-3, 1e5]
//     damping_ratio            per axis, [1e-6, 10]
//     bias_rad_s               per axis, [-1, 1]
//     scale_factor             per axis, [-0.5, 0.5]  (fractional, 0 = perfect)
//     noise { standard_deviation_rad_s per axis [0, 1], generator {noise generator} }
//   }
//   accelerometer {
//     bias_m_s2                per axis, [-100, 100]
//     scale_factor             per axis, [-0.5, 0.5]
//     lag_time_constant_s      per axis, [1e-6, 10]; absent = no lag (no state)
//     noise { standard_deviation_m_s2 per axis [0, 100], generator {noise generator} }
//   }
//   nav_quaternion_norm_gain_1_s  [1/s] in [0, 100]
//   absolute_tolerance { gyro_rate, gyro_rate_dot, nav_quaternion, accel_lag }  each in [1e-15, 1e6]
//
// FADS section (parse_fads), every key optional (default: no error):
//   mach             { bias,     scale_factor, noise_standard_deviation }      [-], bias in [-1, 1]
//   alpha, beta      { bias_rad, scale_factor, noise_standard_deviation_rad }  bias in [-0.2, 0.2]
//   dynamic_pressure { bias_Pa,  scale_factor, noise_standard_deviation_Pa }   bias in [-1e5, 1e5]
//   noise_generator  {noise generator}; required if a standard deviation is > 0
//   (scale factors in [-0.5, 0.5]; standard deviations >= 0 and at most the bias bound)
//
// Navigation file (parse_navigation, config/wbrv/navigation.json):
//   provenance (string, documentation only), ins (required), fads (optional).
//
// Heating section (parse_heating, config/wbrv/heating.json):
//   provenance                 string, documentation only
//   correlation                sutton_graves | tauber | detra_kemp_riddell   (default sutton_graves)
//   nose_radius_m              [m] in [1e-3, 10]                              required
//   wall_enthalpy_ratio        [-] in [0, 0.99]                               (default 0, cold wall)
//   sutton_graves      { k_kg0.5_per_m }                                      (default 1.7415e-4)
//   tauber             { c_kg0.5_per_m }                                      (default 1.83e-4)
//   detra_kemp_riddell { c_W_per_m1.5, reference_density_kg_m3, reference_speed_m_s, speed_exponent }
//   heat_load_absolute_tolerance_J_m2  in [1e-12, 1e6]                        (default 1)

#include <optional>
#include <string>

#include "io/config_reader.h"
#include "model/fads.h"
#include "model/heating.h"
#include "model/ins.h"
#include "model/seeded_noise.h"

namespace rlvsim {

struct NavigationParameters {
  InsParameters ins;
  std::optional<FadsParameters> fads;  ///< absent: no FADS on board
};

/// A noise generator object; channels is left at 1 (the sensor model sets it).
SeededNoiseParameters parse_seeded_noise(const ConfigNode& node, const std::string& base_directory);
InsParameters parse_ins(const ConfigNode& node, const std::string& base_directory);
FadsParameters parse_fads(const ConfigNode& node, const std::string& base_directory);
NavigationParameters parse_navigation(const ConfigNode& node, const std::string& base_directory);
HeatingParameters parse_heating(const ConfigNode& node, const std::string& base_directory);

}  // namespace rlvsim
