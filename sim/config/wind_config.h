#pragma once
// Config of the wind perturbation profile, /wind/perturbation (model
// "profile" only; model/wind_perturbation.h). Parsed here, read and built by
// make_wind (sim/core/environment_factory.h), which names these paths in its errors.
//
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

#include <string>
#include <vector>

#include "io/config_reader.h"

namespace rlvsim {

struct WindPerturbationConfig {
  std::string file;
  std::string altitude_column = "altitude_m";
  std::string north_sigma_column = "sigma_north_m_s";
  std::string east_sigma_column = "sigma_east_m_s";
  double correlation_length_m = 5000.0;  ///< [m]
  std::vector<double> north_amplitudes;  ///< [-]
  std::vector<double> east_amplitudes;   ///< [-]
  std::string path = "/wind/perturbation";  ///< JSON path, for the errors of make_wind
};

/// Parses /wind/perturbation (node path e.g. "/wind/perturbation").
WindPerturbationConfig parse_wind_perturbation(const ConfigNode& node);

}  // namespace rlvsim
