// A config of a vehicle assembled from DAVE-ML models (sim/daveml) is a job
// like any other: run_job flies it with DavemlVehicleSystem, writes the run
// file with its status and the config as run, and applies the command-line
// overrides to its "sim" section.
//
// Truth: NESC case 11 (NASA/TM-2015-218675), the F-16 trimmed in subsonic
// level flight, as sim_04 and sim_05 give it in
// ../shared/validation/nesc/Atmos_11_TrimCheckSubsonicF16: at t = 180 s the
// run file's altitude must lie inside their interval widened by the 0.05 ft
// floor of tests/sim/daveml/nesc_f16_cases_test.cpp (which checks the same
// system integrated directly, at several times and on every state).

#include <doctest/doctest.h>

#include <set>
#include <cmath>
#include <sstream>
#include <string>

#include "io/config_reader.h"
#include "io/hdf5_reader.h"
#include "sim/reference/nesc_comparison.h"
#include "sim/run/job.h"
#include "tests/shared_data.h"
#include "tests/test_temp_dir.h"

namespace {

constexpr double kFoot_m = 0.3048;           // exact
constexpr double kAltitudeFloor_ft = 0.05;   // the F-16 case test's floor (its comment gives the reason)
const std::string kCase11 = std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_11_f16.json";
const std::string kCase11Data =
    std::string(RLVSIM_SHARED_DIR) + "/validation/nesc/Atmos_11_TrimCheckSubsonicF16/Atmos_11_sim_04.csv";

double value_at(const rlvsim::TrajectoryReader& reader, const std::string& signal, double t) {
  const auto time = reader.read("time");
  const auto values = reader.read(signal);
  std::size_t k = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (std::abs(time[i] - t) < std::abs(time[k] - t)) k = i;
  }
  REQUIRE(std::abs(time[k] - t) < 1e-9);
  return values[k];
}

}  // namespace

TEST_CASE("a DAVE-ML vehicle config is recognised by its daveml_vehicle section") {
  CHECK(rlvsim::is_daveml_vehicle_config(nlohmann::json{{"daveml_vehicle", nlohmann::json::object()}}));
  CHECK_FALSE(rlvsim::is_daveml_vehicle_config(nlohmann::json{{"vehicle", nlohmann::json::object()}}));
  CHECK_FALSE(rlvsim::is_daveml_vehicle_config(nlohmann::json::array()));
}

TEST_CASE("run_job flies NESC case 11 from its DAVE-ML config into the sim_04/sim_05 cluster") {
  RLVSIM_SKIP_WITHOUT_SHARED(kCase11Data);
  const std::string out = (rlvsim::test::temp_dir() / "daveml_case11.h5").string();
  rlvsim::JobOptions options;
  options.output_path = out;
  options.overrides.output_rate_hz = 2.0;  // an override of the "sim" section: rows every 0.5 s
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job_file(kCase11, options, log);
  INFO(log.str());
  REQUIRE(r.exit_code == 0);
  CHECK(r.status == "complete");

  const rlvsim::TrajectoryReader reader(out);
  CHECK(reader.root_attribute_string("status").value_or("") == "complete");
  CHECK(nlohmann::json::parse(reader.root_attribute_string("config").value_or("{}")).contains("daveml_vehicle"));
  // The override reached the sim section: rows at the 361 times of a 0.5 s
  // grid from 0 to 180 s (an event adds a row, perhaps at a grid time), and
  // no other row than those of the events.
  const auto time = reader.read("time");
  std::set<long> grid_times;
  for (const double t : time) {
    if (std::abs(t * 2.0 - std::round(t * 2.0)) < 1e-9) grid_times.insert(std::lround(t * 2.0));
  }
  CHECK(grid_times.size() == 361);
  CHECK(time.size() <= grid_times.size() + reader.events().size());
  CHECK(time.back() == doctest::Approx(180.0));

  const rlvsim::NescReference sim04(kCase11Data);
  std::string sim05_path = kCase11Data;
  sim05_path.replace(sim05_path.rfind("sim_04"), 6, "sim_05");
  const rlvsim::NescReference sim05(sim05_path);
  const double h04_ft = sim04.at("altitudeMsl_ft", 180.0);
  const double h05_ft = sim05.at("altitudeMsl_ft", 180.0);
  const double h_ft = value_at(reader, "altitude", 180.0) / kFoot_m;
  INFO("altitude at 180 s: ours " << h_ft << " ft, sim_04 " << h04_ft << ", sim_05 " << h05_ft);
  CHECK(h_ft >= std::min(h04_ft, h05_ft) - kAltitudeFloor_ft);
  CHECK(h_ft <= std::max(h04_ft, h05_ft) + kAltitudeFloor_ft);
}
