// Validates the aerodynamics config parsers (sim/config/aero_config.h): the example
// config of config/wbrv/aero/README.md parses and its tables come back with
// the values of the files, angles converted to radians; long tables are read
// independently of row order; and each class of mistake ends with a message
// that names the JSON path, or the data file and its line.
//
// Truth: values written in the shipped CSV files (quoted in the checks) and the
// exact degree-to-radian factor pi/180; error messages by construction of the
// bad input. Tolerance kRoundoff (1e-12 relative) covers the unit conversion
// of a value that is then interpolated at a breakpoint (exact up to rounding).

#include "sim/config/aero_config.h"

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "io/csv_table.h"

namespace rlvsim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
/// [-] relative rounding of a unit conversion and a lookup at a breakpoint.
constexpr double kRoundoff = 1e-12;

const std::string kWbrvDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

/// The ```json block of config/wbrv/aero/README.md.
nlohmann::json readme_example() {
  std::ifstream in(kWbrvDir + "/aero/README.md");
  REQUIRE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::size_t begin = s.find("```json\n");
  REQUIRE(begin != std::string::npos);
  const std::size_t end = s.find("```", begin + 8);
  REQUIRE(end != std::string::npos);
  return parse_json_text(s.substr(begin + 8, end - begin - 8), "config/wbrv/aero/README.md");
}

/// A scratch folder of this test process, removed at exit.
struct ScratchDir {
  std::filesystem::path path = rlvsim::test::temp_dir() /
                               ("rlvsim_aero_config_test_" + std::to_string(::getpid()));
  ScratchDir() { std::filesystem::create_directories(path); }
  ~ScratchDir() { std::filesystem::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

const ScratchDir& scratch() {
  static const ScratchDir d;
  return d;
}

/// A minimal winged-body config: only `basic` from `file`, every other table "none".
nlohmann::json basic_only(const std::string& file) {
  nlohmann::json t = {{"basic", file}};
  for (const char* k : {"elevon", "body_flap", "speed_brake", "lateral_basic", "lateral_elevon",
                        "lateral_speed_brake", "aileron", "rudder", "damping_lateral", "pitch_damping"}) {
    t[k] = "none";
  }
  return {{"tables", t}};
}

std::string parse_wb_error(const nlohmann::json& j, const std::string& base) {
  const ConfigNode node(j, "/winged_body_aero");
  try {
    (void)parse_winged_body_aero(node, base);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string parse_ascent_error(const nlohmann::json& j, const std::string& base) {
  const ConfigNode node(j, "/ascent_aero");
  try {
    (void)parse_ascent_aero(node, base);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

const char* kGoodBasic =
    "# test table\n"
    "mach,alpha_deg,CL,CD,Cm\n"
    "0.5,0,0.0,0.05,0.01\n"
    "0.5,10,0.4,0.08,0.0\n"
    "2.0,0,0.0,0.10,0.02\n"
    "2.0,10,0.3,0.12,-0.01\n";

}  // namespace

TEST_CASE("The README example parses, and its tables hold the file values with angles in radians") {
  const nlohmann::json j = readme_example();
  const ConfigNode wb_node(j.at("winged_body_aero"), "/winged_body_aero");
  const WingedBodyAeroParameters wb = parse_winged_body_aero(wb_node, kWbrvDir);
  CHECK(wb.basic.CL.axis(1).name == "alpha_rad");
  // wb_basic.csv: "5.0,30.0,0.72044,0.49216,-0.027,0"
  CHECK(wb.basic.CL.at(5.0, 30.0 * kRadPerDeg) == doctest::Approx(0.72044).epsilon(kRoundoff));
  // wb_aileron.csv: "5.0,30.0,0.0,...": Cl_da_per_deg at Mach 5, alpha 30, elevon 0 -> per rad.
  CHECK(wb.aileron_per_rad.Cl.axis(2).name == "elevon_rad");
  // wb_damping_lateral.csv: "4.47,-0.2094,0.04321,-0.0048,-0.655"
  CHECK(wb.Clp.at(4.47) == doctest::Approx(-0.2094).epsilon(kRoundoff));
  CHECK(wb.Cnr.at(4.47) == doctest::Approx(-0.655).epsilon(kRoundoff));
  CHECK(wb.mrc_body_m.x() == -4.225);
  const WingedBodyAero model(wb);  // the parameters build a model

  const ConfigNode ascent_node(j.at("ascent_aero"), "/ascent_aero");
  const AscentAeroConfig a = parse_ascent_aero(ascent_node, kWbrvDir);
  // stack_small_alpha.csv: "0.25,0.838537,30.1219,0.920309,-0.412814,-6.25422,-16.5384,-8.11097"
  CHECK(a.small_alpha.CA.at(0.25) == doctest::Approx(0.838537).epsilon(kRoundoff));
  CHECK(a.small_alpha.alpha0_rad.at(0.25) == doctest::Approx(0.920309 * kRadPerDeg).epsilon(kRoundoff));
  CHECK(a.small_alpha.x_cp_normal_m.at(0.25) == doctest::Approx(-6.25422).epsilon(kRoundoff));
  CHECK(a.liftoff.nodes.size() == 8);
  CHECK(a.liftoff.switch_criterion == LiftoffSwitchCriterion::kHeightAbovePad);
  CHECK(a.liftoff.switch_value == 100.0);
  // stack_liftoff_nodes.csv: node 2 "2,-4.33333,90.0,9.12,0.0,0.0" (7.6 m^2 x Cdc 1.2).
  CHECK(a.liftoff.nodes[2].x_body_m == -4.33333);
  CHECK(a.liftoff.nodes[2].SC_N_m2.at(90.0 * kRadPerDeg) == doctest::Approx(9.12).epsilon(kRoundoff));
}

TEST_CASE("A long table is the same whatever the order of its rows") {
  const std::string sorted = scratch().write("sorted.csv", kGoodBasic);
  const std::string shuffled = scratch().write("shuffled.csv",
                                               "mach,alpha_deg,CL,CD,Cm\n"
                                               "2.0,10,0.3,0.12,-0.01\n"
                                               "0.5,0,0.0,0.05,0.01\n"
                                               "2.0,0,0.0,0.10,0.02\n"
                                               "0.5,10,0.4,0.08,0.0\n");
  const Table a = table_from_long_csv(read_csv_table(sorted), {"mach", "alpha_deg"}, "CL", "a");
  const Table b = table_from_long_csv(read_csv_table(shuffled), {"mach", "alpha_deg"}, "CL", "b");
  CHECK(a.values() == b.values());
  CHECK(a.values() == std::vector<double>{0.0, 0.4, 0.0, 0.3});  // row-major, alpha fastest
  CHECK(a.axis(0).breakpoints == std::vector<double>{0.5, 2.0});
}

TEST_CASE("A long table read again from a changed file holds the new values (the table cache keys on the bits)") {
  // Truth: the file's own values. table_from_long_csv reuses a table built
  // from bitwise the same columns; any change, even -0 for +0, rebuilds it.
  const std::string path = scratch().write("changing.csv", kGoodBasic);
  const Table first = table_from_long_csv(read_csv_table(path), {"mach", "alpha_deg"}, "CL", "t");
  const Table again = table_from_long_csv(read_csv_table(path), {"mach", "alpha_deg"}, "CL", "t");
  CHECK(first.values() == std::vector<double>{0.0, 0.4, 0.0, 0.3});
  CHECK(again.values() == first.values());
  // Same lines, one value changed; then only the sign of a zero.
  scratch().write("changing.csv",
                  "# test table\nmach,alpha_deg,CL,CD,Cm\n0.5,0,0.0,0.05,0.01\n0.5,10,0.45,0.08,0.0\n"
                  "2.0,0,0.0,0.10,0.02\n2.0,10,0.3,0.12,-0.01\n");
  const Table changed = table_from_long_csv(read_csv_table(path), {"mach", "alpha_deg"}, "CL", "t");
  CHECK(changed.values() == std::vector<double>{0.0, 0.45, 0.0, 0.3});
  scratch().write("changing.csv",
                  "# test table\nmach,alpha_deg,CL,CD,Cm\n0.5,0,-0.0,0.05,0.01\n0.5,10,0.45,0.08,0.0\n"
                  "2.0,0,0.0,0.10,0.02\n2.0,10,0.3,0.12,-0.01\n");
  const Table signed_zero = table_from_long_csv(read_csv_table(path), {"mach", "alpha_deg"}, "CL", "t");
  CHECK_FALSE(std::signbit(changed.values()[0]));
  CHECK(std::signbit(signed_zero.values()[0]));  // -0 as written, not the cached +0
  // Another value column or name of the same file is its own table.
  const Table cd = table_from_long_csv(read_csv_table(path), {"mach", "alpha_deg"}, "CD", "t");
  CHECK(cd.values() == std::vector<double>{0.05, 0.08, 0.10, 0.12});
}

TEST_CASE("An unknown key, a missing table key and a wrong value name their JSON path") {
  nlohmann::json j = basic_only("x.csv");
  j["reference_area"] = 7.6;
  CHECK(parse_wb_error(j, scratch().path.string()).find("/winged_body_aero/reference_area: unknown key") !=
        std::string::npos);
  nlohmann::json k = basic_only("x.csv");
  k["tables"].erase("rudder");
  CHECK(parse_wb_error(k, scratch().path.string()).find("/winged_body_aero/tables/rudder: missing required key") !=
        std::string::npos);
  nlohmann::json s = basic_only(scratch().write("good.csv", kGoodBasic));
  s["elevon_panel_share"] = 1.5;
  CHECK(parse_wb_error(s, "").find("/winged_body_aero/elevon_panel_share") != std::string::npos);
  s["elevon_panel_share"] = 0.0;
  CHECK(parse_wb_error(s, "").find("expected a number in (0, 1], got 0") != std::string::npos);
}

TEST_CASE("A missing data file names the JSON key and the file") {
  const std::string e = parse_wb_error(basic_only("no_such_table.csv"), scratch().path.string());
  CHECK(e.find("/winged_body_aero/tables/basic") != std::string::npos);
  CHECK(e.find("no_such_table.csv") != std::string::npos);
}

TEST_CASE("A missing column names the file and the columns it has") {
  const std::string f = scratch().write("no_alpha.csv", "mach,aoa_deg,CL,CD,Cm\n0.5,0,0,0.05,0\n");
  const std::string e = parse_wb_error(basic_only(f), "");
  CHECK(e.find("no_alpha.csv") != std::string::npos);
  CHECK(e.find("\"alpha_deg\" or \"alpha_rad\"") != std::string::npos);
  CHECK(e.find("aoa_deg") != std::string::npos);
}

TEST_CASE("A repeated grid point names the file and both lines") {
  const std::string f = scratch().write("repeat.csv", std::string(kGoodBasic) + "0.5,10,0.41,0.08,0.0\n");
  const std::string e = parse_wb_error(basic_only(f), "");
  CHECK(e.find("repeat.csv:7: grid point (mach 0.5, alpha_rad 0.1745329252)") != std::string::npos);
  CHECK(e.find("repeats line 4") != std::string::npos);
}

TEST_CASE("An incomplete grid names the file and a missing point") {
  const std::string f = scratch().write("hole.csv",
                                        "mach,alpha_deg,CL,CD,Cm\n"
                                        "0.5,0,0.0,0.05,0.01\n"
                                        "0.5,10,0.4,0.08,0.0\n"
                                        "2.0,0,0.0,0.10,0.02\n");
  const std::string e = parse_wb_error(basic_only(f), "");
  CHECK(e.find("hole.csv: CL is not on a full grid: 1 of 4 grid points have no row") != std::string::npos);
  CHECK(e.find("(mach 2, alpha_rad 0.1745329252)") != std::string::npos);
}

TEST_CASE("A field that is not a number names the file and the line") {
  const std::string f = scratch().write("text.csv", "mach,alpha_deg,CL,CD,Cm\n0.5,0,0.0,0.05,0.01\n0.5,ten,0,0,0\n");
  const std::string e = parse_wb_error(basic_only(f), "");
  CHECK(e.find("text.csv:3") != std::string::npos);
}

TEST_CASE("Data the model refuses (a side force at zero sideslip) fail at parse time with the path") {
  const std::string f = scratch().write("lateral.csv",
                                        "mach,alpha_deg,beta_deg,CY,Cn,Cl\n"
                                        "0.5,0,0,0.001,0,0\n0.5,0,5,-0.1,0.01,0\n"
                                        "2.0,0,0,0,0,0\n2.0,0,5,-0.1,0.01,0\n");
  nlohmann::json j = basic_only(scratch().write("good2.csv", kGoodBasic));
  j["tables"]["lateral_basic"] = f;
  j["tables"]["basic"] = "none";
  const std::string e = parse_wb_error(j, "");
  CHECK(e.find("/winged_body_aero/tables") != std::string::npos);
  CHECK(e.find("at beta 0") != std::string::npos);
}

TEST_CASE("The lift-off switch needs exactly one criterion") {
  const nlohmann::json base = {{"small_alpha_table", "aero/stack_small_alpha.csv"},
                               {"liftoff", {{"nodes_table", "aero/stack_liftoff_nodes.csv"}, {"switch", nlohmann::json::object()}}}};
  CHECK(parse_ascent_error(base, kWbrvDir).find("/ascent_aero/liftoff/switch: give exactly one of") !=
        std::string::npos);
  nlohmann::json both = base;
  both["liftoff"]["switch"] = {{"height_above_pad_m", 50.0}, {"time_since_liftoff_s", 3.0}};
  CHECK(parse_ascent_error(both, kWbrvDir).find("give exactly one of") != std::string::npos);
  nlohmann::json time = base;
  time["liftoff"]["switch"] = {{"time_since_liftoff_s", 3.0}};
  const ConfigNode node(time, "/ascent_aero");
  const AscentAeroConfig c = parse_ascent_aero(node, kWbrvDir);
  CHECK(c.liftoff.switch_criterion == LiftoffSwitchCriterion::kTimeSinceLiftoff);
  CHECK(c.liftoff.switch_value == 3.0);
}

TEST_CASE("A node with two stations or a fractional index names the file and the line") {
  const nlohmann::json small = {{"small_alpha_table", kWbrvDir + "/aero/stack_small_alpha.csv"}};
  auto with_nodes = [&](const std::string& file) {
    nlohmann::json j = small;
    j["liftoff"] = {{"nodes_table", file}, {"switch", {{"height_above_pad_m", 100.0}}}};
    return j;
  };
  const std::string two = scratch().write("two_x.csv",
                                          "node,x_m,alpha_total_deg,SC_N_m2,SC_S_m2,SC_A_m2\n"
                                          "0,-4,0,0,0,0.5\n0,-4.5,90,9,-6,0\n");
  const std::string e = parse_ascent_error(with_nodes(two), "");
  CHECK(e.find("/ascent_aero/liftoff/nodes_table") != std::string::npos);
  CHECK(e.find("two_x.csv:3: node 0 has x_m -4.5 but -4 on line 2") != std::string::npos);
  const std::string frac = scratch().write("frac.csv",
                                           "node,x_m,alpha_total_deg,SC_N_m2,SC_S_m2,SC_A_m2\n"
                                           "0.5,-4,0,0,0,0.5\n");
  CHECK(parse_ascent_error(with_nodes(frac), "").find("frac.csv:2: node must be an integer") != std::string::npos);
  const std::string load = scratch().write("load_at_zero.csv",
                                           "node,x_m,alpha_total_deg,SC_N_m2,SC_S_m2,SC_A_m2\n"
                                           "0,-4,0,0.2,0,0.5\n0,-4,90,9,-6,0\n");
  CHECK(parse_ascent_error(with_nodes(load), "").find("must be 0 at alpha_total 0") != std::string::npos);
}

}  // namespace rlvsim
