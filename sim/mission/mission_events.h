#pragma once
// The mission's events, each declared once in one record of kMissionEvents:
// its name (as written to /events), the direction its g crosses zero, when it
// is searched for, its g-function, the phase it moves to and what its handler
// changes (Drake's witness function with its event, Orekit's detector with
// its handler). An event's index is its position in the table; the count is
// the table's size. Shared by the 6-DOF mission and the point mass, so both
// locate the same events from the same signals and change their mode alike
// (sim/mission/mission_phases.h for the phases). A system may append its own
// events after these (the 6-DOF mission: the aerodynamic envelope and the
// actuator limits).

#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "sim/mission/mission_models.h"
#include "sim/mission/mission_phases.h"
#include "sim/mission/mission_signals.h"
#include "solvers/ode_system.h"

namespace rlvsim {

/// What a g-function reads: the models, the mode and one evaluation's signals
/// at t (after separation s.descent_command is the guidance command of s.descent_inputs).
struct MissionEventInputs {
  const MissionModels& models;
  const MissionMode& mode;
  double t;
  const MissionSignals& s;
};

/// What a handler may change: the mode and the state at the event.
struct MissionEventChange {
  const MissionModels& models;
  MissionMode& mode;
  double t;
  std::span<double> y;
  const MissionSignals& s;  ///< a full evaluation at (t, y) before the change
};

struct MissionEventRecord {
  std::string_view name;                        ///< written to /events
  EventDirection direction;                     ///< how its g crosses zero
  bool (*active)(const MissionMode& mode);      ///< whether it is searched for in the mode
  double (*g)(const MissionEventInputs& in);    ///< its g-function
  std::optional<MissionPhase> next_phase = {};  ///< the phase after it (none: the phase stays)
  void (*change)(const MissionEventChange& c) = nullptr;  ///< what it changes besides the phase
  EventAction action = EventAction::kResetState;          ///< what the integrator does after it
  /// Whether the speed-brake window and the rudder's yaw are set again from
  /// this instant's Mach and alpha after it, while the aerodynamic surfaces fly.
  bool sets_control_flags = false;
};

namespace mission_event_detail {
inline constexpr double kTouchdownMarginInRise_m = 1.0;  ///< [m] see the touch-down g

inline bool flying(const MissionMode& m) {
  return m.phase != MissionPhase::kOnPad && m.phase != MissionPhase::kLanded;
}
inline bool on_surfaces(const MissionMode& m) {
  return m.phase == MissionPhase::kAeroDescent && m.control.effectors == ControlEffectors::kAerodynamic;
}
inline const ControlAllocationParameters& sharing(const MissionEventInputs& in) {
  return in.models.mission.gnc.control_allocation;
}
/// The stack becomes the winged body; the booster flies on as a point mass.
/// The bank side is chosen once, when the descent guidance takes over; after
/// that only its reversal events change it.
inline void separate(const MissionEventChange& c) {
  const MissionModels& m = c.models;
  const MassPropertiesState wb = m.winged_body_mass.evaluate(c.t, 0.0);
  const std::span<const double> y(c.y);
  c.mode.booster_mass_kg = m.translation.mass.scalar(y) - wb.mass_kg;
  m.booster_position_eci.vec<3>(c.y) = m.translation.position_eci.vec<3>(y);
  m.booster_velocity_eci.vec<3>(c.y) = m.translation.velocity_eci.vec<3>(y);
  m.translation.mass.scalar(c.y) = wb.mass_kg;
  c.mode.control.phase = FlightPhase::kDescent;
  c.mode.control.effectors = ControlEffectors::kRcs;
  c.mode.bank_side = m.descent_guidance.bank_side_toward_target(descent_inputs(m, c.s));
}

using In = MissionEventInputs;

/// An event of the speed-brake window or the rudder's yaw: searched while the
/// aerodynamic surfaces fly, crossing either way; it sets the control flags.
constexpr MissionEventRecord control_flag_event(std::string_view name, double (*g)(const In&)) {
  return {.name = name,
          .direction = EventDirection::kEither,
          .active = on_surfaces,
          .g = g,
          .sets_control_flags = true};
}
/// g of an edge of the speed-brake window: Mach minus the edge.
template <double ControlAllocationParameters::*edge>
double mach_minus(const In& in) {
  return in.s.flight.air.mach - sharing(in).*edge;
}

/// The mission's events in index order (see the file comment).
inline constexpr MissionEventRecord kTable[] = {
    {.name = "liftoff",
     .direction = EventDirection::kRising,
     .active = [](const MissionMode& m) { return m.phase == MissionPhase::kOnPad; },
     .g = [](const In& in) { return in.s.motor.F_thrust_body_N.x() - in.s.weight_N; },
     .next_phase = MissionPhase::kVerticalRise,
     .change = [](const MissionEventChange& c) { c.mode.t_liftoff_s = c.t; }},
    {.name = "end_of_vertical_rise",
     .direction = EventDirection::kRising,
     .active = [](const MissionMode& m) { return m.phase == MissionPhase::kVerticalRise; },
     .g = [](const In& in) {
       return in.models.ascent_guidance.g_end_of_vertical_rise(in.s.time_since_liftoff_s,
                                                               in.s.flight.geodetic.altitude_m);
     },
     .next_phase = MissionPhase::kPitchProgram},
    {.name = "burnout",
     .direction = EventDirection::kFalling,
     .active = [](const MissionMode& m) {
       return m.phase == MissionPhase::kVerticalRise || m.phase == MissionPhase::kPitchProgram;
     },
     .g = [](const In& in) { return in.models.motor.g_burnout(in.t); },
     .next_phase = MissionPhase::kCoast},
    {.name = "separation",
     .direction = EventDirection::kFalling,
     .active = [](const MissionMode& m) { return m.phase == MissionPhase::kCoast; },
     .g = [](const In& in) {
       return in.s.flight.air.dynamic_pressure_Pa - in.models.mission.separation_dynamic_pressure_Pa;
     },
     .next_phase = MissionPhase::kExoAtmospheric,
     .change = separate},
    // Recorded only: nothing changes.
    {.name = "apogee",
     .direction = EventDirection::kFalling,
     .active = flying,
     .g = [](const In& in) { return -in.s.flight.v_ned.z(); },
     .action = EventAction::kContinue},
    {.name = "aero_handover",
     .direction = EventDirection::kRising,
     .active = [](const MissionMode& m) { return m.phase == MissionPhase::kExoAtmospheric; },
     .g = [](const In& in) {
       return in.models.allocation.g_aero_handover(in.s.flight.air.dynamic_pressure_Pa);
     },
     .next_phase = MissionPhase::kAeroDescent,
     .change = [](const MissionEventChange& c) { c.mode.control.effectors = ControlEffectors::kAerodynamic; },
     .sets_control_flags = true},
    control_flag_event("mach_3", mach_minus<&ControlAllocationParameters::speed_brake_mach_max>),
    control_flag_event("mach_1_2", mach_minus<&ControlAllocationParameters::speed_brake_mach_min>),
    control_flag_event("rudder_enable",
                       [](const In& in) { return in.s.flight.air.alpha_rad - sharing(in).rudder_alpha_max_rad; }),
    // Touch down ends the flight in any phase after lift-off (a failed ascent
    // must end too, not fly through the ground). During the vertical rise the
    // guard sits 1 m below the ground: just after lift-off the vehicle may
    // sink by round-off (the pad's held-down motion ends with thrust =
    // weight, not with a climb), which must not end the run.
    {.name = "touchdown",
     .direction = EventDirection::kFalling,
     .active = flying,
     .g = [](const In& in) {
       const double ground_m = in.models.config.stop.ground_altitude_m.value_or(0.0);
       const double margin_m =
           in.mode.phase == MissionPhase::kVerticalRise ? kTouchdownMarginInRise_m : 0.0;
       return in.s.flight.geodetic.altitude_m - ground_m + margin_m;
     },
     .next_phase = MissionPhase::kLanded,
     .action = EventAction::kStop,
     .sets_control_flags = true},
    // Searched after separation until it happened.
    {.name = "booster_impact",
     .direction = EventDirection::kFalling,
     .active = [](const MissionMode& m) {
       return !m.booster_impacted &&
              (m.phase == MissionPhase::kExoAtmospheric || m.phase == MissionPhase::kAeroDescent);
     },
     .g = [](const In& in) { return in.s.booster_altitude_m; },
     .change = [](const MissionEventChange& c) {
       c.mode.booster_impacted = true;
       c.models.booster_velocity_eci.vec<3>(c.y).setZero();
     },
     .sets_control_flags = true},
    // The stack's lift-off aerodynamics hand over to the small-alpha tables.
    {.name = "liftoff_aero_switch",
     .direction = EventDirection::kRising,
     .active = [](const MissionMode& m) {
       return m.ascent_aero == AscentAeroMode::kLiftoffNodal && m.phase != MissionPhase::kOnPad &&
              stack_attached(m.phase);
     },
     .g = [](const In& in) {
       const double pad_altitude_m = in.models.output_signals.launch_point().altitude_m;
       return in.models.liftoff_aero.switch_g(in.s.time_since_liftoff_s,
                                              in.s.flight.geodetic.altitude_m - pad_altitude_m);
     },
     .change = [](const MissionEventChange& c) { c.mode.ascent_aero = AscentAeroMode::kSmallAlpha; }},
    // From the heading error the evaluation's guidance command already holds.
    {.name = "bank_reversal",
     .direction = EventDirection::kFalling,
     .active = [](const MissionMode& m) { return m.phase == MissionPhase::kAeroDescent; },
     .g = [](const In& in) {
       return stack_attached(in.mode.phase) ? 1.0
                                            : in.models.descent_guidance.g_bank_reversal(
                                                  in.s.descent_command, in.mode.bank_side, in.t,
                                                  in.mode.last_bank_reversal_s);
     },
     .change = [](const MissionEventChange& c) {
       c.mode.bank_side = c.mode.bank_side == BankSide::kLeft ? BankSide::kRight : BankSide::kLeft;
       c.mode.last_bank_reversal_s = c.t;
     }},
};

}  // namespace mission_event_detail

/// The mission's events in index order (see the file comment).
inline constexpr const auto& kMissionEvents = mission_event_detail::kTable;
inline constexpr std::size_t kMissionEventCount = std::size(kMissionEvents);

/// The index of the event of that name (at compile time: a name not in the
/// table does not compile).
consteval std::size_t mission_event_index(std::string_view name) {
  for (std::size_t i = 0; i < kMissionEventCount; ++i) {
    if (kMissionEvents[i].name == name) return i;
  }
  throw std::logic_error("no mission event of that name");
}

/// Names and directions of the kMissionEventCount events.
std::vector<EventSpec> mission_event_specs();

/// g-functions of events 0 .. kMissionEventCount - 1 from one evaluation's signals.
void mission_event_functions(const MissionModels& m, const MissionMode& mode, double t, const MissionSignals& s,
                             std::span<double> g);

/// Whether event i < kMissionEventCount is searched for in `mode`.
bool mission_event_active(const MissionMode& mode, std::size_t i);

/// The phase after event i fires in `mode` (nullopt: no phase change).
std::optional<MissionPhase> mission_next_phase(std::size_t i, const MissionMode& mode);

/// Handles event i < kMissionEventCount at (t, y), s a full evaluation there:
/// its change, its phase change, the control flags. Returns its action.
EventAction handle_mission_event(const MissionModels& m, std::size_t i, double t, std::span<double> y,
                                 const MissionSignals& s, MissionMode& mode);

}  // namespace rlvsim
