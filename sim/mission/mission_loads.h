#pragma once
// MissionLoads: the aerodynamic loads of the WBRV and the control
// effectiveness of its plants for a given set of surface deflections, shared by
// the 6-DOF mission (deflections = actuator states) and the point-mass mode
// (deflections = the trim found from the same tables). One job: from the
// flight condition and the deflections to forces, moments and dM/d(delta).
//
// Deflections are given in the control-allocation convention
// (model/control_allocation.h SurfaceCommands: rudders trailing edge right
// positive, SITVC pitch > 0 turning the thrust towards +z_body); they are
// turned here into the aero tables' convention (model/winged_body_aero.h:
// rudders trailing edge left positive, speed brake = total flare) and the
// motor's (model/solid_motor.h: rotations right-handed about body y and z).
//
// Loads:
//   stack         eq. 20-22 (lift-off nodal or small-alpha model) with the
//                 roll moment of the differential outer elevons (eq. 22 RM)
//                 and the fin-tip forces (four fins, "plus" or "cross").
//   winged body   eq. 23-30 about the CM.
// Effectiveness [N m/rad] (what the allocator needs): fins and SITVC for the
// stack, surface derivatives of the winged body from the tables' slopes at
// zero deflections (the tables are linear within a cell: the slopes are
// exact; at a breakpoint the mean of the two cells', as a central difference
// would give). Pure: every method is const.

#include <array>

#include <Eigen/Core>

#include "model/air_data.h"
#include "model/ascent_aero.h"
#include "model/constant_aero.h"
#include "model/control_allocation.h"
#include "model/solid_motor.h"
#include "model/winged_body_aero.h"
#include "sim/config/mission_config.h"

namespace rlvsim {

struct StackLoads {
  AeroLoads total;  ///< [N, N m] body aero + fins, about the CM
  AeroLoads fins;   ///< [N, N m] the fin-tip forces alone
};

/// What the descent needs of the winged body at one flight condition
/// (MissionLoads::winged_body_flight).
struct WingedBodyFlightLoads {
  AeroLoads loads;                    ///< [N, N m] at the deflections, about the CM (winged_body())
  AeroLoads loads_at_zero_deflections;  ///< [N, N m] all surfaces at 0 (the trim feedforward's moment)
  ControlEffectiveness effectiveness;   ///< effectiveness(false, ...)
};

class MissionLoads {
 public:
  /// Keeps references: the models and the config outlive this object (members of the same system).
  MissionLoads(const MissionConfig& mission, const AscentAero& small_alpha, const LiftoffNodalAero& liftoff,
               const WingedBodyAero& winged_body);

  /// The winged body's aero deflections (table convention) of allocation-convention commands.
  static SurfaceDeflections aero_deflections(const SurfaceCommands& d);
  /// [rad] rudder flare (right - left) / 2, the speed-brake opening.
  static double speed_brake_flare_rad(const SurfaceCommands& d) { return 0.5 * (d.rudder_right_rad - d.rudder_left_rad); }
  /// [rad] SITVC deflections in the motor model's convention (pitch, yaw).
  static Eigen::Vector2d motor_sitvc_rad(const SurfaceCommands& d) {
    return -Eigen::Vector2d(d.sitvc_pitch_rad, d.sitvc_yaw_rad);
  }

  /// The motor's output scaled by the ignition transient: thrust, moments and
  /// mass flow times smoothstep(t / rise_time_s) (3x^2 - 2x^3 on [0, 1]), so
  /// that thrust grows continuously from zero on the pad and the lift-off
  /// event (thrust = weight) has a root to find.
  static void apply_ignition_rise(SolidMotorOutput& motor, double t, double rise_time_s);

  /// Stack: eq. 20-22 with the outer-elevon roll moment and the fin-tip forces.
  StackLoads stack(AscentAeroMode mode, const AirData& air, const Eigen::Vector3d& cm_body_m,
                   const SurfaceCommands& d) const;
  /// Winged body: eq. 23-30 about the CM; omega_air_body [rad/s] rates relative to the air.
  AeroLoads winged_body(const AirData& air, const Eigen::Vector3d& omega_air_body, const SurfaceCommands& d,
                        const Eigen::Vector3d& cm_body_m) const;

  /// Winged body at beta = 0, zero rates and symmetric deflections (left =
  /// right, no rudder yaw, no flare): the longitudinal build-up alone (the
  /// lateral coefficients vanish there), about the CM. The point-mass trim's
  /// inner passes (sim/mission/point_mass_mission.h).
  AeroLoads winged_body_symmetric(const AirData& air, const SurfaceCommands& d, const Eigen::Vector3d& cm_body_m) const;

  /// winged_body(air, omega, d, cm), WingedBodyAero::evaluate(air, omega,
  /// SurfaceDeflections{}, cm).loads and effectiveness(false, air, cm, ...),
  /// bit for bit, at one WingedBodyAero::Condition: the Mach and alpha
  /// locations and the look-ups the three share (basic and sideslip data,
  /// the zero-deflection increments when d is zero) are done once.
  WingedBodyFlightLoads winged_body_flight(const AirData& air, const Eigen::Vector3d& omega_air_body,
                                           const SurfaceCommands& d, const Eigen::Vector3d& cm_body_m) const;

  /// Control effectiveness at this flight condition. Stack: thrust_N [N] of a
  /// burning motor (0 after burnout) and nozzle_arm_x_m [m], x of the nozzle
  /// from the CM in body axes (< 0: behind).
  ControlEffectiveness effectiveness(bool stacked, const AirData& air, const Eigen::Vector3d& cm_body_m,
                                     double thrust_N, double nozzle_arm_x_m) const;

 private:
  const MissionConfig& mission_;
  const AscentAero& small_alpha_;
  const LiftoffNodalAero& liftoff_;
  /// The winged-body surface effectiveness at zero deflections (the part of effectiveness() it computes).
  void winged_body_effectiveness(WingedBodyAero::Condition& at, const AirData& air, const Eigen::Vector3d& cm_body_m,
                                 bool stacked, ControlEffectiveness& E) const;

  const WingedBodyAero& winged_body_;
};

}  // namespace rlvsim
