#include "sim/config/actuator_config.h"

#include <filesystem>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "sim/config/config_fields.h"

namespace rlvsim {

namespace {

bool valid_name_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

namespace {

constexpr double kPi = std::numbers::pi;

const Fields<ActuatorParameters> kActuatorFields{
    "/mission/actuators/actuators/*",
    {{"name",
      [](auto& n, auto& k, auto& p) {
        p.name = n.string(k);
        if (p.name.empty()) throw ConfigError(n.path() + "/" + k, "expected a non-empty name");
        for (const char c : p.name) {
          if (!valid_name_character(c)) {
            throw ConfigError(n.path() + "/" + k,
                              "expected a name of lower-case letters, digits and '_', got \"" + p.name + "\"");
          }
        }
      }},
     text_field<ActuatorParameters>("description"),
     {"natural_frequency_rad_s", [](auto& n, auto& k, auto& p) { p.natural_frequency_rad_s = n.in_range(k, 1e-3, 1e4); }},
     {"damping_ratio", [](auto& n, auto& k, auto& p) { p.damping_ratio = n.in_range(k, 1e-3, 10.0); }},
     {"rate_limit_rad_s", [](auto& n, auto& k, auto& p) { p.rate_limit_rad_s = n.in_range(k, 1e-6, 1e3); }},
     // Exactly one form: symmetric stops, or a minimum and a maximum.
     {"position_limit_rad",
      [](auto& n, auto& k, auto& p) {
        const bool has_min = n.has("position_min_rad"), has_max = n.has("position_max_rad");
        if (!n.has(k)) {
          if (has_min || has_max) return;
          throw ConfigError(n.path(), "missing position limit: give position_limit_rad (symmetric) or "
                                      "position_min_rad and position_max_rad");
        }
        if (has_min || has_max) {
          throw ConfigError(n.path() + "/" + k,
                            "give either position_limit_rad or position_min_rad and position_max_rad, not both");
        }
        const double limit = n.in_range(k, 0.0, kPi);
        if (!(limit > 0.0)) {
          throw ConfigError(n.path() + "/" + k, "expected a positive number, got " + n.child(k).json().dump());
        }
        p.position_min_rad = -limit;
        p.position_max_rad = limit;
      }},
     // Reading the absent one of the pair reports it as a missing required key.
     {"position_min_rad",
      [](auto& n, auto& k, auto& p) {
        if (!n.has("position_limit_rad")) p.position_min_rad = n.in_range(k, -kPi, kPi);
      }},
     {"position_max_rad",
      [](auto& n, auto& k, auto& p) {
        if (n.has("position_limit_rad")) return;
        p.position_max_rad = n.in_range(k, -kPi, kPi);
        if (!(p.position_min_rad < p.position_max_rad)) {
          throw ConfigError(n.path() + "/" + k, "expected a number greater than position_min_rad (" +
                                                    n.child("position_min_rad").json().dump() + "), got " +
                                                    n.child(k).json().dump());
        }
      }}}};

/// Every actuator, with names unique.
std::vector<ActuatorParameters> parse_actuator_list(const ConfigNode& node, const std::string& key) {
  const std::vector<ConfigNode> items = node.array_of_objects(key);
  if (items.empty()) throw ConfigError(node.path() + "/" + key, "expected at least one actuator, got []");
  std::vector<ActuatorParameters> result;
  result.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    ActuatorParameters p = parse_actuator(items[i]);
    for (std::size_t j = 0; j < result.size(); ++j) {
      if (result[j].name == p.name) {
        throw ConfigError(items[i].path() + "/name", "duplicate actuator name \"" + p.name + "\" (first at " +
                                                         items[j].path() + ")");
      }
    }
    result.push_back(std::move(p));
  }
  return result;
}

const Fields<std::vector<ActuatorParameters>> kActuatorSectionFields{
    "/mission/actuators",
    {text_field<std::vector<ActuatorParameters>>("description"),
     text_field<std::vector<ActuatorParameters>>("provenance"),
     {"actuators", [](auto& n, auto& k, auto& list) { list = parse_actuator_list(n, k); }}}};

}  // namespace

ActuatorParameters parse_actuator(const ConfigNode& node) {
  ActuatorParameters p;
  kActuatorFields.read(node, p);
  return p;
}

std::vector<ActuatorParameters> parse_actuators(const ConfigNode& node, const std::string& /*base_directory*/) {
  std::vector<ActuatorParameters> result;
  kActuatorSectionFields.read(node, result);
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
