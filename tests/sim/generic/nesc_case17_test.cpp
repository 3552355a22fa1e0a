// Validates the staged-propulsion 6-DOF (thrust, mass depletion, burnout,
// coast, staging, the moving CM and moment reference centre, tabulated aero,
// the variable-mass angular term) against NESC atmospheric check case 17, the
// two-stage rocket to orbit (NASA/TM-2015-218675), run from
// validation/nesc/atmos_17.json to t = 200 s.
//
// Truth: the complete rows of the reference tools sim_04 (t = 32.4, 88, 144,
// 200 s) and sim_05 (t = 200 s) in ../shared/validation/nesc/
// Atmos_17_TwoStageRocketToOrbit/partial_excerpts_sim04_sim05/, carried below
// with their file and row. sim_04 and sim_05 agree to 22 ft and 0.003 deg at
// 200 s; sim_06 (the only complete file) ends 55,700 ft lower with a 10 deg
// lower pitch and is only printed (validation/nesc/atmos_17/README.md).
// When ../shared is present the test checks that the carried values are those
// of the files; when it is absent it says so loudly and checks the carried
// values only.
//
// Tolerances:
//  - acceptance (the issue): altitude within 0.5 % and 3-2-1 pitch w.r.t. NED
//    within 0.5 deg of sim_04 and of sim_05 at t = 200 s; the same bounds are
//    asserted at 32.4, 88 and 144 s against sim_04 (looser there than at the
//    end, since the differences grow with time).
//  - regression, kRegressionAltitude_ft = 200 ft and kRegressionPitch_deg =
//    0.05 deg at every time: measured 41 ft / 0.006 deg (sim_04) and 19 ft /
//    0.003 deg (sim_05) at 200 s, and rtol 1e-8 changes them by 3 ft / 0.0005
//    deg; dropping the half inertia-rate term or the 86 km ceiling moves them
//    by more than 2,000 ft / 0.5 deg (README there), so these bounds pin both
//    modelling choices while leaving room for the tools' own 22 ft spread.
//  - events: burnout and staging times are analytic (propellant / mdot, +96.79 s);
//    root-finding locates them within kEventTime_s.

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "io/config_reader.h"
#include "io/hdf5_reader.h"
#include "sim/run/job.h"
#include "sim/reference/nesc_comparison.h"
#include "sim/config/sim_config.h"

namespace {

constexpr double kFoot_m = 0.3048;  // exact
constexpr double kDeg = std::numbers::pi / 180.0;

constexpr double kAcceptanceAltitudeRelative = 0.005;  ///< [-] 0.5 %
constexpr double kAcceptancePitch_deg = 0.5;
constexpr double kRegressionAltitude_ft = 200.0;
constexpr double kRegressionPitch_deg = 0.05;
constexpr double kEventTime_s = 1e-6;

/// One reference row (units of the file).
struct ReferenceRow {
  const char* tool;
  double time_s;
  double altitude_ft;     ///< altitudeMsl_ft
  double pitch_deg;       ///< eulerAngle_deg_Pitch
  double v_ned_ft_s[3];   ///< feVelocity_ft_s_X, _Y, _Z
};

const std::string kExcerptDir = std::string(RLVSIM_SHARED_DIR) +
                                "/validation/nesc/Atmos_17_TwoStageRocketToOrbit/partial_excerpts_sim04_sim05/";
const std::string kSim04File = "Atmos_17_sim_04.EXCERPT_rows_t0_t32.4_t88_t144_t200.csv";
const std::string kSim05File = "Atmos_17_sim_05.EXCERPT_rows_t0_t200.csv";

// Source: <kExcerptDir>/Atmos_17_sim_04.EXCERPT_rows_t0_t32.4_t88_t144_t200.csv, rows time = 32.4,
// 88.0, 144.0, 200.0; <kExcerptDir>/Atmos_17_sim_05.EXCERPT_rows_t0_t200.csv, row time = 200.0.
const ReferenceRow kReference[] = {
    {"04", 32.4, 64245.6272726, 36.5265915846, {3.49128487588E-13, 5665.02488808, -4238.61376416}},
    {"04", 88.0, 314860.991556, 31.8090630884, {1.28231823861E-12, 7045.26421247, -3779.62569185}},
    {"04", 144.0, 487194.628872, 27.6709820047, {1.21664756566E-12, 8502.42191347, -3062.99162831}},
    {"04", 200.0, 824969.763884, 22.2637071666, {8.43819504943E-12, 25376.8660041, -10194.8455742}},
    {"05", 200.0, 824948.0039931163, 22.260944675566893,
     {-1.1293909791196981E-11, 25377.21330046462, -10194.204649128244}},
};

struct RunRow {
  double altitude_ft;
  double pitch_deg;
  double speed_ft_s;
};

RunRow row_at(const rlvsim::TrajectoryReader& reader, double t) {
  const auto time = reader.read("time");
  std::size_t k = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (std::abs(time[i] - t) < std::abs(time[k] - t)) k = i;
  }
  REQUIRE(std::abs(time[k] - t) < 1e-9);
  const auto alt = reader.read("altitude");
  const auto e = reader.read("euler_ned");
  const auto v = reader.read("velocity_ned");
  const Eigen::Vector3d v_ned(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
  return RunRow{alt[k] / kFoot_m, e[3 * k + 1] / kDeg, v_ned.norm() / kFoot_m};
}

double speed(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

std::string run_case17() {
  const std::string config = std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_17.json";
  const std::string out = (rlvsim::test::temp_dir() / "rlvsim_nesc_17.h5").string();
  rlvsim::JobOptions options;
  options.output_path = out;
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job_file(config, options, log);
  INFO(log.str());
  REQUIRE(r.exit_code == 0);
  MESSAGE("case 17: " << r.summary);
  return out;
}

}  // namespace

TEST_CASE("the carried case 17 reference values are those of the NESC files") {
  if (!std::filesystem::exists(kExcerptDir + kSim04File) || !std::filesystem::exists(kExcerptDir + kSim05File)) {
    WARN_MESSAGE(false, "*** ../shared is ABSENT (" << kExcerptDir
                                                    << " not found): case 17 is checked against the carried "
                                                       "reference values only ***");
    return;
  }
  const rlvsim::NescReference sim04(kExcerptDir + kSim04File);
  const rlvsim::NescReference sim05(kExcerptDir + kSim05File);
  for (const ReferenceRow& ref : kReference) {
    const rlvsim::NescReference& file = std::string(ref.tool) == "04" ? sim04 : sim05;
    INFO("sim_" << ref.tool << " t = " << ref.time_s);
    CHECK(file.at("altitudeMsl_ft", ref.time_s) == ref.altitude_ft);
    CHECK(file.at("eulerAngle_deg_Pitch", ref.time_s) == ref.pitch_deg);
    CHECK(file.at("feVelocity_ft_s_X", ref.time_s) == ref.v_ned_ft_s[0]);
    CHECK(file.at("feVelocity_ft_s_Y", ref.time_s) == ref.v_ned_ft_s[1]);
    CHECK(file.at("feVelocity_ft_s_Z", ref.time_s) == ref.v_ned_ft_s[2]);
  }
}

TEST_CASE("NESC case 17 matches sim_04 and sim_05 in altitude and pitch up to t = 200 s") {
  const std::string h5 = run_case17();
  const rlvsim::TrajectoryReader reader(h5);

  std::ostringstream table;
  table << "case 17 differences (rlvsim - reference):\n"
        << "  tool   t [s]   altitude [ft]        [%]   pitch [deg]   speed [ft/s]";
  for (const ReferenceRow& ref : kReference) {
    const RunRow mine = row_at(reader, ref.time_s);
    const double d_alt = mine.altitude_ft - ref.altitude_ft;
    const double d_pitch = std::remainder(mine.pitch_deg - ref.pitch_deg, 360.0);
    const double d_speed = mine.speed_ft_s - speed(ref.v_ned_ft_s);
    char line[160];
    std::snprintf(line, sizeof line, "\n  sim_%s %6.1f %15.2f %10.5f %13.5f %14.3f", ref.tool, ref.time_s, d_alt,
                  100.0 * d_alt / ref.altitude_ft, d_pitch, d_speed);
    table << line;
    INFO("sim_" << ref.tool << " t = " << ref.time_s << " s: altitude " << mine.altitude_ft << " ft (reference "
                << ref.altitude_ft << "), pitch " << mine.pitch_deg << " deg (reference " << ref.pitch_deg << ")");
    CHECK(std::abs(d_alt) < kAcceptanceAltitudeRelative * ref.altitude_ft);
    CHECK(std::abs(d_pitch) < kAcceptancePitch_deg);
    CHECK(std::abs(d_alt) < kRegressionAltitude_ft);
    CHECK(std::abs(d_pitch) < kRegressionPitch_deg);
  }
  MESSAGE(table.str());

  // Informative: sim_06, the one complete file (README: its coast pitch rate differs).
  const std::filesystem::path sim06 = std::filesystem::path(kExcerptDir).parent_path().parent_path() /
                                      "Atmos_17_sim_06.csv";
  if (std::filesystem::exists(sim06)) {
    const rlvsim::NescReference reference(sim06.string());
    std::ostringstream msg;
    msg << "case 17 vs sim_06 (informative), largest |diff| over 0-200 s and at 200 s:";
    for (const auto& d : rlvsim::compare_with_nesc(h5, reference)) {
      msg << "\n  " << d.column << " " << d.max_abs_diff << " (t = " << d.max_abs_diff_time << " s), end "
          << d.final_abs_diff;
    }
    MESSAGE(msg.str());
  } else {
    MESSAGE("*** ../shared is ABSENT (" << sim06.string() << " not found): no sim_06 comparison ***");
  }
}

TEST_CASE("case 17 burns out, stages and burns out again at the analytic times") {
  const std::string h5 = run_case17();
  const rlvsim::TrajectoryReader reader(h5);
  // twostage_prop.dml: mdot = T / (Isp 9.8066); fuel from twostage_inertia.dml;
  // README.html: 96.79 s of coast before staging.
  const double burnout1 = 180000.0 * 360.0 * 9.8066 / 17e6;
  const double staging = burnout1 + 96.79;
  const double burnout2 = staging + 80000.0 * 390.0 * 9.8066 / 5e6;
  std::vector<std::pair<std::string, double>> expected = {
      {"burnout_stage1", burnout1}, {"staging_stage2", staging}, {"burnout_stage2", burnout2}};
  const auto events = reader.events();
  const auto mass = reader.read("mass");
  std::vector<std::pair<std::string, double>> seen;
  for (const auto& e : events) seen.emplace_back(e.name, e.time);
  REQUIRE(seen.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    INFO(expected[i].first);
    CHECK(seen[i].first == expected[i].first);
    CHECK(std::abs(seen[i].second - expected[i].second) < kEventTime_s);
  }
  MESSAGE("case 17 events: burnout_stage1 " << std::setprecision(10) << seen[0].second << " s, staging_stage2 " << seen[1].second
                                            << " s, burnout_stage2 " << seen[2].second << " s");
  // Final mass: the empty second stage (twostage_inertia.dml S2Burnout_Mass).
  CHECK(mass.back() == doctest::Approx(19000.0).epsilon(1e-12));
}

TEST_CASE("mistakes in the staged-vehicle config name their JSON path") {
  const std::string dir = std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc";
  const nlohmann::json good = rlvsim::read_json_file(dir + "/atmos_17.json");
  CHECK_NOTHROW(rlvsim::parse_config(good, dir));
  auto error_path = [&](const auto& edit) {
    nlohmann::json j = good;
    edit(j);
    try {
      rlvsim::parse_config(j, dir);
    } catch (const rlvsim::ConfigError& e) {
      return e.path();
    }
    return std::string("(no error)");
  };
  CHECK(error_path([](nlohmann::json& j) { j["vehicle"]["mass_kg"] = 1000.0; }) == "/vehicle/mass_kg");
  CHECK(error_path([](nlohmann::json& j) { j["vehicle"]["aero"]["tables"]["CX"] = "x.csv"; }) ==
        "/vehicle/aero/tables/CX");
  CHECK(error_path([](nlohmann::json& j) { j["vehicle"]["aero"]["tables"]["CL"] = "atmos_17/CD_total_alpha.csv"; }) ==
        "/vehicle/aero/tables/CL");
  CHECK(error_path([](nlohmann::json& j) { j["vehicle"]["aero"]["tables"]["Cm"] = "atmos_17/missing.csv"; }) ==
        "/vehicle/aero/tables/Cm");
  CHECK(error_path([](nlohmann::json& j) { j["vehicle"]["aero"]["mrc_body_m"] = {0.0, 0.0, 0.0}; }) ==
        "/vehicle/aero/mrc_body_m");
  CHECK(error_path([](nlohmann::json& j) { j["vehicle"]["staged_propulsion"]["stages"][1]["isp_s"] = -1.0; }) ==
        "/vehicle/staged_propulsion/stages/1/isp_s");
  CHECK(error_path([](nlohmann::json& j) {
          j["vehicle"]["staged_propulsion"]["stages"][0]["ignition_delay_s"] = 5.0;
        }) == "/vehicle/staged_propulsion/stages/0/ignition_delay_s");
  CHECK(error_path([](nlohmann::json& j) {
          j["vehicle"]["staged_propulsion"]["stages"][1]["mass_properties"]["key"] = "time";
        }) == "/vehicle/staged_propulsion/stages/1/mass_properties/key");
  CHECK(error_path([](nlohmann::json& j) {
          j["vehicle"]["staged_propulsion"]["stages"][1]["mass_properties"]["file"] =
              "atmos_17/stage1_mass_properties.csv";
        }) == "/vehicle/staged_propulsion/stages");
  CHECK(error_path([](nlohmann::json& j) { j["vehicle"]["staged_propulsion"]["inertia_rate_moment_factor"] = 2.0; }) ==
        "/vehicle/staged_propulsion/inertia_rate_moment_factor");
  CHECK(error_path([](nlohmann::json& j) { j["atmosphere"]["vacuum_above_m"] = -1.0; }) ==
        "/atmosphere/vacuum_above_m");
}
