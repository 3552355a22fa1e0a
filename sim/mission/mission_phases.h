#pragma once
// The phases of the WBRV mission and the events that move between them
// (issue "WBRV mission" 3; paper sections 1 and 3.8). This is the mission's
// discrete state machine, kept apart from the physics so that it can be read
// and tested on its own. The right-hand side reads the phase; only an event
// handler changes it.
//
//   on_pad --liftoff (thrust > weight)--> vertical_rise
//   vertical_rise --end_of_vertical_rise (t = t_vr)--> pitch_program
//   pitch_program --burnout (t = t_burn)--> coast
//   coast --separation (q falls through 2 kPa)--> exo_atmospheric   [stack -> winged body; booster becomes a second body]
//   exo_atmospheric --aero_handover (q rises through 2 kPa)--> aero_descent
//   aero_descent --touchdown (altitude falls through 0)--> landed (stop)
// Events recorded without a phase change: apogee, mach_3, mach_1_2
// (speed-brake window), rudder_enable (alpha < 10 deg), booster_impact.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "solvers/ode_system.h"

namespace rlvsim {

enum class MissionPhase { kOnPad, kVerticalRise, kPitchProgram, kCoast, kExoAtmospheric, kAeroDescent, kLanded };

enum class MissionEvent {
  kLiftoff,
  kEndOfVerticalRise,
  kBurnout,
  kSeparation,
  kApogee,
  kAeroHandover,
  kMach3,
  kMach1p2,
  kRudderEnable,
  kTouchdown,
  kBoosterImpact,
};
inline constexpr std::size_t kMissionEventCount = 11;

std::string_view to_string(MissionPhase phase);
std::string_view to_string(MissionEvent event);

/// Whether an event is searched for in a phase (booster impact also after
/// separation, in every later phase, until it happened).
bool mission_event_enabled(MissionEvent event, MissionPhase phase);

/// The phase after `event` fires in `phase` (nullopt: no phase change).
std::optional<MissionPhase> mission_next_phase(MissionEvent event, MissionPhase phase);

/// The event specs of the MissionEvent values, in enum order (name and direction).
std::vector<EventSpec> mission_event_specs();

/// Phases in which the booster is attached (the stack flies).
inline bool stack_attached(MissionPhase p) { return p <= MissionPhase::kCoast; }

}  // namespace rlvsim
