#include "sim/config/wind_config.h"

namespace rlvsim {

namespace {

std::vector<double> amplitudes(const ConfigNode& node, const std::string& key) {
  const std::vector<double> a = node.number_array(key);
  if (a.empty() || a.size() % 2 == 0) {
    throw ConfigError(node.path() + "/" + key,
                      "expected an odd number 2K+1 of mode amplitudes, got " + std::to_string(a.size()));
  }
  return a;
}

}  // namespace

WindPerturbationConfig parse_wind_perturbation(const ConfigNode& n) {
  n.expect_only({"file", "altitude_column", "north_sigma_column", "east_sigma_column", "correlation_length_m",
                 "north_amplitudes", "east_amplitudes", "description", "provenance"});
  n.string("description", "");  // type checks only
  n.string("provenance", "");
  WindPerturbationConfig c;
  c.path = n.path();
  c.file = n.string("file");
  if (c.file.empty()) throw ConfigError(n.path() + "/file", "expected a file name, got \"\"");
  c.altitude_column = n.string("altitude_column", c.altitude_column);
  c.north_sigma_column = n.string("north_sigma_column", c.north_sigma_column);
  c.east_sigma_column = n.string("east_sigma_column", c.east_sigma_column);
  c.correlation_length_m = n.in_range("correlation_length_m", 100.0, 1e5);
  c.north_amplitudes = amplitudes(n, "north_amplitudes");
  c.east_amplitudes = amplitudes(n, "east_amplitudes");
  if (c.east_amplitudes.size() != c.north_amplitudes.size()) {
    throw ConfigError(n.path() + "/east_amplitudes",
                      "expected as many amplitudes as north_amplitudes (" + std::to_string(c.north_amplitudes.size()) +
                          "), got " + std::to_string(c.east_amplitudes.size()));
  }
  return c;
}

}  // namespace rlvsim
