#pragma once
// Parsers of the guidance, autopilot and control-allocation config
// (config/wbrv/gnc.json) into the parameter structs of model/ascent_guidance.h,
// model/descent_guidance.h, model/autopilot.h and model/control_allocation.h.
// Every object is checked with expect_only, every value with its range, and
// every error names the JSON path (ConfigError) or the data file and line
// (CSV errors, wrapped in a ConfigError naming the key that refers to the file).
// Relative file paths are resolved against base_directory.
//
// Schema (SI units and radians; key names carry the unit):
//   ascent_guidance:  steering_file (CSV: time_s or altitude_m, and pitch, yaw,
//                     roll as *_deg or *_rad), schedule "time_since_liftoff" |
//                     "altitude", vertical_rise_end_s (time) | vertical_rise_end_m
//                     (altitude) -- the one that matches the schedule
//   descent_guidance: alpha_file (CSV: mach, alpha_deg or alpha_rad),
//                     target_latitude_rad, target_longitude_rad, and optional
//                     earth_radius_m, gravity_m_s2, max_bank_rad, heading_gain,
//                     max_heading_bank_rad, bank_reversal_deadband_rad,
//                     max_load_factor, load_onset_fraction, max_heat_flux_W_m2,
//                     heat_flux_onset_fraction, alpha_relief_rad, max_speed_ratio
//   autopilot:        ascent, descent: each dynamic_pressure_Pa [...] (strictly
//                     increasing), attitude_gain_N_m_per_rad {roll, pitch, yaw}
//                     and rate_gain_N_m_s_per_rad {roll, pitch, yaw}, arrays of
//                     the same length, >= 0
//   control_allocation: fin_layout "plus" | "cross"; fin_max_rad, sitvc_max_rad,
//                     body_flap_max_rad, elevon_max_rad, outer_elevon_roll_max_rad,
//                     rudder_max_rad, speed_brake_fraction, rcs_torque_max_N_m
//                     [roll, pitch, yaw], fin_blend_start_Pa, fin_blend_end_Pa,
//                     roll_blend_start_Pa, roll_blend_end_Pa, aero_handover_Pa,
//                     speed_brake_mach_min, speed_brake_mach_max,
//                     rudder_alpha_max_rad, use_speed_brake,
//                     yaw_rcs_when_rudder_disabled (all optional, defaults of
//                     ControlAllocationParameters)
//   top level:        the four objects above (required), description, provenance.
// CSV angle columns in degrees are converted to radians on reading; tables
// hold their values constant beyond their ends (edge policy clamp).

#include <string>

#include "io/config_reader.h"
#include "model/ascent_guidance.h"
#include "model/autopilot.h"
#include "model/control_allocation.h"
#include "model/descent_guidance.h"

namespace rlvsim {

struct GncParameters {
  AscentGuidanceParameters ascent_guidance;
  DescentGuidanceParameters descent_guidance;
  AutopilotParameters autopilot_ascent;   ///< /autopilot/ascent (booster attached)
  AutopilotParameters autopilot_descent;  ///< /autopilot/descent (winged body)
  ControlAllocationParameters control_allocation;
};

AscentGuidanceParameters parse_ascent_guidance(const ConfigNode& node, const std::string& base_directory);
DescentGuidanceParameters parse_descent_guidance(const ConfigNode& node, const std::string& base_directory);
/// One gain schedule (/autopilot/ascent or /autopilot/descent).
AutopilotParameters parse_autopilot(const ConfigNode& node, const std::string& base_directory);
ControlAllocationParameters parse_control_allocation(const ConfigNode& node, const std::string& base_directory);

/// The whole GNC object; each part is also checked by constructing its model,
/// so what parses here constructs later.
GncParameters parse_gnc(const ConfigNode& node, const std::string& base_directory);

/// Reads and parses a GNC JSON file (files resolved against its folder).
GncParameters load_gnc_file(const std::string& path);

}  // namespace rlvsim
