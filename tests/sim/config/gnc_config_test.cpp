// Parsing of the GNC config (sim/config/gnc_config.h) and the shipped WBRV data.
// Truth: the values written in config/wbrv/gnc.json and in the rows of
// config/wbrv/guidance/*.csv (read back through the models), and the paper's
// limits they carry (section 4: body flap 20 deg, elevons 30 deg; section 3.8:
// 2 kPa hand-over, alpha 10 deg rudder threshold; section 4: speed brake
// between Mach 1.2 and 3). One bad-input case per class of error: unknown key,
// missing key, wrong type, out of range, inconsistent pair, bad array length,
// bad array element, missing data file, bad data row, a data column missing.
// Each must name the JSON path, or the file and the line.
// Tolerance 1e-12 rad: the CSV holds degrees; one multiplication by pi/180.

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "model/ascent_guidance.h"
#include "model/control_allocation.h"
#include "model/descent_guidance.h"
#include "sim/config/gnc_config.h"

using namespace rlvsim;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTol = 1e-12;  // deg -> rad round-off

const std::string kDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";
const std::string kFile = kDir + "/gnc.json";

/// gnc.json with its ascent_guidance file (a file name in the shipped config)
/// inlined, its steering_file made relative to config/wbrv.
nlohmann::json shipped() {
  nlohmann::json j = read_json_file(kFile);
  if (j["ascent_guidance"].is_string()) {
    const std::filesystem::path file = std::filesystem::path(kDir) / j["ascent_guidance"].get<std::string>();
    nlohmann::json a = read_json_file(file.string());
    a["steering_file"] = (file.parent_path().filename() / a["steering_file"].get<std::string>()).string();
    j["ascent_guidance"] = a;
  }
  return j;
}

/// The initial-guess steering of the optimiser (guidance/ascent_steering_initial_guess.json).
AscentGuidanceParameters initial_guess_steering() {
  const std::string file = kDir + "/guidance/ascent_steering_initial_guess.json";
  const nlohmann::json j = read_json_file(file);
  return parse_ascent_guidance(ConfigNode(j), kDir + "/guidance");
}

/// The message of the ConfigError that parse_gnc throws for j ("" if none).
std::string error_of(const nlohmann::json& j, const std::string& dir = kDir) {
  try {
    parse_gnc(ConfigNode(j), dir);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path p = rlvsim::test::temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

TEST_CASE("the shipped WBRV GNC config parses and carries the paper's limits") {
  const GncParameters g = load_gnc_file(kFile);
  const ControlAllocationParameters& c = g.control_allocation;
  CHECK(std::abs(c.body_flap_max_rad - 20.0 * kDeg) < kTol);
  CHECK(std::abs(c.elevon_max_rad - 30.0 * kDeg) < kTol);
  CHECK(c.aero_handover_Pa == 2000.0);
  CHECK(c.speed_brake_mach_min == 1.2);
  CHECK(c.speed_brake_mach_max == 3.0);
  CHECK(std::abs(c.speed_brake_fraction - 2.0 / 3.0) < kTol);
  CHECK(std::abs(c.rudder_alpha_max_rad - 10.0 * kDeg) < kTol);
  CHECK(c.fin_layout == FinLayout::kPlus);
  CHECK(g.ascent_guidance.schedule == SteeringSchedule::kTimeSinceLiftoff);
  CHECK(g.ascent_guidance.vertical_rise_end == 6.0);
  // gnc.json /autopilot/ascent: pitch gain 4.88e6 N m/rad at 40 kPa.
  const Autopilot ascent(g.autopilot_ascent);
  CHECK(ascent.attitude_gains(40000.0).y() == doctest::Approx(4.88e6).epsilon(1e-12));
}

TEST_CASE("the initial-guess steering table rises vertically, then pitches over due east with the file's values") {
  const AscentGuidance g(initial_guess_steering());
  // Rows of ascent_steering.csv: (6 s, 90 deg), (30 s, 59 deg), (91 s, 28 deg); yaw 90, roll 0.
  CHECK(std::abs(g.steering_angles(3.0, 0.0, AscentGuidanceMode::kVerticalRise).pitch_rad - 90.0 * kDeg) < kTol);
  CHECK(std::abs(g.steering_angles(30.0, 0.0, AscentGuidanceMode::kPitchProgram).pitch_rad - 59.0 * kDeg) < kTol);
  CHECK(std::abs(g.steering_angles(91.0, 0.0, AscentGuidanceMode::kPitchProgram).pitch_rad - 28.0 * kDeg) < kTol);
  CHECK(std::abs(g.steering_angles(50.0, 0.0, AscentGuidanceMode::kPitchProgram).yaw_rad - 90.0 * kDeg) < kTol);
  CHECK(std::abs(g.steering_angles(50.0, 0.0, AscentGuidanceMode::kPitchProgram).roll_rad) < kTol);
}

TEST_CASE("the shipped alpha schedule peaks at 29 deg hypersonic and falls to 8 deg subsonic") {
  const DescentGuidance g(load_gnc_file(kFile).descent_guidance);
  // Rows of descent_alpha_mach.csv: (5, 29), (8, 29), (0.8, 8), (1.2, 11).
  CHECK(std::abs(g.scheduled_alpha_rad(5.0) - 29.0 * kDeg) < kTol);
  CHECK(std::abs(g.scheduled_alpha_rad(6.5) - 29.0 * kDeg) < kTol);
  CHECK(std::abs(g.scheduled_alpha_rad(0.8) - 8.0 * kDeg) < kTol);
  CHECK(std::abs(g.scheduled_alpha_rad(1.2) - 11.0 * kDeg) < kTol);
  // The target is 650 km from the launch point (gnc.json provenance: the paper's range), on the 6371008.8 m sphere.
  CHECK(g.range_to_go_m(13.72 * kDeg, 80.23 * kDeg) == doctest::Approx(650e3).epsilon(1e-9));
}

TEST_CASE("an unknown key is an error naming the object and the key") {
  nlohmann::json j = shipped();
  j["control_allocation"]["body_flap_max_deg"] = 20;
  const std::string e = error_of(j);
  CHECK(e.find("/control_allocation") != std::string::npos);
  CHECK(e.find("body_flap_max_deg") != std::string::npos);
  // A vertical-rise end in metres with a time schedule is unknown there too.
  j = shipped();
  j["ascent_guidance"]["vertical_rise_end_m"] = 100;
  CHECK(error_of(j).find("vertical_rise_end_m") != std::string::npos);
}

TEST_CASE("a missing required key is an error naming its path") {
  nlohmann::json j = shipped();
  j["descent_guidance"].erase("target_latitude_rad");
  CHECK(error_of(j).find("/descent_guidance/target_latitude_rad") != std::string::npos);
  j = shipped();
  j.erase("autopilot");
  CHECK(error_of(j).find("/autopilot") != std::string::npos);
}

TEST_CASE("a wrong type or an out-of-range value is an error naming its path") {
  nlohmann::json j = shipped();
  j["control_allocation"]["use_speed_brake"] = "yes";
  CHECK(error_of(j).find("/control_allocation/use_speed_brake") != std::string::npos);
  j = shipped();
  j["control_allocation"]["body_flap_max_rad"] = -0.1;
  CHECK(error_of(j).find("/control_allocation/body_flap_max_rad") != std::string::npos);
  j = shipped();
  j["control_allocation"]["fin_layout"] = "vee";
  CHECK(error_of(j).find("/control_allocation/fin_layout") != std::string::npos);
  j = shipped();
  j["descent_guidance"]["max_heading_bank_rad"] = 1.2;  // above max_bank_rad (60 deg)
  CHECK(error_of(j).find("/descent_guidance/max_heading_bank_rad") != std::string::npos);
}

TEST_CASE("an inconsistent pair is an error naming the second value") {
  nlohmann::json j = shipped();
  j["control_allocation"]["speed_brake_mach_max"] = 1.0;
  CHECK(error_of(j).find("/control_allocation/speed_brake_mach_max") != std::string::npos);
  j = shipped();
  j["control_allocation"]["fin_blend_end_Pa"] = 500.0;
  CHECK(error_of(j).find("/control_allocation/fin_blend_end_Pa") != std::string::npos);
}

TEST_CASE("a gain array of the wrong length, a negative gain or unordered breakpoints name the element") {
  nlohmann::json j = shipped();
  j["autopilot"]["ascent"]["attitude_gain_N_m_per_rad"]["pitch"] = {1.0, 2.0};
  CHECK(error_of(j).find("/autopilot/ascent/attitude_gain_N_m_per_rad/pitch") != std::string::npos);
  j = shipped();
  j["autopilot"]["descent"]["rate_gain_N_m_s_per_rad"]["yaw"][2] = -5.0;
  CHECK(error_of(j).find("/autopilot/descent/rate_gain_N_m_s_per_rad/yaw/2") != std::string::npos);
  j = shipped();
  j["autopilot"]["descent"]["dynamic_pressure_Pa"][2] = 1000.0;  // after 1500
  CHECK(error_of(j).find("/autopilot/descent/dynamic_pressure_Pa/2") != std::string::npos);
}

TEST_CASE("a missing data file is an error naming the key and the file") {
  nlohmann::json j = shipped();
  j["ascent_guidance"]["steering_file"] = "guidance/no_such_file.csv";
  const std::string e = error_of(j);
  CHECK(e.find("/ascent_guidance/steering_file") != std::string::npos);
  CHECK(e.find("no_such_file.csv") != std::string::npos);
}

TEST_CASE("a bad data row is an error naming the file and its line") {
  // Line 4 repeats the time of line 3: not strictly increasing.
  const std::string path = write_temp("rlvsim_gnc_bad_steering.csv",
                                      "# test\ntime_s,pitch_deg,yaw_deg,roll_deg\n0,90,90,0\n0,80,90,0\n");
  nlohmann::json j = shipped();
  j["ascent_guidance"]["steering_file"] = path;
  std::string e = error_of(j);
  CHECK(e.find("rlvsim_gnc_bad_steering.csv:4") != std::string::npos);
  // Line 3 holds a word where a number belongs.
  const std::string path2 = write_temp("rlvsim_gnc_bad_alpha.csv", "mach,alpha_deg\n0.3,8\n1.0,ten\n");
  j = shipped();
  j["descent_guidance"]["alpha_file"] = path2;
  e = error_of(j);
  CHECK(e.find("/descent_guidance/alpha_file") != std::string::npos);
  CHECK(e.find("rlvsim_gnc_bad_alpha.csv:3") != std::string::npos);
}

TEST_CASE("a data file without an angle column is an error naming the file and the column") {
  const std::string path = write_temp("rlvsim_gnc_no_roll.csv", "time_s,pitch_deg,yaw_deg\n0,90,90\n10,80,90\n");
  nlohmann::json j = shipped();
  j["ascent_guidance"]["steering_file"] = path;
  const std::string e = error_of(j);
  CHECK(e.find("rlvsim_gnc_no_roll.csv") != std::string::npos);
  CHECK(e.find("roll_deg") != std::string::npos);
}

TEST_CASE("an altitude schedule reads altitude_m and radian columns and needs vertical_rise_end_m") {
  const std::string path = write_temp("rlvsim_gnc_altitude.csv",
                                      "altitude_m,pitch_rad,yaw_rad,roll_rad\n100,1.5,1.0,0.0\n10100,0.5,1.0,0.0\n");
  const nlohmann::json j = {{"steering_file", path}, {"schedule", "altitude"}, {"vertical_rise_end_m", 100.0}};
  const AscentGuidance g(parse_ascent_guidance(ConfigNode(j, "/ascent_guidance"), ""));
  // Hand: halfway (5100 m) between 1.5 and 0.5 rad is 1.0 rad, whatever the time.
  CHECK(std::abs(g.steering_angles(0.0, 5100.0, AscentGuidanceMode::kPitchProgram).pitch_rad - 1.0) < kTol);
  CHECK(g.g_end_of_vertical_rise(50.0, 100.0) == 0.0);
  const nlohmann::json wrong = {{"steering_file", path}, {"schedule", "altitude"}, {"vertical_rise_end_s", 6.0}};
  CHECK_THROWS_WITH_AS(parse_ascent_guidance(ConfigNode(wrong, "/ascent_guidance"), ""),
                       doctest::Contains("/ascent_guidance/vertical_rise_end_s"), ConfigError);
}
