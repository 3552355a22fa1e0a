#pragma once
// ControlAllocation: the control-sharing logic of paper section 3.8 (with the
// sequences of section 4) -- it shares the autopilot's roll, pitch and yaw
// moment demands among SITVC, the four booster fins, the RCS and the winged
// body's aerodynamic surfaces, and returns every surface's commanded
// deflection and the RCS torque.
//
// Units of sharing. Every plant is described to the allocator by its control
// effectiveness E [N m/rad]: the moment about a body axis at the CM per radian
// of its deflection at the current flight condition, evaluated by the caller
// from the aerodynamic and propulsion models (e.g. E = q S c Cm_delta). A
// surface asked for a residual moment M_res deflects
//   delta = clamp(M_res / E, lo, hi),  delivers E delta,  passes on M_res - E delta
// (sequential saturation: each next surface takes what the previous could not).
// E = 0 means the plant is unavailable (delta = 0).
//
// Sign conventions (paper section 4): elevon and body-flap trailing edge down
// positive; a rudder with its trailing edge towards +y_body (starboard)
// positive (the paper: "deflected towards right is positive"). Outer
// elevons: delta_L = sym + diff,
// delta_R = sym - diff (diff > 0: left trailing edge down, right up: a
// right-wing-down, positive roll moment). Inner elevons: symmetric only.
// Rudders: delta_L = yaw - flare, delta_R = yaw + flare (flare >= 0 opens both
// outwards, the speed brake). SITVC: equivalent nozzle deflections; with the
// nozzle at body station x_n behind the CM at x_cm (positions measured from a
// body reference point at the nose tip, x positive forward, so stations behind
// the nose are negative), delta_pitch > 0 turns the thrust towards +z_body and
// delta_yaw > 0 towards -y_body, E_sitvc = T (x_cm - x_n) > 0 for both.
//
// Four-fin mixing (parameter fin_layout). Seen from behind (looking along
// +x_body), fin k (k = 1..4) sits at roll angle phi_k = phi_1 + (k - 1) 90 deg
// from +y_body towards +z_body: "plus" phi_1 = 0 (fin 1 starboard, 2 bottom,
// 3 port, 4 top: the WBRV booster, config/wbrv/mass/derive_mass.py), "cross"
// phi_1 = 45 deg (fin 1 lower right, 2 lower left, 3 upper left, 4 upper
// right). delta_k > 0 rotates fin k about its outward radial axis
// n_k = (0, cos phi_k, sin phi_k) by the right-hand rule, so its side force is
// N_delta delta_k along n_k x x_body = (0, sin phi_k, -cos phi_k). With the fin
// centre of pressure at lever l = x_fin - x_cm < 0 and radius rho, fin k adds
// the moment N_delta delta_k (-rho, l cos phi_k, l sin phi_k). The mixing from
// the pitch and yaw coordinates (delta_p, delta_y) is
//   delta_k = (cos phi_k delta_p + sin phi_k delta_y) / c,  c = max_k |cos phi_k|,
//   plus:  B = [ 1 0 ; 0 1 ; -1 0 ; 0 -1 ]       (rows: fins 1..4)
//   cross: B = [ 1 1 ; -1 1 ; -1 -1 ; 1 -1 ]
// Each column sums to zero (no roll: the roll moment is -rho N_delta sum delta_k)
// and the columns are orthogonal in their moments (the pitch column gives no
// yaw and vice versa); E_fin_pitch = E_fin_yaw = l N_delta sum_k cos^2 phi_k / c
// = 2 l N_delta (plus), 2 sqrt(2) l N_delta (cross). When the largest |delta_k|
// of the request exceeds delta_fin,max, delta_p and delta_y are scaled down by
// the same factor (the direction of the demand is kept).
//
// Sharing logic (explicit modes, never hidden state; ControlModes):
//   kAscent (booster attached):
//     pitch, yaw  fins asked for w_f(q) M, the rest (including what the fins
//                 cannot give) to SITVC: at lift-off SITVC alone, as q rises
//                 the fins take over smoothly, and above the blend SITVC only
//                 augments saturated fins. After burnout E_sitvc = 0.
//     roll        differential outer elevons asked for w_r(q) M_roll within
//                 +-delta_roll,max, the rest to the RCS (RCS alone at low q).
//     w(q) = smoothstep((q - q_start) / (q_end - q_start)), 3x^2 - 2x^3 on [0, 1]
//     (C1 in q: no switch, no event).
//   kDescent (winged body alone), effectors kRcs (q < 2 kPa): RCS on all three
//     axes, every surface at zero.
//   kDescent, effectors kAerodynamic (q > 2 kPa):
//     roll        differential outer elevons first, |diff| <= delta_roll,max
//                 (roll has priority on the outer elevons);
//     pitch       body flap, then [speed brake, if the window is open and the
//                 option is on: rudder flare in [0, f_sb delta_rudder,max],
//                 f_sb = 2/3], then inner elevons, then outer elevons
//                 symmetrically within +-(delta_elevon,max - |diff|);
//     yaw         rudders (kEnabled: alpha < 10 deg and q > 2 kPa) within
//                 +-(delta_rudder,max - flare); otherwise the RCS if
//                 yaw_rcs_when_rudder_disabled, else nothing.
// RCS law: a continuous saturating linear law per axis,
//   T_rcs,i = clamp(M_i, -T_max,i, T_max,i),
// the time-averaged torque of a pulse-width-modulated thruster pair. Real
// thrusters are on/off with a dead band: that would make the right-hand side
// discontinuous at every firing, which root-finding cannot afford.
// What no plant can deliver is reported as unallocated_moment_body.
//
// g-functions of the mode switches (the mission locates them as events and
// sets the modes; modes_for() gives the modes of a flight condition):
//   g_aero_handover(q)        = q - q_aero            (2000 Pa; > 0: aerodynamic)
//   g_speed_brake_upper(Mach) = Mach - Mach_sb,max    (3; window open below)
//   g_speed_brake_lower(Mach) = Mach - Mach_sb,min    (1.2; window open above)
//   g_rudder_alpha(alpha)     = alpha - alpha_rudder  (10 deg; rudder yaw below)
// and, for each saturation kink, SaturationMargins (> 0 inside the limits,
// < 0 where a limit clips; an idle plant reports its full limit).
//
// Inputs (ControlAllocationInputs): moment demand [N m] [roll, pitch, yaw] in
// body axes; q [Pa]; Mach [-]; alpha [rad]; effectiveness [N m/rad]; the modes.
// Outputs (ControlAllocationOutput): deflections [rad] of the four fins, the
// SITVC pitch and yaw, the body flap, the inner and outer elevons (left, right)
// and the rudders (left, right); RCS torque [N m]; the delivered (linear:
// E delta + T_rcs) and unallocated moments [N m]; the blend weights; margins.
//
// Parameters (ControlAllocationParameters, config /control_allocation, see
// sim/config/gnc_config.h): limits [rad] > 0: fins, SITVC, body flap (paper: 20 deg),
// elevons (paper: 30 deg), outer-elevon roll share (<= elevon limit), rudders;
// fin layout (plus or cross);
// speed-brake fraction f_sb in (0, 1] (paper: 2/3); RCS torque limits [N m]
// >= 0; blend ranges 0 <= q_start < q_end [Pa]; switch thresholds q_aero [Pa],
// 0 < Mach_sb,min < Mach_sb,max, alpha_rudder [rad] (paper: 2 kPa, 1.2, 3,
// 10 deg); options use_speed_brake, yaw_rcs_when_rudder_disabled.
//
// Assumptions and limits: effectiveness is linear in deflection and the
// surfaces do not interact (no elevon-body-flap interference, no cross-axis
// terms such as the roll of a deflected rudder); the sequence is a priority
// scheme, not an optimal allocation; actuator dynamics are not here (second
// order, section 3.8: the commanded deflections are their inputs). The mode
// switches step the deflections (e.g. at q = 2 kPa): the paper leaves a smooth
// switch-over for future work, the g-functions let the mission stop there.

#include <array>

#include <Eigen/Core>

namespace rlvsim {

enum class FlightPhase { kAscent, kDescent };                 ///< booster attached / winged body alone
enum class ControlEffectors { kRcs, kAerodynamic };           ///< descent: q below / above q_aero
enum class SpeedBrakeWindow { kClosed, kOpen };               ///< open for Mach_sb,min < Mach < Mach_sb,max
enum class RudderYaw { kDisabled, kEnabled };                 ///< enabled for alpha < alpha_rudder and q > q_aero
enum class FinLayout { kPlus, kCross };                       ///< booster fin positions (file comment)

struct ControlModes {
  FlightPhase phase = FlightPhase::kAscent;
  ControlEffectors effectors = ControlEffectors::kRcs;
  SpeedBrakeWindow speed_brake = SpeedBrakeWindow::kClosed;
  RudderYaw rudder = RudderYaw::kDisabled;
};

/// [N m/rad] moment per radian of each plant's deflection (sign as it comes,
/// conventions in the file comment), at the current flight condition.
struct ControlEffectiveness {
  double fin_pitch = 0.0;           ///< [N m/rad] pitch moment per rad of delta_p (four-fin mix)
  double fin_yaw = 0.0;             ///< [N m/rad] yaw moment per rad of delta_y (four-fin mix)
  double sitvc_pitch = 0.0;         ///< [N m/rad] T (x_cm - x_n) while thrusting, 0 after burnout
  double sitvc_yaw = 0.0;           ///< [N m/rad]
  double body_flap_pitch = 0.0;     ///< [N m/rad]
  double speed_brake_pitch = 0.0;   ///< [N m/rad] per rad of rudder flare
  double inner_elevon_pitch = 0.0;  ///< [N m/rad] both inner elevons together
  double outer_elevon_pitch = 0.0;  ///< [N m/rad] both outer elevons together, symmetric
  double outer_elevon_roll = 0.0;   ///< [N m/rad] per rad of differential deflection
  double rudder_yaw = 0.0;          ///< [N m/rad] both rudders together
};

struct ControlAllocationParameters {
  FinLayout fin_layout = FinLayout::kPlus;           ///< the WBRV booster's fins are in "+"
  double fin_max_rad = 0.2617993877991494;           ///< [rad] 15 deg (representative)
  double sitvc_max_rad = 0.06981317007977318;        ///< [rad] 4 deg (representative)
  double body_flap_max_rad = 0.3490658503988659;     ///< [rad] 20 deg (paper section 4)
  double elevon_max_rad = 0.5235987755982988;        ///< [rad] 30 deg (paper section 4)
  double outer_elevon_roll_max_rad = 0.17453292519943295;  ///< [rad] 10 deg (representative)
  double rudder_max_rad = 0.5235987755982988;        ///< [rad] 30 deg (representative)
  double speed_brake_fraction = 2.0 / 3.0;           ///< [-] f_sb (paper section 4)
  Eigen::Vector3d rcs_torque_max_N_m{300.0, 1000.0, 1000.0};  ///< [N m] roll, pitch, yaw (representative)
  double fin_blend_start_Pa = 1000.0;                ///< [Pa] fins start to take pitch/yaw
  double fin_blend_end_Pa = 5000.0;                  ///< [Pa] fins take everything they can
  double roll_blend_start_Pa = 2000.0;               ///< [Pa] ascent: elevons start to take roll
  double roll_blend_end_Pa = 5000.0;                 ///< [Pa]
  double aero_handover_Pa = 2000.0;                  ///< [Pa] q_aero (paper section 3.8)
  double speed_brake_mach_min = 1.2;                 ///< [-] (paper section 4)
  double speed_brake_mach_max = 3.0;                 ///< [-] (paper section 4)
  double rudder_alpha_max_rad = 0.17453292519943295; ///< [rad] 10 deg (paper section 3.8)
  bool use_speed_brake = true;                       ///< the modified sharing logic of section 4
  bool yaw_rcs_when_rudder_disabled = true;          ///< RCS yaw in descent while the rudders are off
};

struct ControlAllocationInputs {
  Eigen::Vector3d moment_demand_body_N_m = Eigen::Vector3d::Zero();  ///< [N m] roll, pitch, yaw
  double dynamic_pressure_Pa = 0.0;  ///< [Pa]
  double mach = 0.0;                 ///< [-]
  double alpha_rad = 0.0;            ///< [rad]
  ControlEffectiveness effectiveness;
};

struct SurfaceCommands {
  std::array<double, 4> fin_rad{};       ///< [rad] fins 1..4 (file comment)
  double sitvc_pitch_rad = 0.0;          ///< [rad]
  double sitvc_yaw_rad = 0.0;            ///< [rad]
  double body_flap_rad = 0.0;            ///< [rad] trailing edge down > 0
  double inner_elevon_left_rad = 0.0;    ///< [rad]
  double inner_elevon_right_rad = 0.0;   ///< [rad]
  double outer_elevon_left_rad = 0.0;    ///< [rad]
  double outer_elevon_right_rad = 0.0;   ///< [rad]
  double rudder_left_rad = 0.0;          ///< [rad] trailing edge to the right > 0
  double rudder_right_rad = 0.0;         ///< [rad]
};

/// Distance of each plant's request from its limit [rad, or N m for the RCS]:
/// > 0 inside, < 0 clipped; each zero crossing is a kink of the allocation.
struct SaturationMargins {
  double fins = 0.0;               ///< delta_fin,max - max_k |delta_k| of the request
  double sitvc_pitch = 0.0;
  double sitvc_yaw = 0.0;
  double body_flap = 0.0;
  double speed_brake = 0.0;        ///< upper limit only (the lower edge, 0, is reached
                                   ///< only when the body flap saturates: its kink)
  double inner_elevon = 0.0;
  double outer_elevon_pitch = 0.0;
  double outer_elevon_roll = 0.0;
  double rudder_yaw = 0.0;
  Eigen::Vector3d rcs_N_m = Eigen::Vector3d::Zero();  ///< [N m] roll, pitch, yaw
};

struct ControlAllocationOutput {
  SurfaceCommands deflections;
  double speed_brake_flare_rad = 0.0;                             ///< [rad] rudder flare (>= 0)
  Eigen::Vector3d rcs_torque_body_N_m = Eigen::Vector3d::Zero();  ///< [N m] roll, pitch, yaw
  Eigen::Vector3d delivered_moment_body_N_m = Eigen::Vector3d::Zero();    ///< [N m]
  Eigen::Vector3d unallocated_moment_body_N_m = Eigen::Vector3d::Zero();  ///< [N m] demand - delivered
  double fin_share = 0.0;   ///< [-] w_f(q) (ascent)
  double roll_share = 0.0;  ///< [-] w_r(q) (ascent)
  SaturationMargins margins;
};

class ControlAllocation {
 public:
  /// Validates the parameters (file comment); throws std::invalid_argument
  /// naming the parameter.
  explicit ControlAllocation(ControlAllocationParameters parameters);

  /// Shares the demand in the given modes.
  ControlAllocationOutput allocate(const ControlAllocationInputs& in, const ControlModes& modes) const;

  // g-functions of the mode switches (file comment).
  double g_aero_handover(double dynamic_pressure_Pa) const { return dynamic_pressure_Pa - p_.aero_handover_Pa; }
  double g_speed_brake_upper(double mach) const { return mach - p_.speed_brake_mach_max; }
  double g_speed_brake_lower(double mach) const { return mach - p_.speed_brake_mach_min; }
  double g_rudder_alpha(double alpha_rad) const { return alpha_rad - p_.rudder_alpha_max_rad; }

  /// The modes of a flight condition by strict inequalities: q > q_aero,
  /// Mach_sb,min < Mach < Mach_sb,max, alpha < alpha_rudder and q > q_aero.
  /// Exactly on a threshold an event handler should pick by the direction of
  /// the crossing instead.
  ControlModes modes_for(FlightPhase phase, double dynamic_pressure_Pa, double mach, double alpha_rad) const;

  /// [-] the fin mixing matrix B (file comment).
  const Eigen::Matrix<double, 4, 2>& fin_mixing() const { return fin_mixing_; }

  /// [-] smoothstep blend of q between start and end (0 below, 1 above).
  static double blend(double dynamic_pressure_Pa, double start_Pa, double end_Pa);

  const ControlAllocationParameters& parameters() const { return p_; }

 private:
  void allocate_ascent(const ControlAllocationInputs& in, ControlAllocationOutput& out) const;
  void allocate_descent_aero(const ControlAllocationInputs& in, const ControlModes& modes,
                             ControlAllocationOutput& out) const;
  void allocate_rcs(int axis, double demand_N_m, ControlAllocationOutput& out) const;

  ControlAllocationParameters p_;
  /// [-] mixing matrix B: fin k deflection = B(k, 0) delta_p + B(k, 1) delta_y.
  Eigen::Matrix<double, 4, 2> fin_mixing_;
};

}  // namespace rlvsim
