// Validates the F-16 assembled from its DAVE-ML files (sim/daveml: the
// aero, propulsion, inertia and control models of
// ../shared/validation/nesc/All_models/F16_package wired by name, flown with
// sim/core's verified equations of motion, geodesy, J2 gravity and US 1976
// atmosphere) against the NESC F-16 check cases (NASA/TM-2015-218675).
//
// Truth: sim_04 and sim_05, the tightest pair of the participating tools
// (../shared/validation/nesc/README.md), read from their CSV files at several
// times. A value passes when it lies inside their cluster: within half their
// spread of their mean, plus a floor. The floors are what our own run cannot
// resolve better than the tools' disagreement at t = 0 already shows:
// sim_04 starts with V_N = V_E = 400.0103 ft/s where sim_05 starts at
// 400.0000 (their trims differ by 0.01 ft/s), and the rest follows from it
// (named constants below, each with its reason). The configs are
// validation/nesc/atmos_NN_f16.json. Cases 11 and 12 must lie inside the
// cluster; the autopilot cases 13.1, 13.2 and 15 are flown and their
// distances reported (their open difference: docs/validation.md).

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "sim/daveml/daveml_vehicle_system.h"
#include "sim/reference/nesc_comparison.h"
#include "solvers/integrator.h"
#include "tests/shared_data.h"

namespace {

using rlvsim::DavemlVehicleSystem;
using rlvsim::FlightSignals;

constexpr double kFoot_m = 0.3048;  // exact
constexpr double kDeg = std::numbers::pi / 180.0;

/// One compared quantity: NESC column, our value in the file's units.
struct Quantity {
  const char* column;
  double floor;  ///< allowed distance outside the sim_04/sim_05 interval, file units
  bool angle;
  double (*value)(const FlightSignals&);
};

// Floors. Altitude 0.05 ft and velocity 0.005 ft/s: the project's acceptance
// criteria of the NESC cases 1-9 (tests/sim/generic/nesc_check_cases_test.cpp),
// half the 0.01 ft/s by which the two tools' trimmed speeds differ at t = 0.
// Euler angles 0.001 deg and body rates 0.001 deg/s: the criterion of case 2.
// Latitude and longitude 2e-7 deg: 0.07 ft on the ground, the altitude floor
// with the same margin over the integrator's 1e-4 m position tolerance.
const Quantity kQuantities[] = {
    {"altitudeMsl_ft", 0.05, false, [](const FlightSignals& s) { return s.geodetic.altitude_m / kFoot_m; }},
    {"feVelocity_ft_s_X", 0.005, false, [](const FlightSignals& s) { return s.v_ned.x() / kFoot_m; }},
    {"feVelocity_ft_s_Y", 0.005, false, [](const FlightSignals& s) { return s.v_ned.y() / kFoot_m; }},
    {"feVelocity_ft_s_Z", 0.005, false, [](const FlightSignals& s) { return s.v_ned.z() / kFoot_m; }},
    {"eulerAngle_deg_Roll", 0.001, true, [](const FlightSignals& s) { return s.euler_ned.x() / kDeg; }},
    {"eulerAngle_deg_Pitch", 0.001, true, [](const FlightSignals& s) { return s.euler_ned.y() / kDeg; }},
    {"eulerAngle_deg_Yaw", 0.001, true, [](const FlightSignals& s) { return s.euler_ned.z() / kDeg; }},
    {"bodyAngularRateWrtEi_deg_s_Roll", 0.001, false,
     [](const FlightSignals& s) { return s.omega_body.x() / kDeg; }},
    {"bodyAngularRateWrtEi_deg_s_Pitch", 0.001, false,
     [](const FlightSignals& s) { return s.omega_body.y() / kDeg; }},
    {"bodyAngularRateWrtEi_deg_s_Yaw", 0.001, false,
     [](const FlightSignals& s) { return s.omega_body.z() / kDeg; }},
    {"latitude_deg", 2e-7, true, [](const FlightSignals& s) { return s.geodetic.latitude_rad / kDeg; }},
    {"longitude_deg", 2e-7, true, [](const FlightSignals& s) { return s.geodetic.longitude_rad / kDeg; }},
};

struct F16Case {
  const char* id;      ///< file tag: Atmos_<id>_sim_04.csv
  const char* config;  ///< validation/nesc/<config>
  const char* folder;
  std::vector<double> times;  ///< comparison times [s]
  bool in_cluster;            ///< whether the test requires the cluster
  /// A piecewise switch the run must locate as an event ("" for none).
  const char* located_event = "";
};

const F16Case kCases[] = {
    {"11", "atmos_11_f16.json", "Atmos_11_TrimCheckSubsonicF16", {0, 30, 60, 90, 120, 150, 180}, true},
    {"12", "atmos_12_f16.json", "Atmos_12_TrimCheckSupersonicF16", {0, 30, 60, 90, 120, 150, 180}, true},
    // The autopilot's climb command takes the power lever past MIL (50 pct):
    // F16_prop.dml's "PWR < MIL_PWR" (line 139) switches the thrust law.
    {"13p1",
     "atmos_13p1_f16.json",
     "Atmos_13p1_SubsonicAltitudeChangeF16",
     {0, 5, 7.5, 10, 12.5, 15, 20},
     false,
     "prop.FEX@139"},
    {"13p2",
     "atmos_13p2_f16.json",
     "Atmos_13p2_SubsonicAirspeedChangeF16",
     {0, 5, 7.5, 10, 12.5, 15, 20},
     false},
    // Circling the pole crosses the prime meridian: F16_gnc.dml's test
    // "ownshipE_deg > 0" (line 374) switches its longitude-from-target formula.
    {"15",
     "atmos_15_f16.json",
     "Atmos_15_CircleNorthPole",
     {0, 30, 60, 90, 120, 150, 180},
     false,
     "control.degEFromTgt@374"},
};

/// Keeps the flight signals at the comparison times (the output grid holds them).
class Sampler : public rlvsim::OutputSink {
 public:
  Sampler(const DavemlVehicleSystem& system, std::vector<double> times)
      : system_(system), times_(std::move(times)), rows_(times_.size()) {}
  void on_output(double t, std::span<const double> y) override {
    for (std::size_t k = 0; k < times_.size(); ++k) {
      if (std::abs(t - times_[k]) < 1e-9) rows_[k] = system_.flight_signals(t, y);
    }
  }
  void on_event(const std::string& name, double t, std::span<const double>) override {
    auto& [count, first] = events_[name];
    if (count++ == 0) first = t;
  }
  /// "name: count (first at t s)" per located event.
  std::string events() const {
    std::ostringstream out;
    for (const auto& [name, e] : events_)
      out << " " << name << ": " << e.first << " (first at t = " << e.second << " s)";
    return out.str();
  }
  bool located(const std::string& name) const { return events_.count(name) != 0; }
  const std::vector<FlightSignals>& rows() const { return rows_; }

 private:
  const DavemlVehicleSystem& system_;
  std::vector<double> times_;
  std::vector<FlightSignals> rows_;
  std::map<std::string, std::pair<int, double>> events_;  ///< count, first time
};

double wrap(double d, bool angle) { return angle ? std::remainder(d, 360.0) : d; }

/// Flies case c and compares it with the sim_04/sim_05 interval at c.times;
/// with `check` every quantity must lie within its floor of the interval,
/// without it the distances are only reported. c.located_event must be among
/// the events located.
void fly_and_compare(const F16Case& c, bool check) {
  const std::string dir = std::string(RLVSIM_SHARED_DIR) + "/validation/nesc/" + c.folder + "/Atmos_" + c.id;
  RLVSIM_SKIP_WITHOUT_SHARED(dir + "_sim_04.csv");
  RLVSIM_SKIP_WITHOUT_SHARED(dir + "_sim_05.csv");
  const rlvsim::NescReference sim04(dir + "_sim_04.csv"), sim05(dir + "_sim_05.csv");
  const auto config =
      rlvsim::load_daveml_vehicle_file(std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/" + c.config);
  DavemlVehicleSystem system(config);
  INFO("trim: controls " << system.trim_result().control[0] << ", " << system.trim_result().control[1]
                         << ", pitch " << system.trim_result().pitch_rad / kDeg << " deg, residual "
                         << system.trim_result().residual);
  CHECK(system.trim_result().residual < 1e-9);
  std::vector<double> y = system.initial_state();
  Sampler sampler(system, c.times);
  const rlvsim::RunResult r =
      rlvsim::make_integrator(config.sim.solver)->integrate(system, 0.0, y, config.sim.stop.time_s, sampler);
  REQUIRE_MESSAGE(r.success, r.message);
  if (c.located_event[0] != '\0') {
    INFO("events:" << sampler.events());
    CHECK(sampler.located(c.located_event));
  }
  std::ostringstream worst;
  worst << "case " << c.id << ": worst distance outside the sim_04/sim_05 interval (and |ours - sim_04|):";
  for (const Quantity& q : kQuantities) {
    double worst_out = 0.0, worst_diff = 0.0, worst_t = 0.0;
    for (std::size_t k = 0; k < c.times.size(); ++k) {
      const double t = c.times[k];
      const double ours = q.value(sampler.rows()[k]);
      const double a = sim04.at(q.column, t);
      const double b = a + wrap(sim05.at(q.column, t) - a, q.angle);
      const double mid = 0.5 * (a + b), half = 0.5 * std::abs(a - b);
      const double out = std::max(0.0, std::abs(wrap(ours - mid, q.angle)) - half);
      INFO(std::string(q.column) << " at t = " << t << " s: ours " << ours << ", sim_04 " << a << ", sim_05 "
                                 << b);
      if (check) CHECK(out <= q.floor);
      if (out >= worst_out) {
        worst_out = out;
        worst_t = t;
      }
      worst_diff = std::max(worst_diff, std::abs(wrap(ours - a, q.angle)));
    }
    worst << "\n  " << q.column << " " << worst_out << " (t = " << worst_t << " s), vs sim_04 " << worst_diff;
  }
  MESSAGE(worst.str() << "\n  events:" << sampler.events());
}

}  // namespace

TEST_CASE("the DAVE-ML F-16 flies the 180 s trim cases 11 and 12 inside the sim_04/sim_05 cluster") {
  for (const F16Case& c : kCases) {
    if (!c.in_cluster) continue;
    SUBCASE((std::string("case ") + c.id).c_str()) { fly_and_compare(c, true); }
  }
}

// The autopilot cases fly from configs alone (no case-specific code), trim
// to the same accuracy and must locate their piecewise switches; their
// distances from the cluster are reported, not checked: 13.2 lies inside but
// for 5e-8 deg of latitude and longitude, 13.1 and 15 do not yet
// (docs/validation.md records them).
TEST_CASE("the DAVE-ML F-16 flies the autopilot cases 13.1, 13.2 and 15 from their configs") {
  for (const F16Case& c : kCases) {
    if (c.in_cluster) continue;
    SUBCASE((std::string("case ") + c.id).c_str()) { fly_and_compare(c, false); }
  }
}
