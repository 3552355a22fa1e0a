#include "sim/config/gnc_config.h"

#include "sim/config/config_section.h"

#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "io/csv_table.h"

namespace rlvsim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string resolve(const std::string& base_directory, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || base_directory.empty()) return p.string();
  return (std::filesystem::path(base_directory) / p).string();
}

/// Runs f; a data-file error (which names the file and line) is re-thrown as
/// a ConfigError that also names the JSON key referring to the file.
template <class F>
auto with_file_context(const ConfigNode& node, const std::string& key, F&& f) {
  try {
    return f();
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(node.path() + "/" + key, e.what());
  }
}

/// Checks, before any column is converted, that x_column and exactly one of
/// <angle>_deg, <angle>_rad are there for each angle; the message names the
/// file, its header line and the columns it has.
void require_columns(const CsvTable& csv, const std::string& x_column, std::initializer_list<std::string> angles) {
  auto fail = [&](const std::string& what) {
    std::string columns;
    for (const std::string& c : csv.columns) columns += (columns.empty() ? "" : ", ") + c;
    throw std::runtime_error(csv.source + ":" + std::to_string(csv.header_line) + ": " + what +
                             " (columns: " + columns + ")");
  };
  if (!csv.has(x_column)) fail("no column \"" + x_column + "\"");
  for (const std::string& name : angles) {
    const std::string rad = name + "_rad", deg = name + "_deg";
    if (csv.has(rad) && csv.has(deg)) fail("columns \"" + rad + "\" and \"" + deg + "\" both given; keep one");
    if (!csv.has(rad) && !csv.has(deg)) fail("no column \"" + deg + "\" or \"" + rad + "\"");
  }
}

/// A 1-D table of angle `name` ("pitch") against x_column from name_rad, or
/// from name_deg converted to radians (require_columns first).
Table angle_table(CsvTable& csv, const std::string& x_column, const std::string& name,
                  TableInterpolation interpolation) {
  const std::string rad = name + "_rad";
  if (!csv.has(rad)) csv.scale_column(name + "_deg", kDegToRad, rad);
  return table_from_csv(csv, x_column, rad, EdgePolicy::kClamp, interpolation);
}

/// Converts a model's own validation error into one naming the JSON object.
template <class Model, class Parameters>
void check_constructs(const ConfigNode& node, const Parameters& p) {
  try {
    Model model(p);
    (void)model;
  } catch (const std::invalid_argument& e) {
    throw ConfigError(node.path(), e.what());
  }
}

/// Array of gains, one per breakpoint, each >= 0.
std::vector<double> gain_array(const ConfigNode& axes, const std::string& axis, std::size_t n) {
  std::vector<double> v = axes.number_array(axis, n);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] < 0.0) {
      throw ConfigError(axes.path() + "/" + axis + "/" + std::to_string(i),
                        "expected a gain >= 0, got " + std::to_string(v[i]));
    }
  }
  return v;
}

}  // namespace

AscentGuidanceParameters parse_ascent_guidance(const ConfigNode& n, const std::string& base_directory) {
  AscentGuidanceParameters p;
  const std::string schedule = n.one_of("schedule", {"time_since_liftoff", "altitude"}, "time_since_liftoff");
  std::string x_column;
  if (schedule == "time_since_liftoff") {
    n.expect_only({"steering_file", "schedule", "vertical_rise_end_s", "interpolation", "description", "provenance",
                   "optimization"});
    p.schedule = SteeringSchedule::kTimeSinceLiftoff;
    p.vertical_rise_end = n.in_range("vertical_rise_end_s", 0.0, 1e4);
    x_column = "time_s";
  } else {
    n.expect_only({"steering_file", "schedule", "vertical_rise_end_m", "interpolation", "description", "provenance",
                   "optimization"});
    p.schedule = SteeringSchedule::kAltitude;
    p.vertical_rise_end = n.in_range("vertical_rise_end_m", -1e4, 1e6);
    x_column = "altitude_m";
  }
  // "cubic": C1 steering, no kink in the attitude command at every row of a
  // finely sampled table (README Performance); "linear" by default.
  const TableInterpolation interpolation =
      table_interpolation(n);
  const std::string file = resolve(base_directory, n.string("steering_file"));
  with_file_context(n, "steering_file", [&] {
    CsvTable csv = read_csv_table(file);
    require_columns(csv, x_column, {"pitch", "yaw", "roll"});
    p.pitch_rad = angle_table(csv, x_column, "pitch", interpolation);
    p.yaw_rad = angle_table(csv, x_column, "yaw", interpolation);
    p.roll_rad = angle_table(csv, x_column, "roll", interpolation);
    return 0;
  });
  check_constructs<AscentGuidance>(n, p);
  return p;
}

DescentGuidanceParameters parse_descent_guidance(const ConfigNode& n, const std::string& base_directory) {
  n.expect_only({"alpha_file", "target_latitude_rad", "target_longitude_rad", "earth_radius_m", "gravity_m_s2",
                 "max_bank_rad", "heading_gain", "max_heading_bank_rad", "reversal_deadband_rad", "min_reversal_interval_s",
                 "max_load_factor", "load_onset_fraction", "max_heat_flux_W_m2", "heat_flux_onset_fraction",
                 "alpha_relief_rad", "max_speed_ratio", "alpha_interpolation", "description"});
  DescentGuidanceParameters p;
  const std::string file = resolve(base_directory, n.string("alpha_file"));
  const TableInterpolation interpolation =
      table_interpolation(n, "alpha_interpolation");
  p.alpha_rad = with_file_context(n, "alpha_file", [&] {
    CsvTable csv = read_csv_table(file);
    require_columns(csv, "mach", {"alpha"});
    return angle_table(csv, "mach", "alpha", interpolation);
  });
  p.target_latitude_rad = n.in_range("target_latitude_rad", -kPi / 2, kPi / 2);
  p.target_longitude_rad = n.in_range("target_longitude_rad", -2 * kPi, 2 * kPi);
  p.earth_radius_m = n.in_range("earth_radius_m", 1e3, 1e8, p.earth_radius_m);
  p.gravity_m_s2 = n.in_range("gravity_m_s2", 1e-3, 1e3, p.gravity_m_s2);
  p.max_bank_rad = n.in_range("max_bank_rad", 1e-6, kPi / 2 - 1e-6, p.max_bank_rad);
  p.heading_gain = n.in_range("heading_gain", 0.0, 100.0, p.heading_gain);
  p.max_heading_bank_rad = n.in_range("max_heading_bank_rad", 0.0, p.max_bank_rad, p.max_heading_bank_rad);
  p.reversal_deadband_rad = n.in_range("reversal_deadband_rad", 1e-6, kPi - 1e-6, p.reversal_deadband_rad);
  p.min_reversal_interval_s = n.in_range("min_reversal_interval_s", 0.0, 1e4, p.min_reversal_interval_s);
  p.max_load_factor = n.in_range("max_load_factor", 1e-3, 100.0, p.max_load_factor);
  p.load_onset_fraction = n.in_range("load_onset_fraction", 0.0, 0.999, p.load_onset_fraction);
  p.max_heat_flux_W_m2 = n.in_range("max_heat_flux_W_m2", 1.0, 1e9, p.max_heat_flux_W_m2);
  p.heat_flux_onset_fraction = n.in_range("heat_flux_onset_fraction", 0.0, 0.999, p.heat_flux_onset_fraction);
  p.alpha_relief_rad = n.in_range("alpha_relief_rad", 0.0, kPi / 4, p.alpha_relief_rad);
  p.max_speed_ratio = n.in_range("max_speed_ratio", 1e-3, 0.999, p.max_speed_ratio);
  check_constructs<DescentGuidance>(n, p);
  return p;
}

AutopilotParameters parse_autopilot(const ConfigNode& n, const std::string& /*base_directory*/) {
  n.expect_only({"dynamic_pressure_Pa", "attitude_gain_N_m_per_rad", "rate_gain_N_m_s_per_rad", "description"});
  const std::vector<double> q = n.number_array("dynamic_pressure_Pa");
  const std::string q_path = n.path() + "/dynamic_pressure_Pa";
  if (q.empty()) throw ConfigError(q_path, "expected at least one breakpoint");
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] < 0.0) throw ConfigError(q_path + "/" + std::to_string(i), "expected a dynamic pressure >= 0");
    if (i > 0 && !(q[i] > q[i - 1])) {
      throw ConfigError(q_path + "/" + std::to_string(i), "expected strictly increasing breakpoints, got " +
                                                            std::to_string(q[i]) + " after " +
                                                            std::to_string(q[i - 1]));
    }
  }
  auto table = [&](const std::string& name, std::vector<double> values) {
    return Table(name, {TableAxis{"dynamic_pressure_Pa", q, EdgePolicy::kClamp}}, std::move(values));
  };
  AutopilotParameters p;
  const ConfigNode att = n.object("attitude_gain_N_m_per_rad");
  att.expect_only({"roll", "pitch", "yaw"});
  p.attitude_gain_roll = table(att.path() + "/roll", gain_array(att, "roll", q.size()));
  p.attitude_gain_pitch = table(att.path() + "/pitch", gain_array(att, "pitch", q.size()));
  p.attitude_gain_yaw = table(att.path() + "/yaw", gain_array(att, "yaw", q.size()));
  const ConfigNode rate = n.object("rate_gain_N_m_s_per_rad");
  rate.expect_only({"roll", "pitch", "yaw"});
  p.rate_gain_roll = table(rate.path() + "/roll", gain_array(rate, "roll", q.size()));
  p.rate_gain_pitch = table(rate.path() + "/pitch", gain_array(rate, "pitch", q.size()));
  p.rate_gain_yaw = table(rate.path() + "/yaw", gain_array(rate, "yaw", q.size()));
  check_constructs<Autopilot>(n, p);
  return p;
}

ControlAllocationParameters parse_control_allocation(const ConfigNode& n, const std::string& /*base_directory*/) {
  n.expect_only({"fin_layout", "fin_max_rad", "sitvc_max_rad", "body_flap_max_rad", "elevon_max_rad",
                 "outer_elevon_roll_max_rad", "rudder_max_rad", "speed_brake_fraction", "rcs_torque_max_N_m",
                 "fin_blend_start_Pa", "fin_blend_end_Pa", "roll_blend_start_Pa", "roll_blend_end_Pa",
                 "aero_handover_Pa", "speed_brake_mach_min", "speed_brake_mach_max", "rudder_alpha_max_rad",
                 "use_speed_brake", "yaw_rcs_when_rudder_disabled", "description"});
  ControlAllocationParameters p;
  p.fin_layout = n.one_of("fin_layout", {"plus", "cross"}, "plus") == "plus" ? FinLayout::kPlus : FinLayout::kCross;
  p.fin_max_rad = n.in_range("fin_max_rad", 1e-6, kPi / 2, p.fin_max_rad);
  p.sitvc_max_rad = n.in_range("sitvc_max_rad", 1e-6, kPi / 4, p.sitvc_max_rad);
  p.body_flap_max_rad = n.in_range("body_flap_max_rad", 1e-6, kPi / 2, p.body_flap_max_rad);
  p.elevon_max_rad = n.in_range("elevon_max_rad", 1e-6, kPi / 2, p.elevon_max_rad);
  p.outer_elevon_roll_max_rad = n.in_range("outer_elevon_roll_max_rad", 1e-6, p.elevon_max_rad,
                                           std::min(p.outer_elevon_roll_max_rad, p.elevon_max_rad));
  p.rudder_max_rad = n.in_range("rudder_max_rad", 1e-6, kPi / 2, p.rudder_max_rad);
  p.speed_brake_fraction = n.in_range("speed_brake_fraction", 1e-6, 1.0, p.speed_brake_fraction);
  p.rcs_torque_max_N_m = n.vector3("rcs_torque_max_N_m", p.rcs_torque_max_N_m);
  for (int i = 0; i < 3; ++i) {
    if (p.rcs_torque_max_N_m[i] < 0.0) {
      throw ConfigError(n.path() + "/rcs_torque_max_N_m/" + std::to_string(i), "expected a torque >= 0");
    }
  }
  p.fin_blend_start_Pa = n.non_negative("fin_blend_start_Pa", p.fin_blend_start_Pa);
  p.fin_blend_end_Pa = n.non_negative("fin_blend_end_Pa", p.fin_blend_end_Pa);
  if (!(p.fin_blend_end_Pa > p.fin_blend_start_Pa)) {
    throw ConfigError(n.path() + "/fin_blend_end_Pa", "expected a value above fin_blend_start_Pa");
  }
  p.roll_blend_start_Pa = n.non_negative("roll_blend_start_Pa", p.roll_blend_start_Pa);
  p.roll_blend_end_Pa = n.non_negative("roll_blend_end_Pa", p.roll_blend_end_Pa);
  if (!(p.roll_blend_end_Pa > p.roll_blend_start_Pa)) {
    throw ConfigError(n.path() + "/roll_blend_end_Pa", "expected a value above roll_blend_start_Pa");
  }
  p.aero_handover_Pa = n.non_negative("aero_handover_Pa", p.aero_handover_Pa);
  p.speed_brake_mach_min = n.in_range("speed_brake_mach_min", 1e-6, 100.0, p.speed_brake_mach_min);
  p.speed_brake_mach_max = n.in_range("speed_brake_mach_max", 1e-6, 100.0, p.speed_brake_mach_max);
  if (!(p.speed_brake_mach_max > p.speed_brake_mach_min)) {
    throw ConfigError(n.path() + "/speed_brake_mach_max", "expected a value above speed_brake_mach_min");
  }
  p.rudder_alpha_max_rad = n.in_range("rudder_alpha_max_rad", -kPi / 2 + 1e-6, kPi / 2 - 1e-6, p.rudder_alpha_max_rad);
  p.use_speed_brake = n.boolean("use_speed_brake", p.use_speed_brake);
  p.yaw_rcs_when_rudder_disabled = n.boolean("yaw_rcs_when_rudder_disabled", p.yaw_rcs_when_rudder_disabled);
  check_constructs<ControlAllocation>(n, p);
  return p;
}

GncParameters parse_gnc(const ConfigNode& n, const std::string& base_directory) {
  n.expect_only({"ascent_guidance", "descent_guidance", "autopilot", "control_allocation", "description",
                 "provenance"});
  GncParameters g;
  g.ascent_guidance = section<AscentGuidanceParameters>(n, "ascent_guidance", base_directory, parse_ascent_guidance);
  g.descent_guidance = parse_descent_guidance(n.object("descent_guidance"), base_directory);
  const ConfigNode ap = n.object("autopilot");
  ap.expect_only({"ascent", "descent", "description"});
  g.autopilot_ascent = parse_autopilot(ap.object("ascent"), base_directory);
  g.autopilot_descent = parse_autopilot(ap.object("descent"), base_directory);
  g.control_allocation = parse_control_allocation(n.object("control_allocation"), base_directory);
  return g;
}

GncParameters load_gnc_file(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  const std::string dir = std::filesystem::absolute(std::filesystem::path(path)).parent_path().string();
  return parse_gnc(ConfigNode(j), dir);
}

}  // namespace rlvsim
