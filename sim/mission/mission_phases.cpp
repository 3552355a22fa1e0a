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

}  // namespace rlvsim
