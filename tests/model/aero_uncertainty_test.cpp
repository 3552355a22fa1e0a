// Validates the aerodynamic dispersions (model/aero_uncertainty.h) of the
// winged body (model/winged_body_aero.h) and of the ascent stack
// (model/ascent_aero.h), and their config keys (sim/config/aero_config.h).
//
// Truth:
//  1. The definition C -> scale C + offset applied to the nominal model's own
//     coefficients (the nominal model is the reference: its tables are
//     validated in winged_body_aero_test and ascent_aero_test).
//  2. Consistency of the derivatives: the control derivatives a dispersed
//     model reports (pitch_control_slopes, surface_effectiveness, which the
//     allocator and the trim use) must equal a central difference of the same
//     dispersed model's moment. Deflections are taken inside a table cell,
//     where the tables are linear, so the difference is exact up to rounding.
//  3. Hand arithmetic of eq. 22 on constant tables, and the agreement of the
//     dispersed nodal and small-alpha models at a small angle when the
//     nominal ones agree (one node at the small-alpha centre of pressure
//     with the same normal-force slope).
// Tolerances are named below with their reasons.

#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "model/ascent_aero.h"
#include "model/winged_body_aero.h"
#include "sim/config/aero_config.h"
#include "tests/shipped_winged_body.h"

namespace rlvsim {
namespace {

using test::kShippedAeroDir;
constexpr double kPi = 3.141592653589793;
constexpr double kDeg = kPi / 180.0;

/// [-] relative: a scale and an offset on O(1) coefficients round to ~1e-16;
/// the build-up sums a dozen look-ups.
constexpr double kRoundoff = 1e-12;
/// [-] absolute, per radian: a central difference of +-1e-3 rad of linear
/// interpolants of O(1) coefficients rounds to ~1e-16 / 1e-3 = 1e-13.
constexpr double kDifferenceRoundoff = 1e-9;

WingedBodyAero winged_body(const nlohmann::json& uncertainty) {
  nlohmann::json j = test::shipped_winged_body_config();
  if (!uncertainty.is_null()) j["uncertainty"] = uncertainty;
  return test::shipped_winged_body_aero(j);
}

const nlohmann::json kDispersed = {{"CL", {{"scale", 1.07}, {"offset", 0.01}}},
                                   {"CD", {{"scale", 0.93}, {"offset", -0.004}}},
                                   {"CS", {{"scale", 1.2}, {"offset", 0.002}}},
                                   {"Cl", {{"scale", 0.8}, {"offset", 0.0003}}},
                                   {"Cm", {{"scale", 1.15}, {"offset", -0.005}}},
                                   {"Cn", {{"scale", 1.3}, {"offset", -0.0004}}}};

/// A flight condition inside the tables' cells (Mach 4, alpha 25.3 deg, beta 1.7 deg).
AirData condition() {
  AirData a;
  a.mach = 4.0;
  a.alpha_rad = 25.3 * kDeg;
  a.beta_rad = 1.7 * kDeg;
  a.airspeed_m_s = 1200.0;
  a.dynamic_pressure_Pa = 5000.0;
  return a;
}

SurfaceDeflections deflections() {
  SurfaceDeflections d;
  d.inner_left_elevon_rad = 3.1 * kDeg;
  d.inner_right_elevon_rad = 2.2 * kDeg;
  d.outer_left_elevon_rad = 4.3 * kDeg;
  d.outer_right_elevon_rad = 1.4 * kDeg;
  d.body_flap_rad = 2.6 * kDeg;
  d.left_rudder_rad = 1.1 * kDeg;
  d.right_rudder_rad = 1.1 * kDeg;
  d.speed_brake_rad = 12.0 * kDeg;
  return d;
}

void check_close(double got, double expected, double tolerance) {
  CHECK(std::abs(got - expected) <= tolerance * std::max(1.0, std::abs(expected)));
}

}  // namespace

TEST_CASE("Winged-body coefficients with uncertainty are scale times the nominal build-up plus offset") {
  const WingedBodyAero nominal = winged_body(nullptr);
  const WingedBodyAero dispersed = winged_body(kDispersed);
  const Eigen::Vector3d omega(0.05, -0.03, 0.02);  // rate terms included: the whole coefficient is scaled
  const WingedBodyAeroCoefficients n = nominal.coefficients(condition(), omega, deflections());
  const WingedBodyAeroCoefficients d = dispersed.coefficients(condition(), omega, deflections());
  check_close(d.CL, 1.07 * n.CL + 0.01, kRoundoff);
  check_close(d.CD, 0.93 * n.CD - 0.004, kRoundoff);
  check_close(d.CS, 1.2 * n.CS + 0.002, kRoundoff);
  check_close(d.Cl, 0.8 * n.Cl + 0.0003, kRoundoff);
  check_close(d.Cm, 1.15 * n.Cm - 0.005, kRoundoff);
  check_close(d.Cn, 1.3 * n.Cn - 0.0004, kRoundoff);
  // And the loads follow: the lift force of eq. 23 scales with CL.
  const Eigen::Vector3d cm(-4.2, 0.0, 0.02);
  CHECK(dispersed.evaluate(condition(), omega, deflections(), cm).loads.F_body_N !=
        nominal.evaluate(condition(), omega, deflections(), cm).loads.F_body_N);
}

TEST_CASE("The identity uncertainty gives the nominal coefficients bit for bit") {
  const WingedBodyAero nominal = winged_body(nullptr);
  const WingedBodyAero identity = winged_body({{"CL", {{"scale", 1.0}, {"offset", 0.0}}}, {"Cm", {{"scale", 1.0}}}});
  const Eigen::Vector3d omega(0.05, -0.03, 0.02);
  const WingedBodyAeroCoefficients n = nominal.coefficients(condition(), omega, deflections());
  const WingedBodyAeroCoefficients i = identity.coefficients(condition(), omega, deflections());
  CHECK(n.CL == i.CL);
  CHECK(n.CD == i.CD);
  CHECK(n.Cm == i.Cm);
  CHECK(n.Cl == i.Cl);
  CHECK(n.Cn == i.Cn);
  CHECK(n.CS == i.CS);
}

TEST_CASE("The dispersed pitch-control derivatives equal central differences of the dispersed moment about the CM") {
  const WingedBodyAero a = winged_body(kDispersed);
  const AirData air = condition();
  const Eigen::Vector3d cm(-4.1, 0.0, 0.05);
  // All four elevons at 3.1 deg and the body flap at 2.6 deg: inside cells of both tables.
  SurfaceDeflections d;
  d.inner_left_elevon_rad = d.inner_right_elevon_rad = d.outer_left_elevon_rad = d.outer_right_elevon_rad = 3.1 * kDeg;
  d.body_flap_rad = 2.6 * kDeg;
  const double h = 1e-3;  // [rad]
  const PitchControlDerivatives slopes = a.pitch_control_slopes(air.mach, air.alpha_rad, d, cm);
  auto cm_at = [&](SurfaceDeflections x) { return a.pitch_control(air.mach, air.alpha_rad, x, cm).Cm_cm; };
  SurfaceDeflections up = d, down = d;
  up.inner_left_elevon_rad = up.inner_right_elevon_rad = up.outer_left_elevon_rad = up.outer_right_elevon_rad += h;
  down.inner_left_elevon_rad = down.inner_right_elevon_rad = down.outer_left_elevon_rad = down.outer_right_elevon_rad =
      d.inner_left_elevon_rad - h;
  const double fd_elevon = (cm_at(up) - cm_at(down)) / (2 * h);
  CHECK(std::abs(slopes.dCm_d_elevon_per_rad - fd_elevon) <= kDifferenceRoundoff);
  SurfaceDeflections flap_up = d, flap_down = d;
  flap_up.body_flap_rad += h;
  flap_down.body_flap_rad -= h;
  const double fd_flap = (cm_at(flap_up) - cm_at(flap_down)) / (2 * h);
  CHECK(std::abs(slopes.dCm_d_body_flap_per_rad - fd_flap) <= kDifferenceRoundoff);
  // The dispersion changed them (Cm scale 1.15, CL 1.07, CD 0.93): the check is not vacuous.
  const PitchControlDerivatives nominal = winged_body(nullptr).pitch_control_slopes(air.mach, air.alpha_rad, d, cm);
  CHECK(std::abs(slopes.dCm_d_elevon_per_rad - nominal.dCm_d_elevon_per_rad) >
        0.05 * std::abs(nominal.dCm_d_elevon_per_rad));
}

TEST_CASE("The dispersed aileron and rudder effectiveness equal differences of the dispersed lateral build-up") {
  const WingedBodyAero a = winged_body(kDispersed);
  const WingedBodyAero n = winged_body(nullptr);
  const AirData air = condition();
  const SurfaceEffectiveness e = a.surface_effectiveness(air.mach, air.alpha_rad);
  const SurfaceEffectiveness en = n.surface_effectiveness(air.mach, air.alpha_rad);
  // Definition: the nominal derivatives times the coefficients' scales.
  check_close(e.dCl_d_aileron_per_rad, 0.8 * en.dCl_d_aileron_per_rad, kRoundoff);
  check_close(e.dCn_d_rudder_per_rad, 1.3 * en.dCn_d_rudder_per_rad, kRoundoff);
  check_close(e.dCm_d_speed_brake_per_rad, 1.15 * en.dCm_d_speed_brake_per_rad, kRoundoff);
  // Consistency: lateral() is linear in the aileron da at zero deflections (eq. 26-30),
  // da = w_outer (dl - dr) / 2 = 0.5 x for dl = x, dr = -x (w_outer 0.5).
  const double x = 1e-3;
  SurfaceDeflections roll;
  roll.outer_left_elevon_rad = x;
  roll.outer_right_elevon_rad = -x;
  const double dCl = a.lateral(air.mach, air.alpha_rad, 0.0, roll).Cl - a.lateral(air.mach, air.alpha_rad, 0.0, {}).Cl;
  CHECK(std::abs(dCl / (0.5 * x) - e.dCl_d_aileron_per_rad) <= kDifferenceRoundoff);
}

TEST_CASE("Uncertainty config values out of range are config errors naming the path") {
  nlohmann::json j = test::shipped_winged_body_config();
  j["uncertainty"] = {{"CL", {{"scale", -1.0}}}};
  CHECK_THROWS_WITH_AS(parse_winged_body_aero(ConfigNode(j, "/mission/winged_body_aero"), kShippedAeroDir),
                       doctest::Contains("/mission/winged_body_aero/uncertainty/CL/scale"), ConfigError);
  j["uncertainty"] = {{"CQ", {{"scale", 1.0}}}};
  CHECK_THROWS_WITH_AS(parse_winged_body_aero(ConfigNode(j, "/mission/winged_body_aero"), kShippedAeroDir),
                       doctest::Contains("CQ"), ConfigError);
}

namespace {

/// Constant-table stack: CA 0.3, CN_alpha 3 /rad, alpha0 0.01 rad, Cm0 0.02,
/// x_cp -9 m, CS_beta -3 /rad, x_cp_side -9.5 m, Cr 0.001.
AscentAeroParameters constant_stack() {
  AscentAeroParameters p;
  p.CA = Table::constant(0.3, "CA");
  p.CN_alpha_per_rad = Table::constant(3.0, "CN_alpha");
  p.alpha0_rad = Table::constant(0.01, "alpha0");
  p.Cm0 = Table::constant(0.02, "Cm0");
  p.x_cp_normal_m = Table::constant(-9.0, "x_cp");
  p.CS_beta_per_rad = Table::constant(-3.0, "CS_beta");
  p.x_cp_side_m = Table::constant(-9.5, "x_cp_side");
  p.roll_moment_coefficient = 0.001;
  return p;
}

AscentAeroUncertainty stack_uncertainty() {
  AscentAeroUncertainty u;
  u.CA = {1.1, 0.02};
  u.CN = {0.9, 0.003};
  u.CS = {1.2, -0.002};
  u.Cm = {1.3, 0.004};
  u.Cl = {0.5, 0.0005};
  u.cp_shift_m = 0.25;
  return u;
}

}  // namespace

TEST_CASE("Small-alpha stack loads with uncertainty follow eq. 22 with the dispersed coefficients") {
  AscentAeroParameters p = constant_stack();
  p.uncertainty = stack_uncertainty();
  const AscentAero a(p);
  AirData air;
  air.mach = 1.5;
  air.alpha_rad = 0.03;
  air.beta_rad = -0.02;
  air.dynamic_pressure_Pa = 20000.0;
  const double qS = air.dynamic_pressure_Pa * p.reference_area_m2, l = p.reference_length_m;
  const Eigen::Vector3d cm(-7.0, 0.0, 0.0);  // on the axis: eq. 22 as printed
  const AeroLoads out = a.loads(air, cm, 0.0);
  // Hand arithmetic (Truth 3).
  const double CA = 1.1 * 0.3 + 0.02, CN = 0.9 * 3.0 * (0.03 - 0.01) + 0.003, CS = 1.2 * -3.0 * -0.02 - 0.002;
  check_close(out.F_body_N.x(), -CA * qS, kRoundoff);
  check_close(out.F_body_N.y(), CS * qS, kRoundoff);
  check_close(out.F_body_N.z(), -CN * qS, kRoundoff);
  // M_y = N (x_cp - x_cm) + Cm0' q S l with N = CN' q S (along -z), x_cp shifted by 0.25 m.
  check_close(out.M_cm_body_N_m.y(), CN * qS * (-9.0 + 0.25 - -7.0) + (1.3 * 0.02 + 0.004) * qS * l, kRoundoff);
  // M_z = F_y (x_cpS - x_cm).
  check_close(out.M_cm_body_N_m.z(), CS * qS * (-9.5 + 0.25 - -7.0), kRoundoff);
  check_close(out.M_cm_body_N_m.x(), (0.5 * 0.001 + 0.0005) * qS * l, kRoundoff);
}

TEST_CASE("The dispersed nodal lift-off model agrees with the dispersed small-alpha model at a small angle") {
  // One node at the small-alpha centre of pressure with SC_N slope CN_alpha S:
  // the nominal models agree to O(alpha^2) at small alpha (ascent_aero.h), so
  // the dispersed ones must too (the offsets act at the same centre).
  AscentAeroParameters s = constant_stack();
  s.alpha0_rad = Table::constant(0.0, "alpha0");
  s.Cm0 = Table::constant(0.0, "Cm0");
  s.x_cp_side_m = Table::constant(-9.0, "x_cp_side");
  s.CA = Table::constant(0.0, "CA");
  s.roll_moment_coefficient = 0.0;
  s.uncertainty = stack_uncertainty();
  const double S = s.reference_area_m2;
  LiftoffNodalAeroParameters n;
  n.reference_area_m2 = S;
  n.uncertainty = stack_uncertainty();
  LiftoffNode node;
  node.x_body_m = -9.0;
  const std::vector<double> at{0.0, 0.5};
  node.SC_N_m2 = Table("SC_N", {TableAxis{"alpha_total_rad", at, EdgePolicy::kClamp}}, {0.0, 3.0 * S * 0.5});
  node.SC_S_m2 = Table("SC_S", {TableAxis{"alpha_total_rad", at, EdgePolicy::kClamp}}, {0.0, 3.0 * S * 0.5});
  n.nodes = {node};
  const AscentAero small(s);
  const LiftoffNodalAero nodal(n);
  CHECK(nodal.normal_force_centre_m() == -9.0);
  AirData air;
  air.mach = 0.3;
  air.alpha_rad = 1e-4;
  air.beta_rad = 0.0;
  air.dynamic_pressure_Pa = 1000.0;
  const Eigen::Vector3d cm(-7.0, 0.0, 0.0);
  const AeroLoads a = small.loads(air, cm, 0.0);
  const AeroLoads b = nodal.loads(air, cm, 0.0);
  // [N] and [N m]: the models differ by O(alpha^2) = 1e-8 of q S (CN_alpha sin vs alpha) plus rounding.
  const double qS = air.dynamic_pressure_Pa * S;
  const double tolerance = 1e-6 * qS * 10.0;
  CHECK((a.F_body_N - b.F_body_N).norm() <= tolerance);
  CHECK((a.M_cm_body_N_m - b.M_cm_body_N_m).norm() <= tolerance);
  // The offsets are present (a nonzero normal force at 1e-4 rad dominated by offset_CN 0.003).
  CHECK(std::abs(b.F_body_N.z()) > 0.5 * 0.003 * qS);
}

}  // namespace rlvsim
