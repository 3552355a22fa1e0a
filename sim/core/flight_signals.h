#pragma once
// FlightSignals: every quantity derived from (t, y) in one evaluation of the
// right-hand side, in the documented order of SixDofSystem::evaluate(). The
// same evaluation feeds the derivatives and the output rows, so what is
// written is exactly what was integrated.

#include <Eigen/Dense>

#include "model/air_data.h"
#include "model/atmosphere.h"
#include "model/ellipsoid.h"
#include "model/rotation.h"

namespace rlvsim {

struct FlightSignals {
  double t = 0.0;                                   ///< [s] time since the launch epoch
  // State, read from the named blocks.
  Eigen::Vector3d r_eci = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v_eci = Eigen::Vector3d::Zero();  ///< [m/s] inertial velocity
  Quaternion q_eci_to_body = Quaternion(1, 0, 0, 0);
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();  ///< [rad/s] w.r.t. ECI, body axes
  double mass_kg = 0.0;                             ///< [kg]

  // Frames.
  Eigen::Matrix3d C_eci_to_body = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d C_eci_to_ecef = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d C_ecef_to_ned = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d C_ned_to_body = Eigen::Matrix3d::Identity();

  // Position and Earth-relative motion.
  Eigen::Vector3d r_ecef = Eigen::Vector3d::Zero();      ///< [m]
  Ellipsoid::Geodetic geodetic;                          ///< geodetic latitude, longitude, altitude
  Eigen::Vector3d v_rel_eci = Eigen::Vector3d::Zero();   ///< [m/s] v_eci - Omega_E x r_eci
  Eigen::Vector3d v_ned = Eigen::Vector3d::Zero();       ///< [m/s] Earth-relative, NED axes
  Eigen::Vector3d euler_ned = Eigen::Vector3d::Zero();   ///< [rad] roll, pitch, yaw w.r.t. NED

  // Environment.
  AtmosphereState atmosphere;
  Eigen::Vector3d v_wind_ned = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d v_air_body = Eigen::Vector3d::Zero();  ///< [m/s] air-relative velocity, body axes
  AirData air;
  Eigen::Vector3d a_grav_eci = Eigen::Vector3d::Zero();  ///< [m/s^2] gravitation

  // Loads.
  Eigen::Vector3d F_aero_body = Eigen::Vector3d::Zero();     ///< [N]
  Eigen::Vector3d M_aero_cm_body = Eigen::Vector3d::Zero();  ///< [N m] about the CM
  Eigen::Vector3d F_total_body = Eigen::Vector3d::Zero();    ///< [N] non-gravitational forces
  Eigen::Vector3d M_total_cm_body = Eigen::Vector3d::Zero(); ///< [N m]
  Eigen::Vector3d specific_force_body = Eigen::Vector3d::Zero();  ///< [m/s^2] F_total / m (what an accelerometer senses)
};

}  // namespace rlvsim
