#include "sim/config/actuator_config.h"

#include <filesystem>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace rlvsim {

namespace {

bool valid_name_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

ActuatorParameters parse_actuator(const ConfigNode& node) {
  node.expect_only({"name", "description", "natural_frequency_rad_s", "damping_ratio",
                    "rate_limit_rad_s", "position_limit_rad", "position_min_rad",
                    "position_max_rad"});
  constexpr double kPi = std::numbers::pi;
  ActuatorParameters p;
  p.name = node.string("name");
  if (p.name.empty()) throw ConfigError(node.path() + "/name", "expected a non-empty name");
  for (const char c : p.name) {
    if (!valid_name_character(c)) {
      throw ConfigError(node.path() + "/name",
                        "expected a name of lower-case letters, digits and '_', got \"" + p.name +
                            "\"");
    }
  }
  node.string("description", "");  // type check only
  p.natural_frequency_rad_s = node.in_range("natural_frequency_rad_s", 1e-3, 1e4);
  p.damping_ratio = node.in_range("damping_ratio", 1e-3, 10.0);
  p.rate_limit_rad_s = node.in_range("rate_limit_rad_s", 1e-6, 1e3);

  const bool symmetric = node.has("position_limit_rad");
  const bool has_min = node.has("position_min_rad");
  const bool has_max = node.has("position_max_rad");
  if (symmetric && (has_min || has_max)) {
    throw ConfigError(node.path() + "/position_limit_rad",
                      "give either position_limit_rad or position_min_rad and position_max_rad, "
                      "not both");
  }
  if (symmetric) {
    const double limit = node.in_range("position_limit_rad", 0.0, kPi);
    if (!(limit > 0.0)) {
      throw ConfigError(node.path() + "/position_limit_rad",
                        "expected a positive number, got " +
                            node.child("position_limit_rad").json().dump());
    }
    p.position_min_rad = -limit;
    p.position_max_rad = limit;
  } else if (has_min || has_max) {
    // Reading the absent one reports it as a missing required key.
    p.position_min_rad = node.in_range("position_min_rad", -kPi, kPi);
    p.position_max_rad = node.in_range("position_max_rad", -kPi, kPi);
    if (!(p.position_min_rad < p.position_max_rad)) {
      throw ConfigError(node.path() + "/position_max_rad",
                        "expected a number greater than position_min_rad (" +
                            node.child("position_min_rad").json().dump() + "), got " +
                            node.child("position_max_rad").json().dump());
    }
  } else {
    throw ConfigError(node.path(),
                      "missing position limit: give position_limit_rad (symmetric) or "
                      "position_min_rad and position_max_rad");
  }
  return p;
}

std::vector<ActuatorParameters> parse_actuators(const ConfigNode& node,
                                                const std::string& base_directory) {
  node.expect_only({"description", "provenance", "actuators"});
  node.string("description", "");
  node.string("provenance", "");
  const std::vector<ConfigNode> items = node.array_of_objects("actuators");
  if (items.empty()) {
    throw ConfigError(node.path() + "/actuators", "expected at least one actuator, got []");
  }
  std::vector<ActuatorParameters> result;
  result.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    ActuatorParameters p = parse_actuator(items[i]);
    for (std::size_t j = 0; j < result.size(); ++j) {
      if (result[j].name == p.name) {
        throw ConfigError(items[i].path() + "/name", "duplicate actuator name \"" + p.name +
                                                         "\" (first at " + items[j].path() + ")");
      }
    }
    result.push_back(std::move(p));
  }
  return result;
}

std::vector<ActuatorParameters> read_actuators_file(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  const std::string base = std::filesystem::path(path).parent_path().string();
  try {
    return parse_actuators(ConfigNode(j), base);
  } catch (const ConfigError& e) {
    // Name the file too: the JSON path alone does not say which file.
    throw ConfigError(path + ":" + (e.path().empty() ? "/" : e.path()), e.message());
  }
}

}  // namespace rlvsim
