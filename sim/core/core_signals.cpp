#include "sim/core/core_signals.h"

namespace rlvsim {

const std::vector<SignalDef<FlightSignals>>& core_signal_defs() {
  static const std::vector<SignalDef<FlightSignals>> defs = {
      {{"time", "s", 1, "time since the launch epoch"}, [](const FlightSignals& s, double* o) { o[0] = s.t; }, true},
      {{"position_eci", "m", 3, "position, ECI frame frozen at the launch epoch"},
       [](const FlightSignals& s, double* o) { put(s.r_eci, o); }, true},
      {{"velocity_eci", "m/s", 3, "inertial velocity, ECI axes"},
       [](const FlightSignals& s, double* o) { put(s.v_eci, o); }, true},
      {{"q_eci_to_body", "1", 4, "attitude quaternion of the body w.r.t. ECI, scalar first"},
       [](const FlightSignals& s, double* o) { put(s.q_eci_to_body, o); }, true},
      {{"omega_body", "rad/s", 3, "body rate w.r.t. ECI, body axes"},
       [](const FlightSignals& s, double* o) { put(s.omega_body, o); }, true},
      {{"altitude", "m", 1, "geodetic altitude above the ellipsoid"},
       [](const FlightSignals& s, double* o) { o[0] = s.geodetic.altitude_m; }, true},
      {{"latitude", "rad", 1, "geodetic latitude"},
       [](const FlightSignals& s, double* o) { o[0] = s.geodetic.latitude_rad; }, true},
      {{"longitude", "rad", 1, "longitude east of Greenwich"},
       [](const FlightSignals& s, double* o) { o[0] = s.geodetic.longitude_rad; }, true},
      {{"velocity_ned", "m/s", 3, "Earth-relative velocity, north-east-down axes"},
       [](const FlightSignals& s, double* o) { put(s.v_ned, o); }, true},
      {{"euler_ned", "rad", 3, "roll, pitch, yaw (3-2-1) of the body w.r.t. local NED"},
       [](const FlightSignals& s, double* o) { put(s.euler_ned, o); }, true},
      {{"mach", "1", 1, "Mach number"}, [](const FlightSignals& s, double* o) { o[0] = s.air.mach; }, true},
      {{"dynamic_pressure", "Pa", 1, "dynamic pressure"},
       [](const FlightSignals& s, double* o) { o[0] = s.air.dynamic_pressure_Pa; }, true},
      {{"alpha", "rad", 1, "angle of attack"}, [](const FlightSignals& s, double* o) { o[0] = s.air.alpha_rad; }, true},
      {{"beta", "rad", 1, "sideslip angle"}, [](const FlightSignals& s, double* o) { o[0] = s.air.beta_rad; }, true},
      {{"mass", "kg", 1, "vehicle mass"}, [](const FlightSignals& s, double* o) { o[0] = s.mass_kg; }, true},
      {{"position_ecef", "m", 3, "position, Earth-centred Earth-fixed"},
       [](const FlightSignals& s, double* o) { put(s.r_ecef, o); }, true},
      {{"airspeed", "m/s", 1, "true airspeed"},
       [](const FlightSignals& s, double* o) { o[0] = s.air.airspeed_m_s; }, true},
      {{"speed_of_sound", "m/s", 1, "ambient speed of sound"},
       [](const FlightSignals& s, double* o) { o[0] = s.atmosphere.speed_of_sound_m_s; }, true},
      {{"air_density", "kg/m^3", 1, "ambient density"},
       [](const FlightSignals& s, double* o) { o[0] = s.atmosphere.density_kg_m3; }, true},
      {{"air_pressure", "Pa", 1, "ambient static pressure"},
       [](const FlightSignals& s, double* o) { o[0] = s.atmosphere.pressure_Pa; }, true},
      {{"air_temperature", "K", 1, "ambient kinetic temperature"},
       [](const FlightSignals& s, double* o) { o[0] = s.atmosphere.temperature_K; }, true},
      {{"gravity_magnitude", "m/s^2", 1, "magnitude of the gravitation (no centrifugal term)"},
       [](const FlightSignals& s, double* o) { o[0] = s.a_grav_eci.norm(); }, true},
      {{"wind_ned", "m/s", 3, "wind velocity w.r.t. the Earth, NED axes"},
       [](const FlightSignals& s, double* o) { put(s.v_wind_ned, o); }, true},
      {{"aero_force_body", "N", 3, "aerodynamic force, body axes"},
       [](const FlightSignals& s, double* o) { put(s.F_aero_body, o); }},
      {{"aero_moment_body", "N m", 3, "aerodynamic moment about the CM, body axes"},
       [](const FlightSignals& s, double* o) { put(s.M_aero_cm_body, o); }},
  };
  return defs;
}

}  // namespace rlvsim
