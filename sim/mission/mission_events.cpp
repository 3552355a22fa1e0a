#include "sim/mission/mission_events.h"

#include <string>

namespace rlvsim {

std::vector<EventSpec> mission_event_specs() {
  std::vector<EventSpec> e;
  for (const MissionEventRecord& r : kMissionEvents) e.push_back({std::string(r.name), r.direction});
  return e;
}

void mission_event_functions(const MissionModels& m, const MissionMode& mode, double t, const MissionSignals& s,
                             std::span<double> g) {
  const MissionEventInputs in{m, mode, t, s};
  for (std::size_t i = 0; i < kMissionEventCount; ++i) g[i] = kMissionEvents[i].g(in);
}

bool mission_event_active(const MissionMode& mode, std::size_t i) {
  return i < kMissionEventCount && kMissionEvents[i].active(mode);
}

std::optional<MissionPhase> mission_next_phase(std::size_t i, const MissionMode& mode) {
  if (!mission_event_active(mode, i)) return std::nullopt;
  return kMissionEvents[i].next_phase;
}

namespace {

/// The speed-brake window and the rudder's yaw from this instant's Mach and alpha.
void set_control_flags(const MissionModels& m, const MissionSignals& s, MissionMode& mode) {
  const auto& ca = m.mission.gnc.control_allocation;
  const FlightSignals& f = s.flight;
  mode.control.speed_brake = (f.air.mach > ca.speed_brake_mach_min && f.air.mach < ca.speed_brake_mach_max)
                                 ? SpeedBrakeWindow::kOpen
                                 : SpeedBrakeWindow::kClosed;
  mode.control.rudder = f.air.alpha_rad < ca.rudder_alpha_max_rad ? RudderYaw::kEnabled : RudderYaw::kDisabled;
}

}  // namespace

EventAction handle_mission_event(const MissionModels& m, std::size_t i, double t, std::span<double> y,
                                 const MissionSignals& s, MissionMode& mode) {
  const MissionEventRecord& r = kMissionEvents[i];
  const std::optional<MissionPhase> next = mission_next_phase(i, mode);
  if (r.change) r.change({m, mode, t, y, s});
  if (next) mode.phase = *next;
  if (r.sets_control_flags && mode.control.effectors == ControlEffectors::kAerodynamic) set_control_flags(m, s, mode);
  return r.action;
}

}  // namespace rlvsim
