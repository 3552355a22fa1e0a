#include "model/ascent_aero.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rlvsim {

namespace {

void check_positive(const std::string& who, double value, const std::string& name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(who + ": " + name + " must be a positive finite number, got " +
                                std::to_string(value));
  }
}

/// The table must be 0-D or 1-D on `axis`.
void check_1d(const std::string& who, const Table& t, const std::string& role, const std::string& axis) {
  if (t.dimensions() == 0) return;
  if (t.dimensions() != 1 || t.axis(0).name != axis) {
    std::string got;
    for (const TableAxis& a : t.axes()) got += (got.empty() ? "" : ", ") + a.name;
    throw std::invalid_argument(who + ": table \"" + t.name() + "\" (" + role + ") has axes (" + got +
                                "), expected (" + axis + ") or a constant");
  }
}

double lookup(const Table& t, double x) { return t.dimensions() == 0 ? t.at() : t.at(x); }

void check_uncertainty(const std::string& who, const AscentAeroUncertainty& u) {
  for (const CoefficientUncertainty& c : {u.CA, u.CN, u.CS, u.Cm, u.Cl}) {
    if (!std::isfinite(c.scale) || !std::isfinite(c.offset)) {
      throw std::invalid_argument(who + ": every uncertainty scale and offset must be finite");
    }
  }
  if (!std::isfinite(u.cp_shift_m)) throw std::invalid_argument(who + ": uncertainty cp_shift_m must be finite");
}

/// Slope of a node's area table at alpha_t = 0 from the right (0 for a constant).
double slope_at_zero(const Table& t) {
  if (t.dimensions() == 0) return 0.0;
  const std::array<double, 1> x{0.0};
  return t.right_slope(x, 0);
}

}  // namespace

AscentAero::AscentAero(AscentAeroParameters parameters) : p_(std::move(parameters)) {
  const std::string who = "AscentAero";
  check_positive(who, p_.reference_area_m2, "reference_area_m2");
  check_positive(who, p_.reference_length_m, "reference_length_m");
  if (!std::isfinite(p_.roll_moment_coefficient)) {
    throw std::invalid_argument(who + ": roll_moment_coefficient must be finite");
  }
  check_1d(who, p_.CA, "CA", "mach");
  check_1d(who, p_.CN_alpha_per_rad, "CN_alpha", "mach");
  check_1d(who, p_.alpha0_rad, "alpha0", "mach");
  check_1d(who, p_.Cm0, "Cm0", "mach");
  check_1d(who, p_.x_cp_normal_m, "x_cp_normal", "mach");
  check_1d(who, p_.CS_beta_per_rad, "CS_beta", "mach");
  check_1d(who, p_.x_cp_side_m, "x_cp_side", "mach");
  check_uncertainty(who, p_.uncertainty);
}

AeroLoads AscentAero::loads(const AirData& air, const Eigen::Vector3d& cm_body_m, double roll_moment_N_m) const {
  const double M = air.mach;
  const double qS = air.dynamic_pressure_Pa * p_.reference_area_m2;
  const double qSl = qS * p_.reference_length_m;
  const AscentAeroUncertainty& u = p_.uncertainty;
  // Eq. 22 forces, body axes (the normal force acts along -z), with the
  // dispersed coefficients (file comment).
  const double CA = u.CA.apply(lookup(p_.CA, M));
  const double CS = u.CS.apply(lookup(p_.CS_beta_per_rad, M) * air.beta_rad);
  const double CN = u.CN.apply(lookup(p_.CN_alpha_per_rad, M) * (air.alpha_rad - lookup(p_.alpha0_rad, M)));
  const double F_x = -CA * qS;
  const double F_y = CS * qS;
  const double F_z = -CN * qS;
  const Eigen::Vector3d r_cp_normal_body_m(lookup(p_.x_cp_normal_m, M) + u.cp_shift_m, 0.0, 0.0);
  const Eigen::Vector3d r_cp_side_body_m(lookup(p_.x_cp_side_m, M) + u.cp_shift_m, 0.0, 0.0);
  const Eigen::Vector3d F_axial_normal_body_N(F_x, 0.0, F_z);
  const Eigen::Vector3d F_side_body_N(0.0, F_y, 0.0);
  AeroLoads out;
  out.F_body_N = F_axial_normal_body_N + F_side_body_N;
  // Eq. 22 moments: lever arms from the CM, plus roll and the pitching couple.
  out.M_cm_body_N_m = (r_cp_normal_body_m - cm_body_m).cross(F_axial_normal_body_N) +
                     (r_cp_side_body_m - cm_body_m).cross(F_side_body_N) +
                     Eigen::Vector3d(u.Cl.apply(p_.roll_moment_coefficient) * qSl + roll_moment_N_m,
                                     u.Cm.apply(lookup(p_.Cm0, M)) * qSl, 0.0);
  return out;
}

LiftoffNodalAero::LiftoffNodalAero(LiftoffNodalAeroParameters parameters) : p_(std::move(parameters)) {
  const std::string who = "LiftoffNodalAero";
  check_positive(who, p_.reference_length_m, "reference_length_m");
  check_positive(who, p_.switch_value, "switch_value");
  if (p_.nodes.empty()) throw std::invalid_argument(who + ": at least one node is needed");
  for (std::size_t i = 0; i < p_.nodes.size(); ++i) {
    const LiftoffNode& n = p_.nodes[i];
    const std::string node = "node " + std::to_string(i);
    if (!std::isfinite(n.x_body_m)) throw std::invalid_argument(who + ": " + node + ": x_body_m must be finite");
    check_1d(who, n.SC_N_m2, node + " SC_N", "alpha_total_rad");
    check_1d(who, n.SC_S_m2, node + " SC_S", "alpha_total_rad");
    check_1d(who, n.SC_A_m2, node + " SC_A", "alpha_total_rad");
    check_1d(who, n.SC_r_m2, node + " SC_r", "alpha_total_rad");
    if (lookup(n.SC_N_m2, 0.0) != 0.0 || lookup(n.SC_S_m2, 0.0) != 0.0) {
      throw std::invalid_argument(who + ": " + node + ": SC_N and SC_S must be 0 at alpha_total 0 (got " +
                                  std::to_string(lookup(n.SC_N_m2, 0.0)) + ", " +
                                  std::to_string(lookup(n.SC_S_m2, 0.0)) +
                                  "): the crossflow direction is undefined there");
    }
  }
  check_positive(who, p_.reference_area_m2, "reference_area_m2");
  check_uncertainty(who, p_.uncertainty);
  // Centres of the small-angle normal and side forces (where the offsets act).
  double sum_n = 0.0, sum_xn = 0.0, sum_s = 0.0, sum_xs = 0.0, sum_x = 0.0;
  for (const LiftoffNode& n : p_.nodes) {
    const double kn = slope_at_zero(n.SC_N_m2), ks = slope_at_zero(n.SC_S_m2);
    sum_n += kn;
    sum_xn += kn * n.x_body_m;
    sum_s += ks;
    sum_xs += ks * n.x_body_m;
    sum_x += n.x_body_m;
  }
  const double mean_x = sum_x / static_cast<double>(p_.nodes.size());
  x_normal_centre_m_ = sum_n != 0.0 ? sum_xn / sum_n : mean_x;
  x_side_centre_m_ = sum_s != 0.0 ? sum_xs / sum_s : mean_x;
}

AeroLoads LiftoffNodalAero::loads(const AirData& air, const Eigen::Vector3d& cm_body_m, double roll_moment_N_m) const {
  // Direction of the air velocity in body axes from alpha and beta
  // (air_data.h: alpha = atan2(w, u), beta = asin(v / V)).
  const double u = std::cos(air.alpha_rad) * std::cos(air.beta_rad);
  const double v = std::sin(air.beta_rad);
  const double w = std::sin(air.alpha_rad) * std::cos(air.beta_rad);
  const double crossflow = std::hypot(v, w);
  const double alpha_total_rad = std::atan2(crossflow, u);
  const double cos_phi = crossflow > 0.0 ? w / crossflow : 1.0;
  const double sin_phi = crossflow > 0.0 ? v / crossflow : 0.0;
  const double q = air.dynamic_pressure_Pa;

  const AscentAeroUncertainty& unc = p_.uncertainty;
  AeroLoads out;
  double roll_N_m = roll_moment_N_m;
  for (const LiftoffNode& n : p_.nodes) {
    // Eq. 20, node i (with the dispersion scales, file comment).
    const double N_i = unc.CN.scale * (q * lookup(n.SC_N_m2, alpha_total_rad) * cos_phi);
    const double S_i = unc.CS.scale * (q * lookup(n.SC_S_m2, alpha_total_rad) * sin_phi);
    const double A_i = unc.CA.scale * (q * lookup(n.SC_A_m2, alpha_total_rad));
    const Eigen::Vector3d F_i_body_N(-A_i, S_i, -N_i);
    const Eigen::Vector3d r_i_body_m(n.x_body_m + unc.cp_shift_m, 0.0, 0.0);
    out.F_body_N += F_i_body_N;
    // Eq. 21: lever arm of each node about the CM.
    out.M_cm_body_N_m += (r_i_body_m - cm_body_m).cross(F_i_body_N);
    roll_N_m += unc.Cl.scale * (q * lookup(n.SC_r_m2, alpha_total_rad) * p_.reference_length_m);
  }
  // Dispersion offsets (file comment); skipped when all are zero.
  if (unc.CA.offset != 0.0 || unc.CN.offset != 0.0 || unc.CS.offset != 0.0 || unc.Cm.offset != 0.0 || unc.Cl.offset != 0.0) {
    const double qS = q * p_.reference_area_m2;
    const Eigen::Vector3d F_axial_normal_body_N(-unc.CA.offset * qS, 0.0, -unc.CN.offset * qS);
    const Eigen::Vector3d F_side_body_N(0.0, unc.CS.offset * qS, 0.0);
    const Eigen::Vector3d r_normal_body_m(x_normal_centre_m_ + unc.cp_shift_m, 0.0, 0.0);
    const Eigen::Vector3d r_side_body_m(x_side_centre_m_ + unc.cp_shift_m, 0.0, 0.0);
    out.F_body_N += F_axial_normal_body_N + F_side_body_N;
    out.M_cm_body_N_m += (r_normal_body_m - cm_body_m).cross(F_axial_normal_body_N) +
                        (r_side_body_m - cm_body_m).cross(F_side_body_N) +
                        Eigen::Vector3d(0.0, unc.Cm.offset * qS * p_.reference_length_m, 0.0);
    roll_N_m += unc.Cl.offset * qS * p_.reference_length_m;
  }
  out.M_cm_body_N_m.x() += roll_N_m;
  return out;
}

double LiftoffNodalAero::switch_g(double time_since_liftoff_s, double height_above_pad_m) const {
  return p_.switch_criterion == LiftoffSwitchCriterion::kHeightAbovePad ? height_above_pad_m - p_.switch_value
                                                                        : time_since_liftoff_s - p_.switch_value;
}

AeroLoads ascent_aero_loads(AscentAeroMode mode, const LiftoffNodalAero& liftoff, const AscentAero& small_alpha,
                            const AirData& air, const Eigen::Vector3d& cm_body_m, double roll_moment_N_m) {
  return mode == AscentAeroMode::kLiftoffNodal ? liftoff.loads(air, cm_body_m, roll_moment_N_m)
                                               : small_alpha.loads(air, cm_body_m, roll_moment_N_m);
}

}  // namespace rlvsim
