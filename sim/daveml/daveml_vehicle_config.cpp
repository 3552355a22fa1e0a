#include "sim/daveml/daveml_vehicle_config.h"

#include <filesystem>
#include <numbers>

#include "io/config_reader.h"

namespace rlvsim {

std::optional<double> daveml_unit_factor(const std::string& unit) {
  constexpr double kFt = 0.3048;             // exact
  constexpr double kLbf = 4.4482216152605;   // exact
  constexpr double kSlug = 14.593902937206;  // lbf s^2 / ft
  constexpr double kDeg = std::numbers::pi / 180.0;
  constexpr double kKnot = 1852.0 / 3600.0;  // exact
  static const std::map<std::string, double> kTable = {
      {"m", 1.0},
      {"m_s", 1.0},
      {"rad", 1.0},
      {"rad_s", 1.0},
      {"s", 1.0},
      {"kg", 1.0},
      {"N", 1.0},
      {"nd", 1.0},
      {"pct", 1.0},
      {"frac", 1.0},
      {"ft", kFt},
      {"ft_s", kFt},
      {"ft2", kFt * kFt},
      {"ft_s2", kFt},
      {"deg", kDeg},
      {"deg_s", kDeg},
      {"kt", kKnot},
      {"nmi_h", kKnot},
      {"slug", kSlug},
      {"slugft2", kSlug * kFt * kFt},
      {"slug_ft2", kSlug * kFt * kFt},
      {"lbf", kLbf},
      {"ftlbf", kLbf * kFt},
      {"ft_lbf", kLbf * kFt},
      {"lbf_ft2", kLbf / (kFt * kFt)},
      {"psf", kLbf / (kFt * kFt)},
  };
  const auto it = kTable.find(unit);
  if (it == kTable.end()) return std::nullopt;
  return it->second;
}

namespace {

DavemlInputSource parse_source(const ConfigNode& n) {
  DavemlInputSource s;
  s.path = n.path();
  if (n.has("signal")) {
    n.expect_only({"signal", "unit"});
    s.kind = DavemlInputSource::Kind::kSignal;
    s.signal = n.string("signal");
    if (n.has("unit")) {
      s.unit = n.string("unit");
      if (!daveml_unit_factor(*s.unit))
        throw ConfigError(n.path() + "/unit", "unknown unit \"" + *s.unit + "\"");
    }
  } else if (n.has("model")) {
    n.expect_only({"model", "var"});
    s.kind = DavemlInputSource::Kind::kModelOutput;
    s.model = n.string("model");
    s.var = n.string("var");
  } else if (n.has("value")) {
    n.expect_only({"value"});
    s.value = n.number("value");
  } else if (n.has("schedule")) {
    n.expect_only({"schedule"});
    s.kind = DavemlInputSource::Kind::kSchedule;
    for (const auto& row : n.number_matrix("schedule", 0, 2)) s.schedule.push_back({row[0], row[1]});
    for (std::size_t k = 1; k < s.schedule.size(); ++k) {
      if (!(s.schedule[k][0] > s.schedule[k - 1][0])) {
        throw ConfigError(n.path() + "/schedule/" + std::to_string(k), "times must increase");
      }
    }
  } else {
    throw ConfigError(n.path(), "expected one of the keys signal, model, value, schedule");
  }
  return s;
}

/// The varID of `model` at n[key] ("" for none).
DavemlVarRef var_ref(const std::string& model, const ConfigNode& n, const std::string& key) {
  return DavemlVarRef{model, n.string(key), n.path() + "/" + key};
}

template <std::size_t N>
std::array<DavemlVarRef, N> var_refs(const std::string& model, const ConfigNode& n, const std::string& key) {
  std::array<DavemlVarRef, N> out;
  const std::vector<std::string> names = n.string_array(key);
  if (names.size() != N) {
    throw ConfigError(n.path() + "/" + key,
                      "expected " + std::to_string(N) + " varIDs, got " + std::to_string(names.size()));
  }
  for (std::size_t i = 0; i < N; ++i)
    out[i] = DavemlVarRef{model, names[i], n.path() + "/" + key + "/" + std::to_string(i)};
  return out;
}

DavemlModelConfig parse_model(const ConfigNode& n, const std::string& base_directory) {
  n.expect_only({"name", "file", "inputs"});
  DavemlModelConfig m;
  m.path = n.path();
  m.name = n.string("name");
  m.file = (std::filesystem::path(base_directory) / n.string("file")).lexically_normal().string();
  if (n.has("inputs")) {
    const ConfigNode inputs = n.object("inputs");
    for (const auto& key : inputs.keys()) m.inputs.emplace(key, parse_source(inputs.object(key)));
  }
  return m;
}

DavemlMassProperties parse_mass(const ConfigNode& n) {
  n.expect_only({"model", "mass", "inertia", "cm_wrt_mrc"});
  DavemlMassProperties p;
  p.model = n.string("model");
  p.mass = var_ref(p.model, n, "mass");
  p.inertia = var_refs<6>(p.model, n, "inertia");
  p.cm_wrt_mrc = var_refs<3>(p.model, n, "cm_wrt_mrc");
  return p;
}

/// "<model>.<varID>" at JSON path `path`.
DavemlVarRef dotted_ref(const std::string& name, const std::string& path) {
  const auto dot = name.find('.');
  if (dot == std::string::npos) throw ConfigError(path, "expected \"<model>.<varID>\", got \"" + name + "\"");
  return DavemlVarRef{name.substr(0, dot), name.substr(dot + 1), path};
}

DavemlTrimConfig parse_trim(const ConfigNode& n) {
  n.expect_only({"controls", "hold", "set"});
  DavemlTrimConfig t;
  const std::vector<std::string> names = n.string_array("controls");
  if (names.size() != 2) throw ConfigError(n.path() + "/controls", "expected two \"<model>.<varID>\" names");
  for (std::size_t i = 0; i < 2; ++i)
    t.controls[i] = dotted_ref(names[i], n.path() + "/controls/" + std::to_string(i));
  if (n.has("hold")) {
    const ConfigNode hold = n.object("hold");
    for (const auto& key : hold.keys())
      t.hold.emplace_back(dotted_ref(key, hold.path() + "/" + key), hold.number(key));
  }
  if (n.has("set")) {
    const ConfigNode set = n.object("set");
    for (const auto& key : set.keys()) {
      DavemlTrimConfig::Set s{dotted_ref(key, set.path() + "/" + key), "", std::nullopt};
      if (set.child(key).json().is_string()) {
        s.signal = set.string(key);
      } else {
        const ConfigNode o = set.object(key);
        o.expect_only({"signal", "unit"});
        s.signal = o.string("signal");
        if (o.has("unit")) s.unit = o.string("unit");
        if (s.unit && !daveml_unit_factor(*s.unit))
          throw ConfigError(o.path() + "/unit", "unknown unit \"" + *s.unit + "\"");
      }
      t.set.push_back(s);
    }
  }
  return t;
}

}  // namespace

DavemlVehicleConfig parse_daveml_vehicle(const nlohmann::json& root, const std::string& base_directory) {
  const ConfigNode top(root);
  top.expect_only({"name", "description", "provenance", "sim", "daveml_vehicle"});
  DavemlVehicleConfig c;
  // The run config's vehicle section is the DAVE-ML models' job: the sim
  // section must not hold one, and a massless placeholder without aero fills
  // the key parse_config() requires (its mass and inertia are never read).
  const ConfigNode sim = top.object("sim");
  if (sim.has("vehicle"))
    throw ConfigError(sim.path() + "/vehicle", "the vehicle is /daveml_vehicle: remove this key");
  nlohmann::json sim_json = sim.json();
  sim_json["vehicle"] = {{"mass_kg", 1.0},
                         {"inertia_kg_m2", {{"Ixx", 1.0}, {"Iyy", 1.0}, {"Izz", 1.0}}},
                         {"aero", {{"model", "none"}}}};
  c.sim = parse_config(sim_json, base_directory);
  const ConfigNode n = top.object("daveml_vehicle");
  n.expect_only(
      {"models", "aero_coefficients", "forces", "mass_properties", "states", "initial_rates", "trim"});
  for (const ConfigNode& m : n.array_of_objects("models")) c.models.push_back(parse_model(m, base_directory));
  if (const auto a = n.optional_child("aero_coefficients")) {
    const ConfigNode ac = n.object("aero_coefficients");
    ac.expect_only({"model", "force", "moment", "area", "span", "chord"});
    DavemlCoefficientLoads l;
    l.model = ac.string("model");
    l.force = var_refs<3>(l.model, ac, "force");
    l.moment = var_refs<3>(l.model, ac, "moment");
    l.area = var_ref(l.model, ac, "area");
    l.span = var_ref(l.model, ac, "span");
    l.chord = var_ref(l.model, ac, "chord");
    c.aero_coefficients = l;
  }
  if (n.has("forces")) {
    for (const ConfigNode& f : n.array_of_objects("forces")) {
      f.expect_only({"model", "force", "moment"});
      DavemlForceLoads l;
      l.model = f.string("model");
      l.force = var_refs<3>(l.model, f, "force");
      l.moment = var_refs<3>(l.model, f, "moment");
      c.forces.push_back(l);
    }
  }
  c.mass_properties = parse_mass(n.object("mass_properties"));
  if (n.has("states")) {
    for (const ConfigNode& s : n.array_of_objects("states")) {
      s.expect_only({"name", "input", "derivative", "initial", "absolute_tolerance"});
      DavemlStateConfig st;
      st.path = s.path();
      st.name = s.string("name");
      st.input = dotted_ref(s.string("input"), s.path() + "/input");
      st.derivative = dotted_ref(s.string("derivative"), s.path() + "/derivative");
      st.initial = s.number("initial", 0.0);
      st.absolute_tolerance = s.positive("absolute_tolerance", st.absolute_tolerance);
      c.states.push_back(st);
    }
  }
  c.level_initial_rates = n.one_of("initial_rates", {"config", "level"}, "config") == "level";
  if (n.has("trim")) c.trim = parse_trim(n.object("trim"));
  return c;
}

DavemlVehicleConfig load_daveml_vehicle_file(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  return parse_daveml_vehicle(j, std::filesystem::path(path).parent_path().string());
}

}  // namespace rlvsim
