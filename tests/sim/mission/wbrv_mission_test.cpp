// The WBRV mission end to end (config/wbrv/mission.json with the typical
// wind, mission_calm.json in calm air), against the envelope of the paper's
// results section (../shared/seeds/000_dceaa669c398f085.txt section 4) and
// the public HEX-01 facts (../shared/vehicle-data/mission/hex01_public_facts.csv),
// as issue "WBRV mission" 6 states them:
//   - the run reaches touch down; burnout < separation < apogee < touch down;
//   - q at separation within 1 Pa of 2 kPa (the event is located by root
//     finding, so the only error is the root tolerance);
//   - apogee 60-75 km (paper: 65-70 km; ISRO: ~65 km);
//   - Mach at burnout 5-6.5 (paper: about 6);
//   - max nose heat flux in ascent 25-60 W/cm^2 (paper: 42 W/cm^2);
//   - no surface beyond its limits (config/wbrv/actuators.json);
//   - descent alpha peak 25-32 deg (paper: about 29 deg);
//   - |beta| < 1 deg (paper: within 0.5 deg) wherever Mach > 0.3: during the
//     slow vertical rise the 5 m/s wind is a large part of the airspeed and
//     beta shows the wind, not the control;
//   - max heat flux in descent 8-25 W/cm^2 (paper: 16 W/cm^2);
//   - max q-alpha in descent 2000-6000 Pa rad (paper: about 4000);
//   - max q-alpha in ascent 300-1500 Pa rad (paper: about 700), with the
//     optimised steering (config/wbrv/guidance/ascent_steering_optimized.json,
//     point-mass limit 1000 Pa rad; the 6-DOF adds its attitude dynamics);
//   - touch-down range 450-700 km (paper: about 650 km; ISRO: ~450 km).

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/hdf5_reader.h"
#include "io/run_report.h"
#include "sim/run/job.h"

namespace {

struct MissionRun {
  std::string h5;
  rlvsim::RunReport report;
  std::map<std::string, double> first_event;
};

MissionRun run_mission(const std::string& config_name) {
  const std::string config = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/" + config_name;
  MissionRun m;
  m.h5 = (rlvsim::test::temp_dir() / ("rlvsim_" + config_name + ".h5")).string();
  rlvsim::JobOptions options;
  options.output_path = m.h5;
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job_file(config, options, log);
  INFO(log.str());
  REQUIRE(r.exit_code == 0);
  REQUIRE(r.run.stopped_by_event);
  m.report = rlvsim::build_run_report(m.h5);
  for (const auto& e : m.report.events) m.first_event.emplace(e.name, e.time_s);
  return m;
}

double at_time(const rlvsim::TrajectoryReader& r, const std::string& signal, double t) {
  const auto time = r.read("time");
  const auto v = r.read(signal);
  std::size_t k = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (std::abs(time[i] - t) < std::abs(time[k] - t)) k = i;
  }
  return v[k];
}

double extremum(const rlvsim::RunReport& rep, const std::string& quantity) {
  for (const auto& x : rep.extrema) {
    if (x.quantity == quantity) return x.value;
  }
  FAIL("no extremum " << quantity);
  return std::numeric_limits<double>::quiet_NaN();
}

/// No surface beyond its limits (config/wbrv/actuators.json).
void check_surfaces_within_limits(const rlvsim::TrajectoryReader& r) {
  std::ifstream in(std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/actuators.json");
  const auto actuators = nlohmann::json::parse(in).at("actuators");
  for (const auto& a : actuators) {
    const std::string name = a.at("name");
    const double lo = a.contains("position_limit_rad") ? -a.at("position_limit_rad").get<double>()
                                                       : a.at("position_min_rad").get<double>();
    const double hi = a.contains("position_limit_rad") ? a.at("position_limit_rad").get<double>()
                                                       : a.at("position_max_rad").get<double>();
    const auto d = r.read("deflection_" + name);
    const auto [mn, mx] = std::minmax_element(d.begin(), d.end());
    INFO(name);
    CHECK(*mn >= lo - 1e-9);
    CHECK(*mx <= hi + 1e-9);
  }
}

/// Rows strictly increase in time, also at the touch-down event that ends
/// the run (its event row is the last row, sim/run/trajectory_recorder.h).
void check_rows_increase(const rlvsim::TrajectoryReader& r, double t_touchdown_s) {
  const auto time = r.read("time");
  std::size_t non_increasing = 0;
  for (std::size_t i = 1; i < time.size(); ++i) non_increasing += time[i] > time[i - 1] ? 0 : 1;
  CHECK(non_increasing == 0);
  CHECK(time.back() == t_touchdown_s);
}

/// The descent after the first apogee: the peak angle of attack of the
/// schedule, and beta near zero above Mach 0.3.
void check_descent_attitude(const rlvsim::TrajectoryReader& r, double t_apogee_s) {
  const auto time = r.read("time");
  const auto alpha = r.read("alpha");
  const auto beta = r.read("beta");
  const auto mach = r.read("mach");
  double alpha_peak = -1e9, beta_max = 0.0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] > t_apogee_s) alpha_peak = std::max(alpha_peak, alpha[i]);
    if (mach[i] > 0.3) beta_max = std::max(beta_max, std::abs(beta[i]));
  }
  constexpr double kDeg = 0.017453292519943295;
  CHECK(alpha_peak > 25.0 * kDeg);
  CHECK(alpha_peak < 32.0 * kDeg);
  CHECK(beta_max < 1.0 * kDeg);
}

}  // namespace

TEST_CASE("the WBRV mission flies from lift-off to touch down inside the paper's ascent envelope") {
  for (const char* config : {"mission.json", "mission_calm.json"}) {
    SUBCASE(config) {
      const MissionRun m = run_mission(config);
      const auto& ev = m.first_event;
      for (const char* name : {"liftoff", "burnout", "separation", "apogee", "touchdown"}) {
        INFO(name);
        REQUIRE(ev.count(name) == 1);
      }
      CHECK(ev.at("burnout") < ev.at("separation"));
      CHECK(ev.at("separation") < ev.at("apogee"));
      CHECK(ev.at("apogee") < ev.at("touchdown"));
      CHECK(m.report.events.back().name == "touchdown");

      const rlvsim::TrajectoryReader r(m.h5);
      CHECK(std::abs(at_time(r, "dynamic_pressure", ev.at("separation")) - 2000.0) < 1.0);
      // The first apogee is the mission's (later ones are pull-ups in the glide).
      const double apogee_km = at_time(r, "altitude", ev.at("apogee")) / 1e3;
      CHECK(apogee_km > 60.0);
      CHECK(apogee_km < 75.0);
      const double mach_burnout = at_time(r, "mach", ev.at("burnout"));
      CHECK(mach_burnout > 5.0);
      CHECK(mach_burnout < 6.5);
      const double heat_ascent_W_cm2 = extremum(m.report, "max heat flux in ascent") * 1e-4;
      CHECK(heat_ascent_W_cm2 > 25.0);
      CHECK(heat_ascent_W_cm2 < 60.0);

      check_surfaces_within_limits(r);
      check_rows_increase(r, ev.at("touchdown"));
      check_descent_attitude(r, ev.at("apogee"));
      const double heat_descent_W_cm2 = extremum(m.report, "max heat flux in descent") * 1e-4;
      CHECK(heat_descent_W_cm2 > 8.0);
      CHECK(heat_descent_W_cm2 < 25.0);
      const double q_alpha_ascent = extremum(m.report, "max |q alpha| in ascent");
      CHECK(q_alpha_ascent > 300.0);
      CHECK(q_alpha_ascent < 1500.0);
      const double q_alpha_descent = extremum(m.report, "max |q alpha| in descent");
      CHECK(q_alpha_descent > 2000.0);
      CHECK(q_alpha_descent < 6000.0);
      const double range_km = at_time(r, "downrange", ev.at("touchdown")) / 1e3;
      CHECK(range_km > 450.0);
      CHECK(range_km < 700.0);

      MESSAGE(std::string(config) << ": burnout Mach " << mach_burnout << ", apogee " << apogee_km << " km, touch down at "
                     << ev.at("touchdown") << " s, range " << at_time(r, "downrange", ev.at("touchdown")) / 1e3
                     << " km; ascent heat flux " << heat_ascent_W_cm2 << " W/cm^2, descent "
                     << extremum(m.report, "max heat flux in descent") * 1e-4 << " W/cm^2; max alpha "
                     << extremum(m.report, "max angle of attack") * 57.29577951308232 << " deg; q-alpha ascent "
                     << extremum(m.report, "max |q alpha| in ascent") << ", descent "
                     << extremum(m.report, "max |q alpha| in descent") << " Pa rad");
    }
  }
}

TEST_CASE("a mission sub-section file that is not there is a config error naming the JSON path and the file") {
  std::ifstream in(std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/mission.json");
  nlohmann::json config = nlohmann::json::parse(in);
  config["mission"]["gnc"] = "no_such_gnc.json";
  rlvsim::JobOptions options;
  options.output_path = (rlvsim::test::temp_dir() / "rlvsim_mission_bad.h5").string();
  std::filesystem::remove(options.output_path);
  std::ostringstream log;
  const rlvsim::JobResult r =
      rlvsim::run_job(config, std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv", options, log);
  CHECK(r.exit_code == 2);
  CHECK(log.str().rfind("config error: /mission/gnc: ", 0) == 0);
  CHECK(log.str().find("no_such_gnc.json") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(options.output_path));
}
