// Validates the navigation and heating config parsers (sim/config/navigation_config.h)
// and the shipped configs config/wbrv/navigation.json and heating.json.
//
// Truth: the contract of the header (keys, ranges, defaults, the per-axis
// number-or-array form) and of io/config_reader.h (every error is a
// ConfigError "config error: <JSON pointer>: <what>"); the shipped files are
// read back against the values written in them. One bad-input test per class
// of error: unknown key, missing required key, wrong type, out of range (also
// per axis, naming the component), not one of the allowed words, negative
// seed, too long a noise record, noise without its generator. Values pass
// through no arithmetic, so they are compared exactly.

#include <doctest/doctest.h>

#include "tests/config_error_of.h"

#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "model/fads.h"
#include "model/heating.h"
#include "model/ins.h"
#include "model/state_layout.h"
#include "sim/config/navigation_config.h"

namespace rlvsim {
namespace {

using nlohmann::json;

const std::string kConfigDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

using rlvsim::test::config_error_of;

std::string navigation_error(const json& j) {
  return config_error_of([&] { (void)parse_navigation(ConfigNode(j), ""); });
}

std::string heating_error(const json& j) {
  return config_error_of([&] { (void)parse_heating(ConfigNode(j), ""); });
}

TEST_CASE("the shipped navigation config parses into the values written in it and builds the models") {
  const json j = read_json_file(kConfigDir + "/navigation.json");
  const NavigationParameters p = parse_navigation(ConfigNode(j), kConfigDir);
  CHECK(p.ins.gyro.natural_frequency_rad_s == Eigen::Vector3d::Constant(125.66370614359172));
  CHECK(p.ins.gyro.damping_ratio == Eigen::Vector3d::Constant(0.7));
  CHECK(p.ins.gyro.bias_rad_s == Eigen::Vector3d::Zero());
  CHECK_FALSE(p.ins.gyro.noise.has_value());
  REQUIRE(p.ins.accelerometer.lag_time_constant_s.has_value());
  CHECK(*p.ins.accelerometer.lag_time_constant_s == Eigen::Vector3d::Constant(0.005));
  CHECK(p.ins.nav_quaternion_norm_gain_1_s == 1.0);
  REQUIRE(p.fads.has_value());
  REQUIRE(p.fads->noise.has_value());
  CHECK(p.fads->noise->seed == 20160523);
  CHECK(p.fads->noise->sample_interval_s == 0.1);
  CHECK(p.fads->noise->duration_s == 1000.0);
  StateLayout layout;
  const Ins ins(p.ins, layout);
  const Fads fads(*p.fads);
  CHECK(ins.has_accelerometer_lag());
  CHECK(layout.size() == 13);
}

TEST_CASE("the shipped heating config parses into Sutton-Graves with a nose radius in the calibration range") {
  const json j = read_json_file(kConfigDir + "/heating.json");
  const HeatingParameters p = parse_heating(ConfigNode(j), kConfigDir);
  CHECK(p.correlation == HeatingCorrelation::kSuttonGraves);
  CHECK(p.nose_radius_m == 0.1);
  CHECK(p.nose_radius_m >= 0.05);  // calibration range of ../shared/vehicle-data/README.md
  CHECK(p.nose_radius_m <= 0.15);
  CHECK(p.sutton_graves_k == 1.7415e-4);  // stagnation_heating_correlations.json
  CHECK(p.tauber_c == 1.83e-4);
  CHECK(p.detra_kemp_riddell_c == 6.9155e7);
  CHECK(p.detra_kemp_riddell_reference_speed_m_s == 7924.8);
  CHECK(p.detra_kemp_riddell_speed_exponent == 3.15);
  CHECK(p.wall_enthalpy_ratio == 0.0);
  StateLayout layout;
  const StagnationHeating heating(p, layout);
  CHECK(layout.has_block("heat_load"));
}

TEST_CASE("every INS and FADS key is read, per-axis values as a number or as [x, y, z]") {
  const json j = json::parse(R"({
    "ins": {
      "gyro": {"natural_frequency_rad_s": [100, 110, 120], "damping_ratio": 0.8,
               "bias_rad_s": [1e-5, 2e-5, 3e-5], "scale_factor": -1e-4,
               "noise": {"standard_deviation_rad_s": [1e-4, 2e-4, 3e-4],
                         "generator": {"seed": 17, "sample_interval_s": 0.02, "duration_s": 800}}},
      "accelerometer": {"bias_m_s2": 0.01, "scale_factor": [1e-3, 2e-3, 3e-3], "lag_time_constant_s": [0.01, 0.02, 0.03],
                        "noise": {"standard_deviation_m_s2": 0.05,
                                  "generator": {"seed": 18, "sample_interval_s": 0.02, "duration_s": 800}}},
      "nav_quaternion_norm_gain_1_s": 0.5,
      "absolute_tolerance": {"gyro_rate": 1e-9, "gyro_rate_dot": 1e-7, "nav_quaternion": 1e-11, "accel_lag": 1e-6}
    },
    "fads": {
      "mach": {"bias": 0.02, "scale_factor": 0.01, "noise_standard_deviation": 0.005},
      "alpha": {"bias_rad": 0.004, "scale_factor": -0.01, "noise_standard_deviation_rad": 0.001},
      "beta": {"bias_rad": -0.002},
      "dynamic_pressure": {"bias_Pa": 10, "scale_factor": 0.02, "noise_standard_deviation_Pa": 15},
      "noise_generator": {"seed": 0, "sample_interval_s": 0.1, "duration_s": 1000}
    }
  })");
  const NavigationParameters p = parse_navigation(ConfigNode(j), "");
  CHECK(p.ins.gyro.natural_frequency_rad_s == Eigen::Vector3d(100, 110, 120));
  CHECK(p.ins.gyro.damping_ratio == Eigen::Vector3d::Constant(0.8));
  CHECK(p.ins.gyro.bias_rad_s == Eigen::Vector3d(1e-5, 2e-5, 3e-5));
  CHECK(p.ins.gyro.scale_factor == Eigen::Vector3d::Constant(-1e-4));
  CHECK(p.ins.gyro.noise_standard_deviation_rad_s == Eigen::Vector3d(1e-4, 2e-4, 3e-4));
  REQUIRE(p.ins.gyro.noise.has_value());
  CHECK(p.ins.gyro.noise->seed == 17);
  CHECK(p.ins.gyro.noise->sample_interval_s == 0.02);
  CHECK(p.ins.gyro.noise->duration_s == 800.0);
  CHECK(p.ins.accelerometer.bias_m_s2 == Eigen::Vector3d::Constant(0.01));
  CHECK(p.ins.accelerometer.scale_factor == Eigen::Vector3d(1e-3, 2e-3, 3e-3));
  CHECK(*p.ins.accelerometer.lag_time_constant_s == Eigen::Vector3d(0.01, 0.02, 0.03));
  CHECK(p.ins.accelerometer.noise_standard_deviation_m_s2 == Eigen::Vector3d::Constant(0.05));
  CHECK(p.ins.accelerometer.noise->seed == 18);
  CHECK(p.ins.nav_quaternion_norm_gain_1_s == 0.5);
  CHECK(p.ins.gyro_rate_absolute_tolerance_rad_s == 1e-9);
  CHECK(p.ins.gyro_rate_dot_absolute_tolerance_rad_s2 == 1e-7);
  CHECK(p.ins.nav_quaternion_absolute_tolerance == 1e-11);
  CHECK(p.ins.accel_lag_absolute_tolerance_m_s2 == 1e-6);
  REQUIRE(p.fads.has_value());
  CHECK(p.fads->mach.bias == 0.02);
  CHECK(p.fads->mach.scale_factor == 0.01);
  CHECK(p.fads->mach.noise_standard_deviation == 0.005);
  CHECK(p.fads->alpha.bias == 0.004);
  CHECK(p.fads->alpha.noise_standard_deviation == 0.001);
  CHECK(p.fads->beta.bias == -0.002);
  CHECK(p.fads->beta.scale_factor == 0.0);  // default
  CHECK(p.fads->dynamic_pressure.noise_standard_deviation == 15.0);
  CHECK(p.fads->noise->seed == 0);
}

TEST_CASE("an INS section without keys gives the documented defaults and no accelerometer lag") {
  const json j = json::parse(R"({"ins": {}})");
  const NavigationParameters p = parse_navigation(ConfigNode(j), "");
  const InsParameters defaults;
  CHECK(p.ins.gyro.natural_frequency_rad_s == defaults.gyro.natural_frequency_rad_s);
  CHECK_FALSE(p.ins.accelerometer.lag_time_constant_s.has_value());
  CHECK_FALSE(p.fads.has_value());
}

TEST_CASE("an unknown key is an error naming the object and the key") {
  CHECK(navigation_error(json::parse(R"({"ins": {"gyro": {"dampnig_ratio": 0.7}}})")) ==
        "config error: /ins/gyro/dampnig_ratio: unknown key (expected one of natural_frequency_rad_s, "
        "damping_ratio, bias_rad_s, scale_factor, noise)");
  CHECK(heating_error(json::parse(R"({"nose_radius_m": 0.1, "sutton_graves": {"k": 1.7e-4}})")) ==
        "config error: /sutton_graves/k: unknown key (expected one of k_kg0.5_per_m)");
  CHECK(navigation_error(json::parse(R"({"ins": {}, "fads": {"alpha": {"bias": 0.01}}})")) ==
        "config error: /fads/alpha/bias: unknown key (expected one of bias_rad, scale_factor, "
        "noise_standard_deviation_rad)");
}

TEST_CASE("a missing required key is an error naming its path") {
  CHECK(navigation_error(json::parse(R"({"fads": {}})")) == "config error: /ins: missing required key");
  CHECK(heating_error(json::parse(R"({"correlation": "tauber"})")) ==
        "config error: /nose_radius_m: missing required key");
  CHECK(navigation_error(json::parse(
            R"({"ins": {"gyro": {"noise": {"generator": {"seed": 1, "sample_interval_s": 0.1, "duration_s": 10}}}}})")) ==
        "config error: /ins/gyro/noise/standard_deviation_rad_s: missing required key");
  CHECK(navigation_error(json::parse(
            R"({"ins": {"accelerometer": {"noise": {"standard_deviation_m_s2": 0.1, "generator": {"seed": 1, "duration_s": 10}}}}})")) ==
        "config error: /ins/accelerometer/noise/generator/sample_interval_s: missing required key");
}

TEST_CASE("a value of the wrong type is an error naming its path") {
  CHECK(navigation_error(json::parse(R"({"ins": {"gyro": {"damping_ratio": "0.7"}}})")) ==
        "config error: /ins/gyro/damping_ratio: expected an array of 3 numbers, got \"0.7\"");
  CHECK(navigation_error(json::parse(R"({"ins": {"gyro": {"bias_rad_s": [0, 0]}}})")) ==
        "config error: /ins/gyro/bias_rad_s: expected an array of 3 numbers, got an array of 2: [0,0]");
  CHECK(heating_error(json::parse(R"({"nose_radius_m": 0.1, "provenance": 3})")) ==
        "config error: /provenance: expected a string, got 3");
}

TEST_CASE("a value out of range is an error naming its path, and the axis for per-axis values") {
  CHECK(navigation_error(json::parse(R"({"ins": {"gyro": {"damping_ratio": [0.7, 0.7, 0]}}})")) ==
        "config error: /ins/gyro/damping_ratio/2: expected a number in [1e-06, 10], got 0");
  CHECK(navigation_error(json::parse(R"({"ins": {"gyro": {"natural_frequency_rad_s": -5}}})")) ==
        "config error: /ins/gyro/natural_frequency_rad_s: expected a number in [0.001, 1e+05], got -5");
  CHECK(navigation_error(json::parse(R"({"ins": {"accelerometer": {"lag_time_constant_s": [0.01, 0, 0.01]}}})")) ==
        "config error: /ins/accelerometer/lag_time_constant_s/1: expected a number in [1e-06, 10], got 0");
  CHECK(heating_error(json::parse(R"({"nose_radius_m": 0})")) ==
        "config error: /nose_radius_m: expected a number in [0.001, 10], got 0");
  CHECK(navigation_error(json::parse(R"({"ins": {}, "fads": {"alpha": {"bias_rad": 5}}})")) ==
        "config error: /fads/alpha/bias_rad: expected a number in [-0.2, 0.2], got 5");
}

TEST_CASE("a word not among the allowed ones is an error listing them") {
  CHECK(heating_error(json::parse(R"({"nose_radius_m": 0.1, "correlation": "fay_riddell"})")) ==
        "config error: /correlation: expected one of sutton_graves, tauber, detra_kemp_riddell, got \"fay_riddell\"");
}

TEST_CASE("noise generator mistakes are errors naming the key") {
  const auto generator = [](const std::string& body) {
    return json::parse(R"({"ins": {"gyro": {"noise": {"standard_deviation_rad_s": 1e-4, "generator": )" + body +
                       "}}}}");
  };
  CHECK(navigation_error(generator(R"({"seed": -1, "sample_interval_s": 0.1, "duration_s": 10})")) ==
        "config error: /ins/gyro/noise/generator/seed: expected an integer >= 0, got -1");
  CHECK(navigation_error(generator(R"({"seed": 1.5, "sample_interval_s": 0.1, "duration_s": 10})")) ==
        "config error: /ins/gyro/noise/generator/seed: expected an integer, got 1.5");
  CHECK(navigation_error(generator(R"({"seed": 1, "sample_interval_s": 1e-5, "duration_s": 1000})")) ==
        "config error: /ins/gyro/noise/generator/duration_s: expected at most 2.5e7 samples "
        "(duration_s / sample_interval_s), got 1e+08");
  CHECK(navigation_error(generator(R"({"seed": 1, "sample_interval_s": 1, "duration_s": 0.5})")) ==
        "config error: /ins/gyro/noise/generator/duration_s: expected a number in [1, 1e+07], got 0.5");
}

TEST_CASE("a FADS noise standard deviation without a noise generator is an error naming both") {
  CHECK(navigation_error(json::parse(R"({"ins": {}, "fads": {"dynamic_pressure": {"noise_standard_deviation_Pa": 5}}})")) ==
        "config error: /fads/dynamic_pressure/noise_standard_deviation_Pa: a noise standard deviation > 0 "
        "needs /fads/noise_generator");
}

}  // namespace
}  // namespace rlvsim
