#include "sim/mission/mission_phases.h"

namespace rlvsim {

std::string_view to_string(MissionPhase p) {
  switch (p) {
    case MissionPhase::kOnPad: return "on_pad";
    case MissionPhase::kVerticalRise: return "vertical_rise";
    case MissionPhase::kPitchProgram: return "pitch_program";
    case MissionPhase::kCoast: return "coast";
    case MissionPhase::kExoAtmospheric: return "exo_atmospheric";
    case MissionPhase::kAeroDescent: return "aero_descent";
    case MissionPhase::kLanded: return "landed";
  }
  return "unknown";
}

std::string_view to_string(MissionEvent e) {
  switch (e) {
    case MissionEvent::kLiftoff: return "liftoff";
    case MissionEvent::kEndOfVerticalRise: return "end_of_vertical_rise";
    case MissionEvent::kBurnout: return "burnout";
    case MissionEvent::kSeparation: return "separation";
    case MissionEvent::kApogee: return "apogee";
    case MissionEvent::kAeroHandover: return "aero_handover";
    case MissionEvent::kMach3: return "mach_3";
    case MissionEvent::kMach1p2: return "mach_1_2";
    case MissionEvent::kRudderEnable: return "rudder_enable";
    case MissionEvent::kTouchdown: return "touchdown";
    case MissionEvent::kBoosterImpact: return "booster_impact";
  }
  return "unknown";
}

bool mission_event_enabled(MissionEvent e, MissionPhase p) {
  using P = MissionPhase;
  switch (e) {
    case MissionEvent::kLiftoff: return p == P::kOnPad;
    case MissionEvent::kEndOfVerticalRise: return p == P::kVerticalRise;
    case MissionEvent::kBurnout: return p == P::kVerticalRise || p == P::kPitchProgram;
    case MissionEvent::kSeparation: return p == P::kCoast;
    case MissionEvent::kApogee: return p != P::kOnPad && p != P::kLanded;
    case MissionEvent::kAeroHandover: return p == P::kExoAtmospheric;
    case MissionEvent::kMach3:
    case MissionEvent::kMach1p2:
    case MissionEvent::kRudderEnable: return p == P::kAeroDescent;
    // Touch down ends the flight in any phase after lift-off (a failed ascent
    // must end too, not fly through the ground).
    case MissionEvent::kTouchdown:
      return p != P::kOnPad && p != P::kLanded;
    case MissionEvent::kBoosterImpact: return p == P::kExoAtmospheric || p == P::kAeroDescent;
  }
  return false;
}

std::optional<MissionPhase> mission_next_phase(MissionEvent e, MissionPhase p) {
  if (!mission_event_enabled(e, p)) return std::nullopt;
  using P = MissionPhase;
  switch (e) {
    case MissionEvent::kLiftoff: return P::kVerticalRise;
    case MissionEvent::kEndOfVerticalRise: return P::kPitchProgram;
    case MissionEvent::kBurnout: return P::kCoast;
    case MissionEvent::kSeparation: return P::kExoAtmospheric;
    case MissionEvent::kAeroHandover: return P::kAeroDescent;
    case MissionEvent::kTouchdown: return P::kLanded;
    default: return std::nullopt;
  }
}

std::vector<EventSpec> mission_event_specs() {
  using D = EventDirection;
  // Directions: the g-functions of MissionSystem::event_functions() cross zero this way.
  const std::array<D, kMissionEventCount> direction = {
      D::kRising,  D::kRising,  D::kFalling, D::kFalling, D::kFalling, D::kRising,
      D::kEither,  D::kEither,  D::kEither,  D::kFalling, D::kFalling,
  };
  std::vector<EventSpec> e;
  for (std::size_t i = 0; i < kMissionEventCount; ++i) {
    e.push_back({std::string(to_string(static_cast<MissionEvent>(i))), direction[i]});
  }
  return e;
}

}  // namespace rlvsim
