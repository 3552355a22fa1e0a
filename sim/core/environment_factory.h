#pragma once
// Builds the environment models (gravity, atmosphere, wind) of a run from its
// validated config. Data files named in the config are read here, so a bad
// file is reported (file and line) before the run starts.

#include <memory>

#include "model/atmosphere.h"
#include "model/gravity.h"
#include "model/wind.h"
#include "sim/config/sim_config.h"

namespace rlvsim {

Gravity make_gravity(const SimConfig& config);
std::unique_ptr<Atmosphere> make_atmosphere(const SimConfig& config);
/// The wind of /wind, with its perturbation profile if any (ConfigError at
/// /wind/perturbation/file or /wind/perturbation).
WindModel make_wind(const SimConfig& config);
/// The perturbation profile of a /wind/perturbation section (its file read here).
WindPerturbation make_wind_perturbation(const SimConfig& config, const WindPerturbationConfig& perturbation);

/// Resolves a data-file path of the config against its folder.
std::string resolve_data_path(const SimConfig& config, const std::string& path);

}  // namespace rlvsim
