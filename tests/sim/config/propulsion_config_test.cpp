// Validates parse_solid_motor and parse_mass_properties (sim/config/propulsion_config.h).
//
// Truth: the example JSON snippets of config/wbrv/booster/README.md and
// config/wbrv/mass/README.md, which must parse and give the values of the
// shipped CSV rows (read by eye: hs9_motor.csv row t = 0.00 has
// thrust_vac_N 214011.3; stack_mass_properties.csv row t = 0.00 has mass_kg
// 12750.000000); and, for every class of bad input, the error message, which
// must name the JSON path and, for data files, the file and the line.
// No tolerances: every value compared is read back unchanged.

#include "sim/config/propulsion_config.h"

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <filesystem>
#include <fstream>
#include <string>

#include "io/config_reader.h"

namespace rlvsim {
namespace {

const std::string kWbrvDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

// As in config/wbrv/booster/README.md (paths relative to config/wbrv).
const char* kMotorJson = R"({
  "file": "booster/hs9_motor.csv",
  "nozzle_exit_area_m2": 0.2509,
  "nozzle_exit_body_m": [-15.5, 0.0, 0.0],
  "mounting_misalignment_rad": [0.0, 0.0],
  "cant_rad": 0.0,
  "thrust_misalignment_rad": [0.0, 0.0]
})";
// As in config/wbrv/mass/README.md.
const char* kStackJson = R"({ "file": "mass/stack_mass_properties.csv", "key": "time", "edge": "clamp" })";

std::string write_temp_file(const std::string& name, const std::string& text) {
  const auto path = rlvsim::test::temp_dir() / ("rlvsim_propulsion_config_test_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// The message of whatever parsing `text` with `parse` throws.
template <class Parse>
std::string error_of(Parse&& parse, const std::string& text, const std::string& base = kWbrvDir) {
  try {
    const nlohmann::json j = parse_json_text(text, "test.json");
    parse(ConfigNode(j, "/vehicle/part"), base);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

const auto kMotor = [](const ConfigNode& n, const std::string& b) { return parse_solid_motor(n, b); };
const auto kMass = [](const ConfigNode& n, const std::string& b) { return parse_mass_properties(n, b); };

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The shipped motor CSV with one data line replaced.
std::string motor_csv_with(std::size_t data_row, const std::string& line) {
  std::ifstream in(kWbrvDir + "/booster/hs9_motor.csv");
  std::string text, l;
  std::size_t row = 0;
  bool header_seen = false;
  while (std::getline(in, l)) {
    if (!l.empty() && l[0] != '#' && header_seen) {
      if (row++ == data_row) l = line;
    } else if (!l.empty() && l[0] != '#') {
      header_seen = true;
    }
    text += l + "\n";
  }
  return text;
}

}  // namespace

TEST_CASE("the README snippets parse into the shipped motor and mass tables") {
  const nlohmann::json motor_json = parse_json_text(kMotorJson, "README snippet");
  const SolidMotorParameters m = parse_solid_motor(ConfigNode(motor_json, "/vehicle/motor"), kWbrvDir);
  CHECK(m.nozzle_exit_area_m2 == 0.2509);
  CHECK(m.nozzle_exit_body_m.x() == -15.5);
  CHECK(m.table.thrust_vac_N.front() == 214011.3);
  CHECK(m.table.burn_time_s.back() == 91.0);
  CHECK(m.table.source == kWbrvDir + "/booster/hs9_motor.csv");
  CHECK(SolidMotor(m).initial_propellant_mass_kg() == 9000.0);

  const nlohmann::json mass_json = parse_json_text(kStackJson, "README snippet");
  const MassPropertiesParameters s = parse_mass_properties(ConfigNode(mass_json, "/vehicle/stack"), kWbrvDir);
  CHECK(s.key == MassPropertiesKey::kTime);
  CHECK(s.edge == EdgePolicy::kClamp);
  CHECK(MassProperties(s).evaluate(0.0, 0.0).mass_kg == 12750.0);

  const nlohmann::json wb_json =
      parse_json_text(R"({ "file": "mass/winged_body_mass_properties.csv" })", "README snippet");
  const MassPropertiesParameters w = parse_mass_properties(ConfigNode(wb_json, "/vehicle/wb"), kWbrvDir);
  CHECK(MassProperties(w).evaluate(500.0, 0.0).mass_kg == 1750.0);
}

TEST_CASE("an unknown, missing or out-of-range motor key names its JSON path") {
  CHECK(contains(error_of(kMotor, R"({"file": "booster/hs9_motor.csv", "nozzle_exit_area_m2": 0.25,
      "nozzle_exit_body_m": [-15.5, 0, 0], "cant_deg": 1})"),
                 "/vehicle/part/cant_deg: unknown key"));
  CHECK(contains(error_of(kMotor, R"({"file": "booster/hs9_motor.csv", "nozzle_exit_body_m": [-15.5, 0, 0]})"),
                 "/vehicle/part/nozzle_exit_area_m2"));
  CHECK(contains(error_of(kMotor, R"({"file": "booster/hs9_motor.csv", "nozzle_exit_area_m2": 0.25,
      "nozzle_exit_body_m": [-15.5, 0, 0], "cant_rad": 1.0})"),
                 "/vehicle/part/cant_rad"));
  CHECK(contains(error_of(kMotor, R"({"file": "booster/hs9_motor.csv", "nozzle_exit_area_m2": 0.25,
      "nozzle_exit_body_m": [-15.5, 0, 0], "mounting_misalignment_rad": [0.0, 0.5]})"),
                 "/vehicle/part/mounting_misalignment_rad/1: expected a small angle"));
  CHECK(contains(error_of(kMotor, R"({"file": "booster/hs9_motor.csv", "nozzle_exit_area_m2": 0.25,
      "nozzle_exit_body_m": [-15.5, 0, 0], "thrust_misalignment_rad": [0.0]})"),
                 "/vehicle/part/thrust_misalignment_rad"));
  CHECK(contains(error_of(kMotor, R"({"file": "", "nozzle_exit_area_m2": 0.25, "nozzle_exit_body_m": [0, 0, 0]})"),
                 "/vehicle/part/file: expected a file name"));
}

TEST_CASE("a missing or malformed motor file is named with the JSON path, the file and the line") {
  const std::string missing = error_of(kMotor, R"({"file": "booster/no_such_motor.csv", "nozzle_exit_area_m2": 0.25,
      "nozzle_exit_body_m": [-15.5, 0, 0]})");
  CHECK(contains(missing, "/vehicle/part/file"));
  CHECK(contains(missing, kWbrvDir + "/booster/no_such_motor.csv"));

  // Data row 2 (file line 17) with a field that is not a number.
  const std::string bad = write_temp_file("bad_motor.csv", motor_csv_with(2, "1.00,214011.3,83.293795,oops,1,1"));
  const std::string what = error_of(kMotor, R"({"file": ")" + bad + R"(", "nozzle_exit_area_m2": 0.25,
      "nozzle_exit_body_m": [-15.5, 0, 0]})");
  CHECK(contains(what, "/vehicle/part/file"));
  CHECK(contains(what, bad + ":17:"));
  std::filesystem::remove(bad);
}

TEST_CASE("a motor file whose masses disagree with its flows is named with the file and the line") {
  // Data row 1 (file line 16): propellant mass 1 kg too high.
  const std::string path = write_temp_file(
      "inconsistent_motor.csv", motor_csv_with(1, "0.50,214011.3,83.293795,0.41646897,8959.353103,44.79176551"));
  const std::string what = error_of(kMotor, R"({"file": ")" + path + R"(", "nozzle_exit_area_m2": 0.25,
      "nozzle_exit_body_m": [-15.5, 0, 0]})");
  CHECK(contains(what, "/vehicle/part/file"));
  CHECK(contains(what, path + ":16: propellant_mass_kg"));
  std::filesystem::remove(path);
}

TEST_CASE("bad mass-properties keys and rows are named with the JSON path, the file and the line") {
  CHECK(contains(error_of(kMass, R"({"file": "mass/stack_mass_properties.csv", "key": "altitude"})"),
                 "/vehicle/part/key: expected one of time, mass"));
  CHECK(contains(error_of(kMass, R"({"file": "mass/stack_mass_properties.csv", "edge": "extrapolate"})"),
                 "/vehicle/part/edge"));
  CHECK(contains(error_of(kMass, R"({"file": "mass/stack_mass_properties.csv", "smoothing": "linear"})"),
                 "/vehicle/part/smoothing: unknown key"));
  CHECK(contains(error_of(kMass, R"({"file": "mass/stack_mass_properties.csv", "interpolation": "spline"})"),
                 "/vehicle/part/interpolation: expected one of linear, cubic"));
  CHECK(contains(error_of(kMass, R"({"key": "time"})"), "/vehicle/part/file"));

  const std::string header =
      "# test table\n"
      "time_s,mass_kg,x_cg_m,y_cg_m,z_cg_m,Ixx_kg_m2,Iyy_kg_m2,Izz_kg_m2,Ixy_kg_m2,Ixz_kg_m2,Iyz_kg_m2\n"
      "0,100,-1,0,0,10,20,25,0,0,0\n";
  // Line 4: the triangle inequality fails (50 > 10 + 20).
  const std::string bad_inertia = write_temp_file("bad_inertia.csv", header + "1,90,-1,0,0,10,20,50,0,0,0\n");
  const std::string what = error_of(kMass, R"({"file": ")" + bad_inertia + R"("})");
  CHECK(contains(what, "/vehicle/part/file"));
  CHECK(contains(what, bad_inertia + ":4: principal moments"));
  std::filesystem::remove(bad_inertia);
  // Line 4: a missing column.
  const std::string short_row = write_temp_file("short_row.csv", header + "1,90,-1,0,0,10,20,25,0,0\n");
  CHECK(contains(error_of(kMass, R"({"file": ")" + short_row + R"("})"), short_row + ":4:"));
  std::filesystem::remove(short_row);
  // Mass key with a mass that does not change monotonically (line 5).
  const std::string flat_mass =
      write_temp_file("flat_mass.csv", header + "1,90,-1,0,0,10,20,25,0,0,0\n2,95,-1,0,0,10,20,25,0,0,0\n");
  CHECK(contains(error_of(kMass, R"({"file": ")" + flat_mass + R"(", "key": "mass"})"), flat_mass + ":5:"));
  std::filesystem::remove(flat_mass);
}

}  // namespace rlvsim
