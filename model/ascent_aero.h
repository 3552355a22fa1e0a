#pragma once
// Aerodynamics of the ascent stack (the winged body on top of the booster):
// AscentAero, the small-angle-of-attack model of eq. 22, and LiftoffNodalAero,
// the nodal lift-off model of eq. 20-21, with the g-function of the switch
// from the second to the first. (Two small classes in one header because they
// are the two halves of one phase's aerodynamics and share the mode enum.)
//
// Frames and stations: body axes, x forward along the stack axis, y
// starboard, z down; positions from the body reference point at the stack's
// nose tip (= the winged body's nose tip), so stations behind it are negative.
// The paper measures stations as distances from the nose, positive aft
// (X_i, l_CG, X_CP); with x = -distance its lever arm (l_CG - X_CP) is
// (x_cp - x_cm) here, and every moment below is the cross product
// (r_cp - r_cm) x F, which equals the paper's expressions for a CM on the axis.
//
// AscentAero (eq. 22), coefficients tabulated against Mach (clamped):
//   F_x = -CA q S                                   axial force, along -x for CA > 0
//   F_y =  CS_beta beta q S                         CS_beta < 0: beta > 0 pushes to -y
//   F_z = -CN_alpha (alpha - alpha0) q S            the normal force N acts along -z
// The paper writes FAZ = CN_alpha (alpha - alpha0) Q S for the normal force N
// itself (positive up, i.e. along -z); the minus sign here is that direction.
//   M = (r_cpN - r_cm) x [F_x, 0, F_z] + (r_cpS - r_cm) x [0, F_y, 0]
//       + [Cr q S l_ref + RM, Cm0 q S l_ref, 0]
// with r_cpN = [x_cp_normal, 0, 0] (the axial force also acts on the axis) and
// r_cpS = [x_cp_side, 0, 0]. For r_cm = [x_cm, 0, 0] this is eq. 22:
//   M_y = N (x_cp - x_cm) + Cm0 q S l_ref   (= FAZ (l_CG - X_CP) + Cm0 Q S l_ref)
//   M_z = F_y (x_cpS - x_cm)                (= FAY (l_CG - Z_CY))
// so a centre of pressure behind the CM gives a restoring moment.
// Valid for small angles (the paper: alpha < 3 deg); no rate damping (eq. 22
// has none; jet damping belongs to the propulsion model).
//
// LiftoffNodalAero (eq. 20-21), for the pad and the first seconds of flight,
// when the wind makes the angle of attack large: per node i at station x_i,
// tables of the total angle of attack alpha_t = acos(cos(alpha) cos(beta))
// in [0, pi] (clamped), with the aerodynamic roll angle phi of the crossflow
// (cos(phi) = w/sqrt(v^2 + w^2), sin(phi) = v/sqrt(v^2 + w^2); phi = 0 without
// crossflow):
//   N_i = q SC_N,i(alpha_t) cos(phi)   along -z     N = sum N_i   (eq. 20)
//   S_i = q SC_S,i(alpha_t) sin(phi)   along +y     S = sum S_i
//   A_i = q SC_A,i(alpha_t)            along -x     A = sum A_i
//   M   = sum (r_i - r_cm) x [-A_i, S_i, -N_i] + [sum q SC_r,i(alpha_t) l_ref + RM, 0, 0]   (eq. 21)
// r_i = [x_i, 0, 0]; on the axis PM = sum N_i (x_i - x_cm), YM = sum S_i (x_i - x_cm).
// SC_N and SC_S must vanish at alpha_t = 0 (checked), where phi is undefined.
// For small angles, N_i -> q SC_N,i'(0) alpha, so nodes whose slopes are those
// of the small-alpha model make the two models agree at the switch.
//
// Switch (a discrete mode, located by the integrator's root-finding): the
// lead passes AscentAeroMode; switch_g() is continuous, negative while the
// nodal model applies and crosses zero upwards when the stack has risen
// switch_value metres above the pad (kHeightAbovePad) or switch_value seconds
// have passed since lift-off (kTimeSinceLiftoff).
//
// Uncertainty (dispersions; AscentAeroUncertainty, config key "uncertainty"
// of the stack aero, sim/config/aero_config.h), C -> scale C + offset
// (model/aero_uncertainty.h) for
//   CA  axial force coefficient          CN  normal force coefficient CN_alpha (alpha - alpha0)
//   CS  side force coefficient CS_beta beta   Cm  the pitching couple Cm0
//   Cl  the rolling moment coefficient Cr of eq. 22
// and cp_shift_m [m], added to the body x of every centre of pressure
// (positive forward: a smaller static margin). Small-alpha model: exactly
// the above. Nodal model: each node's A_i, N_i, S_i and roll area SC_r,i are
// multiplied by the CA, CN, CS and Cl scales, every station moves by
// cp_shift_m, and the offsets add -offset_CA q S along x and -offset_CN q S
// along z at the nodes' normal-force centre at small angle (the stations
// weighted by the slopes dSC_N,i/d alpha_t at 0), +offset_CS q S along y at
// their side-force centre (weighted by dSC_S,i/d alpha_t at 0), offset_Cm q S
// l_ref about y and offset_Cl q S l_ref about x, so that both models see
// the same dispersion at the switch when their small-angle slopes agree. The
// nodal model has no pitching couple, so scale_Cm has nothing to multiply
// there. The defaults (scale 1, offset 0, shift 0) give the nominal loads bit
// for bit.
//
// Inputs: AirData (Mach, alpha, beta [rad], q [Pa]); r_cm [m] body axes;
// roll_moment_N_m [N m], RM of eq. 21-22 (RCS, control surfaces, fin and
// surface misalignments), added to M_x. Outputs: AeroLoads (F_body [N],
// M about the CM [N m]).
// Pure: const, allocation-free, no hidden state.

#include <vector>

#include <Eigen/Dense>

#include "model/aero_uncertainty.h"
#include "model/air_data.h"
#include "model/constant_aero.h"
#include "model/table.h"

namespace rlvsim {

/// Dispersion of the stack's coefficients and centres of pressure (file comment).
struct AscentAeroUncertainty {
  CoefficientUncertainty CA, CN, CS, Cm, Cl;
  double cp_shift_m = 0.0;  ///< [m] added to the body x of every centre of pressure (forward > 0)
};

struct AscentAeroParameters {
  double reference_area_m2 = 0.7853981633974483;  ///< [m^2] S: booster cross-section pi/4 (1.0 m diameter)
  double reference_length_m = 1.0;                 ///< [m] l_ref: booster diameter
  double roll_moment_coefficient = 0.0;            ///< [-] Cr of eq. 22 (misalignments), usually 0
  Table CA = Table::constant(0.0, "CA");                      ///< [-] axial force, (mach)
  Table CN_alpha_per_rad = Table::constant(0.0, "CN_alpha");  ///< [1/rad] normal-force slope, (mach)
  Table alpha0_rad = Table::constant(0.0, "alpha0");          ///< [rad] angle of zero normal force, (mach)
  Table Cm0 = Table::constant(0.0, "Cm0");                    ///< [-] pitching couple at alpha0, (mach)
  Table x_cp_normal_m = Table::constant(0.0, "x_cp_normal");  ///< [m] station of the normal force, (mach)
  Table CS_beta_per_rad = Table::constant(0.0, "CS_beta");    ///< [1/rad] side-force slope (< 0), (mach)
  Table x_cp_side_m = Table::constant(0.0, "x_cp_side");      ///< [m] station of the side force, (mach)
  AscentAeroUncertainty uncertainty;                          ///< (uncertainty)
};

class AscentAero {
 public:
  /// Validates (positive S and l_ref; every table 0-D or 1-D on "mach");
  /// throws std::invalid_argument naming the table.
  explicit AscentAero(AscentAeroParameters parameters);

  /// Eq. 22 loads; cm_body_m [m] from the nose tip; roll_moment_N_m [N m] = RM.
  AeroLoads loads(const AirData& air, const Eigen::Vector3d& cm_body_m, double roll_moment_N_m) const;

  const AscentAeroParameters& parameters() const { return p_; }

 private:
  AscentAeroParameters p_;
};

/// Which ascent model applies (the lead's discrete mode).
enum class AscentAeroMode { kLiftoffNodal, kSmallAlpha };

/// What ends the nodal lift-off model.
enum class LiftoffSwitchCriterion { kHeightAbovePad, kTimeSinceLiftoff };

/// One node of eq. 20-21; every table on the axis "alpha_total_rad" (or 0-D).
struct LiftoffNode {
  double x_body_m = 0.0;                               ///< [m] station (negative behind the nose tip)
  Table SC_N_m2 = Table::constant(0.0, "SC_N");        ///< [m^2] normal-force area, N_i = q SC_N cos(phi)
  Table SC_S_m2 = Table::constant(0.0, "SC_S");        ///< [m^2] side-force area, S_i = q SC_S sin(phi)
  Table SC_A_m2 = Table::constant(0.0, "SC_A");        ///< [m^2] axial-force area, A_i = q SC_A
  Table SC_r_m2 = Table::constant(0.0, "SC_r");        ///< [m^2] roll area, RM_i = q SC_r l_ref
};

struct LiftoffNodalAeroParameters {
  double reference_area_m2 = 0.7853981633974483;  ///< [m^2] S of the uncertainty offsets (as AscentAero's)
  double reference_length_m = 1.0;  ///< [m] l_ref of the roll term (booster diameter)
  std::vector<LiftoffNode> nodes;   ///< at least one
  /// [-] what ends the nodal model (a choice, not data; config key liftoff/switch)
  LiftoffSwitchCriterion switch_criterion = LiftoffSwitchCriterion::kHeightAbovePad;
  double switch_value = 100.0;      ///< [m] height above the pad, or [s] time since lift-off, > 0
  AscentAeroUncertainty uncertainty;  ///< (the stack aero's uncertainty)
};

class LiftoffNodalAero {
 public:
  /// Validates (nodes present, finite stations, table axes, SC_N = SC_S = 0 at
  /// alpha_t = 0, positive l_ref and switch value); throws std::invalid_argument.
  explicit LiftoffNodalAero(LiftoffNodalAeroParameters parameters);

  /// Eq. 20-21 loads; cm_body_m [m] from the nose tip; roll_moment_N_m [N m] = RM.
  AeroLoads loads(const AirData& air, const Eigen::Vector3d& cm_body_m, double roll_moment_N_m) const;

  /// g of the switch to the small-alpha model: height_above_pad_m - switch_value
  /// or time_since_liftoff_s - switch_value (negative: nodal model).
  double switch_g(double time_since_liftoff_s, double height_above_pad_m) const;

  const LiftoffNodalAeroParameters& parameters() const { return p_; }
  /// [m] body x of the normal- and side-force centres at small angle (nominal
  /// stations; where the uncertainty offsets act, before cp_shift_m).
  double normal_force_centre_m() const { return x_normal_centre_m_; }
  double side_force_centre_m() const { return x_side_centre_m_; }

 private:
  LiftoffNodalAeroParameters p_;
  double x_normal_centre_m_ = 0.0;  ///< [m]
  double x_side_centre_m_ = 0.0;    ///< [m]
};

/// The loads of the model selected by `mode` (the lead switches the mode at
/// the root of LiftoffNodalAero::switch_g).
AeroLoads ascent_aero_loads(AscentAeroMode mode, const LiftoffNodalAero& liftoff, const AscentAero& small_alpha,
                            const AirData& air, const Eigen::Vector3d& cm_body_m, double roll_moment_N_m);

}  // namespace rlvsim
