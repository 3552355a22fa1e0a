// Validates the actuator config parser (sim/config/actuator_config.h) and the shipped
// WBRV actuator file config/wbrv/actuators.json.
//
// Truth: the paper's deflection limits (section 4: body flap +-20 deg, elevons
// +-30 deg) and the representative values this project chose and states in the
// file's provenance (fins 8 Hz, zeta 0.7, +-15 deg, 100 deg/s; SITVC 10 Hz,
// +-4 deg, 40 deg/s; elevons and rudders 6 Hz, +-30 deg, 60 deg/s; body flap
// 5 Hz, 30 deg/s), converted here independently (deg * pi / 180, 2 pi f).
// Every class of config mistake must fail with a ConfigError naming the JSON
// path, so the tests compare whole messages.
//
// Tolerances: values read back pass through no arithmetic in the parser, but
// the file holds decimal renderings of degree and Hz values converted by a
// script; kConversion = 1e-15 relative covers the last-digit rounding of a
// 17-significant-digit decimal.

#include "sim/config/actuator_config.h"

#include <doctest/doctest.h>

#include "tests/config_error_of.h"

#include "tests/test_temp_dir.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "model/actuator.h"
#include "model/state_layout.h"

namespace rlvsim {
namespace {

using nlohmann::json;

constexpr double kDeg = std::numbers::pi / 180.0;  // [rad/deg]
constexpr double kConversion = 1e-15;              // [-] see the file comment

using rlvsim::test::config_error_of;

/// A valid section with one actuator; tests break one thing at a time.
json valid_section() {
  return json::parse(R"({
    "provenance": "test",
    "actuators": [
      {"name": "fin_1", "natural_frequency_rad_s": 50.0, "damping_ratio": 0.7,
       "position_limit_rad": 0.25, "rate_limit_rad_s": 1.75}
    ]
  })");
}

std::string parse_error(const json& j) {
  return config_error_of([&] { parse_actuators(ConfigNode(j), "."); });
}

bool close(double a, double b) { return std::abs(a - b) <= kConversion * std::abs(b); }

}  // namespace

TEST_CASE("the shipped WBRV actuator file reads back with the documented values") {
  const std::string path = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/actuators.json";
  const std::vector<ActuatorParameters> a = read_actuators_file(path);
  REQUIRE(a.size() == 13);
  const char* names[] = {"fin_1", "fin_2", "fin_3", "fin_4", "sitvc_pitch", "sitvc_yaw",
                         "elevon_inner_left", "elevon_inner_right", "elevon_outer_left",
                         "elevon_outer_right", "body_flap", "rudder_left", "rudder_right"};
  struct Expected {
    double f_hz, zeta, limit_deg, rate_deg_s;
  };
  // Rows in the order of `names`: fins, SITVC, elevons (paper: +-30 deg),
  // body flap (paper: +-20 deg), rudders.
  const Expected fin{8.0, 0.7, 15.0, 100.0}, sitvc{10.0, 0.7, 4.0, 40.0},
      elevon{6.0, 0.7, 30.0, 60.0}, flap{5.0, 0.7, 20.0, 30.0}, rudder{6.0, 0.7, 30.0, 60.0};
  const Expected expected[] = {fin,    fin,    fin,    fin,  sitvc,  sitvc, elevon,
                               elevon, elevon, elevon, flap, rudder, rudder};
  for (std::size_t i = 0; i < a.size(); ++i) {
    CAPTURE(names[i]);
    CHECK(a[i].name == names[i]);
    CHECK(close(a[i].natural_frequency_rad_s, 2.0 * std::numbers::pi * expected[i].f_hz));
    CHECK(a[i].damping_ratio == expected[i].zeta);
    CHECK(close(a[i].position_max_rad, expected[i].limit_deg * kDeg));
    CHECK(a[i].position_min_rad == -a[i].position_max_rad);
    CHECK(close(a[i].rate_limit_rad_s, expected[i].rate_deg_s * kDeg));
  }
  // The model accepts them: one block of 2 states per actuator.
  StateLayout layout;
  const ActuatorBank bank(a, layout);
  CHECK(layout.size() == 26);
  CHECK(layout.has_block("actuator_body_flap"));
  CHECK(bank.event_count() == 13 * kActuatorGuardCount);
}

TEST_CASE("asymmetric stops are read from position_min_rad and position_max_rad") {
  json j = valid_section();
  auto& fin = j["actuators"][0];
  fin.erase("position_limit_rad");
  fin["position_min_rad"] = -0.5;
  fin["position_max_rad"] = 0.25;
  fin["description"] = "asymmetric";
  const auto a = parse_actuators(ConfigNode(j), ".");
  REQUIRE(a.size() == 1);
  CHECK(a[0].position_min_rad == -0.5);
  CHECK(a[0].position_max_rad == 0.25);
  CHECK(a[0].natural_frequency_rad_s == 50.0);
  CHECK(a[0].damping_ratio == 0.7);
  CHECK(a[0].rate_limit_rad_s == 1.75);
}

// Long because it is a table of subcases, one per class of mistake, each a
// few lines; reading them side by side is the point.
TEST_CASE("every class of actuator config mistake names its JSON path") {
  SUBCASE("unknown key") {
    json j = valid_section();
    j["actuators"][0]["wn_rad_s"] = 50.0;
    CHECK(parse_error(j) ==
          "config error: /actuators/0/wn_rad_s: unknown key (expected one of name, description, "
          "natural_frequency_rad_s, damping_ratio, rate_limit_rad_s, position_limit_rad, "
          "position_min_rad, position_max_rad)");
    json k = valid_section();
    k["actuator"] = json::array();
    CHECK(parse_error(k) ==
          "config error: /actuator: unknown key (expected one of description, provenance, actuators)");
  }
  SUBCASE("negative natural frequency") {
    json j = valid_section();
    j["actuators"][0]["natural_frequency_rad_s"] = -50.0;
    CHECK(parse_error(j) ==
          "config error: /actuators/0/natural_frequency_rad_s: expected a number in [0.001, 10000], "
          "got -50.0");
  }
  SUBCASE("damping ratio zero or negative") {
    for (double zeta : {0.0, -0.7}) {
      json j = valid_section();
      j["actuators"][0]["damping_ratio"] = zeta;
      CHECK(parse_error(j) == std::string("config error: /actuators/0/damping_ratio: expected a "
                                          "number in [0.001, 10], got ") +
                                  (zeta == 0.0 ? "0.0" : "-0.7"));
    }
  }
  SUBCASE("non-positive rate limit") {
    json j = valid_section();
    j["actuators"][0]["rate_limit_rad_s"] = 0.0;
    CHECK(parse_error(j) ==
          "config error: /actuators/0/rate_limit_rad_s: expected a number in [1e-06, 1000], got 0.0");
  }
  SUBCASE("missing position limit") {
    json j = valid_section();
    j["actuators"][0].erase("position_limit_rad");
    CHECK(parse_error(j) ==
          "config error: /actuators/0: missing position limit: give position_limit_rad (symmetric) "
          "or position_min_rad and position_max_rad");
  }
  SUBCASE("half of an asymmetric limit") {
    json j = valid_section();
    j["actuators"][0].erase("position_limit_rad");
    j["actuators"][0]["position_min_rad"] = -0.5;
    CHECK(parse_error(j) == "config error: /actuators/0/position_max_rad: missing required key");
  }
  SUBCASE("stops in the wrong order") {
    json j = valid_section();
    j["actuators"][0].erase("position_limit_rad");
    j["actuators"][0]["position_min_rad"] = 0.5;
    j["actuators"][0]["position_max_rad"] = 0.5;
    CHECK(parse_error(j) ==
          "config error: /actuators/0/position_max_rad: expected a number greater than "
          "position_min_rad (0.5), got 0.5");
  }
  SUBCASE("both forms of the limit") {
    json j = valid_section();
    j["actuators"][0]["position_max_rad"] = 0.5;
    CHECK(parse_error(j) ==
          "config error: /actuators/0/position_limit_rad: give either position_limit_rad or "
          "position_min_rad and position_max_rad, not both");
  }
  SUBCASE("zero symmetric limit") {
    json j = valid_section();
    j["actuators"][0]["position_limit_rad"] = 0.0;
    CHECK(parse_error(j) ==
          "config error: /actuators/0/position_limit_rad: expected a positive number, got 0.0");
  }
  SUBCASE("missing required key") {
    json j = valid_section();
    j["actuators"][0].erase("damping_ratio");
    CHECK(parse_error(j) == "config error: /actuators/0/damping_ratio: missing required key");
    json k = valid_section();
    k.erase("actuators");
    CHECK(parse_error(k) == "config error: /actuators: missing required key");
  }
  SUBCASE("wrong type") {
    json j = valid_section();
    j["actuators"][0]["damping_ratio"] = "0.7";
    CHECK(parse_error(j) ==
          "config error: /actuators/0/damping_ratio: expected a number, got \"0.7\"");
  }
  SUBCASE("bad or duplicate name") {
    json j = valid_section();
    j["actuators"][0]["name"] = "Fin 1";
    CHECK(parse_error(j) ==
          "config error: /actuators/0/name: expected a name of lower-case letters, digits and '_', "
          "got \"Fin 1\"");
    json k = valid_section();
    k["actuators"].push_back(k["actuators"][0]);
    CHECK(parse_error(k) ==
          "config error: /actuators/1/name: duplicate actuator name \"fin_1\" (first at /actuators/0)");
  }
  SUBCASE("no actuators") {
    json j = valid_section();
    j["actuators"] = json::array();
    CHECK(parse_error(j) == "config error: /actuators: expected at least one actuator, got []");
  }
}

TEST_CASE("errors in an actuator file name the file and the JSON path") {
  const auto path = rlvsim::test::temp_dir() / "rlvsim_actuator_config_test.json";
  json j = valid_section();
  j["actuators"][0]["damping_ratio"] = 0.0;
  std::ofstream(path) << j.dump(2);
  CHECK(config_error_of([&] { read_actuators_file(path.string()); }) ==
        "config error: " + path.string() +
            ":/actuators/0/damping_ratio: expected a number in [0.001, 10], got 0.0");
  std::filesystem::remove(path);
  CHECK(config_error_of([&] { read_actuators_file(path.string()); }) ==
        "config error: " + path.string() + ": cannot open file: no such file");
}

}  // namespace rlvsim
