#include "model/constant_aero.h"

#include <algorithm>

namespace rlvsim {

AeroLoads ConstantAero::loads(const AirData& air, const Eigen::Vector3d& omega_body,
                              const Eigen::Vector3d& cm_body_m) const {
  AeroLoads out;
  const double qS = air.dynamic_pressure_Pa * p_.reference_area_m2;
  if (qS == 0.0) return out;
  const Eigen::Matrix3d C_wind_to_body = C_body_to_wind(air.alpha_rad, air.beta_rad).transpose();
  const Eigen::Vector3d F_wind(-p_.CD, 0.0, -p_.CL);
  out.F_body_N = qS * (C_wind_to_body * F_wind + Eigen::Vector3d(0.0, p_.CY, 0.0));

  const double V = std::max(air.airspeed_m_s, p_.min_airspeed_m_s);
  const double b = p_.reference_span_m;
  const double c = p_.reference_chord_m;
  const double pb = omega_body.x() * b / (2.0 * V);
  const double qc = omega_body.y() * c / (2.0 * V);
  const double rb = omega_body.z() * b / (2.0 * V);
  const Eigen::Vector3d M_mrc(qS * b * (p_.Cl + p_.Clp * pb + p_.Clr * rb),
                              qS * c * (p_.Cm + p_.Cmq * qc),
                              qS * b * (p_.Cn + p_.Cnp * pb + p_.Cnr * rb));
  out.M_cm_body_N_m = M_mrc + (p_.mrc_body_m - cm_body_m).cross(out.F_body_N);
  return out;
}

}  // namespace rlvsim
