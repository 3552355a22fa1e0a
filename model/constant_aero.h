#pragma once
// Aerodynamics of simple bodies: constant coefficients plus rate-damping
// derivatives (enough for NESC check cases 1 to 10; the paper's general form
// eq. 18 with only the basic and rate terms).
//
// Forces: drag opposite the air-relative velocity and lift normal to it in
// the plane of symmetry (wind axes), side force along body y:
//   F_body = q S ( C_wind_to_body [-C_D, 0, -C_L] + [0, C_Y, 0] )
// Moments about the moment reference centre (MRC), body axes (eq. 28-30 with
// only basic and damping terms):
//   l = q S b (C_l + C_lp p b/2V + C_lr r b/2V)
//   m = q S c (C_m + C_mq q c/2V)
//   n = q S b (C_n + C_np p b/2V + C_nr r b/2V)
// then transferred to the centre of mass: M_cm = M_mrc + (r_mrc - r_cm) x F.
// Rates p, q, r are the body rates w.r.t. ECI (as in the NESC brick model);
// V is floored at min_airspeed (DAVE-ML brick: 0.5 ft/s) in the rate terms.

#include <Eigen/Dense>

#include "model/air_data.h"

namespace rlvsim {

struct ConstantAeroParameters {
  double reference_area_m2 = 1.0;    ///< [m^2] S   (/vehicle/aero/reference_area_m2)
  double reference_span_m = 1.0;     ///< [m]   b
  double reference_chord_m = 1.0;    ///< [m]   c
  double CD = 0.0, CL = 0.0, CY = 0.0;   ///< [-] force coefficients
  double Cl = 0.0, Cm = 0.0, Cn = 0.0;   ///< [-] moment coefficients
  double Clp = 0.0, Clr = 0.0, Cmq = 0.0, Cnp = 0.0, Cnr = 0.0;  ///< [1/rad] damping derivatives
  Eigen::Vector3d mrc_body_m = Eigen::Vector3d::Zero();  ///< [m] MRC position w.r.t. the body reference point
  double min_airspeed_m_s = 0.1524;  ///< [m/s] floor of V in p b / 2V
};

struct AeroLoads {
  Eigen::Vector3d F_body_N = Eigen::Vector3d::Zero();     ///< [N] aerodynamic force, body axes
  Eigen::Vector3d M_cm_body_N_m = Eigen::Vector3d::Zero(); ///< [N m] moment about the CM, body axes
};

class ConstantAero {
 public:
  explicit ConstantAero(const ConstantAeroParameters& p) : p_(p) {}
  /// cm_body_m: centre of mass w.r.t. the body reference point [m].
  AeroLoads loads(const AirData& air, const Eigen::Vector3d& omega_body,
                  const Eigen::Vector3d& cm_body_m) const;
  const ConstantAeroParameters& parameters() const { return p_; }

 private:
  ConstantAeroParameters p_;
};

}  // namespace rlvsim
