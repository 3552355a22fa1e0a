#include "sim/config/sim_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <Eigen/Eigenvalues>

#include "io/config_reader.h"
#include "io/csv_table.h"
#include "model/staged_propulsion.h"
#include "model/table_atmosphere.h"
#include "model/tabulated_rocket_aero.h"
#include "sim/config/config_fields.h"
#include "sim/config/mission_config.h"
#include "sim/config/propulsion_config.h"

namespace rlvsim {

namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kPi = 3.141592653589793;

const Fields<EarthConstants> kEarthFields{
    "/earth",
    {{"equatorial_radius_m",
      [](auto& n, auto& k, auto& e) { e.equatorial_radius_m = n.in_range(k, 1e3, 1e8, e.equatorial_radius_m); }},
     {"flattening",
      [](auto& n, auto& k, auto& e) {
        if (!n.has("inverse_flattening")) e.flattening = n.in_range(k, 0.0, 0.5, e.flattening);
      }},
     {"inverse_flattening",
      [](auto& n, auto& k, auto& e) {
        if (!n.has(k)) return;
        if (n.has("flattening")) {
          throw ConfigError(n.path() + "/" + k, "give either flattening or inverse_flattening, not both");
        }
        e.flattening = 1.0 / n.in_range(k, 1.0, 1e12);
      }},
     {"rotation_rate_rad_s",
      [](auto& n, auto& k, auto& e) { e.rotation_rate_rad_s = n.in_range(k, -1e-2, 1e-2, e.rotation_rate_rad_s); }},
     {"mu_m3_s2", [](auto& n, auto& k, auto& e) { e.mu_m3_s2 = n.positive(k, e.mu_m3_s2); }},
     {"j2", [](auto& n, auto& k, auto& e) { e.j2 = n.in_range(k, -0.1, 0.1, e.j2); }}}};

const Fields<VehicleConfig> kInertiaFields{
    "/vehicle/inertia_kg_m2",
    {{"Ixx", [](auto& n, auto& k, auto& v) { v.Ixx = n.positive(k); }},
     {"Iyy", [](auto& n, auto& k, auto& v) { v.Iyy = n.positive(k); }},
     {"Izz", [](auto& n, auto& k, auto& v) { v.Izz = n.positive(k); }},
     {"Ixy", [](auto& n, auto& k, auto& v) { v.Ixy = n.number(k, 0.0); }},
     {"Ixz", [](auto& n, auto& k, auto& v) { v.Ixz = n.number(k, 0.0); }},
     {"Iyz", [](auto& n, auto& k, auto& v) { v.Iyz = n.number(k, 0.0); }}}};

/// A physical inertia tensor is positive definite and its principal moments
/// obey the triangle inequality (each at most the sum of the other two).
void check_inertia(const ConfigNode& I, const VehicleConfig& v) {
  const Eigen::Matrix3d T = (Eigen::Matrix3d() << v.Ixx, -v.Ixy, -v.Ixz, -v.Ixy, v.Iyy, -v.Iyz,
                             -v.Ixz, -v.Iyz, v.Izz).finished();
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(T).eigenvalues();
  if (!(ev.minCoeff() > 0.0)) {
    throw ConfigError(I.path(), "expected a positive definite inertia tensor, got principal moments " +
                                    std::to_string(ev[0]) + ", " + std::to_string(ev[1]) + ", " +
                                    std::to_string(ev[2]) + " kg m^2");
  }
  const double slack = 1e-9 * ev.sum();
  if (ev[2] > ev[0] + ev[1] + slack) {
    throw ConfigError(I.path(), "principal moments " + std::to_string(ev[0]) + ", " +
                                    std::to_string(ev[1]) + ", " + std::to_string(ev[2]) +
                                    " kg m^2 break the triangle inequality (largest > sum of the others)");
  }
}

/// /vehicle/aero with model "tabulated", while it is read: the files of
/// "tables" are read after every key (they need "edge").
struct TabulatedAeroReading {
  TabulatedAeroConfig c;
  bool staged = false;  ///< /vehicle/staged_propulsion present
  EdgePolicy edge = EdgePolicy::kClamp;
  std::vector<std::pair<std::size_t, std::string>> files;  ///< coefficient index, file as written
};

/// /vehicle/aero/tables: a file per coefficient, in the model's order
/// (kAeroCoefficientNames); only the names are read here.
std::vector<Field<TabulatedAeroReading>> coefficient_table_fields() {
  std::vector<Field<TabulatedAeroReading>> fields;
  for (std::size_t i = 0; i < kAeroCoefficientNames.size(); ++i) {
    fields.push_back({kAeroCoefficientNames[i], [i](auto& n, auto& k, auto& r) {
                        if (n.has(k)) r.files.emplace_back(i, n.string(k));
                      }});
  }
  return fields;
}

const Fields<TabulatedAeroReading> kTabulatedAeroTableFields{"/vehicle/aero/tables", coefficient_table_fields()};

const Fields<TabulatedAeroReading> kTabulatedAeroFields{
    "/vehicle/aero (model tabulated)",
    {{"model", [](auto&, auto&, auto&) {}},
     {"reference_area_m2", [](auto& n, auto& k, auto& r) { r.c.parameters.reference_area_m2 = n.positive(k); }},
     {"reference_span_m", [](auto& n, auto& k, auto& r) { r.c.parameters.reference_span_m = n.positive(k, 1.0); }},
     {"reference_chord_m", [](auto& n, auto& k, auto& r) { r.c.parameters.reference_chord_m = n.positive(k, 1.0); }},
     {"tables", [](auto& n, auto& k, auto& r) { kTabulatedAeroTableFields.read(n.object(k), r); }},
     {"edge",
      [](auto& n, auto& k, auto& r) { r.edge = parse_edge_policy(n.one_of(k, {"clamp", "error", "extrapolate"}, "clamp")); }},
     {"mrc_body_m",
      [](auto& n, auto& k, auto& r) {
        if (r.staged && n.has(k)) {
          throw ConfigError(n.path() + "/" + k,
                            "with /vehicle/staged_propulsion each stage gives its mrc_body_m; remove this key");
        }
        r.c.mrc_body_m = n.vector3(k, Eigen::Vector3d::Zero());
      }},
     text_field<TabulatedAeroReading>("description"),
     text_field<TabulatedAeroReading>("provenance")}};

/// /vehicle/aero with model "tabulated": reads the coefficient tables.
TabulatedAeroConfig parse_tabulated_aero(const ConfigNode& a, const std::string& base_directory, bool staged) {
  TabulatedAeroReading r;
  r.staged = staged;
  kTabulatedAeroFields.read(a, r);
  TabulatedRocketAeroParameters& p = r.c.parameters;
  for (const auto& [k, file] : r.files) {
    const std::string name = kAeroCoefficientNames[k];
    const std::string path = resolve_data_file(base_directory, file);
    try {
      const CsvTable csv = read_csv_table(path);
      if (csv.columns.size() != 2 || csv.columns[1] != name || !aero_variable_from_axis_name(csv.columns[0])) {
        throw std::runtime_error(path + ": expected two columns, the variable (alpha_rad, beta_rad, "
                                 "total_alpha_rad or mach) and " + name);
      }
      p.tables[k] = table_from_csv(csv, csv.columns[0], name, r.edge);
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw ConfigError(a.path() + "/tables/" + name, e.what());
    }
  }
  try {
    TabulatedRocketAero check(p);  // the model's validation, at start-up
  } catch (const std::exception& e) {
    throw ConfigError(a.path(), e.what());
  }
  return r.c;
}

/// One stage of /vehicle/staged_propulsion while it is read.
struct StageReading {
  RocketStageParameters st;
  std::size_t index = 0;  ///< 0 for the first stage
  std::string base_directory;
};

const Fields<StageReading> kStageFields{
    "/vehicle/staged_propulsion/stages/*",
    {{"name", [](auto& n, auto& k, auto& r) { r.st.name = n.string(k); }},
     {"thrust_N", [](auto& n, auto& k, auto& r) { r.st.thrust_N = n.in_range(k, 1e-3, 1e9); }},
     {"isp_s", [](auto& n, auto& k, auto& r) { r.st.isp_s = n.in_range(k, 1.0, 1e5); }},
     {"ignition_delay_s",
      [](auto& n, auto& k, auto& r) {
        r.st.ignition_delay_s = r.index == 0 ? n.in_range(k, 0.0, 0.0, 0.0) : n.in_range(k, 0.0, 1e6);
      }},
     {"mrc_body_m", [](auto& n, auto& k, auto& r) { r.st.mrc_body_m = n.vector3(k); }},
     {"mass_properties",
      [](auto& n, auto& k, auto& r) {
        const ConfigNode mp = n.object(k);
        r.st.mass_properties = parse_mass_properties(mp, r.base_directory);
        if (r.st.mass_properties.key != MassPropertiesKey::kMass) {
          throw ConfigError(mp.path() + "/key", "a stage's mass properties must be keyed on \"mass\"");
        }
      }},
     text_field<StageReading>("description"),
     text_field<StageReading>("provenance")}};

/// /vehicle/staged_propulsion while it is read.
struct StagedPropulsionReading {
  StagedPropulsionConfig c;
  std::string base_directory;
};

const Fields<StagedPropulsionReading> kStagedPropulsionFields{
    "/vehicle/staged_propulsion",
    {{"isp_reference_gravity_m_s2",
      [](auto& n, auto& k, auto& r) { r.c.parameters.isp_reference_gravity_m_s2 = n.in_range(k, 1.0, 100.0, 9.80665); }},
     {"inertia_rate_moment_factor",
      [](auto& n, auto& k, auto& r) { r.c.inertia_rate_moment_factor = n.in_range(k, 0.0, 1.0, 0.0); }},
     {"stages",
      [](auto& n, auto& k, auto& r) {
        const std::vector<ConfigNode> stages = n.array_of_objects(k);
        if (stages.empty()) throw ConfigError(n.path() + "/" + k, "expected at least one stage");
        for (std::size_t i = 0; i < stages.size(); ++i) {
          StageReading s;
          s.index = i;
          s.base_directory = r.base_directory;
          kStageFields.read(stages[i], s);
          r.c.parameters.stages.push_back(std::move(s.st));
        }
      }},
     text_field<StagedPropulsionReading>("description"),
     text_field<StagedPropulsionReading>("provenance")}};

/// /vehicle/staged_propulsion: the stages and their mass-properties files.
StagedPropulsionConfig parse_staged_propulsion(const ConfigNode& n, const std::string& base_directory) {
  StagedPropulsionReading r;
  r.base_directory = base_directory;
  kStagedPropulsionFields.read(n, r);
  try {
    StagedPropulsion check(r.c.parameters);  // the model's validation, at start-up
  } catch (const std::exception& e) {
    throw ConfigError(n.path() + "/stages", e.what());
  }
  return std::move(r.c);
}

const Fields<ConstantAeroConfig> kConstantAeroFields{
    "/vehicle/aero (model constant)",
    {{"model", [](auto&, auto&, auto&) {}},
     {"reference_area_m2", [](auto& n, auto& k, auto& c) { c.reference_area_m2 = n.positive(k); }},
     {"reference_span_m", [](auto& n, auto& k, auto& c) { c.reference_span_m = n.positive(k, 1.0); }},
     {"reference_chord_m", [](auto& n, auto& k, auto& c) { c.reference_chord_m = n.positive(k, 1.0); }},
     {"CD", [](auto& n, auto& k, auto& c) { c.CD = n.number(k, 0.0); }},
     {"CL", [](auto& n, auto& k, auto& c) { c.CL = n.number(k, 0.0); }},
     {"CY", [](auto& n, auto& k, auto& c) { c.CY = n.number(k, 0.0); }},
     {"Cl", [](auto& n, auto& k, auto& c) { c.Cl = n.number(k, 0.0); }},
     {"Cm", [](auto& n, auto& k, auto& c) { c.Cm = n.number(k, 0.0); }},
     {"Cn", [](auto& n, auto& k, auto& c) { c.Cn = n.number(k, 0.0); }},
     {"Clp", [](auto& n, auto& k, auto& c) { c.Clp = n.number(k, 0.0); }},
     {"Clr", [](auto& n, auto& k, auto& c) { c.Clr = n.number(k, 0.0); }},
     {"Cmq", [](auto& n, auto& k, auto& c) { c.Cmq = n.number(k, 0.0); }},
     {"Cnp", [](auto& n, auto& k, auto& c) { c.Cnp = n.number(k, 0.0); }},
     {"Cnr", [](auto& n, auto& k, auto& c) { c.Cnr = n.number(k, 0.0); }},
     {"mrc_body_m", [](auto& n, auto& k, auto& c) { c.mrc_body_m = n.vector3(k, Eigen::Vector3d::Zero()); }}}};

const Fields<VehicleConfig> kNoAeroFields{"/vehicle/aero (model none)", {{"model", [](auto&, auto&, auto&) {}}}};

/// /vehicle while it is read.
struct VehicleReading {
  VehicleConfig v;
  std::string base_directory;
};

/// With staged propulsion the mass properties come from the stages: a key of
/// the rigid body is then refused.
void refuse_with_stages(const ConfigNode& n, const std::string& key) {
  if (n.has(key)) {
    throw ConfigError(n.path() + "/" + key, "with /vehicle/staged_propulsion the mass properties come "
                                            "from the stages' mass_properties files; remove this key");
  }
}

const Fields<VehicleReading> kVehicleFields{
    "/vehicle",
    {{"mass_kg",
      [](auto& n, auto& k, auto& r) {
        if (n.has("staged_propulsion")) return refuse_with_stages(n, k);
        r.v.mass_kg = n.positive(k);
      }},
     {"inertia_kg_m2",
      [](auto& n, auto& k, auto& r) {
        if (n.has("staged_propulsion")) return refuse_with_stages(n, k);
        const ConfigNode I = n.object(k);
        kInertiaFields.read(I, r.v);
        check_inertia(I, r.v);
      }},
     {"cm_body_m",
      [](auto& n, auto& k, auto& r) {
        if (n.has("staged_propulsion")) return refuse_with_stages(n, k);
        r.v.cm_body_m = n.vector3(k, Eigen::Vector3d::Zero());
      }},
     {"aero",
      [](auto& n, auto& k, auto& r) {
        const auto a = n.optional_child(k);
        if (!a) return;
        const std::string model = a->one_of("model", {"none", "constant", "tabulated"});
        if (model == "none") {
          kNoAeroFields.read(*a, r.v);
        } else if (model == "tabulated") {
          r.v.aero_model = VehicleConfig::AeroModel::kTabulated;
          r.v.tabulated_aero = parse_tabulated_aero(*a, r.base_directory, n.has("staged_propulsion"));
        } else {
          r.v.aero_model = VehicleConfig::AeroModel::kConstant;
          kConstantAeroFields.read(*a, r.v.aero);
        }
      }},
     {"staged_propulsion",
      [](auto& n, auto& k, auto& r) {
        const auto sp = n.optional_child(k);
        if (!sp) return;
        r.v.staged_propulsion = parse_staged_propulsion(*sp, r.base_directory);
        // The initial values, for completeness (the system reads the stages).
        const auto& first = r.v.staged_propulsion->parameters.stages.front().mass_properties.table;
        r.v.mass_kg = *std::max_element(first.mass_kg.begin(), first.mass_kg.end());
      }}}};

/// /initial while it is read; the attitude and rate offsets are a mission's.
struct InitialReading {
  InitialConditions ic;
  bool mission = false;
};

/// Throws unless `key` of n is absent or the config is a mission's.
void mission_only(const ConfigNode& n, const std::string& key, bool mission) {
  if (!mission && n.has(key)) {
    throw ConfigError(n.path() + "/" + key, "only a mission takes it (a /vehicle sets euler_ned_rad, omega_body_rad_s)");
  }
}

/// An attitude (roll, pitch, yaw) whose pitch is within [-pi/2, pi/2].
Eigen::Vector3d euler_angles(const ConfigNode& n, const std::string& key) {
  const Eigen::Vector3d euler_rad = n.vector3(key, Eigen::Vector3d::Zero());
  if (std::abs(euler_rad.y()) > kHalfPi) {
    throw ConfigError(n.path() + "/" + key + "/1", "expected a pitch angle within [-pi/2, pi/2]");
  }
  return euler_rad;
}

const Fields<InitialReading> kInitialFields{
    "/initial",
    {{"latitude_rad", [](auto& n, auto& k, auto& r) { r.ic.latitude_rad = n.in_range(k, -kHalfPi, kHalfPi); }},
     {"longitude_rad", [](auto& n, auto& k, auto& r) { r.ic.longitude_rad = n.in_range(k, -2 * kPi, 2 * kPi); }},
     {"altitude_m", [](auto& n, auto& k, auto& r) { r.ic.altitude_m = n.in_range(k, -1e4, 1e7); }},
     {"velocity_ned_m_s",
      [](auto& n, auto& k, auto& r) { r.ic.velocity_ned_m_s = n.vector3(k, Eigen::Vector3d::Zero()); }},
     {"euler_ned_rad", [](auto& n, auto& k, auto& r) { r.ic.euler_ned_rad = euler_angles(n, k); }},
     {"omega_body_rad_s",
      [](auto& n, auto& k, auto& r) { r.ic.omega_body_rad_s = n.vector3(k, Eigen::Vector3d::Zero()); }},
     {"omega_relative_to",
      [](auto& n, auto& k, auto& r) {
        r.ic.omega_relative_to = n.one_of(k, {"eci", "ecef"}, "eci") == "ecef" ? InitialConditions::OmegaFrame::kEcef
                                                                             : InitialConditions::OmegaFrame::kEci;
      }},
     {"attitude_offset_rad",
      [](auto& n, auto& k, auto& r) {
        r.ic.attitude_offset_rad = euler_angles(n, k);
        mission_only(n, k, r.mission);
      }},
     {"omega_offset_body_rad_s",
      [](auto& n, auto& k, auto& r) {
        r.ic.omega_offset_body_rad_s = n.vector3(k, Eigen::Vector3d::Zero());
        mission_only(n, k, r.mission);
      }}}};

/// A step count or age limit: 0 (`zero_means`, CVODE's default) or a positive integer.
long age_limit(const ConfigNode& n, const std::string& key, const std::string& zero_means) {
  const long value = n.integer(key, 0);
  if (value < 0) throw ConfigError(n.path() + "/" + key, "expected 0 (" + zero_means + ") or a positive integer");
  return value;
}

/// /solver/absolute_tolerance: keys are state block names, or a prefix with
/// '*' (the mission checks them against its layout; the rigid-body keys apply
/// to every system), so it has no fixed key list.
void parse_absolute_tolerance(const ConfigNode& tol, std::map<std::string, double>& out) {
  for (const std::string& key : tol.keys()) {
    const bool valid = !key.empty() &&
                       key.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_*") == std::string::npos &&
                       key.find('*') >= key.size() - 1;
    if (!valid) throw ConfigError(tol.path() + "/" + key, "expected a state block name, or a prefix followed by *");
    out[key] = tol.in_range(key, 1e-15, 1e6);
  }
}

const Fields<SimConfig> kSolverFields{
    "/solver",
    {{"integrator",
      [](auto& n, auto& k, auto& c) {
        c.solver.kind = parse_integrator_kind(n.one_of(k, {"bdf", "adams", "rk4", "euler"}, "bdf"));
      }},
     {"rtol", [](auto& n, auto& k, auto& c) { c.solver.rtol = n.in_range(k, 1e-14, 1e-2, c.solver.rtol); }},
     {"max_step_s", [](auto& n, auto& k, auto& c) { c.solver.max_step = n.non_negative(k, 0.0); }},
     {"fixed_step_s",
      [](auto& n, auto& k, auto& c) { c.solver.fixed_step = n.in_range(k, 1e-7, 100.0, c.solver.fixed_step); }},
     {"max_steps",
      [](auto& n, auto& k, auto& c) {
        c.solver.max_steps = n.integer(k, c.solver.max_steps);
        if (c.solver.max_steps < 1) throw ConfigError(n.path() + "/" + k, "expected a positive integer");
      }},
     {"max_order",
      [](auto& n, auto& k, auto& c) {
        c.solver.max_order = static_cast<int>(n.integer(k, 0));
        if (c.solver.max_order < 0 || c.solver.max_order > 12) {
          throw ConfigError(n.path() + "/" + k, "expected an integer from 0 (default) to 12");
        }
      }},
     {"quaternion_norm_gain_1_s",
      [](auto& n, auto& k, auto& c) { c.quaternion_norm_gain_1_s = n.in_range(k, 0.0, 100.0, 1.0); }},
     {"absolute_tolerance",
      [](auto& n, auto& k, auto& c) {
        if (const auto tol = n.optional_child(k)) parse_absolute_tolerance(*tol, c.absolute_tolerance);
      }},
     {"jacobian_max_age_steps",
      [](auto& n, auto& k, auto& c) { c.solver.jacobian_max_age_steps = age_limit(n, k, "CVODE's default, 51"); }},
     {"linear_setup_max_age_steps",
      [](auto& n, auto& k, auto& c) { c.solver.linear_setup_max_age_steps = age_limit(n, k, "CVODE's default, 20"); }},
     {"linear_solver",
      [](auto& n, auto& k, auto& c) {
        c.solver.linear_solver = parse_linear_solver_kind(
            n.one_of(k, {"eigen_lu", "sundials_dense", "block_triangular"}, "block_triangular"));
      }},
     {"delta_gamma_max_setup",
      [](auto& n, auto& k, auto& c) { c.solver.delta_gamma_max_setup = n.in_range(k, 0.0, 100.0, 0.0); }}}};

const Fields<SimConfig> kGravityFields{
    "/gravity",
    {{"model", [](auto& n, auto& k, auto& c) {
        c.gravity.model = n.one_of(k, {"j2", "point_mass"}) == "point_mass" ? GravityModel::kPointMass : GravityModel::kJ2;
      }}}};

const Fields<SimConfig> kAtmosphereFields{
    "/atmosphere",
    {{"model",
      [](auto& n, auto& k, auto& c) {
        c.atmosphere.model = n.one_of(k, {"us1976", "table"}) == "table" ? AtmosphereConfig::Model::kTable
                                                                         : AtmosphereConfig::Model::kUs1976;
      }},
     {"file",  // read with model "table" only
      [](auto& n, auto& k, auto& c) {
        if (c.atmosphere.model == AtmosphereConfig::Model::kTable) c.atmosphere.file = n.string(k);
      }},
     {"altitude_policy",
      [](auto& n, auto& k, auto& c) {
        c.atmosphere.altitude_policy = n.one_of(k, {"clamp", "error"}, "clamp") == "error"
                                           ? AtmosphereConfig::AltitudePolicy::kError
                                           : AtmosphereConfig::AltitudePolicy::kClamp;
      }},
     {"vacuum_above_m",
      [](auto& n, auto& k, auto& c) {
        if (n.has(k)) c.atmosphere.vacuum_above_m = n.in_range(k, 0.0, 1e7);
      }}}};

/// The table of /atmosphere/file (model "table"), checked by building the model.
AtmosphereTableData read_atmosphere_table(const AtmosphereConfig& a, const std::string& base_directory) {
  const std::string path = resolve_data_file(base_directory, a.file);
  try {
    const CsvTable csv = read_csv_table(path, {"altitude_m", "temperature_K", "pressure_Pa", "density_kg_m3"});
    AtmosphereTableData data{csv.column("altitude_m"), csv.column("temperature_K"), csv.column("pressure_Pa"),
                             csv.column("density_kg_m3")};
    TableAtmosphereParameters params;
    params.edge = a.altitude_policy == AtmosphereConfig::AltitudePolicy::kError ? EdgePolicy::kError
                                                                                : EdgePolicy::kClamp;
    try {
      const TableAtmosphere check(data, params);  // the model's validation, at start-up
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    return data;
  } catch (const std::exception& e) {  // the table file: name its JSON path too
    throw ConfigError("/atmosphere/file", e.what());
  }
}

const Fields<SimConfig> kOutputFields{
    "/output",
    {{"interval_s",
      [](auto& n, auto& k, auto& c) {
        c.solver.output_interval = n.in_range(k, 1e-6, 1e6, c.solver.output_interval);
      }},
     {"signals", [](auto& n, auto& k, auto& c) {
        if (!n.has(k)) return;
        const nlohmann::json& v = n.json()[k];
        if (v.is_string()) {
          c.output_signals = {n.one_of(k, {"all", "kinematic"})};
        } else if (v.is_array()) {
          c.output_signals = n.string_array(k);
          if (c.output_signals.empty()) throw ConfigError("/output/signals", "expected at least one signal name");
        } else {
          throw ConfigError("/output/signals", "expected \"all\", \"kinematic\" or an array of signal names");
        }
      }}}};

const Fields<StopConfig> kStopFields{
    "/stop",
    {{"time_s", [](auto& n, auto& k, auto& s) { s.time_s = n.positive(k); }},
     {"ground_altitude_m",
      [](auto& n, auto& k, auto& s) {
        if (n.has(k)) s.ground_altitude_m = n.in_range(k, -1e4, 1e6);
      }}}};

const Fields<FaultConfig> kFaultFields{
    "/fault",
    {{"signal",
      [](auto& n, auto& k, auto& f) {
        const std::string signal = n.one_of(k, {"aero_force", "gravity", "atmosphere"});
        f.signal = signal == "aero_force" ? FaultSignal::kAeroForce
                   : signal == "gravity"  ? FaultSignal::kGravity
                                          : FaultSignal::kAtmosphere;
      }},
     {"time_s", [](auto& n, auto& k, auto& f) { f.time_s = n.non_negative(k); }}}};

/// Reads optional object `key` of n with `fields` into target.
template <class T>
void read_optional(const ConfigNode& n, const std::string& key, const Fields<T>& fields, T& target) {
  if (const auto child = n.optional_child(key)) fields.read(*child, target);
}

const Fields<SimConfig> kRootFields{
    "/",
    {{"name", [](auto& n, auto& k, auto& c) { c.name = n.string(k, "unnamed"); }},
     {"description", [](auto& n, auto& k, auto& c) { c.description = n.string(k, ""); }},
     {"earth", [](auto& n, auto& k, auto& c) { read_optional(n, k, kEarthFields, c.earth); }},
     {"gravity", [](auto& n, auto& k, auto& c) { read_optional(n, k, kGravityFields, c); }},
     {"atmosphere",
      [](auto& n, auto& k, auto& c) {
        const auto a = n.optional_child(k);
        if (!a) return;
        kAtmosphereFields.read(*a, c);
        if (c.atmosphere.model == AtmosphereConfig::Model::kTable) {
          c.atmosphere.table = read_atmosphere_table(c.atmosphere, c.base_directory);
        }
      }},
     {"wind",
      [](auto& n, auto& k, auto& c) {
        if (const auto w = n.optional_child(k)) c.wind = parse_wind(*w, c.base_directory);
      }},
     {"vehicle",
      [](auto& n, auto& k, auto& c) {
        if (n.has("mission")) {
          if (n.has(k)) {
            throw ConfigError("/vehicle", "a mission config describes its vehicle in /mission; remove /vehicle");
          }
          return;
        }
        VehicleReading r;
        r.base_directory = c.base_directory;
        kVehicleFields.read(n.object(k), r);
        c.vehicle = std::move(r.v);
      }},
     {"initial",
      [](auto& n, auto& k, auto& c) {
        InitialReading r;
        r.mission = n.has("mission");
        kInitialFields.read(n.object(k), r);
        c.initial = r.ic;
      }},
     {"solver", [](auto& n, auto& k, auto& c) { read_optional(n, k, kSolverFields, c); }},
     {"output", [](auto& n, auto& k, auto& c) { read_optional(n, k, kOutputFields, c); }},
     {"stop", [](auto& n, auto& k, auto& c) { kStopFields.read(n.object(k), c.stop); }},
     {"fault",
      [](auto& n, auto& k, auto& c) {
        if (!n.has(k)) return;
        FaultConfig f;
        kFaultFields.read(n.object(k), f);
        c.fault = f;
      }},
     {"provenance", [](auto&, auto&, auto&) {}},  // for people, any JSON value
     {"mission",
      [](auto& n, auto& k, auto& c) {
        if (n.has(k)) c.mission = std::make_shared<const MissionConfig>(parse_mission(n.object(k), c.base_directory));
      }},
     {"dynamics",
      [](auto& n, auto& k, auto& c) {
        c.dynamics = n.one_of(k, {"six_dof", "point_mass"}, "six_dof") == "point_mass" ? Dynamics::kPointMass
                                                                                       : Dynamics::kSixDof;
        if (c.dynamics == Dynamics::kPointMass && !c.mission) {
          throw ConfigError("/dynamics", "\"point_mass\" needs a mission (/mission): a /vehicle flies in six_dof only");
        }
      }},
     {"optimize", [](auto&, auto&, auto&) {}}}};  // read by the optimiser (sim/reference/ascent_optimizer.h)

}  // namespace

SimConfig parse_config(const nlohmann::json& j, const std::string& base_directory) {
  SimConfig c;
  c.source = j;
  c.base_directory = base_directory;
  kRootFields.read(ConfigNode(j), c);
  if (c.solver.kind == IntegratorKind::kRk4 || c.solver.kind == IntegratorKind::kEuler) {
    if (c.solver.fixed_step > c.stop.time_s) {
      throw ConfigError("/solver/fixed_step_s", "expected a step no longer than /stop/time_s");
    }
  }
  return c;
}

SimConfig load_config_file(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  const std::string dir = std::filesystem::absolute(std::filesystem::path(path)).parent_path().string();
  return parse_config(j, dir);
}

}  // namespace rlvsim
