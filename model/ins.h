#pragma once
// Ins: the inertial navigation system of paper section 3.9 -- rate gyros with
// second-order dynamics, accelerometers with bias, scale factor and an optional
// first-order lag, and a navigation quaternion integrated from the sensed
// rates with eq. 11.
//
// Equations (per body axis i, all vectors in body axes):
//   gyro input      w_m,i = (1 + s_g,i) w_i + b_g,i + sigma_g,i n_g,i(t)
//   gyro dynamics   w_s,i'' = wn_i^2 (w_m,i - w_s,i) - 2 zeta_i wn_i w_s,i'
//                   (states "gyro_rate" = w_s, "gyro_rate_dot" = w_s')
//   accel input     f_m,i = (1 + s_a,i) f_i + b_a,i + sigma_a,i n_a,i(t)
//   accel output    f_s = f_m                      (no lag), or
//                   f_s,i' = (f_m,i - f_s,i) / tau_i   (state "accel_lag" = f_s)
//   navigation      q_nav' = 1/2 [E(q_nav)] w_s + k (1 - |q_nav|^2) q_nav
//                   (eq. 11 plus the norm-keeping term of model/rigid_body.h;
//                    state "nav_quaternion" = q_nav, the sensed q_eci_to_body)
//   attitude        C_ned_to_body = C_eci_to_body(q_nav / |q_nav|) C_eci_to_ned^T,
//                   sensed Euler angles = 3-2-1 angles of C_ned_to_body.
// n_g and n_a are unit-variance SeededNoise channels (model/seeded_noise.h).
//
// Inputs: w = omega_body [rad/s], the true body rate relative to ECI in body
// axes (what a strapdown gyro senses); f = specific_force_body [m/s^2], the true
// non-gravitational acceleration (aero, thrust, RCS forces / mass) in body axes
// at the IMU; t [s] for the noise; C_eci_to_ned for the Euler output.
// Outputs (InsOutput): sensed omega_body, specific_force_body, q_eci_to_body
// (normalised) and euler_ned [roll, pitch, yaw].
//
// Parameters (InsParameters, config /ins/..., see sim/config/navigation_config.h):
// per axis natural frequency wn > 0 [rad/s], damping zeta > 0 [-], bias, scale
// factor s > -1 (fractional error, 0 = perfect), noise standard deviation >= 0;
// lag time constant tau > 0 [s] (optional: absent means no lag and no state);
// norm gain k >= 0 [1/s]; absolute tolerances of the state blocks.
//
// State blocks (declared by the constructor in the StateLayout passed in, kept
// as StateBlock handles): gyro_rate 3 [rad/s], gyro_rate_dot 3 [rad/s^2],
// nav_quaternion 4 [1], accel_lag 3 [m/s^2] (only with a lag).
//
// Purity: every method is const and writes only its output arguments;
// derivatives() writes only the INS blocks of ydot. No discrete logic.
//
// Assumptions and limits: the IMU sits at the centre of mass with its axes
// along the body axes (the caller passes the specific force there; a lever
// arm or misalignment is the caller's to add); gyro axes are independent (no
// cross-coupling, no g-sensitivity); no saturation or quantisation; no
// translational navigation (sensed position and velocity are not integrated).
// With noise, CVODE must resolve the noise sample interval (see seeded_noise.h).

#include <cstddef>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "model/rotation.h"
#include "model/seeded_noise.h"
#include "model/state_layout.h"

namespace rlvsim {

struct GyroParameters {
  Eigen::Vector3d natural_frequency_rad_s = Eigen::Vector3d::Constant(125.66370614359172);  ///< [rad/s] wn (20 Hz)
  Eigen::Vector3d damping_ratio = Eigen::Vector3d::Constant(0.7);  ///< [-] zeta
  Eigen::Vector3d bias_rad_s = Eigen::Vector3d::Zero();            ///< [rad/s] b_g
  Eigen::Vector3d scale_factor = Eigen::Vector3d::Zero();          ///< [-] s_g, fractional
  Eigen::Vector3d noise_standard_deviation_rad_s = Eigen::Vector3d::Zero();  ///< [rad/s] sigma_g
  std::optional<SeededNoiseParameters> noise;  ///< generator (channels set to 3); required if any sigma_g > 0
};

struct AccelerometerParameters {
  Eigen::Vector3d bias_m_s2 = Eigen::Vector3d::Zero();    ///< [m/s^2] b_a
  Eigen::Vector3d scale_factor = Eigen::Vector3d::Zero();  ///< [-] s_a, fractional
  std::optional<Eigen::Vector3d> lag_time_constant_s;      ///< [s] tau; absent = no lag, no state
  Eigen::Vector3d noise_standard_deviation_m_s2 = Eigen::Vector3d::Zero();  ///< [m/s^2] sigma_a
  std::optional<SeededNoiseParameters> noise;  ///< generator (channels set to 3); required if any sigma_a > 0
};

struct InsParameters {
  GyroParameters gyro;
  AccelerometerParameters accelerometer;
  double nav_quaternion_norm_gain_1_s = 1.0;  ///< [1/s] k, as /solver/quaternion_norm_gain_1_s
  double gyro_rate_absolute_tolerance_rad_s = 1e-10;       ///< [rad/s] CVODE atol of gyro_rate
  double gyro_rate_dot_absolute_tolerance_rad_s2 = 1e-8;   ///< [rad/s^2] atol of gyro_rate_dot
  double nav_quaternion_absolute_tolerance = 1e-10;        ///< [1] atol of nav_quaternion
  double accel_lag_absolute_tolerance_m_s2 = 1e-8;         ///< [m/s^2] atol of accel_lag
};

/// What the INS delivers to guidance and autopilot.
struct InsOutput {
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();           ///< [rad/s] sensed rate w.r.t. ECI, body axes
  Eigen::Vector3d specific_force_body = Eigen::Vector3d::Zero();  ///< [m/s^2] sensed specific force, body axes
  Quaternion q_eci_to_body = Quaternion(1.0, 0.0, 0.0, 0.0);      ///< [1] navigation attitude, normalised
  Eigen::Matrix3d C_eci_to_body = Eigen::Matrix3d::Identity();  ///< dcm_a_to_b(q_eci_to_body), for the autopilot
  Eigen::Vector3d euler_ned = Eigen::Vector3d::Zero();            ///< [rad] roll, pitch, yaw (3-2-1) w.r.t. NED
};

class Ins {
 public:
  static constexpr const char* kGyroRateBlock = "gyro_rate";
  static constexpr const char* kGyroRateDotBlock = "gyro_rate_dot";
  static constexpr const char* kNavQuaternionBlock = "nav_quaternion";
  static constexpr const char* kAccelLagBlock = "accel_lag";

  /// Validates the parameters (std::invalid_argument naming the parameter and
  /// axis), draws the noise records and declares the state blocks in layout.
  Ins(const InsParameters& parameters, StateLayout& layout);

  /// Writes d/dt of the INS blocks into ydot (nothing else), for the true body
  /// rate omega_body [rad/s] and specific force specific_force_body [m/s^2] at t [s].
  void derivatives(double t_s, std::span<const double> y, const Eigen::Vector3d& true_omega_body,
                   const Eigen::Vector3d& true_specific_force_body, std::span<double> ydot) const;

  /// Sensed signals from the state at t [s]. true_specific_force_body [m/s^2]
  /// is used only without a lag (the accelerometer is then algebraic);
  /// C_eci_to_ned is the NED frame the Euler angles refer to; with
  /// EulerAngles::kSkip (they are output only) euler_ned stays zero.
  InsOutput sensed(double t_s, std::span<const double> y, const Eigen::Vector3d& true_specific_force_body,
                   const Eigen::Matrix3d& C_eci_to_ned, EulerAngles angles = EulerAngles::kCompute) const;

  /// Initial state with sensed = true at t0: gyro_rate = omega_body,
  /// gyro_rate_dot = 0, nav_quaternion = q_eci_to_body / |q|, accel_lag =
  /// specific_force_body. Bias, scale factor and noise then enter through the
  /// sensor dynamics. Writes only the INS blocks of y.
  void initial_state(std::span<double> y, const Quaternion& q_eci_to_body, const Eigen::Vector3d& omega_body,
                     const Eigen::Vector3d& specific_force_body) const;

  /// [rad/s] gyro input w_m = (1 + s_g) w + b_g + sigma_g n_g(t).
  Eigen::Vector3d gyro_input(double t_s, const Eigen::Vector3d& true_omega_body) const;
  /// [m/s^2] accelerometer input f_m = (1 + s_a) f + b_a + sigma_a n_a(t).
  Eigen::Vector3d accelerometer_input(double t_s, const Eigen::Vector3d& true_specific_force_body) const;

  bool has_accelerometer_lag() const { return parameters_.accelerometer.lag_time_constant_s.has_value(); }
  const InsParameters& parameters() const { return parameters_; }
  StateBlock gyro_rate_block() const { return gyro_rate_; }
  StateBlock gyro_rate_dot_block() const { return gyro_rate_dot_; }
  StateBlock nav_quaternion_block() const { return nav_quaternion_; }
  /// Meaningful only with has_accelerometer_lag().
  StateBlock accel_lag_block() const { return accel_lag_; }

 private:
  InsParameters parameters_;
  std::optional<SeededNoise> gyro_noise_;
  std::optional<SeededNoise> accelerometer_noise_;
  StateBlock gyro_rate_, gyro_rate_dot_, nav_quaternion_, accel_lag_;
};

}  // namespace rlvsim
