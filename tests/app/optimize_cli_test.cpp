// `rlvsim optimize` and `rlvsim run --dynamics/--steering` end to end: the
// files the README promises (STEERING.json with its record, STEERING.csv, the
// point-mass reference HDF5), and the exit codes of the contract (0 success,
// 1 the limits not met or a failed run, 2 bad config or arguments).
#include <doctest/doctest.h>

#include "tests/app/cli_shell.h"
#include "tests/test_temp_dir.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/hdf5_reader.h"

namespace {

using Result = rlvsim::test::ShellResult;

Result sh(const std::string& args) { return rlvsim::test::shell(std::string(RLVSIM_BINARY) + " " + args); }

const std::filesystem::path kTmp = rlvsim::test::temp_dir();
const std::string kMission = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/mission.json";

}  // namespace

TEST_CASE("optimize writes the steering JSON and CSV and the point-mass reference, which run --steering reads") {
  const std::string json = (kTmp / "steer.json").string();
  const std::string ref = (kTmp / "steer_ref.h5").string();
  // Two flights from the shipped (already optimised) steering: a smoke run of
  // the whole command, not a convergence test (tests/sim/reference/ascent_optimizer_test.cpp).
  const Result r = sh("optimize " + kMission + " -o " + json + " --reference " + ref + " --max-evaluations 2");
  INFO(r.output);
  CHECK((r.exit_code == 0 || r.exit_code == 1));  // 1: limits not met after two flights
  REQUIRE(std::filesystem::exists(json));
  REQUIRE(std::filesystem::exists((kTmp / "steer.csv").string()));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j.at("steering_file") == "steer.csv");
  CHECK(j.at("optimization").at("evaluations") == 2);
  CHECK(j.at("optimization").at("algorithm") == "NLopt LN_COBYLA");
  const rlvsim::TrajectoryReader reader(ref);
  CHECK(reader.root_attribute_string("dynamics").value_or("") == "point_mass");
  CHECK(reader.root_attribute_string("ascent_steering_override").value_or("") == json);

  // The 6-DOF mission reads the written steering (run only to 30 s: the file is read and flown).
  nlohmann::json config = nlohmann::json::parse(std::ifstream(kMission));
  config["stop"]["time_s"] = 30.0;
  // Written into the temp folder, so every file name it holds is made absolute.
  const std::filesystem::path dir = std::filesystem::path(kMission).parent_path();
  const std::function<void(nlohmann::json&)> absolute = [&](nlohmann::json& v) {
    if (v.is_string() && std::filesystem::exists(dir / v.get<std::string>())) {
      v = (dir / v.get<std::string>()).string();
    } else if (v.is_object() || v.is_array()) {
      for (auto& child : v) absolute(child);
    }
  };
  absolute(config);
  const std::string short_config = (kTmp / "mission_30s.json").string();
  std::ofstream(short_config) << config.dump();
  const Result run = sh("run " + short_config + " --steering " + json + " -o " + (kTmp / "six.h5").string());
  INFO(run.output);
  CHECK(run.exit_code == 0);
}

TEST_CASE("optimize and run --dynamics reject bad input with exit code 2 and a one-line reason") {
  const Result bad_dyn = sh("run " + kMission + " --dynamics two_dof -o " + (kTmp / "x.h5").string());
  CHECK(bad_dyn.exit_code == 2);
  const Result no_file = sh("run " + kMission + " --steering /nonexistent/steer.json -o " + (kTmp / "y.h5").string());
  CHECK(no_file.exit_code == 2);
  CHECK(no_file.output.find("--steering") != std::string::npos);
  const Result nesc = sh("optimize " + std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_09.json -o " +
                         (kTmp / "z.json").string());
  CHECK(nesc.exit_code == 2);
  CHECK(nesc.output.find("/mission") != std::string::npos);
}
