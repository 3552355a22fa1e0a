#include "sim/core/flight_environment.h"

#include <limits>

#include "sim/core/environment_factory.h"

namespace rlvsim {

FlightEnvironment::FlightEnvironment(const SimConfig& config)
    : earth_(config.earth),
      ellipsoid_(config.earth),
      gravity_(make_gravity(config)),
      atmosphere_(make_atmosphere(config)),
      wind_(make_wind(config)),
      omega_earth_eci_(0.0, 0.0, config.earth.rotation_rate_rad_s),
      fault_(config.fault) {}

bool FlightEnvironment::evaluate(FlightSignals& s, EulerAngles angles) const {
  const double t = s.t;
  // Earth rotation (eq. 14) and geodetic position (eq. 12-13).
  s.C_eci_to_ecef = Ellipsoid::C_eci_to_ecef(earth_.rotation_rate_rad_s * t);
  s.r_ecef = s.C_eci_to_ecef * s.r_eci;
  if (!s.r_ecef.allFinite() || s.r_ecef.norm() < Ellipsoid::kMinimumRadius_m) return false;
  s.geodetic = ellipsoid_.geodetic_from_ecef(s.r_ecef);
  s.C_ecef_to_ned = Ellipsoid::C_ecef_to_ned(s.geodetic.latitude_rad, s.geodetic.longitude_rad);
  s.C_eci_to_body = dcm_a_to_b(s.q_eci_to_body);
  const Eigen::Matrix3d C_eci_to_ned = s.C_ecef_to_ned * s.C_eci_to_ecef;
  s.C_ned_to_body = s.C_eci_to_body * C_eci_to_ned.transpose();
  if (angles == EulerAngles::kCompute) s.euler_ned = euler321_from_dcm(s.C_ned_to_body);

  // Earth-relative velocity (section 3.4).
  s.v_rel_eci = s.v_eci - omega_earth_eci_.cross(s.r_eci);
  s.v_ned = C_eci_to_ned * s.v_rel_eci;

  // Atmosphere and wind at the geodetic altitude.
  const bool fault_active = fault_ && t >= fault_->time_s;
  s.atmosphere = atmosphere_->at(s.geodetic.altitude_m);
  if (fault_active && fault_->signal == FaultSignal::kAtmosphere) {
    s.atmosphere.density_kg_m3 = std::numeric_limits<double>::quiet_NaN();
  }
  s.v_wind_ned = wind_.v_wind_ned(s.geodetic.altitude_m);
  s.v_air_body = s.C_ned_to_body * (s.v_ned - s.v_wind_ned);
  s.air = air_data_from_body_velocity(s.v_air_body, s.atmosphere.density_kg_m3, s.atmosphere.speed_of_sound_m_s);

  // Gravitation (eq. 15).
  s.a_grav_eci = gravity_.acceleration_eci(s.r_eci);
  if (fault_active && fault_->signal == FaultSignal::kGravity) {
    s.a_grav_eci.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return true;
}

void FlightEnvironment::apply_attitude(FlightSignals& s, const Eigen::Matrix3d& C_eci_to_body) const {
  s.C_eci_to_body = C_eci_to_body;
  s.q_eci_to_body = quaternion_from_dcm(C_eci_to_body);
  const Eigen::Matrix3d C_eci_to_ned = s.C_ecef_to_ned * s.C_eci_to_ecef;
  s.C_ned_to_body = s.C_eci_to_body * C_eci_to_ned.transpose();
  s.euler_ned = euler321_from_dcm(s.C_ned_to_body);
  s.v_air_body = s.C_ned_to_body * (s.v_ned - s.v_wind_ned);
  s.air = air_data_from_body_velocity(s.v_air_body, s.atmosphere.density_kg_m3, s.atmosphere.speed_of_sound_m_s);
}

}  // namespace rlvsim
