#pragma once
// The shipped winged-body aerodynamics (config/wbrv/aero) for the tests that
// build the model from its data files.

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "model/winged_body_aero.h"
#include "sim/config/aero_config.h"

namespace rlvsim::test {

inline const std::string kShippedAeroDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/aero";

/// The /winged_body_aero section naming every shipped table; `overrides`
/// replaces files by key ("none" switches a term off where a test isolates one).
inline nlohmann::json shipped_winged_body_config(const std::map<std::string, std::string>& overrides = {}) {
  nlohmann::json j = {{"tables",
                       {{"basic", "wb_basic.csv"},
                        {"elevon", "wb_elevon.csv"},
                        {"body_flap", "wb_bodyflap.csv"},
                        {"speed_brake", "wb_speedbrake.csv"},
                        {"lateral_basic", "wb_lateral_basic.csv"},
                        {"lateral_elevon", "wb_lateral_elevon.csv"},
                        {"lateral_speed_brake", "wb_lateral_speedbrake.csv"},
                        {"aileron", "wb_aileron.csv"},
                        {"rudder", "wb_rudder.csv"},
                        {"damping_lateral", "wb_damping_lateral.csv"},
                        {"pitch_damping", "wb_pitch_damping.csv"}}}};
  for (const auto& entry : overrides) j["tables"][entry.first] = entry.second;
  return j;
}

/// The model of a /winged_body_aero section with the shipped data files.
inline WingedBodyAero shipped_winged_body_aero(const nlohmann::json& config = shipped_winged_body_config()) {
  return WingedBodyAero(parse_winged_body_aero(ConfigNode(config, "/winged_body_aero"), kShippedAeroDir));
}

}  // namespace rlvsim::test
