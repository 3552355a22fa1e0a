// Validates the whole 6-DOF core (equations of motion, WGS-84 geodesy, J2
// gravity, Earth rotation, US 1976 atmosphere, wind, constant-coefficient aero
// with rate damping) against the NESC atmospheric check cases 1, 2, 3, 6, 7
// and 9 (NASA/TM-2015-218675).
//
// Truth: the t = 30 s rows of the sim_04 reference files, carried below with
// their source (../shared/validation/nesc/Atmos_NN_*/Atmos_NN_sim_04.csv,
// row time = 30.0). sim_04 and sim_05 are the tightest pair of the six tools
// (README there). The configs are validation/nesc/atmos_NN.json.
//
// Tolerances are the project's acceptance criteria (issue "Foundation" 9):
// altitude 0.05 ft and NED velocity 0.005 ft/s for every case; case 2 Euler
// angles 0.01 deg and body rates 0.001 deg/s; case 3 Euler angles 0.2 deg
// (the damped brick is the least settled case: the tools spread 0.15 deg).
// The tool spread after dropping the most deviant tool is 0.0005 ft (cases
// 1-3), 0.28 ft (6, 7) and 4.2 ft (9), while sim_04/sim_05 agree within
// 0.011 ft in 6 and 7 and 0.01 ft in 9: a careful simulator lands inside.
//
// When ../shared is present the test also compares every 0.1 s row with
// sim_04 and prints the largest differences (informative); it says so loudly
// when ../shared is absent.

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>

#include "io/hdf5_reader.h"
#include "sim/run/job.h"
#include "sim/reference/nesc_comparison.h"

namespace {

constexpr double kFoot_m = 0.3048;  // exact
constexpr double kDeg = std::numbers::pi / 180.0;

constexpr double kAltitudeTol_ft = 0.05;
constexpr double kVelocityTol_ft_s = 0.005;
constexpr double kCase2EulerTol_deg = 0.01;
constexpr double kCase2RateTol_deg_s = 0.001;
constexpr double kCase3EulerTol_deg = 0.2;

/// sim_04 at t = 30 s (values copied from the CSV row, units of the file).
struct Sim04AtThirty {
  const char* case_id;
  const char* folder;
  double altitude_ft;
  double v_ned_ft_s[3];
  double euler_deg[3];  // roll, pitch, yaw
  double rate_deg_s[3]; // body rates w.r.t. ECI
};

// Source: ../shared/validation/nesc/<folder>/Atmos_<id>_sim_04.csv, row time = 30.0.
const Sim04AtThirty kReference[] = {
    {"01", "Atmos_01_DroppedSphere", 15598.9043522, {0.0, 2.10101108617, 960.293064507},
     {-0.125399679189, 0.0, 0.0}, {0.0, 0.0, 0.0}},
    {"02", "Atmos_02_TumblingBrickNoDamping", 15598.9043522, {0.0, 2.10101108617, 960.293064507},
     {-56.1513075938, -3.81965492189, -4.28935504226}, {12.6183907757, -17.3974747619, 31.1195888868}},
    {"03", "Atmos_03_TumblingBrickDamping", 15598.9043522, {0.0, 2.10101108617, 960.293064507},
     {-5.09406213522, -38.7889055337, -111.383858577}, {-2.92179814579E-23, -9.11763550243E-28, 1.75598203807E-5}},
    {"06", "Atmos_06_DroppedSphereEllipsoidalNoWind", 16284.443772, {0.0, 1.84293085603, 864.010905567},
     {-0.125395603792, 0.0, 0.0}, {0.0, 0.0, 0.0}},
    {"07", "Atmos_07_DroppedSphereSteadyWind", 16285.1612472, {0.0, 4.70837589978, 863.966976848},
     {-0.125470765702, 0.0, 0.0}, {0.0, 0.0, 0.0}},
    {"09", "Atmos_09_EastwardCannonball", 10160.9897645, {3.74495224965E-14, 610.746581927, 181.748229037},
     {-1.14494479805E-17, 0.061647974681, 90.0}, {0.0, -0.00417807, 0.0}},
};

double wrap_deg(double d) { return std::remainder(d, 360.0); }

struct RunRow {
  double altitude_ft;
  double v_ned_ft_s[3];
  double euler_deg[3];
  double rate_deg_s[3];
};

std::string run_case(const Sim04AtThirty& ref) {
  const std::string config = std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_" + ref.case_id + ".json";
  const std::string out = (rlvsim::test::temp_dir() /
                           ("rlvsim_nesc_" + std::string(ref.case_id) + ".h5")).string();
  rlvsim::JobOptions options;
  options.output_path = out;
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job_file(config, options, log);
  INFO(log.str());
  REQUIRE(r.exit_code == 0);
  return out;
}

RunRow row_at(const std::string& h5, double t) {
  const rlvsim::TrajectoryReader reader(h5);
  const auto time = reader.read("time");
  std::size_t k = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (std::abs(time[i] - t) < std::abs(time[k] - t)) k = i;
  }
  REQUIRE(std::abs(time[k] - t) < 1e-9);
  const auto alt = reader.read("altitude");
  const auto v = reader.read("velocity_ned");
  const auto e = reader.read("euler_ned");
  const auto w = reader.read("omega_body");
  RunRow row{};
  row.altitude_ft = alt[k] / kFoot_m;
  for (int i = 0; i < 3; ++i) {
    row.v_ned_ft_s[i] = v[3 * k + i] / kFoot_m;
    row.euler_deg[i] = e[3 * k + i] / kDeg;
    row.rate_deg_s[i] = w[3 * k + i] / kDeg;
  }
  return row;
}

void report_full_comparison(const Sim04AtThirty& ref, const std::string& h5) {
  const std::filesystem::path dir = std::filesystem::path(RLVSIM_SHARED_DIR) / "validation/nesc" / ref.folder;
  const std::filesystem::path csv = dir / ("Atmos_" + std::string(ref.case_id) + "_sim_04.csv");
  if (!std::filesystem::exists(csv)) {
    MESSAGE("*** ../shared is ABSENT (" << csv.string()
                                        << " not found): only the embedded t = 30 s reference values were checked ***");
    return;
  }
  const rlvsim::NescReference reference(csv.string());
  std::ostringstream msg;
  msg << "case " << ref.case_id << " vs sim_04, largest |diff| over 0-30 s:";
  for (const auto& d : rlvsim::compare_with_nesc(h5, reference)) {
    msg << "\n  " << d.column << " " << d.max_abs_diff << " (t = " << d.max_abs_diff_time << " s)";
  }
  MESSAGE(msg.str());
}

}  // namespace

TEST_CASE("NESC check cases 1, 2, 3, 6, 7, 9 match sim_04 at t = 30 s") {
  for (const auto& ref : kReference) {
    SUBCASE(("case " + std::string(ref.case_id)).c_str()) {
      const std::string h5 = run_case(ref);
      const RunRow row = row_at(h5, 30.0);
      CHECK(std::abs(row.altitude_ft - ref.altitude_ft) < kAltitudeTol_ft);
      for (int i = 0; i < 3; ++i) {
        INFO("NED velocity component " << i);
        CHECK(std::abs(row.v_ned_ft_s[i] - ref.v_ned_ft_s[i]) < kVelocityTol_ft_s);
      }
      const std::string id = ref.case_id;
      if (id == "02") {
        for (int i = 0; i < 3; ++i) {
          INFO("axis " << i);
          CHECK(std::abs(wrap_deg(row.euler_deg[i] - ref.euler_deg[i])) < kCase2EulerTol_deg);
          CHECK(std::abs(row.rate_deg_s[i] - ref.rate_deg_s[i]) < kCase2RateTol_deg_s);
        }
      }
      if (id == "03") {
        for (int i = 0; i < 3; ++i) {
          INFO("axis " << i);
          CHECK(std::abs(wrap_deg(row.euler_deg[i] - ref.euler_deg[i])) < kCase3EulerTol_deg);
        }
      }
      report_full_comparison(ref, h5);
    }
  }
}
