#pragma once
// SolidMotor: thrust, mass flow and jet damping of a solid rocket motor from
// tables against burn time (paper section 3.5, eq. 16-17).
//
// Frames and origin. Body axes: x forward, y right (starboard), z down.
// Positions in body axes are measured from the body reference point at the
// nose tip of the winged body, x positive forward, so every station behind
// the nose (the nozzle, the CM) has a negative x.
//
// Equations. With t_b the time since ignition, from the tables (linear in t_b):
//   thrust magnitude     F = F_vac(t_b) - p_amb A_e          (pressure correction)
//   mass flow            mdot = mdot_p(t_b) + mdot_c(t_b) >= 0 (propellant + consumables,
//                        > 0 throughout the shipped burn; the mass state obeys dm/dt = -mdot)
//   thrust direction     d = R(sitvc) R(thrust misalignment) R_y(cant) R(mounting) x_body
//                        where R(pitch, yaw) = R_z(yaw) R_y(pitch), and R_y(a), R_z(a)
//                        are right-handed rotations of the VECTOR about +y_body, +z_body:
//                          R_y(a) x = ( cos a, 0, -sin a),  R_z(a) x = (cos a, sin a, 0).
//                        So d = (cos p cos y, cos p sin y, -sin p) for one (p, y) pair:
//                        a positive pitch angle tilts the thrust upward (-z), a positive
//                        yaw angle to starboard (+y). For a nozzle behind the CM this
//                        gives a nose-down (M_y < 0) and nose-left (M_z < 0) moment.
//                        |d| = 1 exactly: every angle is an exact rotation; for small
//                        angles the side force is F * angle.
//   thrust force         F_thrust_body = F d, acting at the nozzle exit centre
//   lever arm            r_t = r_nozzle_body - r_cm_body  (nozzle exit relative to the CM)
//   thrust moment        M_thrust_cm_body = r_t x F_thrust_body
//   jet damping (16)     F_j = -mdot (omega_body x r_t)
//   jet damping (17)     M_j = r_t x F_j = -mdot r_t x (omega x r_t)
//                            = -mdot (|r_t|^2 omega - (r_t . omega) r_t)
// Sign check of eq. 16-17 as printed: the last form is -mdot times the
// positive semi-definite matrix (|r|^2 1 - r r^T) applied to omega, so
// omega . M_j = -mdot |r_t x omega|^2 <= 0 for any nozzle position: the
// moment always opposes the rotation (pitch and yaw damping -mdot l^2 q,
// -mdot l^2 r for a nozzle a distance l behind the CM on the axis; no roll
// damping from an on-axis nozzle). The paper's formula is physically right
// as printed and is implemented unchanged. F_j is the force that removes the
// transverse momentum the exhaust carries away (mdot omega x r_t).
//
// Dispersions of the motor's ballistics: thrust scale s and burn-rate scale k
// (config keys thrust_scale, burn_rate_scale). With F0, mdot0, m0 the tables
// and T0 their last breakpoint, the motor burns the tables k times faster and
// s times harder:
//   F_vac(t_b) = s k F0(k t_b),   mdot(t_b) = k mdot0(k t_b),   m(t_b) = m0(k t_b),
//   t_burn = T0 / k.
// So the total vacuum impulse is s I0 (k redistributes the same impulse over
// a shorter or longer burn: thrust x k, burn time / k), the propellant and
// consumables burned are the tabulated ones whatever k (the mass columns stay
// consistent with the flows), and the vacuum Isp is s times the nominal. The
// burn-out event (g_burnout) uses the scaled t_burn. The defaults s = k = 1
// give the tables bit for bit. A mass table of the stack keyed on time must
// be read at k t_b too (MassPropertiesParameters::time_scale, set from
// burn_rate_scale by the mission config).
//
// Modes (explicit input, never hidden state):
//   kNotIgnited  no thrust, no mass flow; masses at their initial values
//   kBurning     the tables at t_b; for t_b beyond the burn time the values of
//                the last breakpoint are held (the continuous extension an
//                integrator may sample before it has located burn-out)
//   kBurnedOut   no thrust, no mass flow, no jet damping; masses at their final
//                table values. The step of the thrust from F_vac(t_burn) to 0
//                happens at the switch to this mode.
// Event function: g_burnout(t_b) = t_burn - t_b, positive while burning, with
// its root at burn-out (t_burn = last breakpoint of the table / k); the mission
// switches kBurning -> kBurnedOut there. Ignition is a known time.
//
// Inputs (SolidMotorInput): t_b [s] (>= 0 when burning), p_amb [Pa],
// omega_body [rad/s] (body rate w.r.t. ECI), cm_body_m [m], SITVC deflection
// (pitch, yaw) [rad] with the convention of R(pitch, yaw) above.
// Outputs (SolidMotorOutput): forces [N] and moments about the CM [N m] in
// body axes, thrust magnitudes, mass flows [kg/s] and remaining masses [kg].
//
// Parameters (SolidMotorParameters, config: sim/config/propulsion_config.h):
//   table                  columns against burn_time_s (see SolidMotorTable)
//   nozzle_exit_area_m2    [m^2] A_e >= 0
//   nozzle_exit_body_m     [m] nozzle exit centre (station x and lateral offset y, z)
//   mounting_misalignment_rad, thrust_misalignment_rad  [rad] (pitch, yaw); default 0
//   cant_rad               [rad] designed tilt of the nozzle axis in the x-z plane
//                          (a pitch rotation R_y), default 0
//   mass_consistency_tolerance_kg  [kg] see validation; default 0.01
//   thrust_scale           [-] s > 0, default 1 (dispersions, above)
//   burn_rate_scale        [-] k > 0, default 1 (dispersions, above)
//
// Validation at construction (std::invalid_argument, naming the table's source
// file and line where there is one): at least 2 rows; all columns the same
// length; burn time starting at 0 and strictly increasing; thrust, flows and
// masses finite and >= 0; each mass column equal to its initial value minus
// the trapezoidal integral of its flow column (the exact integral of the
// linearly interpolated flow) within mass_consistency_tolerance_kg at every
// row, so that integrating dm/dt = -mdot reproduces the tabulated masses.
//
// Assumptions and limits: constant exit area (no nozzle erosion); the thrust
// acts along the rotated nozzle axis at the exit centre; F is not clipped at
// zero (if p_amb A_e > F_vac the model returns a negative thrust, a sign of
// wrong data: the shipped HS9 curve keeps F_vac >= 69 kN > 25.4 kN = p_0 A_e);
// the engine-inertia (nozzle swivel) term is not modelled, nor are the
// internal-flow terms of the variable-mass equations (MassProperties::rates()
// gives dI/dt should the mission want them); SITVC injectant
// consumption is not modelled (its mass is counted as inert).
// evaluate() is const, allocation-free and depends only on its arguments; its
// five columns share one location and one set of interpolation weights on the
// burn-time axis (Table::at_same_axes), the numbers of five look-ups bit for bit.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/table.h"

namespace rlvsim {

/// Burn state of the motor, owned by the mission and passed in explicitly.
enum class MotorMode { kNotIgnited, kBurning, kBurnedOut };

/// The motor's tables, one entry per row, all against burn time.
struct SolidMotorTable {
  std::vector<double> burn_time_s;           ///< [s] since ignition, from 0, strictly increasing
  std::vector<double> thrust_vac_N;          ///< [N] vacuum thrust
  std::vector<double> mdot_propellant_kg_s;  ///< [kg/s] propellant mass flow
  std::vector<double> mdot_consumable_kg_s;  ///< [kg/s] consumable (inert burn-off) mass flow
  std::vector<double> propellant_mass_kg;    ///< [kg] propellant remaining
  std::vector<double> consumable_mass_kg;    ///< [kg] consumables remaining
  std::string source = "solid motor table";  ///< file name, for messages
  std::vector<std::size_t> line_numbers;     ///< [-] 1-based file line of each row (optional)
};

/// Geometry and data of a solid motor (documented in the file comment).
struct SolidMotorParameters {
  SolidMotorTable table;
  double nozzle_exit_area_m2 = 0.0;                                   ///< [m^2] A_e
  Eigen::Vector3d nozzle_exit_body_m = Eigen::Vector3d::Zero();       ///< [m] from the nose tip
  Eigen::Vector2d mounting_misalignment_rad = Eigen::Vector2d::Zero();  ///< [rad] (pitch, yaw)
  double cant_rad = 0.0;                                              ///< [rad] pitch-plane cant
  Eigen::Vector2d thrust_misalignment_rad = Eigen::Vector2d::Zero();  ///< [rad] (pitch, yaw)
  double mass_consistency_tolerance_kg = 0.01;                        ///< [kg]
  double thrust_scale = 1.0;     ///< [-] s: F_vac = s k F0(k t_b) (file comment)
  double burn_rate_scale = 1.0;  ///< [-] k: tables read at k t_b, burn time T0 / k
  /// Along burn time (model/table.h); "cubic" is C1 (no kink at the breakpoints).
  TableInterpolation interpolation = TableInterpolation::kLinear;
};

struct SolidMotorInput {
  double burn_time_s = 0.0;                                  ///< [s] t_b, time since ignition
  MotorMode mode = MotorMode::kBurning;
  double ambient_pressure_Pa = 0.0;                          ///< [Pa] p_amb
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();      ///< [rad/s] w.r.t. ECI, body axes
  Eigen::Vector3d cm_body_m = Eigen::Vector3d::Zero();       ///< [m] CM from the nose tip
  Eigen::Vector2d sitvc_deflection_rad = Eigen::Vector2d::Zero();  ///< [rad] (pitch, yaw)
};

struct SolidMotorOutput {
  Eigen::Vector3d F_thrust_body_N = Eigen::Vector3d::Zero();        ///< [N] F d
  Eigen::Vector3d M_thrust_cm_body_N_m = Eigen::Vector3d::Zero();    ///< [N m] r_t x F d
  Eigen::Vector3d F_jet_damping_body_N = Eigen::Vector3d::Zero();   ///< [N] eq. 16
  Eigen::Vector3d M_jet_damping_cm_body_N_m = Eigen::Vector3d::Zero();  ///< [N m] eq. 17
  Eigen::Vector3d F_body_N = Eigen::Vector3d::Zero();               ///< [N] thrust + jet damping
  Eigen::Vector3d M_cm_body_N_m = Eigen::Vector3d::Zero();           ///< [N m] thrust + jet damping
  Eigen::Vector3d thrust_direction_body = Eigen::Vector3d::UnitX();  ///< [-] unit vector d
  Eigen::Vector3d r_nozzle_from_cm_body_m = Eigen::Vector3d::Zero();  ///< [m] r_t
  double thrust_vac_N = 0.0;          ///< [N] F_vac(t_b)
  double thrust_N = 0.0;              ///< [N] F = F_vac - p_amb A_e
  double mdot_kg_s = 0.0;             ///< [kg/s] total mass flow out (dm/dt = -mdot)
  double mdot_propellant_kg_s = 0.0;  ///< [kg/s]
  double mdot_consumable_kg_s = 0.0;  ///< [kg/s]
  double propellant_mass_kg = 0.0;    ///< [kg] remaining
  double consumable_mass_kg = 0.0;    ///< [kg] remaining
};

class SolidMotor {
 public:
  /// Validates (see file comment) and builds the tables; throws
  /// std::invalid_argument naming the source file and line.
  explicit SolidMotor(SolidMotorParameters parameters);

  /// Forces, moments and flows for the given inputs; std::invalid_argument
  /// for t_b < 0 in mode kBurning.
  SolidMotorOutput evaluate(const SolidMotorInput& input) const;

  /// [s] Event function t_burn - t_b: root at burn-out, positive before.
  double g_burnout(double burn_time_s) const { return burn_time_s_ - burn_time_s; }

  /// [s] burn time t_burn (last breakpoint of the table / burn_rate_scale).
  double burn_time_s() const { return burn_time_s_; }
  /// [N s] trapezoidal integral of the vacuum thrust over the burn (exact for
  /// the linearly interpolated table), times thrust_scale.
  double total_vacuum_impulse_Ns() const { return total_vacuum_impulse_Ns_; }
  /// [kg] propellant and consumable masses at ignition and at burn-out.
  double initial_propellant_mass_kg() const;
  double initial_consumable_mass_kg() const;
  double final_propellant_mass_kg() const;
  double final_consumable_mass_kg() const;
  /// [-] thrust direction without SITVC deflection (mounting, cant, misalignment).
  const Eigen::Vector3d& nominal_thrust_direction_body() const { return direction_body_; }
  const SolidMotorParameters& parameters() const { return parameters_; }

 private:
  SolidMotorParameters parameters_;
  Table thrust_vac_N_;          ///< [N] F_vac(t_b)
  Table mdot_propellant_kg_s_;  ///< [kg/s]
  Table mdot_consumable_kg_s_;  ///< [kg/s]
  Table propellant_mass_kg_;    ///< [kg]
  Table consumable_mass_kg_;    ///< [kg]
  double burn_time_s_ = 0.0;              ///< [s] t_burn
  double total_vacuum_impulse_Ns_ = 0.0;  ///< [N s]
  Eigen::Vector3d direction_body_ = Eigen::Vector3d::UnitX();  ///< [-] d without SITVC
};

/// R(pitch, yaw) v = R_z(yaw) R_y(pitch) v: the right-handed rotations of a
/// vector about +y_body, then +z_body, of the file comment (exposed for tests
/// and for the autopilot's sign checks).
Eigen::Vector3d rotate_pitch_yaw(const Eigen::Vector3d& v, double pitch_rad, double yaw_rad);

}  // namespace rlvsim
