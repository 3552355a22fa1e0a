// Validates docs/config.md against the config parser, both ways, so the
// reference cannot drift from the code.
//
// Truth: the parser's own key tables (sim/config/config_fields.h: every
// config object's allowed keys and reads come from one table, registered by
// section name) and the parser itself. docs/config.md documents each table
// under a heading "### `<section>`" followed by a Markdown table whose rows
// start with "| `<key>` |". Checks:
//   - every registered section has a heading, and every heading is a section;
//   - per section, the documented keys are exactly the table's keys;
//   - every key documented for a section at a fixed JSON path of a generic or
//     mission config, fed to parse_config, is not rejected as unknown (null as
//     its value: the unknown-key check comes before any read, so an accepted
//     key fails, if at all, with another message).
// No tolerances: sets of names are compared exactly.

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "io/config_reader.h"
#include "sim/config/config_fields.h"
#include "sim/config/sim_config.h"

namespace rlvsim {
namespace {

const std::string kDocPath = std::string(RLVSIM_SOURCE_DIR) + "/docs/config.md";
const std::string kWbrvDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

/// Section name -> documented keys, from the "### `...`" headings and the
/// "| `key` |" rows below each.
std::map<std::string, std::set<std::string>> documented_sections() {
  std::ifstream in(kDocPath);
  REQUIRE_MESSAGE(in.good(), "cannot open " << kDocPath);
  std::map<std::string, std::set<std::string>> sections;
  std::string line, current;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.rfind("### `", 0) == 0) {
      const std::size_t end = line.find('`', 5);
      REQUIRE_MESSAGE(end != std::string::npos, kDocPath << ":" << line_number << ": heading without closing `");
      current = line.substr(5, end - 5);
      CHECK_MESSAGE(sections.count(current) == 0, kDocPath << ":" << line_number << ": section documented twice");
      sections[current];
    } else if (line.rfind("#", 0) == 0) {
      current.clear();  // another heading ends the key table
    } else if (!current.empty() && line.rfind("| `", 0) == 0) {
      const std::size_t end = line.find('`', 3);
      REQUIRE_MESSAGE(end != std::string::npos, kDocPath << ":" << line_number << ": key without closing `");
      const std::string key = line.substr(3, end - 3);
      CHECK_MESSAGE(sections[current].insert(key).second,
                    kDocPath << ":" << line_number << ": key " << key << " documented twice in " << current);
    }
  }
  return sections;
}

/// Section name -> keys, from the parser's tables.
std::map<std::string, std::set<std::string>> parser_sections() {
  std::map<std::string, std::set<std::string>> sections;
  for (const ConfigKeyTable& t : config_key_tables()) {
    CHECK_MESSAGE(sections.count(t.section) == 0, "two key tables named " << t.section);
    sections[t.section].insert(t.keys.begin(), t.keys.end());
  }
  return sections;
}

nlohmann::json generic_config() {
  return nlohmann::json::parse(R"({
    "vehicle": {"mass_kg": 1.0, "inertia_kg_m2": {"Ixx": 1.0, "Iyy": 1.0, "Izz": 1.0}},
    "initial": {"latitude_rad": 0.0, "longitude_rad": 0.0, "altitude_m": 0.0},
    "stop": {"time_s": 1.0},
    "earth": {}, "gravity": {"model": "j2"}, "atmosphere": {"model": "us1976"},
    "solver": {}, "output": {}, "fault": {"signal": "gravity", "time_s": 0.0}
  })");
}

/// The error of parsing `config` (empty when it parses).
std::string parse_error(const nlohmann::json& config, const std::string& base_directory) {
  try {
    (void)parse_config(config, base_directory);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// Feeds every documented key of `section` (a JSON pointer into `base`) to
/// the parser and checks that none is refused as unknown.
void check_keys_accepted(const nlohmann::json& base, const std::string& base_directory, const std::string& section,
                         const std::set<std::string>& keys) {
  const nlohmann::json::json_pointer pointer(section == "/" ? "" : section);
  for (const std::string& key : keys) {
    nlohmann::json j = base;
    j[pointer][key] = nullptr;
    const std::string error = parse_error(j, base_directory);
    const std::string refused = "config error: " + (section == "/" ? "" : section) + "/" + key + ": unknown key";
    CHECK_MESSAGE(error.rfind(refused, 0) != 0, "documented key " << section << "/" << key << " is refused: " << error);
  }
}

TEST_CASE("every key table of the parser is documented in docs/config.md with exactly its keys") {
  const auto documented = documented_sections();
  const auto parsed = parser_sections();
  REQUIRE(parsed.size() > 40);  // every parser file registered its tables (the test links them all)
  // Named members, not a structured binding: clang 14 (the sanitizer build)
  // cannot capture a binding in the lambdas INFO and CHECK_MESSAGE make.
  for (const auto& entry : parsed) {
    const std::string& section = entry.first;
    const auto& keys = entry.second;
    INFO("section " << section);
    const auto doc = documented.find(section);
    REQUIRE_MESSAGE(doc != documented.end(), "no heading \"### `" << section << "`\" in docs/config.md");
    for (const std::string& key : keys) CHECK_MESSAGE(doc->second.count(key) == 1, "key not documented: " << key);
    for (const std::string& key : doc->second) CHECK_MESSAGE(keys.count(key) == 1, "documented key not parsed: " << key);
  }
  for (const auto& entry : documented) {
    const std::string& section = entry.first;
    CHECK_MESSAGE(parsed.count(section) == 1, "docs/config.md documents a section the parser has no table for: " << section);
  }
}

TEST_CASE("every documented key of a generic config's sections is accepted by parse_config") {
  const auto documented = documented_sections();
  for (const std::string section : {"/", "/earth", "/gravity", "/atmosphere", "/vehicle", "/vehicle/inertia_kg_m2",
                                    "/initial", "/solver", "/output", "/stop", "/fault"}) {
    REQUIRE(documented.count(section) == 1);
    check_keys_accepted(generic_config(), "", section, documented.at(section));
  }
}

TEST_CASE("every documented key of the mission section and of its wind is accepted by parse_config") {
  const auto documented = documented_sections();
  const nlohmann::json mission = read_json_file(kWbrvDir + "/mission.json");
  for (const std::string section : {"/mission", "/wind (model profile)", "/wind/perturbation"}) {
    REQUIRE(documented.count(section) == 1);
    const std::string pointer = section.substr(0, section.find(' '));
    check_keys_accepted(mission, kWbrvDir, pointer, documented.at(section));
  }
}

}  // namespace
}  // namespace rlvsim
