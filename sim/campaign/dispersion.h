#pragma once
// The dispersion spec of a Monte Carlo campaign (section "dispersion" of a
// campaign file) and the sampling of one run's inputs from (base seed, run
// index) alone, so that any run can be re-run by itself and nothing depends on
// how many workers a campaign has (sim/campaign/campaign.h).
//
//   dispersion {
//     runs        number of runs (> 0)                           default 100
//     base_seed   unsigned 64-bit integer                        default 1
//     parameters [ { path          JSON pointer (RFC 6901) into the mission config,
//                                  e.g. "/mission/separation_dynamic_pressure_Pa",
//                                  "/mission/navigation/ins/gyro/bias_rad_s/1"
//                    distribution  "normal" {mean, sigma >= 0}
//                                  | "truncated_normal" {mean, sigma > 0, min < max}
//                                  | "uniform" {min < max}
//                    mode          "set" (replace the value) | "scale" (multiply the
//                                  nominal) | "offset" (add to the nominal); default "set"
//                    description   optional text } ]
//     correlations [ {a, b: parameter indices, rho in [-1, 1]} ]   optional
//     solver      object merged (RFC 7386) into the mission's /solver for every
//                 run of the campaign, the nominal included, e.g.
//                 {"rtol": 1e-6}: a campaign's statistics need less accuracy
//                 per run than a reference trajectory (make_campaign); its
//                 "description" (why) is not merged            optional
//     description, provenance   optional text
//   }
//
// Sampling. Run k's seed is s_k = SplitMix64(base_seed, k); parameter i's
// stream is std::mt19937_64 seeded by SplitMix64(s_k, i), whose raw 64-bit
// output the C++ standard defines exactly. Its first output gives a uniform
// u = (top 53 bits + 0.5) 2^-53 in (0, 1), mapped to a standard normal by the
// inverse normal CDF (Wichura 1988, AS 241 PPND16, relative accuracy 1e-16).
// libstdc++'s std::normal_distribution is not used: the standard leaves the
// algorithms of the distributions to the implementation, so their values differ
// between standard libraries; this way only the C library's log, sqrt and erfc
// (the last ulp, if at all) can differ between platforms.
//
// Correlations (Gaussian copula): the independent normals z are correlated by
// w = L z, L the Cholesky factor of the correlation matrix R (R_ii = 1, R_ab =
// R_ba = rho); a non-positive-definite R is a ConfigError naming
// /dispersion/correlations. Each w_i is then mapped to its distribution:
// normal: mean + sigma w; uniform: min + (max - min) Phi(w); truncated normal:
// the inverse CDF of the normal restricted to [min, max] at Phi(w). rho is
// therefore exactly the correlation of two normals; for two uniforms the
// linear correlation is (6 / pi) asin(rho / 2) (at most 0.018 below rho).
//
// What can be dispersed: any number the mission config holds. The WBRV
// mission config (config/wbrv/mission.json) writes out, at their nominal
// values, the keys that exist for dispersions (defaults leave the nominal
// flight bit for bit):
//   /mission/motor/thrust_scale, burn_rate_scale          model/solid_motor.h (F = s k F0(k t),
//                                                          burn time T0 / k, same impulse)
//   /mission/motor/thrust_misalignment_rad/<0|1>          [rad] pitch, yaw
//   /mission/<stack_mass|winged_body_mass>/cg_offset_body_m/<0..2>, inertia_scale
//                                                          model/mass_properties.h
//   /mission/stack_aero/uncertainty/<CA|CN|CS|Cm|Cl>/<scale|offset>, cp_shift_m
//                                                          model/ascent_aero.h
//   /mission/winged_body_aero/uncertainty/<CL|CD|CS|Cl|Cm|Cn>/<scale|offset>
//                                                          model/winged_body_aero.h (also the
//                                                          control derivatives and trim)
//   /initial/attitude_offset_rad/<0..2>, omega_offset_body_rad_s/<0..2>
//                                                          sim/config/sim_config.h (pad attitude, rate)
//   /wind/scale; /wind/perturbation/<north|east>_amplitudes/<m>   model/wind_perturbation.h
//                                                          (standard normals, mode "set")
// and, already numbers of their sections: sensor biases and scale factors
// (/mission/navigation/ins/..., /mission/navigation/fads/..., navigation.json),
// actuator bandwidths (/mission/actuators/actuators/<i>/natural_frequency_rad_s,
// actuators.json), separation q, launch azimuth, fin and booster data.
// config/wbrv/dispersion.json disperses all of them.
//
// Applying a sample (apply_dispersion): the value at the pointer becomes the
// sample ("set"), nominal x sample ("scale") or nominal + sample ("offset").
// A pointer that passes through a sub-section named as a file ("gnc":
// "gnc.json", sim/config/config_section.h) inlines that file into the config first;
// every string in the inlined JSON that names an existing file relative to the
// sub-section file's folder is rewritten to its absolute path, so the data
// files it names (steering and alpha tables, nested sections) resolve as
// before although the section now sits in the top-level config. A pointer
// that does not exist, or whose value is not a number, is a ConfigError
// naming /dispersion/parameters/<i>/path.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "io/config_reader.h"

namespace rlvsim {

enum class DispersionDistribution { kNormal, kTruncatedNormal, kUniform };
enum class DispersionMode { kSet, kScale, kOffset };

struct DispersionParameter {
  std::string path;  ///< JSON pointer into the mission config
  DispersionDistribution distribution = DispersionDistribution::kNormal;
  double mean = 0.0;   ///< normal, truncated normal
  double sigma = 0.0;  ///< [units of the value] normal, truncated normal (before truncation)
  double min = 0.0;    ///< truncated normal, uniform
  double max = 0.0;    ///< truncated normal, uniform
  DispersionMode mode = DispersionMode::kSet;
};

struct DispersionCorrelation {
  std::size_t a = 0, b = 0;  ///< parameter indices
  double rho = 0.0;          ///< [-] correlation coefficient of the underlying normals
};

struct DispersionSpec {
  long runs = 100;
  std::uint64_t base_seed = 1;
  std::vector<DispersionParameter> parameters;
  std::vector<DispersionCorrelation> correlations;
  Eigen::MatrixXd cholesky;  ///< lower-triangular L with L L^T = R (identity without correlations)
  nlohmann::json solver = nlohmann::json::object();  ///< merged into /solver of every run (empty: none)
  nlohmann::json source;     ///< the section as read
};

/// Parses a "dispersion" section (node path e.g. "/dispersion").
DispersionSpec parse_dispersion(const ConfigNode& node);

/// SplitMix64 (Steele, Lea, Flood 2014) of a ^ golden-ratio-spread b: the seed of stream b of a.
std::uint64_t splitmix64_combine(std::uint64_t a, std::uint64_t b);
/// Seed of run `run_index` (the "seed" column of a campaign).
std::uint64_t run_seed(std::uint64_t base_seed, std::uint64_t run_index);
/// Standard normal quantile Phi^-1(p), 0 < p < 1 (AS 241 PPND16).
double normal_quantile(double p);
/// Standard normal CDF Phi(x).
double normal_cdf(double x);

/// The sampled value of every parameter (same order) of run `run_index`:
/// depends on spec.base_seed and run_index only.
std::vector<double> sample_run(const DispersionSpec& spec, std::uint64_t run_index);

/// The config with every parameter's sample applied (see the file comment).
/// base_directory is the config's folder (for sub-section files).
nlohmann::json apply_dispersion(nlohmann::json config, const std::string& base_directory, const DispersionSpec& spec,
                                const std::vector<double>& samples);

/// Throws the ConfigError of apply_dispersion for the first bad path, without running anything.
void check_dispersion_paths(const nlohmann::json& config, const std::string& base_directory,
                            const DispersionSpec& spec);

std::string to_string(DispersionDistribution d);
std::string to_string(DispersionMode m);

}  // namespace rlvsim
