// Validates compare_trajectories (sim/reference/trajectory_comparison.h): the deviations
// it reports in each phase, the event-time differences and the final point.
//
// Truth: two synthetic files written here whose differences are known in
// closed form. The run, on a 0.1 s grid from 0 to 300 s, has apogee at 100 s
// and aero handover at 150 s:
//   h(t) = 400 t (t <= 100), 40000 - 150 (t - 100) after   [m]
//   |v| = 1000 m/s,  gamma = 0.5 - 0.005 t, then -0.002 (t - 100)   [rad]
//   downrange = 1000 t [m], mach = t / 100.
// The reference, on a 0.25 s grid to 320 s (another grid, so interpolation is
// exercised), has h + 100 m, |v| = 1005 m/s, gamma + 0.01 rad, downrange x
// 1.01, the same mach, and its apogee event 0.5 s later (100.5 s).
// Expected, run minus reference:
//   ascent (by time, 0..100 s): altitude -100, speed -5, gamma -0.01,
//     downrange -0.01 * 1000 t, largest at t = 100 s: -1000 m.
//   exo-atmospheric descent (by time since apogee, t' = t + 0.5):
//     altitude h(t) - h(t + 0.5) - 100 = 75 - 100 = -25, speed -5,
//     gamma 0.002 * 0.5 - 0.01 = -0.009, time -0.5,
//     downrange 1000 t - 1010 (t + 0.5), largest at t = 150 s: -2005 m.
//   aerodynamic descent (by energy E = h + v^2 / (2 g0)): equal E puts the
//     reference at t' = t + d, d = (100 + dc) / 150 with dc = (1005^2 -
//     1000^2) / (2 g0); altitude h(t) - h(t') - 100 = dc, speed -5,
//     gamma 0.002 d - 0.01, time -d, downrange 1000 t - 1010 (t + d),
//     largest at t = 300 s.
// Tolerance: every signal is piecewise linear in t (and in E) with its kinks
// on nodes of both grids, so linear interpolation is exact; what remains is
// floating-point rounding of values up to 3e5 m (about 1e-10 m), hence 1e-6
// in SI units. Comparing a file with itself must give exactly zero: the
// interpolation returns a node's value exactly.

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <cmath>
#include <string>
#include <vector>

#include "io/hdf5_reader.h"
#include "io/hdf5_writer.h"
#include "sim/reference/trajectory_comparison.h"

using namespace rlvsim;

namespace {

constexpr double kTolerance = 1e-6;  // SI units; rounding only, see the header comment

double run_altitude(double t) { return t <= 100.0 ? 400.0 * t : 40000.0 - 150.0 * (t - 100.0); }
double run_gamma(double t) { return t <= 100.0 ? 0.5 - 0.005 * t : -0.002 * (t - 100.0); }

/// Writes a synthetic trajectory: the run (reference = false) or the reference.
void write_track(const std::string& path, bool reference, bool with_gamma = true) {
  std::vector<SignalSpec> signals = {{"time", "s"}, {"altitude", "m"}, {"velocity_ned", "m/s", 3}};
  if (with_gamma) signals.push_back({"flight_path_angle", "rad"});
  signals.push_back({"downrange", "m"});
  signals.push_back({"mach", "1"});
  TrajectoryWriter w(path, signals);
  const double per_second = reference ? 4.0 : 10.0;  // k / per_second hits 100 s and 150 s exactly
  const int rows = reference ? 1280 : 3000;          // to 320 s and to 300 s
  for (int k = 0; k <= rows; ++k) {
    const double t = k / per_second;
    const double speed = reference ? 1005.0 : 1000.0;
    std::vector<double> row = {t, run_altitude(t) + (reference ? 100.0 : 0.0), 0.0, speed, 0.0};
    if (with_gamma) row.push_back(run_gamma(t) + (reference ? 0.01 : 0.0));
    row.push_back((reference ? 1010.0 : 1000.0) * t);
    row.push_back(t / 100.0);
    w.append_row(row);
  }
  w.set_event_state_layout({"x"});
  const double state[] = {0.0};
  w.append_event("liftoff", 0.0, state);
  w.append_event("apogee", reference ? 100.5 : 100.0, state);
  w.append_event("actuator_body_flap_hits_lower_stop", 120.0, state);
  w.append_event("aero_handover", 150.0, state);
  w.append_event(reference ? "mach_1_2" : "mach_3", 200.0, state);
  w.append_event("apogee", 250.0, state);  // a second apogee (the glide's phugoid): not the phase split
  w.set_root_attribute("status", "complete");
}

const SignalDeviation& deviation(const PhaseComparison& p, const std::string& signal) {
  for (const auto& d : p.deviations) {
    if (d.signal == signal) return d;
  }
  FAIL("no deviation of " << signal << " in " << p.phase);
  throw;
}

}  // namespace

TEST_CASE("compare reports the analytically known deviations of each phase, the event shifts and the end point") {
  const std::string run_path = (test::temp_dir() / "rlvsim_compare_run.h5").string();
  const std::string ref_path = (test::temp_dir() / "rlvsim_compare_ref.h5").string();
  write_track(run_path, false);
  write_track(ref_path, true);
  const TrajectoryComparison c = compare_trajectories(TrajectoryReader(run_path), TrajectoryReader(ref_path));
  REQUIRE(c.phases.size() == 3);

  const PhaseComparison& ascent = c.phases[0];
  CHECK(ascent.phase == "ascent");
  CHECK(ascent.points_compared == 1001);  // 0 .. 100 s at 0.1 s
  CHECK(ascent.points_outside == 0);
  CHECK(std::abs(deviation(ascent, "altitude").max_abs - 100.0) < kTolerance);
  CHECK(std::abs(deviation(ascent, "altitude").value_at_max + 100.0) < kTolerance);
  CHECK(std::abs(deviation(ascent, "altitude").rms - 100.0) < kTolerance);
  CHECK(std::abs(deviation(ascent, "speed").value_at_max + 5.0) < kTolerance);
  CHECK(std::abs(deviation(ascent, "flight_path_angle").value_at_max + 0.01) < kTolerance);
  CHECK(std::abs(deviation(ascent, "downrange").value_at_max + 1000.0) < kTolerance);
  CHECK(std::abs(deviation(ascent, "downrange").at_time_s - 100.0) < kTolerance);
  CHECK(std::abs(deviation(ascent, "downrange").at_altitude_m - 40000.0) < kTolerance);
  CHECK(deviation(ascent, "mach").max_abs < kTolerance);  // optional signal present in both: compared

  const PhaseComparison& exo = c.phases[1];
  CHECK(exo.phase == "exo-atmospheric descent");
  CHECK(exo.points_compared == 501);  // 100 .. 150 s
  CHECK(std::abs(deviation(exo, "altitude").value_at_max + 25.0) < kTolerance);
  CHECK(std::abs(deviation(exo, "speed").value_at_max + 5.0) < kTolerance);
  CHECK(std::abs(deviation(exo, "flight_path_angle").value_at_max + 0.009) < kTolerance);
  CHECK(std::abs(deviation(exo, "time").value_at_max + 0.5) < kTolerance);
  CHECK(std::abs(deviation(exo, "downrange").value_at_max + 2005.0) < kTolerance);
  CHECK(std::abs(deviation(exo, "downrange").at_time_s - 150.0) < kTolerance);

  const PhaseComparison& glide = c.phases[2];
  CHECK(glide.phase == "aerodynamic descent");
  CHECK(glide.points_compared == 1501);  // 150 .. 300 s, all inside the reference's energies
  CHECK(glide.points_outside == 0);
  CHECK(glide.reference_points_dropped == 0);  // the reference's energy decreases strictly
  const double dc = (1005.0 * 1005.0 - 1000.0 * 1000.0) / (2.0 * kComparisonStandardGravity);
  const double d = (100.0 + dc) / 150.0;
  CHECK(std::abs(deviation(glide, "altitude").value_at_max - dc) < kTolerance);
  CHECK(std::abs(deviation(glide, "speed").value_at_max + 5.0) < kTolerance);
  CHECK(std::abs(deviation(glide, "flight_path_angle").value_at_max - (0.002 * d - 0.01)) < kTolerance);
  CHECK(std::abs(deviation(glide, "time").value_at_max + d) < kTolerance);
  CHECK(std::abs(deviation(glide, "downrange").value_at_max - (1000.0 * 300.0 - 1010.0 * (300.0 + d))) < kTolerance);
  CHECK(std::abs(deviation(glide, "downrange").at_time_s - 300.0) < kTolerance);

  // Events: first occurrences of names in both, actuator events counted only.
  REQUIRE(c.events.size() == 3);
  CHECK(c.events[0].name == "liftoff");
  CHECK(c.events[0].difference_s == 0.0);
  CHECK(c.events[1].name == "apogee");
  CHECK(std::abs(c.events[1].difference_s + 0.5) < 1e-12);
  CHECK(c.events[2].name == "aero_handover");
  REQUIRE(c.events_only_in_run.size() == 1);
  CHECK(c.events_only_in_run[0].name == "mach_3");
  REQUIRE(c.events_only_in_reference.size() == 1);
  CHECK(c.events_only_in_reference[0].name == "mach_1_2");
  CHECK(c.run_actuator_events == 1);
  CHECK(c.reference_actuator_events == 1);

  // Final point: the last rows, 300 s and 320 s.
  CHECK(c.final_point.run_time_s == 300.0);
  CHECK(c.final_point.reference_time_s == 320.0);
  CHECK(std::abs(c.final_point.run_downrange_m - 300000.0) < kTolerance);
  CHECK(std::abs(c.final_point.reference_downrange_m - 1010.0 * 320.0) < kTolerance);

  // The three presentations carry the numbers.
  CHECK(format_comparison_text(c).find("exo-atmospheric descent") != std::string::npos);
  CHECK(format_comparison_markdown(c).find("| apogee | 100.000 | 100.500 | -0.500 |") != std::string::npos);
  const auto j = comparison_to_json(c);
  CHECK(j["phases"][0]["deviations"][0]["signal"] == "altitude");
  CHECK(j["phases"][0]["deviations"][0]["units"] == "m");
  CHECK(j["phases"][0]["deviations"][2]["units"] == "rad");
}

TEST_CASE("a file compared with itself deviates by exactly zero") {
  const std::string path = (test::temp_dir() / "rlvsim_compare_self.h5").string();
  write_track(path, false);
  const TrajectoryReader r(path);
  const TrajectoryComparison c = compare_trajectories(r, r);
  REQUIRE(c.phases.size() == 3);
  for (const auto& p : c.phases) {
    INFO(p.phase);
    CHECK(p.points_outside == 0);
    REQUIRE_FALSE(p.deviations.empty());
    for (const auto& dev : p.deviations) {
      INFO(dev.signal);
      CHECK(dev.max_abs == 0.0);
      CHECK(dev.rms == 0.0);
    }
  }
  for (const auto& e : c.events) CHECK(e.difference_s == 0.0);
  CHECK(c.events_only_in_run.empty());
  CHECK(c.final_point.run_downrange_m == c.final_point.reference_downrange_m);
}

TEST_CASE("a missing required signal is an error naming the file and the signal") {
  const std::string run_path = (test::temp_dir() / "rlvsim_compare_full.h5").string();
  const std::string ref_path = (test::temp_dir() / "rlvsim_compare_no_gamma.h5").string();
  write_track(run_path, false);
  write_track(ref_path, true, false);
  try {
    compare_trajectories(TrajectoryReader(run_path), TrajectoryReader(ref_path));
    FAIL("no error for a reference without flight_path_angle");
  } catch (const ComparisonInputError& e) {
    const std::string what = e.what();
    CHECK(what.find("reference file '" + ref_path + "'") != std::string::npos);
    CHECK(what.find("/trajectory/flight_path_angle") != std::string::npos);
  }
}
