#include "sim/mission_loads.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rlvsim {

MissionLoads::MissionLoads(const MissionConfig& mission, const AscentAero& small_alpha, const LiftoffNodalAero& liftoff,
                           const WingedBodyAero& winged_body)
    : mission_(mission), small_alpha_(small_alpha), liftoff_(liftoff), winged_body_(winged_body) {}

void MissionLoads::apply_ignition_rise(SolidMotorOutput& m, double t, double rise_time_s) {
  double x = std::clamp(t / rise_time_s, 0.0, 1.0);
  const double k = x * x * (3.0 - 2.0 * x);
  m.F_body_N *= k;
  m.M_cm_body_Nm *= k;
  m.F_thrust_body_N *= k;
  m.M_thrust_cm_body_Nm *= k;
  m.thrust_N *= k;
  m.mdot_kg_s *= k;
}

SurfaceDeflections MissionLoads::aero_deflections(const SurfaceCommands& d) {
  SurfaceDeflections a;
  a.inner_left_elevon_rad = d.inner_elevon_left_rad;
  a.inner_right_elevon_rad = d.inner_elevon_right_rad;
  a.outer_left_elevon_rad = d.outer_elevon_left_rad;
  a.outer_right_elevon_rad = d.outer_elevon_right_rad;
  a.body_flap_rad = d.body_flap_rad;
  const double rudder_yaw = 0.5 * (d.rudder_left_rad + d.rudder_right_rad);
  a.left_rudder_rad = -rudder_yaw;  // aero tables: trailing edge left positive
  a.right_rudder_rad = -rudder_yaw;
  a.speed_brake_rad = std::max(0.0, 2.0 * speed_brake_flare_rad(d));
  return a;
}

WingedBodyAeroCoefficients MissionLoads::coefficients(const AirData& air, const SurfaceDeflections& d) const {
  return winged_body_.coefficients(air, Eigen::Vector3d::Zero(), d);
}

StackLoads MissionLoads::stack(AscentAeroMode mode, const AirData& air, const Eigen::Vector3d& cm,
                               const SurfaceCommands& d) const {
  const WingedBodyAeroParameters& wb = winged_body_.parameters();
  const double qbar = air.dynamic_pressure_Pa;
  // Roll moment of the differential outer elevons on the stack (eq. 22 RM).
  SurfaceDeflections roll_only;
  roll_only.outer_left_elevon_rad = d.outer_elevon_left_rad;
  roll_only.outer_right_elevon_rad = d.outer_elevon_right_rad;
  // (Exactly zero with both outer elevons at zero: the table look-ups are skipped.)
  const double dCl = (d.outer_elevon_left_rad == 0.0 && d.outer_elevon_right_rad == 0.0)
                         ? 0.0
                         : coefficients(air, roll_only).Cl - coefficients(air, SurfaceDeflections{}).Cl;
  const double RM = qbar * wb.reference_area_m2 * wb.reference_span_m * dCl;
  StackLoads out;
  out.total = ascent_aero_loads(mode, liftoff_, small_alpha_, air, cm, RM);
  // Fin-tip control forces (control_allocation.h: fin k at roll angle phi_k).
  const FinParameters& fins = mission_.fins;
  const double N_delta = qbar * fins.area_m2 * fins.normal_force_slope_per_rad;
  const double lever = fins.station_m - cm.x();
  const bool cross = mission_.gnc.control_allocation.fin_layout == FinLayout::kCross;
  for (int k = 0; k < 4; ++k) {
    const double phi = (cross ? std::numbers::pi / 4 : 0.0) + k * std::numbers::pi / 2;
    const double Nk = N_delta * d.fin_rad[k];
    out.fins.F_body_N += Nk * Eigen::Vector3d(0.0, std::sin(phi), -std::cos(phi));
    out.fins.M_cm_body_Nm += Nk * Eigen::Vector3d(-fins.radius_m, lever * std::cos(phi), lever * std::sin(phi));
  }
  out.total.F_body_N += out.fins.F_body_N;
  out.total.M_cm_body_Nm += out.fins.M_cm_body_Nm;
  return out;
}

AeroLoads MissionLoads::winged_body(const AirData& air, const Eigen::Vector3d& omega_air_body,
                                    const SurfaceCommands& d, const Eigen::Vector3d& cm) const {
  return winged_body_.evaluate(air, omega_air_body, aero_deflections(d), cm).loads;
}

ControlEffectiveness MissionLoads::effectiveness(bool stacked, const AirData& air, const Eigen::Vector3d& cm,
                                                 double thrust_N, double nozzle_arm_x_m) const {
  const WingedBodyAeroParameters& wb = winged_body_.parameters();
  const double qbar = air.dynamic_pressure_Pa;
  const double qS = qbar * wb.reference_area_m2;
  const auto coeff = [&](const SurfaceDeflections& d) { return coefficients(air, d); };
  ControlEffectiveness E;
  // Surface effectiveness by central differences of the aero tables.
  constexpr double h = 1e-3;  // [rad] difference step: well inside every table cell (1-5 deg)
  {
    SurfaceDeflections p, m;
    p.outer_left_elevon_rad = h;
    p.outer_right_elevon_rad = -h;
    m.outer_left_elevon_rad = -h;
    m.outer_right_elevon_rad = h;
    E.outer_elevon_roll = qS * wb.reference_span_m * (coeff(p).Cl - coeff(m).Cl) / (2 * h);
  }
  if (stacked) {
    const double N_delta = qbar * mission_.fins.area_m2 * mission_.fins.normal_force_slope_per_rad;
    const double lever = mission_.fins.station_m - cm.x();
    E.fin_pitch = 2.0 * lever * N_delta;
    E.fin_yaw = 2.0 * lever * N_delta;
    E.sitvc_pitch = -thrust_N * nozzle_arm_x_m;
    E.sitvc_yaw = E.sitvc_pitch;
  } else {
    const PitchControlDerivatives pc = winged_body_.pitch_control(air.mach, air.alpha_rad, SurfaceDeflections{}, cm);
    E.body_flap_pitch = qS * wb.reference_chord_m * pc.dCm_d_body_flap_per_rad;
    // pc.dCm_d_elevon is for all four elevons together: half for each pair.
    E.inner_elevon_pitch = 0.5 * qS * wb.reference_chord_m * pc.dCm_d_elevon_per_rad;
    E.outer_elevon_pitch = E.inner_elevon_pitch;
    SurfaceDeflections p, m;
    p.speed_brake_rad = 2 * h;  // total flare 2 x flare
    m.speed_brake_rad = 0.0;
    E.speed_brake_pitch = qS * wb.reference_chord_m * (coeff(p).Cm - coeff(m).Cm) / h;
    SurfaceDeflections rp, rm;  // both rudders trailing edge right (+) = aero trailing edge left (-)
    rp.left_rudder_rad = rp.right_rudder_rad = -h;
    rm.left_rudder_rad = rm.right_rudder_rad = h;
    E.rudder_yaw = qS * wb.reference_span_m * (coeff(rp).Cn - coeff(rm).Cn) / (2 * h);
  }
  return E;
}

}  // namespace rlvsim
