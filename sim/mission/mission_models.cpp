#include "sim/mission/mission_models.h"

#include <cmath>
#include <exception>
#include <limits>
#include <string>

#include "io/config_reader.h"

namespace rlvsim {

namespace {

std::optional<RigidBodyBlocks> rigid_blocks(StateLayout& layout, const SimConfig& config, Dynamics dynamics) {
  if (dynamics != Dynamics::kSixDof) return std::nullopt;
  return add_rigid_body_blocks(layout, config);
}

PointMassBlocks translation_blocks(StateLayout& layout, const SimConfig& config,
                                   const std::optional<RigidBodyBlocks>& rigid) {
  if (rigid) return {rigid->position_eci, rigid->velocity_eci, rigid->mass};
  return add_point_mass_blocks(layout, config);
}

std::optional<RotationalModels> rotational_models(const MissionConfig& mission, StateLayout& layout,
                                                  Dynamics dynamics) {
  if (dynamics != Dynamics::kSixDof) return std::nullopt;
  return std::optional<RotationalModels>(std::in_place, mission, layout);
}

Ellipsoid::Geodetic launch_point(const SimConfig& c) {
  return {c.initial.latitude_rad, c.initial.longitude_rad, c.initial.altitude_m};
}

/// The roles of the 6-DOF mission's actuators, which it needs by these names.
ActuatorRoles actuator_roles(const ActuatorBank& bank) {
  if (bank.size() > ActuatorValues::kCapacity) {
    throw ConfigError("/mission/actuators", std::to_string(bank.size()) + " actuators, the mission holds at most " +
                                                std::to_string(ActuatorValues::kCapacity) +
                                                " (sim/mission/mission_signals.h ActuatorValues)");
  }
  const auto index = [&](const std::string& name) {
    try {
      return bank.index_of(name);
    } catch (const std::exception&) {
      throw ConfigError("/mission/actuators", "the mission needs an actuator named \"" + name + "\"");
    }
  };
  ActuatorRoles r;
  for (int k = 0; k < 4; ++k) r.fin[k] = index("fin_" + std::to_string(k + 1));
  r.sitvc_pitch = index("sitvc_pitch");
  r.sitvc_yaw = index("sitvc_yaw");
  r.body_flap = index("body_flap");
  r.elevon_inner_left = index("elevon_inner_left");
  r.elevon_inner_right = index("elevon_inner_right");
  r.elevon_outer_left = index("elevon_outer_left");
  r.elevon_outer_right = index("elevon_outer_right");
  r.rudder_left = index("rudder_left");
  r.rudder_right = index("rudder_right");
  return r;
}

}  // namespace

RotationalModels::RotationalModels(const MissionConfig& mission, StateLayout& layout)
    : ins(mission.navigation.ins, layout),
      actuators(mission.actuators, layout),
      autopilot_ascent(mission.gnc.autopilot_ascent),
      autopilot_descent(mission.gnc.autopilot_descent) {}

MissionModels::MissionModels(const SimConfig& sim_config, Dynamics dynamics_)
    : config(sim_config),
      mission(*config.mission),
      dynamics(dynamics_),
      rigid(rigid_blocks(layout, config, dynamics)),
      translation(translation_blocks(layout, config, rigid)),
      environment(config),
      launch_frame(environment.ellipsoid().ecef_from_geodetic(launch_point(config)), config.initial.latitude_rad,
                   config.initial.longitude_rad, mission.launch_azimuth_rad),
      motor(mission.motor),
      stack_mass(mission.stack_mass),
      winged_body_mass(mission.winged_body_mass),
      ascent_aero(mission.stack_aero.small_alpha),
      liftoff_aero(mission.stack_aero.liftoff),
      winged_body_aero(mission.winged_body_aero),
      loads(mission, ascent_aero, liftoff_aero, winged_body_aero),
      heating(mission.heating, layout),
      rotational(rotational_models(mission, layout, dynamics)),
      booster_position_eci(layout.add_block("booster_position_eci", 3, "m", kAbsTolPosition_m)),
      booster_velocity_eci(layout.add_block("booster_velocity_eci", 3, "m/s", kAbsTolVelocity_m_s)),
      ascent_guidance(mission.gnc.ascent_guidance),
      descent_guidance(mission.gnc.descent_guidance),
      allocation(mission.gnc.control_allocation),
      output_signals(environment, heating, launch_point(config), mission.launch_azimuth_rad) {
  if (!rotational) return;
  rotational->roles = actuator_roles(rotational->actuators);
  // /solver/absolute_tolerance: any state block by name, or a prefix with '*'.
  for (const auto& [pattern, tolerance] : config.absolute_tolerance) {
    if (layout.set_absolute_tolerance(pattern, tolerance) == 0 && pattern.back() != '*') {
      throw ConfigError("/solver/absolute_tolerance/" + pattern, "no state block of that name");
    }
  }
}

SolidMotorInput MissionModels::motor_input(const MissionMode& mode, double t, const MissionSignals& s) const {
  SolidMotorInput mi;
  mi.burn_time_s = t;
  mi.mode = mode.phase == MissionPhase::kCoast ? MotorMode::kBurnedOut : MotorMode::kBurning;
  mi.ambient_pressure_Pa = s.flight.atmosphere.pressure_Pa;
  mi.omega_body = s.flight.omega_body;
  mi.cm_body_m = s.mass_properties.cm_body_m;
  return mi;
}

bool MissionModels::aero_force_failed(double t) const {
  return config.fault && t >= config.fault->time_s && config.fault->signal == FaultSignal::kAeroForce;
}

DescentGuidanceInputs descent_inputs(const MissionModels& m, const MissionSignals& s) {
  const FlightSignals& f = s.flight;
  DescentGuidanceInputs in;
  in.latitude_rad = f.geodetic.latitude_rad;
  in.longitude_rad = f.geodetic.longitude_rad;
  in.altitude_m = f.geodetic.altitude_m;
  in.v_ned_m_s = f.v_ned;
  in.v_air_ned_m_s = f.v_ned - f.v_wind_ned;
  in.mach = f.air.mach;
  // L/D of the winged body at the scheduled alpha, beta = 0 and zero deflections.
  AirData a = f.air;
  a.alpha_rad = m.descent_guidance.scheduled_alpha_rad(f.air.mach);
  a.beta_rad = 0.0;
  const WingedBodyLongitudinal c = m.winged_body_aero.longitudinal(a.mach, a.alpha_rad, SurfaceDeflections{});
  in.lift_to_drag = c.CD > 0.0 ? c.CL / c.CD : 0.0;
  if (m.dynamics == Dynamics::kPointMass) {
    const double qS = f.air.dynamic_pressure_Pa * m.winged_body_aero.parameters().reference_area_m2;
    in.load_factor = qS * std::hypot(c.CL, c.CD) / (f.mass_kg * kStandardGravity_m_s2);
  } else {
    in.load_factor = s.load_factor;
  }
  in.heat_flux_W_m2 = s.heat_flux_W_m2;
  return in;
}

AscentGuidanceMode ascent_guidance_mode(MissionPhase phase) {
  return phase == MissionPhase::kPitchProgram || phase == MissionPhase::kCoast ? AscentGuidanceMode::kPitchProgram
                                                                               : AscentGuidanceMode::kVerticalRise;
}

void ascent_command(const MissionModels& m, const MissionMode& mode, MissionSignals& s) {
  const AscentGuidanceMode gm = ascent_guidance_mode(mode.phase);
  const double altitude_m = s.flight.geodetic.altitude_m;
  s.C_eci_to_cmd_body =
      m.ascent_guidance.C_eci_to_body_commanded(s.time_since_liftoff_s, altitude_m, m.launch_frame, gm);
  if (mode.phase != MissionPhase::kOnPad) {
    s.omega_cmd_body = m.ascent_guidance.omega_body_commanded(s.time_since_liftoff_s, altitude_m, m.launch_frame, gm,
                                                              s.C_eci_to_cmd_body);
  }
}

void descent_command(const MissionModels& m, const MissionMode& mode, const Eigen::Matrix3d& C_eci_to_ned,
                     MissionSignals& s) {
  s.descent_inputs = descent_inputs(m, s);
  s.descent_command = m.descent_guidance.command(s.descent_inputs, mode.bank_side);
  const DescentGuidanceCommand& cmd = s.descent_command;
  s.alpha_cmd_rad = cmd.alpha_rad;
  s.bank_cmd_rad = cmd.bank_rad;
  s.C_eci_to_cmd_body = cmd.C_ned_to_body * C_eci_to_ned;
}

void booster_derivatives(const MissionModels& m, const MissionMode& mode, const MissionSignals& s,
                         std::span<double> ydot) {
  m.booster_position_eci.vec<3>(ydot) = s.booster_v_eci;
  if (stack_attached(mode.phase)) {
    m.booster_velocity_eci.vec<3>(ydot) = m.translation.velocity_eci.vec<3>(ydot);
  } else if (mode.booster_impacted) {
    m.booster_position_eci.vec<3>(ydot).setZero();
  } else {
    m.booster_velocity_eci.vec<3>(ydot) = booster_acceleration_eci(m.environment, m.mission.booster,
                                                                   mode.booster_mass_kg, s);
  }
}

PadState pad_state(const MissionModels& m) {
  const InitialConditions& ic = m.config.initial;
  PadState pad;
  pad.r_eci = m.launch_frame.origin_eci();
  const Eigen::Matrix3d C_eci_to_ned = Ellipsoid::C_ecef_to_ned(ic.latitude_rad, ic.longitude_rad);
  pad.v_eci = C_eci_to_ned.transpose() * ic.velocity_ned_m_s + m.environment.omega_earth_eci().cross(pad.r_eci);
  return pad;
}

void initial_translational_state(const MissionModels& m, const PadState& pad, std::span<double> y) {
  m.translation.position_eci.vec<3>(y) = pad.r_eci;
  m.translation.velocity_eci.vec<3>(y) = pad.v_eci;
  m.translation.mass.scalar(y) = m.stack_mass.evaluate(0.0, 0.0).mass_kg;
  m.heating.initial_state(y);
  m.booster_position_eci.vec<3>(y) = pad.r_eci;
  m.booster_velocity_eci.vec<3>(y) = pad.v_eci;
}

std::string MissionSystemBase::diagnose(double t, std::span<const double> y) const {
  std::string bad = models_->layout.first_non_finite(y);
  if (!bad.empty()) return "state block " + bad;
  MissionSignals s;
  if (evaluate_signals(t, y, s) != RhsStatus::kOk) return "position_eci is within 1 km of the Earth's centre";
  const bool rotational = models_->rotational.has_value();
  const FlightSignals& f = s.flight;
  if (!f.F_aero_body.allFinite()) return "signal aero_force is not finite";
  if (rotational && !f.M_aero_cm_body.allFinite()) return "signal aero_moment is not finite";
  if (!s.motor.F_body_N.allFinite()) return "signal thrust is not finite";
  if (rotational && !s.autopilot.moment_demand_body_N_m.allFinite()) {
    return "signal autopilot moment demand is not finite";
  }
  if (!f.a_grav_eci.allFinite()) return "signal gravity is not finite";
  return {};
}

}  // namespace rlvsim
