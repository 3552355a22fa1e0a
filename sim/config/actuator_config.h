#pragma once
// Config parser of the actuators (model/actuator.h). Every object is checked
// with expect_only; every error is a ConfigError naming the JSON path, e.g.
//     config error: /actuators/2/damping_ratio: expected a number in [0.001, 10], got 0
// No actuator reads a data file; base_directory is taken for the common
// parser signature and is unused.
//
// Actuator section (parse_actuators), e.g. config/wbrv/actuators.json:
//   description, provenance    strings (optional, for people)
//   actuators                  array of actuator objects, at least one, names unique
// Actuator object (parse_actuator), SI units and radians:
//   name                     string of [a-z0-9_], not empty        required
//                            (state block "actuator_<name>", events "actuator_<name>_<guard>")
//   description              string (optional)
//   natural_frequency_rad_s  [rad/s] wn in [1e-3, 1e4]              required
//   damping_ratio            [-] zeta in [1e-3, 10]                 required
//   rate_limit_rad_s         [rad/s] R in [1e-6, 1e3]               required
//   position_limit_rad       [rad] symmetric stops +-value, in (0, pi]
//   or position_min_rad and position_max_rad
//                            [rad] each in [-pi, pi], min < max
//                            exactly one of the two forms is required

#include <string>
#include <vector>

#include "io/config_reader.h"
#include "model/actuator.h"

namespace rlvsim {

/// One actuator object (node at e.g. /actuators/3).
ActuatorParameters parse_actuator(const ConfigNode& node);

/// The actuator section: an object with the array "actuators".
std::vector<ActuatorParameters> parse_actuators(const ConfigNode& node,
                                                const std::string& base_directory);

/// Reads a JSON file holding an actuator section at its root (errors name the
/// file, or the JSON path inside it).
std::vector<ActuatorParameters> read_actuators_file(const std::string& path);

}  // namespace rlvsim
