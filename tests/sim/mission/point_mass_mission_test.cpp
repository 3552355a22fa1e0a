// The point-mass (3-DOF) mode of the WBRV mission (sim/mission/point_mass_mission.h)
// and the point-mass reference it gives (issue "point-mass reference" 1 and 4):
//   - it flies the default mission to touch down through the same events;
//   - it writes the 6-DOF layout without the signals that need rotational
//     dynamics (absent, not zero), plus the trim deflections;
//   - the trim cancels the moment about the CM wherever no plant saturates
//     and the aero data cover the deflection;
//   - in calm air the 6-DOF ascent follows it within 2 % in altitude up to
//     separation, and burns out within 0.5 s of it (the acceptance).
// Its cost against the 6-DOF run (the issue asks for at most a fifth) is a
// timing, not a test: bench/bench_mission prints the ratio.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "io/hdf5_reader.h"
#include "sim/run/job.h"
#include "sim/config/sim_config.h"
#include "tests/test_temp_dir.h"

namespace {

struct Run {
  std::string h5;
  std::map<std::string, double> first_event;
};

Run run(const std::string& config_name, const std::string& dynamics) {
  Run r;
  r.h5 = (rlvsim::test::temp_dir() / ("pm_" + config_name + "_" + dynamics + ".h5")).string();
  rlvsim::JobOptions options;
  options.output_path = r.h5;
  options.overrides.dynamics = dynamics;
  std::ostringstream log;
  const rlvsim::JobResult j =
      rlvsim::run_job_file(std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/" + config_name, options, log);
  INFO(log.str());
  REQUIRE(j.exit_code == 0);
  REQUIRE(j.run.stopped_by_event);
  const rlvsim::TrajectoryReader reader(r.h5);
  for (const auto& e : reader.events()) r.first_event.emplace(e.name, e.time);
  return r;
}

/// Linear interpolation of a signal column at time t.
double interpolate(const std::vector<double>& time, const std::vector<double>& v, double t) {
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  if (it == time.begin()) return v.front();
  if (it == time.end()) return v.back();
  const std::size_t i = static_cast<std::size_t>(it - time.begin());
  const double w = (t - time[i - 1]) / (time[i] - time[i - 1]);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

}  // namespace

TEST_CASE("point mass: the default mission flies to touch down with the 6-DOF events and layout") {
  const Run pm = run("mission.json", "point_mass");
  const auto& ev = pm.first_event;
  for (const char* name : {"liftoff", "end_of_vertical_rise", "burnout", "separation", "apogee", "aero_handover",
                           "mach_3", "mach_1_2", "touchdown"}) {
    INFO(name);
    CHECK(ev.count(name) == 1);
  }
  CHECK(ev.at("burnout") < ev.at("separation"));
  CHECK(ev.at("separation") < ev.at("apogee"));
  CHECK(ev.at("apogee") < ev.at("touchdown"));

  const rlvsim::TrajectoryReader r(pm.h5);
  CHECK(r.root_attribute_string("dynamics").value_or("") == "point_mass");
  const auto names = r.signal_names();
  const auto has = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  for (const char* present : {"time", "position_eci", "altitude", "velocity_ned", "mach", "alpha", "downrange",
                              "flight_path_angle", "q_alpha", "heat_flux", "thrust", "trim_body_flap"}) {
    INFO(present);
    CHECK(has(present));
  }
  for (const char* absent : {"omega_body", "aero_moment_body", "omega_body_sensed", "deflection_fin_1",
                             "deflection_body_flap", "command_body_flap", "saturated_body_flap"}) {
    INFO(absent);
    CHECK_FALSE(has(absent));
  }

  // In the descent the attitude is the guidance command: alpha = alpha_command
  // (beta = 0 by construction), to the round-off of the frame products.
  const auto time = r.read("time");
  const auto alpha = r.read("alpha");
  const auto alpha_cmd = r.read("alpha_command");
  const auto beta = r.read("beta");
  const auto phase = r.read("phase");
  const auto residual = r.read("trim_residual_moment_body");
  const auto flap = r.read("trim_body_flap");
  const auto q = r.read("dynamic_pressure");
  double worst_alpha = 0.0, worst_beta = 0.0;
  std::vector<double> residual_cm;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (phase[i] != 5.0) continue;  // MissionPhase::kAeroDescent (sim/mission/mission_phases.h)
    worst_alpha = std::max(worst_alpha, std::abs(alpha[i] - alpha_cmd[i]));
    worst_beta = std::max(worst_beta, std::abs(beta[i]));
    // The pitch trim where the body flap is inside both its travel (20 deg,
    // config/wbrv/actuators.json) and its aero data (-11.7 to +22.5 deg,
    // config/wbrv/aero/wb_bodyflap.csv: beyond -11.7 deg the table holds its
    // end value, so more flap gives no more moment and the trim saturates),
    // relative to q S c (S = 7.6 m^2, c = 2.1 m, config/wbrv/aero/README.md).
    constexpr double kDeg = 0.017453292519943295;
    if (flap[i] > -11.7 * kDeg + 1e-4 && flap[i] < 20.0 * kDeg - 1e-4 && q[i] > 2000.0) {
      residual_cm.push_back(std::abs(residual[3 * i + 1]) / (q[i] * 7.6 * 2.1));
    }
  }
  CHECK(worst_alpha < 1e-9);
  CHECK(worst_beta < 1e-9);
  // The secant trim is exact to round-off where the tables are linear; the
  // few rows that straddle the flap data's -11.7 deg edge (where the flap's
  // slope drops to zero) keep a residual. Bounds: the 99th percentile below
  // Cm 1e-6 (the tables give Cm to 1e-4 at best), and at most 0.5 % of the
  // rows above 1e-4.
  REQUIRE(residual_cm.size() > 1000);
  std::sort(residual_cm.begin(), residual_cm.end());
  const double p99 = residual_cm[residual_cm.size() * 99 / 100];
  const auto above = std::count_if(residual_cm.begin(), residual_cm.end(), [](double r) { return r > 1e-4; });
  CHECK(p99 < 1e-6);
  CHECK(static_cast<double>(above) <= 0.005 * static_cast<double>(residual_cm.size()));
  const double worst_residual = residual_cm.back();
  MESSAGE("point mass: touch down at " << ev.at("touchdown") << " s; trim residual Cm: 99th percentile " << p99
                                         << ", worst " << worst_residual << ", " << above << " of " << residual_cm.size()
                                         << " rows above 1e-4");
}

TEST_CASE("point mass: in calm air the 6-DOF ascent follows the point-mass reference") {
  const Run six = run("mission_calm.json", "six_dof");
  const Run pm = run("mission_calm.json", "point_mass");

  // Burn-out within 0.5 s (issue acceptance).
  CHECK(std::abs(six.first_event.at("burnout") - pm.first_event.at("burnout")) < 0.5);

  // Altitude within 2 % up to separation (issue acceptance). Below 1 km the
  // 2 % is under 20 m, comparable with the 6-DOF lift-off transient, so there
  // the bound is 20 m.
  const rlvsim::TrajectoryReader a(six.h5), b(pm.h5);
  const auto t6 = a.read("time"), h6 = a.read("altitude");
  const auto tp = b.read("time"), hp = b.read("altitude");
  const double t_sep = std::min(six.first_event.at("separation"), pm.first_event.at("separation"));
  double worst = 0.0, worst_t = 0.0;
  for (std::size_t i = 0; i < t6.size() && t6[i] <= t_sep; ++i) {
    const double href = interpolate(tp, hp, t6[i]);
    const double err = std::abs(h6[i] - href) / std::max(std::abs(href), 1000.0);
    if (err > worst) {
      worst = err;
      worst_t = t6[i];
    }
  }
  CHECK(worst < 0.02);
  MESSAGE("calm air: 6-DOF vs point mass up to separation: worst altitude difference " << 100 * worst << " % at t = "
          << worst_t << " s; burn-out " << six.first_event.at("burnout") << " / " << pm.first_event.at("burnout")
          << " s; separation " << six.first_event.at("separation") << " / " << pm.first_event.at("separation")
          << " s");
}

TEST_CASE("point mass: a config that asks for it without a mission is a config error naming /dynamics") {
  nlohmann::json config = rlvsim::read_json_file(std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_01.json");
  config["dynamics"] = "point_mass";
  rlvsim::JobOptions options;
  options.output_path = (rlvsim::test::temp_dir() / "pm_bad.h5").string();
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job(config, std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc", options, log);
  CHECK(r.exit_code == 2);
  CHECK(log.str().rfind("config error: /dynamics: ", 0) == 0);
  config["dynamics"] = "two_dof";
  std::ostringstream log2;
  CHECK(rlvsim::run_job(config, std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc", options, log2).exit_code == 2);
  CHECK(log2.str().find("/dynamics") != std::string::npos);
}
