#include "model/autopilot.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/rotation.h"

namespace rlvsim {

namespace {

void require_gain_table(const Table& t, const char* member) {
  if (t.dimensions() != 1) {
    throw std::invalid_argument(std::string("Autopilot: ") + member + " (table \"" + t.name() +
                                "\") must have 1 axis (dynamic pressure), has " + std::to_string(t.dimensions()));
  }
  for (std::size_t i = 0; i < t.values().size(); ++i) {
    if (!(t.values()[i] >= 0.0)) {
      throw std::invalid_argument(std::string("Autopilot: ") + member + " (table \"" + t.name() +
                                  "\") must be >= 0, breakpoint " + std::to_string(i) + " holds " +
                                  std::to_string(t.values()[i]));
    }
  }
}

}  // namespace

Autopilot::Autopilot(AutopilotParameters parameters) : p_(std::move(parameters)) {
  require_gain_table(p_.attitude_gain_roll, "attitude_gain_roll");
  require_gain_table(p_.attitude_gain_pitch, "attitude_gain_pitch");
  require_gain_table(p_.attitude_gain_yaw, "attitude_gain_yaw");
  require_gain_table(p_.rate_gain_roll, "rate_gain_roll");
  require_gain_table(p_.rate_gain_pitch, "rate_gain_pitch");
  require_gain_table(p_.rate_gain_yaw, "rate_gain_yaw");
}

Eigen::Vector3d Autopilot::attitude_error(const Eigen::Matrix3d& C_ref_to_cmd,
                                          const Eigen::Matrix3d& C_ref_to_body) {
  const Eigen::Matrix3d C_body_to_cmd = C_ref_to_cmd * C_ref_to_body.transpose();
  const Quaternion q = quaternion_from_dcm(C_body_to_cmd);  // q_body_to_cmd, q0 >= 0
  const Eigen::Vector3d q_v = q.tail<3>();
  const double s = q_v.norm();
  if (s < 1e-12) return 2.0 * q_v / q[0];  // small-angle limit (q0 ~ 1)
  return (2.0 * std::atan2(s, q[0]) / s) * q_v;
}

Eigen::Vector3d Autopilot::attitude_gains(double q) const {
  return {p_.attitude_gain_roll.at(q), p_.attitude_gain_pitch.at(q), p_.attitude_gain_yaw.at(q)};
}

Eigen::Vector3d Autopilot::rate_gains(double q) const {
  return {p_.rate_gain_roll.at(q), p_.rate_gain_pitch.at(q), p_.rate_gain_yaw.at(q)};
}

AutopilotOutput Autopilot::demand(const AutopilotInputs& in) const {
  AutopilotOutput out;
  out.attitude_error_body_rad = attitude_error(in.C_ref_to_cmd, in.C_ref_to_body);
  out.moment_demand_body_N_m =
      attitude_gains(in.dynamic_pressure_Pa).cwiseProduct(out.attitude_error_body_rad) +
      rate_gains(in.dynamic_pressure_Pa).cwiseProduct(in.omega_cmd_body_rad_s - in.omega_body_rad_s);
  return out;
}

}  // namespace rlvsim
