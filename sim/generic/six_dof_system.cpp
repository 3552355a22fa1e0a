#include "sim/generic/six_dof_system.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "sim/core/core_signals.h"


namespace rlvsim {

SixDofSystem::SixDofSystem(const SimConfig& config)
    : config_(config),
      environment_(config),
      omega_earth_eci_(0.0, 0.0, config.earth.rotation_rate_rad_s) {
  rigid_ = add_rigid_body_blocks(layout_, config);

  const VehicleConfig& v = config.vehicle;
  inertia_.inertia_kg_m2 = inertia_tensor(v.Ixx, v.Iyy, v.Izz, v.Ixy, v.Ixz, v.Iyz);
  inertia_.inverse_inertia_1_kg_m2 = inertia_.inertia_kg_m2.inverse();
  if (v.aero_model == VehicleConfig::AeroModel::kConstant) {
    ConstantAeroParameters p;
    const ConstantAeroConfig& a = v.aero;
    p.reference_area_m2 = a.reference_area_m2;
    p.reference_span_m = a.reference_span_m;
    p.reference_chord_m = a.reference_chord_m;
    p.CD = a.CD; p.CL = a.CL; p.CY = a.CY;
    p.Cl = a.Cl; p.Cm = a.Cm; p.Cn = a.Cn;
    p.Clp = a.Clp; p.Clr = a.Clr; p.Cmq = a.Cmq; p.Cnp = a.Cnp; p.Cnr = a.Cnr;
    p.mrc_body_m = a.mrc_body_m;
    aero_.emplace(p);
  } else if (v.aero_model == VehicleConfig::AeroModel::kTabulated) {
    tabulated_aero_.emplace(v.tabulated_aero.parameters);
  }
  events_ = {EventSpec{"ground_impact", EventDirection::kFalling},
             EventSpec{"apogee", EventDirection::kFalling}};
  if (v.staged_propulsion) {
    propulsion_.emplace(v.staged_propulsion->parameters);
    inertia_rate_moment_factor_ = v.staged_propulsion->inertia_rate_moment_factor;
    stage_ = 0;
    firing_ = true;  // stage 0 ignites at t = 0
    for (std::size_t k = 0; k < propulsion_->stages(); ++k) {
      events_.push_back(EventSpec{"burnout_" + propulsion_->name(k), EventDirection::kFalling});
    }
    for (std::size_t k = 1; k < propulsion_->stages(); ++k) {
      events_.push_back(EventSpec{"staging_" + propulsion_->name(k), EventDirection::kRising});
    }
  }
}

bool SixDofSystem::event_enabled(std::size_t i) const {
  if (i == kGroundImpact) return config_.stop.ground_altitude_m.has_value();
  if (i == kApogee) return true;
  for (std::size_t k = 0; k < stage_count(); ++k) {
    if (i == burnout_event(k)) return stage_ == k && firing_;
    if (k >= 1 && i == staging_event(k)) return stage_ == k - 1 && !firing_;
  }
  return false;
}

std::string SixDofSystem::phase_name() const {
  if (!propulsion_) return "flight";
  return propulsion_->name(stage_) + (firing_ ? " burning" : " coasting");
}

RhsStatus SixDofSystem::evaluate(double t, std::span<const double> y, FlightSignals& s,
                                 std::span<double> ydot) const {
  // 1. State.
  const Quaternion q_raw = read_rigid_body_state(rigid_, t, y, s);

  // 2.-5. and 7.: frames, geodetic position, Earth-relative velocity,
  // atmosphere, wind, air data and gravitation (sim/core/flight_environment.h).
  if (!environment_.evaluate(s)) return RhsStatus::kFatal;
  const bool fault_active = config_.fault && t >= config_.fault->time_s;

  // Mass properties: fixed, or the bottom stage's at the integrated mass.
  Eigen::Vector3d cm_body_m = config_.vehicle.cm_body_m;
  Eigen::Vector3d mrc_body_m = config_.vehicle.tabulated_aero.mrc_body_m;
  RigidBodyInertia inertia = inertia_;
  Eigen::Vector3d F_thrust_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d M_variable_mass_body = Eigen::Vector3d::Zero();
  double mass_rate_kg_s = 0.0;
  if (propulsion_) {
    const MassPropertiesState mp = propulsion_->mass_properties(stage_, s.mass_kg);
    cm_body_m = mp.cm_body_m;
    inertia = mp.inertia;
    mrc_body_m = propulsion_->mrc_body_m(stage_);
    F_thrust_body = propulsion_->thrust_body_N(stage_, firing_);
    mass_rate_kg_s = propulsion_->mass_rate_kg_s(stage_, firing_);
    if (inertia_rate_moment_factor_ != 0.0 && firing_) {
      const MassPropertiesRates rates = propulsion_->mass_properties_rates(stage_, s.mass_kg, firing_);
      M_variable_mass_body = -inertia_rate_moment_factor_ * (rates.inertia_rate_kg_m2_s * s.omega_body);
    }
  }

  // 6. Aerodynamic loads about the CM; thrust (through the CM).
  if (aero_) {
    const AeroLoads loads = aero_->loads(s.air, s.omega_body, cm_body_m);
    s.F_aero_body = loads.F_body_N;
    s.M_aero_cm_body = loads.M_cm_body_N_m;
  } else if (tabulated_aero_) {
    const AeroLoads loads = tabulated_aero_->loads(s.air, mrc_body_m, cm_body_m);
    s.F_aero_body = loads.F_body_N;
    s.M_aero_cm_body = loads.M_cm_body_N_m;
  } else {
    s.F_aero_body.setZero();
    s.M_aero_cm_body.setZero();
  }
  if (fault_active && config_.fault->signal == FaultSignal::kAeroForce) {
    s.F_aero_body.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  s.F_total_body = s.F_aero_body + F_thrust_body;
  s.M_total_cm_body = s.M_aero_cm_body + M_variable_mass_body;
  s.specific_force_body = s.F_total_body / s.mass_kg;

  if (ydot.empty()) return RhsStatus::kOk;

  // 8. Derivatives: eq. 8 (translation in ECI), eq. 11, eq. 27.
  rigid_.position_eci.vec<3>(ydot) = s.v_eci;
  rigid_.velocity_eci.vec<3>(ydot) = s.C_eci_to_body.transpose() * s.specific_force_body + s.a_grav_eci;
  rigid_.q_eci_to_body.vec<4>(ydot) = attitude_rate(q_raw, s.omega_body, config_.quaternion_norm_gain_1_s);
  rigid_.omega_body.vec<3>(ydot) = angular_acceleration_body(inertia, s.omega_body, s.M_total_cm_body);
  rigid_.mass.scalar(ydot) = mass_rate_kg_s;

  return all_finite(ydot) ? RhsStatus::kOk : RhsStatus::kFatal;
}

RhsStatus SixDofSystem::rhs(double t, std::span<const double> y, std::span<double> ydot) const {
  FlightSignals s;
  return evaluate(t, y, s, ydot);
}

void SixDofSystem::event_functions(double t, std::span<const double> y, std::span<double> g) const {
  FlightSignals s;
  evaluate(t, y, s, {});
  // Ground impact: geodetic altitude above the stop altitude.
  g[kGroundImpact] = s.geodetic.altitude_m - config_.stop.ground_altitude_m.value_or(0.0);
  // Apogee: altitude rate dh/dt = -v_down (the NED down axis is the ellipsoid normal).
  g[kApogee] = -s.v_ned.z();
  for (std::size_t k = 0; k < stage_count(); ++k) {
    // Burnout: propellant left in stage k [kg].
    g[burnout_event(k)] = s.mass_kg - propulsion_->burnout_mass_kg(k);
    // Staging: time since the end of the coast after stage k-1's burnout [s].
    if (k >= 1) g[staging_event(k)] = t - (burnout_time_s_ + propulsion_->ignition_delay_s(k));
  }
}

EventAction SixDofSystem::handle_event(std::size_t i, double t, std::span<double> y) {
  if (i == kGroundImpact) return EventAction::kStop;
  for (std::size_t k = 0; k < stage_count(); ++k) {
    if (i == burnout_event(k)) {
      firing_ = false;
      burnout_time_s_ = t;
      rigid_.mass.scalar(y) = propulsion_->burnout_mass_kg(k);  // exactly empty
      return EventAction::kResetState;
    }
    if (k >= 1 && i == staging_event(k)) {
      stage_ = k;
      firing_ = true;
      rigid_.mass.scalar(y) = propulsion_->ignition_mass_kg(k);  // stage k-1 dropped
      return EventAction::kResetState;
    }
  }
  return EventAction::kContinue;
}

std::string SixDofSystem::diagnose(double t, std::span<const double> y) const {
  std::string bad = layout_.first_non_finite(y);
  if (!bad.empty()) return "state block " + bad;
  FlightSignals s;
  const RhsStatus st = evaluate(t, y, s, {});
  std::ostringstream msg;
  if (st != RhsStatus::kOk) {
    msg << "position_eci is within " << Ellipsoid::kMinimumRadius_m << " m of the Earth's centre";
    return msg.str();
  }
  auto check = [&](const char* name, const auto& value) {
    if (!msg.str().empty()) return;
    if (!value.allFinite()) msg << "signal " << name << " is not finite";
  };
  check("atmosphere", Eigen::Vector3d(s.atmosphere.density_kg_m3, s.atmosphere.pressure_Pa,
                                      s.atmosphere.temperature_K));
  check("wind", s.v_wind_ned);
  check("aero_force", s.F_aero_body);
  check("aero_moment", s.M_aero_cm_body);
  check("gravity", s.a_grav_eci);
  return msg.str();
}

std::vector<double> SixDofSystem::initial_state() const {
  const InitialConditions& ic = config_.initial;
  std::vector<double> y(layout_.size(), 0.0);
  std::span<double> ys(y);
  // At t = 0 the ECI frame coincides with ECEF (section 2.2, eq. 14).
  const Eigen::Vector3d r_ecef = environment_.ellipsoid().ecef_from_geodetic(
      Ellipsoid::Geodetic{ic.latitude_rad, ic.longitude_rad, ic.altitude_m});
  const Eigen::Matrix3d C_eci_to_ned = Ellipsoid::C_ecef_to_ned(ic.latitude_rad, ic.longitude_rad);
  const Eigen::Vector3d r_eci = r_ecef;
  const Eigen::Vector3d v_eci = C_eci_to_ned.transpose() * ic.velocity_ned_m_s + omega_earth_eci_.cross(r_eci);
  const Eigen::Matrix3d C_ned_to_body =
      dcm_from_euler321(ic.euler_ned_rad.x(), ic.euler_ned_rad.y(), ic.euler_ned_rad.z());
  const Eigen::Matrix3d C_eci_to_body = C_ned_to_body * C_eci_to_ned;
  Eigen::Vector3d omega_body = ic.omega_body_rad_s;
  if (ic.omega_relative_to == InitialConditions::OmegaFrame::kEcef) omega_body += C_eci_to_body * omega_earth_eci_;

  rigid_.position_eci.vec<3>(ys) = r_eci;
  rigid_.velocity_eci.vec<3>(ys) = v_eci;
  rigid_.q_eci_to_body.vec<4>(ys) = quaternion_from_dcm(C_eci_to_body);
  rigid_.omega_body.vec<3>(ys) = omega_body;
  rigid_.mass.scalar(ys) = propulsion_ ? propulsion_->ignition_mass_kg(0) : config_.vehicle.mass_kg;
  return y;
}

std::vector<SignalSpec> SixDofSystem::signal_specs() const { return specs_of(core_signal_defs()); }

void SixDofSystem::signal_row(double t, std::span<const double> y, std::span<double> row) const {
  FlightSignals s;
  evaluate(t, y, s, {});
  fill_row(core_signal_defs(), s, row.data());
}

}  // namespace rlvsim
