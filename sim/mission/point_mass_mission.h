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

#include "sim/config/sim_config.h"
#include "sim/mission/mission_events.h"
#include "sim/mission/mission_models.h"
#include "sim/mission/mission_signals.h"
#include "sim/mission/trim_map.h"

namespace rlvsim {

/// Copyable: its models are shared and immutable, its mode and trim map its own values.
class PointMassMissionSystem : public MissionSystemBase {
 public:
  explicit PointMassMissionSystem(const SimConfig& config);

  // OdeSystem
  RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override;
  bool event_enabled(std::size_t i) const override { return mission_event_active(mode_, i); }
  void event_functions(double t, std::span<const double> y, std::span<double> g) const override;
  EventAction handle_event(std::size_t i, double t, std::span<double> y) override;

  // RecordableSystem
  std::vector<SignalSpec> signal_specs() const override { return specs_of(models_->signal_defs); }
  void signal_row(double t, std::span<const double> y, std::span<double> row) const override;
  std::vector<double> initial_state() const override;

  /// Evaluates every signal, and the derivatives if ydot is not empty;
  /// trimmed = false leaves the surfaces at zero (the event functions' case).
  RhsStatus evaluate(double t, std::span<const double> y, MissionSignals& s, std::span<double> ydot,
                     bool trimmed = true) const;

  /// Ends the run at apogee instead of flying on (the ascent optimiser's runs).
  void set_stop_at_apogee(bool stop) { stop_at_apogee_ = stop; }

 private:
  RhsStatus evaluate_signals(double t, std::span<const double> y, MissionSignals& s) const override {
    return evaluate(t, y, s, {});
  }
  /// Steps 1 to 3: the translational state, the environment, the mass
  /// properties and the attitude (the guidance command); false if the
  /// environment fails.
  bool attitude(double t, std::span<const double> y, MissionSignals& s) const;
  /// Trimmed loads at the attitude in s.flight: fills s.allocation (the trim
  /// deflections and RCS torque), s.motor, the aero force and the moments.
  void trim(double t, MissionSignals& s, bool trimmed) const;
  /// Step 5: eq. 8 with the trimmed forces; mass flow; heat load; booster.
  void derivatives(const MissionSignals& s, std::span<double> ydot) const;

  std::optional<TrimMap> trim_map_;  ///< descent trim on the aerodynamic surfaces (absent if the CM moves)
  bool stop_at_apogee_ = false;
};

}  // namespace rlvsim
