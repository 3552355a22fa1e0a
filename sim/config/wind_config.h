#pragma once
// Config of the wind, /wind (model/wind.h), and of its perturbation profile,
// /wind/perturbation (model "profile" only; model/wind_perturbation.h). The
// data files are read and checked here, when the config is parsed, so a bad
// file is a config error (JSON path, file and line) before any system is
// built; make_wind (sim/core/environment_factory.h) builds the model from the
// tables held here. Every key with its unit, range and default:
// docs/config.md.
//
//   wind {
//     model                 "none" (default) | "constant" | "profile"
//     velocity_ned_m_s      [m/s] model "constant": [north, east, down]
//     file                  model "profile": CSV of the wind against altitude
//     altitude_column, north_column, east_column, altitude_scale_m, scale, interpolation
//     perturbation          {below}
//   }
//   perturbation {
//     file                  CSV of the 1-sigma profiles, e.g. wind/earthgram2016_wind_sigma.csv   required
//     altitude_column       [m] geometric altitude                       default "altitude_m"
//     north_sigma_column    [m/s] 1-sigma of the northward wind          default "sigma_north_m_s"
//     east_sigma_column     [m/s] 1-sigma of the eastward wind           default "sigma_east_m_s"
//     correlation_length_m  [m] L of exp(-dh^2 / (2 L^2)), in [100, 1e5]  required
//     north_amplitudes      [-] 2K+1 standard-normal mode amplitudes      required
//     east_amplitudes       [-] the same number                          required
//     description, provenance  text                                      optional
//   }
// The amplitudes are ordinary Monte Carlo parameters (normal, mean 0,
// sigma 1, mode "set": /wind/perturbation/north_amplitudes/<m>); all zero
// gives the nominal wind bit for bit.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/config_reader.h"
#include "model/table.h"
#include "model/wind_perturbation.h"

namespace rlvsim {

struct WindPerturbationConfig {
  std::string file;  ///< as written in the config
  std::string altitude_column = "altitude_m";
  std::string north_sigma_column = "sigma_north_m_s";
  std::string east_sigma_column = "sigma_east_m_s";
  double correlation_length_m = 5000.0;  ///< [m]
  std::vector<double> north_amplitudes;  ///< [-]
  std::vector<double> east_amplitudes;   ///< [-]
  std::string path = "/wind/perturbation";  ///< JSON path, for the errors of make_wind
  /// The profile read from the file: [m] altitude and [m/s] 1-sigma per component.
  std::vector<double> altitude_m, sigma_north_m_s, sigma_east_m_s;
  std::string source;  ///< the resolved file name (messages of model/wind_perturbation.h)
};

/// The wind profile of model "profile", read from /wind/file: the tabulated
/// components before /wind/scale (make_wind applies it, so a changed scale
/// needs no second read).
struct WindProfileTables {
  Table north_m_s;  ///< [m/s] against altitude [m]
  Table east_m_s;   ///< [m/s]
};

struct WindConfig {
  enum class Model { kNone, kConstant, kProfile };
  Model model = Model::kNone;  ///< "none", "constant" or "profile"
  Eigen::Vector3d constant_ned_m_s = Eigen::Vector3d::Zero();  ///< [m/s] model "constant"
  std::string file;             ///< model "profile": CSV file, as written
  std::string altitude_column = "altitude_m";
  std::string north_column = "v_north_m_s";
  std::string east_column = "v_east_m_s";
  double altitude_scale_m = 1.0;  ///< [m per file unit] e.g. 1000 for an altitude column in km
  double scale = 1.0;           ///< [-] multiplies the profile
  std::optional<WindPerturbationConfig> perturbation;  ///< model "profile"
  /// Along altitude (model/table.h): "cubic" is C1, so the right-hand side has
  /// no kink at the profile's breakpoints (docs/performance.md).
  TableInterpolation interpolation = TableInterpolation::kLinear;
  std::optional<WindProfileTables> profile;  ///< model "profile": read from file
};

/// Parses /wind (node path "/wind"); base_directory resolves its files.
WindConfig parse_wind(const ConfigNode& node, const std::string& base_directory);

/// Parses /wind/perturbation (node path e.g. "/wind/perturbation") and reads
/// its file; the profile with its amplitudes is checked by building the model.
WindPerturbationConfig parse_wind_perturbation(const ConfigNode& node, const std::string& base_directory);

/// The perturbation model of a parsed section; a profile or amplitude count
/// the model rejects throws ConfigError at the section's path.
WindPerturbation wind_perturbation_model(const WindPerturbationConfig& perturbation);

}  // namespace rlvsim
