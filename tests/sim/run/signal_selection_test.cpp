// Output signal selection (sim/run/signal_selection.h) and the kinematic signal
// row of the mission (MissionSystem::kinematic_signal_row()).
//
// Truth, independent of the code under test: the full signal row of the same
// system at the same (t, y) in the same mode (MissionSystem::signal_row(), the
// evaluation every other test of the mission checks). A kinematic column must
// equal it bit for bit at every row of a whole mission, ascent to touch down,
// and every column not marked kinematic must come out NaN, so that a signal
// wrongly marked kinematic (one that needs the loads or the control laws)
// fails here.

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "io/hdf5_reader.h"
#include "sim/run/job.h"
#include "sim/mission/mission_system.h"
#include "sim/run/signal_selection.h"
#include "sim/config/sim_config.h"
#include "solvers/integrator.h"
#include "tests/test_temp_dir.h"

namespace rlvsim {
namespace {

const std::string kDataDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// At every output row and event: the kinematic row against the full row.
class KinematicCheck : public OutputSink {
 public:
  explicit KinematicCheck(const RecordableSystem& system)
      : system_(system), specs_(system.signal_specs()), kinematic_(system.kinematic_signals()) {
    for (const SignalSpec& s : specs_) width_ += s.columns;
    full_.resize(width_);
    kin_.resize(width_);
  }
  void on_output(double t, std::span<const double> y) override { check(t, y); }
  void on_event(const std::string& name, double t, std::span<const double> y) override {
    events.insert(name);
    check(t, y);
  }

  std::size_t rows = 0, mismatches = 0, not_nan = 0;
  std::string first_problem;
  std::set<std::string> events;

 private:
  void check(double t, std::span<const double> y) {
    system_.signal_row(t, y, full_);
    system_.kinematic_signal_row(t, y, kin_);
    ++rows;
    std::size_t offset = 0;
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      for (std::size_t c = 0; c < specs_[i].columns; ++c) {
        const double a = full_[offset + c], b = kin_[offset + c];
        if (kinematic_[i] && !same_bits(a, b)) {
          if (mismatches++ == 0) first_problem = specs_[i].name + " at t = " + std::to_string(t);
        }
        if (!kinematic_[i] && !std::isnan(b)) {
          if (not_nan++ == 0 && first_problem.empty()) first_problem = specs_[i].name + " not NaN";
        }
      }
      offset += specs_[i].columns;
    }
  }
  const RecordableSystem& system_;
  std::vector<SignalSpec> specs_;
  std::vector<bool> kinematic_;
  std::size_t width_ = 0;
  std::vector<double> full_, kin_;
};

}  // namespace

TEST_CASE("the mission's kinematic signal row equals the full row in every kinematic column, lift-off to touch down") {
  nlohmann::json config = read_json_file(kDataDir + "/mission.json");
  config["output"]["interval_s"] = 1.0;
  const SimConfig sim = parse_config(config, kDataDir);
  std::unique_ptr<RecordableSystem> system = make_system(sim);
  std::vector<double> y = system->initial_state();
  KinematicCheck sink(*system);
  const RunResult r = make_integrator(sim.solver)->integrate(*system, 0.0, y, sim.stop.time_s, sink);
  REQUIRE(r.success);
  CHECK(sink.events.count("separation") == 1);  // both the stack and the winged body were checked
  CHECK(sink.events.count("touchdown") == 1);
  CHECK(sink.rows > 1000);
  INFO(sink.first_problem);
  CHECK(sink.mismatches == 0);
  CHECK(sink.not_nan == 0);
  // What rlvsim report, plot and compare read is kinematic (sim/run/signal_selection.h).
  const std::vector<SignalSpec> specs = system->signal_specs();
  const std::vector<bool> kinematic = system->kinematic_signals();
  REQUIRE(kinematic.size() == specs.size());
  std::set<std::string> kinematic_names, other_names;
  for (std::size_t i = 0; i < specs.size(); ++i) (kinematic[i] ? kinematic_names : other_names).insert(specs[i].name);
  for (const char* name : {"time", "altitude", "mach", "alpha", "beta", "dynamic_pressure", "q_alpha", "heat_flux",
                           "downrange", "crossrange", "velocity_ned", "flight_path_angle", "phase",
                           "deflection_body_flap", "saturated_body_flap", "booster_latitude", "booster_downrange"}) {
    CAPTURE(name);
    CHECK(kinematic_names.count(name) == 1);
  }
  for (const char* name : {"aero_force_body", "thrust", "command_body_flap", "alpha_command", "moment_demand_body",
                           "g_load_normal", "omega_body_sensed"}) {
    CAPTURE(name);
    CHECK(other_names.count(name) == 1);
  }
}

TEST_CASE("signal selections: all, kinematic, names; errors name /output/signals") {
  const SimConfig sim = load_config_file(kDataDir + "/mission.json");
  std::unique_ptr<RecordableSystem> system = make_system(sim);
  const std::vector<SignalSpec> specs = system->signal_specs();
  std::size_t width = 0;
  for (const SignalSpec& s : specs) width += s.columns;

  const SignalSelection all = select_signals(*system, {});
  CHECK(all.specs.size() == specs.size());
  CHECK(all.width() == width);
  CHECK(all.columns.empty());
  CHECK_FALSE(all.kinematic_only);

  const SignalSelection kin = select_signals(*system, {"kinematic"});
  CHECK(kin.kinematic_only);
  CHECK(kin.specs.size() < specs.size());
  CHECK(kin.specs.front().name == "time");

  // Names: in the system's row order whatever the order given, time added.
  const SignalSelection some = select_signals(*system, {"mach", "velocity_ned"});
  REQUIRE(some.specs.size() == 3);
  CHECK(some.specs[0].name == "time");
  CHECK(some.specs[1].name == "velocity_ned");
  CHECK(some.specs[2].name == "mach");
  CHECK(some.width() == 5);
  CHECK(some.kinematic_only);
  CHECK_FALSE(select_signals(*system, {"mach", "thrust"}).kinematic_only);

  // The selected columns are those of the full row.
  std::vector<double> y = system->initial_state();
  std::vector<double> full(width), scratch(width), row(some.width());
  system->signal_row(0.0, y, full);
  some.evaluate(*system, 0.0, y, scratch, row);
  std::size_t offset = 0, mach = 0, v_ned = 0;
  for (const SignalSpec& s : specs) {
    if (s.name == "mach") mach = offset;
    if (s.name == "velocity_ned") v_ned = offset;
    offset += s.columns;
  }
  CHECK(same_bits(row[0], full[0]));
  for (int k = 0; k < 3; ++k) CHECK(same_bits(row[1 + k], full[v_ned + k]));
  CHECK(same_bits(row[4], full[mach]));

  const auto message = [&](const std::vector<std::string>& names) {
    try {
      select_signals(*system, names);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(message({"mach", "nonsense"}).find("/output/signals/1: no signal named \"nonsense\"") != std::string::npos);
  CHECK(message({"mach", "mach"}).find("/output/signals/1: \"mach\" is listed twice") != std::string::npos);
  CHECK(message({"mach", "kinematic"}).find("/output/signals/1: \"kinematic\" stands alone") != std::string::npos);
}

TEST_CASE("a run with /output/signals kinematic writes those signals, equal to a full run's, and a bad value names its path") {
  const std::filesystem::path dir = test::temp_dir();
  nlohmann::json config = read_json_file(kDataDir + "/mission.json");
  config["stop"]["time_s"] = 60.0;  // ascent only: a short run
  config["output"]["interval_s"] = 0.5;
  JobOptions options;
  options.output_thread = true;
  options.output_path = (dir / "selection_all.h5").string();
  std::ostringstream log;
  REQUIRE(run_job(config, kDataDir, options, log).exit_code == 0);
  config["output"]["signals"] = "kinematic";
  options.output_path = (dir / "selection_kinematic.h5").string();
  REQUIRE(run_job(config, kDataDir, options, log).exit_code == 0);

  const TrajectoryReader all((dir / "selection_all.h5").string());
  const TrajectoryReader kin((dir / "selection_kinematic.h5").string());
  const std::vector<std::string> all_names = all.signal_names(), kin_names = kin.signal_names();
  const std::set<std::string> kin_set(kin_names.begin(), kin_names.end());
  CHECK(kin_set.count("aero_force_body") == 0);
  CHECK(kin_set.count("command_fin_1") == 0);
  CHECK(kin_set.count("altitude") == 1);
  CHECK(kin_set.count("deflection_fin_1") == 1);
  CHECK(kin_names.size() < all_names.size());
  REQUIRE(kin.rows() == all.rows());
  CHECK(kin.rows() > 100);
  for (const std::string& name : kin_names) {
    CAPTURE(name);
    const std::vector<double> a = all.read(name), k = kin.read(name);
    REQUIRE(a.size() == k.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differ += same_bits(a[i], k[i]) ? 0 : 1;
    CHECK(differ == 0);
  }

  config["output"]["signals"] = 3;
  std::ostringstream bad;
  CHECK(run_job(config, kDataDir, options, bad).exit_code == 2);
  CHECK(bad.str().find("/output/signals") != std::string::npos);
  config["output"]["signals"] = nlohmann::json::array({"altitude", "no_such_signal"});
  std::ostringstream unknown;
  CHECK(run_job(config, kDataDir, options, unknown).exit_code == 2);
  CHECK(unknown.str().find("/output/signals/1: no signal named \"no_such_signal\"") != std::string::npos);
}

}  // namespace rlvsim
