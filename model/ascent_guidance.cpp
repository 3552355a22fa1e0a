#include "model/ascent_guidance.h"

#include <algorithm>

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/rotation.h"

namespace rlvsim {

namespace {

void require_1d(const Table& table, const char* member) {
  if (table.dimensions() != 1) {
    throw std::invalid_argument(std::string("AscentGuidance: ") + member + " (table \"" + table.name() +
                                "\") must have 1 axis (the schedule variable), has " +
                                std::to_string(table.dimensions()));
  }
}

}  // namespace

AscentGuidance::AscentGuidance(AscentGuidanceParameters parameters) : p_(std::move(parameters)) {
  require_1d(p_.pitch_rad, "pitch_rad");
  require_1d(p_.yaw_rad, "yaw_rad");
  require_1d(p_.roll_rad, "roll_rad");
  if (!std::isfinite(p_.vertical_rise_end)) {
    throw std::invalid_argument("AscentGuidance: vertical_rise_end must be finite");
  }
}

double AscentGuidance::schedule_variable(double time_since_liftoff_s, double altitude_m) const {
  return p_.schedule == SteeringSchedule::kTimeSinceLiftoff ? time_since_liftoff_s : altitude_m;
}

SteeringAngles AscentGuidance::steering_angles(double time_since_liftoff_s, double altitude_m,
                                               AscentGuidanceMode mode) const {
  const double x = mode == AscentGuidanceMode::kVerticalRise
                       ? p_.vertical_rise_end
                       : schedule_variable(time_since_liftoff_s, altitude_m);
  return SteeringAngles{p_.roll_rad.at(x), p_.pitch_rad.at(x), p_.yaw_rad.at(x)};
}

Eigen::Matrix3d AscentGuidance::C_launch_ned_to_body(double time_since_liftoff_s, double altitude_m,
                                                       AscentGuidanceMode mode) const {
  const SteeringAngles a = steering_angles(time_since_liftoff_s, altitude_m, mode);
  return dcm_from_euler321(a.roll_rad, a.pitch_rad, a.yaw_rad);
}

Eigen::Matrix3d AscentGuidance::C_eci_to_body_commanded(double time_since_liftoff_s, double altitude_m,
                                                          const LaunchFrame& launch_frame,
                                                          AscentGuidanceMode mode) const {
  return C_launch_ned_to_body(time_since_liftoff_s, altitude_m, mode) *
         C_lpi_to_launch_ned(launch_frame.azimuth_rad()) * launch_frame.C_eci_to_lpi();
}

double AscentGuidance::g_end_of_vertical_rise(double time_since_liftoff_s, double altitude_m) const {
  return schedule_variable(time_since_liftoff_s, altitude_m) - p_.vertical_rise_end;
}

Eigen::Matrix3d AscentGuidance::C_lpi_to_launch_ned(double launch_azimuth_rad) {
  const double c = std::cos(launch_azimuth_rad), s = std::sin(launch_azimuth_rad);
  Eigen::Matrix3d C;
  // Rows: north, east, down in LPI components (X_L up, Y_L, Z_L along the azimuth).
  C << 0.0, -s, c,
       0.0, c, s,
       -1.0, 0.0, 0.0;
  return C;
}

Eigen::Vector3d AscentGuidance::omega_body_commanded(double ts, double h, const LaunchFrame& launch_frame,
                                                     AscentGuidanceMode mode) const {
  return omega_body_commanded(ts, h, launch_frame, mode, C_eci_to_body_commanded(ts, h, launch_frame, mode));
}

Eigen::Vector3d AscentGuidance::omega_body_commanded(double ts, double h, const LaunchFrame& launch_frame,
                                                     AscentGuidanceMode mode, const Eigen::Matrix3d& C) const {
  constexpr double dt = 0.05;  // [s]
  const double t_minus = std::max(ts - dt, 0.0);
  // C_eci_to_body_commanded's product, in its order, with its constant factor taken once.
  const Eigen::Matrix3d C_lpi_to_launch_ned_now = C_lpi_to_launch_ned(launch_frame.azimuth_rad());
  const Eigen::Matrix3d Cp =
      C_launch_ned_to_body(ts + dt, h, mode) * C_lpi_to_launch_ned_now * launch_frame.C_eci_to_lpi();
  const Eigen::Matrix3d Cm =
      C_launch_ned_to_body(t_minus, h, mode) * C_lpi_to_launch_ned_now * launch_frame.C_eci_to_lpi();
  const Eigen::Matrix3d W = -(Cp - Cm) / (ts + dt - t_minus) * C.transpose();
  return {0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1))};
}

}  // namespace rlvsim
