// The mission's phase machine follows the sequence of the paper (section 1:
// lift-off, ascent, burnout, coast until q < 2 kPa, separation, climb to
// apogee, descent with RCS until q > 2 kPa, aero descent to touch down).
// Truth: that sequence, written out by hand below.

#include <doctest/doctest.h>

#include "sim/mission/mission_phases.h"

using namespace rlvsim;
using E = MissionEvent;
using P = MissionPhase;

TEST_CASE("the nominal event sequence walks the phases from the pad to touch down") {
  P p = P::kOnPad;
  const std::pair<E, P> sequence[] = {
      {E::kLiftoff, P::kVerticalRise},  {E::kEndOfVerticalRise, P::kPitchProgram}, {E::kBurnout, P::kCoast},
      {E::kApogee, P::kCoast},          {E::kSeparation, P::kExoAtmospheric},     {E::kAeroHandover, P::kAeroDescent},
      {E::kMach3, P::kAeroDescent},     {E::kMach1p2, P::kAeroDescent},           {E::kTouchdown, P::kLanded},
  };
  for (const auto& step : sequence) {
    // Not a structured binding: INFO captures it in a lambda, which clang 14 refuses.
    const E event = step.first;
    const P expected = step.second;
    INFO(to_string(event));
    CHECK(mission_event_enabled(event, p));
    p = mission_next_phase(event, p).value_or(p);
    CHECK(p == expected);
  }
}

TEST_CASE("events outside their phases are not searched and change nothing") {
  CHECK_FALSE(mission_event_enabled(E::kSeparation, P::kPitchProgram));  // q < 2 kPa at lift-off must not separate
  CHECK_FALSE(mission_event_enabled(E::kAeroHandover, P::kCoast));
  CHECK_FALSE(mission_event_enabled(E::kTouchdown, P::kOnPad));
  CHECK_FALSE(mission_next_phase(E::kTouchdown, P::kOnPad).has_value());
  CHECK(mission_next_phase(E::kTouchdown, P::kPitchProgram) == P::kLanded);  // a failed ascent ends too
  CHECK(mission_event_enabled(E::kBoosterImpact, P::kAeroDescent));
  CHECK_FALSE(mission_event_enabled(E::kBoosterImpact, P::kCoast));
}

TEST_CASE("the stack is attached until separation") {
  CHECK(stack_attached(P::kCoast));
  CHECK_FALSE(stack_attached(P::kExoAtmospheric));
}
