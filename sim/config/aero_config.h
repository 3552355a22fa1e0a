#pragma once
// Config parsers of the winged-body and ascent-stack aerodynamics
// (model/winged_body_aero.h, model/ascent_aero.h), reading their data files.
//
// JSON (units in the key names; a complete example is in
// config/wbrv/aero/README.md):
//   winged_body_aero: reference_area_m2, reference_span_m, reference_chord_m,
//     mrc_body_m [3], elevon_panel_share, aileron_weight_outer,
//     aileron_weight_inner, rudder_share, min_airspeed_m_s (all optional, with
//     the defaults of WingedBodyAeroParameters), and `tables`, an object with
//     every one of the keys basic, elevon, body_flap, speed_brake,
//     lateral_basic, lateral_elevon, lateral_speed_brake, aileron, rudder,
//     damping_lateral, pitch_damping: a CSV file name, or "none" to leave
//     the term out (zero); optional `uncertainty` (below) with the
//     coefficients CL, CD, CS, Cl, Cm, Cn.
//   ascent_aero: reference_area_m2, reference_length_m,
//     roll_moment_coefficient (optional), small_alpha_table (file), and
//     liftoff: {nodes_table (file), switch: {height_above_pad_m | time_since_liftoff_s}};
//     optional `uncertainty` with the coefficients CA, CN, CS, Cm, Cl and
//     cp_shift_m [m] in [-5, 5] (body x shift of the centres of pressure,
//     forward positive), applied to both stack models (model/ascent_aero.h).
//   uncertainty (Monte Carlo dispersions, model/aero_uncertainty.h): an object
//     of optional coefficient entries {scale in [0.1, 10] (default 1),
//     offset in [-1, 1] (default 0)}: C -> scale C + offset, e.g.
//       "uncertainty": {"CL": {"scale": 1.0, "offset": 0.0}, "Cm": {"offset": 0.0}}
//     The models apply it after the table look-up and to the derivatives
//     they report (control effectiveness, trim), so trim stays consistent.
// File names are resolved against base_directory unless absolute.
//
// Data files are long ("tidy") CSV tables read by read_csv_table: one header
// row, numeric columns only, one grid point a row, in any order. Axis columns:
// mach, alpha_deg|alpha_rad, beta_deg|beta_rad, elevon_deg|elevon_rad,
// bodyflap_deg|bodyflap_rad, speedbrake_deg|speedbrake_rad,
// alpha_total_deg|alpha_total_rad; degrees are converted to radians here, and
// per-degree derivative columns (name_per_deg) to per radian (name_per_rad
// also accepted). Columns per file:
//   basic               mach, alpha, CL, CD, Cm
//   elevon, body_flap, speed_brake   mach, alpha, elevon|bodyflap|speedbrake, dCL, dCD, dCm
//   lateral_basic       mach, alpha, beta (>= 0), CY, Cn, Cl
//   lateral_elevon, lateral_speed_brake   mach, alpha, elevon|speedbrake,
//                       dCY_beta_per_deg, dCn_beta_per_deg, dCl_beta_per_deg
//   aileron             mach, alpha, elevon, CY_da_per_deg, Cn_da_per_deg, Cl_da_per_deg
//   rudder              mach, alpha, speedbrake, CY_dr_per_deg, Cn_dr_per_deg, Cl_dr_per_deg
//   damping_lateral     mach, Clp, Clr, Cnp, Cnr
//   pitch_damping       mach, alpha, Cmq
//   small_alpha_table   mach, CA, CN_alpha_per_rad, alpha0_deg|alpha0_rad, Cm0,
//                       x_cp_normal_m, CS_beta_per_rad, x_cp_side_m
//   nodes_table         node (integer >= 0), x_m (one value per node),
//                       alpha_total, SC_N_m2, SC_S_m2, SC_A_m2 [, SC_r_m2]
// Every table clamps at its edges.
//
// Errors: ConfigError naming the JSON path; errors of a data file are wrapped
// as a ConfigError at the key that names the file, with the file's own message
// (file and line) after it.

#include <string>
#include <vector>

#include "io/config_reader.h"
#include "io/csv_table.h"
#include "model/ascent_aero.h"
#include "model/table.h"
#include "model/winged_body_aero.h"

namespace rlvsim {

/// Both ascent models with their parameters.
struct AscentAeroConfig {
  AscentAeroParameters small_alpha;      ///< eq. 22
  LiftoffNodalAeroParameters liftoff;    ///< eq. 20-21 and the switch
};

WingedBodyAeroParameters parse_winged_body_aero(const ConfigNode& node, const std::string& base_directory);

AscentAeroConfig parse_ascent_aero(const ConfigNode& node, const std::string& base_directory);

/// A Table of D = axis_columns.size() (1 to 4) axes from a long CSV: the
/// breakpoints of each axis are the distinct values of its column, and every
/// combination must appear exactly once. Axis names are the column names,
/// edges clamp. Throws std::runtime_error naming the file and the line of a
/// repeated grid point, or the file and one missing combination.
Table table_from_long_csv(const CsvTable& csv, const std::vector<std::string>& axis_columns,
                          const std::string& value_column, const std::string& table_name);

}  // namespace rlvsim
