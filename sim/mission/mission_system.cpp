#include "sim/mission/mission_system.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "model/rigid_body.h"
#include "model/trajectory_geometry.h"
#include "sim/core/core_signals.h"

namespace rlvsim {

namespace {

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
  std::vector<EventSpec> e = mission_event_specs();
  e.push_back({"aero_envelope_exit", D::kFalling});  // MissionSystem::kAeroEnvelopeExit
  for (std::size_t k = 0; k < bank.event_count(); ++k) {
    e.push_back({bank.event_name(k), static_cast<D>(static_cast<int>(bank.event_direction(k)))});
  }
  return e;
}

/// The 6-DOF mission's models, events and output signals.
std::shared_ptr<const MissionModels> six_dof_models(const SimConfig& config) {
  auto m = std::make_shared<MissionModels>(config, Dynamics::kSixDof);
  const ActuatorBank& bank = m->rotational->actuators;
  m->events = make_event_specs(bank);
  std::vector<std::string> actuator_names;
  for (std::size_t k = 0; k < bank.size(); ++k) actuator_names.push_back(bank.actuator(k).name());
  m->signal_defs = mission_signal_defs(actuator_names, true);
  return m;
}

MissionMode initial_mode(const MissionModels& m) {
  MissionMode mode;
  mode.actuators.assign(m.rotational->actuators.size(), ActuatorMode::kLinear);
  mode.control.phase = FlightPhase::kAscent;
  mode.control.effectors = ControlEffectors::kRcs;
  return mode;
}

}  // namespace

struct MissionSystem::Pass {
  double t = 0.0;
  std::span<const double> y;
  Evaluation what = Evaluation::kOutput;
  bool stacked = true, on_pad = true, landed = false;
  EulerAngles angles = EulerAngles::kSkip;
  Quaternion q_raw;                     ///< the quaternion as integrated (the norm-keeping term)
  Eigen::Matrix3d C_eci_to_ned;
  SurfaceCommands achieved;             ///< the actuators' positions by role
  std::optional<WingedBodyFlightLoads> winged_body_flight;  ///< after separation
};

MissionSystem::MissionSystem(const SimConfig& config) : MissionSystem(six_dof_models(config), MissionMode{}) {
  mode_ = initial_mode(*models_);
}

MissionSystem::MissionSystem(std::shared_ptr<const MissionModels> models, MissionMode mode)
    : MissionSystemBase(std::move(models), std::move(mode)) {}

bool MissionSystem::event_enabled(std::size_t i) const {
  if (i < kMissionEventCount) return mission_event_active(mode_, i);
  if (i == kAeroEnvelopeExit) return !stack_attached(mode_.phase) && mode_.phase != MissionPhase::kLanded;
  // Actuator events: only for the surfaces in use in the phase.
  const std::size_t k = i - kFirstActuatorEvent;
  return mode_.phase != MissionPhase::kOnPad && mode_.phase != MissionPhase::kLanded &&
         rotational().actuators.event_enabled(mode_.actuators, k);
}

RhsStatus MissionSystem::evaluate(double t, std::span<const double> y, MissionSignals& s, std::span<double> ydot,
                                  Evaluation what) const {
  Pass p;
  p.t = t;
  p.y = y;
  p.what = what;
  p.stacked = stack_attached(mode_.phase);
  p.on_pad = mode_.phase == MissionPhase::kOnPad;
  p.landed = mode_.phase == MissionPhase::kLanded;
  p.angles = what == Evaluation::kOutput || what == Evaluation::kKinematics ? EulerAngles::kCompute : EulerAngles::kSkip;
  s.phase = mode_.phase;
  s.time_since_liftoff_s = p.on_pad ? 0.0 : t - mode_.t_liftoff_s;

  if (!environment_step(p, s)) return RhsStatus::kFatal;
  if (what == Evaluation::kKinematics || what == Evaluation::kEventStates) {
    if (!ydot.empty()) throw std::logic_error("MissionSystem::evaluate: kKinematics and kEventStates give no derivatives");
    state_signals_only(p, s);
    return RhsStatus::kOk;
  }
  mass_properties_step(p, s);
  sensors_step(p, s);
  loads_step(p, s);
  guidance_step(p, s);
  autopilot_step(p, s);
  control_sharing_step(p, s);
  if (ydot.empty()) return RhsStatus::kOk;
  derivatives_step(p, s, ydot);
  return all_finite(ydot) ? RhsStatus::kOk : RhsStatus::kFatal;
}

bool MissionSystem::environment_step(Pass& p, MissionSignals& s) const {
  FlightSignals& f = s.flight;
  p.q_raw = read_rigid_body_state(*models_->rigid, p.t, p.y, f);
  if (!models_->environment.evaluate(f, p.angles)) return false;
  p.C_eci_to_ned = f.C_ecef_to_ned * f.C_eci_to_ecef;
  read_state_signals(p.y, s);
  return true;
}

void MissionSystem::state_signals_only(const Pass& p, MissionSignals& s) const {
  mark_not_evaluated(s);
  if (p.what != Evaluation::kEventStates) return;
  if (p.on_pad) throw std::logic_error("MissionSystem::evaluate: kEventStates on the pad (the lift-off g reads the thrust)");
  if (!p.stacked) {
    const FlightSignals& f = s.flight;
    s.descent_command.heading_error_rad =
        models_->descent_guidance.heading_error_rad(f.geodetic.latitude_rad, f.geodetic.longitude_rad, f.v_ned);
  }
}

void MissionSystem::mass_properties_step(const Pass& p, MissionSignals& s) const {
  const double mass_kg = s.flight.mass_kg;
  s.mass_properties = p.stacked ? models_->stack_mass.evaluate(p.t, mass_kg)
                                : models_->winged_body_mass.evaluate(p.t, mass_kg);
}

void MissionSystem::sensors_step(const Pass& p, MissionSignals& s) const {
  // Rates and attitude from the INS states: no algebraic loop.
  s.ins = rotational().ins.sensed(p.t, p.y, s.flight.specific_force_body, p.C_eci_to_ned, p.angles);
}

void MissionSystem::loads_step(Pass& p, MissionSignals& s) const {
  // All from the state (achieved deflections are actuator states), so the
  // control laws below see this instant's loads.
  const ActuatorRoles& r = rotational().roles;
  const auto pos = [&](std::size_t k) { return s.actuator_position_rad[k]; };
  SurfaceCommands& achieved = p.achieved;
  for (int k = 0; k < 4; ++k) achieved.fin_rad[k] = pos(r.fin[k]);
  achieved.sitvc_pitch_rad = pos(r.sitvc_pitch);
  achieved.sitvc_yaw_rad = pos(r.sitvc_yaw);
  achieved.body_flap_rad = pos(r.body_flap);
  achieved.inner_elevon_left_rad = pos(r.elevon_inner_left);
  achieved.inner_elevon_right_rad = pos(r.elevon_inner_right);
  achieved.outer_elevon_left_rad = pos(r.elevon_outer_left);
  achieved.outer_elevon_right_rad = pos(r.elevon_outer_right);
  achieved.rudder_left_rad = pos(r.rudder_left);
  achieved.rudder_right_rad = pos(r.rudder_right);
  propulsion(p, s);
  aero_loads(p, s);
  FlightSignals& f = s.flight;
  if (models_->aero_force_failed(p.t)) f.F_aero_body.setConstant(std::numeric_limits<double>::quiet_NaN());
  f.F_total_body = f.F_aero_body + s.motor.F_body_N;
  f.M_total_cm_body = f.M_aero_cm_body + s.motor.M_cm_body_N_m;  // + the RCS torque, step 7
  f.specific_force_body = f.F_total_body / f.mass_kg;
  // Signals the guidance, the derivatives and the events need (the
  // output-only ones are derived in signal_row(): derive_output_signals()).
  s.weight_N = f.mass_kg * f.a_grav_eci.norm();
  s.load_factor = f.F_aero_body.norm() / (f.mass_kg * kStandardGravity_m_s2);
}

void MissionSystem::propulsion(const Pass& p, MissionSignals& s) const {
  if (!p.stacked) {
    s.motor = SolidMotorOutput{};
    return;
  }
  SolidMotorInput mi = models_->motor_input(mode_, p.t, s);
  // Sign conventions: the control allocation's SITVC pitch > 0 turns the
  // thrust towards +z_body (nose up for a nozzle behind the CM), yaw > 0
  // towards -y_body (nose right); the motor model rotates the thrust vector
  // right-handed about body y and z, the opposite sense for both.
  mi.sitvc_deflection_rad = MissionLoads::motor_sitvc_rad(p.achieved);
  s.motor = models_->motor.evaluate(mi);
  MissionLoads::apply_ignition_rise(s.motor, p.t, models_->ignition_rise_time_s);
}

void MissionSystem::aero_loads(Pass& p, MissionSignals& s) const {
  FlightSignals& f = s.flight;
  const Eigen::Vector3d& cm = s.mass_properties.cm_body_m;
  if (p.stacked && p.what == Evaluation::kEvents) {
    // No g-function and no command reads these (Evaluation::kEvents).
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    f.F_aero_body.setConstant(kNaN);
    f.M_aero_cm_body.setConstant(kNaN);
    s.F_fins_body.setConstant(kNaN);
    s.M_fins_body.setConstant(kNaN);
  } else if (p.stacked) {
    const StackLoads a = models_->loads.stack(mode_.ascent_aero, f.air, cm, p.achieved);
    f.F_aero_body = a.total.F_body_N;
    f.M_aero_cm_body = a.total.M_cm_body_N_m;
    s.F_fins_body = a.fins.F_body_N;
    s.M_fins_body = a.fins.M_cm_body_N_m;
  } else {
    // Rates relative to the air. The loads at the achieved deflections, at
    // zero deflections (the trim feedforward, step 7) and the control
    // effectiveness from one set of Mach/alpha look-ups
    // (MissionLoads::winged_body_flight).
    const Eigen::Vector3d omega_air_body = f.omega_body - f.C_eci_to_body * models_->environment.omega_earth_eci();
    p.winged_body_flight = models_->loads.winged_body_flight(f.air, omega_air_body, p.achieved, cm);
    f.F_aero_body = p.winged_body_flight->loads.F_body_N;
    f.M_aero_cm_body = p.winged_body_flight->loads.M_cm_body_N_m;
  }
}

void MissionSystem::guidance_step(const Pass& p, MissionSignals& s) const {
  if (p.stacked) {
    ascent_command(*models_, mode_, s);
  } else {
    descent_command(*models_, mode_, p.C_eci_to_ned, s);
  }
}

void MissionSystem::autopilot_step(const Pass& p, MissionSignals& s) const {
  AutopilotInputs ap;
  ap.C_ref_to_cmd = s.C_eci_to_cmd_body;
  ap.C_ref_to_body = s.ins.C_eci_to_body;
  ap.omega_body_rad_s = s.ins.omega_body;
  ap.omega_cmd_body_rad_s = s.omega_cmd_body;
  ap.dynamic_pressure_Pa = s.flight.air.dynamic_pressure_Pa;
  const RotationalModels& r = rotational();
  s.autopilot = p.stacked ? r.autopilot_ascent.demand(ap) : r.autopilot_descent.demand(ap);
}

void MissionSystem::control_sharing_step(const Pass& p, MissionSignals& s) const {
  const MissionModels& m = *models_;
  FlightSignals& f = s.flight;
  const Eigen::Vector3d& cm = s.mass_properties.cm_body_m;
  ControlAllocationInputs ci;
  ci.moment_demand_body_N_m = s.autopilot.moment_demand_body_N_m;
  // Trim feedforward: the demand also cancels the aerodynamic moment with the
  // surfaces (and fins) at zero, so that the PD autopilot does not need an
  // attitude error proportional to q to hold the trim (its gains are designed
  // for the dynamics; model/autopilot.h). In ascent this is the stack's
  // statically unstable moment at the flown alpha (eq. 20-22), which would
  // otherwise make the attitude lag the steering programme.
  if (!p.stacked) {
    s.trim_moment_body_N_m = -p.winged_body_flight->loads_at_zero_deflections.M_cm_body_N_m;
  } else if (!p.on_pad) {
    s.trim_moment_body_N_m = -m.loads.stack(mode_.ascent_aero, f.air, cm, SurfaceCommands{}).total.M_cm_body_N_m;
  }
  ci.moment_demand_body_N_m += s.trim_moment_body_N_m;
  ci.dynamic_pressure_Pa = f.air.dynamic_pressure_Pa;
  ci.mach = f.air.mach;
  ci.alpha_rad = f.air.alpha_rad;
  ci.effectiveness = p.stacked ? m.loads.effectiveness(true, f.air, cm,
                                                       mode_.phase == MissionPhase::kCoast ? 0.0 : s.motor.thrust_N,
                                                       s.motor.r_nozzle_from_cm_body_m.x())
                               : p.winged_body_flight->effectiveness;
  s.allocation = m.allocation.allocate(ci, mode_.control);
  actuator_commands(p, s);
  s.M_rcs_body = (p.on_pad || p.landed) ? Eigen::Vector3d::Zero() : s.allocation.rcs_torque_body_N_m;
  f.M_total_cm_body += s.M_rcs_body;
}

void MissionSystem::actuator_commands(const Pass& p, MissionSignals& s) const {
  const RotationalModels& r = rotational();
  const ActuatorRoles& a = r.roles;
  const SurfaceCommands& cmd = s.allocation.deflections;
  s.actuator_command_rad.assign(r.actuators.size(), 0.0);
  if (p.on_pad || p.landed) return;
  auto& u = s.actuator_command_rad;
  const bool stacked = p.stacked;
  for (int k = 0; k < 4; ++k) u[a.fin[k]] = stacked ? cmd.fin_rad[k] : 0.0;
  u[a.sitvc_pitch] = stacked ? cmd.sitvc_pitch_rad : 0.0;
  u[a.sitvc_yaw] = stacked ? cmd.sitvc_yaw_rad : 0.0;
  u[a.body_flap] = cmd.body_flap_rad;
  u[a.elevon_inner_left] = cmd.inner_elevon_left_rad;
  u[a.elevon_inner_right] = cmd.inner_elevon_right_rad;
  u[a.elevon_outer_left] = cmd.outer_elevon_left_rad;
  u[a.elevon_outer_right] = cmd.outer_elevon_right_rad;
  u[a.rudder_left] = cmd.rudder_left_rad;
  u[a.rudder_right] = cmd.rudder_right_rad;
}

void MissionSystem::derivatives_step(const Pass& p, const MissionSignals& s, std::span<double> ydot) const {
  const MissionModels& m = *models_;
  const RigidBodyBlocks& rigid = *m.rigid;
  const FlightSignals& f = s.flight;
  const double gain_1_s = m.config.quaternion_norm_gain_1_s;
  std::fill(ydot.begin(), ydot.end(), 0.0);
  rigid.position_eci.vec<3>(ydot) = f.v_eci;
  if (p.on_pad || p.landed) {
    // Held down (moving with the Earth): a = Omega x v, no rotation relative to the Earth.
    rigid.velocity_eci.vec<3>(ydot) = m.environment.omega_earth_eci().cross(f.v_eci);
    rigid.q_eci_to_body.vec<4>(ydot) = attitude_rate(p.q_raw, f.omega_body, gain_1_s);
    rigid.omega_body.vec<3>(ydot).setZero();
  } else {
    rigid.velocity_eci.vec<3>(ydot) = f.C_eci_to_body.transpose() * f.specific_force_body + f.a_grav_eci;  // eq. 8
    rigid.q_eci_to_body.vec<4>(ydot) = attitude_rate(p.q_raw, f.omega_body, gain_1_s);  // eq. 11
    rigid.omega_body.vec<3>(ydot) =
        angular_acceleration_body(s.mass_properties.inertia, f.omega_body, f.M_total_cm_body);  // eq. 27
  }
  rigid.mass.scalar(ydot) = p.stacked ? -s.motor.mdot_kg_s : 0.0;
  m.heating.derivatives(f.atmosphere.density_kg_m3, f.air.airspeed_m_s, ydot);
  const RotationalModels& r = rotational();
  r.ins.derivatives(p.t, p.y, f.omega_body, f.specific_force_body, ydot);
  r.actuators.derivatives(mode_.actuators, p.y, s.actuator_command_rad, ydot);  // step 8
  booster_derivatives(m, mode_, s, ydot);
}

RhsStatus MissionSystem::rhs(double t, std::span<const double> y, std::span<double> ydot) const {
  MissionSignals s;
  return evaluate(t, y, s, ydot, Evaluation::kDerivatives);
}

MissionSystem::Evaluation MissionSystem::event_evaluation() const {
  // Only the release guards of a saturated actuator read the commands, and
  // with them the whole chain of loads, guidance, autopilot and allocation;
  // off the pad the other g-functions read the state and the environment.
  const bool chain =
      mode_.phase == MissionPhase::kOnPad || rotational().actuators.enabled_guards_read_commands(mode_.actuators);
  return chain ? Evaluation::kEvents : Evaluation::kEventStates;
}

void MissionSystem::event_functions(double t, std::span<const double> y, std::span<double> g) const {
  event_functions(t, y, g, event_evaluation());
}

void MissionSystem::event_functions(double t, std::span<const double> y, std::span<double> g,
                                    Evaluation what) const {
  MissionSignals s;
  evaluate(t, y, s, {}, what);
  mission_event_functions(*models_, mode_, t, s, g);
  g[kAeroEnvelopeExit] = aero_envelope_margin(models_->winged_body_aero.envelope(), s.flight.air);
  rotational().actuators.event_functions(y, s.actuator_command_rad, g.subspan(kFirstActuatorEvent));
}

EventAction MissionSystem::handle_event(std::size_t i, double t, std::span<double> y) {
  if (i == kAeroEnvelopeExit) return EventAction::kFail;  // event_failure() tells why
  const RotationalModels& r = rotational();
  MissionSignals s;
  evaluate(t, y, s, {});
  EventAction action = EventAction::kResetState;
  if (i < kMissionEventCount) {
    action = handle_mission_event(*models_, i, t, y, s, mode_);
  } else {
    r.actuators.handle_event(i - kFirstActuatorEvent, mode_.actuators, y, s.actuator_command_rad);
  }
  // Only a changed mode or state restarts (a recorded event changes nothing, a stop ends the run).
  if (action != EventAction::kResetState) return action;
  // The mode change may step the commands: let every actuator settle into the
  // mode its state and new command call for (model/actuator.h).
  MissionSignals after;
  evaluate(t, y, after, {});
  r.actuators.settle(mode_.actuators, y, after.actuator_command_rad);
  // Renormalise the quaternions at a restart (model/rigid_body.h).
  models_->rigid->q_eci_to_body.vec<4>(y).normalize();
  r.ins.nav_quaternion_block().vec<4>(y).normalize();
  return action;
}

std::string MissionSystem::event_failure(std::size_t i, double t, std::span<const double> y) const {
  if (i != kAeroEnvelopeExit) return {};
  MissionSignals s;
  evaluate(t, y, s, {});
  const AirData& air = s.flight.air;
  const WingedBodyAeroEnvelope& e = models_->winged_body_aero.envelope();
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

std::vector<double> MissionSystem::initial_state() const {
  const MissionModels& m = *models_;
  const RotationalModels& r = rotational();
  const InitialConditions& ic = m.config.initial;
  std::vector<double> y(m.layout.size(), 0.0);
  std::span<double> ys(y);
  const PadState pad = pad_state(m);
  initial_translational_state(m, pad, ys);
  const Eigen::Vector3d& omega_e = m.environment.omega_earth_eci();
  // The vehicle stands on the pad in the attitude of the vertical rise of the
  // steering program (so the autopilot starts with no attitude error).
  Eigen::Matrix3d C_eci_to_body = m.ascent_guidance.C_eci_to_body_commanded(
      0.0, ic.altitude_m, m.launch_frame, AscentGuidanceMode::kVerticalRise);
  // Dispersions (sim/config/sim_config.h): attitude and rate offsets from that pad state.
  if (!ic.attitude_offset_rad.isZero(0.0)) {
    C_eci_to_body = dcm_from_euler321(ic.attitude_offset_rad.x(), ic.attitude_offset_rad.y(),
                                        ic.attitude_offset_rad.z()) * C_eci_to_body;
  }
  Eigen::Vector3d omega_body = C_eci_to_body * omega_e;  // at rest on the rotating Earth
  if (!ic.omega_offset_body_rad_s.isZero(0.0)) omega_body += ic.omega_offset_body_rad_s;
  const Quaternion q = quaternion_from_dcm(C_eci_to_body);
  m.rigid->q_eci_to_body.vec<4>(ys) = q;
  m.rigid->omega_body.vec<3>(ys) = omega_body;
  // On the pad the accelerometers sense the reaction to gravity.
  const Eigen::Vector3d f_body = -(C_eci_to_body * m.environment.gravity().acceleration_eci(pad.r_eci));
  r.ins.initial_state(ys, q, omega_body, f_body);
  return y;
}

std::unique_ptr<const RecordableSystem> MissionSystem::snapshot() const {
  return std::unique_ptr<const RecordableSystem>(new MissionSystem(models_, mode_));
}

std::vector<SignalSpec> MissionSystem::signal_specs() const {
  std::vector<SignalSpec> specs = specs_of(models_->signal_defs);
  for (std::size_t k = 0; k < rotational().actuators.size(); ++k) {
    specs.push_back({"saturated_" + rotational().actuators.actuator(k).name(), "1", 1, "actuator mode is not linear (1) or linear (0)"});
  }
  return specs;
}

void MissionSystem::read_state_signals(std::span<const double> y, MissionSignals& s) const {
  const FlightSignals& f = s.flight;
  s.actuator_position_rad.assign(rotational().actuators.size(), 0.0);
  for (std::size_t k = 0; k < rotational().actuators.size(); ++k) s.actuator_position_rad[k] = rotational().actuators.position(k, y);
  SurfaceCommands rudders;
  rudders.rudder_left_rad = s.actuator_position_rad[rotational().roles.rudder_left];
  rudders.rudder_right_rad = s.actuator_position_rad[rotational().roles.rudder_right];
  s.speed_brake_flare_rad = MissionLoads::speed_brake_flare_rad(rudders);
  s.heat_flux_W_m2 = models_->heating.heat_flux_W_m2(f.atmosphere.density_kg_m3, f.air.airspeed_m_s);
  s.booster_r_eci = models_->booster_position_eci.vec<3>(y);
  s.booster_v_eci = models_->booster_velocity_eci.vec<3>(y);
  // The booster's altitude drives its drag and its impact event once it flies alone.
  if (!stack_attached(mode_.phase)) models_->output_signals.locate_booster(s);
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
  s.actuator_command_rad.assign(rotational().actuators.size(), kNaN);
}

std::vector<bool> MissionSystem::kinematic_signals() const {
  std::vector<bool> flags = kinematic_flags(models_->signal_defs);
  flags.insert(flags.end(), rotational().actuators.size(), true);  // saturated_<name>: the mode
  return flags;
}

void MissionSystem::kinematic_signal_row(double t, std::span<const double> y, std::span<double> row) const {
  MissionSignals s;
  evaluate(t, y, s, {}, Evaluation::kKinematics);
  models_->output_signals.derive(y, s);
  fill_row_from(s, row);
}

void MissionSystem::signal_row(double t, std::span<const double> y, std::span<double> row) const {
  MissionSignals s;
  evaluate(t, y, s, {});
  models_->output_signals.derive(y, s);
  fill_row_from(s, row);
}

void MissionSystem::fill_row_from(const MissionSignals& s, std::span<double> row) const {
  const auto& defs = models_->signal_defs;
  fill_row(defs, s, row.data());
  std::size_t offset = 0;
  for (const auto& d : defs) offset += d.spec.columns;
  for (std::size_t k = 0; k < rotational().actuators.size(); ++k) {
    row[offset + k] = mode_.actuators[k] == ActuatorMode::kLinear ? 0.0 : 1.0;
  }
}

}  // namespace rlvsim
