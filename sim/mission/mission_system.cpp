#include "sim/mission/mission_system.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "model/rigid_body.h"
#include "model/trajectory_geometry.h"
#include "sim/core/core_signals.h"
#include "sim/mission/mission_events.h"

namespace rlvsim {

namespace {

constexpr double kStandardGravity = 9.80665;  // [m/s^2] g0 (3rd CGPM), for load factors


/// Distances to the edges of the tables' attitude range [rad], positive
/// inside: alpha above its minimum, alpha below its maximum, |beta| below its maximum.
std::array<double, 3> aero_envelope_margins(const WingedBodyAeroEnvelope& e, const AirData& air) {
  return {air.alpha_rad - e.alpha_min_rad, e.alpha_max_rad - air.alpha_rad, e.beta_max_rad - std::abs(air.beta_rad)};
}

/// g of kAeroEnvelopeExit: the smallest margin (at most pi, so that tables
/// without an alpha or beta axis give a finite g).
double aero_envelope_margin(const WingedBodyAeroEnvelope& e, const AirData& air) {
  const std::array<double, 3> m = aero_envelope_margins(e, air);
  return std::min({m[0], m[1], m[2], std::numbers::pi});
}

std::vector<EventSpec> make_event_specs(const ActuatorBank& bank) {
  using D = EventDirection;
  std::vector<EventSpec> e = mission_event_specs_with_switches();
  e.push_back({"aero_envelope_exit", D::kFalling});  // MissionSystem::kAeroEnvelopeExit
  for (std::size_t k = 0; k < bank.event_count(); ++k) {
    e.push_back({bank.event_name(k), static_cast<D>(static_cast<int>(bank.event_direction(k)))});
  }
  return e;
}


}  // namespace

MissionSystem::MissionSystem(const SimConfig& config)
    : config_(config),
      mission_(*config.mission),
      rigid_(add_rigid_body_blocks(layout_, config)),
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
      ins_(config.mission->navigation.ins, layout_),
      actuators_(config.mission->actuators, layout_),
      booster_position_eci_(layout_.add_block("booster_position_eci", 3, "m", kAbsTolPosition_m)),
      booster_velocity_eci_(layout_.add_block("booster_velocity_eci", 3, "m/s", kAbsTolVelocity_m_s)),
      ascent_guidance_(config.mission->gnc.ascent_guidance),
      descent_guidance_(config.mission->gnc.descent_guidance),
      autopilot_ascent_(config.mission->gnc.autopilot_ascent),
      autopilot_descent_(config.mission->gnc.autopilot_descent),
      allocation_(config.mission->gnc.control_allocation),
      output_signals_(environment_, heating_,
                      {config.initial.latitude_rad, config.initial.longitude_rad, config.initial.altitude_m},
                      config.mission->launch_azimuth_rad) {
  const auto index = [&](const std::string& name) {
    try {
      return actuators_.index_of(name);
    } catch (const std::exception&) {
      throw std::runtime_error("config error: /mission/actuators: the mission needs an actuator named \"" + name + "\"");
    }
  };
  if (actuators_.size() > ActuatorValues::kCapacity) {
    throw std::runtime_error("config error: /mission/actuators: " + std::to_string(actuators_.size()) +
                             " actuators, the mission holds at most " + std::to_string(ActuatorValues::kCapacity) +
                             " (sim/mission/mission_signals.h ActuatorValues)");
  }
  for (int k = 0; k < 4; ++k) fin_[k] = index("fin_" + std::to_string(k + 1));
  sitvc_pitch_ = index("sitvc_pitch");
  sitvc_yaw_ = index("sitvc_yaw");
  body_flap_ = index("body_flap");
  elevon_inner_left_ = index("elevon_inner_left");
  elevon_inner_right_ = index("elevon_inner_right");
  elevon_outer_left_ = index("elevon_outer_left");
  elevon_outer_right_ = index("elevon_outer_right");
  rudder_left_ = index("rudder_left");
  rudder_right_ = index("rudder_right");
  // /solver/absolute_tolerance: any state block by name, or a prefix with '*'.
  for (const auto& [pattern, tolerance] : config.absolute_tolerance) {
    if (layout_.set_absolute_tolerance(pattern, tolerance) == 0 && pattern.back() != '*') {
      throw std::runtime_error("config error: /solver/absolute_tolerance/" + pattern + ": no state block of that name");
    }
  }
  events_ = make_event_specs(actuators_);
  std::vector<std::string> actuator_names;
  for (std::size_t k = 0; k < actuators_.size(); ++k) actuator_names.push_back(actuators_.actuator(k).name());
  signal_defs_ = mission_signal_defs(actuator_names, true);
  mode_.actuators.assign(actuators_.size(), ActuatorMode::kLinear);
  mode_.control.phase = FlightPhase::kAscent;
  mode_.control.effectors = ControlEffectors::kRcs;
}

bool MissionSystem::event_enabled(std::size_t i) const {
  if (i < kMissionEventsWithSwitches) return mission_event_active(mode_, i);
  if (i == kAeroEnvelopeExit) return !stack_attached(mode_.phase) && mode_.phase != MissionPhase::kLanded;
  // Actuator events: only for the surfaces in use in the phase.
  const std::size_t k = i - kFirstActuatorEvent;
  return mode_.phase != MissionPhase::kOnPad && mode_.phase != MissionPhase::kLanded &&
         actuators_.event_enabled(mode_.actuators, k);
}

DescentGuidanceInputs MissionSystem::descent_inputs(const MissionSignals& s) const {
  const FlightSignals& f = s.flight;
  DescentGuidanceInputs in;
  in.latitude_rad = f.geodetic.latitude_rad;
  in.longitude_rad = f.geodetic.longitude_rad;
  in.altitude_m = f.geodetic.altitude_m;
  in.v_ned_m_s = f.v_ned;
  in.v_air_ned_m_s = f.v_ned - f.v_wind_ned;
  in.mach = f.air.mach;
  // L/D of the winged body at the scheduled alpha and zero deflections.
  AirData a = f.air;
  a.alpha_rad = descent_guidance_.scheduled_alpha_rad(f.air.mach);
  a.beta_rad = 0.0;
  const WingedBodyLongitudinal c = winged_body_aero_.longitudinal(a.mach, a.alpha_rad, SurfaceDeflections{});
  in.lift_to_drag = c.CD > 0.0 ? c.CL / c.CD : 0.0;
  in.load_factor = s.load_factor;
  in.heat_flux_W_m2 = s.heat_flux_W_m2;
  return in;
}

RhsStatus MissionSystem::evaluate(double t, std::span<const double> y, MissionSignals& s, std::span<double> ydot,
                                  Evaluation what) const {
  FlightSignals& f = s.flight;
  s.phase = mode_.phase;
  const bool stacked = stack_attached(mode_.phase);
  const bool on_pad = mode_.phase == MissionPhase::kOnPad;
  const bool landed = mode_.phase == MissionPhase::kLanded;
  s.time_since_liftoff_s = on_pad ? 0.0 : t - mode_.t_liftoff_s;
  const EulerAngles angles =
      what == Evaluation::kOutput || what == Evaluation::kKinematics ? EulerAngles::kCompute : EulerAngles::kSkip;

  // 1. Rigid-body state and environment.
  const Quaternion q_raw = read_rigid_body_state(rigid_, t, y, f);
  if (!environment_.evaluate(f, angles)) return RhsStatus::kFatal;
  const Eigen::Matrix3d C_eci_to_ned = f.C_ecef_to_ned * f.C_eci_to_ecef;
  const double qbar = f.air.dynamic_pressure_Pa;
  read_state_signals(y, s);
  if (what == Evaluation::kKinematics || what == Evaluation::kEventStates) {
    if (!ydot.empty()) throw std::logic_error("MissionSystem::evaluate: kKinematics and kEventStates give no derivatives");
    mark_not_evaluated(s);
    if (what == Evaluation::kEventStates) {
      if (on_pad) throw std::logic_error("MissionSystem::evaluate: kEventStates on the pad (the lift-off g reads the thrust)");
      if (!stacked) {
        s.descent_command.heading_error_rad =
            descent_guidance_.heading_error_rad(f.geodetic.latitude_rad, f.geodetic.longitude_rad, f.v_ned);
      }
    }
    return RhsStatus::kOk;
  }

  // 2. Mass properties.
  s.mass_properties = stacked ? stack_mass_.evaluate(t, f.mass_kg) : winged_body_mass_.evaluate(t, f.mass_kg);
  const Eigen::Vector3d& cm = s.mass_properties.cm_body_m;

  // 3. Sensors (rates and attitude from the INS states; no algebraic loop).
  s.ins = ins_.sensed(t, y, f.specific_force_body, C_eci_to_ned, angles);

  // 4. Propulsion and loads, all from the state (achieved deflections are
  //    actuator states), so the control laws below see this instant's loads.
  const auto pos = [&](std::size_t k) { return s.actuator_position_rad[k]; };
  SurfaceCommands achieved;
  for (int k = 0; k < 4; ++k) achieved.fin_rad[k] = pos(fin_[k]);
  achieved.sitvc_pitch_rad = pos(sitvc_pitch_);
  achieved.sitvc_yaw_rad = pos(sitvc_yaw_);
  achieved.body_flap_rad = pos(body_flap_);
  achieved.inner_elevon_left_rad = pos(elevon_inner_left_);
  achieved.inner_elevon_right_rad = pos(elevon_inner_right_);
  achieved.outer_elevon_left_rad = pos(elevon_outer_left_);
  achieved.outer_elevon_right_rad = pos(elevon_outer_right_);
  achieved.rudder_left_rad = pos(rudder_left_);
  achieved.rudder_right_rad = pos(rudder_right_);
  if (stacked) {
    SolidMotorInput mi;
    mi.burn_time_s = t;
    mi.mode = mode_.phase == MissionPhase::kCoast ? MotorMode::kBurnedOut : MotorMode::kBurning;
    mi.ambient_pressure_Pa = f.atmosphere.pressure_Pa;
    mi.omega_body = f.omega_body;
    mi.cm_body_m = cm;
    // Sign conventions: the control allocation's SITVC pitch > 0 turns the
    // thrust towards +z_body (nose up for a nozzle behind the CM), yaw > 0
    // towards -y_body (nose right); the motor model rotates the thrust vector
    // right-handed about body y and z, the opposite sense for both.
    mi.sitvc_deflection_rad = MissionLoads::motor_sitvc_rad(achieved);
    s.motor = motor_.evaluate(mi);
    MissionLoads::apply_ignition_rise(s.motor, t, ignition_rise_time_s_);
  } else {
    s.motor = SolidMotorOutput{};
  }

  // Rates relative to the air, for the winged body's loads and its trim feedforward.
  std::optional<WingedBodyFlightLoads> winged_body_flight;  // after separation
  Eigen::Vector3d omega_air_body = Eigen::Vector3d::Zero();
  if (!stacked) omega_air_body = f.omega_body - f.C_eci_to_body * environment_.omega_earth_eci();
  if (stacked && what == Evaluation::kEvents) {
    // No g-function and no command reads these (Evaluation::kEvents).
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    f.F_aero_body.setConstant(kNaN);
    f.M_aero_cm_body.setConstant(kNaN);
    s.F_fins_body.setConstant(kNaN);
    s.M_fins_body.setConstant(kNaN);
  } else if (stacked) {
    const StackLoads a = loads_.stack(mode_.ascent_aero, f.air, cm, achieved);
    f.F_aero_body = a.total.F_body_N;
    f.M_aero_cm_body = a.total.M_cm_body_N_m;
    s.F_fins_body = a.fins.F_body_N;
    s.M_fins_body = a.fins.M_cm_body_N_m;
  } else {
    // The loads at the achieved deflections, at zero deflections (the trim
    // feedforward, step 7) and the control effectiveness from one set of
    // Mach/alpha look-ups (MissionLoads::winged_body_flight).
    winged_body_flight = loads_.winged_body_flight(f.air, omega_air_body, achieved, cm);
    f.F_aero_body = winged_body_flight->loads.F_body_N;
    f.M_aero_cm_body = winged_body_flight->loads.M_cm_body_N_m;
  }
  if (config_.fault && t >= config_.fault->time_s && config_.fault->signal == FaultSignal::kAeroForce) {
    f.F_aero_body.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  f.F_total_body = f.F_aero_body + s.motor.F_body_N;
  f.M_total_cm_body = f.M_aero_cm_body + s.motor.M_cm_body_N_m;  // + the RCS torque, step 7
  f.specific_force_body = f.F_total_body / f.mass_kg;

  // Signals the guidance, the derivatives and the events need (the
  // output-only ones are derived in signal_row(): derive_output_signals()).
  s.weight_N = f.mass_kg * f.a_grav_eci.norm();
  s.load_factor = f.F_aero_body.norm() / (f.mass_kg * kStandardGravity);
  // 5. Guidance.
  if (stacked) {
    const AscentGuidanceMode gm = mode_.phase == MissionPhase::kPitchProgram || mode_.phase == MissionPhase::kCoast
                                      ? AscentGuidanceMode::kPitchProgram
                                      : AscentGuidanceMode::kVerticalRise;
    s.C_eci_to_cmd_body =
        ascent_guidance_.C_eci_to_body_commanded(s.time_since_liftoff_s, f.geodetic.altitude_m, launch_frame_, gm);
    // Commanded body rate of the steering programme, fed to the autopilot so
    // that its rate loop does not oppose the programmed turn.
    if (!on_pad) {
      s.omega_cmd_body = ascent_guidance_.omega_body_commanded(s.time_since_liftoff_s, f.geodetic.altitude_m,
                                                               launch_frame_, gm, s.C_eci_to_cmd_body);
    }
  } else {
    s.descent_inputs = descent_inputs(s);
    s.descent_command = descent_guidance_.command(s.descent_inputs, mode_.bank_side);
    const DescentGuidanceCommand& cmd = s.descent_command;
    s.alpha_cmd_rad = cmd.alpha_rad;
    s.bank_cmd_rad = cmd.bank_rad;
    s.C_eci_to_cmd_body = cmd.C_ned_to_body * C_eci_to_ned;
  }

  // 6. Autopilot.
  AutopilotInputs ap;
  ap.C_ref_to_cmd = s.C_eci_to_cmd_body;
  ap.C_ref_to_body = s.ins.C_eci_to_body;
  ap.omega_body_rad_s = s.ins.omega_body;
  ap.omega_cmd_body_rad_s = s.omega_cmd_body;
  ap.dynamic_pressure_Pa = qbar;
  s.autopilot = stacked ? autopilot_ascent_.demand(ap) : autopilot_descent_.demand(ap);

  // 7. Control effectiveness and sharing -> actuator commands, RCS torques.
  ControlAllocationInputs ci;
  ci.moment_demand_body_N_m = s.autopilot.moment_demand_body_N_m;
  // Trim feedforward: the demand also cancels the aerodynamic moment with the
  // surfaces (and fins) at zero, so that the PD autopilot does not need an
  // attitude error proportional to q to hold the trim (its gains are designed
  // for the dynamics; model/autopilot.h). In ascent this is the stack's
  // statically unstable moment at the flown alpha (eq. 20-22), which would
  // otherwise make the attitude lag the steering programme.
  if (!stacked) {
    s.trim_moment_body_N_m = -winged_body_flight->loads_at_zero_deflections.M_cm_body_N_m;
  } else if (!on_pad) {
    s.trim_moment_body_N_m = -loads_.stack(mode_.ascent_aero, f.air, cm, SurfaceCommands{}).total.M_cm_body_N_m;
  }
  ci.moment_demand_body_N_m += s.trim_moment_body_N_m;
  ci.dynamic_pressure_Pa = qbar;
  ci.mach = f.air.mach;
  ci.alpha_rad = f.air.alpha_rad;
  ci.effectiveness = stacked ? loads_.effectiveness(true, f.air, cm,
                                                    mode_.phase == MissionPhase::kCoast ? 0.0 : s.motor.thrust_N,
                                                    s.motor.r_nozzle_from_cm_body_m.x())
                             : winged_body_flight->effectiveness;
  s.allocation = allocation_.allocate(ci, mode_.control);
  const SurfaceCommands& cmd = s.allocation.deflections;
  s.actuator_command_rad.assign(actuators_.size(), 0.0);
  auto& u = s.actuator_command_rad;
  if (!on_pad && !landed) {
    for (int k = 0; k < 4; ++k) u[fin_[k]] = stacked ? cmd.fin_rad[k] : 0.0;
    u[sitvc_pitch_] = stacked ? cmd.sitvc_pitch_rad : 0.0;
    u[sitvc_yaw_] = stacked ? cmd.sitvc_yaw_rad : 0.0;
    u[body_flap_] = cmd.body_flap_rad;
    u[elevon_inner_left_] = cmd.inner_elevon_left_rad;
    u[elevon_inner_right_] = cmd.inner_elevon_right_rad;
    u[elevon_outer_left_] = cmd.outer_elevon_left_rad;
    u[elevon_outer_right_] = cmd.outer_elevon_right_rad;
    u[rudder_left_] = cmd.rudder_left_rad;
    u[rudder_right_] = cmd.rudder_right_rad;
  }
  s.M_rcs_body = (on_pad || landed) ? Eigen::Vector3d::Zero() : s.allocation.rcs_torque_body_N_m;
  f.M_total_cm_body += s.M_rcs_body;

  if (ydot.empty()) return RhsStatus::kOk;
  std::fill(ydot.begin(), ydot.end(), 0.0);

  // 9. Derivatives.
  rigid_.position_eci.vec<3>(ydot) = f.v_eci;
  if (on_pad || landed) {
    // Held down (moving with the Earth): a = Omega x v, no rotation relative to the Earth.
    rigid_.velocity_eci.vec<3>(ydot) = environment_.omega_earth_eci().cross(f.v_eci);
    rigid_.q_eci_to_body.vec<4>(ydot) = attitude_rate(q_raw, f.omega_body, config_.quaternion_norm_gain_1_s);
    rigid_.omega_body.vec<3>(ydot).setZero();
  } else {
    rigid_.velocity_eci.vec<3>(ydot) = f.C_eci_to_body.transpose() * f.specific_force_body + f.a_grav_eci;  // eq. 8
    rigid_.q_eci_to_body.vec<4>(ydot) = attitude_rate(q_raw, f.omega_body, config_.quaternion_norm_gain_1_s);  // eq. 11
    rigid_.omega_body.vec<3>(ydot) =
        angular_acceleration_body(s.mass_properties.inertia, f.omega_body, f.M_total_cm_body);  // eq. 27
  }
  rigid_.mass.scalar(ydot) = stacked ? -s.motor.mdot_kg_s : 0.0;
  heating_.derivatives(f.atmosphere.density_kg_m3, f.air.airspeed_m_s, ydot);
  ins_.derivatives(t, y, f.omega_body, f.specific_force_body, ydot);
  actuators_.derivatives(mode_.actuators, y, u, ydot);
  // The booster rides with the stack until separation, then flies ballistically.
  booster_position_eci_.vec<3>(ydot) = s.booster_v_eci;
  if (stacked) {
    booster_velocity_eci_.vec<3>(ydot) = rigid_.velocity_eci.vec<3>(ydot);
  } else if (mode_.booster_impacted) {
    booster_position_eci_.vec<3>(ydot).setZero();
  } else {
    booster_velocity_eci_.vec<3>(ydot) =
        booster_acceleration_eci(environment_, mission_.booster, mode_.booster_mass_kg, s);
  }
  return all_finite(ydot) ? RhsStatus::kOk : RhsStatus::kFatal;
}

RhsStatus MissionSystem::rhs(double t, std::span<const double> y, std::span<double> ydot) const {
  MissionSignals s;
  return evaluate(t, y, s, ydot, Evaluation::kDerivatives);
}

MissionSystem::Evaluation MissionSystem::event_evaluation() const {
  // Only the release guards of a saturated actuator read the commands, and
  // with them the whole chain of loads, guidance, autopilot and allocation;
  // off the pad the other g-functions read the state and the environment.
  const bool chain = mode_.phase == MissionPhase::kOnPad || actuators_.enabled_guards_read_commands(mode_.actuators);
  return chain ? Evaluation::kEvents : Evaluation::kEventStates;
}

void MissionSystem::event_functions(double t, std::span<const double> y, std::span<double> g) const {
  event_functions(t, y, g, event_evaluation());
}

void MissionSystem::event_functions(double t, std::span<const double> y, std::span<double> g,
                                    Evaluation what) const {
  MissionSignals s;
  evaluate(t, y, s, {}, what);
  const MissionEventModels models{config_,         ascent_guidance_, motor_,
                                  liftoff_aero_,   descent_guidance_, allocation_,
                                  output_signals_.launch_point().altitude_m};
  mission_event_functions(models, mode_, t, s, g);
  g[kAeroEnvelopeExit] = aero_envelope_margin(winged_body_aero_.envelope(), s.flight.air);
  actuators_.event_functions(y, s.actuator_command_rad, g.subspan(kFirstActuatorEvent));
}

void MissionSystem::set_control_flags_from(const MissionSignals& s) {
  const auto& ca = config_.mission->gnc.control_allocation;
  const FlightSignals& f = s.flight;
  mode_.control.speed_brake = (f.air.mach > ca.speed_brake_mach_min && f.air.mach < ca.speed_brake_mach_max)
                                  ? SpeedBrakeWindow::kOpen
                                  : SpeedBrakeWindow::kClosed;
  mode_.control.rudder = (f.air.alpha_rad < ca.rudder_alpha_max_rad &&
                          mode_.control.effectors == ControlEffectors::kAerodynamic)
                             ? RudderYaw::kEnabled
                             : RudderYaw::kDisabled;
}

EventAction MissionSystem::handle_event(std::size_t i, double t, std::span<double> y) {
  // Apogee is recorded only: nothing changes.
  if (i == static_cast<std::size_t>(MissionEvent::kApogee)) return EventAction::kContinue;
  if (i == kAeroEnvelopeExit) return EventAction::kFail;  // event_failure() tells why
  MissionSignals s;
  evaluate(t, y, s, {});
  EventAction action = EventAction::kResetState;
  if (i < kMissionEventCount) {
    const auto e = static_cast<MissionEvent>(i);
    const auto next = mission_next_phase(e, mode_.phase);
    switch (e) {
      case MissionEvent::kLiftoff:
        mode_.t_liftoff_s = t;
        break;
      case MissionEvent::kSeparation: {
        // The stack becomes the winged body; the booster flies on as a point mass.
        const MassPropertiesState wb = winged_body_mass_.evaluate(t, 0.0);
        mode_.booster_mass_kg = rigid_.mass.scalar(y) - wb.mass_kg;
        booster_position_eci_.vec<3>(y) = rigid_.position_eci.vec<3>(std::span<const double>(y));
        booster_velocity_eci_.vec<3>(y) = rigid_.velocity_eci.vec<3>(std::span<const double>(y));
        rigid_.mass.scalar(y) = wb.mass_kg;
        mode_.control.phase = FlightPhase::kDescent;
        mode_.control.effectors = ControlEffectors::kRcs;
        // The bank side is chosen once, when the descent guidance takes over;
        // after that only its reversal events change it.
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
        action = EventAction::kStop;
        break;
      default:
        break;
    }
    if (next) mode_.phase = *next;
    if (mode_.control.effectors == ControlEffectors::kAerodynamic) set_control_flags_from(s);
  } else if (i == kLiftoffAeroSwitch) {
    mode_.ascent_aero = AscentAeroMode::kSmallAlpha;
  } else if (i == kBankReversal) {
    mode_.bank_side = mode_.bank_side == BankSide::kLeft ? BankSide::kRight : BankSide::kLeft;
    mode_.last_bank_reversal_s = t;
  } else {
    actuators_.handle_event(i - kFirstActuatorEvent, mode_.actuators, y, s.actuator_command_rad);
  }
  if (action == EventAction::kStop) return action;
  // The mode change may step the commands: let every actuator settle into the
  // mode its state and new command call for (model/actuator.h).
  MissionSignals after;
  evaluate(t, y, after, {});
  actuators_.settle(mode_.actuators, y, after.actuator_command_rad);
  // Renormalise the quaternions at a restart (model/rigid_body.h).
  rigid_.q_eci_to_body.vec<4>(y).normalize();
  ins_.nav_quaternion_block().vec<4>(y).normalize();
  return action;
}

std::string MissionSystem::event_failure(std::size_t i, double t, std::span<const double> y) const {
  if (i != kAeroEnvelopeExit) return {};
  MissionSignals s;
  evaluate(t, y, s, {});
  const AirData& air = s.flight.air;
  const WingedBodyAeroEnvelope& e = winged_body_aero_.envelope();
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const std::array<double, 3> m = aero_envelope_margins(e, air);
  const auto edge = std::min_element(m.begin(), m.end()) - m.begin();  // the first on a tie, as before
  std::string which;
  if (edge == 0) {
    which = fmt::format("alpha = {:.3f} deg fell below the tables' {:.3f} deg", air.alpha_rad * kDeg,
                        e.alpha_min_rad * kDeg);
  } else if (edge == 1) {
    which = fmt::format("alpha = {:.3f} deg rose above the tables' {:.3f} deg", air.alpha_rad * kDeg,
                        e.alpha_max_rad * kDeg);
  } else {
    which = fmt::format("|beta| = {:.3f} deg rose above the tables' {:.3f} deg", std::abs(air.beta_rad) * kDeg,
                        e.beta_max_rad * kDeg);
  }
  return fmt::format("loss of control: {} (winged-body aerodynamic tables, Mach {:.3f}, altitude {:.0f} m)", which,
                     air.mach, s.flight.geodetic.altitude_m);
}

std::string MissionSystem::diagnose(double t, std::span<const double> y) const {
  std::string bad = layout_.first_non_finite(y);
  if (!bad.empty()) return "state block " + bad;
  MissionSignals s;
  if (evaluate(t, y, s, {}) != RhsStatus::kOk) return "position_eci is within 1 km of the Earth's centre";
  const FlightSignals& f = s.flight;
  if (!f.F_aero_body.allFinite()) return "signal aero_force is not finite";
  if (!f.M_aero_cm_body.allFinite()) return "signal aero_moment is not finite";
  if (!s.motor.F_body_N.allFinite()) return "signal thrust is not finite";
  if (!s.autopilot.moment_demand_body_N_m.allFinite()) return "signal autopilot moment demand is not finite";
  if (!f.a_grav_eci.allFinite()) return "signal gravity is not finite";
  return {};
}

std::vector<double> MissionSystem::initial_state() const {
  const InitialConditions& ic = config_.initial;
  std::vector<double> y(layout_.size(), 0.0);
  std::span<double> ys(y);
  const Eigen::Vector3d& omega_e = environment_.omega_earth_eci();
  const Eigen::Vector3d r_eci = launch_frame_.origin_eci();  // ECI = ECEF at t = 0
  const Eigen::Matrix3d C_eci_to_ned = Ellipsoid::C_ecef_to_ned(ic.latitude_rad, ic.longitude_rad);
  const Eigen::Vector3d v_eci = C_eci_to_ned.transpose() * ic.velocity_ned_m_s + omega_e.cross(r_eci);
  // The vehicle stands on the pad in the attitude of the vertical rise of the
  // steering program (so the autopilot starts with no attitude error).
  Eigen::Matrix3d C_eci_to_body = ascent_guidance_.C_eci_to_body_commanded(
      0.0, ic.altitude_m, launch_frame_, AscentGuidanceMode::kVerticalRise);
  // Dispersions (sim/config/sim_config.h): attitude and rate offsets from that pad state.
  if (!ic.attitude_offset_rad.isZero(0.0)) {
    C_eci_to_body = dcm_from_euler321(ic.attitude_offset_rad.x(), ic.attitude_offset_rad.y(),
                                        ic.attitude_offset_rad.z()) * C_eci_to_body;
  }
  Eigen::Vector3d omega_body = C_eci_to_body * omega_e;  // at rest on the rotating Earth
  if (!ic.omega_offset_body_rad_s.isZero(0.0)) omega_body += ic.omega_offset_body_rad_s;
  const Quaternion q = quaternion_from_dcm(C_eci_to_body);
  rigid_.position_eci.vec<3>(ys) = r_eci;
  rigid_.velocity_eci.vec<3>(ys) = v_eci;
  rigid_.q_eci_to_body.vec<4>(ys) = q;
  rigid_.omega_body.vec<3>(ys) = omega_body;
  const MassPropertiesState m0 = stack_mass_.evaluate(0.0, 0.0);
  rigid_.mass.scalar(ys) = m0.mass_kg;
  heating_.initial_state(ys);
  // On the pad the accelerometers sense the reaction to gravity.
  const Eigen::Vector3d f_body = -(C_eci_to_body * environment_.gravity().acceleration_eci(r_eci));
  ins_.initial_state(ys, q, omega_body, f_body);
  booster_position_eci_.vec<3>(ys) = r_eci;
  booster_velocity_eci_.vec<3>(ys) = v_eci;
  return y;
}


std::unique_ptr<const RecordableSystem> MissionSystem::snapshot() const {
  return std::make_unique<MissionSystem>(*this);
}

std::vector<SignalSpec> MissionSystem::signal_specs() const {
  std::vector<SignalSpec> specs = specs_of(signal_defs_);
  for (std::size_t k = 0; k < actuators_.size(); ++k) {
    specs.push_back({"saturated_" + actuators_.actuator(k).name(), "1", 1, "actuator mode is not linear (1) or linear (0)"});
  }
  return specs;
}

void MissionSystem::read_state_signals(std::span<const double> y, MissionSignals& s) const {
  const FlightSignals& f = s.flight;
  s.actuator_position_rad.assign(actuators_.size(), 0.0);
  for (std::size_t k = 0; k < actuators_.size(); ++k) s.actuator_position_rad[k] = actuators_.position(k, y);
  SurfaceCommands rudders;
  rudders.rudder_left_rad = s.actuator_position_rad[rudder_left_];
  rudders.rudder_right_rad = s.actuator_position_rad[rudder_right_];
  s.speed_brake_flare_rad = MissionLoads::speed_brake_flare_rad(rudders);
  s.heat_flux_W_m2 = heating_.heat_flux_W_m2(f.atmosphere.density_kg_m3, f.air.airspeed_m_s);
  s.booster_r_eci = booster_position_eci_.vec<3>(y);
  s.booster_v_eci = booster_velocity_eci_.vec<3>(y);
  // The booster's altitude drives its drag and its impact event once it flies alone.
  if (!stack_attached(mode_.phase)) output_signals_.locate_booster(s);
}

void MissionSystem::mark_not_evaluated(MissionSignals& s) const {
  // The rest of MissionSignals is NaN, so that a signal wrongly marked
  // kinematic shows at once (tests/sim/run/signal_selection_test.cpp).
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  FlightSignals& f = s.flight;
  f.F_aero_body.setConstant(kNaN);
  f.M_aero_cm_body.setConstant(kNaN);
  f.F_total_body.setConstant(kNaN);
  f.M_total_cm_body.setConstant(kNaN);
  f.specific_force_body.setConstant(kNaN);
  s.motor.thrust_N = kNaN;
  s.motor.F_thrust_body_N.setConstant(kNaN);
  s.weight_N = kNaN;
  s.load_factor = kNaN;
  s.alpha_cmd_rad = s.bank_cmd_rad = kNaN;
  s.ins.omega_body.setConstant(kNaN);
  s.ins.euler_ned.setConstant(kNaN);
  s.autopilot.moment_demand_body_N_m.setConstant(kNaN);
  s.M_rcs_body.setConstant(kNaN);
  s.trim_moment_body_N_m.setConstant(kNaN);
  s.actuator_command_rad.assign(actuators_.size(), kNaN);
}

std::vector<bool> MissionSystem::kinematic_signals() const {
  std::vector<bool> flags = kinematic_flags(signal_defs_);
  flags.insert(flags.end(), actuators_.size(), true);  // saturated_<name>: the mode
  return flags;
}

void MissionSystem::kinematic_signal_row(double t, std::span<const double> y, std::span<double> row) const {
  MissionSignals s;
  evaluate(t, y, s, {}, Evaluation::kKinematics);
  output_signals_.derive(y, s);
  fill_row_from(s, row);
}

void MissionSystem::signal_row(double t, std::span<const double> y, std::span<double> row) const {
  MissionSignals s;
  evaluate(t, y, s, {});
  output_signals_.derive(y, s);
  fill_row_from(s, row);
}

void MissionSystem::fill_row_from(const MissionSignals& s, std::span<double> row) const {
  const auto& defs = signal_defs_;
  fill_row(defs, s, row.data());
  std::size_t offset = 0;
  for (const auto& d : defs) offset += d.spec.columns;
  for (std::size_t k = 0; k < actuators_.size(); ++k) {
    row[offset + k] = mode_.actuators[k] == ActuatorMode::kLinear ? 0.0 : 1.0;
  }
}

}  // namespace rlvsim
