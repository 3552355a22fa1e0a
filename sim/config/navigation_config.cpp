#include "sim/config/navigation_config.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>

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

void parse_provenance(const ConfigNode& n) {
  if (n.has("provenance")) (void)n.string("provenance");
}

void parse_gyro(const ConfigNode& n, GyroParameters& g) {
  n.expect_only({"natural_frequency_rad_s", "damping_ratio", "bias_rad_s", "scale_factor", "noise"});
  g.natural_frequency_rad_s = per_axis(n, "natural_frequency_rad_s", 1e-3, 1e5, g.natural_frequency_rad_s);
  g.damping_ratio = per_axis(n, "damping_ratio", 1e-6, 10.0, g.damping_ratio);
  g.bias_rad_s = per_axis(n, "bias_rad_s", -1.0, 1.0, g.bias_rad_s);
  g.scale_factor = per_axis(n, "scale_factor", -0.5, 0.5, g.scale_factor);
  if (const auto noise = n.optional_child("noise")) {
    noise->expect_only({"standard_deviation_rad_s", "generator"});
    if (!noise->has("standard_deviation_rad_s")) {
      throw ConfigError(noise->path() + "/standard_deviation_rad_s", "missing required key");
    }
    g.noise_standard_deviation_rad_s = per_axis(*noise, "standard_deviation_rad_s", 0.0, 1.0, Eigen::Vector3d::Zero());
    g.noise = parse_seeded_noise(noise->object("generator"), "");
  }
}

void parse_accelerometer(const ConfigNode& n, AccelerometerParameters& a) {
  n.expect_only({"bias_m_s2", "scale_factor", "lag_time_constant_s", "noise"});
  a.bias_m_s2 = per_axis(n, "bias_m_s2", -100.0, 100.0, a.bias_m_s2);
  a.scale_factor = per_axis(n, "scale_factor", -0.5, 0.5, a.scale_factor);
  if (n.has("lag_time_constant_s")) {
    a.lag_time_constant_s = per_axis(n, "lag_time_constant_s", 1e-6, 10.0, Eigen::Vector3d::Zero());
  }
  if (const auto noise = n.optional_child("noise")) {
    noise->expect_only({"standard_deviation_m_s2", "generator"});
    if (!noise->has("standard_deviation_m_s2")) {
      throw ConfigError(noise->path() + "/standard_deviation_m_s2", "missing required key");
    }
    a.noise_standard_deviation_m_s2 = per_axis(*noise, "standard_deviation_m_s2", 0.0, 100.0, Eigen::Vector3d::Zero());
    a.noise = parse_seeded_noise(noise->object("generator"), "");
  }
}

/// One FADS quantity; `unit` is the key suffix ("" for Mach, "_rad", "_Pa").
FadsChannelParameters parse_fads_channel(const ConfigNode& n, const std::string& unit, double bias_bound) {
  const std::string bias_key = "bias" + unit;
  const std::string sigma_key = "noise_standard_deviation" + unit;
  n.expect_only({bias_key, "scale_factor", sigma_key});
  FadsChannelParameters c;
  c.bias = n.in_range(bias_key, -bias_bound, bias_bound, 0.0);
  c.scale_factor = n.in_range("scale_factor", -0.5, 0.5, 0.0);
  c.noise_standard_deviation = n.in_range(sigma_key, 0.0, bias_bound, 0.0);
  return c;
}

}  // namespace

SeededNoiseParameters parse_seeded_noise(const ConfigNode& n, const std::string& /*base_directory*/) {
  n.expect_only({"seed", "sample_interval_s", "duration_s"});
  SeededNoiseParameters p;
  const long seed = n.integer("seed");
  if (seed < 0) throw ConfigError(n.path() + "/seed", "expected an integer >= 0, got " + std::to_string(seed));
  p.seed = static_cast<std::uint64_t>(seed);
  p.sample_interval_s = n.in_range("sample_interval_s", 1e-5, 1e3);
  p.duration_s = n.in_range("duration_s", p.sample_interval_s, 1e7);
  if (std::ceil(p.duration_s / p.sample_interval_s) > kMaxSamplesPerChannel) {
    throw ConfigError(n.path() + "/duration_s",
                      "expected at most 2.5e7 samples (duration_s / sample_interval_s), got " +
                          format_number(std::ceil(p.duration_s / p.sample_interval_s)));
  }
  return p;
}

InsParameters parse_ins(const ConfigNode& n, const std::string& /*base_directory*/) {
  n.expect_only({"gyro", "accelerometer", "nav_quaternion_norm_gain_1_s", "absolute_tolerance"});
  InsParameters p;
  if (const auto g = n.optional_child("gyro")) parse_gyro(*g, p.gyro);
  if (const auto a = n.optional_child("accelerometer")) parse_accelerometer(*a, p.accelerometer);
  p.nav_quaternion_norm_gain_1_s = n.in_range("nav_quaternion_norm_gain_1_s", 0.0, 100.0, p.nav_quaternion_norm_gain_1_s);
  if (const auto tol = n.optional_child("absolute_tolerance")) {
    tol->expect_only({"gyro_rate", "gyro_rate_dot", "nav_quaternion", "accel_lag"});
    p.gyro_rate_absolute_tolerance_rad_s = tol->in_range("gyro_rate", 1e-15, 1e6, p.gyro_rate_absolute_tolerance_rad_s);
    p.gyro_rate_dot_absolute_tolerance_rad_s2 =
        tol->in_range("gyro_rate_dot", 1e-15, 1e6, p.gyro_rate_dot_absolute_tolerance_rad_s2);
    p.nav_quaternion_absolute_tolerance = tol->in_range("nav_quaternion", 1e-15, 1e6, p.nav_quaternion_absolute_tolerance);
    p.accel_lag_absolute_tolerance_m_s2 = tol->in_range("accel_lag", 1e-15, 1e6, p.accel_lag_absolute_tolerance_m_s2);
  }
  return p;
}

FadsParameters parse_fads(const ConfigNode& n, const std::string& /*base_directory*/) {
  n.expect_only({"mach", "alpha", "beta", "dynamic_pressure", "noise_generator"});
  FadsParameters p;
  struct Entry {
    const char* key;
    const char* unit;
    double bias_bound;
    FadsChannelParameters* target;
  };
  const Entry entries[] = {{"mach", "", 1.0, &p.mach},
                           {"alpha", "_rad", 0.2, &p.alpha},
                           {"beta", "_rad", 0.2, &p.beta},
                           {"dynamic_pressure", "_Pa", 1e5, &p.dynamic_pressure}};
  for (const Entry& e : entries) {
    if (n.has(e.key)) *e.target = parse_fads_channel(n.object(e.key), e.unit, e.bias_bound);
  }
  if (n.has("noise_generator")) {
    p.noise = parse_seeded_noise(n.object("noise_generator"), "");
  } else {
    for (const Entry& e : entries) {
      if (e.target->noise_standard_deviation > 0.0) {
        throw ConfigError(n.path() + "/" + e.key + "/noise_standard_deviation" + e.unit,
                          "a noise standard deviation > 0 needs " + n.path() + "/noise_generator");
      }
    }
  }
  return p;
}

NavigationParameters parse_navigation(const ConfigNode& n, const std::string& base_directory) {
  n.expect_only({"provenance", "ins", "fads"});
  parse_provenance(n);
  NavigationParameters p;
  p.ins = parse_ins(n.object("ins"), base_directory);
  if (n.has("fads")) p.fads = parse_fads(n.object("fads"), base_directory);
  return p;
}

HeatingParameters parse_heating(const ConfigNode& n, const std::string& /*base_directory*/) {
  n.expect_only({"provenance", "correlation", "nose_radius_m", "wall_enthalpy_ratio", "sutton_graves", "tauber",
                 "detra_kemp_riddell", "heat_load_absolute_tolerance_J_m2"});
  parse_provenance(n);
  HeatingParameters p;
  p.correlation = parse_heating_correlation(
      n.one_of("correlation", {"sutton_graves", "tauber", "detra_kemp_riddell"}, "sutton_graves"));
  p.nose_radius_m = n.in_range("nose_radius_m", 1e-3, 10.0);
  p.wall_enthalpy_ratio = n.in_range("wall_enthalpy_ratio", 0.0, 0.99, p.wall_enthalpy_ratio);
  if (n.has("sutton_graves")) {
    const ConfigNode o = n.object("sutton_graves");
    o.expect_only({"k_kg0.5_per_m"});
    p.sutton_graves_k = o.in_range("k_kg0.5_per_m", 1e-6, 1e-2, p.sutton_graves_k);
  }
  if (n.has("tauber")) {
    const ConfigNode o = n.object("tauber");
    o.expect_only({"c_kg0.5_per_m"});
    p.tauber_c = o.in_range("c_kg0.5_per_m", 1e-6, 1e-2, p.tauber_c);
  }
  if (n.has("detra_kemp_riddell")) {
    const ConfigNode o = n.object("detra_kemp_riddell");
    o.expect_only({"c_W_per_m1.5", "reference_density_kg_m3", "reference_speed_m_s", "speed_exponent"});
    p.detra_kemp_riddell_c = o.in_range("c_W_per_m1.5", 1e3, 1e12, p.detra_kemp_riddell_c);
    p.detra_kemp_riddell_reference_density_kg_m3 =
        o.in_range("reference_density_kg_m3", 1e-6, 100.0, p.detra_kemp_riddell_reference_density_kg_m3);
    p.detra_kemp_riddell_reference_speed_m_s =
        o.in_range("reference_speed_m_s", 1.0, 1e5, p.detra_kemp_riddell_reference_speed_m_s);
    p.detra_kemp_riddell_speed_exponent = o.in_range("speed_exponent", 1.0, 5.0, p.detra_kemp_riddell_speed_exponent);
  }
  p.heat_load_absolute_tolerance_J_m2 =
      n.in_range("heat_load_absolute_tolerance_J_m2", 1e-12, 1e6, p.heat_load_absolute_tolerance_J_m2);
  return p;
}

}  // namespace rlvsim
