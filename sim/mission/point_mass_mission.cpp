#include "sim/mission/point_mass_mission.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/rotation.h"
#include "sim/core/rigid_body_blocks.h"
#include "sim/mission/trim_solver.h"

namespace rlvsim {

namespace {

/// Allocations of the trim (one fixed-point, then secant steps; file comment):
/// the residual pitch moment is then below 1e-4 q S c wherever no plant
/// saturates (tests/sim/mission/point_mass_mission_test.cpp).
constexpr int kTrimPasses = 3;
/// From the trim map's demand (sim/mission/trim_map.h) the first allocation is close:
/// one fixed-point correction, then the secant step (tests bound the residual).
constexpr int kMapTrimPasses = 3;

/// The trim deflections written as trim_<surface> (radians, allocation convention).
void add_trim_signals(std::vector<SignalDef<MissionSignals>>& d) {
  using S = MissionSignals;
  const auto add = [&](const std::string& name, const std::string& what, double SurfaceCommands::*member) {
    d.push_back({{"trim_" + name, "rad", 1, "trim deflection, " + what},
                 [member](const S& s, double* o) { o[0] = s.allocation.deflections.*member; }});
  };
  add("sitvc_pitch", "SITVC pitch (thrust towards +z_body > 0)", &SurfaceCommands::sitvc_pitch_rad);
  add("sitvc_yaw", "SITVC yaw (thrust towards -y_body > 0)", &SurfaceCommands::sitvc_yaw_rad);
  add("body_flap", "trailing edge down > 0", &SurfaceCommands::body_flap_rad);
  add("elevon_inner_left", "trailing edge down > 0", &SurfaceCommands::inner_elevon_left_rad);
  add("elevon_inner_right", "trailing edge down > 0", &SurfaceCommands::inner_elevon_right_rad);
  add("elevon_outer_left", "trailing edge down > 0", &SurfaceCommands::outer_elevon_left_rad);
  add("elevon_outer_right", "trailing edge down > 0", &SurfaceCommands::outer_elevon_right_rad);
  add("rudder_left", "trailing edge right > 0", &SurfaceCommands::rudder_left_rad);
  add("rudder_right", "trailing edge right > 0", &SurfaceCommands::rudder_right_rad);
  for (int k = 0; k < 4; ++k) {
    d.push_back({{"trim_fin_" + std::to_string(k + 1), "rad", 1, "trim deflection of the booster fin"},
                 [k](const S& s, double* o) { o[0] = s.allocation.deflections.fin_rad[k]; }});
  }
  d.push_back({{"trim_rcs_torque_body", "N m", 3, "RCS torque of the trim (roll, pitch, yaw)"},
               [](const S& s, double* o) { put(s.allocation.rcs_torque_body_N_m, o); }});
  d.push_back({{"trim_residual_moment_body", "N m", 3, "moment about the CM left after the trim"},
               [](const S& s, double* o) { put(s.flight.M_total_cm_body, o); }});
}

/// The point mass's models, events and output signals (the trim deflections added).
std::shared_ptr<const MissionModels> point_mass_models(const SimConfig& config) {
  auto m = std::make_shared<MissionModels>(config, Dynamics::kPointMass);
  m->events = mission_event_specs();
  m->signal_defs = mission_signal_defs({}, false);
  add_trim_signals(m->signal_defs);
  return m;
}

MissionMode initial_mode() {
  MissionMode mode;
  mode.control.phase = FlightPhase::kAscent;
  mode.control.effectors = ControlEffectors::kRcs;
  return mode;
}

/// The descent trim map (sim/mission/trim_map.h), for a winged body whose CM
/// does not move; none otherwise.
std::optional<TrimMap> descent_trim_map(const MissionModels& m) {
  const Eigen::Vector3d cm0 = m.winged_body_mass.evaluate(0.0, 0.0).cm_body_m;
  const Eigen::Vector3d cm1 = m.winged_body_mass.evaluate(1e5, 0.0).cm_body_m;
  if (!((cm1 - cm0).norm() < 1e-3 && std::abs(cm0.y()) < 1e-9)) return std::nullopt;
  const auto& g = m.mission.gnc.descent_guidance;
  const auto& alpha_values = g.alpha_rad.values();
  const double margin = 3.0 * std::numbers::pi / 180.0;  // [rad] beyond the schedule and its relief
  const double alpha_min = *std::min_element(alpha_values.begin(), alpha_values.end()) - g.alpha_relief_rad - margin;
  const double alpha_max = *std::max_element(alpha_values.begin(), alpha_values.end()) + margin;
  const auto& ca = m.mission.gnc.control_allocation;
  const auto& aero = m.winged_body_aero.parameters();
  const TrimMapGrid closed = TrimMap::default_grid(aero, alpha_min, alpha_max);
  const TrimMapGrid open = ca.use_speed_brake ? TrimMap::default_grid(aero, alpha_min, alpha_max,
                                                                      0.9 * ca.speed_brake_mach_min,
                                                                      1.34 * ca.speed_brake_mach_max)
                                              : TrimMapGrid{};
  constexpr double kReferenceQ_Pa = 10000.0;  // any q above the hand-over (file comment of sim/mission/trim_map.h)
  return std::optional<TrimMap>(std::in_place, m.loads, m.allocation, cm0, closed, open, kReferenceQ_Pa);
}

}  // namespace


PointMassMissionSystem::PointMassMissionSystem(const SimConfig& config)
    : MissionSystemBase(point_mass_models(config), initial_mode()), trim_map_(descent_trim_map(*models_)) {}

void PointMassMissionSystem::trim(double t, MissionSignals& s, bool trimmed) const {
  FlightSignals& f = s.flight;
  const bool stacked = stack_attached(mode_.phase);
  const Eigen::Vector3d& cm = s.mass_properties.cm_body_m;
  const MissionModels& m = *models_;
  SolidMotorInput mi = m.motor_input(mode_, t, s);
  // Loads for a set of deflections: aero + thrust (stack), aero (winged body).
  const auto loads_at = [&](const SurfaceCommands& d) {
    AeroLoads total;
    if (stacked) {
      mi.sitvc_deflection_rad = MissionLoads::motor_sitvc_rad(d);
      s.motor = m.motor.evaluate(mi);
      MissionLoads::apply_ignition_rise(s.motor, t, m.ignition_rise_time_s);
      const StackLoads a = m.loads.stack(mode_.ascent_aero, f.air, cm, d);
      f.F_aero_body = a.total.F_body_N;
      f.M_aero_cm_body = a.total.M_cm_body_N_m;
    } else {
      s.motor = SolidMotorOutput{};
      const AeroLoads a = m.loads.winged_body(f.air, Eigen::Vector3d::Zero(), d, cm);
      f.F_aero_body = a.F_body_N;
      f.M_aero_cm_body = a.M_cm_body_N_m;
    }
    total.F_body_N = f.F_aero_body + s.motor.F_body_N;
    total.M_cm_body_N_m = f.M_aero_cm_body + s.motor.M_cm_body_N_m;
    return total;
  };
  const bool held = mode_.phase == MissionPhase::kOnPad || mode_.phase == MissionPhase::kLanded;
  ControlAllocationInputs ci;
  ci.dynamic_pressure_Pa = f.air.dynamic_pressure_Pa;
  ci.mach = f.air.mach;
  ci.alpha_rad = f.air.alpha_rad;
  s.allocation = ControlAllocationOutput{};
  AeroLoads L;
  const bool aero_effectors = mode_.control.effectors == ControlEffectors::kAerodynamic;
  if (held || !trimmed) {
    L = loads_at(SurfaceCommands{});
  } else if (!stacked && aero_effectors && trim_map_) {
    // The winged body on its aerodynamic surfaces: from the trim map's demand
    // and effectiveness (sim/mission/trim_map.h), the trim iteration through the
    // control sharing (three allocations, no evaluation at zero deflection).
    // The inner passes use the symmetric (longitudinal) build-up, valid under
    // the map's own assumptions; the loads that act are the full ones.
    const ControlAllocationInputs map_ci = trim_map_->inputs(mode_.control.speed_brake, f.air);
    const TrimSolution sol = solve_trim(
        [&](const SurfaceCommands& d) { return m.loads.winged_body_symmetric(f.air, d, cm); }, m.allocation, map_ci,
        mode_.control, kMapTrimPasses, map_ci.moment_demand_body_N_m, loads_at);
    s.allocation = sol.allocation;
    L = sol.loads;
  } else if (!stacked && !aero_effectors) {
    // RCS alone (q below the hand-over): the surfaces stay at zero, the RCS
    // takes the moment within its limits; one allocation.
    const TrimSolution sol = solve_trim(loads_at, m.allocation, ci, mode_.control, 1);
    s.allocation = sol.allocation;
    L = sol.loads;
  } else {
    loads_at(SurfaceCommands{});  // the motor at zero deflection, for its thrust and nozzle arm
    ci.effectiveness = m.loads.effectiveness(stacked, f.air, cm, mode_.phase == MissionPhase::kCoast ? 0.0 : s.motor.thrust_N,
                                            s.motor.r_nozzle_from_cm_body_m.x());
    const TrimSolution sol = solve_trim(loads_at, m.allocation, ci, mode_.control, kTrimPasses);
    s.allocation = sol.allocation;
    L = sol.loads;
  }
  s.M_rcs_body = s.allocation.rcs_torque_body_N_m;
  f.F_total_body = L.F_body_N;
  f.M_total_cm_body = L.M_cm_body_N_m + s.M_rcs_body;  // the residual of the trim
  s.speed_brake_flare_rad = MissionLoads::speed_brake_flare_rad(s.allocation.deflections);
}

bool PointMassMissionSystem::attitude(double t, std::span<const double> y, MissionSignals& s) const {
  const MissionModels& m = *models_;
  FlightSignals& f = s.flight;
  const bool stacked = stack_attached(mode_.phase);
  // 1. Translational state and environment (the attitude follows in 3).
  f.t = t;
  f.r_eci = m.translation.position_eci.vec<3>(y);
  f.v_eci = m.translation.velocity_eci.vec<3>(y);
  f.mass_kg = m.translation.mass.scalar(y);
  // The Euler angles of the attitude the state does not have: apply_attitude() sets them.
  if (!m.environment.evaluate(f, EulerAngles::kSkip)) return false;
  const Eigen::Matrix3d C_eci_to_ned = f.C_ecef_to_ned * f.C_eci_to_ecef;

  // 2. Mass properties (the CM, for the trim).
  s.mass_properties = stacked ? m.stack_mass.evaluate(t, f.mass_kg) : m.winged_body_mass.evaluate(t, f.mass_kg);
  s.weight_N = f.mass_kg * f.a_grav_eci.norm();
  s.heat_flux_W_m2 = m.heating.heat_flux_W_m2(f.atmosphere.density_kg_m3, f.air.airspeed_m_s);

  // 3. Attitude = the guidance command.
  if (stacked) {
    ascent_command(m, mode_, s);
    if (mode_.phase == MissionPhase::kOnPad) s.omega_cmd_body = s.C_eci_to_cmd_body * m.environment.omega_earth_eci();
  } else {
    descent_command(m, mode_, C_eci_to_ned, s);
    s.omega_cmd_body.setZero();  // the point mass has no rotational state
  }
  m.environment.apply_attitude(f, s.C_eci_to_cmd_body);
  f.omega_body = s.omega_cmd_body;
  return true;
}

RhsStatus PointMassMissionSystem::evaluate(double t, std::span<const double> y, MissionSignals& s,
                                           std::span<double> ydot, bool trimmed) const {
  const MissionModels& m = *models_;
  FlightSignals& f = s.flight;
  s.phase = mode_.phase;
  s.time_since_liftoff_s = mode_.phase == MissionPhase::kOnPad ? 0.0 : t - mode_.t_liftoff_s;
  if (!attitude(t, y, s)) return RhsStatus::kFatal;

  // 4. Trimmed loads (the event functions need none of them: untrimmed).
  trim(t, s, trimmed);
  if (m.aero_force_failed(t)) {
    f.F_aero_body.setConstant(std::numeric_limits<double>::quiet_NaN());
    f.F_total_body = f.F_aero_body;
  }
  f.specific_force_body = f.F_total_body / f.mass_kg;
  s.load_factor = f.F_aero_body.norm() / (f.mass_kg * kStandardGravity_m_s2);
  s.booster_r_eci = m.booster_position_eci.vec<3>(y);
  s.booster_v_eci = m.booster_velocity_eci.vec<3>(y);
  if (!stack_attached(mode_.phase)) m.output_signals.locate_booster(s);

  if (ydot.empty()) return RhsStatus::kOk;
  derivatives(s, ydot);
  return all_finite(ydot) ? RhsStatus::kOk : RhsStatus::kFatal;
}

void PointMassMissionSystem::derivatives(const MissionSignals& s, std::span<double> ydot) const {
  const MissionModels& m = *models_;
  const PointMassBlocks& b = m.translation;
  const FlightSignals& f = s.flight;
  std::fill(ydot.begin(), ydot.end(), 0.0);
  b.position_eci.vec<3>(ydot) = f.v_eci;
  if (mode_.phase == MissionPhase::kOnPad || mode_.phase == MissionPhase::kLanded) {
    b.velocity_eci.vec<3>(ydot) = m.environment.omega_earth_eci().cross(f.v_eci);  // held down, moving with the Earth
  } else {
    b.velocity_eci.vec<3>(ydot) = f.C_eci_to_body.transpose() * f.specific_force_body + f.a_grav_eci;
  }
  b.mass.scalar(ydot) = stack_attached(mode_.phase) ? -s.motor.mdot_kg_s : 0.0;
  m.heating.derivatives(f.atmosphere.density_kg_m3, f.air.airspeed_m_s, ydot);
  booster_derivatives(m, mode_, s, ydot);
}

RhsStatus PointMassMissionSystem::rhs(double t, std::span<const double> y, std::span<double> ydot) const {
  MissionSignals s;
  return evaluate(t, y, s, ydot);
}

void PointMassMissionSystem::event_functions(double t, std::span<const double> y, std::span<double> g) const {
  MissionSignals s;
  // No g-function reads a trimmed load: lift-off happens on the pad, where
  // nothing is trimmed; the others read the state, the air data and the guidance.
  evaluate(t, y, s, {}, false);
  mission_event_functions(*models_, mode_, t, s, g);
}

EventAction PointMassMissionSystem::handle_event(std::size_t i, double t, std::span<double> y) {
  if (i == mission_event_index("apogee") && stop_at_apogee_) return EventAction::kStop;
  MissionSignals s;
  evaluate(t, y, s, {}, false);
  return handle_mission_event(*models_, i, t, y, s, mode_);
}

std::vector<double> PointMassMissionSystem::initial_state() const {
  std::vector<double> y(models_->layout.size(), 0.0);
  initial_translational_state(*models_, pad_state(*models_), y);
  return y;
}

void PointMassMissionSystem::signal_row(double t, std::span<const double> y, std::span<double> row) const {
  MissionSignals s;
  evaluate(t, y, s, {});
  models_->output_signals.derive(y, s);
  fill_row(models_->signal_defs, s, row.data());
}

}  // namespace rlvsim
