#pragma once
// MassProperties: mass, centre of mass and inertia tensor of the vehicle from
// a table against flight time or against mass (paper section 3.6).
//
// Frames and origin. Body axes: x forward, y right (starboard), z down. The CM
// position is measured from the body reference point at the nose tip of the
// winged body, x positive forward (stations behind the nose are negative).
// The inertia is about the CM, in body axes.
//
// Equations. The table holds, per row, the time t, the mass m, the CM
// (x_cg, y_cg, z_cg) and Ixx, Iyy, Izz, Ixy, Ixz, Iyz with the products
// defined as integrals (Ixy = integral x y dm about the CM; DAVE-ML/NESC sign),
// so that (model/rigid_body.h inertia_tensor())
//     I = [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]].
// Each quantity is interpolated in the key by a Table, linearly by default
// (cubic on request, MassPropertiesParameters::interpolation):
//   key time   the query is the flight time t [s] since the table's epoch
//              (for the stack: since ignition); mass_kg is the table's m(t);
//   key mass   the query is the instantaneous mass m [kg] (the integrated mass
//              state, as the paper prefers); mass_kg is that query mass. The
//              mass column must be strictly monotonic (increasing or decreasing).
// Linear interpolation keeps the tensor physical between rows: I is positive
// definite and its principal moments obey the triangle inequality exactly when
// J = tr(I)/2 1 - I (= integral r r^T dm) is positive semi-definite, and both
// conditions are convex, so every blend of two valid rows is valid.
// The rates (rates()) are the slopes of the current cell times dkey/dt (1 for
// time, dm/dt for mass): dI/dt and dr_cm/dt for the variable-mass terms.
//
// Dispersions and the burn rate (MassPropertiesParameters, config keys in
// sim/config/propulsion_config.h):
//   cg_offset_body_m  [m] added to the tabulated CM at every key (body axes)
//   inertia_scale     [-] multiplies the whole tensor (all six components, so
//                     it stays physical) and dI/dt
//   time_scale        [-] key time only: the table is read at time_scale x t
//                     (and dkey/dt = time_scale), so a stack table follows a
//                     motor whose burn-rate scale is k (model/solid_motor.h)
// The defaults (0, 1, 1) give the table bit for bit.
//
// A one-row table is constant (the winged body after separation), whatever
// the key and edge policy; with key mass it still returns the query mass.
//
// Inputs: time_s [s] and mass_kg [kg]; only the configured key is used.
// Outputs (MassPropertiesState): mass [kg], CM [m], inertia [kg m^2] and its
// inverse [1/(kg m^2)] (RigidBodyInertia).
//
// Parameters (MassPropertiesParameters, config: sim/config/propulsion_config.h):
//   table   the rows (MassPropertiesTable)
//   key     kTime (default) or kMass
//   edge    outside the key's range: kClamp (hold the end row, default) or
//           kError (std::out_of_range naming the table); kExtrapolate is
//           rejected (it could leave the physical region).
//
// Validation at construction (std::invalid_argument naming the source file and
// line of the row): at least one row, equal column lengths, finite values,
// mass > 0, the key column strictly monotonic (time: increasing), and at every
// row a positive definite inertia tensor whose principal moments obey the
// triangle inequality (largest <= sum of the others, to 1e-9 of the trace).
// evaluate() and rates() are const, allocation-free and depend only on their
// arguments. evaluate() locates the key once and computes its interpolation
// weights once for all ten quantities, whose tables share the key axis
// (Table::at_same_axes), with the numbers of ten separate look-ups bit for bit.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/rigid_body.h"
#include "model/table.h"

namespace rlvsim {

/// Which column a MassProperties lookup is keyed on.
enum class MassPropertiesKey { kTime, kMass };

/// The rows of a mass-properties table (one entry per row in each column).
struct MassPropertiesTable {
  std::vector<double> time_s;     ///< [s] flight time since the table's epoch
  std::vector<double> mass_kg;    ///< [kg] > 0
  std::vector<double> x_cg_m;     ///< [m] CM station (negative behind the nose tip)
  std::vector<double> y_cg_m;     ///< [m] lateral CM offset (starboard positive)
  std::vector<double> z_cg_m;     ///< [m] vertical CM offset (down positive)
  std::vector<double> Ixx_kg_m2;  ///< [kg m^2] about the CM
  std::vector<double> Iyy_kg_m2;  ///< [kg m^2]
  std::vector<double> Izz_kg_m2;  ///< [kg m^2]
  std::vector<double> Ixy_kg_m2;  ///< [kg m^2] integral x y dm (DAVE-ML sign)
  std::vector<double> Ixz_kg_m2;  ///< [kg m^2] integral x z dm
  std::vector<double> Iyz_kg_m2;  ///< [kg m^2] integral y z dm
  std::string source = "mass properties table";  ///< file name, for messages
  std::vector<std::size_t> line_numbers;  ///< [-] 1-based file line of each row (optional)
};

struct MassPropertiesParameters {
  MassPropertiesTable table;
  MassPropertiesKey key = MassPropertiesKey::kTime;
  EdgePolicy edge = EdgePolicy::kClamp;  ///< kClamp or kError
  Eigen::Vector3d cg_offset_body_m = Eigen::Vector3d::Zero();  ///< [m] added to the CM (dispersion)
  double inertia_scale = 1.0;  ///< [-] > 0, multiplies the inertia tensor (dispersion)
  double time_scale = 1.0;     ///< [-] > 0, key time: table read at time_scale t (burn rate)
  /// Along the key (model/table.h); "cubic" is C1 (no kink at the breakpoints).
  TableInterpolation interpolation = TableInterpolation::kLinear;
};

struct MassPropertiesState {
  double mass_kg = 0.0;                                   ///< [kg]
  Eigen::Vector3d cm_body_m = Eigen::Vector3d::Zero();    ///< [m] from the nose tip
  RigidBodyInertia inertia;  ///< [kg m^2] about the CM and its inverse
};

struct MassPropertiesRates {
  double mass_rate_kg_s = 0.0;                                      ///< [kg/s] dm/dt
  Eigen::Vector3d cm_rate_body_m_s = Eigen::Vector3d::Zero();       ///< [m/s] d r_cm / dt
  Eigen::Matrix3d inertia_rate_kg_m2_s = Eigen::Matrix3d::Zero();   ///< [kg m^2/s] dI/dt
};

class MassProperties {
 public:
  /// Validates (see file comment); throws std::invalid_argument naming the
  /// source file and line.
  explicit MassProperties(MassPropertiesParameters parameters);

  /// Mass properties at flight time time_s [s] or mass mass_kg [kg], by key.
  MassPropertiesState evaluate(double time_s, double mass_kg) const;

  /// Time derivatives in the current cell: the cell's slopes times dkey/dt,
  /// which is 1 for key time and mass_rate_kg_s (dm/dt, e.g. -mdot) for key
  /// mass. Zero outside the table's range (clamped) and for one-row tables.
  MassPropertiesRates rates(double time_s, double mass_kg, double mass_rate_kg_s) const;

  MassPropertiesKey key() const { return parameters_.key; }
  std::size_t rows() const { return parameters_.table.mass_kg.size(); }
  const MassPropertiesParameters& parameters() const { return parameters_; }

  /// Number of interpolated quantities: mass or time, x, y, z, six inertias.
  static constexpr std::size_t kQuantities = 10;

 private:
  /// The key's value for a query.
  double key_value(double time_s, double mass_kg) const;

  MassPropertiesParameters parameters_;
  /// [key unit] breakpoints, increasing (rows reversed for a decreasing mass).
  std::vector<double> keys_;
  /// Per quantity, the tabulated values in key order: 0 mass (key time) or
  /// time (key mass), 1-3 x, y, z, 4-9 Ixx, Iyy, Izz, Ixy, Ixz, Iyz.
  std::vector<Table> tables_;
};

}  // namespace rlvsim
