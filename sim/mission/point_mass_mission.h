#pragma once
// PointMassMissionSystem: the WBRV mission in 3-DOF (issue "point-mass
// reference trajectory" 1; paper section 4: the reference trajectory comes
// from point-mass trajectory optimisation). The same Earth, gravity,
// atmosphere, wind, propulsion, mass and aerodynamic models as the 6-DOF
// mission (sim/mission/mission_system.h) fly without rotational dynamics:
//
//   attitude   follows the guidance commands exactly: the ascent steering
//              table (vertical rise, pitch programme, coast), then in descent
//              the commanded angle of attack and bank about the air-relative
//              velocity with beta = 0 (model/descent_guidance.h);
//   trim       the surfaces (and the SITVC, fins and RCS in ascent) take the
//              deflections that cancel the moment about the CM at that
//              attitude, found from the same tables through the same control
//              sharing (model/control_allocation.h): the demand D on each axis
//              that zeroes the residual R(D) = M(delta(D)) + T_rcs(D), by one
//              fixed-point step from D = -M(0) and then secant steps (three
//              allocations in all). The trim deflections' forces (fin
//              normal forces, thrust deflection, surface lift and drag) act on
//              the trajectory;
//   guidance   the descent guidance's load factor input is the load at the
//              scheduled angle of attack with the surfaces at zero (the
//              attitude is not yet known when the guidance runs: this breaks
//              the algebraic loop); its heat flux is this instant's.
//
// State layout (by name): position_eci, velocity_eci, mass, heat_load,
// booster_position_eci, booster_velocity_eci. Events and phases are the
// mission's (sim/mission/mission_events.h), without the actuator limits (no
// actuators). The output has the 6-DOF mission's layout without the signals
// that need rotational dynamics (sim/mission/mission_signals.h), plus the trim
// deflections (trim_<surface>).
//
// Equations: eq. 8 (translation in ECI), eq. 15 (gravitation), eq. 16-17 (jet
// damping from the programmed rate), eq. 20-22 and 23-30 (aerodynamics).

#include <optional>
#include <vector>

#include "model/ascent_aero.h"
#include "model/ascent_guidance.h"
#include "model/control_allocation.h"
#include "model/descent_guidance.h"
#include "model/heating.h"
#include "model/launch_frame.h"
#include "model/mass_properties.h"
#include "model/solid_motor.h"
#include "model/winged_body_aero.h"
#include "sim/core/flight_environment.h"
#include "sim/config/mission_config.h"
#include "sim/mission/mission_loads.h"
#include "sim/mission/mission_signals.h"
#include "sim/core/recordable_system.h"
#include "sim/core/rigid_body_blocks.h"
#include "sim/mission/trim_map.h"

namespace rlvsim {

class PointMassMissionSystem : public RecordableSystem {
 public:
  explicit PointMassMissionSystem(const SimConfig& config);

  // OdeSystem
  std::size_t size() const override { return layout_.size(); }
  RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override;
  std::vector<double> absolute_tolerances() const override { return layout_.absolute_tolerances(); }
  const std::vector<EventSpec>& events() const override { return events_; }
  bool event_enabled(std::size_t i) const override;
  void event_functions(double t, std::span<const double> y, std::span<double> g) const override;
  EventAction handle_event(std::size_t i, double t, std::span<double> y) override;
  std::string diagnose(double t, std::span<const double> y) const override;
  std::string phase_name() const override { return std::string(to_string(mode_.phase)); }

  // RecordableSystem
  const StateLayout& layout() const override { return layout_; }
  std::vector<SignalSpec> signal_specs() const override { return specs_of(signal_defs_); }
  void signal_row(double t, std::span<const double> y, std::span<double> row) const override;
  std::vector<double> initial_state() const override;

  /// Evaluates every signal, and the derivatives if ydot is not empty;
  /// trimmed = false leaves the surfaces at zero (the event functions' case).
  RhsStatus evaluate(double t, std::span<const double> y, MissionSignals& s, std::span<double> ydot,
                     bool trimmed = true) const;

  const MissionMode& mode() const { return mode_; }
  /// Ends the run at apogee instead of flying on (the ascent optimiser's runs).
  void set_stop_at_apogee(bool stop) { stop_at_apogee_ = stop; }

 private:
  /// Trimmed loads at the attitude in s.flight: fills s.allocation (the trim
  /// deflections and RCS torque), s.motor, the aero force and the moments.
  void trim(double t, MissionSignals& s, bool trimmed) const;
  DescentGuidanceInputs descent_inputs(const MissionSignals& s) const;

  SimConfig config_;
  const MissionConfig& mission_;
  StateLayout layout_;
  PointMassBlocks blocks_;
  FlightEnvironment environment_;
  LaunchFrame launch_frame_;
  SolidMotor motor_;
  MassProperties stack_mass_, winged_body_mass_;
  AscentAero ascent_aero_;
  LiftoffNodalAero liftoff_aero_;
  WingedBodyAero winged_body_aero_;
  MissionLoads loads_;
  StagnationHeating heating_;
  StateBlock booster_position_eci_, booster_velocity_eci_;
  AscentGuidance ascent_guidance_;
  DescentGuidance descent_guidance_;
  ControlAllocation allocation_;
  MissionOutputSignals output_signals_;
  std::optional<TrimMap> trim_map_;  ///< descent trim on the aerodynamic surfaces (absent if the CM moves)
  double ignition_rise_time_s_ = 0.2;  ///< [s] as the 6-DOF mission (sim/mission/mission_system.h)
  std::vector<EventSpec> events_;
  std::vector<SignalDef<MissionSignals>> signal_defs_;
  MissionMode mode_;
  bool stop_at_apogee_ = false;
};

}  // namespace rlvsim
