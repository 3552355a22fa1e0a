// Validates Ins (model/ins.h): the gyro dynamics, the accelerometer model,
// the navigation quaternion of eq. 11 and the sensed outputs, integrated with
// the project's CVODE integrator through a small OdeSystem wrapper.
//
// Truth (closed forms):
//  - Gyro step response. A gyro at rest (w_s = w_s' = 0) under a constant
//    input w_m = (1 + s) w + b follows w_s = w_m (1 - E(t)), where E solves
//    E'' + 2 zeta wn E' + wn^2 E = 0, E(0) = 1, E'(0) = 0:
//      zeta < 1: E = exp(-zeta wn t) (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t),
//                wd = wn sqrt(1 - zeta^2)
//      zeta = 1: E = exp(-wn t) (1 + wn t)
//      zeta > 1: E = (r2 exp(r1 t) - r1 exp(r2 t)) / (r2 - r1),
//                r1,2 = -wn (zeta -+ sqrt(zeta^2 - 1)).
//  - Attitude lag. A body spinning from t = 0 at a constant rate w about a
//    fixed axis n, with error-free gyros starting at rest and equal on every
//    axis: the sensed rate stays parallel to n, so q_nav is the rotation by
//    w (t - I(t)) about n while the truth is the rotation by w t, and the
//    attitude error is the rotation by -w I(t), with
//      I(t) = integral_0^t E = (2 zeta wn (1 - E(t)) - E'(t)) / wn^2
//    (integrate the equation of E once). Hence the lag 2 zeta w / wn as
//    t -> infinity, reached within w (2 zeta wn |E| + |E'|) / wn^2 <=
//    w (2 zeta + 1 / sqrt(1 - zeta^2)) exp(-zeta wn t) / wn.
//  - Accelerometer lag: f_s = f_m + (f_s(0) - f_m) exp(-t / tau).
//  - Bias and scale factor: the definitions w_m = (1 + s) w + b, f_m = (1 + s) f + b.
//  - Euler angles: a navigation quaternion built from known 3-2-1 angles w.r.t.
//    a known NED frame returns those angles (conventions of model/rotation.h,
//    pinned by tests/model/rotation_test.cpp).
//
// Tolerances: CVODE BDF at rtol 1e-10 with absolute tolerances 1e-12: global
// errors of a few hundred local tolerances on O(0.1..1) states are normal, so
// 1e-8 (rates, rad/s; specific force, m/s^2 relative) and 1e-9 rad (attitude)
// leave margin while a wrong damping or frequency term (an O(1e-2) change of
// the response) fails by orders of magnitude. Algebraic identities: 1e-15
// relative (round-off of one multiply-add) or exact.

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "model/ins.h"
#include "model/rotation.h"
#include "model/seeded_noise.h"
#include "model/state_layout.h"
#include "solvers/cvode_integrator.h"
#include "solvers/ode_system.h"

namespace rlvsim {
namespace {

constexpr double kRateTolerance = 1e-8;      // [rad/s] integrated gyro rates (file comment)
constexpr double kAttitudeTolerance = 1e-9;  // [rad] integrated attitude error
constexpr double kAlgebraic = 1e-15;         // [-] relative, one multiply-add of round-off

/// The INS alone as an OdeSystem, driven by given true rate and specific force.
class InsSystem final : public OdeSystem {
 public:
  using Signal = std::function<Eigen::Vector3d(double)>;
  InsSystem(const Ins& ins, const StateLayout& layout, Signal omega, Signal force)
      : ins_(ins), layout_(layout), omega_(std::move(omega)), force_(std::move(force)) {}
  std::size_t size() const override { return layout_.size(); }
  RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override {
    ins_.derivatives(t, y, omega_(t), force_(t), ydot);
    return RhsStatus::kOk;
  }
  std::vector<double> absolute_tolerances() const override { return layout_.absolute_tolerances(); }
  const std::vector<EventSpec>& events() const override { return events_; }
  void event_functions(double, std::span<const double>, std::span<double>) const override {}

 private:
  const Ins& ins_;
  const StateLayout& layout_;
  Signal omega_, force_;
  std::vector<EventSpec> events_;
};

struct Rows final : OutputSink {
  std::vector<double> t;
  std::vector<std::vector<double>> y;
  void on_output(double time, std::span<const double> row) override {
    t.push_back(time);
    y.emplace_back(row.begin(), row.end());
  }
  void on_event(const std::string&, double, std::span<const double>) override {}
};

Rows integrate(const Ins& ins, const StateLayout& layout, std::vector<double>& y, double t_end,
               double interval, InsSystem::Signal omega, InsSystem::Signal force) {
  InsSystem system(ins, layout, std::move(omega), std::move(force));
  IntegratorSettings settings;
  settings.kind = IntegratorKind::kBdf;
  settings.rtol = 1e-10;
  settings.output_interval = interval;
  CvodeIntegrator integrator(settings);
  Rows rows;
  const RunResult result = integrator.integrate(system, 0.0, y, t_end, rows);
  REQUIRE_MESSAGE(result.success, result.message);
  return rows;
}

/// Tight absolute tolerances so that rtol governs (see the file comment).
InsParameters tight(InsParameters p) {
  p.gyro_rate_absolute_tolerance_rad_s = 1e-12;
  p.gyro_rate_dot_absolute_tolerance_rad_s2 = 1e-12;
  p.nav_quaternion_absolute_tolerance = 1e-12;
  p.accel_lag_absolute_tolerance_m_s2 = 1e-12;
  return p;
}

/// E(t) and E'(t) of the file comment.
struct Decay {
  double E, E_dot;
};
Decay second_order_decay(double wn, double zeta, double t) {
  if (zeta < 1.0) {
    const double root = std::sqrt(1.0 - zeta * zeta), wd = wn * root, ex = std::exp(-zeta * wn * t);
    return {ex * (std::cos(wd * t) + zeta / root * std::sin(wd * t)), -wn / root * ex * std::sin(wd * t)};
  }
  if (zeta == 1.0) {
    const double ex = std::exp(-wn * t);
    return {ex * (1.0 + wn * t), -wn * wn * t * ex};
  }
  const double root = std::sqrt(zeta * zeta - 1.0);
  const double r1 = -wn * (zeta - root), r2 = -wn * (zeta + root);
  const double e1 = std::exp(r1 * t), e2 = std::exp(r2 * t);
  return {(r2 * e1 - r1 * e2) / (r2 - r1), r1 * r2 * (e1 - e2) / (r2 - r1)};
}

Quaternion axis_angle(const Eigen::Vector3d& n, double angle_rad) {
  return Quaternion(std::cos(0.5 * angle_rad), n.x() * std::sin(0.5 * angle_rad), n.y() * std::sin(0.5 * angle_rad),
                    n.z() * std::sin(0.5 * angle_rad));
}

Quaternion conjugate(const Quaternion& q) { return Quaternion(q[0], -q[1], -q[2], -q[3]); }

TEST_CASE("a gyro at rest follows the analytic second-order step response to a constant rate, bias and scale factor included") {
  InsParameters p;
  p.gyro.natural_frequency_rad_s = Eigen::Vector3d(50.0, 80.0, 30.0);
  p.gyro.damping_ratio = Eigen::Vector3d(0.5, 1.0, 2.0);  // under-, critically and over-damped
  p.gyro.bias_rad_s = Eigen::Vector3d(0.01, -0.02, 0.005);
  p.gyro.scale_factor = Eigen::Vector3d(0.05, -0.1, 0.02);
  StateLayout layout;
  const Ins ins(tight(p), layout);
  const Eigen::Vector3d w(0.1, -0.2, 0.3);  // [rad/s] true rate, constant
  const Eigen::Vector3d w_m = (Eigen::Vector3d::Ones() + p.gyro.scale_factor).cwiseProduct(w) + p.gyro.bias_rad_s;
  std::vector<double> y(layout.size(), 0.0);
  ins.nav_quaternion_block().vec<4>(std::span<double>(y)) = Quaternion(1, 0, 0, 0);
  const Rows rows = integrate(ins, layout, y, 1.0, 0.005, [&](double) { return w; },
                              [](double) { return Eigen::Vector3d::Zero(); });
  double largest_error = 0.0;
  for (std::size_t r = 0; r < rows.t.size(); ++r) {
    const auto w_s = ins.gyro_rate_block().vec<3>(std::span<const double>(rows.y[r]));
    const auto w_s_dot = ins.gyro_rate_dot_block().vec<3>(std::span<const double>(rows.y[r]));
    for (int i = 0; i < 3; ++i) {
      const Decay d = second_order_decay(p.gyro.natural_frequency_rad_s[i], p.gyro.damping_ratio[i], rows.t[r]);
      largest_error = std::max(largest_error, std::abs(w_s[i] - w_m[i] * (1.0 - d.E)));
      // w_s' = -w_m E'; scaled by 1/wn to compare in rad/s.
      largest_error = std::max(largest_error,
                               std::abs(w_s_dot[i] + w_m[i] * d.E_dot) / p.gyro.natural_frequency_rad_s[i]);
    }
  }
  CHECK(largest_error < kRateTolerance);
  // After 1 s every axis has settled on the biased, scaled rate (slowest
  // decay: exp(-30 (2 - sqrt 3) 1) = 3e-4 of 0.3 rad/s on the over-damped axis).
  const auto w_final = ins.gyro_rate_block().vec<3>(std::span<const double>(y));
  CHECK((Eigen::Vector3d(w_final) - w_m).cwiseAbs().maxCoeff() < 2e-4);
}

TEST_CASE("with error-free fast gyros the navigation attitude lags a constant-rate rotation by the analytic 2 zeta w / wn") {
  InsParameters p;
  const double wn = 2.0 * std::numbers::pi * 50.0, zeta = 0.7;  // [rad/s], [-] a fast gyro
  p.gyro.natural_frequency_rad_s = Eigen::Vector3d::Constant(wn);
  p.gyro.damping_ratio = Eigen::Vector3d::Constant(zeta);
  StateLayout layout;
  const Ins ins(tight(p), layout);
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 2.0, 3.0).normalized();
  const double w = 0.5;  // [rad/s] spin rate, from t = 0 on
  const Quaternion q0 = quaternion_from_dcm(dcm_from_euler321(0.3, -0.2, 1.0));  // q_eci_to_body at t = 0
  std::vector<double> y(layout.size(), 0.0);
  ins.initial_state(y, q0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());  // gyros at rest
  const double t_end = 2.0;
  const Rows rows = integrate(ins, layout, y, t_end, 0.002, [&](double) { return Eigen::Vector3d(w * n); },
                              [](double) { return Eigen::Vector3d::Zero(); });
  double largest_error = 0.0, largest_off_axis = 0.0;
  for (std::size_t r = 0; r < rows.t.size(); ++r) {
    const double t = rows.t[r];
    const Quaternion q_true = quaternion_multiply(q0, axis_angle(n, w * t));
    const InsOutput s = ins.sensed(t, rows.y[r], Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    // Error rotation from the true body to the navigation body frame.
    const Quaternion dq = quaternion_multiply(conjugate(q_true), s.q_eci_to_body);
    const Eigen::Vector3d rotation_vector = 2.0 * std::atan2(dq.tail<3>().norm(), dq[0]) *
                                            (dq.tail<3>().norm() > 0 ? Eigen::Vector3d(dq.tail<3>().normalized())
                                                                     : Eigen::Vector3d::Zero());
    const Decay d = second_order_decay(wn, zeta, t);
    const double lag = w * (2.0 * zeta * wn * (1.0 - d.E) - d.E_dot) / (wn * wn);
    largest_error = std::max(largest_error, std::abs(rotation_vector.dot(n) + lag));
    largest_off_axis = std::max(largest_off_axis, (rotation_vector - rotation_vector.dot(n) * n).norm());
  }
  CHECK(largest_error < kAttitudeTolerance);
  CHECK(largest_off_axis < kAttitudeTolerance);
  // The lag bound of the file comment at t_end: w (2 zeta + 1/sqrt(1 - zeta^2))
  // exp(-zeta wn t_end) / wn is below 1e-190 rad, so the final lag is 2 zeta w / wn
  // = 2.228e-3 rad to integration accuracy.
  const Quaternion q_true_end = quaternion_multiply(q0, axis_angle(n, w * t_end));
  const InsOutput s_end = ins.sensed(t_end, y, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  const Quaternion dq_end = quaternion_multiply(conjugate(q_true_end), s_end.q_eci_to_body);
  const double lag_end = 2.0 * std::asin(dq_end.tail<3>().norm());
  CHECK(std::abs(lag_end - 2.0 * zeta * w / wn) < kAttitudeTolerance);
  CHECK(lag_end > 2e-3);  // the lag is real: a test of nothing would see 0
}

TEST_CASE("started with sensed = true at a constant rate, error-free gyros keep the navigation attitude on the truth") {
  InsParameters p;
  StateLayout layout;
  const Ins ins(tight(p), layout);
  const Eigen::Vector3d omega(0.05, -0.3, 0.2);  // [rad/s]
  const Quaternion q0 = quaternion_from_dcm(dcm_from_euler321(-0.4, 0.7, 2.5));
  std::vector<double> y(layout.size(), 0.0);
  ins.initial_state(y, 2.0 * q0, omega, Eigen::Vector3d::Zero());  // helper normalises q
  const Rows rows = integrate(ins, layout, y, 10.0, 0.5, [&](double) { return omega; },
                              [](double) { return Eigen::Vector3d::Zero(); });
  double largest_error = 0.0;
  for (std::size_t r = 0; r < rows.t.size(); ++r) {
    const Quaternion q_true = quaternion_multiply(q0, axis_angle(omega.normalized(), omega.norm() * rows.t[r]));
    const InsOutput s = ins.sensed(rows.t[r], rows.y[r], Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    const Quaternion dq = quaternion_multiply(conjugate(q_true), s.q_eci_to_body);
    largest_error = std::max(largest_error, 2.0 * dq.tail<3>().norm());
    CHECK((s.omega_body - omega).norm() < kRateTolerance);
  }
  // 3.6 rad turned in 10 s: the neutral attitude error grows with every step,
  // so this long run is held to 10 kAttitudeTolerance (measured 2e-9 rad).
  CHECK(largest_error < 10.0 * kAttitudeTolerance);
}

TEST_CASE("gyro and accelerometer bias and scale factor appear exactly in the sensor inputs and equilibria") {
  InsParameters p;
  p.gyro.bias_rad_s = Eigen::Vector3d(1e-3, -2e-3, 3e-3);
  p.gyro.scale_factor = Eigen::Vector3d(1e-2, 2e-2, -3e-2);
  p.accelerometer.bias_m_s2 = Eigen::Vector3d(0.05, -0.1, 0.2);
  p.accelerometer.scale_factor = Eigen::Vector3d(-4e-3, 5e-3, 6e-3);
  StateLayout layout;
  const Ins ins(p, layout);
  CHECK_FALSE(ins.has_accelerometer_lag());
  CHECK_FALSE(layout.has_block("accel_lag"));
  const Eigen::Vector3d w(0.2, -0.1, 0.4), f(30.0, -2.0, -9.0);
  const Eigen::Vector3d w_m(1.01 * 0.2 + 1e-3, 1.02 * -0.1 - 2e-3, 0.97 * 0.4 + 3e-3);
  const Eigen::Vector3d f_m(0.996 * 30.0 + 0.05, 1.005 * -2.0 - 0.1, 1.006 * -9.0 + 0.2);
  CHECK((ins.gyro_input(0.0, w) - w_m).cwiseAbs().maxCoeff() <= kAlgebraic * w_m.cwiseAbs().maxCoeff());
  // Without a lag the accelerometer is algebraic: sensed = input.
  std::vector<double> y(layout.size(), 0.0);
  ins.initial_state(y, Quaternion(1, 0, 0, 0), w_m, f);
  const InsOutput s = ins.sensed(0.0, y, f, Eigen::Matrix3d::Identity());
  CHECK((s.specific_force_body - f_m).cwiseAbs().maxCoeff() <= kAlgebraic * f_m.cwiseAbs().maxCoeff());
  // A gyro holding the biased, scaled rate is at rest: its derivatives vanish.
  std::vector<double> ydot(layout.size(), 0.0);
  ins.gyro_rate_block().vec<3>(std::span<double>(y)) = ins.gyro_input(0.0, w);
  ins.derivatives(0.0, y, w, f, ydot);
  CHECK(Eigen::Vector3d(ins.gyro_rate_block().vec<3>(std::span<const double>(ydot))).norm() == 0.0);
  CHECK(Eigen::Vector3d(ins.gyro_rate_dot_block().vec<3>(std::span<const double>(ydot))).norm() == 0.0);
  CHECK(s.omega_body == w_m);  // the sensed rate is the gyro state, set to w_m above
}

TEST_CASE("a lagged accelerometer started at the true force approaches the biased, scaled force exponentially") {
  InsParameters p;
  p.accelerometer.bias_m_s2 = Eigen::Vector3d(0.1, 0.2, -0.3);
  p.accelerometer.scale_factor = Eigen::Vector3d(0.01, -0.02, 0.03);
  p.accelerometer.lag_time_constant_s = Eigen::Vector3d(0.01, 0.02, 0.05);
  StateLayout layout;
  const Ins ins(tight(p), layout);
  REQUIRE(layout.block("accel_lag").size == 3);
  const Eigen::Vector3d f(20.0, -5.0, -9.80665);  // [m/s^2] constant true specific force
  const Eigen::Vector3d f_m = ins.accelerometer_input(0.0, f);
  std::vector<double> y(layout.size(), 0.0);
  ins.initial_state(y, Quaternion(1, 0, 0, 0), Eigen::Vector3d::Zero(), f);
  const Rows rows = integrate(ins, layout, y, 0.3, 0.005, [](double) { return Eigen::Vector3d::Zero(); },
                              [&](double) { return f; });
  double largest_error = 0.0;
  for (std::size_t r = 0; r < rows.t.size(); ++r) {
    // The true force passed here must be ignored with a lag.
    const InsOutput s = ins.sensed(rows.t[r], rows.y[r], Eigen::Vector3d::Constant(1e6), Eigen::Matrix3d::Identity());
    for (int i = 0; i < 3; ++i) {
      const double truth = f_m[i] + (f[i] - f_m[i]) * std::exp(-rows.t[r] / (*p.accelerometer.lag_time_constant_s)[i]);
      largest_error = std::max(largest_error, std::abs(s.specific_force_body[i] - truth) / f.norm());
    }
  }
  CHECK(largest_error < kRateTolerance);
}

TEST_CASE("the sensed Euler angles are the 3-2-1 angles of the navigation attitude w.r.t. the given NED frame") {
  InsParameters p;
  StateLayout layout;
  const Ins ins(p, layout);
  const double roll = 0.4, pitch = -0.3, yaw = 2.0;  // [rad]
  // An NED frame at latitude 0.5 rad, longitude 1.2 rad of an Earth rotated by
  // 0.7 rad: C_eci_to_ned = R2(-lat - pi/2) R3(lon + 0.7) (model/rotation.h frame rotations).
  const Eigen::Matrix3d C_eci_to_ned = frame_rotation(2, -0.5 - std::numbers::pi / 2) * frame_rotation(3, 1.2 + 0.7);
  const Eigen::Matrix3d C_eci_to_body = dcm_from_euler321(roll, pitch, yaw) * C_eci_to_ned;
  std::vector<double> y(layout.size(), 0.0);
  ins.nav_quaternion_block().vec<4>(std::span<double>(y)) = 1.01 * quaternion_from_dcm(C_eci_to_body);  // |q| != 1
  const InsOutput s = ins.sensed(0.0, y, Eigen::Vector3d::Zero(), C_eci_to_ned);
  const double kAngles = 1e-12;  // [rad] round-off through DCM, quaternion and back
  CHECK(std::abs(s.euler_ned[0] - roll) < kAngles);
  CHECK(std::abs(s.euler_ned[1] - pitch) < kAngles);
  CHECK(std::abs(s.euler_ned[2] - yaw) < kAngles);
  CHECK(std::abs(s.q_eci_to_body.norm() - 1.0) < kAngles);
}

TEST_CASE("derivatives write only the INS blocks and the INS declares exactly its blocks") {
  StateLayout layout;
  const StateBlock other = layout.add_block("position_eci", 3, "m", 1e-4);
  InsParameters p;
  p.accelerometer.lag_time_constant_s = Eigen::Vector3d::Constant(0.01);
  const Ins ins(p, layout);
  CHECK(layout.block("gyro_rate").size == 3);
  CHECK(layout.block("gyro_rate_dot").size == 3);
  CHECK(layout.block("nav_quaternion").size == 4);
  CHECK(layout.block("accel_lag").size == 3);
  CHECK(layout.size() == 16);
  std::vector<double> y(layout.size(), 0.1), ydot(layout.size(), -7.0);
  ins.derivatives(0.0, y, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1, 2, 3), ydot);
  for (std::size_t i = 0; i < other.size; ++i) CHECK(ydot[other.offset + i] == -7.0);
  // A second INS in the same layout is refused (duplicate block names).
  CHECK_THROWS_AS(Ins(p, layout), std::invalid_argument);
}

TEST_CASE("gyro noise enters as sigma times the seeded noise channel of each axis") {
  InsParameters p;
  SeededNoiseParameters generator;
  generator.seed = 99;
  generator.sample_interval_s = 0.05;
  generator.duration_s = 100.0;
  p.gyro.noise = generator;
  p.gyro.noise_standard_deviation_rad_s = Eigen::Vector3d(1e-3, 2e-3, 3e-3);
  StateLayout layout;
  const Ins ins(p, layout);
  generator.channels = 3;
  const SeededNoise reference(generator);
  for (double t : {0.0, 0.013, 7.31, 55.5}) {
    const Eigen::Vector3d noise = ins.gyro_input(t, Eigen::Vector3d::Zero());
    for (int i = 0; i < 3; ++i) CHECK(noise[i] == p.gyro.noise_standard_deviation_rad_s[i] * reference.value(t, i));
  }
}

TEST_CASE("impossible INS parameters are refused with the parameter and axis named") {
  StateLayout layout;
  InsParameters p;
  p.gyro.natural_frequency_rad_s[1] = 0.0;
  CHECK_THROWS_WITH_AS(Ins(p, layout), doctest::Contains("natural_frequency_rad_s[1]"), std::invalid_argument);
  p = InsParameters{};
  p.gyro.damping_ratio[2] = -0.1;
  CHECK_THROWS_WITH_AS(Ins(p, layout), doctest::Contains("damping_ratio[2]"), std::invalid_argument);
  p = InsParameters{};
  p.accelerometer.lag_time_constant_s = Eigen::Vector3d(0.01, 0.0, 0.01);
  CHECK_THROWS_WITH_AS(Ins(p, layout), doctest::Contains("lag_time_constant_s[1]"), std::invalid_argument);
  p = InsParameters{};
  p.accelerometer.noise_standard_deviation_m_s2 = Eigen::Vector3d(0.0, 0.01, 0.0);
  CHECK_THROWS_WITH_AS(Ins(p, layout), doctest::Contains("no noise generator"), std::invalid_argument);
  CHECK(layout.size() == 0);  // nothing declared by a refused INS
}

TEST_CASE("the sensed DCM is that of the sensed quaternion, and skipping the Euler angles changes nothing else") {
  InsParameters p;
  p.accelerometer.lag_time_constant_s = Eigen::Vector3d::Constant(0.01);
  StateLayout layout;
  const Ins ins(p, layout);
  std::vector<double> y(layout.size(), 0.0);
  const std::span<double> ys(y);
  ins.gyro_rate_block().vec<3>(ys) = Eigen::Vector3d(0.01, -0.02, 0.03);
  ins.nav_quaternion_block().vec<4>(ys) = 1.01 * quaternion_from_dcm(dcm_from_euler321(0.4, -0.3, 2.0));  // |q| != 1
  const Eigen::Matrix3d C_eci_to_ned = frame_rotation(2, -0.5 - std::numbers::pi / 2) * frame_rotation(3, 1.9);
  const InsOutput full = ins.sensed(0.0, y, Eigen::Vector3d::Zero(), C_eci_to_ned);
  const InsOutput skipped = ins.sensed(0.0, y, Eigen::Vector3d::Zero(), C_eci_to_ned, EulerAngles::kSkip);
  CHECK(full.C_eci_to_body == dcm_a_to_b(full.q_eci_to_body));
  CHECK(full.euler_ned == euler321_from_dcm(full.C_eci_to_body * C_eci_to_ned.transpose()));
  CHECK(skipped.euler_ned == Eigen::Vector3d::Zero());
  CHECK(skipped.C_eci_to_body == full.C_eci_to_body);
  CHECK(skipped.q_eci_to_body == full.q_eci_to_body);
  CHECK(skipped.omega_body == full.omega_body);
  CHECK(skipped.specific_force_body == full.specific_force_body);
}

}  // namespace
}  // namespace rlvsim
