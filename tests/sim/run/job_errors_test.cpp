// Bad input and failed runs end loudly and keep what was computed.
// Truth: the contract of issue "Foundation" 7 and 9:
//  - every class of config error (unknown key, missing required key, wrong
//    type, value out of range, not one of the allowed words, a physically
//    impossible inertia) ends with exit code 2 and one line
//    "config error: <JSON path>: <what was expected>", and writes nothing;
//  - a model that produces NaN mid-run ends the run with exit code 1 and a
//    message naming the time and the signal, and the HDF5 file holds every
//    row written before it with status "failed: ...";
//  - an output file that cannot be created is reported before the run.

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "io/hdf5_reader.h"
#include "sim/run/job.h"

namespace {

nlohmann::json base_config() {
  std::ifstream in(std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_09.json");
  return nlohmann::json::parse(in);
}

struct Outcome {
  int exit_code;
  std::string log;
  bool file_written;
};

Outcome run(const nlohmann::json& config, const std::string& name) {
  const std::filesystem::path out = rlvsim::test::temp_dir() / (name + ".h5");
  std::filesystem::remove(out);
  rlvsim::JobOptions options;
  options.output_path = out.string();
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job(config, "", options, log);
  return {r.exit_code, log.str(), std::filesystem::exists(out)};
}

void expect_config_error(const nlohmann::json& config, const std::string& expected_line) {
  const Outcome o = run(config, "rlvsim_bad_config");
  INFO(o.log);
  CHECK(o.exit_code == 2);
  CHECK_FALSE(o.file_written);
  CHECK(o.log == expected_line + "\n");  // one line, exactly
}

}  // namespace

TEST_CASE("an unknown key names its path and the keys that are allowed") {
  auto c = base_config();
  c["vehicle"]["mas_kg"] = 3.0;
  const Outcome o = run(c, "rlvsim_bad_config");
  CHECK(o.exit_code == 2);
  CHECK(o.log.rfind("config error: /vehicle/mas_kg: unknown key", 0) == 0);
  CHECK(o.log.find("mass_kg") != std::string::npos);
  CHECK(std::count(o.log.begin(), o.log.end(), '\n') == 1);
}

TEST_CASE("a missing required key is named") {
  auto c = base_config();
  c["vehicle"].erase("mass_kg");
  const Outcome o = run(c, "rlvsim_bad_config");
  CHECK(o.exit_code == 2);
  CHECK(o.log.rfind("config error: /vehicle/mass_kg: missing required key", 0) == 0);
}

TEST_CASE("a wrong type is named with what was expected") {
  auto c = base_config();
  c["stop"]["time_s"] = "thirty";
  const Outcome o = run(c, "rlvsim_bad_config");
  CHECK(o.exit_code == 2);
  CHECK(o.log.rfind("config error: /stop/time_s: expected", 0) == 0);
  CHECK(o.log.find("thirty") != std::string::npos);
}

TEST_CASE("a negative mass is out of range") {
  auto c = base_config();
  c["vehicle"]["mass_kg"] = -3;
  expect_config_error(c, "config error: /vehicle/mass_kg: expected a positive number, got -3");
}

TEST_CASE("an integrator that does not exist is rejected with the allowed words") {
  auto c = base_config();
  c["solver"]["integrator"] = "leapfrog";
  const Outcome o = run(c, "rlvsim_bad_config");
  CHECK(o.exit_code == 2);
  CHECK(o.log.rfind("config error: /solver/integrator: expected one of", 0) == 0);
}

TEST_CASE("an inertia tensor that breaks the triangle inequality is rejected") {
  auto c = base_config();
  c["vehicle"]["inertia_kg_m2"] = {{"Ixx", 1.0}, {"Iyy", 1.0}, {"Izz", 5.0}};
  const Outcome o = run(c, "rlvsim_bad_config");
  CHECK(o.exit_code == 2);
  CHECK(o.log.rfind("config error: /vehicle/inertia_kg_m2: ", 0) == 0);
  CHECK(o.log.find("triangle inequality") != std::string::npos);
}

TEST_CASE("a tolerance out of range is rejected") {
  auto c = base_config();
  c["solver"]["rtol"] = 0.5;
  const Outcome o = run(c, "rlvsim_bad_config");
  CHECK(o.exit_code == 2);
  CHECK(o.log.rfind("config error: /solver/rtol: ", 0) == 0);
}

TEST_CASE("a model producing NaN mid-run fails with time and signal, keeping the rows before") {
  for (const char* integrator : {"bdf", "rk4"}) {
    SUBCASE(integrator) {
      auto c = base_config();
      c["solver"]["integrator"] = integrator;
      c["fault"] = {{"signal", "aero_force"}, {"time_s", 12.0}};
      const std::string name = std::string("rlvsim_nan_fault_") + integrator;
      const Outcome o = run(c, name);
      INFO(o.log);
      CHECK(o.exit_code == 1);
      CHECK(o.log.find("t = 12") != std::string::npos);
      CHECK(o.log.find("aero_force") != std::string::npos);
      REQUIRE(o.file_written);
      const rlvsim::TrajectoryReader reader((rlvsim::test::temp_dir() / (name + ".h5")).string());
      const auto status = reader.root_attribute_string("status");
      REQUIRE(status.has_value());
      CHECK(status->rfind("failed: ", 0) == 0);
      CHECK(status->find("aero_force") != std::string::npos);
      const auto time = reader.read("time");
      // Output every 0.1 s from 0: the rows up to 11.9 s or 12.0 s are kept.
      REQUIRE(time.size() >= 120);
      CHECK(time.back() < 12.0 + 1e-9);
      CHECK(time.back() > 11.8);
    }
  }
}

TEST_CASE("an output file in a folder that does not exist is reported before the run") {
  rlvsim::JobOptions options;
  options.output_path = "/nonexistent-folder-rlvsim/out.h5";
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job(base_config(), "", options, log);
  CHECK(r.exit_code == 1);
  CHECK(log.str().find("/nonexistent-folder-rlvsim/out.h5") != std::string::npos);
  CHECK(r.run.stats.steps == 0);  // nothing was integrated
}

// ---- Physically impossible configs (issue 7: rejected with a reason) ----------

TEST_CASE("an inertia tensor that is not positive definite is rejected with its principal moments") {
  auto c = base_config();
  c["vehicle"]["inertia_kg_m2"] = {{"Ixx", 1.0}, {"Iyy", 1.0}, {"Izz", 1.0}, {"Ixy", 2.0}};
  const Outcome o = run(c, "rlvsim_bad_config");
  INFO(o.log);
  CHECK(o.exit_code == 2);
  CHECK_FALSE(o.file_written);
  CHECK(o.log.rfind("config error: /vehicle/inertia_kg_m2: expected a positive definite inertia tensor", 0) == 0);
}

TEST_CASE("tolerances and steps out of range are rejected naming the key") {
  const std::vector<std::pair<nlohmann::json, std::string>> cases = {
      {{{"rtol", 1e-20}}, "/solver/rtol: expected a number in [1e-14, 0.01]"},
      {{{"rtol", -1e-8}}, "/solver/rtol: "},
      {{{"max_step_s", -1.0}}, "/solver/max_step_s: expected a non-negative number"},
      {{{"fixed_step_s", 0.0}}, "/solver/fixed_step_s: "},
      {{{"max_steps", 0}}, "/solver/max_steps: "},
      {{{"absolute_tolerance", {{"position_eci", 0.0}}}}, "/solver/absolute_tolerance/position_eci: "},
      {{{"absolute_tolerance", {{"velocity_eci", 1e9}}}}, "/solver/absolute_tolerance/velocity_eci: "},
  };
  for (const auto& entry : cases) {
    const nlohmann::json& solver = entry.first;  // not a structured binding: INFO captures it (clang 14)
    const std::string& expected = entry.second;
    auto c = base_config();
    for (const auto& [key, value] : solver.items()) c["solver"][key] = value;
    const Outcome o = run(c, "rlvsim_bad_config");
    INFO(solver.dump() << " -> " << o.log);
    CHECK(o.exit_code == 2);
    CHECK_FALSE(o.file_written);
    CHECK(o.log.rfind("config error: " + expected, 0) == 0);
  }
  auto c = base_config();
  c["output"]["interval_s"] = 0.0;
  const Outcome o = run(c, "rlvsim_bad_config");
  CHECK(o.exit_code == 2);
  CHECK(o.log.rfind("config error: /output/interval_s: ", 0) == 0);
}

TEST_CASE("a motor that burns past the end of the stack's mass table is rejected naming both files") {
  const std::string dir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";
  // The shipped stack table, cut after its row at 50 s: the motor burns to 91 s.
  std::ifstream in(dir + "/mass/stack_mass_properties.csv");
  std::string text, line;
  while (std::getline(in, line)) {
    text += line + "\n";
    if (line.rfind("50.00,", 0) == 0) break;
  }
  const std::filesystem::path short_table = rlvsim::test::temp_dir() / "stack_mass_to_50s.csv";
  std::ofstream(short_table) << text;
  std::ifstream mission_file(dir + "/mission_calm.json");
  auto c = nlohmann::json::parse(mission_file);
  c["mission"]["stack_mass"]["file"] = short_table.string();
  const std::filesystem::path out = rlvsim::test::temp_dir() / "rlvsim_burn_past_table.h5";
  rlvsim::JobOptions options;
  options.output_path = out.string();
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job(c, dir, options, log);
  INFO(log.str());
  CHECK(r.exit_code == 2);
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK(log.str().rfind("config error: /mission/stack_mass/file: " + short_table.string() + ":", 0) == 0);
  CHECK(log.str().find("ends at time_s = 50 s, but the motor burns until 91 s") != std::string::npos);
  CHECK(log.str().find("hs9_motor.csv:") != std::string::npos);
}
