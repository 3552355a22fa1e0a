#include "sim/mission/mission_loads.h"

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
  m.M_cm_body_N_m *= k;
  m.F_thrust_body_N *= k;
  m.M_thrust_cm_body_N_m *= k;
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

StackLoads MissionLoads::stack(AscentAeroMode mode, const AirData& air, const Eigen::Vector3d& cm,
                               const SurfaceCommands& d) const {
  const WingedBodyAeroParameters& wb = winged_body_.parameters();
  const double qbar = air.dynamic_pressure_Pa;
  // Roll moment of the differential outer elevons on the stack (eq. 22 RM).
  SurfaceDeflections roll_only;
  roll_only.outer_left_elevon_rad = d.outer_elevon_left_rad;
  roll_only.outer_right_elevon_rad = d.outer_elevon_right_rad;
  // (Exactly zero with both outer elevons at zero: the table look-ups are
  // skipped.) The two build-ups share one condition: the sideslip, speed-brake
  // and rudder look-ups are the same in both.
  double dCl = 0.0;
  if (!(d.outer_elevon_left_rad == 0.0 && d.outer_elevon_right_rad == 0.0)) {
    WingedBodyAero::Condition at(air.mach, air.alpha_rad);
    const double Cl_rolled = winged_body_.lateral(at, air.beta_rad, roll_only).Cl;
    dCl = Cl_rolled - winged_body_.lateral(at, air.beta_rad, SurfaceDeflections{}).Cl;
  }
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
    out.fins.M_cm_body_N_m += Nk * Eigen::Vector3d(-fins.radius_m, lever * std::cos(phi), lever * std::sin(phi));
  }
  out.total.F_body_N += out.fins.F_body_N;
  out.total.M_cm_body_N_m += out.fins.M_cm_body_N_m;
  return out;
}

AeroLoads MissionLoads::winged_body(const AirData& air, const Eigen::Vector3d& omega_air_body,
                                    const SurfaceCommands& d, const Eigen::Vector3d& cm) const {
  return winged_body_.evaluate(air, omega_air_body, aero_deflections(d), cm).loads;
}

AeroLoads MissionLoads::winged_body_symmetric(const AirData& air, const SurfaceCommands& d,
                                              const Eigen::Vector3d& cm) const {
  const WingedBodyAeroParameters& wb = winged_body_.parameters();
  const WingedBodyLongitudinal c = winged_body_.longitudinal(air.mach, air.alpha_rad, aero_deflections(d));
  const double qS = air.dynamic_pressure_Pa * wb.reference_area_m2;
  AeroLoads out;
  // Eq. 23 with CS = 0, then the moment about the MRC transferred to the CM.
  out.F_body_N = qS * (C_body_to_stability(air.alpha_rad).transpose() * Eigen::Vector3d(-c.CD, 0.0, -c.CL));
  out.M_cm_body_N_m = Eigen::Vector3d(0.0, qS * wb.reference_chord_m * c.Cm, 0.0) +
                     (wb.mrc_body_m - cm).cross(out.F_body_N);
  return out;
}

WingedBodyFlightLoads MissionLoads::winged_body_flight(const AirData& air, const Eigen::Vector3d& omega_air_body,
                                                      const SurfaceCommands& d, const Eigen::Vector3d& cm) const {
  WingedBodyAero::Condition at(air.mach, air.alpha_rad);
  WingedBodyFlightLoads out;
  out.loads = winged_body_.evaluate(at, air, omega_air_body, aero_deflections(d), cm).loads;
  out.loads_at_zero_deflections = winged_body_.evaluate(at, air, omega_air_body, SurfaceDeflections{}, cm).loads;
  winged_body_effectiveness(at, air, cm, false, out.effectiveness);
  return out;
}

ControlEffectiveness MissionLoads::effectiveness(bool stacked, const AirData& air, const Eigen::Vector3d& cm,
                                                 double thrust_N, double nozzle_arm_x_m) const {
  ControlEffectiveness E;
  WingedBodyAero::Condition at(air.mach, air.alpha_rad);
  winged_body_effectiveness(at, air, cm, stacked, E);
  if (stacked) {
    const double qbar = air.dynamic_pressure_Pa;
    const double N_delta = qbar * mission_.fins.area_m2 * mission_.fins.normal_force_slope_per_rad;
    const double lever = mission_.fins.station_m - cm.x();
    E.fin_pitch = 2.0 * lever * N_delta;
    E.fin_yaw = 2.0 * lever * N_delta;
    E.sitvc_pitch = -thrust_N * nozzle_arm_x_m;
    E.sitvc_yaw = E.sitvc_pitch;
  }
  return E;
}

void MissionLoads::winged_body_effectiveness(WingedBodyAero::Condition& at, const AirData& air,
                                             const Eigen::Vector3d& cm, bool stacked, ControlEffectiveness& E) const {
  const WingedBodyAeroParameters& wb = winged_body_.parameters();
  const double qS = air.dynamic_pressure_Pa * wb.reference_area_m2;
  // Surface effectiveness: derivatives of the aero build-up at zero
  // deflections, from the tables' slopes (model/winged_body_aero.h).
  const SurfaceEffectiveness s = winged_body_.surface_effectiveness(at);
  // Outer elevons differentially (left +x, right -x): da = w_outer x.
  E.outer_elevon_roll = qS * wb.reference_span_m * wb.aileron_weight_outer * s.dCl_d_aileron_per_rad;
  if (!stacked) {
    const PitchControlDerivatives pc = winged_body_.pitch_control_slopes(at, SurfaceDeflections{}, cm);
    E.body_flap_pitch = qS * wb.reference_chord_m * pc.dCm_d_body_flap_per_rad;
    // pc.dCm_d_elevon is for all four elevons together: half for each pair.
    E.inner_elevon_pitch = 0.5 * qS * wb.reference_chord_m * pc.dCm_d_elevon_per_rad;
    E.outer_elevon_pitch = E.inner_elevon_pitch;
    // Flare x of each rudder opens the speed brake by a total of 2 x.
    E.speed_brake_pitch = qS * wb.reference_chord_m * 2.0 * s.dCm_d_speed_brake_per_rad;
    // Both rudders trailing edge right by x (+) = aero trailing edge left -x: dr = -2 k_r x.
    E.rudder_yaw = qS * wb.reference_span_m * -2.0 * wb.rudder_share * s.dCn_d_rudder_per_rad;
  }
}

}  // namespace rlvsim
