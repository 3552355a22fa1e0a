#pragma once
// Builds the environment models (gravity, atmosphere, wind) of a run from its
// validated config. The data files the config names were read and checked
// when it was parsed (sim/config), so these builders read no file.

#include <memory>

#include "model/atmosphere.h"
#include "model/gravity.h"
#include "model/wind.h"
#include "sim/config/sim_config.h"

namespace rlvsim {

Gravity make_gravity(const SimConfig& config);
std::unique_ptr<Atmosphere> make_atmosphere(const SimConfig& config);
/// The wind of /wind, with its perturbation profile if any (ConfigError at
/// /wind/perturbation when the model rejects its amplitudes).
WindModel make_wind(const SimConfig& config);

}  // namespace rlvsim
