#include "sim/config/sim_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <Eigen/Eigenvalues>

#include "io/config_reader.h"
#include "io/csv_table.h"
#include "sim/config/mission_config.h"
#include "sim/config/propulsion_config.h"

namespace rlvsim {

namespace {

EarthConstants parse_earth(const ConfigNode& n) {
  n.expect_only({"equatorial_radius_m", "flattening", "inverse_flattening", "rotation_rate_rad_s",
                 "mu_m3_s2", "j2"});
  EarthConstants e;  // defaults: the paper's Table 1
  e.equatorial_radius_m = n.in_range("equatorial_radius_m", 1e3, 1e8, e.equatorial_radius_m);
  if (n.has("flattening") && n.has("inverse_flattening")) {
    throw ConfigError(n.path() + "/inverse_flattening",
                      "give either flattening or inverse_flattening, not both");
  }
  if (n.has("inverse_flattening")) {
    e.flattening = 1.0 / n.in_range("inverse_flattening", 1.0, 1e12);
  } else {
    e.flattening = n.in_range("flattening", 0.0, 0.5, e.flattening);
  }
  e.rotation_rate_rad_s = n.in_range("rotation_rate_rad_s", -1e-2, 1e-2, e.rotation_rate_rad_s);
  e.mu_m3_s2 = n.positive("mu_m3_s2", e.mu_m3_s2);
  e.j2 = n.in_range("j2", -0.1, 0.1, e.j2);
  return e;
}

WindConfig parse_wind(const ConfigNode& n) {
  WindConfig w;
  w.model = n.one_of("model", {"none", "constant", "profile"});
  if (w.model == "none") {
    n.expect_only({"model"});
  } else if (w.model == "constant") {
    n.expect_only({"model", "velocity_ned_m_s"});
    w.constant_ned_m_s = n.vector3("velocity_ned_m_s");
  } else {
    n.expect_only({"model", "file", "altitude_column", "altitude_scale_m", "north_column", "east_column", "scale",
                   "perturbation", "interpolation"});
    if (n.has("perturbation")) w.perturbation = parse_wind_perturbation(n.object("perturbation"));
    w.interpolation = table_interpolation(n);
    w.altitude_scale_m = n.positive("altitude_scale_m", 1.0);
    w.file = n.string("file");
    w.altitude_column = n.string("altitude_column", w.altitude_column);
    w.north_column = n.string("north_column", w.north_column);
    w.east_column = n.string("east_column", w.east_column);
    w.scale = n.in_range("scale", -100.0, 100.0, 1.0);
  }
  return w;
}

void parse_rigid_mass_properties(const ConfigNode& n, VehicleConfig& v) {
  v.mass_kg = n.positive("mass_kg");
  const ConfigNode I = n.object("inertia_kg_m2");
  I.expect_only({"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"});
  v.Ixx = I.positive("Ixx");
  v.Iyy = I.positive("Iyy");
  v.Izz = I.positive("Izz");
  v.Ixy = I.number("Ixy", 0.0);
  v.Ixz = I.number("Ixz", 0.0);
  v.Iyz = I.number("Iyz", 0.0);
  // A physical inertia tensor is positive definite and its principal moments
  // obey the triangle inequality (each at most the sum of the other two).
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
  v.cm_body_m = n.vector3("cm_body_m", Eigen::Vector3d::Zero());
}

std::string vehicle_data_path(const std::string& file, const std::string& base_directory) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || base_directory.empty()) return p.string();
  return (std::filesystem::path(base_directory) / p).string();
}

/// /vehicle/aero with model "tabulated": reads the coefficient tables.
TabulatedAeroConfig parse_tabulated_aero(const ConfigNode& a, const std::string& base_directory,
                                         bool staged) {
  a.expect_only({"model", "reference_area_m2", "reference_span_m", "reference_chord_m", "tables", "edge",
                 "mrc_body_m", "description", "provenance"});
  a.string("description", "");  // type checks only
  a.string("provenance", "");
  TabulatedAeroConfig c;
  TabulatedRocketAeroParameters& p = c.parameters;
  p.reference_area_m2 = a.positive("reference_area_m2");
  p.reference_span_m = a.positive("reference_span_m", 1.0);
  p.reference_chord_m = a.positive("reference_chord_m", 1.0);
  const EdgePolicy edge = parse_edge_policy(a.one_of("edge", {"clamp", "error", "extrapolate"}, "clamp"));
  if (staged && a.has("mrc_body_m")) {
    throw ConfigError(a.path() + "/mrc_body_m",
                      "with /vehicle/staged_propulsion each stage gives its mrc_body_m; remove this key");
  }
  c.mrc_body_m = a.vector3("mrc_body_m", Eigen::Vector3d::Zero());
  const ConfigNode tables = a.object("tables");
  tables.expect_only({"CD", "CL", "CY", "Cl", "Cm", "Cn"});
  for (std::size_t k = 0; k < kAeroCoefficientNames.size(); ++k) {
    const std::string name = kAeroCoefficientNames[k];
    if (!tables.has(name)) continue;
    const std::string where = tables.path() + "/" + name;
    const std::string path = vehicle_data_path(tables.string(name), base_directory);
    try {
      const CsvTable csv = read_csv_table(path);
      if (csv.columns.size() != 2 || csv.columns[1] != name ||
          !aero_variable_from_axis_name(csv.columns[0])) {
        throw std::runtime_error(path + ": expected two columns, the variable (alpha_rad, beta_rad, "
                                 "total_alpha_rad or mach) and " + name);
      }
      p.tables[k] = table_from_csv(csv, csv.columns[0], name, edge);
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw ConfigError(where, e.what());
    }
  }
  try {
    TabulatedRocketAero check(p);  // the model's validation, at start-up
  } catch (const std::exception& e) {
    throw ConfigError(a.path(), e.what());
  }
  return c;
}

/// /vehicle/staged_propulsion: the stages and their mass-properties files.
StagedPropulsionConfig parse_staged_propulsion(const ConfigNode& n, const std::string& base_directory) {
  n.expect_only({"isp_reference_gravity_m_s2", "inertia_rate_moment_factor", "stages", "description",
                 "provenance"});
  n.string("description", "");
  n.string("provenance", "");
  StagedPropulsionConfig c;
  c.parameters.isp_reference_gravity_m_s2 = n.in_range("isp_reference_gravity_m_s2", 1.0, 100.0, 9.80665);
  c.inertia_rate_moment_factor = n.in_range("inertia_rate_moment_factor", 0.0, 1.0, 0.0);
  const std::vector<ConfigNode> stages = n.array_of_objects("stages");
  if (stages.empty()) throw ConfigError(n.path() + "/stages", "expected at least one stage");
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const ConfigNode& s = stages[k];
    s.expect_only({"name", "thrust_N", "isp_s", "ignition_delay_s", "mrc_body_m", "mass_properties",
                   "description", "provenance"});
    s.string("description", "");
    s.string("provenance", "");
    RocketStageParameters st;
    st.name = s.string("name");
    st.thrust_N = s.in_range("thrust_N", 1e-3, 1e9);
    st.isp_s = s.in_range("isp_s", 1.0, 1e5);
    if (k == 0) {
      st.ignition_delay_s = s.in_range("ignition_delay_s", 0.0, 0.0, 0.0);
    } else {
      st.ignition_delay_s = s.in_range("ignition_delay_s", 0.0, 1e6);
    }
    st.mrc_body_m = s.vector3("mrc_body_m");
    const ConfigNode mp = s.object("mass_properties");
    st.mass_properties = parse_mass_properties(mp, base_directory);
    if (st.mass_properties.key != MassPropertiesKey::kMass) {
      throw ConfigError(mp.path() + "/key", "a stage's mass properties must be keyed on \"mass\"");
    }
    c.parameters.stages.push_back(std::move(st));
  }
  try {
    StagedPropulsion check(c.parameters);  // the model's validation, at start-up
  } catch (const std::exception& e) {
    throw ConfigError(n.path() + "/stages", e.what());
  }
  return c;
}

VehicleConfig parse_vehicle(const ConfigNode& n, const std::string& base_directory) {
  n.expect_only({"mass_kg", "inertia_kg_m2", "cm_body_m", "aero", "staged_propulsion"});
  VehicleConfig v;
  if (const auto sp = n.optional_child("staged_propulsion")) {
    for (const char* key : {"mass_kg", "inertia_kg_m2", "cm_body_m"}) {
      if (n.has(key)) {
        throw ConfigError(n.path() + "/" + key, "with /vehicle/staged_propulsion the mass properties come "
                                                "from the stages' mass_properties files; remove this key");
      }
    }
    v.staged_propulsion = parse_staged_propulsion(*sp, base_directory);
    // The initial values, for completeness (the system reads the stages).
    const auto& first = v.staged_propulsion->parameters.stages.front().mass_properties.table;
    v.mass_kg = *std::max_element(first.mass_kg.begin(), first.mass_kg.end());
  } else {
    parse_rigid_mass_properties(n, v);
  }
  if (const auto a = n.optional_child("aero")) {
    v.aero_model = a->one_of("model", {"none", "constant", "tabulated"});
    if (v.aero_model == "none") {
      a->expect_only({"model"});
    } else if (v.aero_model == "tabulated") {
      v.tabulated_aero = parse_tabulated_aero(*a, base_directory, v.staged_propulsion.has_value());
    } else {
      a->expect_only({"model", "reference_area_m2", "reference_span_m", "reference_chord_m", "CD", "CL",
                      "CY", "Cl", "Cm", "Cn", "Clp", "Clr", "Cmq", "Cnp", "Cnr", "mrc_body_m"});
      ConstantAeroConfig& c = v.aero;
      c.reference_area_m2 = a->positive("reference_area_m2");
      c.reference_span_m = a->positive("reference_span_m", 1.0);
      c.reference_chord_m = a->positive("reference_chord_m", 1.0);
      c.CD = a->number("CD", 0.0);
      c.CL = a->number("CL", 0.0);
      c.CY = a->number("CY", 0.0);
      c.Cl = a->number("Cl", 0.0);
      c.Cm = a->number("Cm", 0.0);
      c.Cn = a->number("Cn", 0.0);
      c.Clp = a->number("Clp", 0.0);
      c.Clr = a->number("Clr", 0.0);
      c.Cmq = a->number("Cmq", 0.0);
      c.Cnp = a->number("Cnp", 0.0);
      c.Cnr = a->number("Cnr", 0.0);
      c.mrc_body_m = a->vector3("mrc_body_m", Eigen::Vector3d::Zero());
    }
  }
  return v;
}

InitialConditions parse_initial(const ConfigNode& n) {
  n.expect_only({"latitude_rad", "longitude_rad", "altitude_m", "velocity_ned_m_s", "euler_ned_rad",
                 "omega_body_rad_s", "omega_relative_to", "attitude_offset_rad", "omega_offset_body_rad_s"});
  InitialConditions ic;
  constexpr double kHalfPi = 1.5707963267948966;
  constexpr double kPi = 3.141592653589793;
  ic.latitude_rad = n.in_range("latitude_rad", -kHalfPi, kHalfPi);
  ic.longitude_rad = n.in_range("longitude_rad", -2 * kPi, 2 * kPi);
  ic.altitude_m = n.in_range("altitude_m", -1e4, 1e7);
  ic.velocity_ned_m_s = n.vector3("velocity_ned_m_s", Eigen::Vector3d::Zero());
  ic.euler_ned_rad = n.vector3("euler_ned_rad", Eigen::Vector3d::Zero());
  if (std::abs(ic.euler_ned_rad.y()) > kHalfPi) {
    throw ConfigError(n.path() + "/euler_ned_rad/1", "expected a pitch angle within [-pi/2, pi/2]");
  }
  ic.omega_body_rad_s = n.vector3("omega_body_rad_s", Eigen::Vector3d::Zero());
  ic.omega_relative_to = n.one_of("omega_relative_to", {"eci", "ecef"}, "eci");
  ic.attitude_offset_rad = n.vector3("attitude_offset_rad", Eigen::Vector3d::Zero());
  if (std::abs(ic.attitude_offset_rad.y()) > kHalfPi) {
    throw ConfigError(n.path() + "/attitude_offset_rad/1", "expected a pitch angle within [-pi/2, pi/2]");
  }
  ic.omega_offset_body_rad_s = n.vector3("omega_offset_body_rad_s", Eigen::Vector3d::Zero());
  return ic;
}

void parse_solver(const ConfigNode& n, SimConfig& c) {
  n.expect_only({"integrator", "rtol", "max_step_s", "fixed_step_s", "max_steps", "max_order",
                 "quaternion_norm_gain_1_s", "absolute_tolerance", "jacobian_max_age_steps",
                 "linear_setup_max_age_steps", "linear_solver", "delta_gamma_max_setup"});
  IntegratorSettings& s = c.solver;
  s.kind = parse_integrator_kind(n.one_of("integrator", {"bdf", "adams", "rk4", "euler"}, "bdf"));
  s.rtol = n.in_range("rtol", 1e-14, 1e-2, s.rtol);
  s.max_step = n.non_negative("max_step_s", 0.0);
  s.fixed_step = n.in_range("fixed_step_s", 1e-7, 100.0, s.fixed_step);
  s.max_steps = n.integer("max_steps", s.max_steps);
  if (s.max_steps < 1) throw ConfigError(n.path() + "/max_steps", "expected a positive integer");
  s.max_order = static_cast<int>(n.integer("max_order", 0));
  if (s.max_order < 0 || s.max_order > 12) {
    throw ConfigError(n.path() + "/max_order", "expected an integer from 0 (default) to 12");
  }
  s.linear_solver = parse_linear_solver_kind(n.one_of("linear_solver", {"eigen_lu", "sundials_dense", "block_triangular"}, "block_triangular"));
  s.jacobian_max_age_steps = n.integer("jacobian_max_age_steps", 0);
  if (s.jacobian_max_age_steps < 0) {
    throw ConfigError(n.path() + "/jacobian_max_age_steps", "expected 0 (CVODE's default, 51) or a positive integer");
  }
  s.linear_setup_max_age_steps = n.integer("linear_setup_max_age_steps", 0);
  if (s.linear_setup_max_age_steps < 0) {
    throw ConfigError(n.path() + "/linear_setup_max_age_steps",
                      "expected 0 (CVODE's default, 20) or a positive integer");
  }
  s.delta_gamma_max_setup = n.in_range("delta_gamma_max_setup", 0.0, 100.0, 0.0);
  c.quaternion_norm_gain_1_s = n.in_range("quaternion_norm_gain_1_s", 0.0, 100.0, 1.0);
  if (const auto tol = n.optional_child("absolute_tolerance")) {
    // Keys: state block names, or a prefix with '*' (the mission checks
    // them against its layout; the rigid-body keys apply to every system).
    for (const std::string& key : tol->keys()) {
      const bool valid = !key.empty() && key.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_*") == std::string::npos &&
                         key.find('*') >= key.size() - 1;
      if (!valid) throw ConfigError(tol->path() + "/" + key, "expected a state block name, or a prefix followed by *");
      c.absolute_tolerance[key] = tol->in_range(key, 1e-15, 1e6);
    }
  }
}

}  // namespace

SimConfig parse_config(const nlohmann::json& j, const std::string& base_directory) {
  const ConfigNode root(j);
  root.expect_only({"name", "description", "earth", "gravity", "atmosphere", "wind", "vehicle",
                    "initial", "solver", "output", "stop", "fault", "provenance", "mission", "dynamics",
                    "optimize"});
  SimConfig c;
  c.source = j;
  c.base_directory = base_directory;
  c.name = root.string("name", "unnamed");
  c.description = root.string("description", "");
  c.dynamics = root.one_of("dynamics", {"six_dof", "point_mass"}, "six_dof") == "point_mass" ? Dynamics::kPointMass
                                                                                            : Dynamics::kSixDof;
  if (const auto e = root.optional_child("earth")) c.earth = parse_earth(*e);
  if (const auto g = root.optional_child("gravity")) {
    g->expect_only({"model"});
    c.gravity.model = g->one_of("model", {"j2", "point_mass"});
  }
  if (const auto a = root.optional_child("atmosphere")) {
    a->expect_only({"model", "file", "altitude_policy", "vacuum_above_m"});
    c.atmosphere.model = a->one_of("model", {"us1976", "table"});
    if (c.atmosphere.model == "table") c.atmosphere.file = a->string("file");
    c.atmosphere.altitude_policy = a->one_of("altitude_policy", {"clamp", "error"}, "clamp");
    if (a->has("vacuum_above_m")) c.atmosphere.vacuum_above_m = a->in_range("vacuum_above_m", 0.0, 1e7);
  }
  if (const auto w = root.optional_child("wind")) c.wind = parse_wind(*w);
  if (root.has("mission")) {
    if (root.has("vehicle")) {
      throw ConfigError("/vehicle", "a mission config describes its vehicle in /mission; remove /vehicle");
    }
    c.mission = std::make_shared<const MissionConfig>(parse_mission(root.object("mission"), base_directory));
  } else {
    c.vehicle = parse_vehicle(root.object("vehicle"), base_directory);
    if (c.dynamics == Dynamics::kPointMass) {
      throw ConfigError("/dynamics", "\"point_mass\" needs a mission (/mission): a /vehicle flies in six_dof only");
    }
  }
  c.initial = parse_initial(root.object("initial"));
  for (const char* key : {"attitude_offset_rad", "omega_offset_body_rad_s"}) {
    if (!c.mission && root.object("initial").has(key)) {
      throw ConfigError(std::string("/initial/") + key, "only a mission takes it (a /vehicle sets euler_ned_rad, omega_body_rad_s)");
    }
  }
  if (const auto s = root.optional_child("solver")) parse_solver(*s, c);
  if (const auto o = root.optional_child("output")) {
    o->expect_only({"interval_s", "signals"});
    c.solver.output_interval = o->in_range("interval_s", 1e-6, 1e6, c.solver.output_interval);
    if (o->has("signals")) {
      const nlohmann::json& v = o->json()["signals"];
      if (v.is_string()) {
        c.output_signals = {o->one_of("signals", {"all", "kinematic"})};
      } else if (v.is_array()) {
        c.output_signals = o->string_array("signals");
        if (c.output_signals.empty()) throw ConfigError("/output/signals", "expected at least one signal name");
      } else {
        throw ConfigError("/output/signals", "expected \"all\", \"kinematic\" or an array of signal names");
      }
    }
  }
  const ConfigNode stop = root.object("stop");
  stop.expect_only({"time_s", "ground_altitude_m"});
  c.stop.time_s = stop.positive("time_s");
  if (stop.has("ground_altitude_m")) c.stop.ground_altitude_m = stop.in_range("ground_altitude_m", -1e4, 1e6);
  if (const auto f = root.optional_child("fault")) {
    f->expect_only({"signal", "time_s"});
    FaultConfig fc;
    const std::string signal = f->one_of("signal", {"aero_force", "gravity", "atmosphere"});
    fc.signal = signal == "aero_force" ? FaultSignal::kAeroForce
                : signal == "gravity"  ? FaultSignal::kGravity
                                       : FaultSignal::kAtmosphere;
    fc.time_s = f->non_negative("time_s");
    c.fault = fc;
  }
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
