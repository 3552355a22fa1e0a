#pragma once
// Wind model (paper section 3.4): meridional (northward) and zonal (eastward)
// components against altitude in the geographic frame, plus an optional
// vertical component. The geographic frame of section 2.4 (x north, y east)
// is used here in its north-east-down form, v_wind_ned = [v_north, v_east, v_down].
// The caller transforms it to ECI (C_ned_to_eci v_wind_ned) and forms the
// air-relative velocity v_air = v_eci - Omega_E x r_eci - v_wind_eci.
//
// Profiles are shared 1-D Tables in geometric altitude [m] (model/table.h):
// linear between breakpoints; beyond the ends per the table's edge policy.
//
// Dispersions: the profile's scale (config /wind/scale) and an optional
// perturbation profile (with_perturbation, model/wind_perturbation.h) added
// to the north and east components:
//   v_wind_ned(h) = [v_north(h) + dv_north(h), v_east(h) + dv_east(h), 0].
// A perturbation whose amplitudes are all zero leaves the wind bit for bit.

#include <optional>

#include <Eigen/Core>

#include "model/table.h"
#include "model/wind_perturbation.h"

namespace rlvsim {

class WindModel {
 public:
  /// No wind.
  WindModel() = default;
  /// Constant wind [m/s] in NED axes at every altitude.
  static WindModel constant(const Eigen::Vector3d& v_wind_ned_m_s);
  /// Profiles of northward and eastward wind [m/s] against altitude [m];
  /// vertical wind zero.
  static WindModel profile(Table north_m_s, Table east_m_s);

  /// This model plus a perturbation profile (file comment).
  WindModel with_perturbation(WindPerturbation perturbation) const;

  /// [m/s] wind velocity w.r.t. the Earth in NED axes at geometric altitude h [m].
  Eigen::Vector3d v_wind_ned(double altitude_m) const;

  bool is_calm() const { return !constant_ && !north_ && !perturbation_; }
  /// The perturbation, if any.
  const std::optional<WindPerturbation>& perturbation() const { return perturbation_; }

 private:
  std::optional<Eigen::Vector3d> constant_;
  std::optional<Table> north_;
  std::optional<Table> east_;
  std::optional<WindPerturbation> perturbation_;  ///< absent, or with at least one nonzero amplitude
};

}  // namespace rlvsim
