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
// Each event, with the phases it is searched in and the phase it moves to, is
// one record of sim/mission/mission_events.h.

#include <string_view>

namespace rlvsim {

enum class MissionPhase { kOnPad, kVerticalRise, kPitchProgram, kCoast, kExoAtmospheric, kAeroDescent, kLanded };

std::string_view to_string(MissionPhase phase);

/// Phases in which the booster is attached (the stack flies).
inline bool stack_attached(MissionPhase p) { return p <= MissionPhase::kCoast; }

}  // namespace rlvsim
