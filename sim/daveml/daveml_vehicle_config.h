#pragma once
// DavemlVehicleConfig: a vehicle assembled from DAVE-ML models by name, read
// from one JSON file. The file holds two sections:
//   "sim":            an ordinary run config (sim/config/sim_config.h: earth,
//                     gravity, atmosphere, wind, initial, solver, output,
//                     stop); its vehicle section is unused;
//   "daveml_vehicle": the models and their wiring:
//     "models": [ { "name": "aero", "file": "F16_aero.dml",
//                   "inputs": { "<varID>": <source>, ... } }, ... ]
//       evaluated in this order; a source is one of
//         {"signal": "<simulation signal>"[, "unit": "<unit>"]}
//         {"model": "<earlier model>", "var": "<varID>"}
//         {"value": <number in the model's units>}
//         {"schedule": [[t_s, value], ...]}  (steps: the value of the last
//                                             t_s <= t; each t_s is a
//                                             discontinuity of the run)
//       An input not listed keeps the file's initialValue (an error at
//       start-up if it has none).
//     "aero_coefficients": {"model", "force": [CX, CY, CZ varIDs],
//       "moment": [Cl, Cm, Cn], "area", "span", "chord" (varIDs)}:
//       F = C q S, L = Cl q S b, M = Cm q S c, N = Cn q S b, about the MRC;
//     "forces": [{"model", "force": [X, Y, Z], "moment": [L, M, N]}]: body
//       forces and moments about the MRC ("" for none);
//     "mass_properties": {"model", "mass", "inertia": [Ixx, Iyy, Izz, Ixy,
//       Ixz, Iyz], "cm_wrt_mrc": [x, y, z]} (products as in
//       model/rigid_body.h inertia_tensor);
//     "states" (optional): [{"name", "input": "<model>.<varID>",
//       "derivative": "<model>.<varID>", "initial", "absolute_tolerance"}]:
//       model states as named state blocks (DavemlStateConfig);
//     "initial_rates" (optional, "config" or "level"; default "config"):
//       "config" takes /sim/initial/omega_body_rad_s; "level" gives the body
//       the rotation of the local NED frame (Earth rotation plus the
//       transport rate of the initial velocity over the ellipsoid), the
//       straight-and-level flight of the NESC F-16 trims;
//     "trim" (optional): {"controls": ["<model>.<varID>", "<model>.<varID>"]}:
//       the two constant inputs and the initial pitch angle are solved for
//       zero airspeed rate, zero altitude acceleration and zero pitch
//       acceleration at t = 0 (wings level, the initial velocity kept);
//       "hold": {"<model>.<varID>": value, ...} sets wired inputs to a
//       value while trimming only (the autopilot engages after the trim);
//       "set": {"<model>.<varID>": "<signal>" or {"signal", "unit"}} writes
//       the trimmed state's signal into an input (DavemlTrimConfig::Set),
//       e.g. an autopilot's design point.
//     A model input under "inputs" may also name a constant of the file (a
//     variable with an initialValue that nothing computes): the config's
//     source then replaces the file's value.
// Units: the unit of a model variable is the file's (units="ft_s"), converted
// at the boundary through the table of daveml_unit_factor(); "unit" on a
// signal source overrides the file's. Every error is a ConfigError naming
// the JSON path.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/config/sim_config.h"

namespace rlvsim {

/// SI value of one unit of a DAVE-ML unit name ("ft" -> 0.3048 m, "deg" ->
/// pi/180 rad, "nmi_h" or "kt" -> 1852/3600 m/s, "nd" -> 1, ...); nullopt
/// for a name not in the table.
std::optional<double> daveml_unit_factor(const std::string& unit);

struct DavemlInputSource {
  /// kState: set by a "states" entry, never written under "inputs".
  enum class Kind { kSignal, kModelOutput, kConstant, kSchedule, kState };
  Kind kind = Kind::kConstant;
  std::string signal;                           ///< kSignal: simulation signal name
  std::optional<std::string> unit;              ///< kSignal: overrides the file's unit
  std::string model, var;                       ///< kModelOutput
  double value = 0.0;                           ///< kConstant, model units
  std::vector<std::array<double, 2>> schedule;  ///< kSchedule: (t [s], value), t increasing
  std::string path;                             ///< JSON pointer, for errors
};

struct DavemlModelConfig {
  std::string name;
  std::string file;                                 ///< resolved against the config file's directory
  std::map<std::string, DavemlInputSource> inputs;  ///< by varID
  std::string path;
};

/// A variable of one model: "<model>.<varID>" or, in a model's section, a varID.
struct DavemlVarRef {
  std::string model, var;  ///< var "" for none (the component is zero)
  std::string path;
};

struct DavemlCoefficientLoads {
  std::string model;
  std::array<DavemlVarRef, 3> force, moment;
  DavemlVarRef area, span, chord;
};

struct DavemlForceLoads {
  std::string model;
  std::array<DavemlVarRef, 3> force, moment;
};

struct DavemlMassProperties {
  std::string model;
  DavemlVarRef mass;
  std::array<DavemlVarRef, 6> inertia;  ///< Ixx, Iyy, Izz, Ixy, Ixz, Iyz
  std::array<DavemlVarRef, 3> cm_wrt_mrc;
};

/// A model state (an engine lag, a filter): a state block whose value feeds
/// a model input and whose derivative is a model variable, both in the
/// input's file unit (per second for the derivative).
struct DavemlStateConfig {
  std::string name;                  ///< state block name
  DavemlVarRef input;                ///< the input that reads the state
  DavemlVarRef derivative;           ///< its time derivative
  double initial = 0.0;              ///< [input unit] value at t = 0
  double absolute_tolerance = 1e-8;  ///< [input unit] CVODE's per-component tolerance
  std::string path;
};

struct DavemlTrimConfig {
  std::array<DavemlVarRef, 2> controls;  ///< constant inputs solved for
  /// Inputs held at a value while trimming only (e.g. the autopilot off).
  std::vector<std::pair<DavemlVarRef, double>> hold;
  /// Inputs set from the trimmed state: a "value" input becomes the signal
  /// (in `unit`, or the variable's file unit), a "schedule" input is shifted
  /// so that its value at t = 0 is the signal.
  struct Set {
    DavemlVarRef target;
    std::string signal;
    std::optional<std::string> unit;
  };
  std::vector<Set> set;
};

struct DavemlVehicleConfig {
  SimConfig sim;
  std::vector<DavemlModelConfig> models;
  std::optional<DavemlCoefficientLoads> aero_coefficients;
  std::vector<DavemlForceLoads> forces;
  DavemlMassProperties mass_properties;
  std::optional<DavemlTrimConfig> trim;
  std::vector<DavemlStateConfig> states;
  bool level_initial_rates = false;  ///< "initial_rates": "level"
};

/// Parses the "daveml_vehicle" section (the node at its path); files are
/// resolved against base_directory.
DavemlVehicleConfig parse_daveml_vehicle(const nlohmann::json& root, const std::string& base_directory);

/// Reads and parses a whole file (both sections).
DavemlVehicleConfig load_daveml_vehicle_file(const std::string& path);

}  // namespace rlvsim
