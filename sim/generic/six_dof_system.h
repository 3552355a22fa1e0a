#pragma once
// SixDofSystem: a rigid vehicle over the rotating Earth, composed from the
// models of model/ and handed to an integrator as an OdeSystem.
//
// It declares the state layout (the one place for the core blocks:
// position_eci, velocity_eci, q_eci_to_body, omega_body, mass) and evaluates,
// in this fixed order (JSBSim's FGPropagate order, made pure):
//   1. state blocks -> r_eci, v_eci, q_eci_to_body, omega_body, m
//   (2.-5. and 7. are FlightEnvironment::evaluate, shared with the mission)
//   2. Earth rotation angle Omega_E t (eq. 14): C_eci_to_ecef; r_ecef;
//      geodetic latitude, longitude, altitude (eq. 12-13, exact WGS-84 inverse)
//   3. v_rel_eci = v_eci - Omega_E x r_eci; v_ned = C_ecef_to_ned C_eci_to_ecef v_rel_eci
//   4. atmosphere(h), wind_ned(h); v_air_body = C_ned_to_body (v_ned - v_wind_ned) (section 3.4)
//   5. air data (alpha, beta, Mach, q)
//   6. aerodynamic force and moment about the CM
//   7. gravitation a_grav_eci (eq. 15)
//   8. derivatives (eq. 8, 11, 27)
// evaluate() is const and touches nothing but its output arguments.
//
// With /vehicle/staged_propulsion (model/staged_propulsion.h) the mass,
// centre of mass and inertia come from the bottom stage's table at the
// integrated mass, the thrust joins the aerodynamic force in step 6, and
// dm/dt = -mdot while a stage fires. The angular equation then carries the
// optional variable-mass term (k = inertia_rate_moment_factor, default 0):
//   I domega/dt = M_cm - omega x (I omega) - k (dI/dt) omega
// (k = 0: the rigid body of model/rigid_body.h; k = 1: d(I omega)/dt = M_cm;
// validation/nesc/atmos_17/README.md says why case 17 uses 1/2).
// The moment reference centre of /vehicle/aero model "tabulated" is the
// bottom stage's mrc_body_m.
//
// Events (enabled as configured): "ground_impact" (altitude falls through
// stop.ground_altitude_m: stop), "apogee" (altitude rate falls through 0:
// recorded). With staged propulsion, per stage k:
//   "burnout_<name>"  (enabled while stage k fires) g = m - m_burnout,k falls
//                     through 0: the engine stops, m is set to m_burnout,k;
//   "staging_<name>"  (k >= 1; enabled while stage k-1 coasts after burnout)
//                     g = t - (t_burnout,k-1 + ignition_delay_k) rises through
//                     0: stage k-1 is dropped, m is set to m_ignition,k and
//                     stage k ignites.
// The discrete mode (bottom stage, firing or coasting, last burnout time)
// changes only in handle_event(); rhs() reads it and changes nothing.

#include <memory>
#include <optional>

#include "model/atmosphere.h"
#include "model/constant_aero.h"
#include "model/ellipsoid.h"
#include "model/gravity.h"
#include "model/rigid_body.h"
#include "model/staged_propulsion.h"
#include "model/tabulated_rocket_aero.h"
#include "model/state_layout.h"
#include "model/wind.h"
#include "sim/core/flight_environment.h"
#include "sim/core/flight_signals.h"
#include "sim/config/sim_config.h"
#include "sim/core/recordable_system.h"
#include "sim/core/rigid_body_blocks.h"

namespace rlvsim {

class SixDofSystem : public RecordableSystem {
 public:
  /// Builds every model from a validated config (data files are read here:
  /// errors name the file and line, before the run starts).
  explicit SixDofSystem(const SimConfig& config);

  // OdeSystem
  std::size_t size() const override { return layout_.size(); }
  RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override;
  std::vector<double> absolute_tolerances() const override { return layout_.absolute_tolerances(); }
  const std::vector<EventSpec>& events() const override { return events_; }
  bool event_enabled(std::size_t i) const override;
  void event_functions(double t, std::span<const double> y, std::span<double> g) const override;
  EventAction handle_event(std::size_t i, double t, std::span<double> y) override;
  std::string diagnose(double t, std::span<const double> y) const override;
  std::string phase_name() const override;

  /// Evaluates every signal, and the derivatives if ydot is not empty.
  RhsStatus evaluate(double t, std::span<const double> y, FlightSignals& s,
                     std::span<double> ydot) const;

  // RecordableSystem: the core signals of sim/core/core_signals.h.
  std::vector<double> initial_state() const override;
  const StateLayout& layout() const override { return layout_; }
  std::vector<SignalSpec> signal_specs() const override;
  void signal_row(double t, std::span<const double> y, std::span<double> row) const override;
  const Ellipsoid& ellipsoid() const { return environment_.ellipsoid(); }

  // Event indices.
  static constexpr std::size_t kGroundImpact = 0;
  static constexpr std::size_t kApogee = 1;
  /// Index of "burnout_<name>" of stage k (staged propulsion only).
  std::size_t burnout_event(std::size_t k) const { return 2 + k; }
  /// Index of "staging_<name>" of stage k >= 1 (staged propulsion only).
  std::size_t staging_event(std::size_t k) const { return 2 + stage_count() + (k - 1); }
  std::size_t stage_count() const { return propulsion_ ? propulsion_->stages() : 0; }

 private:
  SimConfig config_;
  StateLayout layout_;
  RigidBodyBlocks rigid_;
  FlightEnvironment environment_;
  std::optional<ConstantAero> aero_;
  std::optional<TabulatedRocketAero> tabulated_aero_;
  std::optional<StagedPropulsion> propulsion_;
  double inertia_rate_moment_factor_ = 0.0;  ///< [-] k of the variable-mass term
  RigidBodyInertia inertia_;  ///< without staged propulsion
  // Discrete mode of the staged propulsion (changed only in handle_event).
  std::size_t stage_ = 0;         ///< bottom stage
  bool firing_ = false;           ///< whether it burns
  double burnout_time_s_ = 0.0;   ///< [s] last burnout
  Eigen::Vector3d omega_earth_eci_;
  std::vector<EventSpec> events_;
};

}  // namespace rlvsim
