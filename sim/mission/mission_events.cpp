#include "sim/mission/mission_events.h"

namespace rlvsim {

namespace {
constexpr double kTouchdownMarginInRise_m = 1.0;  ///< [m] see the touch-down guard
}  // namespace

std::vector<EventSpec> mission_event_specs_with_switches() {
  std::vector<EventSpec> e = mission_event_specs();
  e.push_back({"liftoff_aero_switch", EventDirection::kRising});
  e.push_back({"bank_reversal", EventDirection::kFalling});
  return e;
}

void mission_event_functions(const MissionEventModels& m, const MissionMode& mode, double t, const MissionSignals& s,
                             std::span<double> g) {
  const FlightSignals& f = s.flight;
  const MissionConfig& mission = *m.config.mission;
  const auto set = [&](MissionEvent e, double v) { g[static_cast<std::size_t>(e)] = v; };
  set(MissionEvent::kLiftoff, s.motor.F_thrust_body_N.x() - s.weight_N);
  set(MissionEvent::kEndOfVerticalRise,
      m.ascent_guidance.g_end_of_vertical_rise(s.time_since_liftoff_s, f.geodetic.altitude_m));
  set(MissionEvent::kBurnout, m.motor.g_burnout(t));
  set(MissionEvent::kSeparation, f.air.dynamic_pressure_Pa - mission.separation_dynamic_pressure_Pa);
  set(MissionEvent::kApogee, -f.v_ned.z());
  set(MissionEvent::kAeroHandover, m.allocation.g_aero_handover(f.air.dynamic_pressure_Pa));
  const auto& ca = mission.gnc.control_allocation;
  set(MissionEvent::kMach3, f.air.mach - ca.speed_brake_mach_max);
  set(MissionEvent::kMach1p2, f.air.mach - ca.speed_brake_mach_min);
  set(MissionEvent::kRudderEnable, f.air.alpha_rad - ca.rudder_alpha_max_rad);
  // Touch down. During the vertical rise the guard sits 1 m below the ground:
  // just after lift-off the vehicle may sink by round-off (the pad's held-down
  // motion ends with thrust = weight, not with a climb), which must not end
  // the run; a failed ascent still ends there.
  const double ground_m = m.config.stop.ground_altitude_m.value_or(0.0);
  set(MissionEvent::kTouchdown,
      f.geodetic.altitude_m - ground_m + (mode.phase == MissionPhase::kVerticalRise ? kTouchdownMarginInRise_m : 0.0));
  set(MissionEvent::kBoosterImpact, s.booster_altitude_m);
  g[kLiftoffAeroSwitchEvent] =
      m.liftoff_aero.switch_g(s.time_since_liftoff_s, f.geodetic.altitude_m - m.pad_altitude_m);
  // From the heading error the evaluation's guidance command already holds.
  g[kBankReversalEvent] =
      stack_attached(mode.phase)
          ? 1.0
          : m.descent_guidance.g_bank_reversal(s.descent_command, mode.bank_side, t, mode.last_bank_reversal_s);
}

bool mission_event_active(const MissionMode& mode, std::size_t i) {
  if (i < kMissionEventCount) {
    const auto e = static_cast<MissionEvent>(i);
    if (e == MissionEvent::kBoosterImpact && mode.booster_impacted) return false;
    if ((e == MissionEvent::kMach3 || e == MissionEvent::kMach1p2 || e == MissionEvent::kRudderEnable) &&
        mode.control.effectors != ControlEffectors::kAerodynamic) {
      return false;
    }
    return mission_event_enabled(e, mode.phase);
  }
  if (i == kLiftoffAeroSwitchEvent) {
    return mode.ascent_aero == AscentAeroMode::kLiftoffNodal && mode.phase != MissionPhase::kOnPad &&
           stack_attached(mode.phase);
  }
  if (i == kBankReversalEvent) return mode.phase == MissionPhase::kAeroDescent;
  return false;
}

}  // namespace rlvsim
