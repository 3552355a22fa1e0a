#include "sim/config/gnc_config.h"

#include "sim/config/config_section.h"

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "io/csv_table.h"
#include "sim/config/config_fields.h"

namespace rlvsim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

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

/// /mission/gnc/ascent_guidance while it is read: the steering file after every key.
struct AscentGuidanceReading {
  AscentGuidanceParameters p;
  std::string file;  ///< as written
  TableInterpolation interpolation = TableInterpolation::kLinear;
};

/// The ascent guidance keys with the vertical-rise key of one schedule.
Fields<AscentGuidanceReading> ascent_guidance_fields(const std::string& schedule, const std::string& rise_key,
                                                     double rise_lo, double rise_hi) {
  return {"/mission/gnc/ascent_guidance (schedule " + schedule + ")",
          {{"steering_file", [](auto& n, auto& k, auto& r) { r.file = n.string(k); }},
           note_field<AscentGuidanceReading>("schedule"),  // read first, to choose the table
           {rise_key, [rise_lo, rise_hi](auto& n, auto& k, auto& r) { r.p.vertical_rise_end = n.in_range(k, rise_lo, rise_hi); }},
           // "cubic": C1 steering, no kink in the attitude command at every row of a
           // finely sampled table (docs/performance.md); "linear" by default.
           {"interpolation", [](auto& n, auto& k, auto& r) { r.interpolation = table_interpolation(n, k); }},
           note_field<AscentGuidanceReading>("description"),
           note_field<AscentGuidanceReading>("provenance"),
           note_field<AscentGuidanceReading>("optimization")}};  // read by the optimiser (sim/reference)
}

const Fields<AscentGuidanceReading> kTimeScheduleFields =
    ascent_guidance_fields("time_since_liftoff", "vertical_rise_end_s", 0.0, 1e4);
const Fields<AscentGuidanceReading> kAltitudeScheduleFields =
    ascent_guidance_fields("altitude", "vertical_rise_end_m", -1e4, 1e6);

/// /mission/gnc/descent_guidance while it is read: the alpha file after every key.
struct DescentGuidanceReading {
  DescentGuidanceParameters p;
  std::string file;  ///< as written
  TableInterpolation interpolation = TableInterpolation::kLinear;
};

/// Field `key` of the descent guidance: a number in [lo, hi], default its current value.
Field<DescentGuidanceReading> descent_range(std::string key, double DescentGuidanceParameters::*member, double lo,
                                            double hi) {
  return {std::move(key), [member, lo, hi](const ConfigNode& n, const std::string& k, DescentGuidanceReading& r) {
            r.p.*member = n.in_range(k, lo, hi, r.p.*member);
          }};
}

using D = DescentGuidanceParameters;

const Fields<DescentGuidanceReading> kDescentGuidanceFields{
    "/mission/gnc/descent_guidance",
    {{"alpha_file", [](auto& n, auto& k, auto& r) { r.file = n.string(k); }},
     {"target_latitude_rad", [](auto& n, auto& k, auto& r) { r.p.target_latitude_rad = n.in_range(k, -kPi / 2, kPi / 2); }},
     {"target_longitude_rad",
      [](auto& n, auto& k, auto& r) { r.p.target_longitude_rad = n.in_range(k, -2 * kPi, 2 * kPi); }},
     descent_range("earth_radius_m", &D::earth_radius_m, 1e3, 1e8),
     descent_range("gravity_m_s2", &D::gravity_m_s2, 1e-3, 1e3),
     descent_range("max_bank_rad", &D::max_bank_rad, 1e-6, kPi / 2 - 1e-6),
     descent_range("heading_gain", &D::heading_gain, 0.0, 100.0),
     {"max_heading_bank_rad",  // at most max_bank_rad, read before it
      [](auto& n, auto& k, auto& r) {
        r.p.max_heading_bank_rad = n.in_range(k, 0.0, r.p.max_bank_rad, r.p.max_heading_bank_rad);
      }},
     descent_range("reversal_deadband_rad", &D::reversal_deadband_rad, 1e-6, kPi - 1e-6),
     descent_range("min_reversal_interval_s", &D::min_reversal_interval_s, 0.0, 1e4),
     descent_range("max_load_factor", &D::max_load_factor, 1e-3, 100.0),
     descent_range("load_onset_fraction", &D::load_onset_fraction, 0.0, 0.999),
     descent_range("max_heat_flux_W_m2", &D::max_heat_flux_W_m2, 1.0, 1e9),
     descent_range("heat_flux_onset_fraction", &D::heat_flux_onset_fraction, 0.0, 0.999),
     descent_range("alpha_relief_rad", &D::alpha_relief_rad, 0.0, kPi / 4),
     descent_range("max_speed_ratio", &D::max_speed_ratio, 1e-3, 0.999),
     {"alpha_interpolation", [](auto& n, auto& k, auto& r) { r.interpolation = table_interpolation(n, k); }},
     note_field<DescentGuidanceReading>("description")}};

/// The gains of one kind (attitude or rate) on the roll, pitch and yaw axes,
/// one per dynamic-pressure breakpoint.
struct AxisGains {
  std::vector<double> q;  ///< [Pa] the breakpoints
  std::optional<Table> roll, pitch, yaw;
};

/// Field `key`: the gain table of one axis, named by its JSON path.
Field<AxisGains> axis_gain(std::string key, std::optional<Table> AxisGains::*member) {
  return {std::move(key), [member](const ConfigNode& n, const std::string& k, AxisGains& g) {
            g.*member = Table(n.path() + "/" + k, {TableAxis{"dynamic_pressure_Pa", g.q, EdgePolicy::kClamp}},
                              gain_array(n, k, g.q.size()));
          }};
}

const Fields<AxisGains> kAxisGainFields{"/mission/gnc/autopilot/*/*_gain_*",
                                        {axis_gain("roll", &AxisGains::roll), axis_gain("pitch", &AxisGains::pitch),
                                         axis_gain("yaw", &AxisGains::yaw)}};

/// One gain schedule while it is read.
struct AutopilotReading {
  AutopilotParameters p;
  std::vector<double> q;  ///< [Pa]
};

/// Field `key`: the gains of one kind, stored by `store`.
Field<AutopilotReading> gains_field(std::string key, void (*store)(AutopilotParameters&, AxisGains&&)) {
  return {std::move(key), [store](const ConfigNode& n, const std::string& k, AutopilotReading& r) {
            AxisGains g;
            g.q = r.q;
            kAxisGainFields.read(n.object(k), g);
            store(r.p, std::move(g));
          }};
}

/// The breakpoints: at least one, each >= 0, strictly increasing.
std::vector<double> dynamic_pressure_breakpoints(const ConfigNode& n, const std::string& key) {
  const std::vector<double> q = n.number_array(key);
  const std::string q_path = n.path() + "/" + key;
  if (q.empty()) throw ConfigError(q_path, "expected at least one breakpoint");
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] < 0.0) throw ConfigError(q_path + "/" + std::to_string(i), "expected a dynamic pressure >= 0");
    if (i > 0 && !(q[i] > q[i - 1])) {
      throw ConfigError(q_path + "/" + std::to_string(i), "expected strictly increasing breakpoints, got " +
                                                            std::to_string(q[i]) + " after " + std::to_string(q[i - 1]));
    }
  }
  return q;
}

const Fields<AutopilotReading> kAutopilotFields{
    "/mission/gnc/autopilot/ascent, /mission/gnc/autopilot/descent",
    {{"dynamic_pressure_Pa", [](auto& n, auto& k, auto& r) { r.q = dynamic_pressure_breakpoints(n, k); }},
     gains_field("attitude_gain_N_m_per_rad",
                 [](AutopilotParameters& p, AxisGains&& g) {
                   p.attitude_gain_roll = std::move(*g.roll);
                   p.attitude_gain_pitch = std::move(*g.pitch);
                   p.attitude_gain_yaw = std::move(*g.yaw);
                 }),
     gains_field("rate_gain_N_m_s_per_rad",
                 [](AutopilotParameters& p, AxisGains&& g) {
                   p.rate_gain_roll = std::move(*g.roll);
                   p.rate_gain_pitch = std::move(*g.pitch);
                   p.rate_gain_yaw = std::move(*g.yaw);
                 }),
     note_field<AutopilotReading>("description")}};

using C = ControlAllocationParameters;

/// Field `key` of the control allocation: a number in [lo, hi], default its current value.
Field<C> allocation_range(std::string key, double C::*member, double lo, double hi) {
  return {std::move(key), [member, lo, hi](const ConfigNode& n, const std::string& k, C& p) {
            p.*member = n.in_range(k, lo, hi, p.*member);
          }};
}

/// Field `key`: a dynamic pressure >= 0; with `start`, it must lie above that member.
Field<C> pressure_field(std::string key, double C::*member, double C::*start = nullptr,
                        const char* start_key = "") {
  return {std::move(key), [member, start, start_key](const ConfigNode& n, const std::string& k, C& p) {
            p.*member = n.non_negative(k, p.*member);
            if (start && !(p.*member > p.*start)) {
              throw ConfigError(n.path() + "/" + k, std::string("expected a value above ") + start_key);
            }
          }};
}

const Fields<C> kControlAllocationFields{
    "/mission/gnc/control_allocation",
    {{"fin_layout",
      [](auto& n, auto& k, auto& p) {
        p.fin_layout = n.one_of(k, {"plus", "cross"}, "plus") == "plus" ? FinLayout::kPlus : FinLayout::kCross;
      }},
     allocation_range("fin_max_rad", &C::fin_max_rad, 1e-6, kPi / 2),
     allocation_range("sitvc_max_rad", &C::sitvc_max_rad, 1e-6, kPi / 4),
     allocation_range("body_flap_max_rad", &C::body_flap_max_rad, 1e-6, kPi / 2),
     allocation_range("elevon_max_rad", &C::elevon_max_rad, 1e-6, kPi / 2),
     {"outer_elevon_roll_max_rad",  // at most elevon_max_rad, read before it
      [](auto& n, auto& k, auto& p) {
        p.outer_elevon_roll_max_rad =
            n.in_range(k, 1e-6, p.elevon_max_rad, std::min(p.outer_elevon_roll_max_rad, p.elevon_max_rad));
      }},
     allocation_range("rudder_max_rad", &C::rudder_max_rad, 1e-6, kPi / 2),
     allocation_range("speed_brake_fraction", &C::speed_brake_fraction, 1e-6, 1.0),
     {"rcs_torque_max_N_m",
      [](auto& n, auto& k, auto& p) {
        p.rcs_torque_max_N_m = n.vector3(k, p.rcs_torque_max_N_m);
        for (int i = 0; i < 3; ++i) {
          if (p.rcs_torque_max_N_m[i] < 0.0) {
            throw ConfigError(n.path() + "/" + k + "/" + std::to_string(i), "expected a torque >= 0");
          }
        }
      }},
     pressure_field("fin_blend_start_Pa", &C::fin_blend_start_Pa),
     pressure_field("fin_blend_end_Pa", &C::fin_blend_end_Pa, &C::fin_blend_start_Pa, "fin_blend_start_Pa"),
     pressure_field("roll_blend_start_Pa", &C::roll_blend_start_Pa),
     pressure_field("roll_blend_end_Pa", &C::roll_blend_end_Pa, &C::roll_blend_start_Pa, "roll_blend_start_Pa"),
     pressure_field("aero_handover_Pa", &C::aero_handover_Pa),
     allocation_range("speed_brake_mach_min", &C::speed_brake_mach_min, 1e-6, 100.0),
     {"speed_brake_mach_max",
      [](auto& n, auto& k, auto& p) {
        p.speed_brake_mach_max = n.in_range(k, 1e-6, 100.0, p.speed_brake_mach_max);
        if (!(p.speed_brake_mach_max > p.speed_brake_mach_min)) {
          throw ConfigError(n.path() + "/" + k, "expected a value above speed_brake_mach_min");
        }
      }},
     allocation_range("rudder_alpha_max_rad", &C::rudder_alpha_max_rad, -kPi / 2 + 1e-6, kPi / 2 - 1e-6),
     {"use_speed_brake", [](auto& n, auto& k, auto& p) { p.use_speed_brake = n.boolean(k, p.use_speed_brake); }},
     {"yaw_rcs_when_rudder_disabled",
      [](auto& n, auto& k, auto& p) { p.yaw_rcs_when_rudder_disabled = n.boolean(k, p.yaw_rcs_when_rudder_disabled); }},
     note_field<C>("description")}};

/// /mission/gnc while it is read.
struct GncReading {
  GncParameters g;
  std::string base_directory;
};

const Fields<GncReading> kAutopilotPairFields{
    "/mission/gnc/autopilot",
    {{"ascent", [](auto& n, auto& k, auto& r) { r.g.autopilot_ascent = parse_autopilot(n.object(k), r.base_directory); }},
     {"descent",
      [](auto& n, auto& k, auto& r) { r.g.autopilot_descent = parse_autopilot(n.object(k), r.base_directory); }},
     note_field<GncReading>("description")}};

const Fields<GncReading> kGncFields{
    "/mission/gnc",
    {{"ascent_guidance",
      [](auto& n, auto& k, auto& r) {
        r.g.ascent_guidance = section<AscentGuidanceParameters>(n, k, r.base_directory, parse_ascent_guidance);
      }},
     {"descent_guidance",
      [](auto& n, auto& k, auto& r) { r.g.descent_guidance = parse_descent_guidance(n.object(k), r.base_directory); }},
     {"autopilot", [](auto& n, auto& k, auto& r) { kAutopilotPairFields.read(n.object(k), r); }},
     {"control_allocation",
      [](auto& n, auto& k, auto& r) {
        r.g.control_allocation = parse_control_allocation(n.object(k), r.base_directory);
      }},
     note_field<GncReading>("description"),
     note_field<GncReading>("provenance")}};

}  // namespace

AscentGuidanceParameters parse_ascent_guidance(const ConfigNode& n, const std::string& base_directory) {
  AscentGuidanceReading r;
  const std::string schedule = n.one_of("schedule", {"time_since_liftoff", "altitude"}, "time_since_liftoff");
  const bool by_time = schedule == "time_since_liftoff";
  (by_time ? kTimeScheduleFields : kAltitudeScheduleFields).read(n, r);
  AscentGuidanceParameters& p = r.p;
  p.schedule = by_time ? SteeringSchedule::kTimeSinceLiftoff : SteeringSchedule::kAltitude;
  const std::string x_column = by_time ? "time_s" : "altitude_m";
  const std::string file = resolve_data_file(base_directory, r.file);
  with_file_context(n, "steering_file", [&] {
    CsvTable csv = read_csv_table(file);
    require_columns(csv, x_column, {"pitch", "yaw", "roll"});
    p.pitch_rad = angle_table(csv, x_column, "pitch", r.interpolation);
    p.yaw_rad = angle_table(csv, x_column, "yaw", r.interpolation);
    p.roll_rad = angle_table(csv, x_column, "roll", r.interpolation);
    return 0;
  });
  check_constructs<AscentGuidance>(n, p);
  return p;
}

DescentGuidanceParameters parse_descent_guidance(const ConfigNode& n, const std::string& base_directory) {
  DescentGuidanceReading r;
  kDescentGuidanceFields.read(n, r);
  const std::string file = resolve_data_file(base_directory, r.file);
  r.p.alpha_rad = with_file_context(n, "alpha_file", [&] {
    CsvTable csv = read_csv_table(file);
    require_columns(csv, "mach", {"alpha"});
    return angle_table(csv, "mach", "alpha", r.interpolation);
  });
  check_constructs<DescentGuidance>(n, r.p);
  return r.p;
}

AutopilotParameters parse_autopilot(const ConfigNode& n, const std::string& /*base_directory*/) {
  AutopilotReading r;
  kAutopilotFields.read(n, r);
  check_constructs<Autopilot>(n, r.p);
  return r.p;
}

ControlAllocationParameters parse_control_allocation(const ConfigNode& n, const std::string& /*base_directory*/) {
  ControlAllocationParameters p;
  kControlAllocationFields.read(n, p);
  check_constructs<ControlAllocation>(n, p);
  return p;
}

GncParameters parse_gnc(const ConfigNode& n, const std::string& base_directory) {
  GncReading r;
  r.base_directory = base_directory;
  kGncFields.read(n, r);
  return std::move(r.g);
}

GncParameters load_gnc_file(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  const std::string dir = std::filesystem::absolute(std::filesystem::path(path)).parent_path().string();
  return parse_gnc(ConfigNode(j), dir);
}

}  // namespace rlvsim
