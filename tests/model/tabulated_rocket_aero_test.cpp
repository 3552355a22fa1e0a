// Validates TabulatedRocketAero (NESC check case 17, twostage_aero.dml).
//
// Truth:
//  1. The aerodynamic force and moment of the NESC reference tool sim_04 at
//     t = 0 of case 17 (../shared/validation/nesc/Atmos_17_TwoStageRocketToOrbit/
//     partial_excerpts_sim04_sim05/Atmos_17_sim_04.EXCERPT_rows_t0_t32.4_t88_t144_t200.csv,
//     row time = 0.0): the rocket sits at pitch 55.22 deg with its 0.1 m/s
//     velocity straight up, so alpha = -34.78 deg, beyond the tables (clamped:
//     CL = -1.6, CD = 0.48, Cm = +0.6), and the CM is at the MRC.
//  2. Hand calculations: the wind-to-body rotation at a small alpha, drag
//     against the total angle of attack sqrt(alpha^2 + beta^2), linear
//     interpolation between breakpoints, and the transfer of the moment from
//     the MRC to the CM, M_cm = M_mrc + (r_mrc - r_cm) x F.
// Tolerances: kReference covers the 12 significant digits of the reference
// row's q and loads (their conversion agrees to 2.2e-8); kRoundoff is a few
// ulps of the loads.

#include "model/tabulated_rocket_aero.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace rlvsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFoot_m = 0.3048;                // exact
constexpr double kPoundForce_N = 4.4482216152605;  // exact
/// [-] relative; the reference row has 12 digits, its loads agree to 2.2e-8.
constexpr double kReference = 1e-7;
/// [-] relative; a few rotations and products.
constexpr double kRoundoff = 1e-13;

Table table_deg(const std::string& axis, std::vector<double> x_deg, std::vector<double> y) {
  for (double& x : x_deg) x *= kDeg;
  return Table(axis, {TableAxis{axis, x_deg, EdgePolicy::kClamp}}, std::move(y));
}

/// twostage_aero.dml's tables (functions LiftCoefficient_fcn ... YawingMomentCoefficient_fcn).
TabulatedRocketAeroParameters twostage() {
  const std::vector<double> a1 = {-10, -8, -6, -4, -2, 0, 2, 4, 6, 8, 10};
  const std::vector<double> a2 = {-20, 0, 20};
  TabulatedRocketAeroParameters p;
  p.reference_area_m2 = 7.0;
  p.reference_span_m = 3.0;
  p.reference_chord_m = 3.0;
  p.tables[static_cast<int>(AeroCoefficient::kCL)] =
      table_deg("alpha_rad", a1, {-1.6, -1.0, -0.73, -0.49, -0.24, 0, 0.24, 0.49, 0.73, 1.0, 1.6});
  p.tables[static_cast<int>(AeroCoefficient::kCD)] =
      table_deg("total_alpha_rad", a1, {0.48, 0.38, 0.31, 0.25, 0.23, 0.21, 0.23, 0.25, 0.31, 0.38, 0.48});
  p.tables[static_cast<int>(AeroCoefficient::kCY)] =
      table_deg("beta_rad", a1, {1.6, 1.0, 0.73, 0.49, 0.24, 0, -0.24, -0.49, -0.73, -1.0, -1.6});
  p.tables[static_cast<int>(AeroCoefficient::kCm)] = table_deg("alpha_rad", a2, {0.6, 0, -0.6});
  p.tables[static_cast<int>(AeroCoefficient::kCn)] = table_deg("beta_rad", a2, {-0.6, 0, 0.6});
  return p;
}

AirData air(double alpha_rad, double beta_rad, double q_Pa) {
  AirData a;
  a.alpha_rad = alpha_rad;
  a.beta_rad = beta_rad;
  a.dynamic_pressure_Pa = q_Pa;
  a.airspeed_m_s = 100.0;
  a.mach = 0.3;
  return a;
}

}  // namespace

TEST_CASE("the case 17 tables reproduce sim_04's aerodynamic loads at lift-off") {
  const TabulatedRocketAero aero(twostage());
  // sim_04, t = 0: dynamicPressure_lbf_ft2, aero_bodyForce_lbf_X/Z, aero_bodyMoment_ftlbf_M.
  const double q_Pa = 1.2792335499E-4 * kPoundForce_N / (kFoot_m * kFoot_m);
  const Eigen::Vector3d mrc_body_m(-16.91879, 0.0, 0.0);
  const AeroLoads l = aero.loads(air(-(90.0 - 55.22) * kDeg, 0.0, q_Pa), mrc_body_m, mrc_body_m);
  CHECK(l.F_body_N.x() / kPoundForce_N == doctest::Approx(0.00499704134777).epsilon(kReference));
  CHECK(l.F_body_N.y() == 0.0);
  CHECK(l.F_body_N.z() / kPoundForce_N == doctest::Approx(0.0153058741041).epsilon(kReference));
  CHECK(l.M_cm_body_N_m.x() == 0.0);
  CHECK(l.M_cm_body_N_m.y() / (kPoundForce_N * kFoot_m) == doctest::Approx(0.0569213888845).epsilon(kReference));
  CHECK(l.M_cm_body_N_m.z() == 0.0);
}

TEST_CASE("coefficients interpolate linearly and drag follows the total angle of attack") {
  const TabulatedRocketAero aero(twostage());
  // alpha 3 deg: CL halfway between 0.24 and 0.49; Cm = -0.6 * 3/20.
  const AirData a = air(3.0 * kDeg, 4.0 * kDeg, 1.0);
  CHECK(aero.coefficient(AeroCoefficient::kCL, a) == doctest::Approx(0.365).epsilon(kRoundoff));
  CHECK(aero.coefficient(AeroCoefficient::kCm, a) == doctest::Approx(-0.09).epsilon(kRoundoff));
  // total alpha sqrt(3^2 + 4^2) = 5 deg: halfway between 0.25 and 0.31.
  CHECK(aero.coefficient(AeroCoefficient::kCD, a) == doctest::Approx(0.28).epsilon(kRoundoff));
  // beta 4 deg: CY = -0.49 (a breakpoint), Cn = 0.6 * 4/20.
  CHECK(aero.coefficient(AeroCoefficient::kCY, a) == doctest::Approx(-0.49).epsilon(kRoundoff));
  CHECK(aero.coefficient(AeroCoefficient::kCn, a) == doctest::Approx(0.12).epsilon(kRoundoff));
  // No table: 0 (the DML's rolling moment is hardwired to 0).
  CHECK(aero.coefficient(AeroCoefficient::kCl, a) == 0.0);
  // Beyond the tables: clamped (DAVE-ML extrapolate="neither").
  CHECK(aero.coefficient(AeroCoefficient::kCL, air(40.0 * kDeg, 0.0, 1.0)) == 1.6);
}

TEST_CASE("lift and drag act in wind axes and side force along body y") {
  const TabulatedRocketAero aero(twostage());
  const double alpha = 2.0 * kDeg, q_Pa = 1000.0, qS = q_Pa * 7.0;
  const AeroLoads l = aero.loads(air(alpha, 0.0, q_Pa), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double CL = 0.24, CD = 0.23;
  CHECK(l.F_body_N.x() == doctest::Approx(qS * (-CD * std::cos(alpha) + CL * std::sin(alpha))).epsilon(kRoundoff));
  CHECK(l.F_body_N.z() == doctest::Approx(qS * (-CD * std::sin(alpha) - CL * std::cos(alpha))).epsilon(kRoundoff));
  CHECK(std::abs(l.F_body_N.y()) < kRoundoff * qS);
  CHECK(l.M_cm_body_N_m.y() == doctest::Approx(qS * 3.0 * (-0.6 * 2.0 / 20.0)).epsilon(kRoundoff));
}

TEST_CASE("the moment is transferred from the moment reference centre to the CM") {
  const TabulatedRocketAero aero(twostage());
  const double q_Pa = 500.0, qS = q_Pa * 7.0;
  // alpha = 0, beta = 2 deg: CD 0.23 (total alpha 2 deg), CY = -0.24, Cn = 0.06, no Cm.
  const AirData a = air(0.0, 2.0 * kDeg, q_Pa);
  const Eigen::Vector3d mrc(-16.91879, 0.0, 0.0), cm(-13.0, 0.0, 0.0);
  const AeroLoads at_mrc = aero.loads(a, mrc, mrc);
  const AeroLoads at_cm = aero.loads(a, mrc, cm);
  CHECK(at_cm.F_body_N.isApprox(at_mrc.F_body_N, kRoundoff));
  // The MRC lies 3.91879 m behind the CM: (r_mrc - r_cm) x F has z = dx * F_y.
  const double dx = mrc.x() - cm.x();
  CHECK(at_cm.M_cm_body_N_m.z() ==
        doctest::Approx(at_mrc.M_cm_body_N_m.z() + dx * at_mrc.F_body_N.y()).epsilon(kRoundoff));
  CHECK(at_mrc.M_cm_body_N_m.z() == doctest::Approx(qS * 3.0 * 0.06).epsilon(kRoundoff));
  // Side force to the left (negative) acting behind the CM yaws the nose right (positive): stable.
  CHECK(at_cm.M_cm_body_N_m.z() > at_mrc.M_cm_body_N_m.z());
}

TEST_CASE("no dynamic pressure, no load") {
  const TabulatedRocketAero aero(twostage());
  const AeroLoads l = aero.loads(air(0.1, 0.05, 0.0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero());
  CHECK(l.F_body_N.isZero(0.0));
  CHECK(l.M_cm_body_N_m.isZero(0.0));
}

TEST_CASE("tables that are not 1-D or not against a known variable are refused") {
  TabulatedRocketAeroParameters p = twostage();
  p.tables[0] = Table("CD of speed", {TableAxis{"speed_m_s", {0.0, 1.0}, EdgePolicy::kClamp}}, {0.1, 0.2});
  CHECK_THROWS_WITH_AS(TabulatedRocketAero{p}, doctest::Contains("speed_m_s"), std::invalid_argument);
  p = twostage();
  p.tables[0] = Table("CD 2-D",
                      {TableAxis{"mach", {0.0, 1.0}, EdgePolicy::kClamp},
                       TableAxis{"alpha_rad", {0.0, 1.0}, EdgePolicy::kClamp}},
                      {0.1, 0.2, 0.3, 0.4});
  CHECK_THROWS_WITH_AS(TabulatedRocketAero{p}, doctest::Contains("2 axes"), std::invalid_argument);
  CHECK(aero_variable_from_axis_name("mach") == AeroVariable::kMach);
  CHECK(!aero_variable_from_axis_name("alpha_deg"));
}

}  // namespace rlvsim
