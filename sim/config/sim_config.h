#pragma once
// The configuration of one run, as plain structs mapped one to one onto the
// JSON config (SI units, radians; key names carry their unit). parse_config()
// validates everything before anything runs: an unknown key, a missing
// required key, a wrong type or a value out of range throws ConfigError whose
// message names the JSON path and what was expected. Every data file the
// config names is read here too (the structs hold the parsed tables). Each
// object's keys come from one table (sim/config/config_fields.h); every key
// with its unit, range and default is in docs/config.md.
//
// Top-level keys:
//   name, description        strings
//   earth                    EarthConstants (+ "inverse_flattening" as an alternative to "flattening")
//   gravity   {model: j2 | point_mass}
//   atmosphere{model: us1976 | table, file, altitude_policy: clamp | error, vacuum_above_m (optional)}
//   wind      {model: none | constant | profile, ...}
//   vehicle   {mass_kg, inertia_kg_m2{Ixx..Iyz}, cm_body_m, aero{model: none | constant | tabulated, ...},
//              staged_propulsion{...} (optional; then mass, inertia and CM come from its stages)}
//   initial   {latitude_rad, longitude_rad, altitude_m, velocity_ned_m_s, euler_ned_rad,
//              omega_body_rad_s, omega_relative_to: eci | ecef; for a mission, which derives
//              its pad attitude and rate: attitude_offset_rad [3], omega_offset_body_rad_s [3]}
//   solver    {integrator, rtol, max_step_s, fixed_step_s, max_steps, max_order,
//              quaternion_norm_gain_1_s, absolute_tolerance{<block>: value}} (in the mission any
//              state block, or a prefix with *, e.g. "actuator_*"; elsewhere the rigid-body blocks)
//   output    {interval_s}
//   stop      {time_s, ground_altitude_m (optional: stop at ground impact)}
//   fault     {signal, time_s}   fault injection for reliability tests (optional)
//   mission   the WBRV mission (sim/config/mission_config.h); replaces "vehicle"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "model/earth_constants.h"
#include "model/staged_propulsion.h"
#include "model/gravity.h"
#include "model/table.h"
#include "model/table_atmosphere.h"
#include "model/tabulated_rocket_aero.h"
#include "sim/config/wind_config.h"
#include "solvers/integrator.h"

namespace rlvsim {

struct MissionConfig;  // sim/config/mission_config.h

struct GravityConfig {
  GravityModel model = GravityModel::kJ2;  ///< "j2" (eq. 15) or "point_mass"
};

struct AtmosphereConfig {
  enum class Model { kUs1976, kTable };
  /// Outside the model's altitude range: hold the edge value, or fail.
  enum class AltitudePolicy { kClamp, kError };
  Model model = Model::kUs1976;  ///< "us1976" or "table"
  std::string file;              ///< model "table": the CSV file, as written
  /// Model "table": the CSV named by "file" (columns altitude_m, temperature_K,
  /// pressure_Pa, density_kg_m3), read and checked when the config is parsed.
  std::optional<AtmosphereTableData> table;
  AltitudePolicy altitude_policy = AltitudePolicy::kClamp;  ///< "clamp" or "error"
  std::optional<double> vacuum_above_m;   ///< [m] vacuum above this altitude (model/vacuum_above_atmosphere.h)
};

struct ConstantAeroConfig {
  double reference_area_m2 = 1.0, reference_span_m = 1.0, reference_chord_m = 1.0;
  double CD = 0, CL = 0, CY = 0, Cl = 0, Cm = 0, Cn = 0;
  double Clp = 0, Clr = 0, Cmq = 0, Cnp = 0, Cnr = 0;
  Eigen::Vector3d mrc_body_m = Eigen::Vector3d::Zero();
};

/// /vehicle/aero with model "tabulated" (model/tabulated_rocket_aero.h):
///   reference_area_m2, reference_span_m, reference_chord_m   [m^2], [m], [m] (> 0; span and chord default 1)
///   tables {CD, CL, CY, Cl, Cm, Cn: file}  CSV files of two columns: the variable
///            (alpha_rad, beta_rad, total_alpha_rad or mach) and the coefficient,
///            named as the key; a missing coefficient is 0
///   edge    "clamp" (default), "error" or "extrapolate" outside a table's range
///   mrc_body_m  [m] moment reference centre (default 0; with staged propulsion
///            each stage gives its own and this key is refused)
struct TabulatedAeroConfig {
  TabulatedRocketAeroParameters parameters;
  Eigen::Vector3d mrc_body_m = Eigen::Vector3d::Zero();
};

/// /vehicle/staged_propulsion (model/staged_propulsion.h):
///   isp_reference_gravity_m_s2   [m/s^2] g0 in mdot = T / (Isp g0)        default 9.80665
///   inertia_rate_moment_factor   [-] k of the variable-mass term -k (dI/dt) omega
///                                 in the angular equation, in [0, 1]      default 0
///   stages[]  {name, thrust_N, isp_s, ignition_delay_s (0 for the first),
///              mrc_body_m, mass_properties {file, key: "mass", edge}
///              (sim/config/propulsion_config.h), description, provenance}
struct StagedPropulsionConfig {
  StagedPropulsionParameters parameters;
  double inertia_rate_moment_factor = 0.0;  ///< [-] k, see sim/generic/six_dof_system.h
};

struct VehicleConfig {
  double mass_kg = 1.0;
  double Ixx = 1, Iyy = 1, Izz = 1, Ixy = 0, Ixz = 0, Iyz = 0;  ///< [kg m^2]
  Eigen::Vector3d cm_body_m = Eigen::Vector3d::Zero();  ///< [m] CM w.r.t. the body reference point
  enum class AeroModel { kNone, kConstant, kTabulated };
  AeroModel aero_model = AeroModel::kNone;  ///< "none", "constant" or "tabulated"
  ConstantAeroConfig aero;
  TabulatedAeroConfig tabulated_aero;  ///< aero_model "tabulated"
  /// When present, mass, CM and inertia come from the stages' tables (the
  /// keys mass_kg, inertia_kg_m2 and cm_body_m are then refused).
  std::optional<StagedPropulsionConfig> staged_propulsion;
};

struct InitialConditions {
  double latitude_rad = 0, longitude_rad = 0, altitude_m = 0;   ///< geodetic
  Eigen::Vector3d velocity_ned_m_s = Eigen::Vector3d::Zero();   ///< Earth-relative, NED axes
  Eigen::Vector3d euler_ned_rad = Eigen::Vector3d::Zero();      ///< roll, pitch, yaw (3-2-1) w.r.t. NED
  Eigen::Vector3d omega_body_rad_s = Eigen::Vector3d::Zero();   ///< body axes
  /// The frame omega_body_rad_s is measured against ("eci" or "ecef").
  enum class OmegaFrame { kEci, kEcef };
  OmegaFrame omega_relative_to = OmegaFrame::kEci;
  /// [rad] mission only (dispersion): roll, pitch, yaw (3-2-1) of the body
  /// w.r.t. the pad attitude the mission derives from its guidance (6-DOF;
  /// the point mass has no attitude state and ignores both offsets)
  Eigen::Vector3d attitude_offset_rad = Eigen::Vector3d::Zero();
  /// [rad/s] mission only (dispersion): added to the body rate on the pad
  /// (body axes, relative to the Earth); held through the hold-down
  Eigen::Vector3d omega_offset_body_rad_s = Eigen::Vector3d::Zero();
};

struct StopConfig {
  double time_s = 30.0;                     ///< [s] final time
  std::optional<double> ground_altitude_m;  ///< stop when the geodetic altitude falls through this
};

/// The signal a fault injection turns into NaN (config "fault/signal").
enum class FaultSignal { kAeroForce, kGravity, kAtmosphere };

struct FaultConfig {
  FaultSignal signal = FaultSignal::kAeroForce;  ///< "aero_force", "gravity" or "atmosphere"
  double time_s = 0.0;  ///< [s] from this time on
};

/// How the vehicle's motion is integrated: 6-DOF rigid body, or point mass
/// (3-DOF: attitude follows the guidance, aerodynamics trimmed; sim/mission/point_mass_mission.h).
enum class Dynamics { kSixDof, kPointMass };

struct SimConfig {
  std::string name;
  std::string description;
  Dynamics dynamics = Dynamics::kSixDof;  ///< "dynamics": "six_dof" (default) or "point_mass"
  EarthConstants earth;
  GravityConfig gravity;
  AtmosphereConfig atmosphere;
  WindConfig wind;
  VehicleConfig vehicle;
  InitialConditions initial;
  IntegratorSettings solver;
  double quaternion_norm_gain_1_s = 1.0;  ///< [1/s] see model/rigid_body.h
  std::map<std::string, double> absolute_tolerance;  ///< per state block, overrides defaults
  StopConfig stop;
  /// /output/signals: empty = every signal; {"kinematic"}; or signal names
  /// (resolved against the system by sim/run/signal_selection.h).
  std::vector<std::string> output_signals;
  std::optional<FaultConfig> fault;
  /// The WBRV mission (section "mission"); when present, "vehicle" is not used.
  std::shared_ptr<const MissionConfig> mission;
  std::string base_directory;  ///< folder of the config file: relative data paths resolve from here
  nlohmann::json source;       ///< the config exactly as read
};

/// Validates and converts a JSON config. base_directory resolves relative
/// file paths. Throws ConfigError (io/config_reader.h).
SimConfig parse_config(const nlohmann::json& j, const std::string& base_directory);

/// Reads and parses a config file.
SimConfig load_config_file(const std::string& path);

}  // namespace rlvsim
