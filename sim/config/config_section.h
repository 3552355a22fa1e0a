#pragma once
// A config sub-section that is either an inline object or the name of a JSON
// file (relative to the including file's folder; the file's own folder is then
// the base for the data files it names), so vehicle data and guidance can be
// swapped as whole files. Errors name the JSON path, and the file.

#include <filesystem>
#include <functional>
#include <string>

#include "io/config_reader.h"
#include "sim/config/config_fields.h"

namespace rlvsim {

/// Parses sub-section `key`: inline object, or a JSON file named by a string
/// (relative to base_directory; its own folder is then the base for its data).
template <typename T>
inline T section(const ConfigNode& mission, const std::string& key, const std::string& base_directory,
                 const std::function<T(const ConfigNode&, const std::string&)>& parse) {
  if (!mission.has(key)) throw ConfigError(mission.path() + "/" + key, "missing required key");
  const nlohmann::json& value = mission.json().at(key);
  if (value.is_string()) {
    const std::string file = resolve_data_file(base_directory, value.get<std::string>());
    nlohmann::json loaded;
    try {
      loaded = read_json_file(file);
    } catch (const ConfigError& e) {
      throw ConfigError(mission.path() + "/" + key, e.message() + " (" + e.path() + ")");
    }
    try {
      return parse(ConfigNode(loaded, ""), std::filesystem::path(file).parent_path().string());
    } catch (const ConfigError& e) {
      // Name the file and the path inside it.
      throw ConfigError(mission.path() + "/" + key + " (" + file + ")" + e.path(), e.message());
    }
  }
  return parse(mission.object(key), base_directory);
}


}  // namespace rlvsim
