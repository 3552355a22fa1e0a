#pragma once
// TabulatedRocketAero: aerodynamic force and moment coefficients of a rocket
// (or any body without control surfaces) from one-dimensional tables, each
// against one flight variable: angle of attack, sideslip, total angle of
// attack or Mach number (NESC check case 17, twostage_aero.dml).
//
// Equations. With q the dynamic pressure, S, b, c the reference area, span and
// chord, alpha = atan2(w, u), beta = asin(v / V) (model/air_data.h) and the
// total angle of attack alpha_t = sqrt(alpha^2 + beta^2) (the DML's
// "totalAlpha", variable alphaT):
//   C_k = table_k(x_k),   x_k one of alpha, beta, alpha_t, Mach
// Drag opposite the air-relative velocity and lift normal to it in the plane
// of symmetry (wind axes), side force along body y, as model/constant_aero.h:
//   F_body = q S ( C_wind_to_body [-C_D, 0, -C_L] + [0, C_Y, 0] )
// Moments about the moment reference centre (MRC), body axes:
//   M_mrc = q S [b C_l, c C_m, b C_n]
// transferred to the centre of mass (the DML README's "external cross product"):
//   M_cm = M_mrc + (r_mrc - r_cm) x F_body.
// A coefficient without a table is 0 (twostage_aero.dml: C_l hardwired to 0).
// No rate damping: the DML has none.
//
// Inputs: AirData (alpha, beta [rad], Mach, q [Pa]); r_mrc and r_cm [m] w.r.t.
// the body reference point, body axes (they move with the vehicle's
// configuration and fuel; the caller passes the current ones).
// Outputs: AeroLoads (F_body [N], M_cm_body [N m]).
//
// Parameters (TabulatedRocketAeroParameters; config /vehicle/aero with model
// "tabulated", sim/config/sim_config.h):
//   reference_area_m2 > 0, reference_span_m > 0, reference_chord_m > 0
//   one Table per coefficient (CD, CL, CY, Cl, Cm, Cn), 1-D, whose axis name
//   is the variable: "alpha_rad", "beta_rad", "total_alpha_rad" or "mach";
//   the edge policy is the table's (DAVE-ML extrapolate="neither" is kClamp).
// Construction throws std::invalid_argument for a table that is not 1-D or
// whose axis is not one of those variables, naming the table.
// loads() is const, allocation-free and depends only on its arguments.

#include <array>
#include <optional>
#include <string>

#include <Eigen/Dense>

#include "model/air_data.h"
#include "model/constant_aero.h"
#include "model/table.h"

namespace rlvsim {

/// The coefficients a TabulatedRocketAero can hold, in this order.
enum class AeroCoefficient { kCD = 0, kCL, kCY, kCl, kCm, kCn };
inline constexpr std::array<const char*, 6> kAeroCoefficientNames = {"CD", "CL", "CY", "Cl", "Cm", "Cn"};

/// The flight variable a coefficient table is looked up against.
enum class AeroVariable { kAlpha, kBeta, kTotalAlpha, kMach };

/// Parses an axis name "alpha_rad", "beta_rad", "total_alpha_rad" or "mach";
/// std::nullopt otherwise.
std::optional<AeroVariable> aero_variable_from_axis_name(const std::string& name);

struct TabulatedRocketAeroParameters {
  double reference_area_m2 = 1.0;  ///< [m^2] S
  double reference_span_m = 1.0;   ///< [m]   b
  double reference_chord_m = 1.0;  ///< [m]   c
  /// One optional table per coefficient, indexed by AeroCoefficient.
  std::array<std::optional<Table>, 6> tables;
};

class TabulatedRocketAero {
 public:
  /// Validates the tables (see file comment).
  explicit TabulatedRocketAero(TabulatedRocketAeroParameters parameters);

  /// Coefficient k at the flight condition (0 without a table).
  double coefficient(AeroCoefficient k, const AirData& air) const;

  /// Force and moment about the CM (see file comment).
  AeroLoads loads(const AirData& air, const Eigen::Vector3d& mrc_body_m, const Eigen::Vector3d& cm_body_m) const;

  const TabulatedRocketAeroParameters& parameters() const { return p_; }

 private:
  TabulatedRocketAeroParameters p_;
  std::array<AeroVariable, 6> variables_{};
};

}  // namespace rlvsim
