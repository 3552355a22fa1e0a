#pragma once
// Config parsers of the solid motor (model/solid_motor.h) and of the mass
// properties (model/mass_properties.h). Every object is checked with
// expect_only; every error names the JSON path, and errors in a data file name
// the file and line too:
//     config error: /vehicle/motor/cant_rad: expected a number in [-0.35, 0.35], got 1
//     config error: /vehicle/motor/file: .../hs9_motor.csv:20: propellant_mass_kg = ...
// Relative file names are resolved against base_directory (the config's folder).
// The parsers build the model once, so a table that the model would reject
// (inconsistent masses, a non-physical inertia row) fails here, at start-up.
//
// Solid motor object (parse_solid_motor), e.g. config/wbrv/booster/README.md:
//   file                          CSV with columns burn_time_s, thrust_vac_N,
//                                 mdot_propellant_kg_s, mdot_consumable_kg_s,
//                                 propellant_mass_kg, consumable_mass_kg     required
//   nozzle_exit_area_m2           [m^2] A_e in [0, 100]                       required
//   nozzle_exit_body_m            [m] [x, y, z] nozzle exit centre from the
//                                 nose tip, body axes (x < 0 behind the nose)  required
//   mounting_misalignment_rad     [rad] [pitch, yaw], each in [-0.1, 0.1]     default [0, 0]
//   cant_rad                      [rad] pitch-plane cant in [-0.35, 0.35]      default 0
//   thrust_misalignment_rad       [rad] [pitch, yaw], each in [-0.1, 0.1]     default [0, 0]
//   mass_consistency_tolerance_kg [kg] in [1e-9, 1e3]                         default 0.01
//   thrust_scale                  [-] s in [0.5, 1.5]: F_vac = s k F0(k t)     default 1
//   burn_rate_scale               [-] k in [0.5, 1.5]: tables read at k t, burn
//                                 time T0 / k, same total impulse              default 1
//   description, provenance       strings for people                          optional
// The two scales are Monte Carlo dispersions (model/solid_motor.h); the
// mission reads a stack mass table keyed on time at k t too (its time_scale).
// Angle conventions: model/solid_motor.h (R(pitch, yaw) = R_z(yaw) R_y(pitch)).
//
// Mass-properties object (parse_mass_properties), e.g. config/wbrv/mass/README.md:
//   file                          CSV with columns time_s, mass_kg, x_cg_m, y_cg_m,
//                                 z_cg_m, Ixx_kg_m2, Iyy_kg_m2, Izz_kg_m2,
//                                 Ixy_kg_m2, Ixz_kg_m2, Iyz_kg_m2 (products as
//                                 integrals, DAVE-ML sign)                    required
//   key                           "time" or "mass"                            default "time"
//   edge                          "clamp" or "error"                          default "clamp"
//   cg_offset_body_m              [m] [x, y, z] added to the tabulated CM, body
//                                 axes, each in [-1, 1]                       default [0, 0, 0]
//   inertia_scale                 [-] multiplies the inertia tensor, [0.5, 1.5]  default 1
//   description, provenance       strings for people                          optional
// cg_offset_body_m and inertia_scale are Monte Carlo dispersions
// (model/mass_properties.h).

#include <string>

#include "io/config_reader.h"
#include "model/mass_properties.h"
#include "model/solid_motor.h"

namespace rlvsim {

/// The solid motor object at node (e.g. /vehicle/motor); reads its CSV file.
SolidMotorParameters parse_solid_motor(const ConfigNode& node, const std::string& base_directory);

/// A mass-properties object at node (e.g. /vehicle/stack_mass); reads its CSV file.
MassPropertiesParameters parse_mass_properties(const ConfigNode& node,
                                               const std::string& base_directory);

/// The stack's mass properties read on the motor's burn clock: a copy of
/// stack_mass with time_scale = motor.burn_rate_scale (model/mass_properties.h).
MassPropertiesParameters stack_mass_on_burn_clock(MassPropertiesParameters stack_mass,
                                                  const SolidMotorParameters& motor);

/// Cross-check of the boosted stack: a stack mass table keyed on time must
/// reach the motor's burn-out (the last row of the thrust table), or the mass,
/// CM and inertia would freeze while propellant still burns. Throws
/// ConfigError at stack_mass_path + "/file" naming both files and times.
void check_stack_mass_covers_burn(const SolidMotorParameters& motor, const MassPropertiesParameters& stack_mass,
                                  const std::string& stack_mass_path);

}  // namespace rlvsim
