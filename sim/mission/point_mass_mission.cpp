#include "sim/mission/point_mass_mission.h"

#include <cmath>
#include <algorithm>
#include <limits>
#include <numbers>

#include "model/rotation.h"
#include "sim/mission/mission_events.h"
#include "sim/core/rigid_body_blocks.h"
#include "sim/mission/trim_solver.h"

namespace rlvsim {

namespace {

constexpr double kStandardGravity = 9.80665;  // [m/s^2] g0 (3rd CGPM), for load factors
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

}  // namespace

PointMassMissionSystem::PointMassMissionSystem(const SimConfig& config)
    : config_(config),
      mission_(*config.mission),
      blocks_(add_point_mass_blocks(layout_, config)),
      environment_(config),
      launch_frame_(environment_.ellipsoid().ecef_from_geodetic(
                        {config.initial.latitude_rad, config.initial.longitude_rad, config.initial.altitude_m}),
                    config.initial.latitude_rad, config.initial.longitude_rad, config.mission->launch_azimuth_rad),
      motor_(config.mission->motor),
      stack_mass_(config.mission->stack_mass),
      winged_body_mass_(config.mission->winged_body_mass),
      ascent_aero_(config.mission->stack_aero.small_alpha),
      liftoff_aero_(config.mission->stack_aero.liftoff),
      winged_body_aero_(config.mission->winged_body_aero),
      loads_(*config.mission, ascent_aero_, liftoff_aero_, winged_body_aero_),
      heating_(config.mission->heating, layout_),
      booster_position_eci_(layout_.add_block("booster_position_eci", 3, "m", kAbsTolPosition_m)),
      booster_velocity_eci_(layout_.add_block("booster_velocity_eci", 3, "m/s", kAbsTolVelocity_m_s)),
      ascent_guidance_(config.mission->gnc.ascent_guidance),
      descent_guidance_(config.mission->gnc.descent_guidance),
      allocation_(config.mission->gnc.control_allocation),
      output_signals_(environment_, heating_,
                      {config.initial.latitude_rad, config.initial.longitude_rad, config.initial.altitude_m},
                      config.mission->launch_azimuth_rad) {
  events_ = mission_event_specs_with_switches();
  signal_defs_ = mission_signal_defs({}, false);
  add_trim_signals(signal_defs_);
  mode_.control.phase = FlightPhase::kAscent;
  mode_.control.effectors = ControlEffectors::kRcs;
  // The descent trim map (sim/mission/trim_map.h), for a winged body whose CM does not move.
  const Eigen::Vector3d cm0 = winged_body_mass_.evaluate(0.0, 0.0).cm_body_m;
  const Eigen::Vector3d cm1 = winged_body_mass_.evaluate(1e5, 0.0).cm_body_m;
  if ((cm1 - cm0).norm() < 1e-3 && std::abs(cm0.y()) < 1e-9) {
    const auto& g = config.mission->gnc.descent_guidance;
    const auto& alpha_values = g.alpha_rad.values();
    const double margin = 3.0 * std::numbers::pi / 180.0;  // [rad] beyond the schedule and its relief
    const double alpha_min = *std::min_element(alpha_values.begin(), alpha_values.end()) - g.alpha_relief_rad - margin;
    const double alpha_max = *std::max_element(alpha_values.begin(), alpha_values.end()) + margin;
    const auto& ca = config.mission->gnc.control_allocation;
    const auto& aero = winged_body_aero_.parameters();
    const TrimMapGrid closed = TrimMap::default_grid(aero, alpha_min, alpha_max);
    const TrimMapGrid open = ca.use_speed_brake ? TrimMap::default_grid(aero, alpha_min, alpha_max,
                                                                        0.9 * ca.speed_brake_mach_min,
                                                                        1.34 * ca.speed_brake_mach_max)
                                                : TrimMapGrid{};
    constexpr double kReferenceQ_Pa = 10000.0;  // any q above the hand-over (file comment of sim/mission/trim_map.h)
    trim_map_.emplace(loads_, allocation_, cm0, closed, open, kReferenceQ_Pa);
  }
}

bool PointMassMissionSystem::event_enabled(std::size_t i) const { return mission_event_active(mode_, i); }

DescentGuidanceInputs PointMassMissionSystem::descent_inputs(const MissionSignals& s) const {
  const FlightSignals& f = s.flight;
  DescentGuidanceInputs in;
  in.latitude_rad = f.geodetic.latitude_rad;
  in.longitude_rad = f.geodetic.longitude_rad;
  in.altitude_m = f.geodetic.altitude_m;
  in.v_ned_m_s = f.v_ned;
  in.v_air_ned_m_s = f.v_ned - f.v_wind_ned;
  in.mach = f.air.mach;
  // L/D and load at the scheduled alpha, beta = 0, surfaces at zero (file comment).
  AirData a = f.air;
  a.alpha_rad = descent_guidance_.scheduled_alpha_rad(f.air.mach);
  a.beta_rad = 0.0;
  const WingedBodyLongitudinal c = winged_body_aero_.longitudinal(a.mach, a.alpha_rad, SurfaceDeflections{});
  in.lift_to_drag = c.CD > 0.0 ? c.CL / c.CD : 0.0;
  const double qS = f.air.dynamic_pressure_Pa * winged_body_aero_.parameters().reference_area_m2;
  in.load_factor = qS * std::hypot(c.CL, c.CD) / (f.mass_kg * kStandardGravity);
  in.heat_flux_W_m2 = s.heat_flux_W_m2;
  return in;
}

void PointMassMissionSystem::trim(double t, MissionSignals& s, bool trimmed) const {
  FlightSignals& f = s.flight;
  const bool stacked = stack_attached(mode_.phase);
  const Eigen::Vector3d& cm = s.mass_properties.cm_body_m;
  SolidMotorInput mi;
  mi.burn_time_s = t;
  mi.mode = mode_.phase == MissionPhase::kCoast ? MotorMode::kBurnedOut : MotorMode::kBurning;
  mi.ambient_pressure_Pa = f.atmosphere.pressure_Pa;
  mi.omega_body = f.omega_body;
  mi.cm_body_m = cm;
  // Loads for a set of deflections: aero + thrust (stack), aero (winged body).
  const auto loads_at = [&](const SurfaceCommands& d) {
    AeroLoads total;
    if (stacked) {
      mi.sitvc_deflection_rad = MissionLoads::motor_sitvc_rad(d);
      s.motor = motor_.evaluate(mi);
      MissionLoads::apply_ignition_rise(s.motor, t, ignition_rise_time_s_);
      const StackLoads a = loads_.stack(mode_.ascent_aero, f.air, cm, d);
      f.F_aero_body = a.total.F_body_N;
      f.M_aero_cm_body = a.total.M_cm_body_N_m;
    } else {
      s.motor = SolidMotorOutput{};
      const AeroLoads a = loads_.winged_body(f.air, Eigen::Vector3d::Zero(), d, cm);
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
        [&](const SurfaceCommands& d) { return loads_.winged_body_symmetric(f.air, d, cm); }, allocation_, map_ci,
        mode_.control, kMapTrimPasses, map_ci.moment_demand_body_N_m, loads_at);
    s.allocation = sol.allocation;
    L = sol.loads;
  } else if (!stacked && !aero_effectors) {
    // RCS alone (q below the hand-over): the surfaces stay at zero, the RCS
    // takes the moment within its limits; one allocation.
    const TrimSolution sol = solve_trim(loads_at, allocation_, ci, mode_.control, 1);
    s.allocation = sol.allocation;
    L = sol.loads;
  } else {
    loads_at(SurfaceCommands{});  // the motor at zero deflection, for its thrust and nozzle arm
    ci.effectiveness = loads_.effectiveness(stacked, f.air, cm, mode_.phase == MissionPhase::kCoast ? 0.0 : s.motor.thrust_N,
                                            s.motor.r_nozzle_from_cm_body_m.x());
    const TrimSolution sol = solve_trim(loads_at, allocation_, ci, mode_.control, kTrimPasses);
    s.allocation = sol.allocation;
    L = sol.loads;
  }
  s.M_rcs_body = s.allocation.rcs_torque_body_N_m;
  f.F_total_body = L.F_body_N;
  f.M_total_cm_body = L.M_cm_body_N_m + s.M_rcs_body;  // the residual of the trim
  s.speed_brake_flare_rad = MissionLoads::speed_brake_flare_rad(s.allocation.deflections);
}

RhsStatus PointMassMissionSystem::evaluate(double t, std::span<const double> y, MissionSignals& s,
                                           std::span<double> ydot, bool trimmed) const {
  FlightSignals& f = s.flight;
  s.phase = mode_.phase;
  const bool stacked = stack_attached(mode_.phase);
  const bool on_pad = mode_.phase == MissionPhase::kOnPad;
  const bool landed = mode_.phase == MissionPhase::kLanded;
  s.time_since_liftoff_s = on_pad ? 0.0 : t - mode_.t_liftoff_s;

  // 1. Translational state and environment (the attitude follows in 3).
  f.t = t;
  f.r_eci = blocks_.position_eci.vec<3>(y);
  f.v_eci = blocks_.velocity_eci.vec<3>(y);
  f.mass_kg = blocks_.mass.scalar(y);
  // The Euler angles of the attitude the state does not have: apply_attitude() sets them.
  if (!environment_.evaluate(f, EulerAngles::kSkip)) return RhsStatus::kFatal;
  const Eigen::Matrix3d C_eci_to_ned = f.C_ecef_to_ned * f.C_eci_to_ecef;

  // 2. Mass properties (the CM, for the trim).
  s.mass_properties = stacked ? stack_mass_.evaluate(t, f.mass_kg) : winged_body_mass_.evaluate(t, f.mass_kg);
  s.weight_N = f.mass_kg * f.a_grav_eci.norm();
  s.heat_flux_W_m2 = heating_.heat_flux_W_m2(f.atmosphere.density_kg_m3, f.air.airspeed_m_s);

  // 3. Attitude = the guidance command.
  if (stacked) {
    const AscentGuidanceMode gm = mode_.phase == MissionPhase::kPitchProgram || mode_.phase == MissionPhase::kCoast
                                      ? AscentGuidanceMode::kPitchProgram
                                      : AscentGuidanceMode::kVerticalRise;
    s.C_eci_to_cmd_body =
        ascent_guidance_.C_eci_to_body_commanded(s.time_since_liftoff_s, f.geodetic.altitude_m, launch_frame_, gm);
    s.omega_cmd_body = on_pad ? Eigen::Vector3d(s.C_eci_to_cmd_body * environment_.omega_earth_eci())
                              : ascent_guidance_.omega_body_commanded(s.time_since_liftoff_s, f.geodetic.altitude_m,
                                                                      launch_frame_, gm, s.C_eci_to_cmd_body);
  } else {
    s.descent_inputs = descent_inputs(s);
    s.descent_command = descent_guidance_.command(s.descent_inputs, mode_.bank_side);
    const DescentGuidanceCommand& cmd = s.descent_command;
    s.alpha_cmd_rad = cmd.alpha_rad;
    s.bank_cmd_rad = cmd.bank_rad;
    s.C_eci_to_cmd_body = cmd.C_ned_to_body * C_eci_to_ned;
    s.omega_cmd_body.setZero();  // the point mass has no rotational state
  }
  environment_.apply_attitude(f, s.C_eci_to_cmd_body);
  f.omega_body = s.omega_cmd_body;

  // 4. Trimmed loads (the event functions need none of them: untrimmed).
  trim(t, s, trimmed);
  if (config_.fault && t >= config_.fault->time_s && config_.fault->signal == FaultSignal::kAeroForce) {
    f.F_aero_body.setConstant(std::numeric_limits<double>::quiet_NaN());
    f.F_total_body = f.F_aero_body;
  }
  f.specific_force_body = f.F_total_body / f.mass_kg;
  s.load_factor = f.F_aero_body.norm() / (f.mass_kg * kStandardGravity);
  s.booster_r_eci = booster_position_eci_.vec<3>(y);
  s.booster_v_eci = booster_velocity_eci_.vec<3>(y);
  if (!stacked) output_signals_.locate_booster(s);

  if (ydot.empty()) return RhsStatus::kOk;
  std::fill(ydot.begin(), ydot.end(), 0.0);
  // 5. Derivatives: eq. 8 with the trimmed forces; mass flow; heat load; booster.
  blocks_.position_eci.vec<3>(ydot) = f.v_eci;
  if (on_pad || landed) {
    blocks_.velocity_eci.vec<3>(ydot) = environment_.omega_earth_eci().cross(f.v_eci);  // held down, moving with the Earth
  } else {
    blocks_.velocity_eci.vec<3>(ydot) = f.C_eci_to_body.transpose() * f.specific_force_body + f.a_grav_eci;
  }
  blocks_.mass.scalar(ydot) = stacked ? -s.motor.mdot_kg_s : 0.0;
  heating_.derivatives(f.atmosphere.density_kg_m3, f.air.airspeed_m_s, ydot);
  booster_position_eci_.vec<3>(ydot) = s.booster_v_eci;
  if (stacked) {
    booster_velocity_eci_.vec<3>(ydot) = blocks_.velocity_eci.vec<3>(ydot);
  } else if (mode_.booster_impacted) {
    booster_position_eci_.vec<3>(ydot).setZero();
  } else {
    booster_velocity_eci_.vec<3>(ydot) =
        booster_acceleration_eci(environment_, mission_.booster, mode_.booster_mass_kg, s);
  }
  return all_finite(ydot) ? RhsStatus::kOk : RhsStatus::kFatal;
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
  const MissionEventModels models{config_,        ascent_guidance_,  motor_,
                                  liftoff_aero_,  descent_guidance_, allocation_,
                                  output_signals_.launch_point().altitude_m};
  mission_event_functions(models, mode_, t, s, g);
}

EventAction PointMassMissionSystem::handle_event(std::size_t i, double t, std::span<double> y) {
  if (i == static_cast<std::size_t>(MissionEvent::kApogee)) {
    return stop_at_apogee_ ? EventAction::kStop : EventAction::kContinue;
  }
  MissionSignals s;
  evaluate(t, y, s, {}, false);
  const auto& ca = mission_.gnc.control_allocation;
  if (i < kMissionEventCount) {
    const auto e = static_cast<MissionEvent>(i);
    const auto next = mission_next_phase(e, mode_.phase);
    switch (e) {
      case MissionEvent::kLiftoff:
        mode_.t_liftoff_s = t;
        break;
      case MissionEvent::kSeparation: {
        const MassPropertiesState wb = winged_body_mass_.evaluate(t, 0.0);
        mode_.booster_mass_kg = blocks_.mass.scalar(y) - wb.mass_kg;
        booster_position_eci_.vec<3>(y) = blocks_.position_eci.vec<3>(std::span<const double>(y));
        booster_velocity_eci_.vec<3>(y) = blocks_.velocity_eci.vec<3>(std::span<const double>(y));
        blocks_.mass.scalar(y) = wb.mass_kg;
        mode_.control.phase = FlightPhase::kDescent;
        mode_.control.effectors = ControlEffectors::kRcs;
        mode_.bank_side = descent_guidance_.bank_side_toward_target(descent_inputs(s));
        break;
      }
      case MissionEvent::kAeroHandover:
        mode_.control.effectors = ControlEffectors::kAerodynamic;
        break;
      case MissionEvent::kBoosterImpact:
        mode_.booster_impacted = true;
        booster_velocity_eci_.vec<3>(y).setZero();
        break;
      case MissionEvent::kTouchdown:
        if (next) mode_.phase = *next;
        return EventAction::kStop;
      default:
        break;
    }
    if (next) mode_.phase = *next;
    if (mode_.control.effectors == ControlEffectors::kAerodynamic) {
      const FlightSignals& f = s.flight;
      mode_.control.speed_brake = (f.air.mach > ca.speed_brake_mach_min && f.air.mach < ca.speed_brake_mach_max)
                                      ? SpeedBrakeWindow::kOpen
                                      : SpeedBrakeWindow::kClosed;
      mode_.control.rudder = f.air.alpha_rad < ca.rudder_alpha_max_rad ? RudderYaw::kEnabled : RudderYaw::kDisabled;
    }
  } else if (i == kLiftoffAeroSwitchEvent) {
    mode_.ascent_aero = AscentAeroMode::kSmallAlpha;
  } else if (i == kBankReversalEvent) {
    mode_.bank_side = mode_.bank_side == BankSide::kLeft ? BankSide::kRight : BankSide::kLeft;
    mode_.last_bank_reversal_s = t;
  }
  return EventAction::kResetState;
}

std::string PointMassMissionSystem::diagnose(double t, std::span<const double> y) const {
  std::string bad = layout_.first_non_finite(y);
  if (!bad.empty()) return "state block " + bad;
  MissionSignals s;
  if (evaluate(t, y, s, {}) != RhsStatus::kOk) return "position_eci is within 1 km of the Earth's centre";
  const FlightSignals& f = s.flight;
  if (!f.F_aero_body.allFinite()) return "signal aero_force is not finite";
  if (!s.motor.F_body_N.allFinite()) return "signal thrust is not finite";
  if (!f.a_grav_eci.allFinite()) return "signal gravity is not finite";
  return {};
}

std::vector<double> PointMassMissionSystem::initial_state() const {
  const InitialConditions& ic = config_.initial;
  std::vector<double> y(layout_.size(), 0.0);
  std::span<double> ys(y);
  const Eigen::Vector3d r_eci = launch_frame_.origin_eci();  // ECI = ECEF at t = 0
  const Eigen::Matrix3d C_eci_to_ned = Ellipsoid::C_ecef_to_ned(ic.latitude_rad, ic.longitude_rad);
  const Eigen::Vector3d v_eci =
      C_eci_to_ned.transpose() * ic.velocity_ned_m_s + environment_.omega_earth_eci().cross(r_eci);
  blocks_.position_eci.vec<3>(ys) = r_eci;
  blocks_.velocity_eci.vec<3>(ys) = v_eci;
  blocks_.mass.scalar(ys) = stack_mass_.evaluate(0.0, 0.0).mass_kg;
  heating_.initial_state(ys);
  booster_position_eci_.vec<3>(ys) = r_eci;
  booster_velocity_eci_.vec<3>(ys) = v_eci;
  return y;
}

void PointMassMissionSystem::signal_row(double t, std::span<const double> y, std::span<double> row) const {
  MissionSignals s;
  evaluate(t, y, s, {});
  output_signals_.derive(y, s);
  fill_row(signal_defs_, s, row.data());
}

}  // namespace rlvsim
