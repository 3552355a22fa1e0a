#pragma once
// The g-functions of the mission's events and whether each is searched for in
// the current mode: shared by the 6-DOF mission and the point-mass mode, so
// both locate the same events from the same signals (sim/mission/mission_phases.h for
// the phase machine). Event indices: the MissionEvent values, then
// kLiftoffAeroSwitchEvent and kBankReversalEvent; a system may append its own
// (the 6-DOF mission: the actuator limits).

#include <span>

#include "model/ascent_guidance.h"
#include "model/control_allocation.h"
#include "model/descent_guidance.h"
#include "model/solid_motor.h"
#include "sim/config/mission_config.h"
#include "sim/mission/mission_signals.h"
#include "sim/config/sim_config.h"

namespace rlvsim {

inline constexpr std::size_t kLiftoffAeroSwitchEvent = kMissionEventCount;
inline constexpr std::size_t kBankReversalEvent = kMissionEventCount + 1;
inline constexpr std::size_t kMissionEventsWithSwitches = kMissionEventCount + 2;

/// The models the g-functions read (references: members of the same system).
struct MissionEventModels {
  const SimConfig& config;
  const AscentGuidance& ascent_guidance;
  const SolidMotor& motor;
  const LiftoffNodalAero& liftoff_aero;
  const DescentGuidance& descent_guidance;
  const ControlAllocation& allocation;
  double pad_altitude_m = 0.0;  ///< [m] geodetic altitude of the launch point
};

/// Names and directions of the kMissionEventsWithSwitches events.
std::vector<EventSpec> mission_event_specs_with_switches();

/// g-functions of events 0 .. kMissionEventsWithSwitches - 1 from one evaluation's signals
/// (after separation s.descent_command must be the guidance command of s.descent_inputs).
void mission_event_functions(const MissionEventModels& m, const MissionMode& mode, double t, const MissionSignals& s,
                             std::span<double> g);

/// Whether event i < kMissionEventsWithSwitches is searched for in `mode`.
bool mission_event_active(const MissionMode& mode, std::size_t i);

}  // namespace rlvsim
