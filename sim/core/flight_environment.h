#pragma once
// FlightEnvironment: the Earth, gravity, atmosphere and wind of a run, and the
// evaluation of everything that depends only on the rigid-body state and
// time (steps 2-5 and 7 of SixDofSystem's documented order):
//   Earth rotation angle Omega_E t (eq. 14) -> C_eci_to_ecef; r_ecef;
//   geodetic latitude, longitude, altitude (eq. 12-13, exact inverse);
//   v_rel_eci = v_eci - Omega_E x r_eci; v_ned; Euler angles w.r.t. NED;
//   atmosphere(h); wind_ned(h); v_air_body (section 3.4); air data;
//   gravitation a_grav_eci (eq. 15).
// Shared by the 6-DOF system of the NESC cases and the WBRV mission, so the
// verified path is the mission's path. Const and pure.

#include <memory>

#include "model/atmosphere.h"
#include "model/ellipsoid.h"
#include "model/gravity.h"
#include "model/wind.h"
#include "sim/core/flight_signals.h"
#include "sim/config/sim_config.h"

namespace rlvsim {

class FlightEnvironment {
 public:
  /// Builds the models from the config's earth, gravity, atmosphere and wind
  /// sections (data files are read here).
  explicit FlightEnvironment(const SimConfig& config);

  /// Fills the frame, position, Earth-relative velocity, atmosphere, wind,
  /// air-data and gravity fields of s from its state fields (t, r_eci,
  /// v_eci, q_eci_to_body, omega_body). Returns false if the position is
  /// within 1 km of the Earth's centre (no geodetic solution). With
  /// EulerAngles::kSkip euler_ned is left as it was (only the output reads it).
  bool evaluate(FlightSignals& s, EulerAngles angles = EulerAngles::kCompute) const;

  /// Sets the attitude of s (q_eci_to_body and the frames, Euler angles,
  /// air-relative velocity and air data that depend on it) after evaluate():
  /// for the point mass, whose attitude is a function of the position and
  /// velocity (the guidance), not a state.
  void apply_attitude(FlightSignals& s, const Eigen::Matrix3d& C_eci_to_body) const;

  /// NaN injection for reliability tests (config "fault"), applied by
  /// evaluate() from fault.time_s on.
  void set_fault(std::optional<FaultConfig> fault) { fault_ = std::move(fault); }

  const Ellipsoid& ellipsoid() const { return ellipsoid_; }
  const Gravity& gravity() const { return gravity_; }
  const Atmosphere& atmosphere() const { return *atmosphere_; }
  const EarthConstants& earth() const { return earth_; }
  const Eigen::Vector3d& omega_earth_eci() const { return omega_earth_eci_; }

 private:
  EarthConstants earth_;
  Ellipsoid ellipsoid_;
  Gravity gravity_;
  std::shared_ptr<const Atmosphere> atmosphere_;
  WindModel wind_;
  Eigen::Vector3d omega_earth_eci_;
  std::optional<FaultConfig> fault_;
};

}  // namespace rlvsim
