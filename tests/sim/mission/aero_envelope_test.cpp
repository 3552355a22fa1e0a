// The loss-of-control end of a run (MissionSystem::kAeroEnvelopeExit): when
// the winged body's angle of attack or sideslip leaves the range its
// aerodynamic tables cover, the loads are edge values, not data, and the run
// ends there as failed, naming the angle, the limit, the time and the phase.
//
// Truth, independent of the code under test:
//  - the shipped tables' attitude range is read from their CSV files: every
//    wb_*.csv with an alpha_deg column spans -10 to 50 deg (the Shuttle
//    data's range, config/wbrv/aero/README.md), and wb_lateral_basic.csv's
//    beta_deg column 0 to 10 deg;
//  - a nose-down pitching-moment offset the pitch surfaces cannot trim
//    (Cm offset -0.006; the Monte Carlo campaigns of 2026-12 found the threshold
//    at about -0.0045) makes the vehicle pitch down through alpha = -10 deg
//    after the RCS-to-surface handover; the nominal flight never leaves the
//    range (alpha 6.4 to 30.4 deg after separation).

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "sim/run/job.h"
#include "sim/mission/mission_system.h"
#include "sim/config/sim_config.h"
#include "solvers/integrator.h"
#include "tests/shipped_winged_body.h"

namespace rlvsim {
namespace {

const std::string kDataDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";
constexpr double kRad_per_deg = std::numbers::pi / 180.0;

/// The distinct values of a CSV column (comment lines start with '#').
std::set<double> column_values(const std::string& path, const std::string& column) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot read " << path);
  std::string line;
  std::size_t index = std::string::npos;
  std::set<double> values;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream cells(line);
    std::string cell;
    std::size_t k = 0;
    if (index == std::string::npos) {
      while (std::getline(cells, cell, ',')) {
        if (cell == column) index = k;
        ++k;
      }
      REQUIRE_MESSAGE(index != std::string::npos, path << " has no column " << column);
      continue;
    }
    while (std::getline(cells, cell, ',')) {
      if (k++ == index) values.insert(std::stod(cell));
    }
  }
  return values;
}

class EventRecorder : public OutputSink {
 public:
  void on_output(double t, std::span<const double>) override { last_row_t = t; }
  void on_event(const std::string& name, double t, std::span<const double>) override {
    names.push_back(name);
    times.push_back(t);
  }
  std::vector<std::string> names;
  std::vector<double> times;
  double last_row_t = -1.0;
};

}  // namespace

TEST_CASE("the winged body's attitude envelope is the range its table files cover") {
  const WingedBodyAero aero = test::shipped_winged_body_aero();
  const WingedBodyAeroEnvelope& e = aero.envelope();
  const std::set<double> alpha = column_values(test::kShippedAeroDir + "/wb_basic.csv", "alpha_deg");
  const std::set<double> beta = column_values(test::kShippedAeroDir + "/wb_lateral_basic.csv", "beta_deg");
  for (const char* file : {"wb_elevon.csv", "wb_bodyflap.csv", "wb_lateral_basic.csv", "wb_rudder.csv",
                           "wb_pitch_damping.csv"}) {
    CAPTURE(file);
    const std::set<double> a = column_values(test::kShippedAeroDir + "/" + file, "alpha_deg");
    CHECK(*a.begin() == *alpha.begin());  // the shipped files share the alpha range
    CHECK(*a.rbegin() == *alpha.rbegin());
  }
  // The tables hold radians converted from these degrees: equal to rounding.
  CHECK(e.alpha_min_rad == doctest::Approx(*alpha.begin() * kRad_per_deg).epsilon(1e-15));
  CHECK(e.alpha_max_rad == doctest::Approx(*alpha.rbegin() * kRad_per_deg).epsilon(1e-15));
  CHECK(e.beta_max_rad == doctest::Approx(*beta.rbegin() * kRad_per_deg).epsilon(1e-15));
  CHECK(*alpha.begin() == -10.0);  // the README's statement of the Shuttle data's range
  CHECK(*alpha.rbegin() == 50.0);
}

TEST_CASE("an untrimmable nose-down Cm offset ends the 6-DOF mission as a loss of control at alpha = -10 deg") {
  nlohmann::json config = read_json_file(kDataDir + "/mission.json");
  config["mission"]["winged_body_aero"]["uncertainty"]["Cm"]["offset"] = -0.006;
  const SimConfig sim = parse_config(config, kDataDir);
  std::unique_ptr<RecordableSystem> system = make_system(sim);
  std::vector<double> y = system->initial_state();
  EventRecorder sink;
  const RunResult r = make_integrator(sim.solver)->integrate(*system, 0.0, y, sim.stop.time_s, sink);
  INFO(r.message);
  CHECK_FALSE(r.success);
  REQUIRE(!sink.names.empty());
  CHECK(sink.names.back() == "aero_envelope_exit");
  CHECK(r.t_end == sink.times.back());
  CHECK(sink.last_row_t == r.t_end);  // the partial output ends at the exit
  const auto handover = std::find(sink.names.begin(), sink.names.end(), "aero_handover");
  REQUIRE(handover != sink.names.end());
  CHECK(r.t_end > sink.times[static_cast<std::size_t>(handover - sink.names.begin())]);
  // CVODE locates the root to ~1e-10 s; alpha changes by well under 1e-3 deg in that time.
  CHECK(r.message.find("phase aero_descent: loss of control: alpha = -10.000 deg fell below the tables' "
                       "-10.000 deg") != std::string::npos);
  CHECK(r.message.starts_with("t = "));
}

}  // namespace rlvsim
