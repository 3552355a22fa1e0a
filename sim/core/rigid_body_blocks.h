#pragma once
// The rigid-body state blocks every flight system declares first, with their
// default absolute tolerances, and the reading of them into FlightSignals
// (step 1 of the documented evaluation order). Shared by the NESC 6-DOF
// system and the WBRV mission so both declare and read them the same way.

#include <span>

#include "model/state_layout.h"
#include "sim/core/flight_signals.h"
#include "sim/config/sim_config.h"

namespace rlvsim {

// Default absolute tolerances, chosen against the accuracy the NESC
// comparisons need (0.05 ft = 1.5 cm in position, 0.005 ft/s = 1.5 mm/s in
// velocity) with two orders of margin; quaternion components are O(1); rates
// 1e-10 rad/s is 6e-9 deg/s, far below the 0.001 deg/s criterion.
// /solver/absolute_tolerance/<block> overrides them.
inline constexpr double kAbsTolPosition_m = 1e-4;
inline constexpr double kAbsTolVelocity_m_s = 1e-6;
inline constexpr double kAbsTolQuaternion = 1e-10;
inline constexpr double kAbsTolOmega_rad_s = 1e-10;
inline constexpr double kAbsTolMass_kg = 1e-6;

struct RigidBodyBlocks {
  StateBlock position_eci;   ///< [m] r_eci
  StateBlock velocity_eci;   ///< [m/s] v_eci
  StateBlock q_eci_to_body;  ///< [1] scalar-first quaternion
  StateBlock omega_body;     ///< [rad/s] w.r.t. ECI, body axes
  StateBlock mass;           ///< [kg]
};

/// Registers position_eci, velocity_eci, q_eci_to_body, omega_body and mass.
RigidBodyBlocks add_rigid_body_blocks(StateLayout& layout, const SimConfig& config);

/// The translational blocks of a point mass (3-DOF): position_eci,
/// velocity_eci, mass, with the same names, units and tolerances.
struct PointMassBlocks {
  StateBlock position_eci;  ///< [m] r_eci
  StateBlock velocity_eci;  ///< [m/s] v_eci
  StateBlock mass;          ///< [kg]
};

/// Registers position_eci, velocity_eci and mass.
PointMassBlocks add_point_mass_blocks(StateLayout& layout, const SimConfig& config);

/// Step 1: t and the rigid-body state into s (the quaternion normalised);
/// returns the quaternion as integrated, for the norm-keeping term.
Quaternion read_rigid_body_state(const RigidBodyBlocks& b, double t, std::span<const double> y, FlightSignals& s);

/// Whether every derivative is finite (else the right-hand side reports kFatal).
bool all_finite(std::span<const double> v);

}  // namespace rlvsim
