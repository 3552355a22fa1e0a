#include "sim/config/wind_config.h"

#include "io/csv_table.h"
#include "model/wind_perturbation.h"
#include "sim/config/config_fields.h"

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

const Fields<WindPerturbationConfig> kPerturbationFields{
    "/wind/perturbation",
    {{"file",
      [](auto& n, auto& k, auto& c) {
        c.file = n.string(k);
        if (c.file.empty()) throw ConfigError(n.path() + "/" + k, "expected a file name, got \"\"");
      }},
     {"altitude_column", [](auto& n, auto& k, auto& c) { c.altitude_column = n.string(k, c.altitude_column); }},
     {"north_sigma_column", [](auto& n, auto& k, auto& c) { c.north_sigma_column = n.string(k, c.north_sigma_column); }},
     {"east_sigma_column", [](auto& n, auto& k, auto& c) { c.east_sigma_column = n.string(k, c.east_sigma_column); }},
     {"correlation_length_m", [](auto& n, auto& k, auto& c) { c.correlation_length_m = n.in_range(k, 100.0, 1e5); }},
     {"north_amplitudes", [](auto& n, auto& k, auto& c) { c.north_amplitudes = amplitudes(n, k); }},
     {"east_amplitudes",
      [](auto& n, auto& k, auto& c) {
        c.east_amplitudes = amplitudes(n, k);
        if (c.east_amplitudes.size() != c.north_amplitudes.size()) {
          throw ConfigError(n.path() + "/" + k, "expected as many amplitudes as north_amplitudes (" +
                                                    std::to_string(c.north_amplitudes.size()) + "), got " +
                                                    std::to_string(c.east_amplitudes.size()));
        }
      }},
     text_field<WindPerturbationConfig>("description"),
     text_field<WindPerturbationConfig>("provenance")}};

const Fields<WindConfig> kNoWindFields{"/wind (model none)", {{"model", [](auto&, auto&, auto&) {}}}};

const Fields<WindConfig> kConstantWindFields{
    "/wind (model constant)",
    {{"model", [](auto&, auto&, auto&) {}},
     {"velocity_ned_m_s", [](auto& n, auto& k, auto& w) { w.constant_ned_m_s = n.vector3(k); }}}};

// The profile's file is read after these fields (it needs its columns and
// scales); the perturbation reads its own file.
const Fields<WindConfig> kProfileWindFields{
    "/wind (model profile)",
    {{"model", [](auto&, auto&, auto&) {}},
     {"file", [](auto& n, auto& k, auto& w) { w.file = n.string(k); }},
     {"altitude_column", [](auto& n, auto& k, auto& w) { w.altitude_column = n.string(k, w.altitude_column); }},
     {"altitude_scale_m", [](auto& n, auto& k, auto& w) { w.altitude_scale_m = n.positive(k, 1.0); }},
     {"north_column", [](auto& n, auto& k, auto& w) { w.north_column = n.string(k, w.north_column); }},
     {"east_column", [](auto& n, auto& k, auto& w) { w.east_column = n.string(k, w.east_column); }},
     {"scale", [](auto& n, auto& k, auto& w) { w.scale = n.in_range(k, -100.0, 100.0, 1.0); }},
     {"perturbation", [](auto&, auto&, auto&) {}},  // read with the base directory, in parse_wind
     {"interpolation", [](auto& n, auto& k, auto& w) { w.interpolation = table_interpolation(n, k); }}}};

WindProfileTables read_wind_profile(const WindConfig& w, const std::string& path) {
  CsvTable csv = read_csv_table(path, {w.altitude_column, w.north_column, w.east_column});
  csv.scale_column(w.altitude_column, w.altitude_scale_m);
  return {table_from_csv(csv, w.altitude_column, w.north_column, EdgePolicy::kClamp, w.interpolation),
          table_from_csv(csv, w.altitude_column, w.east_column, EdgePolicy::kClamp, w.interpolation)};
}

}  // namespace

WindPerturbationConfig parse_wind_perturbation(const ConfigNode& n, const std::string& base_directory) {
  WindPerturbationConfig c;
  c.path = n.path();
  kPerturbationFields.read(n, c);
  try {
    const std::string path = resolve_data_file(base_directory, c.file);
    const CsvTable csv = read_csv_table(path, {c.altitude_column, c.north_sigma_column, c.east_sigma_column});
    c.altitude_m = csv.column(c.altitude_column);
    c.sigma_north_m_s = csv.column(c.north_sigma_column);
    c.sigma_east_m_s = csv.column(c.east_sigma_column);
    c.source = path;
  } catch (const std::exception& e) {
    throw ConfigError(c.path + "/file", e.what());
  }
  (void)wind_perturbation_model(c);  // the model's validation, at start-up
  return c;
}

WindPerturbation wind_perturbation_model(const WindPerturbationConfig& c) {
  WindPerturbationParameters p{c.altitude_m,       c.sigma_north_m_s, c.sigma_east_m_s, c.correlation_length_m,
                               c.north_amplitudes, c.east_amplitudes, c.source};
  try {
    return WindPerturbation(std::move(p));
  } catch (const std::exception& e) {  // too few amplitudes for L, or a bad sigma row (the message says which)
    throw ConfigError(c.path, e.what());
  }
}

WindConfig parse_wind(const ConfigNode& n, const std::string& base_directory) {
  WindConfig w;
  const std::string model = n.one_of("model", {"none", "constant", "profile"});
  if (model == "none") {
    kNoWindFields.read(n, w);
    return w;
  }
  if (model == "constant") {
    w.model = WindConfig::Model::kConstant;
    kConstantWindFields.read(n, w);
    return w;
  }
  w.model = WindConfig::Model::kProfile;
  kProfileWindFields.read(n, w);
  if (n.has("perturbation")) w.perturbation = parse_wind_perturbation(n.object("perturbation"), base_directory);
  try {
    w.profile = read_wind_profile(w, resolve_data_file(base_directory, w.file));
  } catch (const std::exception& e) {  // the profile file: name its JSON path too
    throw ConfigError(n.path() + "/file", e.what());
  }
  return w;
}

}  // namespace rlvsim
