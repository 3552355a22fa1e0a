#pragma once
// MissionModels: the WBRV mission written once. The models both the 6-DOF
// mission (sim/mission/mission_system.h) and the point mass
// (sim/mission/point_mass_mission.h) build from the config, with the state
// layout, the events and the output signals: built once, immutable, shared
// through std::shared_ptr<const MissionModels> by a system and its snapshots
// (the discrete MissionMode is a system's only state of its own). And what
// the two systems do alike from them: the ascent and descent guidance
// commands, the fault injection, the booster's derivatives, the pad state,
// the diagnosis.
//
// State layout (by name, in this order):
//   position_eci, velocity_eci [, q_eci_to_body, omega_body], mass   (sim/core/rigid_body_blocks.h)
//   heat_load                                                     (model/heating.h)
//   6-DOF: gyro_rate, gyro_rate_dot, nav_quaternion [, accel_lag]  (model/ins.h)
//   6-DOF: actuator_<name> (position, rate) for every actuator    (model/actuator.h)
//   booster_position_eci, booster_velocity_eci                    (the spent booster, 3-DOF)

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "model/actuator.h"
#include "model/ascent_aero.h"
#include "model/ascent_guidance.h"
#include "model/autopilot.h"
#include "model/control_allocation.h"
#include "model/descent_guidance.h"
#include "model/heating.h"
#include "model/ins.h"
#include "model/launch_frame.h"
#include "model/mass_properties.h"
#include "model/solid_motor.h"
#include "model/winged_body_aero.h"
#include "sim/config/mission_config.h"
#include "sim/config/sim_config.h"
#include "sim/core/core_signals.h"
#include "sim/core/flight_environment.h"
#include "sim/core/recordable_system.h"
#include "sim/core/rigid_body_blocks.h"
#include "sim/mission/mission_loads.h"
#include "sim/mission/mission_signals.h"

namespace rlvsim {

inline constexpr double kStandardGravity_m_s2 = 9.80665;  ///< g0 (3rd CGPM), for load factors

/// The actuators of the bank by role (indices into ActuatorBank).
struct ActuatorRoles {
  std::array<std::size_t, 4> fin{};
  std::size_t sitvc_pitch = 0, sitvc_yaw = 0, body_flap = 0;
  std::size_t elevon_inner_left = 0, elevon_inner_right = 0, elevon_outer_left = 0, elevon_outer_right = 0;
  std::size_t rudder_left = 0, rudder_right = 0;
};

/// What only the 6-DOF mission has: the INS, the actuators and the autopilots.
struct RotationalModels {
  /// Adds the INS and the actuator blocks to layout.
  RotationalModels(const MissionConfig& mission, StateLayout& layout);
  Ins ins;
  ActuatorBank actuators;
  Autopilot autopilot_ascent, autopilot_descent;
  ActuatorRoles roles;  ///< set by MissionModels once the bank is checked
};

/// Built once per config; every member is read-only once built (the loads and
/// the output signals refer to other members, hence neither copied nor moved).
class MissionModels {
 public:
  /// The models of `config` for `dynamics`. ConfigError if the mission's
  /// actuators or /solver/absolute_tolerance do not fit the 6-DOF layout.
  MissionModels(const SimConfig& config, Dynamics dynamics);
  MissionModels(const MissionModels&) = delete;
  MissionModels& operator=(const MissionModels&) = delete;

  SimConfig config;
  const MissionConfig& mission;
  Dynamics dynamics;
  StateLayout layout;
  std::optional<RigidBodyBlocks> rigid;  ///< 6-DOF only
  PointMassBlocks translation;           ///< position, velocity, mass (the rigid body's, in 6-DOF)
  FlightEnvironment environment;
  LaunchFrame launch_frame;
  SolidMotor motor;
  MassProperties stack_mass, winged_body_mass;
  AscentAero ascent_aero;
  LiftoffNodalAero liftoff_aero;
  WingedBodyAero winged_body_aero;
  MissionLoads loads;
  StagnationHeating heating;
  std::optional<RotationalModels> rotational;  ///< 6-DOF only
  StateBlock booster_position_eci, booster_velocity_eci;
  AscentGuidance ascent_guidance;
  DescentGuidance descent_guidance;
  ControlAllocation allocation;
  MissionOutputSignals output_signals;
  double ignition_rise_time_s = 0.2;  ///< [s] the motor's thrust build-up (a smoothstep) on the pad
  /// The system's event specs and output signals (its constructor fills them in before sharing).
  std::vector<EventSpec> events;
  std::vector<SignalDef<MissionSignals>> signal_defs;

  /// The motor at burn time t in the mode's phase, from the flight signals in s.
  SolidMotorInput motor_input(const MissionMode& mode, double t, const MissionSignals& s) const;
  /// Whether the fault injection (/fault, aero_force) has made the aero force NaN at t.
  bool aero_force_failed(double t) const;
};

/// The descent guidance's inputs from an evaluation's signals. The load
/// factor: this instant's in 6-DOF; for the point mass the load at the
/// scheduled alpha, beta = 0 and the surfaces at zero (the attitude is not yet
/// known when its guidance runs: this breaks the algebraic loop).
DescentGuidanceInputs descent_inputs(const MissionModels& m, const MissionSignals& s);

/// The ascent steering programme's mode in a stacked phase.
AscentGuidanceMode ascent_guidance_mode(MissionPhase phase);

/// Guidance while the stack flies: s.C_eci_to_cmd_body and, off the pad, the
/// programme's body rate s.omega_cmd_body (fed to the autopilot so that its
/// rate loop does not oppose the programmed turn).
void ascent_command(const MissionModels& m, const MissionMode& mode, MissionSignals& s);

/// Guidance of the winged body: s.descent_inputs, s.descent_command, the
/// commanded alpha and bank and s.C_eci_to_cmd_body.
void descent_command(const MissionModels& m, const MissionMode& mode, const Eigen::Matrix3d& C_eci_to_ned,
                     MissionSignals& s);

/// The booster's derivatives: it rides with the stack until separation (the
/// vehicle's velocity derivative must be in ydot already), then flies
/// ballistically until its impact.
void booster_derivatives(const MissionModels& m, const MissionMode& mode, const MissionSignals& s,
                         std::span<double> ydot);

/// Position and velocity of the pad at t = 0 (ECI = ECEF then), at rest on
/// the rotating Earth plus the configured initial NED velocity.
struct PadState {
  Eigen::Vector3d r_eci, v_eci;
};
PadState pad_state(const MissionModels& m);

/// The translational, heating and booster parts of the initial state.
void initial_translational_state(const MissionModels& m, const PadState& pad, std::span<double> y);

/// What the 6-DOF mission and the point mass share as systems: the models
/// (immutable, shared with the snapshots) and the discrete mode (each
/// system's own, changed only by its event handlers).
class MissionSystemBase : public RecordableSystem {
 public:
  std::size_t size() const override { return models_->layout.size(); }
  std::vector<double> absolute_tolerances() const override { return models_->layout.absolute_tolerances(); }
  const std::vector<EventSpec>& events() const override { return models_->events; }
  std::string phase_name() const override { return std::string(to_string(mode_.phase)); }
  /// The first non-finite state block, or signal of a full evaluation; "" if none.
  std::string diagnose(double t, std::span<const double> y) const override;
  const StateLayout& layout() const override { return models_->layout; }

  const MissionMode& mode() const { return mode_; }
  const MissionModels& models() const { return *models_; }

 protected:
  MissionSystemBase(std::shared_ptr<const MissionModels> models, MissionMode mode)
      : models_(std::move(models)), mode_(std::move(mode)) {}
  /// Every signal at (t, y), as an output row sees them.
  virtual RhsStatus evaluate_signals(double t, std::span<const double> y, MissionSignals& s) const = 0;

  std::shared_ptr<const MissionModels> models_;
  MissionMode mode_;
};

}  // namespace rlvsim
