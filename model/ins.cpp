#include "model/ins.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/rigid_body.h"

namespace rlvsim {

namespace {

void require_per_axis(const Eigen::Vector3d& v, const std::string& name, double lower, bool strict) {
  for (int i = 0; i < 3; ++i) {
    const bool ok = std::isfinite(v[i]) && (strict ? v[i] > lower : v[i] >= lower);
    if (!ok) {
      throw std::invalid_argument("INS: " + name + "[" + std::to_string(i) + "] must be a finite number " +
                                  (strict ? "> " : ">= ") + std::to_string(lower) + ", got " +
                                  std::to_string(v[i]));
    }
  }
}

void require_finite(const Eigen::Vector3d& v, const std::string& name) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i])) {
      throw std::invalid_argument("INS: " + name + "[" + std::to_string(i) + "] must be finite");
    }
  }
}

/// The noise generator of one sensor triad, if configured; throws if a
/// standard deviation is set without a generator.
std::optional<SeededNoise> make_noise(const std::optional<SeededNoiseParameters>& generator,
                                      const Eigen::Vector3d& sigma, const std::string& sensor) {
  if (!generator) {
    if (sigma.cwiseAbs().maxCoeff() > 0.0) {
      throw std::invalid_argument("INS: " + sensor +
                                  " noise standard deviation is set but no noise generator is given");
    }
    return std::nullopt;
  }
  SeededNoiseParameters p = *generator;
  p.channels = 3;
  return SeededNoise(p);
}

}  // namespace

Ins::Ins(const InsParameters& p, StateLayout& layout) : parameters_(p) {
  const GyroParameters& g = p.gyro;
  require_per_axis(g.natural_frequency_rad_s, "gyro natural_frequency_rad_s", 0.0, true);
  require_per_axis(g.damping_ratio, "gyro damping_ratio", 0.0, true);
  require_finite(g.bias_rad_s, "gyro bias_rad_s");
  require_per_axis(g.scale_factor, "gyro scale_factor", -1.0, true);
  require_per_axis(g.noise_standard_deviation_rad_s, "gyro noise_standard_deviation_rad_s", 0.0, false);
  const AccelerometerParameters& a = p.accelerometer;
  require_finite(a.bias_m_s2, "accelerometer bias_m_s2");
  require_per_axis(a.scale_factor, "accelerometer scale_factor", -1.0, true);
  require_per_axis(a.noise_standard_deviation_m_s2, "accelerometer noise_standard_deviation_m_s2", 0.0, false);
  if (a.lag_time_constant_s) require_per_axis(*a.lag_time_constant_s, "accelerometer lag_time_constant_s", 0.0, true);
  if (!(p.nav_quaternion_norm_gain_1_s >= 0.0) || !std::isfinite(p.nav_quaternion_norm_gain_1_s)) {
    throw std::invalid_argument("INS: nav_quaternion_norm_gain_1_s must be a finite number >= 0");
  }
  gyro_noise_ = make_noise(g.noise, g.noise_standard_deviation_rad_s, "gyro");
  accelerometer_noise_ = make_noise(a.noise, a.noise_standard_deviation_m_s2, "accelerometer");

  // add_block rejects non-positive tolerances with the block's name.
  gyro_rate_ = layout.add_block(kGyroRateBlock, 3, "rad/s", p.gyro_rate_absolute_tolerance_rad_s);
  gyro_rate_dot_ = layout.add_block(kGyroRateDotBlock, 3, "rad/s^2", p.gyro_rate_dot_absolute_tolerance_rad_s2);
  nav_quaternion_ = layout.add_block(kNavQuaternionBlock, 4, "1", p.nav_quaternion_absolute_tolerance);
  if (a.lag_time_constant_s) {
    accel_lag_ = layout.add_block(kAccelLagBlock, 3, "m/s^2", p.accel_lag_absolute_tolerance_m_s2);
  }
}

Eigen::Vector3d Ins::gyro_input(double t_s, const Eigen::Vector3d& w) const {
  const GyroParameters& g = parameters_.gyro;
  Eigen::Vector3d w_m = (Eigen::Vector3d::Ones() + g.scale_factor).cwiseProduct(w) + g.bias_rad_s;
  if (gyro_noise_) {
    for (int i = 0; i < 3; ++i) w_m[i] += g.noise_standard_deviation_rad_s[i] * gyro_noise_->value(t_s, i);
  }
  return w_m;
}

Eigen::Vector3d Ins::accelerometer_input(double t_s, const Eigen::Vector3d& f) const {
  const AccelerometerParameters& a = parameters_.accelerometer;
  Eigen::Vector3d f_m = (Eigen::Vector3d::Ones() + a.scale_factor).cwiseProduct(f) + a.bias_m_s2;
  if (accelerometer_noise_) {
    for (int i = 0; i < 3; ++i) {
      f_m[i] += a.noise_standard_deviation_m_s2[i] * accelerometer_noise_->value(t_s, i);
    }
  }
  return f_m;
}

void Ins::derivatives(double t_s, std::span<const double> y, const Eigen::Vector3d& true_omega_body,
                      const Eigen::Vector3d& true_specific_force_body, std::span<double> ydot) const {
  const GyroParameters& g = parameters_.gyro;
  const Eigen::Vector3d w_s = gyro_rate_.vec<3>(y);
  const Eigen::Vector3d w_s_dot = gyro_rate_dot_.vec<3>(y);
  const Eigen::Vector3d w_m = gyro_input(t_s, true_omega_body);
  const Eigen::Vector3d wn = g.natural_frequency_rad_s;
  gyro_rate_.vec<3>(ydot) = w_s_dot;
  gyro_rate_dot_.vec<3>(ydot) =
      wn.cwiseProduct(wn).cwiseProduct(w_m - w_s) - 2.0 * g.damping_ratio.cwiseProduct(wn).cwiseProduct(w_s_dot);
  // Eq. 11 driven by the sensed rate, with the norm-keeping term.
  nav_quaternion_.vec<4>(ydot) =
      attitude_rate(nav_quaternion_.vec<4>(y), w_s, parameters_.nav_quaternion_norm_gain_1_s);
  if (const auto& tau = parameters_.accelerometer.lag_time_constant_s) {
    const Eigen::Vector3d f_m = accelerometer_input(t_s, true_specific_force_body);
    accel_lag_.vec<3>(ydot) = (f_m - accel_lag_.vec<3>(y)).cwiseQuotient(*tau);
  }
}

InsOutput Ins::sensed(double t_s, std::span<const double> y, const Eigen::Vector3d& true_specific_force_body,
                      const Eigen::Matrix3d& C_eci_to_ned, EulerAngles angles) const {
  InsOutput out;
  out.omega_body = gyro_rate_.vec<3>(y);
  out.specific_force_body = has_accelerometer_lag() ? Eigen::Vector3d(accel_lag_.vec<3>(y))
                                                    : accelerometer_input(t_s, true_specific_force_body);
  const Quaternion q = nav_quaternion_.vec<4>(y);
  out.q_eci_to_body = q / q.norm();
  out.C_eci_to_body = dcm_a_to_b(out.q_eci_to_body);
  if (angles == EulerAngles::kCompute) out.euler_ned = euler321_from_dcm(out.C_eci_to_body * C_eci_to_ned.transpose());
  return out;
}

void Ins::initial_state(std::span<double> y, const Quaternion& q_eci_to_body, const Eigen::Vector3d& omega_body,
                        const Eigen::Vector3d& specific_force_body) const {
  gyro_rate_.vec<3>(y) = omega_body;
  gyro_rate_dot_.vec<3>(y).setZero();
  nav_quaternion_.vec<4>(y) = q_eci_to_body / q_eci_to_body.norm();
  if (has_accelerometer_lag()) accel_lag_.vec<3>(y) = specific_force_body;
}

}  // namespace rlvsim
