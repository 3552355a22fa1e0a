#include "sim/config/navigation_config.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>

#include "sim/config/config_fields.h"

namespace rlvsim {

namespace {

// Largest number of samples per channel of one noise record: 4 channels
// (FADS) then stay within SeededNoise's limit of 1e8 values.
constexpr double kMaxSamplesPerChannel = 2.5e7;

/// Shortest decimal text that reads back as the same double (as ConfigNode writes numbers).
std::string format_number(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

/// A per-axis value: a number for every axis, or [x, y, z]; each component in
/// [lo, hi]. Errors name the key, or the key and the component index.
Eigen::Vector3d per_axis(const ConfigNode& n, const std::string& key, double lo, double hi,
                         const Eigen::Vector3d& default_value) {
  if (!n.has(key)) return default_value;
  const nlohmann::json& v = n.json().at(key);
  if (v.is_number()) return Eigen::Vector3d::Constant(n.in_range(key, lo, hi));
  const Eigen::Vector3d x = n.vector3(key);  // type, size and finiteness, with the path
  // The components as an object {"0": x, "1": y, "2": z} at <path>/<key>, so
  // that ConfigNode reports /.../<key>/<i> with its standard message.
  const nlohmann::json components = {{"0", v[0]}, {"1", v[1]}, {"2", v[2]}};
  const ConfigNode c(components, n.path() + "/" + key);
  for (int i = 0; i < 3; ++i) c.in_range(std::to_string(i), lo, hi);
  return x;
}

/// Field `key`: a per-axis value in [lo, hi], kept at its default when absent.
template <class T>
Field<T> per_axis_field(std::string key, Eigen::Vector3d T::*member, double lo, double hi) {
  return {std::move(key), [member, lo, hi](const ConfigNode& n, const std::string& k, T& target) {
            target.*member = per_axis(n, k, lo, hi, target.*member);
          }};
}

/// Field `key`: a required per-axis standard deviation in [0, hi] (required
/// although the reader would default it: a noise object without one is a mistake).
template <class T>
Field<T> sigma_field(std::string key, Eigen::Vector3d T::*member, double hi) {
  return {std::move(key), [member, hi](const ConfigNode& n, const std::string& k, T& target) {
            if (!n.has(k)) throw ConfigError(n.path() + "/" + k, "missing required key");
            target.*member = per_axis(n, k, 0.0, hi, Eigen::Vector3d::Zero());
          }};
}

/// Field `key`: a required noise generator object.
template <class T>
Field<T> generator_field(std::string key, std::optional<SeededNoiseParameters> T::*member) {
  return {std::move(key), [member](const ConfigNode& n, const std::string& k, T& target) {
            target.*member = parse_seeded_noise(n.object(k), "");
          }};
}

const Fields<GyroParameters> kGyroNoiseFields{
    "/mission/navigation/ins/gyro/noise",
    {sigma_field("standard_deviation_rad_s", &GyroParameters::noise_standard_deviation_rad_s, 1.0),
     generator_field("generator", &GyroParameters::noise)}};

const Fields<GyroParameters> kGyroFields{
    "/mission/navigation/ins/gyro",
    {per_axis_field("natural_frequency_rad_s", &GyroParameters::natural_frequency_rad_s, 1e-3, 1e5),
     per_axis_field("damping_ratio", &GyroParameters::damping_ratio, 1e-6, 10.0),
     per_axis_field("bias_rad_s", &GyroParameters::bias_rad_s, -1.0, 1.0),
     per_axis_field("scale_factor", &GyroParameters::scale_factor, -0.5, 0.5),
     {"noise", [](auto& n, auto& k, auto& g) {
        if (const auto noise = n.optional_child(k)) kGyroNoiseFields.read(*noise, g);
      }}}};

const Fields<AccelerometerParameters> kAccelerometerNoiseFields{
    "/mission/navigation/ins/accelerometer/noise",
    {sigma_field("standard_deviation_m_s2", &AccelerometerParameters::noise_standard_deviation_m_s2, 100.0),
     generator_field("generator", &AccelerometerParameters::noise)}};

const Fields<AccelerometerParameters> kAccelerometerFields{
    "/mission/navigation/ins/accelerometer",
    {per_axis_field("bias_m_s2", &AccelerometerParameters::bias_m_s2, -100.0, 100.0),
     per_axis_field("scale_factor", &AccelerometerParameters::scale_factor, -0.5, 0.5),
     {"lag_time_constant_s",
      [](auto& n, auto& k, auto& a) {
        if (n.has(k)) a.lag_time_constant_s = per_axis(n, k, 1e-6, 10.0, Eigen::Vector3d::Zero());
      }},
     {"noise", [](auto& n, auto& k, auto& a) {
        if (const auto noise = n.optional_child(k)) kAccelerometerNoiseFields.read(*noise, a);
      }}}};

/// The keys of one FADS quantity; `unit` is the key suffix ("" for Mach, "_rad", "_Pa").
Fields<FadsChannelParameters> fads_channel_fields(const std::string& section, const std::string& unit,
                                                  double bias_bound) {
  return {section,
          {{"bias" + unit, [bias_bound](auto& n, auto& k, auto& c) { c.bias = n.in_range(k, -bias_bound, bias_bound, 0.0); }},
           {"scale_factor", [](auto& n, auto& k, auto& c) { c.scale_factor = n.in_range(k, -0.5, 0.5, 0.0); }},
           {"noise_standard_deviation" + unit, [bias_bound](auto& n, auto& k, auto& c) {
              c.noise_standard_deviation = n.in_range(k, 0.0, bias_bound, 0.0);
            }}}};
}

/// One FADS quantity: its key, key suffix, fields and member.
struct FadsChannel {
  const char* key;
  const char* unit;
  Fields<FadsChannelParameters> fields;
  FadsChannelParameters FadsParameters::*member;
};

const FadsChannel kFadsChannels[] = {
    {"mach", "", fads_channel_fields("/mission/navigation/fads/mach", "", 1.0), &FadsParameters::mach},
    {"alpha", "_rad", fads_channel_fields("/mission/navigation/fads/alpha", "_rad", 0.2), &FadsParameters::alpha},
    {"beta", "_rad", fads_channel_fields("/mission/navigation/fads/beta", "_rad", 0.2), &FadsParameters::beta},
    {"dynamic_pressure", "_Pa", fads_channel_fields("/mission/navigation/fads/dynamic_pressure", "_Pa", 1e5),
     &FadsParameters::dynamic_pressure}};

std::vector<Field<FadsParameters>> fads_fields() {
  std::vector<Field<FadsParameters>> fields;
  for (const FadsChannel& ch : kFadsChannels) {
    fields.push_back({ch.key, [&ch](const ConfigNode& n, const std::string& k, FadsParameters& p) {
                        if (n.has(k)) ch.fields.read(n.object(k), p.*ch.member);
                      }});
  }
  fields.push_back({"noise_generator", [](const ConfigNode& n, const std::string& k, FadsParameters& p) {
                      if (n.has(k)) {
                        p.noise = parse_seeded_noise(n.object(k), "");
                        return;
                      }
                      for (const FadsChannel& ch : kFadsChannels) {
                        if ((p.*ch.member).noise_standard_deviation > 0.0) {
                          throw ConfigError(n.path() + "/" + ch.key + "/noise_standard_deviation" + ch.unit,
                                            "a noise standard deviation > 0 needs " + n.path() + "/" + k);
                        }
                      }
                    }});
  return fields;
}

const Fields<FadsParameters> kFadsFields{"/mission/navigation/fads", fads_fields()};

const Fields<SeededNoiseParameters> kSeededNoiseFields{
    "/mission/navigation/(noise generator)",
    {{"seed",
      [](auto& n, auto& k, auto& p) {
        const long seed = n.integer(k);
        if (seed < 0) throw ConfigError(n.path() + "/" + k, "expected an integer >= 0, got " + std::to_string(seed));
        p.seed = static_cast<std::uint64_t>(seed);
      }},
     {"sample_interval_s", [](auto& n, auto& k, auto& p) { p.sample_interval_s = n.in_range(k, 1e-5, 1e3); }},
     {"duration_s", [](auto& n, auto& k, auto& p) {
        p.duration_s = n.in_range(k, p.sample_interval_s, 1e7);
        if (std::ceil(p.duration_s / p.sample_interval_s) > kMaxSamplesPerChannel) {
          throw ConfigError(n.path() + "/" + k, "expected at most 2.5e7 samples (duration_s / sample_interval_s), got " +
                                                    format_number(std::ceil(p.duration_s / p.sample_interval_s)));
        }
      }}}};

const Fields<InsParameters> kInsToleranceFields{
    "/mission/navigation/ins/absolute_tolerance",
    {{"gyro_rate",
      [](auto& n, auto& k, auto& p) {
        p.gyro_rate_absolute_tolerance_rad_s = n.in_range(k, 1e-15, 1e6, p.gyro_rate_absolute_tolerance_rad_s);
      }},
     {"gyro_rate_dot",
      [](auto& n, auto& k, auto& p) {
        p.gyro_rate_dot_absolute_tolerance_rad_s2 = n.in_range(k, 1e-15, 1e6, p.gyro_rate_dot_absolute_tolerance_rad_s2);
      }},
     {"nav_quaternion",
      [](auto& n, auto& k, auto& p) {
        p.nav_quaternion_absolute_tolerance = n.in_range(k, 1e-15, 1e6, p.nav_quaternion_absolute_tolerance);
      }},
     {"accel_lag", [](auto& n, auto& k, auto& p) {
        p.accel_lag_absolute_tolerance_m_s2 = n.in_range(k, 1e-15, 1e6, p.accel_lag_absolute_tolerance_m_s2);
      }}}};

const Fields<InsParameters> kInsFields{
    "/mission/navigation/ins",
    {{"gyro", [](auto& n, auto& k, auto& p) {
        if (const auto g = n.optional_child(k)) kGyroFields.read(*g, p.gyro);
      }},
     {"accelerometer", [](auto& n, auto& k, auto& p) {
        if (const auto a = n.optional_child(k)) kAccelerometerFields.read(*a, p.accelerometer);
      }},
     {"nav_quaternion_norm_gain_1_s",
      [](auto& n, auto& k, auto& p) {
        p.nav_quaternion_norm_gain_1_s = n.in_range(k, 0.0, 100.0, p.nav_quaternion_norm_gain_1_s);
      }},
     {"absolute_tolerance", [](auto& n, auto& k, auto& p) {
        if (const auto tol = n.optional_child(k)) kInsToleranceFields.read(*tol, p);
      }}}};

const Fields<NavigationParameters> kNavigationFields{
    "/mission/navigation",
    {text_field<NavigationParameters>("provenance"),
     {"ins", [](auto& n, auto& k, auto& p) { p.ins = parse_ins(n.object(k), ""); }},
     {"fads", [](auto& n, auto& k, auto& p) {
        if (n.has(k)) p.fads = parse_fads(n.object(k), "");
      }}}};

const Fields<HeatingParameters> kSuttonGravesFields{
    "/mission/heating/sutton_graves",
    {{"k_kg0.5_per_m", [](auto& n, auto& k, auto& p) { p.sutton_graves_k = n.in_range(k, 1e-6, 1e-2, p.sutton_graves_k); }}}};

const Fields<HeatingParameters> kTauberFields{
    "/mission/heating/tauber",
    {{"c_kg0.5_per_m", [](auto& n, auto& k, auto& p) { p.tauber_c = n.in_range(k, 1e-6, 1e-2, p.tauber_c); }}}};

const Fields<HeatingParameters> kDetraKempRiddellFields{
    "/mission/heating/detra_kemp_riddell",
    {{"c_W_per_m1.5", [](auto& n, auto& k, auto& p) { p.detra_kemp_riddell_c = n.in_range(k, 1e3, 1e12, p.detra_kemp_riddell_c); }},
     {"reference_density_kg_m3",
      [](auto& n, auto& k, auto& p) {
        p.detra_kemp_riddell_reference_density_kg_m3 =
            n.in_range(k, 1e-6, 100.0, p.detra_kemp_riddell_reference_density_kg_m3);
      }},
     {"reference_speed_m_s",
      [](auto& n, auto& k, auto& p) {
        p.detra_kemp_riddell_reference_speed_m_s = n.in_range(k, 1.0, 1e5, p.detra_kemp_riddell_reference_speed_m_s);
      }},
     {"speed_exponent", [](auto& n, auto& k, auto& p) {
        p.detra_kemp_riddell_speed_exponent = n.in_range(k, 1.0, 5.0, p.detra_kemp_riddell_speed_exponent);
      }}}};

/// Field `key`: an optional object of the heating read with `fields`.
Field<HeatingParameters> heating_object(std::string key, const Fields<HeatingParameters>& fields) {
  return {std::move(key), [&fields](const ConfigNode& n, const std::string& k, HeatingParameters& p) {
            if (n.has(k)) fields.read(n.object(k), p);
          }};
}

const Fields<HeatingParameters> kHeatingFields{
    "/mission/heating",
    {text_field<HeatingParameters>("provenance"),
     {"correlation",
      [](auto& n, auto& k, auto& p) {
        p.correlation = parse_heating_correlation(n.one_of(k, {"sutton_graves", "tauber", "detra_kemp_riddell"}, "sutton_graves"));
      }},
     {"nose_radius_m", [](auto& n, auto& k, auto& p) { p.nose_radius_m = n.in_range(k, 1e-3, 10.0); }},
     {"wall_enthalpy_ratio",
      [](auto& n, auto& k, auto& p) { p.wall_enthalpy_ratio = n.in_range(k, 0.0, 0.99, p.wall_enthalpy_ratio); }},
     heating_object("sutton_graves", kSuttonGravesFields),
     heating_object("tauber", kTauberFields),
     heating_object("detra_kemp_riddell", kDetraKempRiddellFields),
     {"heat_load_absolute_tolerance_J_m2", [](auto& n, auto& k, auto& p) {
        p.heat_load_absolute_tolerance_J_m2 = n.in_range(k, 1e-12, 1e6, p.heat_load_absolute_tolerance_J_m2);
      }}}};

}  // namespace

SeededNoiseParameters parse_seeded_noise(const ConfigNode& n, const std::string& /*base_directory*/) {
  SeededNoiseParameters p;
  kSeededNoiseFields.read(n, p);
  return p;
}

InsParameters parse_ins(const ConfigNode& n, const std::string& /*base_directory*/) {
  InsParameters p;
  kInsFields.read(n, p);
  return p;
}

FadsParameters parse_fads(const ConfigNode& n, const std::string& /*base_directory*/) {
  FadsParameters p;
  kFadsFields.read(n, p);
  return p;
}

NavigationParameters parse_navigation(const ConfigNode& n, const std::string& /*base_directory*/) {
  NavigationParameters p;
  kNavigationFields.read(n, p);
  return p;
}

HeatingParameters parse_heating(const ConfigNode& n, const std::string& /*base_directory*/) {
  HeatingParameters p;
  kHeatingFields.read(n, p);
  return p;
}

}  // namespace rlvsim
