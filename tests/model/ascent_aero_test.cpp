// Validates AscentAero (the small-alpha model of eq. 22) and LiftoffNodalAero
// (the nodal lift-off model of eq. 20-21) with its switch g-function.
//
// Truth: hand calculations of eq. 20-22 with simple tables (constants, or
// linear in Mach or in the total angle of attack so the interpolated value is
// known exactly), including the paper's moment arms (l_CG - X_CP) written out
// with the stations of this project (x forward from the nose tip, so
// l_CG - X_CP = x_cp - x_cm), the cross-product terms of an off-axis CM,
// and the closed-form total angle of attack and crossflow direction. The last
// test checks that the shipped data of the two ascent models agree for small
// angles, as their README claims (the nodal slopes are those of the small-alpha
// table at Mach 0.25).
//
// Tolerances: kRoundoff 1e-12 relative is rounding of a few products and
// sums. kModelAgreement 1 %: at 0.5 deg the crossflow term of the nodal data
// (sum Cdc A sin^2 alpha) adds about 0.75 alpha[rad] = 0.65 % to the slope.

#include "model/ascent_aero.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "sim/config/aero_config.h"

namespace rlvsim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
/// [-] relative rounding of the hand formulas.
constexpr double kRoundoff = 1e-12;
/// [-] relative agreement of the two shipped models' small-angle slopes (file comment).
constexpr double kModelAgreement = 0.01;

AirData air_at(double mach, double alpha_rad, double beta_rad, double q_Pa) {
  AirData a;
  a.mach = mach;
  a.alpha_rad = alpha_rad;
  a.beta_rad = beta_rad;
  a.dynamic_pressure_Pa = q_Pa;
  a.airspeed_m_s = 100.0;
  return a;
}

AscentAeroParameters stack_constants() {
  AscentAeroParameters p;  // S = pi/4 m^2, l_ref = 1 m
  p.roll_moment_coefficient = 0.001;
  p.CA = Table::constant(0.9, "CA");
  p.CN_alpha_per_rad = Table::constant(30.0, "CN_alpha");
  p.alpha0_rad = Table::constant(1.0 * kRadPerDeg, "alpha0");
  p.Cm0 = Table::constant(-0.4, "Cm0");
  p.x_cp_normal_m = Table::constant(-6.25, "x_cp_normal");
  p.CS_beta_per_rad = Table::constant(-16.5, "CS_beta");
  p.x_cp_side_m = Table::constant(-8.1, "x_cp_side");
  return p;
}

Table angle_table(const std::string& name, std::vector<double> values) {
  // Breakpoints 0, pi/2, pi: linear in between.
  return Table(name, {{"alpha_total_rad", {0.0, std::numbers::pi / 2, std::numbers::pi}}}, std::move(values));
}

LiftoffNodalAeroParameters three_nodes() {
  LiftoffNodalAeroParameters p;
  p.reference_length_m = 1.0;
  LiftoffNode nose;
  nose.x_body_m = -2.0;
  nose.SC_N_m2 = angle_table("SC_N nose", {0.0, 3.0, 0.0});
  nose.SC_S_m2 = angle_table("SC_S nose", {0.0, -2.0, 0.0});
  nose.SC_A_m2 = angle_table("SC_A nose", {0.5, 0.0, -0.5});
  LiftoffNode body;
  body.x_body_m = -9.0;
  body.SC_N_m2 = angle_table("SC_N body", {0.0, 6.0, 0.0});
  body.SC_S_m2 = angle_table("SC_S body", {0.0, -6.0, 0.0});
  LiftoffNode fins;
  fins.x_body_m = -15.0;
  fins.SC_N_m2 = angle_table("SC_N fins", {0.0, 1.5, 0.0});
  fins.SC_S_m2 = angle_table("SC_S fins", {0.0, -1.5, 0.0});
  fins.SC_r_m2 = Table::constant(0.01, "SC_r fins");
  p.nodes = {nose, body, fins};
  p.switch_criterion = LiftoffSwitchCriterion::kHeightAbovePad;
  p.switch_value = 100.0;
  return p;
}

}  // namespace

TEST_CASE("Eq. 22 forces and moments about a CM on the axis match the hand calculation") {
  const AscentAero model(stack_constants());
  const double q = 20000.0, S = std::numbers::pi / 4, l = 1.0;
  const double alpha = 2.0 * kRadPerDeg, beta = -1.0 * kRadPerDeg, RM = 150.0;
  const Eigen::Vector3d cm(-10.2, 0.0, 0.0);
  const AeroLoads L = model.loads(air_at(1.5, alpha, beta, q), cm, RM);
  const double N = 30.0 * (alpha - 1.0 * kRadPerDeg) * q * S;  // normal force, along -z
  const double Y = -16.5 * beta * q * S;                      // side force, along +y
  CHECK(L.F_body_N.x() == doctest::Approx(-0.9 * q * S).epsilon(kRoundoff));
  CHECK(L.F_body_N.y() == doctest::Approx(Y).epsilon(kRoundoff));
  CHECK(L.F_body_N.z() == doctest::Approx(-N).epsilon(kRoundoff));
  CHECK(Y > 0.0);  // beta < 0 (air from the left) pushes to the right
  // Paper: MAX = Cr Q S l + RM, MAY = FAZ (l_CG - X_CP) + Cm0 Q S l, MAZ = FAY (l_CG - Z_CY),
  // with FAZ = N and l_CG - X_CP = x_cp - x_cm (x forward; -6.25 + 10.2 = 3.95 m).
  CHECK(L.M_cm_body_N_m.x() == doctest::Approx(0.001 * q * S * l + RM).epsilon(kRoundoff));
  CHECK(L.M_cm_body_N_m.y() == doctest::Approx(N * 3.95 + -0.4 * q * S * l).epsilon(kRoundoff));
  CHECK(L.M_cm_body_N_m.z() == doctest::Approx(Y * (-8.1 + 10.2)).epsilon(kRoundoff));
}

TEST_CASE("A centre of pressure behind the CM gives a restoring pitching and yawing moment") {
  AscentAeroParameters p = stack_constants();
  p.Cm0 = Table::constant(0.0, "Cm0");
  p.alpha0_rad = Table::constant(0.0, "alpha0");
  p.roll_moment_coefficient = 0.0;
  const AscentAero model(p);
  const Eigen::Vector3d cm_ahead(-5.0, 0.0, 0.0);  // ahead of both centres of pressure
  const AeroLoads up = model.loads(air_at(0.8, 2.0 * kRadPerDeg, 0.0, 1e4), cm_ahead, 0.0);
  CHECK(up.M_cm_body_N_m.y() < 0.0);  // positive alpha: nose-down
  const AeroLoads side = model.loads(air_at(0.8, 0.0, 2.0 * kRadPerDeg, 1e4), cm_ahead, 0.0);
  CHECK(side.M_cm_body_N_m.z() > 0.0);  // positive beta: nose turns into the wind (to the right)
}

TEST_CASE("An off-axis CM adds the cross-product arms of the axial, normal and side forces") {
  const AscentAero model(stack_constants());
  const double q = 12000.0, S = std::numbers::pi / 4, l = 1.0;
  const double alpha = 1.5 * kRadPerDeg, beta = 0.5 * kRadPerDeg;
  const Eigen::Vector3d cm(-10.0, 0.02, 0.05);
  const AeroLoads L = model.loads(air_at(2.0, alpha, beta, q), cm, 0.0);
  const double Fx = -0.9 * q * S, Fy = -16.5 * beta * q * S, Fz = -30.0 * (alpha - kRadPerDeg) * q * S;
  // (r_cpN - r_cm) x [Fx, 0, Fz] + (r_cpS - r_cm) x [0, Fy, 0], r_cp on the axis.
  const double ax = -6.25 + 10.0, sx = -8.1 + 10.0, ry = -0.02, rz = -0.05;
  const double Mx = (ry * Fz - rz * 0.0) + (ry * 0.0 - rz * Fy) + 0.001 * q * S * l;
  const double My = (rz * Fx - ax * Fz) + (rz * 0.0 - sx * 0.0) + -0.4 * q * S * l;
  const double Mz = (ax * 0.0 - ry * Fx) + (sx * Fy - ry * 0.0);
  CHECK(L.M_cm_body_N_m.x() == doctest::Approx(Mx).epsilon(kRoundoff));
  CHECK(L.M_cm_body_N_m.y() == doctest::Approx(My).epsilon(kRoundoff));
  CHECK(L.M_cm_body_N_m.z() == doctest::Approx(Mz).epsilon(kRoundoff));
}

TEST_CASE("The stack coefficients are interpolated linearly in Mach") {
  AscentAeroParameters p = stack_constants();
  p.CA = Table("CA(mach)", {{"mach", {0.8, 1.2}}}, {0.9, 1.9});
  const AscentAero model(p);
  const double q = 1000.0, S = std::numbers::pi / 4;
  // Mach 0.9 is a quarter of the way: 0.9 + 0.25 (1.9 - 0.9) = 1.15; clamped below 0.8.
  CHECK(model.loads(air_at(0.9, 0.0, 0.0, q), Eigen::Vector3d::Zero(), 0.0).F_body_N.x() ==
        doctest::Approx(-1.15 * q * S).epsilon(kRoundoff));
  CHECK(model.loads(air_at(0.3, 0.0, 0.0, q), Eigen::Vector3d::Zero(), 0.0).F_body_N.x() ==
        doctest::Approx(-0.9 * q * S).epsilon(kRoundoff));
}

TEST_CASE("In the pitch plane the nodal forces and moments are the sums of eq. 20-21") {
  const LiftoffNodalAero model(three_nodes());
  const double q = 300.0;
  const Eigen::Vector3d cm(-10.2, 0.0, 0.0);
  const double alpha = 30.0 * kRadPerDeg;  // total angle 30 deg, phi = 0
  const AeroLoads L = model.loads(air_at(0.05, alpha, 0.0, q), cm, 0.0);
  // Tables linear on [0, 90 deg]: SC(30 deg) = SC(90 deg) / 3; SC_A nose: 0.5 (1 - 1/3).
  const double N1 = q * 1.0, N2 = q * 2.0, N3 = q * 0.5, A1 = q * 0.5 * (2.0 / 3.0);
  CHECK(L.F_body_N.x() == doctest::Approx(-A1).epsilon(kRoundoff));
  CHECK(L.F_body_N.y() == doctest::Approx(0.0).scale(q));
  CHECK(L.F_body_N.z() == doctest::Approx(-(N1 + N2 + N3)).epsilon(kRoundoff));
  // PM = sum N_i (X_cg - X_i) in the paper's aft distances = sum N_i (x_i - x_cm) here.
  const double PM = N1 * (-2.0 + 10.2) + N2 * (-9.0 + 10.2) + N3 * (-15.0 + 10.2);
  CHECK(L.M_cm_body_N_m.y() == doctest::Approx(PM).epsilon(kRoundoff));
  // RM = sum SC_r Q l_ref (the fins' 0.01 m^2).
  CHECK(L.M_cm_body_N_m.x() == doctest::Approx(q * 0.01 * 1.0).epsilon(kRoundoff));
}

TEST_CASE("On the pad a wind from the side gives the full crossflow side force and yawing moment") {
  const LiftoffNodalAero model(three_nodes());
  const double q = 60.0;  // 1/2 1.2 kg/m^3 (10 m/s)^2
  const Eigen::Vector3d cm(-10.2, 0.0, 0.0);
  // Vehicle at rest, air velocity along +y body: alpha = atan2(0, 0) = 0, beta = 90 deg.
  const AeroLoads L = model.loads(air_at(0.03, 0.0, std::numbers::pi / 2, q), cm, 50.0);
  const double S1 = q * -2.0, S2 = q * -6.0, S3 = q * -1.5;  // total angle 90 deg, phi = 90 deg
  CHECK(L.F_body_N.x() == doctest::Approx(0.0).scale(q));   // SC_A(90 deg) = 0
  CHECK(L.F_body_N.y() == doctest::Approx(S1 + S2 + S3).epsilon(kRoundoff));
  CHECK(L.F_body_N.z() == doctest::Approx(0.0).scale(q));
  // YM = sum S_i (x_i - x_cm); roll = RM input + fins' SC_r.
  CHECK(L.M_cm_body_N_m.z() ==
        doctest::Approx(S1 * (-2.0 + 10.2) + S2 * (-9.0 + 10.2) + S3 * (-15.0 + 10.2)).epsilon(kRoundoff));
  CHECK(L.M_cm_body_N_m.x() == doctest::Approx(50.0 + q * 0.01).epsilon(kRoundoff));
}

TEST_CASE("A crossflow between the planes splits by the aerodynamic roll angle") {
  const LiftoffNodalAero model(three_nodes());
  const double q = 100.0;
  // alpha = 90 deg, beta = 45 deg: u = 0, v = w = cos 45: total angle 90 deg, phi = 45 deg.
  const AeroLoads L =
      model.loads(air_at(0.03, std::numbers::pi / 2, std::numbers::pi / 4, q), Eigen::Vector3d(-10.2, 0, 0), 0.0);
  const double h = std::sqrt(0.5);
  CHECK(L.F_body_N.z() == doctest::Approx(-q * (3.0 + 6.0 + 1.5) * h).epsilon(kRoundoff));
  CHECK(L.F_body_N.y() == doctest::Approx(q * (-2.0 - 6.0 - 1.5) * h).epsilon(kRoundoff));
}

TEST_CASE("The switch g-function crosses zero at the configured height or time") {
  LiftoffNodalAeroParameters p = three_nodes();
  const LiftoffNodalAero by_height(p);
  CHECK(by_height.switch_g(50.0, 99.0) == doctest::Approx(-1.0));
  CHECK(by_height.switch_g(0.0, 101.5) == doctest::Approx(1.5));
  p.switch_criterion = LiftoffSwitchCriterion::kTimeSinceLiftoff;
  p.switch_value = 4.0;
  const LiftoffNodalAero by_time(p);
  CHECK(by_time.switch_g(3.5, 1000.0) == doctest::Approx(-0.5));
  CHECK(by_time.switch_g(4.0, 0.0) == 0.0);

  const AscentAero small(stack_constants());
  const AirData air = air_at(0.2, 10.0 * kRadPerDeg, 0.0, 500.0);
  const Eigen::Vector3d cm(-10.2, 0.0, 0.0);
  const Eigen::Vector3d F_nodal = by_time.loads(air, cm, 0.0).F_body_N;
  const Eigen::Vector3d F_small = small.loads(air, cm, 0.0).F_body_N;
  CHECK((F_nodal - F_small).norm() > 0.0);  // the two models differ here, so the dispatch is visible
  CHECK((ascent_aero_loads(AscentAeroMode::kLiftoffNodal, by_time, small, air, cm, 0.0).F_body_N - F_nodal).norm() ==
        0.0);
  CHECK((ascent_aero_loads(AscentAeroMode::kSmallAlpha, by_time, small, air, cm, 0.0).F_body_N - F_small).norm() ==
        0.0);
}

TEST_CASE("Nodal tables with a load at zero angle or on a wrong axis are refused") {
  LiftoffNodalAeroParameters p = three_nodes();
  p.nodes[1].SC_N_m2 = angle_table("SC_N body", {0.1, 6.0, 0.0});
  CHECK_THROWS_WITH_AS(LiftoffNodalAero{p}, doctest::Contains("node 1"), std::invalid_argument);
  LiftoffNodalAeroParameters r = three_nodes();
  r.nodes[2].SC_A_m2 = Table("SC_A fins", {{"alpha_total_deg", {0.0, 180.0}}}, {0.1, -0.1});
  CHECK_THROWS_WITH_AS(LiftoffNodalAero{r}, doctest::Contains("alpha_total_rad"), std::invalid_argument);
  LiftoffNodalAeroParameters e = three_nodes();
  e.nodes.clear();
  CHECK_THROWS_AS(LiftoffNodalAero{e}, std::invalid_argument);
  AscentAeroParameters s = stack_constants();
  s.CA = Table("CA(alpha_rad)", {{"alpha_rad", {0.0, 0.1}}}, {0.5, 0.6});
  CHECK_THROWS_WITH_AS(AscentAero{s}, doctest::Contains("expected (mach)"), std::invalid_argument);
}

TEST_CASE("The shipped lift-off and small-alpha data agree on the normal-force slope and its moment") {
  const nlohmann::json j = {{"small_alpha_table", "stack_small_alpha.csv"},
                            {"liftoff", {{"nodes_table", "stack_liftoff_nodes.csv"},
                                         {"switch", {{"height_above_pad_m", 100.0}}}}}};
  const ConfigNode node(j, "/ascent_aero");
  const AscentAeroConfig c = parse_ascent_aero(node, std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/aero");
  const AscentAero small(c.small_alpha);
  const LiftoffNodalAero nodal(c.liftoff);
  const double q = 1000.0, a1 = 0.25 * kRadPerDeg, a2 = 0.5 * kRadPerDeg;
  const Eigen::Vector3d cm(-10.216, 0.0, 0.0);  // lift-off CM, config/wbrv/mass/stack_mass_properties.csv
  auto slope = [&](const auto& model, int component, bool moment) {
    const AeroLoads L1 = model.loads(air_at(0.25, a1, 0.0, q), cm, 0.0);
    const AeroLoads L2 = model.loads(air_at(0.25, a2, 0.0, q), cm, 0.0);
    return moment ? (L2.M_cm_body_N_m[component] - L1.M_cm_body_N_m[component]) / (a2 - a1)
                  : (L2.F_body_N[component] - L1.F_body_N[component]) / (a2 - a1);
  };
  CHECK(slope(nodal, 2, false) == doctest::Approx(slope(small, 2, false)).epsilon(kModelAgreement));
  CHECK(slope(nodal, 1, true) == doctest::Approx(slope(small, 1, true)).epsilon(kModelAgreement));
  CHECK(slope(small, 1, true) > 0.0);  // the stack is statically unstable (README): nose-up with alpha
}

}  // namespace rlvsim
