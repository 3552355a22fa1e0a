#pragma once
// DescentGuidance: closed-loop re-entry guidance of paper section 3.10 -- the
// commanded angle of attack from a Mach schedule and a predictor-free bank-angle
// law that steers the glide towards a target point within limits on the load
// factor and the stagnation heat flux.
//
// Equations (s = great-circle arc on a sphere of radius R_E; phi, lambda the
// current geodetic latitude and longitude, phi_T, lambda_T the target's):
//   range to go   R_go = 2 R_E asin(sqrt(hav(phi_T - phi) + cos phi cos phi_T hav(lambda_T - lambda)))
//                 (haversine), bearing to target
//                 psi_T = atan2(sin dl cos phi_T, cos phi sin phi_T - sin phi cos phi_T cos dl)
//   heading error dpsi = wrap(psi_T - psi_v), psi_v = atan2(v_east, v_north) of v_ned
//   glide range   s_glide = (L/D) [h + (r/2) ln(1 / (1 - x))],   r = R_E + h,
//                 x = min(V^2 / (g r), x_max), g = g0 (R_E / r)^2
//     the still-air glide from height h plus the equilibrium-glide range of the
//     kinetic energy (Eggers; from dV/ds = -(g - V^2/r) / ((L/D) V)), both at
//     the current L/D with the wings level. It reduces to (L/D)(h + V^2/(2g))
//     at low speed.
//   energy bank   mu_E = acos(clamp(R_go / s_glide, cos mu_max, 1))
//     zero while the target is at or beyond the predicted glide (under-range);
//     when over-ranging, the bank that shrinks the in-plane L/D, (L/D) cos mu,
//     to exactly reach the target, up to mu_max.
//   heading term  mu_H = clamp(k_psi dpsi, -mu_H,max, mu_H,max)
//   limit factor  lambda = 1 - max(ramp_n, ramp_q),
//                 ramp_n = clamp((n - f_n n_max) / ((1 - f_n) n_max), 0, 1)
//                 ramp_q = clamp((qdot - f_q qdot_max) / ((1 - f_q) qdot_max), 0, 1)
//   bank command  mu = lambda clamp(s mu_E + mu_H, -mu_max, mu_max),  s = +1 right, -1 left
//   alpha command alpha = alpha_table(Mach) - ramp_n dalpha_relief
//   Less bank keeps more lift vertical, so the glide flattens and both the load
//   and the heat flux stop rising; a lower alpha lowers the normal-force
//   coefficient, so the load at a given q (front side of the lift curve).
//   Alpha is not lowered for heat flux: less lift would steepen the descent.
//   Attitude (beta = 0): with gamma, chi the flight-path angle and heading of
//   the air-relative velocity v_air_ned,
//     C_ned_to_body = R2(alpha) R1(mu) R2(gamma) R3(chi)           (model/rotation.h)
//   positive bank = right wing down (lift tilted to the right, turning right).
//
// Mode (explicit argument): BankSide s, the side of the energy bank. Bank
// reversal event: g_bank_reversal = dpsi_db + s dpsi, positive while the heading
// error is acceptable and crossing zero downwards when the vehicle has turned
// dpsi_db past the target bearing; the handler then flips s.
// bank_side_toward_target() gives the initial side.
// Reversal lockout: with T_rev = min_reversal_interval_s > 0 and t_rev the
// time of the last reversal, the event's g is max(dpsi_db + s dpsi, t_rev +
// T_rev - t): no reversal sooner than T_rev after the last one, and the
// deferred one at t_rev + T_rev if the heading error is still past the dead
// band then. Without it a vehicle with energy to spare, banked at mu_max
// near the target, swings its heading through the dead band every few
// seconds and reverses each time (a roll of 2 mu_max, with the surfaces on
// their rate limits): a chatter no guidance designer accepts.
// Other g-functions (DescentGuidanceSwitches), at each kink of the law:
//   over_range  = s_glide - R_go           (> 0: the energy bank is on)
//   bank_limit  = R_go - s_glide cos mu_max (< 0: the energy bank is at mu_max)
//   load_onset  = n - f_n n_max,  load_limit = n - n_max
//   heat_onset  = qdot - f_q qdot_max,  heat_limit = qdot - qdot_max
//
// Inputs (DescentGuidanceInputs): geodetic latitude, longitude [rad], altitude
// [m]; Earth-relative v_ned [m/s] (speed, heading); air-relative v_air_ned
// [m/s] (attitude, so that alpha is the angle of attack); Mach [-]; the current
// L/D estimate [-]; the load factor n = |F_aero| / (m g0) [-]; the stagnation
// heat flux [W/m^2].
// Outputs (DescentGuidanceCommand): alpha_cmd, bank_cmd [rad], C_ned_to_body,
// and the intermediate signals (range to go, glide range, bearing, heading
// error, limit factor) for logging.
//
// Parameters (DescentGuidanceParameters, config /descent_guidance, see
// sim/config/gnc_config.h; defaults are representative, not from the paper): the
// alpha(Mach) table [rad]; target latitude and longitude [rad]; R_E [m]; g0
// [m/s^2]; mu_max (0, pi/2) [rad]; k_psi >= 0 [-]; mu_H,max [rad]; dpsi_db > 0
// [rad]; n_max > 0 [-], f_n in [0, 1); qdot_max > 0 [W/m^2], f_q in [0, 1);
// dalpha_relief >= 0 [rad]; x_max in (0, 1) [-].
//
// Assumptions and limits: spherical Earth for range and bearing (0.3 % from
// the ellipsoid); the glide prediction uses the current L/D for the whole
// remaining flight, so it is conservative while L/D grows as the vehicle slows
// (hypersonic ~1.5, subsonic higher) and the law banks less early on;
// sub-circular speed (x clipped at x_max); no terminal-area or cross-range
// logic. acos has an infinite slope where mu_E leaves zero (R_go = s_glide):
// the law is continuous but not Lipschitz there (the over_range g-function
// marks the point). Near-vertical velocity leaves the heading undefined.
// The heading error wraps at +-pi (a target behind the vehicle).

#include <numbers>

#include <Eigen/Core>

#include "model/table.h"

namespace rlvsim {

/// Side of the energy bank; the sign of the bank angle.
enum class BankSide { kLeft = -1, kRight = 1 };

struct DescentGuidanceParameters {
  /// [rad] commanded alpha against Mach [-] (1-D); default: 20 deg everywhere.
  Table alpha_rad = Table("alpha_rad", {TableAxis{"mach", {0.0, 1.0}, EdgePolicy::kClamp}},
                          {20.0 * std::numbers::pi / 180.0, 20.0 * std::numbers::pi / 180.0});
  double target_latitude_rad = 0.0;   ///< [rad] geodetic latitude of the target point
  double target_longitude_rad = 0.0;  ///< [rad] longitude of the target point
  double earth_radius_m = 6371008.8;  ///< [m] sphere for range and bearing (IUGG mean radius)
  double gravity_m_s2 = 9.80665;      ///< [m/s^2] g0 at R_E (standard gravity)
  double max_bank_rad = 60.0 * std::numbers::pi / 180.0;           ///< [rad] mu_max
  double heading_gain = 1.0;                       ///< [rad/rad] k_psi
  double max_heading_bank_rad = 15.0 * std::numbers::pi / 180.0;   ///< [rad] mu_H,max
  double reversal_deadband_rad = 10.0 * std::numbers::pi / 180.0;  ///< [rad] dpsi_db
  double min_reversal_interval_s = 0.0;            ///< [s] T_rev >= 0 (0: no lockout)
  double max_load_factor = 5.0;                    ///< [-] n_max
  double load_onset_fraction = 0.8;                ///< [-] f_n
  double max_heat_flux_W_m2 = 3.0e5;               ///< [W/m^2] qdot_max (30 W/cm^2)
  double heat_flux_onset_fraction = 0.8;           ///< [-] f_q
  double alpha_relief_rad = 5.0 * std::numbers::pi / 180.0;        ///< [rad] dalpha_relief
  double max_speed_ratio = 0.95;                   ///< [-] x_max, limit of V^2/(g r)
};

struct DescentGuidanceInputs {
  double latitude_rad = 0.0;                           ///< [rad] geodetic latitude
  double longitude_rad = 0.0;                          ///< [rad] longitude
  double altitude_m = 0.0;                             ///< [m] geodetic altitude
  Eigen::Vector3d v_ned_m_s = Eigen::Vector3d::Zero();     ///< [m/s] Earth-relative velocity, NED axes
  Eigen::Vector3d v_air_ned_m_s = Eigen::Vector3d::Zero(); ///< [m/s] air-relative velocity, NED axes
  double mach = 0.0;                                   ///< [-]
  double lift_to_drag = 0.0;                           ///< [-] current L/D estimate
  double load_factor = 0.0;                            ///< [-] |F_aero| / (m g0)
  double heat_flux_W_m2 = 0.0;                         ///< [W/m^2] stagnation-point heat flux
};

struct DescentGuidanceCommand {
  double alpha_rad = 0.0;                                     ///< [rad] commanded angle of attack
  double bank_rad = 0.0;                                      ///< [rad] commanded bank, > 0 right wing down
  Eigen::Matrix3d C_ned_to_body = Eigen::Matrix3d::Identity();  ///< commanded attitude (beta = 0)
  double range_to_go_m = 0.0;                                 ///< [m] R_go
  double glide_range_m = 0.0;                                 ///< [m] s_glide with the wings level
  double bearing_to_target_rad = 0.0;                         ///< [rad] psi_T from north towards east
  double heading_error_rad = 0.0;                             ///< [rad] dpsi, > 0: target to the right
  double limit_factor = 1.0;                                  ///< [-] lambda
};

/// Values of the g-functions of the law's kinks (file comment) [m or -].
struct DescentGuidanceSwitches {
  double bank_reversal = 0.0;  ///< [rad]
  double over_range = 0.0;     ///< [m]
  double bank_limit = 0.0;     ///< [m]
  double load_onset = 0.0;     ///< [-]
  double load_limit = 0.0;     ///< [-]
  double heat_onset = 0.0;     ///< [W/m^2]
  double heat_limit = 0.0;     ///< [W/m^2]
};

class DescentGuidance {
 public:
  /// Validates the parameters (ranges in the file comment); throws
  /// std::invalid_argument naming the parameter.
  explicit DescentGuidance(DescentGuidanceParameters parameters);

  /// Commands for the current state, with the energy bank on `side`.
  DescentGuidanceCommand command(const DescentGuidanceInputs& in, BankSide side) const;

  /// Every g-function of the law at the current state (file comment).
  DescentGuidanceSwitches switching_functions(const DescentGuidanceInputs& in, BankSide side) const;
  /// [rad] g of the bank reversal: dpsi_db + s dpsi.
  double g_bank_reversal(const DescentGuidanceInputs& in, BankSide side) const;
  /// The same g from the heading error of a command() of the same inputs
  /// (bit for bit: command() computes dpsi as the other overload does).
  double g_bank_reversal(const DescentGuidanceCommand& command, BankSide side) const;
  /// The same with the reversal lockout (file comment): max(g, t_rev + T_rev - t)
  /// for the last reversal at last_reversal_s (-infinity: none yet).
  double g_bank_reversal(const DescentGuidanceCommand& command, BankSide side, double t_s,
                         double last_reversal_s) const;
  /// The side that turns towards the target (right if dpsi >= 0).
  BankSide bank_side_toward_target(const DescentGuidanceInputs& in) const;

  /// [rad] alpha_table(Mach), before any load relief.
  double scheduled_alpha_rad(double mach) const { return p_.alpha_rad.at(mach); }
  /// [m] great-circle distance from (latitude, longitude) [rad] to the target.
  double range_to_go_m(double latitude_rad, double longitude_rad) const;
  /// [rad] initial great-circle bearing from (latitude, longitude) to the target.
  double bearing_to_target_rad(double latitude_rad, double longitude_rad) const;
  /// [rad] dpsi = wrap(psi_T - psi_v) at (latitude, longitude) [rad] with the
  /// Earth-relative v_ned [m/s]: the heading error of command() (bit for bit,
  /// the same expressions), from the position and velocity alone.
  double heading_error_rad(double latitude_rad, double longitude_rad, const Eigen::Vector3d& v_ned_m_s) const;
  /// [m] s_glide at altitude [m], speed [m/s] and L/D [-] (file comment).
  double glide_range_m(double altitude_m, double speed_m_s, double lift_to_drag) const;

  /// R2(alpha) R1(bank) R2(gamma) R3(chi) for the velocity v_ned [m/s] (beta = 0).
  static Eigen::Matrix3d C_ned_to_body(double alpha_rad, double bank_rad, const Eigen::Vector3d& v_ned_m_s);

  const DescentGuidanceParameters& parameters() const { return p_; }

 private:
  struct Signals {
    double range_to_go_m, glide_range_m, bearing_rad, heading_error_rad, load_ramp, heat_ramp;
  };
  Signals signals(const DescentGuidanceInputs& in) const;
  // The range and bearing formulas with the current latitude's cosine (and
  // sine) given: signals() takes them once for both.
  double range_to_go_m(double latitude_rad, double longitude_rad, double cos_latitude) const;
  double bearing_to_target_rad(double longitude_rad, double sin_latitude, double cos_latitude) const;
  /// The heading error from a bearing psi_T [rad] and v_ned [m/s].
  static double heading_error_rad(double bearing_rad, const Eigen::Vector3d& v_ned_m_s);
  /// [rad] dpsi_db + s dpsi (file comment): the one formula of the reversal g.
  double g_bank_reversal(double heading_error_rad, BankSide side) const;

  DescentGuidanceParameters p_;
  // Functions of the parameters alone, taken once.
  double sin_target_latitude_, cos_target_latitude_, cos_max_bank_;
};

}  // namespace rlvsim
