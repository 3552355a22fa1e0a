#include "sim/mission/mission_signals.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "model/trajectory_geometry.h"

namespace rlvsim {

namespace {
constexpr double kStandardGravity = 9.80665;  // [m/s^2] g0 (3rd CGPM), for load factors
}  // namespace

void ActuatorValues::assign(std::size_t n, double v) {
  if (n > kCapacity) {
    throw std::length_error("ActuatorValues: " + std::to_string(n) + " actuators, at most " +
                            std::to_string(kCapacity));
  }
  std::fill(values_.begin(), values_.begin() + n, v);
  size_ = n;
}

Eigen::Vector3d booster_acceleration_eci(const FlightEnvironment& environment, const BoosterBodyParameters& booster,
                                         double booster_mass_kg, const MissionSignals& s) {
  const Eigen::Vector3d v_rel = s.booster_v_eci - environment.omega_earth_eci().cross(s.booster_r_eci);
  const double rho = environment.atmosphere().at(std::max(s.booster_altitude_m, 0.0)).density_kg_m3;
  const Eigen::Vector3d drag = -0.5 * rho * v_rel.norm() * v_rel * booster.drag_coefficient * booster.reference_area_m2;
  return environment.gravity().acceleration_eci(s.booster_r_eci) + drag / std::max(booster_mass_kg, 1.0);
}

void MissionOutputSignals::locate_booster(MissionSignals& s) const {
  const Eigen::Vector3d rb_ecef = s.flight.C_eci_to_ecef * s.booster_r_eci;
  if (rb_ecef.norm() > Ellipsoid::kMinimumRadius_m) {
    s.booster_geodetic = environment_.ellipsoid().geodetic_from_ecef(rb_ecef);
    s.booster_altitude_m = s.booster_geodetic.altitude_m;
  }
}

void MissionOutputSignals::derive(std::span<const double> y, MissionSignals& s) const {
  const FlightSignals& f = s.flight;
  s.heat_load_J_m2 = heating_.heat_load_J_m2(y);
  const double alpha_total = std::atan2(std::hypot(f.v_air_body.y(), f.v_air_body.z()), f.v_air_body.x());
  s.q_alpha_Pa_rad = f.air.dynamic_pressure_Pa * alpha_total;
  const GroundRange gr = track_.range(f.geodetic.latitude_rad, f.geodetic.longitude_rad);
  s.downrange_m = gr.downrange_m;
  s.crossrange_m = gr.crossrange_m;
  s.flight_path_angle_rad = flight_path_angle(f.v_ned);
  s.bank_angle_rad = bank_angle(f.C_ned_to_body, f.air.alpha_rad, f.air.beta_rad);
  if (stack_attached(s.phase)) locate_booster(s);  // evaluate() locates it once it flies alone
  s.booster_downrange_m = track_.range(s.booster_geodetic.latitude_rad, s.booster_geodetic.longitude_rad).downrange_m;
}

/// The mission's output signals: the core set, then the mission's, then two
/// per actuator (built per system: the actuator set comes from the config).
std::vector<SignalDef<MissionSignals>> mission_signal_defs(const std::vector<std::string>& actuator_names,
                                                         bool rotational) {
  {
    std::vector<SignalDef<MissionSignals>> d;
    for (const auto& c : core_signal_defs()) {
      if (!rotational && (c.spec.name == "omega_body" || c.spec.name == "aero_moment_body")) continue;
      d.push_back({c.spec, [read = c.read](const MissionSignals& s, double* o) { read(s.flight, o); }, c.kinematic});
    }
    using S = MissionSignals;
    // kinematic (core_signals.h SignalDef): MissionSystem::Evaluation::kKinematics fills it.
    constexpr bool kKinematic = true;
    const auto add = [&](SignalSpec spec, std::function<void(const S&, double*)> f, bool kinematic = false) {
      d.push_back({spec, f, kinematic});
    };
    add({"phase", "1", 1, "mission phase index (sim/mission/mission_phases.h MissionPhase)"},
        [](const S& s, double* o) { o[0] = static_cast<double>(s.phase); }, kKinematic);
    // A scalar of MissionSignals.
    const auto add_scalar = [&](SignalSpec spec, double S::*member) {
      add(spec, [member](const S& s, double* o) { o[0] = s.*member; }, kKinematic);
    };
    add_scalar({"downrange", "m", 1, "range from the launch point along the launch azimuth"}, &S::downrange_m);
    add_scalar({"crossrange", "m", 1, "range right of the launch azimuth's great circle"}, &S::crossrange_m);
    add_scalar({"flight_path_angle", "rad", 1, "of the Earth-relative velocity"}, &S::flight_path_angle_rad);
    add_scalar({"bank_angle", "rad", 1, "roll of the wind axes about the air-relative velocity"}, &S::bank_angle_rad);
    add_scalar({"q_alpha", "Pa rad", 1, "dynamic pressure times total angle of attack"}, &S::q_alpha_Pa_rad);
    add_scalar({"heat_flux", "W/m^2", 1, "stagnation-point heat flux at the nose cap"}, &S::heat_flux_W_m2);
    add({"g_load_axial", "1", 1, "specific force along body x / g0"},
        [](const S& s, double* o) { o[0] = s.flight.specific_force_body.x() / kStandardGravity; });
    add({"g_load_normal", "1", 1, "specific force along -body z / g0"},
        [](const S& s, double* o) { o[0] = -s.flight.specific_force_body.z() / kStandardGravity; });
    add({"thrust", "N", 1, "thrust F_vac - p A_e"}, [](const S& s, double* o) { o[0] = s.motor.thrust_N; });
    add({"alpha_command", "rad", 1, "descent guidance angle of attack"},
        [](const S& s, double* o) { o[0] = s.alpha_cmd_rad; });
    add({"bank_command", "rad", 1, "descent guidance bank angle"},
        [](const S& s, double* o) { o[0] = s.bank_cmd_rad; });
    if (rotational) {
    add({"omega_body_sensed", "rad/s", 3, "INS gyro output"}, [](const S& s, double* o) { put(s.ins.omega_body, o); });
    add({"euler_ned_sensed", "rad", 3, "INS attitude, roll pitch yaw w.r.t. NED"},
        [](const S& s, double* o) { put(s.ins.euler_ned, o); });
    add({"moment_demand_body", "N m", 3, "autopilot roll, pitch, yaw demand"},
        [](const S& s, double* o) { put(s.autopilot.moment_demand_body_N_m, o); });
    add({"rcs_torque_body", "N m", 3, "RCS torque"}, [](const S& s, double* o) { put(s.M_rcs_body, o); });
    add({"trim_moment_body", "N m", 3, "trim feedforward added to the autopilot demand (winged body)"},
        [](const S& s, double* o) { put(s.trim_moment_body_N_m, o); });
    }
    add({"booster_position_eci", "m", 3, "spent booster (3-DOF after separation)"},
        [](const S& s, double* o) { put(s.booster_r_eci, o); }, kKinematic);
    add({"booster_altitude", "m", 1, "geodetic altitude of the booster"},
        [](const S& s, double* o) { o[0] = s.booster_altitude_m; }, kKinematic);
    add({"booster_latitude", "rad", 1, "geodetic latitude of the booster"},
        [](const S& s, double* o) { o[0] = s.booster_geodetic.latitude_rad; }, kKinematic);
    add({"booster_longitude", "rad", 1, "longitude of the booster"},
        [](const S& s, double* o) { o[0] = s.booster_geodetic.longitude_rad; }, kKinematic);
    add({"booster_downrange", "m", 1, "booster range from the launch point along the launch azimuth"},
        [](const S& s, double* o) { o[0] = s.booster_downrange_m; }, kKinematic);
    add({"heat_load", "J/m^2", 1, "integrated stagnation-point heat load"},
        [](const S& s, double* o) { o[0] = s.heat_load_J_m2; }, kKinematic);
    for (std::size_t k = 0; k < actuator_names.size(); ++k) {
      const std::string& name = actuator_names[k];
      add({"deflection_" + name, "rad", 1, "achieved deflection"},
          [k](const S& s, double* o) { o[0] = s.actuator_position_rad[k]; }, kKinematic);
      add({"command_" + name, "rad", 1, "commanded deflection"},
          [k](const S& s, double* o) { o[0] = s.actuator_command_rad[k]; });
    }
    add({rotational ? "deflection_speed_brake" : "trim_speed_brake", "rad", 1,
         rotational ? "rudder flare as speed brake, (right - left) / 2" : "trim rudder flare as speed brake"},
        [](const S& s, double* o) { o[0] = s.speed_brake_flare_rad; }, kKinematic);
    return d;
  }
}


}  // namespace rlvsim
