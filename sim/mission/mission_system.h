#pragma once
// MissionSystem: the WBRV mission from lift-off to touch down in 6-DOF, with
// every model of the paper's Figure 1 composed into one pure right-hand side.
//
// The models, the state layout (rigid body, heat load, INS, actuators, the
// spent booster) and the events are the mission's, written once for this
// system and the point mass (sim/mission/mission_models.h,
// sim/mission/mission_events.h); this system adds the rotational dynamics and
// the control loop.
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

#include <memory>
#include <optional>
#include <vector>

#include "sim/config/sim_config.h"
#include "sim/core/recordable_system.h"
#include "sim/mission/mission_events.h"
#include "sim/mission/mission_models.h"
#include "sim/mission/mission_signals.h"

namespace rlvsim {


class MissionSystem : public MissionSystemBase {
 public:
  explicit MissionSystem(const SimConfig& config);
  /// Not copyable: snapshot() shares the models and copies the mode.
  MissionSystem(const MissionSystem&) = delete;
  MissionSystem& operator=(const MissionSystem&) = delete;

  // OdeSystem
  RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override;
  bool event_enabled(std::size_t i) const override;
  void event_functions(double t, std::span<const double> y, std::span<double> g) const override;
  EventAction handle_event(std::size_t i, double t, std::span<double> y) override;
  std::string event_failure(std::size_t i, double t, std::span<const double> y) const override;

  // RecordableSystem
  std::vector<SignalSpec> signal_specs() const override;
  void signal_row(double t, std::span<const double> y, std::span<double> row) const override;
  std::vector<bool> kinematic_signals() const override;
  void kinematic_signal_row(double t, std::span<const double> y, std::span<double> row) const override;
  std::vector<double> initial_state() const override;
  /// This system's mode and a pointer to its models, which never change.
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
    /// of the events not searched then; a fraction of kEvents' cost.
    kEventStates,
    /// The kinematic signals only (sim/core/core_signals.h SignalDef): step 1
    /// (frames, geodetic position, atmosphere, wind, air data, gravity, Euler
    /// angles), the heat flux, the actuator positions and the booster's
    /// position. Mass properties, propulsion, loads, sensors, guidance,
    /// autopilot and allocation are not evaluated: what they fill in is NaN.
    /// No derivatives (ydot must be empty).
    kKinematics,
  };

  /// Evaluates the signals `what` asks for, and the derivatives if ydot is not
  /// empty (with Evaluation::kDerivatives or kOutput), in the steps of the
  /// file comment.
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

  // Event indices: the mission's (sim/mission/mission_events.h) first, then
  // this one, then the actuators' (8 per actuator, ActuatorBank::event_index).
  /// The winged body leaves its aerodynamic tables' attitude range
  /// (WingedBodyAero::envelope(): alpha below or above the tables, |beta|
  /// beyond them): a loss of control, after which the loads are no data.
  /// g = min(alpha - alpha_min, alpha_max - alpha, beta_max - |beta|), falling
  /// through zero; searched while the winged body flies alone. The run ends
  /// there as failed (EventAction::kFail), naming the angle and the limit.
  static constexpr std::size_t kAeroEnvelopeExit = kMissionEventCount;
  static constexpr std::size_t kFirstActuatorEvent = kMissionEventCount + 1;

 private:
  MissionSystem(std::shared_ptr<const MissionModels> models, MissionMode mode);
  RhsStatus evaluate_signals(double t, std::span<const double> y, MissionSignals& s) const override {
    return evaluate(t, y, s, {});
  }
  const RotationalModels& rotational() const { return *models_->rotational; }

  /// What one evaluation's steps hand on to the next ones.
  struct Pass;
  /// Step 1: the rigid-body state and the environment, then the signals read
  /// from the state (read_state_signals()); false if the environment fails.
  bool environment_step(Pass& p, MissionSignals& s) const;
  /// Evaluation::kKinematics and kEventStates after step 1.
  void state_signals_only(const Pass& p, MissionSignals& s) const;
  void mass_properties_step(const Pass& p, MissionSignals& s) const;
  void sensors_step(const Pass& p, MissionSignals& s) const;
  /// Step 4: propulsion and loads at the achieved deflections, the totals,
  /// the weight and the load factor.
  void loads_step(Pass& p, MissionSignals& s) const;
  void propulsion(const Pass& p, MissionSignals& s) const;
  void aero_loads(Pass& p, MissionSignals& s) const;
  void guidance_step(const Pass& p, MissionSignals& s) const;
  void autopilot_step(const Pass& p, MissionSignals& s) const;
  /// Step 7: trim feedforward, control effectiveness and sharing, the
  /// actuator commands and the RCS torque.
  void control_sharing_step(const Pass& p, MissionSignals& s) const;
  void actuator_commands(const Pass& p, MissionSignals& s) const;
  /// Step 9 (with step 8, the actuators): every derivative into ydot.
  void derivatives_step(const Pass& p, const MissionSignals& s, std::span<double> ydot) const;

  /// The signals read from the state after step 1, for every evaluation:
  /// actuator positions, speed-brake flare, heat flux, the booster's state
  /// (and its geodetic position once it flies alone).
  void read_state_signals(std::span<const double> y, MissionSignals& s) const;
  /// Evaluation::kKinematics: NaN in what the later steps would fill in.
  void mark_not_evaluated(MissionSignals& s) const;
  /// The output row of the signals in s (signal_row(), kinematic_signal_row()).
  void fill_row_from(const MissionSignals& s, std::span<double> row) const;
};

}  // namespace rlvsim
