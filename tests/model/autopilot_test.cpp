// Autopilot control law (paper section 3.11, model/autopilot.h).
// Truth:
//  - zero attitude error and zero rate give exactly zero demand;
//  - a single-axis attitude offset (3-2-1 angles differing in one angle only,
//    with the other two zero) is a rotation about that body axis by the
//    offset, so the error is that offset on that axis (definition), with the
//    sign of the paper's axes: nose up, right wing down, nose right positive;
//  - a large error: the frame rotation by angle theta about unit axis a,
//    C = cos(theta) I + (1 - cos theta) a a^T - sin(theta) [a x] (Rodrigues),
//    has the rotation vector theta a;
//  - the gains are linear in q between schedule breakpoints (hand);
//  - the error does not depend on the common reference frame (definition).
// Tolerance 1e-12: round-off on O(1) angles; demands compared relative to the
// gain times the error (1e-12).

#include <doctest/doctest.h>

#include <cmath>

#include "model/autopilot.h"
#include "model/rotation.h"

using namespace rlvsim;

namespace {

constexpr double kTol = 1e-12;  // round-off on O(1) angles

Table gain(const char* name, double at_0, double at_10k) {
  return Table(name, {TableAxis{"dynamic_pressure_Pa", {0.0, 10000.0}, EdgePolicy::kClamp}}, {at_0, at_10k});
}

AutopilotParameters params() {
  AutopilotParameters p;
  p.attitude_gain_roll = gain("Kr", 100.0, 300.0);
  p.attitude_gain_pitch = gain("Kp", 1000.0, 3000.0);
  p.attitude_gain_yaw = gain("Ky", 2000.0, 2000.0);
  p.rate_gain_roll = gain("Dr", 10.0, 30.0);
  p.rate_gain_pitch = gain("Dp", 500.0, 700.0);
  p.rate_gain_yaw = gain("Dy", 800.0, 800.0);
  return p;
}

}  // namespace

TEST_CASE("zero attitude error and zero rate give zero demand") {
  const Autopilot ap(params());
  AutopilotInputs in;
  in.C_ref_to_cmd = dcm_from_euler321(0.1, 0.4, 1.2);
  in.C_ref_to_body = in.C_ref_to_cmd;
  in.dynamic_pressure_Pa = 5000.0;
  const AutopilotOutput out = ap.demand(in);
  CHECK(out.attitude_error_body_rad.norm() < kTol);
  CHECK(out.moment_demand_body_N_m.norm() < kTol * 3000.0);
}

TEST_CASE("a positive pitch, roll or yaw error gives a positive demand on that axis only") {
  const Autopilot ap(params());
  AutopilotInputs in;
  in.dynamic_pressure_Pa = 0.0;  // gains 100, 1000, 2000 N m/rad
  const double d = 0.1;
  // Commanded nose 0.1 rad above the sensed pitch of 0.3 rad.
  in.C_ref_to_body = dcm_from_euler321(0.0, 0.3, 0.0);
  in.C_ref_to_cmd = dcm_from_euler321(0.0, 0.3 + d, 0.0);
  AutopilotOutput out = ap.demand(in);
  CHECK((out.attitude_error_body_rad - Eigen::Vector3d(0.0, d, 0.0)).norm() < kTol);
  CHECK(std::abs(out.moment_demand_body_N_m.y() - 1000.0 * d) < kTol * 1000.0);
  CHECK(out.moment_demand_body_N_m.y() > 0.0);
  // Right wing down by 0.1 rad more than sensed.
  in.C_ref_to_body = dcm_from_euler321(0.2, 0.0, 0.0);
  in.C_ref_to_cmd = dcm_from_euler321(0.2 + d, 0.0, 0.0);
  out = ap.demand(in);
  CHECK((out.attitude_error_body_rad - Eigen::Vector3d(d, 0.0, 0.0)).norm() < kTol);
  CHECK(std::abs(out.moment_demand_body_N_m.x() - 100.0 * d) < kTol * 100.0);
  // Nose 0.1 rad further right.
  in.C_ref_to_body = dcm_from_euler321(0.0, 0.0, 1.0);
  in.C_ref_to_cmd = dcm_from_euler321(0.0, 0.0, 1.0 + d);
  out = ap.demand(in);
  CHECK((out.attitude_error_body_rad - Eigen::Vector3d(0.0, 0.0, d)).norm() < kTol);
  CHECK(std::abs(out.moment_demand_body_N_m.z() - 2000.0 * d) < kTol * 2000.0);
}

TEST_CASE("a large attitude error is the rotation vector of the error rotation") {
  const Eigen::Vector3d a = Eigen::Vector3d(1.0, -2.0, 2.0) / 3.0;  // unit axis
  const double theta = 2.0;                                         // rad, ~115 deg
  const Eigen::Matrix3d C_body_to_cmd = std::cos(theta) * Eigen::Matrix3d::Identity() +
                                          (1.0 - std::cos(theta)) * a * a.transpose() - std::sin(theta) * skew(a);
  const Eigen::Matrix3d C_ref_to_body = dcm_from_euler321(0.3, -0.2, 2.5);
  const Eigen::Vector3d e = Autopilot::attitude_error(C_body_to_cmd * C_ref_to_body, C_ref_to_body);
  CHECK((e - theta * a).norm() < 1e-12);
}

TEST_CASE("the attitude error does not depend on the common reference frame") {
  const Eigen::Matrix3d C_cmd = dcm_from_euler321(0.05, 0.5, 1.0);
  const Eigen::Matrix3d C_body = dcm_from_euler321(-0.02, 0.45, 1.1);
  const Eigen::Matrix3d C_other_to_ref = dcm_from_euler321(1.0, -0.7, 2.0);
  const Eigen::Vector3d e1 = Autopilot::attitude_error(C_cmd, C_body);
  const Eigen::Vector3d e2 = Autopilot::attitude_error(C_cmd * C_other_to_ref, C_body * C_other_to_ref);
  CHECK((e1 - e2).norm() < kTol);
}

TEST_CASE("the gains are scheduled linearly in dynamic pressure and the rate feedback opposes the rate") {
  const Autopilot ap(params());
  // Hand: at q = 2500 Pa, a quarter of the way: Kp = 1000 + 0.25 * 2000 = 1500, Dp = 550.
  CHECK(ap.attitude_gains(2500.0).y() == doctest::Approx(1500.0).epsilon(1e-14));
  CHECK(ap.rate_gains(2500.0).y() == doctest::Approx(550.0).epsilon(1e-14));
  CHECK(ap.attitude_gains(20000.0).x() == doctest::Approx(300.0).epsilon(1e-14));  // clamped
  AutopilotInputs in;
  in.dynamic_pressure_Pa = 2500.0;
  in.omega_body_rad_s = Eigen::Vector3d(0.0, 0.2, 0.0);
  CHECK(ap.demand(in).moment_demand_body_N_m.y() == doctest::Approx(-550.0 * 0.2).epsilon(1e-14));
  in.omega_cmd_body_rad_s = in.omega_body_rad_s;  // tracking the commanded rate: no demand
  CHECK(ap.demand(in).moment_demand_body_N_m.norm() < kTol);
}

TEST_CASE("a negative gain is rejected, naming the table and the breakpoint") {
  AutopilotParameters p = params();
  p.rate_gain_yaw = gain("Dy", 800.0, -1.0);
  CHECK_THROWS_WITH_AS(Autopilot{p}, doctest::Contains("rate_gain_yaw"), std::invalid_argument);
}
