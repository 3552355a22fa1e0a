#pragma once
// MissionSystem: the WBRV mission from lift-off to touch down in 6-DOF, with
// every model of the paper's Figure 1 composed into one pure right-hand side.
//
// State layout (declared here, once, by name):
//   position_eci, velocity_eci, q_eci_to_body, omega_body, mass   (rigid body)
//   heat_load                                                     (model/heating.h)
//   gyro_rate, gyro_rate_dot, nav_quaternion [, accel_lag]        (model/ins.h)
//   actuator_<name> (position, rate) for every actuator           (model/actuator.h)
//   booster_position_eci, booster_velocity_eci                    (the spent booster, 3-DOF)
//
// Discrete state (MissionMode), changed only by event handlers: the phase
// (sim/mission/mission_phases.h), the lift-off aero model, the control-sharing modes
// (RCS or aerodynamic, speed-brake window, rudder yaw), the bank side of the
// descent guidance, every actuator's saturation mode, the lift-off time.
//
// Order of evaluation (evaluate()):
//   1. rigid-body state; FlightEnvironment (frames, geodetic position,
//      Earth-relative velocity, atmosphere, wind, air data, gravity)
//   2. mass properties of the stack (by time) or of the winged body
//   3. sensed rates and attitude from the INS states (section 3.9)
//   4. loads, all from the state (achieved deflections are actuator states):
//      propulsion (3.5, eq. 16-17), ascent aero (eq. 20-22) with fin-tip
//      forces, or winged-body aero (eq. 23-30); heat flux, load factor
//   5. guidance: ascent steering table, or descent alpha/bank law (3.10),
//      which sees this instant's load factor and heat flux
//   6. autopilot: attitude error x gains + rate feedback, scheduled on q (3.11);
//      for the winged body plus a trim feedforward that cancels the aero
//      moment at zero deflections
//   7. control effectiveness from the aero and propulsion models; control
//      sharing (3.8) -> actuator commands and RCS torques (RCS torque acts in 9)
//   8. actuator dynamics (second order with rate and position limits)
//   9. derivatives: eq. 8, 11, 27; mass flow; heat load; INS; actuators;
//      booster 3-DOF after separation
// What each caller needs of it (Evaluation): the right-hand side all but the
// output-only Euler angles, the root functions in addition none of the
// stack's aero loads at the achieved deflections, the output rows everything.
// On the pad the vehicle is held down (it moves with the Earth) until the
// thrust exceeds the weight: the motor's thrust builds up over
// ignition_rise_time (a smoothstep), which the lift-off event locates.
// Not modelled: the rate of change of inertia (dI/dt omega), RCS propellant
// mass, aero interference between the booster and the winged body beyond the
// stack tables.

#include <array>
#include <optional>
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
#include "sim/core/core_signals.h"
#include "sim/core/flight_environment.h"
#include "sim/config/mission_config.h"
#include "sim/mission/mission_loads.h"
#include "sim/mission/mission_signals.h"
#include "sim/mission/mission_phases.h"
#include "sim/core/recordable_system.h"
#include "sim/core/rigid_body_blocks.h"

namespace rlvsim {


class MissionSystem : public RecordableSystem {
 public:
  explicit MissionSystem(const SimConfig& config);

  // OdeSystem
  std::size_t size() const override { return layout_.size(); }
  RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override;
  std::vector<double> absolute_tolerances() const override { return layout_.absolute_tolerances(); }
  const std::vector<EventSpec>& events() const override { return events_; }
  bool event_enabled(std::size_t i) const override;
  void event_functions(double t, std::span<const double> y, std::span<double> g) const override;
  EventAction handle_event(std::size_t i, double t, std::span<double> y) override;
  std::string diagnose(double t, std::span<const double> y) const override;
  std::string event_failure(std::size_t i, double t, std::span<const double> y) const override;
  std::string phase_name() const override { return std::string(to_string(mode_.phase)); }

  // RecordableSystem
  const StateLayout& layout() const override { return layout_; }
  std::vector<SignalSpec> signal_specs() const override;
  void signal_row(double t, std::span<const double> y, std::span<double> row) const override;
  std::vector<bool> kinematic_signals() const override;
  void kinematic_signal_row(double t, std::span<const double> y, std::span<double> row) const override;
  std::vector<double> initial_state() const override;
  /// A copy (mode included) that shares nothing mutable with this one; its
  /// loads and output models refer to this system's, which never change.
  std::unique_ptr<const RecordableSystem> snapshot() const override;

  /// What an evaluation fills in of MissionSignals.
  enum class Evaluation {
    kOutput,       ///< every signal (output rows, event handlers, diagnosis)
    kDerivatives,  ///< all but the output-only Euler angles (flight and sensed euler_ned stay zero)
    /// What the g-functions read (mission_event_functions, the actuator
    /// limits: the actuator commands): as kDerivatives, and while the stack
    /// flies without the aero loads at the achieved deflections, which reach
    /// neither a g nor a command there (the trim feedforward evaluates its own
    /// loads at zero deflections). F_aero_body, M_aero_cm_body, F_fins_body,
    /// M_fins_body and what is summed from them are then NaN. The winged
    /// body's loads are evaluated: its load factor feeds the descent guidance.
    kEvents,
    /// What the g-functions read while none of them reads a command (no
    /// actuator rate-limited or on a stop: ActuatorBank::
    /// enabled_guards_read_commands) and the vehicle is off the pad (the
    /// lift-off g reads the thrust and the weight): step 1, the state
    /// signals (kKinematics without the Euler angles) and, after separation,
    /// the descent guidance's heading error (the bank-reversal g). Everything
    /// else is NaN, the actuator commands included, and so are the g-values
    /// of the events not searched then. About 5,000 instructions against
    /// 20,000-30,000 for kEvents (callgrind, README Performance).
    kEventStates,
    /// The kinematic signals only (sim/core/core_signals.h SignalDef): step 1
    /// (frames, geodetic position, atmosphere, wind, air data, gravity, Euler
    /// angles), the heat flux, the actuator positions and the booster's
    /// position. Mass properties, propulsion, loads, sensors, guidance,
    /// autopilot and allocation are not evaluated: what they fill in is NaN.
    /// No derivatives (ydot must be empty). About 4,700 instructions
    /// against some 30,000 for a kOutput evaluation of the winged body
    /// (callgrind, README Performance).
    kKinematics,
  };

  /// Evaluates the signals `what` asks for, and the derivatives if ydot is not
  /// empty (with Evaluation::kDerivatives or kOutput).
  RhsStatus evaluate(double t, std::span<const double> y, MissionSignals& s, std::span<double> ydot,
                     Evaluation what = Evaluation::kOutput) const;

  /// What event_functions() evaluates in the current mode: kEventStates, or
  /// kEvents on the pad and while an actuator is rate-limited or on a stop.
  Evaluation event_evaluation() const;
  /// The g-values from an evaluation `what` (kEvents, kEventStates or
  /// kOutput); event_functions(t, y, g) passes event_evaluation(). The
  /// searched events' values are the same bits for every `what` that
  /// evaluates what they read (tests/sim/mission/mission_evaluation_test.cpp).
  void event_functions(double t, std::span<const double> y, std::span<double> g, Evaluation what) const;

  const MissionMode& mode() const { return mode_; }

  // Event indices: the MissionEvent values first, then these, then the
  // actuators' (8 per actuator, ActuatorBank::event_index).
  static constexpr std::size_t kLiftoffAeroSwitch = kMissionEventCount;      // = kLiftoffAeroSwitchEvent
  static constexpr std::size_t kBankReversal = kMissionEventCount + 1;       // = kBankReversalEvent
  /// The winged body leaves its aerodynamic tables' attitude range
  /// (WingedBodyAero::envelope(): alpha below or above the tables, |beta|
  /// beyond them): a loss of control, after which the loads are no data.
  /// g = min(alpha - alpha_min, alpha_max - alpha, beta_max - |beta|), falling
  /// through zero; searched while the winged body flies alone. The run ends
  /// there as failed (EventAction::kFail), naming the angle and the limit.
  static constexpr std::size_t kAeroEnvelopeExit = kMissionEventCount + 2;
  static constexpr std::size_t kFirstActuatorEvent = kMissionEventCount + 3; // after sim/mission/mission_events.h

 private:
  void set_control_flags_from(const MissionSignals& s);
  /// The signals read from the state after step 1, for every evaluation:
  /// actuator positions, speed-brake flare, heat flux, the booster's state
  /// (and its geodetic position once it flies alone).
  void read_state_signals(std::span<const double> y, MissionSignals& s) const;
  /// Evaluation::kKinematics: NaN in what the later steps would fill in.
  void mark_not_evaluated(MissionSignals& s) const;
  /// The output row of the signals in s (signal_row(), kinematic_signal_row()).
  void fill_row_from(const MissionSignals& s, std::span<double> row) const;
  DescentGuidanceInputs descent_inputs(const MissionSignals& s) const;

  SimConfig config_;
  const MissionConfig& mission_;
  StateLayout layout_;
  RigidBodyBlocks rigid_;
  FlightEnvironment environment_;
  LaunchFrame launch_frame_;
  SolidMotor motor_;
  MassProperties stack_mass_, winged_body_mass_;
  AscentAero ascent_aero_;
  LiftoffNodalAero liftoff_aero_;
  WingedBodyAero winged_body_aero_;
  MissionLoads loads_;
  StagnationHeating heating_;
  Ins ins_;
  ActuatorBank actuators_;
  StateBlock booster_position_eci_, booster_velocity_eci_;
  AscentGuidance ascent_guidance_;
  DescentGuidance descent_guidance_;
  Autopilot autopilot_ascent_, autopilot_descent_;
  ControlAllocation allocation_;
  // Actuator indices in the bank, by role.
  std::array<std::size_t, 4> fin_{};
  std::size_t sitvc_pitch_ = 0, sitvc_yaw_ = 0, body_flap_ = 0;
  std::size_t elevon_inner_left_ = 0, elevon_inner_right_ = 0, elevon_outer_left_ = 0, elevon_outer_right_ = 0;
  std::size_t rudder_left_ = 0, rudder_right_ = 0;
  double ignition_rise_time_s_ = 0.2;
  MissionOutputSignals output_signals_;
  std::vector<EventSpec> events_;
  std::vector<SignalDef<MissionSignals>> signal_defs_;
  MissionMode mode_;
};

}  // namespace rlvsim
