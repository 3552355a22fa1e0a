#pragma once
// AscentGuidance: the open-loop ascent guidance of paper section 3.10 -- the
// commanded body attitude from a steering table of pitch, yaw and roll against
// time since lift-off or altitude, with a vertical rise to clear the pad and a
// pitch-over after it (section 4).
//
// Steering-angle convention (chosen here, pinned by the test). The table holds
// the 3-2-1 Euler angles (yaw psi, pitch theta, roll phi) of the commanded
// body frame w.r.t. the launch-point NED frame frozen at the launch epoch
// ("launch NED", an inertial frame):
//   C_launch_ned_to_body = R1(phi) R2(theta) R3(psi)        (model/rotation.h)
// so pitch is the elevation of body x above the launch-point horizontal
// (90 deg = body x along the local up at the pad), yaw is the azimuth of body x
// from north towards east (90 deg = due east) and roll is the rotation about
// body x (0 = body z below the horizon, the wings level once pitched over).
// Launch NED has the origin and epoch of the paper's launch-point inertial frame
// (section 2.3, model/launch_frame.h) and only relabels its axes: with the
// launch azimuth A,
//   north = cos A Z_L - sin A Y_L,  east = sin A Z_L + cos A Y_L,  down = -X_L,
// which is C_lpi_to_launch_ned(A) below. Since ECI coincides with ECEF at
// the launch epoch (section 2.2), launch NED is also C_ecef_to_ned at the
// launch point's geodetic latitude and longitude (model/ellipsoid.h).
//   C_eci_to_body_cmd = C_launch_ned_to_body C_lpi_to_launch_ned(A) C_eci_to_lpi
//
// Schedule. The independent variable x is the time since lift-off [s] or the
// geodetic altitude [m] (parameter `schedule`), the same for the three angles.
// Mode (an explicit argument, never hidden state):
//   kVerticalRise   the attitude of the table at x = vertical_rise_end is held
//                   (for the WBRV table: pitch 90 deg, body x up), so the
//                   command is continuous when the pitch program takes over;
//   kPitchProgram   the table at x (linear interpolation, model/table.h; held
//                   constant beyond either end: edge policy clamp).
// Event: g_end_of_vertical_rise(t, h) = x - vertical_rise_end, negative during
// the rise and crossing zero upwards when the pitch-over starts.
//
// Inputs: time since lift-off t [s], altitude h [m], the launch frame (LPI,
// which carries the azimuth A) and the mode. Outputs: steering angles [rad],
// C_launch_ned_to_body, C_eci_to_body_cmd.
//
// Parameters (AscentGuidanceParameters, config /ascent_guidance, see
// sim/config/gnc_config.h): schedule; vertical_rise_end [s or m], finite (WBRV:
// 6 s); three 1-D tables pitch_rad, yaw_rad, roll_rad against x [rad].
//
// Assumptions and limits: the angles are interpolated as numbers, each on its
// own, so a table must not wrap (no jump of 2 pi) and, near pitch 90 deg where
// yaw and roll describe the same rotation, the blend of the DCM is not the
// geodesic blend of attitudes (harmless for a pitch program starting from the
// vertical). The launch-NED frame is inertial: as the vehicle flies downrange
// the local vertical tilts against it by (downrange / Earth radius), about
// 0.4 deg at burnout of the WBRV. An altitude schedule needs the altitude to
// rise monotonically over the table.

#include <numbers>

#include <Eigen/Core>

#include "model/launch_frame.h"
#include "model/table.h"

namespace rlvsim {

/// Independent variable of the steering table.
enum class SteeringSchedule { kTimeSinceLiftoff, kAltitude };

/// Which part of the ascent is flown (chosen by the mission at the event
/// g_end_of_vertical_rise).
enum class AscentGuidanceMode { kVerticalRise, kPitchProgram };

struct SteeringAngles {
  double roll_rad = 0.0;   ///< [rad] phi, about body x
  double pitch_rad = 0.0;  ///< [rad] theta, elevation of body x above the launch horizontal
  double yaw_rad = 0.0;    ///< [rad] psi, azimuth of body x from north towards east
};

struct AscentGuidanceParameters {
  SteeringSchedule schedule = SteeringSchedule::kTimeSinceLiftoff;
  /// [s or m, per schedule] end of the vertical rise (WBRV: 6 s)
  double vertical_rise_end = 6.0;
  /// [rad] against [s or m]; defaults: vertical, due east, wings level.
  Table pitch_rad = Table("pitch_rad", {TableAxis{"time_since_liftoff_s", {0.0, 1.0}, EdgePolicy::kClamp}},
                          {std::numbers::pi / 2, std::numbers::pi / 2});
  Table yaw_rad = Table("yaw_rad", {TableAxis{"time_since_liftoff_s", {0.0, 1.0}, EdgePolicy::kClamp}},
                        {std::numbers::pi / 2, std::numbers::pi / 2});
  Table roll_rad = Table("roll_rad", {TableAxis{"time_since_liftoff_s", {0.0, 1.0}, EdgePolicy::kClamp}},
                         {0.0, 0.0});
};

class AscentGuidance {
 public:
  /// Validates the parameters: 1-D tables, finite vertical_rise_end; throws
  /// std::invalid_argument naming the table or parameter.
  explicit AscentGuidance(AscentGuidanceParameters parameters);

  /// [s or m] the schedule variable x: t or h per the parameters.
  double schedule_variable(double time_since_liftoff_s, double altitude_m) const;

  /// Steering angles [rad] at t [s], h [m] in `mode`.
  SteeringAngles steering_angles(double time_since_liftoff_s, double altitude_m,
                                 AscentGuidanceMode mode) const;

  /// Commanded attitude w.r.t. launch NED: R1(phi) R2(theta) R3(psi).
  Eigen::Matrix3d C_launch_ned_to_body(double time_since_liftoff_s, double altitude_m,
                                         AscentGuidanceMode mode) const;

  /// Commanded attitude w.r.t. ECI (file comment).
  Eigen::Matrix3d C_eci_to_body_commanded(double time_since_liftoff_s, double altitude_m,
                                            const LaunchFrame& launch_frame, AscentGuidanceMode mode) const;

  /// [rad/s] body rate of the commanded attitude, body axes, w.r.t. ECI: the
  /// central difference of C_eci_to_body_commanded over +-0.05 s at the
  /// altitude h ([w x] = -dC/dt C^T; one-sided at t = 0). The step is well
  /// below the knot spacing of any steering table (seconds).
  Eigen::Vector3d omega_body_commanded(double time_since_liftoff_s, double altitude_m,
                                       const LaunchFrame& launch_frame, AscentGuidanceMode mode) const;
  /// The same given C_eci_to_body_commanded at (time_since_liftoff_s,
  /// altitude_m, mode) (bit for bit the overload above, one attitude fewer).
  Eigen::Vector3d omega_body_commanded(double time_since_liftoff_s, double altitude_m,
                                       const LaunchFrame& launch_frame, AscentGuidanceMode mode,
                                       const Eigen::Matrix3d& C_eci_to_body) const;

  /// g-function of the end of the vertical rise [s or m]: x - vertical_rise_end.
  double g_end_of_vertical_rise(double time_since_liftoff_s, double altitude_m) const;

  /// Relabelling of the LPI axes as launch NED for launch azimuth A [rad]
  /// (file comment): v_launch_ned = C_lpi_to_launch_ned(A) v_lpi.
  static Eigen::Matrix3d C_lpi_to_launch_ned(double launch_azimuth_rad);

  const AscentGuidanceParameters& parameters() const { return p_; }

 private:
  AscentGuidanceParameters p_;
};

}  // namespace rlvsim
