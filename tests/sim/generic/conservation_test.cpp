// Analytic checks of the equations of motion through the whole run path
// (config -> SixDofSystem -> CVODE -> HDF5), against conservation laws:
//  - a two-body orbit (point-mass gravity, no aero) over 10 revolutions keeps
//    its specific energy v^2/2 - mu/r and specific angular momentum r x v
//    to 1e-9 relative (the project's acceptance criterion);
//  - with J2 on, the energy v^2/2 + U_J2 is still conserved (the J2 field is
//    axisymmetric about the ECI Z axis, so time-invariant in ECI) and so is
//    the Z component of r x v;
//  - a torque-free asymmetric rigid body (the NESC brick inertia, no aero)
//    keeps its rotational kinetic energy and |H| to 1e-9 relative over
//    100 s, and H fixed in inertial space (Euler's equation eq. 27 with the
//    quaternion kinematics eq. 11).
// The orbits run at rtol 1e-13 (BDF at 1e-12 drifts 2e-9 in energy over 10
// revolutions: its global error grows with the number of steps), the rigid
// body at 1e-12, so that the integrator's own error stays below the 1e-9 bound.

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "io/hdf5_reader.h"
#include "model/gravity.h"
#include "model/rigid_body.h"
#include "model/rotation.h"
#include "sim/run/job.h"
#include "sim/config/sim_config.h"

namespace {

constexpr double kConservationTol = 1e-9;  // acceptance criterion (issue "Foundation" 9)
constexpr double kMu = 3.986004418e14;     // [m^3/s^2] WGS-84 GM

nlohmann::json orbit_config(const std::string& gravity, const std::string& integrator) {
  // Elliptical orbit: perigee 400 km, apogee ~2000 km (v above circular at perigee).
  const double a_e = 6378137.0;
  const double r_p = a_e + 400e3;
  const double r_a = a_e + 2000e3;
  const double v_p = std::sqrt(kMu * 2.0 * r_a / (r_p * (r_a + r_p)));
  const double a = 0.5 * (r_a + r_p);
  const double period = 2.0 * std::numbers::pi * std::sqrt(a * a * a / kMu);
  return {
      {"name", "two-body orbit"},
      {"earth", {{"equatorial_radius_m", a_e}, {"flattening", 0.0}, {"rotation_rate_rad_s", 0.0},
                 {"mu_m3_s2", kMu}, {"j2", 1.08262982e-3}}},
      {"gravity", {{"model", gravity}}},
      {"vehicle", {{"mass_kg", 100.0}, {"inertia_kg_m2", {{"Ixx", 1.0}, {"Iyy", 1.0}, {"Izz", 1.0}}},
                   {"aero", {{"model", "none"}}}}},
      // 51.6 deg inclination: start at the equator heading north-east.
      {"initial", {{"latitude_rad", 0.0}, {"longitude_rad", 0.0}, {"altitude_m", 400e3},
                   {"velocity_ned_m_s", {v_p * std::cos(51.6 * std::numbers::pi / 180), v_p * std::sin(51.6 * std::numbers::pi / 180), 0.0}}}},
      {"solver", {{"integrator", integrator}, {"rtol", 1e-13},
                  {"absolute_tolerance", {{"position_eci", 1e-7}, {"velocity_eci", 1e-10}}}}},
      {"output", {{"interval_s", 60.0}}},
      {"stop", {{"time_s", 10.0 * period}}},
  };
}

std::string run(const nlohmann::json& config, const std::string& name) {
  const std::string out = (rlvsim::test::temp_dir() / (name + ".h5")).string();
  rlvsim::JobOptions options;
  options.output_path = out;
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job(config, "", options, log);
  INFO(log.str());
  REQUIRE(r.exit_code == 0);
  return out;
}

Eigen::Vector3d row3(const std::vector<double>& d, std::size_t k) { return {d[3 * k], d[3 * k + 1], d[3 * k + 2]}; }

}  // namespace

TEST_CASE("a two-body orbit keeps energy and angular momentum over 10 revolutions") {
  for (const char* integrator : {"bdf", "adams"}) {
    SUBCASE(integrator) {
      const std::string h5 = run(orbit_config("point_mass", integrator), std::string("rlvsim_orbit_") + integrator);
      const rlvsim::TrajectoryReader reader(h5);
      const auto r = reader.read("position_eci");
      const auto v = reader.read("velocity_eci");
      const std::size_t n = reader.rows();
      REQUIRE(n > 100);
      const auto energy = [&](std::size_t k) { return 0.5 * row3(v, k).squaredNorm() - kMu / row3(r, k).norm(); };
      const Eigen::Vector3d h0 = row3(r, 0).cross(row3(v, 0));
      const double e0 = energy(0);
      double worst_e = 0, worst_h = 0;
      for (std::size_t k = 0; k < n; ++k) {
        worst_e = std::max(worst_e, std::abs(energy(k) - e0) / std::abs(e0));
        worst_h = std::max(worst_h, (row3(r, k).cross(row3(v, k)) - h0).norm() / h0.norm());
      }
      MESSAGE(std::string(integrator) << ": max relative energy error " << worst_e << ", angular momentum " << worst_h);
      CHECK(worst_e < kConservationTol);
      CHECK(worst_h < kConservationTol);
    }
  }
}

TEST_CASE("with J2 the orbit keeps energy including the J2 potential and the polar angular momentum") {
  const std::string h5 = run(orbit_config("j2", "bdf"), "rlvsim_orbit_j2");
  const rlvsim::TrajectoryReader reader(h5);
  const auto r = reader.read("position_eci");
  const auto v = reader.read("velocity_eci");
  rlvsim::EarthConstants earth;
  earth.equatorial_radius_m = 6378137.0;
  earth.flattening = 0.0;
  earth.mu_m3_s2 = kMu;
  earth.j2 = 1.08262982e-3;
  const rlvsim::Gravity gravity(earth, rlvsim::GravityModel::kJ2);
  const auto energy = [&](std::size_t k) { return 0.5 * row3(v, k).squaredNorm() + gravity.potential(row3(r, k)); };
  const double e0 = energy(0);
  const double hz0 = row3(r, 0).cross(row3(v, 0)).z();
  double worst_e = 0, worst_hz = 0;
  for (std::size_t k = 0; k < reader.rows(); ++k) {
    worst_e = std::max(worst_e, std::abs(energy(k) - e0) / std::abs(e0));
    worst_hz = std::max(worst_hz, std::abs(row3(r, k).cross(row3(v, k)).z() - hz0) / std::abs(hz0));
  }
  MESSAGE("J2: max relative energy error " << worst_e << ", polar angular momentum " << worst_hz);
  CHECK(worst_e < kConservationTol);
  CHECK(worst_hz < kConservationTol);
}

TEST_CASE("a torque-free asymmetric rigid body keeps kinetic energy and angular momentum for 100 s") {
  // NESC brick inertia [kg m^2] (brick_inertia.dml, slug ft^2 x 1.3558179483),
  // with a product of inertia added so the full tensor is exercised.
  const double Ixx = 0.00189422 * 1.3558179483, Iyy = 0.006211019 * 1.3558179483,
               Izz = 0.007194665 * 1.3558179483, Ixz = 0.0003 * 1.3558179483;
  const double deg = std::numbers::pi / 180.0;
  const nlohmann::json config = {
      {"name", "torque-free brick"},
      {"gravity", {{"model", "point_mass"}}},
      {"vehicle", {{"mass_kg", 2.268}, {"inertia_kg_m2", {{"Ixx", Ixx}, {"Iyy", Iyy}, {"Izz", Izz}, {"Ixz", Ixz}}},
                   {"aero", {{"model", "none"}}}}},
      {"initial", {{"latitude_rad", 0.3}, {"longitude_rad", 0.0}, {"altitude_m", 300e3},
                   {"velocity_ned_m_s", {0.0, 7700.0, 0.0}},
                   {"omega_body_rad_s", {10 * deg, 20 * deg, 30 * deg}}}},
      {"solver", {{"integrator", "bdf"}, {"rtol", 1e-12},
                  {"absolute_tolerance", {{"omega_body", 1e-13}, {"q_eci_to_body", 1e-13}}}}},
      {"output", {{"interval_s", 0.5}}},
      {"stop", {{"time_s", 100.0}}},
  };
  const std::string h5 = run(config, "rlvsim_torque_free");
  const rlvsim::TrajectoryReader reader(h5);
  const auto w = reader.read("omega_body");
  const auto q = reader.read("q_eci_to_body");
  const Eigen::Matrix3d I = rlvsim::inertia_tensor(Ixx, Iyy, Izz, 0.0, Ixz, 0.0);
  const auto kinetic = [&](std::size_t k) { const Eigen::Vector3d x = row3(w, k); return 0.5 * x.dot(I * x); };
  const auto H_eci = [&](std::size_t k) {
    const rlvsim::Quaternion qk(q[4 * k], q[4 * k + 1], q[4 * k + 2], q[4 * k + 3]);
    return Eigen::Vector3d(rlvsim::dcm_a_to_b(qk).transpose() * (I * row3(w, k)));
  };
  const double T0 = kinetic(0);
  const Eigen::Vector3d H0 = H_eci(0);
  double worst_T = 0, worst_H = 0, worst_H_dir = 0;
  for (std::size_t k = 0; k < reader.rows(); ++k) {
    worst_T = std::max(worst_T, std::abs(kinetic(k) - T0) / T0);
    worst_H = std::max(worst_H, std::abs((I * row3(w, k)).norm() - H0.norm()) / H0.norm());
    worst_H_dir = std::max(worst_H_dir, (H_eci(k) - H0).norm() / H0.norm());
  }
  MESSAGE("torque-free: kinetic energy " << worst_T << ", |H| " << worst_H << ", H in ECI " << worst_H_dir);
  CHECK(worst_T < kConservationTol);
  CHECK(worst_H < kConservationTol);
  // H fixed in inertial space also tests the quaternion kinematics; the
  // attitude error accumulates with the rotation angle, so 1e-8.
  CHECK(worst_H_dir < 1e-8);
}
