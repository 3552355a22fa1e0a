#pragma once
// Autopilot: the attitude control law of paper section 3.11 -- the error
// between the commanded and the sensed attitude times an error gain, plus
// feedback of the sensed body rates, with gains scheduled on dynamic pressure;
// its output, moment demands in the roll, pitch and yaw channels, is shared
// among the control plants by ControlAllocation (section 3.8).
//
// Equations (per body axis i = roll x, pitch y, yaw z):
//   C_err = C_body_to_cmd = C_ref_to_cmd C_ref_to_body^T
//   q_err = quaternion_from_dcm(C_err) = q_body_to_cmd (scalar >= 0, model/rotation.h)
//   theta_err = 2 atan2(|q_v|, q_0) q_v / |q_v|   (rotation vector, body axes;
//               -> 2 q_v for small errors, which is the small-angle vector of
//               C_err = I - [theta_err x])
//   M_i = K_att,i(q) theta_err,i + K_rate,i(q) (omega_cmd,i - omega_sensed,i)
// theta_err is the rotation that carries the sensed body frame onto the
// commanded one: a commanded attitude nose-up of the sensed one gives
// theta_err,y > 0 and a positive (nose-up) pitch demand; likewise roll right
// wing down (+x) and yaw nose right (+z).
//
// Inputs (AutopilotInputs): C_ref_to_cmd (commanded body frame) and
// C_ref_to_body (sensed, INS) w.r.t. one common reference frame (ECI for the
// ascent, NED for the descent; only the difference matters); sensed omega_body
// [rad/s]; optional commanded rate omega_cmd_body [rad/s] (default zero);
// dynamic pressure q [Pa] for the schedule.
// Output (AutopilotOutput): theta_err [rad] and the moment demand [N m] about
// the body axes at the CM, [roll, pitch, yaw].
//
// Parameters (AutopilotParameters, config /autopilot/ascent or /descent, see
// sim/config/gnc_config.h): six 1-D tables against q [Pa]: attitude gains K_att
// [N m/rad] and rate gains K_rate [N m s/rad], per axis, each >= 0 at every
// breakpoint (checked). A PD design for natural frequency w_n and damping zeta
// on an axis of inertia I gives K_att = I w_n^2, K_rate = 2 zeta w_n I.
//
// Assumptions and limits: linear law without integrator, saturation or
// lateral-acceleration feedback (section 3.11 names lateral acceleration as an
// input; not used here); the demands are not limited here -- the allocator
// limits what each plant delivers and reports the rest. theta_err has its
// largest magnitude, pi, for a half-turn error, where its axis is undefined
// (the direction flips discontinuously there). Pure, allocation-free.

#include <Eigen/Core>

#include "model/table.h"

namespace rlvsim {

struct AutopilotParameters {
  /// [N m/rad] against q [Pa]; defaults: zero gains (no control).
  Table attitude_gain_roll = zero_gain("attitude_gain_roll");
  Table attitude_gain_pitch = zero_gain("attitude_gain_pitch");
  Table attitude_gain_yaw = zero_gain("attitude_gain_yaw");
  /// [N m s/rad] against q [Pa].
  Table rate_gain_roll = zero_gain("rate_gain_roll");
  Table rate_gain_pitch = zero_gain("rate_gain_pitch");
  Table rate_gain_yaw = zero_gain("rate_gain_yaw");

  static Table zero_gain(const char* name) {
    return Table(name, {TableAxis{"dynamic_pressure_Pa", {0.0, 1.0}, EdgePolicy::kClamp}}, {0.0, 0.0});
  }
};

struct AutopilotInputs {
  Eigen::Matrix3d C_ref_to_cmd = Eigen::Matrix3d::Identity();   ///< commanded attitude
  Eigen::Matrix3d C_ref_to_body = Eigen::Matrix3d::Identity();  ///< sensed attitude
  Eigen::Vector3d omega_body_rad_s = Eigen::Vector3d::Zero();     ///< [rad/s] sensed body rate
  Eigen::Vector3d omega_cmd_body_rad_s = Eigen::Vector3d::Zero(); ///< [rad/s] commanded body rate
  double dynamic_pressure_Pa = 0.0;                               ///< [Pa] q for the schedule
};

struct AutopilotOutput {
  Eigen::Vector3d attitude_error_body_rad = Eigen::Vector3d::Zero();  ///< [rad] theta_err
  Eigen::Vector3d moment_demand_body_N_m = Eigen::Vector3d::Zero();   ///< [N m] [roll, pitch, yaw]
};

class Autopilot {
 public:
  /// Validates: 1-D tables with non-negative gains; throws
  /// std::invalid_argument naming the table and breakpoint.
  explicit Autopilot(AutopilotParameters parameters);

  /// Moment demands for the current commanded and sensed state.
  AutopilotOutput demand(const AutopilotInputs& in) const;

  /// [rad] rotation vector theta_err of C_body_to_cmd = C_ref_to_cmd C_ref_to_body^T.
  static Eigen::Vector3d attitude_error(const Eigen::Matrix3d& C_ref_to_cmd,
                                        const Eigen::Matrix3d& C_ref_to_body);

  /// Gains at q [Pa]: [N m/rad] and [N m s/rad], [roll, pitch, yaw].
  Eigen::Vector3d attitude_gains(double dynamic_pressure_Pa) const;
  Eigen::Vector3d rate_gains(double dynamic_pressure_Pa) const;

  const AutopilotParameters& parameters() const { return p_; }

 private:
  AutopilotParameters p_;
};

}  // namespace rlvsim
