// The mission's phase machine follows the sequence of the paper (section 1:
// lift-off, ascent, burnout, coast until q < 2 kPa, separation, climb to
// apogee, descent with RCS until q > 2 kPa, aero descent to touch down).
// Truth: that sequence, written out by hand below.

#include <doctest/doctest.h>

#include <string_view>

#include "sim/mission/mission_events.h"
#include "sim/mission/mission_phases.h"

using namespace rlvsim;
using P = MissionPhase;

namespace {

/// The mode in a phase (aerodynamic surfaces flying from the aero descent on,
/// as aero_handover leaves it).
MissionMode in_phase(P p) {
  MissionMode mode;
  mode.phase = p;
  if (p == P::kAeroDescent) mode.control.effectors = ControlEffectors::kAerodynamic;
  return mode;
}

bool enabled(std::size_t event, P p) { return mission_event_active(in_phase(p), event); }
std::optional<P> next_phase(std::size_t event, P p) { return mission_next_phase(event, in_phase(p)); }

constexpr std::size_t kLiftoff = mission_event_index("liftoff");
constexpr std::size_t kSeparation = mission_event_index("separation");
constexpr std::size_t kAeroHandover = mission_event_index("aero_handover");
constexpr std::size_t kTouchdown = mission_event_index("touchdown");
constexpr std::size_t kBoosterImpact = mission_event_index("booster_impact");

}  // namespace

TEST_CASE("the nominal event sequence walks the phases from the pad to touch down") {
  P p = P::kOnPad;
  const std::pair<std::string_view, P> sequence[] = {
      {"liftoff", P::kVerticalRise},  {"end_of_vertical_rise", P::kPitchProgram}, {"burnout", P::kCoast},
      {"apogee", P::kCoast},          {"separation", P::kExoAtmospheric},         {"aero_handover", P::kAeroDescent},
      {"mach_3", P::kAeroDescent},    {"mach_1_2", P::kAeroDescent},              {"touchdown", P::kLanded},
  };
  for (const auto& step : sequence) {
    // Not a structured binding: INFO captures it in a lambda, which clang 14 refuses.
    const std::string_view name = step.first;
    const P expected = step.second;
    INFO(name);
    std::size_t event = kMissionEventCount;
    for (std::size_t i = 0; i < kMissionEventCount; ++i) {
      if (kMissionEvents[i].name == name) event = i;
    }
    REQUIRE(event < kMissionEventCount);
    CHECK(enabled(event, p));
    p = next_phase(event, p).value_or(p);
    CHECK(p == expected);
  }
}

TEST_CASE("events outside their phases are not searched and change nothing") {
  CHECK_FALSE(enabled(kSeparation, P::kPitchProgram));  // q < 2 kPa at lift-off must not separate
  CHECK_FALSE(enabled(kAeroHandover, P::kCoast));
  CHECK_FALSE(enabled(kTouchdown, P::kOnPad));
  CHECK_FALSE(next_phase(kTouchdown, P::kOnPad).has_value());
  CHECK(next_phase(kTouchdown, P::kPitchProgram) == P::kLanded);  // a failed ascent ends too
  CHECK(enabled(kBoosterImpact, P::kAeroDescent));
  CHECK_FALSE(enabled(kBoosterImpact, P::kCoast));
  CHECK_FALSE(enabled(kLiftoff, P::kVerticalRise));
}

TEST_CASE("the speed-brake and rudder events are searched only while the aerodynamic surfaces fly") {
  MissionMode mode = in_phase(P::kAeroDescent);
  mode.control.effectors = ControlEffectors::kRcs;
  CHECK_FALSE(mission_event_active(mode, mission_event_index("mach_3")));
  CHECK_FALSE(mission_event_active(mode, mission_event_index("rudder_enable")));
  CHECK(mission_event_active(mode, mission_event_index("bank_reversal")));
}

TEST_CASE("the event table: unique names, the index is the position") {
  for (std::size_t i = 0; i < kMissionEventCount; ++i) {
    for (std::size_t j = i + 1; j < kMissionEventCount; ++j) CHECK(kMissionEvents[i].name != kMissionEvents[j].name);
  }
  const std::vector<EventSpec> specs = mission_event_specs();
  REQUIRE(specs.size() == kMissionEventCount);
  CHECK(specs[mission_event_index("liftoff")].name == "liftoff");
  CHECK(specs[mission_event_index("bank_reversal")].direction == EventDirection::kFalling);
}

TEST_CASE("the stack is attached until separation") {
  CHECK(stack_attached(P::kCoast));
  CHECK_FALSE(stack_attached(P::kExoAtmospheric));
}
