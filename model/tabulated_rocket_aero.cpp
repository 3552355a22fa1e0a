#include "model/tabulated_rocket_aero.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace rlvsim {

std::optional<AeroVariable> aero_variable_from_axis_name(const std::string& name) {
  if (name == "alpha_rad") return AeroVariable::kAlpha;
  if (name == "beta_rad") return AeroVariable::kBeta;
  if (name == "total_alpha_rad") return AeroVariable::kTotalAlpha;
  if (name == "mach") return AeroVariable::kMach;
  return std::nullopt;
}

TabulatedRocketAero::TabulatedRocketAero(TabulatedRocketAeroParameters parameters) : p_(std::move(parameters)) {
  if (!(p_.reference_area_m2 > 0.0) || !(p_.reference_span_m > 0.0) || !(p_.reference_chord_m > 0.0)) {
    throw std::invalid_argument("tabulated aero: reference area, span and chord must be positive");
  }
  for (std::size_t k = 0; k < p_.tables.size(); ++k) {
    if (!p_.tables[k]) continue;
    const Table& t = *p_.tables[k];
    if (t.dimensions() != 1) {
      throw std::invalid_argument("tabulated aero: table " + t.name() + " for " + kAeroCoefficientNames[k] +
                                  " has " + std::to_string(t.dimensions()) + " axes (expected 1)");
    }
    const auto v = aero_variable_from_axis_name(t.axis(0).name);
    if (!v) {
      throw std::invalid_argument("tabulated aero: table " + t.name() + " for " + kAeroCoefficientNames[k] +
                                  ": axis \"" + t.axis(0).name +
                                  "\" is not one of alpha_rad, beta_rad, total_alpha_rad, mach");
    }
    variables_[k] = *v;
  }
}

double TabulatedRocketAero::coefficient(AeroCoefficient k, const AirData& air) const {
  const std::size_t i = static_cast<std::size_t>(k);
  if (!p_.tables[i]) return 0.0;
  double x = 0.0;
  switch (variables_[i]) {
    case AeroVariable::kAlpha: x = air.alpha_rad; break;
    case AeroVariable::kBeta: x = air.beta_rad; break;
    case AeroVariable::kTotalAlpha: x = std::hypot(air.alpha_rad, air.beta_rad); break;
    case AeroVariable::kMach: x = air.mach; break;
  }
  return p_.tables[i]->at(x);
}

AeroLoads TabulatedRocketAero::loads(const AirData& air, const Eigen::Vector3d& mrc_body_m,
                                     const Eigen::Vector3d& cm_body_m) const {
  AeroLoads out;
  const double qS = air.dynamic_pressure_Pa * p_.reference_area_m2;
  if (qS == 0.0) return out;
  const double CD = coefficient(AeroCoefficient::kCD, air);
  const double CL = coefficient(AeroCoefficient::kCL, air);
  const double CY = coefficient(AeroCoefficient::kCY, air);
  const Eigen::Matrix3d C_wind_to_body = C_body_to_wind(air.alpha_rad, air.beta_rad).transpose();
  out.F_body_N = qS * (C_wind_to_body * Eigen::Vector3d(-CD, 0.0, -CL) + Eigen::Vector3d(0.0, CY, 0.0));
  const Eigen::Vector3d M_mrc_body(qS * p_.reference_span_m * coefficient(AeroCoefficient::kCl, air),
                                   qS * p_.reference_chord_m * coefficient(AeroCoefficient::kCm, air),
                                   qS * p_.reference_span_m * coefficient(AeroCoefficient::kCn, air));
  out.M_cm_body_N_m = M_mrc_body + (mrc_body_m - cm_body_m).cross(out.F_body_N);
  return out;
}

}  // namespace rlvsim
