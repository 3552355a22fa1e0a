#pragma once
// The core output signals of every run, read from FlightSignals (SI units,
// radians). Written under /trajectory with a units attribute each:
//   time [s]; position_eci [m] (N x 3); velocity_eci [m/s]; q_eci_to_body (N x 4);
//   omega_body [rad/s] (w.r.t. ECI, body axes); altitude [m] (geodetic);
//   latitude [rad] (geodetic); longitude [rad]; velocity_ned [m/s] (Earth-relative);
//   euler_ned [rad] (roll, pitch, yaw 3-2-1 w.r.t. NED); mach; dynamic_pressure [Pa];
//   alpha [rad]; beta [rad]; mass [kg]; position_ecef [m]; airspeed [m/s];
//   speed_of_sound [m/s]; air_density [kg/m^3]; air_pressure [Pa];
//   air_temperature [K]; gravity_magnitude [m/s^2]; wind_ned [m/s];
//   aero_force_body [N]; aero_moment_body [N m] (about the CM).

#include <functional>
#include <vector>

#include "io/signal_spec.h"
#include "sim/core/flight_signals.h"

namespace rlvsim {

/// One output signal: its spec and how to read it from a signals struct S.
/// kinematic: the signal depends on the state, the discrete mode and the
/// environment (frames, geodetic position, atmosphere, wind, air data) alone,
/// not on a load, guidance or control law, so a system can evaluate it
/// without its force models (RecordableSystem::kinematic_signal_row()).
template <typename S>
struct SignalDef {
  SignalSpec spec;
  std::function<void(const S&, double*)> read;
  bool kinematic = false;
};

/// Which of defs are kinematic, in row order.
template <typename S>
std::vector<bool> kinematic_flags(const std::vector<SignalDef<S>>& defs) {
  std::vector<bool> flags;
  for (const auto& d : defs) flags.push_back(d.kinematic);
  return flags;
}

/// The core signals, in row order.
const std::vector<SignalDef<FlightSignals>>& core_signal_defs();

/// Specs of a list of definitions.
template <typename S>
std::vector<SignalSpec> specs_of(const std::vector<SignalDef<S>>& defs) {
  std::vector<SignalSpec> specs;
  for (const auto& d : defs) specs.push_back(d.spec);
  return specs;
}

/// Writes the signals of s into row, in order.
template <typename S>
void fill_row(const std::vector<SignalDef<S>>& defs, const S& s, double* row) {
  for (const auto& d : defs) {
    d.read(s, row);
    row += d.spec.columns;
  }
}

/// Copies the components of an Eigen vector.
template <typename Vec>
void put(const Vec& v, double* out) {
  for (Eigen::Index i = 0; i < v.size(); ++i) out[i] = v[i];
}

}  // namespace rlvsim
