// The ascent steering optimiser (sim/reference/ascent_optimizer.h) and the optimised
// steering the default mission ships (issue "point-mass reference" 2 and 4):
//   - the steering of a knot vector is 90 deg through the vertical rise and
//     passes through the knots (the parameterisation the file comment states);
//   - the shipped optimised steering (config/wbrv/guidance/
//     ascent_steering_optimized.json) gives a higher burn-out Mach than the
//     starting guess (guidance/ascent_steering_initial_guess.json) and
//     respects the q and q-alpha limits of config/wbrv/optimize.json, flown
//     again here in point mass (the limits are the config's; the values the
//     flights give are independent of the optimiser's own record);
//   - the optimiser is deterministic (same inputs, same knots);
//   - bad settings are config errors naming their JSON path.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "sim/reference/ascent_optimizer.h"
#include "sim/config/gnc_config.h"
#include "sim/run/job.h"
#include "sim/config/mission_config.h"
#include "sim/config/sim_config.h"

using namespace rlvsim;

namespace {

const std::string kDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

SimConfig mission_config(const std::string& steering_json = "") {
  SimConfig c = load_config_file(kDir + "/mission.json");
  if (!steering_json.empty()) override_ascent_steering(c, kDir + "/guidance/" + steering_json);
  return c;
}

}  // namespace

TEST_CASE("optimiser: the steering of a knot vector rises vertically, then passes through the knots") {
  const AscentOptimizer opt(mission_config("ascent_steering_initial_guess.json"));
  const std::vector<double> knots = opt.initial_knots();
  REQUIRE(knots.size() == opt.settings().knot_times_s.size());
  // The starting guess is the config's table at the knot times:
  // guidance/ascent_steering.csv row (30 s, 59 deg).
  const double kDeg = std::numbers::pi / 180.0;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (opt.settings().knot_times_s[i] == 30.0) CHECK(knots[i] == doctest::Approx(59.0 * kDeg).epsilon(1e-12));
  }
  const AscentGuidanceParameters g = opt.steering(knots);
  for (double t : {0.0, 3.0, 6.0}) CHECK(g.pitch_rad.at(t) == doctest::Approx(std::numbers::pi / 2).epsilon(1e-15));
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const double t = opt.settings().knot_times_s[i];
    if (std::fmod(t, opt.settings().table_step_s) == 0.0) CHECK(g.pitch_rad.at(t) == doctest::Approx(knots[i]).epsilon(1e-12));
  }
  CHECK(g.yaw_rad.at(50.0) == doctest::Approx(90.0 * kDeg).epsilon(1e-12));  // kept from the config's table
}

TEST_CASE("optimiser: the shipped optimised steering beats the starting guess within the limits") {
  const AscentOptimizer guess(mission_config("ascent_steering_initial_guess.json"));
  const AscentPerformance p0 = guess.fly(guess.steering(guess.initial_knots()));
  const SimConfig shipped = mission_config();  // gnc.json names the optimised steering
  const AscentOptimizer opt(shipped);
  const AscentPerformance p1 = opt.fly(shipped.mission->gnc.ascent_guidance);
  REQUIRE(p0.success);
  REQUIRE(p1.success);
  const AscentOptimizationSettings& s = opt.settings();
  CHECK(p1.burnout_mach > p0.burnout_mach);
  CHECK(p1.max_dynamic_pressure_Pa <= s.max_dynamic_pressure_Pa);
  CHECK(p1.max_q_alpha_Pa_rad <= s.max_q_alpha_Pa_rad);
  CHECK(p1.apogee_m >= s.min_apogee_m);
  CHECK(p1.apogee_m <= s.max_apogee_m);
  MESSAGE("starting guess: Mach " << p0.burnout_mach << ", max q " << p0.max_dynamic_pressure_Pa << " Pa, max q-alpha "
                                  << p0.max_q_alpha_Pa_rad << " Pa rad, apogee " << p0.apogee_m
                                  << " m; optimised: Mach " << p1.burnout_mach << ", max q "
                                  << p1.max_dynamic_pressure_Pa << " Pa, max q-alpha " << p1.max_q_alpha_Pa_rad
                                  << " Pa rad, apogee " << p1.apogee_m << " m");
}

TEST_CASE("optimiser: the same inputs give the same knots") {
  nlohmann::json j = read_json_file(kDir + "/mission.json");
  j["optimize"] = read_json_file(kDir + "/optimize.json");
  j["optimize"]["max_evaluations"] = 6;  // a short run: determinism, not convergence
  SimConfig c = parse_config(j, kDir);
  override_ascent_steering(c, kDir + "/guidance/ascent_steering_initial_guess.json");
  const AscentOptimizationResult a = AscentOptimizer(c).optimize();
  const AscentOptimizationResult b = AscentOptimizer(c).optimize();
  CHECK(a.evaluations == 6);
  CHECK(a.knot_pitch_rad == b.knot_pitch_rad);
  CHECK(a.optimum.burnout_mach == b.optimum.burnout_mach);
}

TEST_CASE("optimiser: bad settings name their JSON path") {
  nlohmann::json j = read_json_file(kDir + "/mission.json");
  j["optimize"] = read_json_file(kDir + "/optimize.json");
  j["optimize"]["knot_times_s"] = {3.0, 20.0};  // before the end of the 6 s vertical rise
  CHECK_THROWS_WITH_AS(AscentOptimizer(parse_config(j, kDir)), doctest::Contains("/optimize/knot_times_s"),
                       ConfigError);
  j["optimize"]["knot_times_s"] = {20.0, 10.0};
  CHECK_THROWS_WITH_AS(AscentOptimizer(parse_config(j, kDir)), doctest::Contains("/optimize/knot_times_s"),
                       ConfigError);
  j["optimize"]["knot_times_s"] = {10.0, 20.0};
  j["optimize"]["max_q_alpha_Pa_rad"] = -1.0;
  CHECK_THROWS_WITH_AS(AscentOptimizer(parse_config(j, kDir)), doctest::Contains("/optimize/max_q_alpha_Pa_rad"),
                       ConfigError);
  j["optimize"]["max_q_alpha_Pa_rad"] = 1000.0;
  j["optimize"]["max_evaluation"] = 10;  // a misspelt key
  CHECK_THROWS_WITH_AS(AscentOptimizer(parse_config(j, kDir)), doctest::Contains("max_evaluation"), ConfigError);
}
