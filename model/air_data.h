#pragma once
// Air data from the air-relative velocity (paper section 3.4).
//
//   v_air_eci  = v_eci - Omega_E x r_eci - v_wind_eci          (section 3.4)
//   v_air_body = C_eci_to_body v_air_eci = [u, v, w]
//   alpha = atan2(w, u),  beta = asin(v / V),  V = |v_air_body|
//   Mach  = V / a,        q = 1/2 rho V^2
// Stability axes (section 2.6): x_s is the projection of v_air on the plane of
// symmetry, C_body_to_stability = R2(-alpha); wind axes add R3(beta).

#include <Eigen/Core>

namespace rlvsim {

struct AirData {
  double airspeed_m_s = 0.0;         ///< [m/s] V, true airspeed
  double alpha_rad = 0.0;            ///< [rad] angle of attack
  double beta_rad = 0.0;             ///< [rad] sideslip angle
  double mach = 0.0;                 ///< [-]
  double dynamic_pressure_Pa = 0.0;  ///< [Pa] q
};

/// Air data for air-relative velocity in body axes, density and speed of sound.
/// At zero airspeed, alpha = beta = 0.
AirData air_data_from_body_velocity(const Eigen::Vector3d& v_air_body, double density_kg_m3,
                                    double speed_of_sound_m_s);

/// C_body_to_stability = R2(-alpha) (section 2.6).
Eigen::Matrix3d C_body_to_stability(double alpha_rad);
/// C_body_to_wind = R3(beta) R2(-alpha): x_wind along v_air.
Eigen::Matrix3d C_body_to_wind(double alpha_rad, double beta_rad);

}  // namespace rlvsim
