#include "model/winged_body_aero.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rlvsim {

namespace {

/// Lookup with the leading coordinates a table uses: a 0-D table (a term set
/// to a constant) ignores them all.
double lookup(const Table& t, double x0, double x1 = 0.0, double x2 = 0.0) {
  const std::array<double, 3> x{x0, x1, x2};
  return t(std::span<const double>(x.data(), t.dimensions()));
}

/// x is +0.0 (its bits; -0.0 is located with t = -0 and is looked up in full).
bool is_plus_zero(double x) { return std::bit_cast<std::uint64_t>(x) == 0; }

std::string axes_text(const std::vector<std::string>& names) {
  std::string s = "(";
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s + ")";
}

/// The table must be 0-D or have exactly the axes `expected`, in that order.
void check_axes(const Table& t, const std::string& role, const std::vector<std::string>& expected) {
  if (t.dimensions() == 0) return;
  std::vector<std::string> got;
  for (const TableAxis& a : t.axes()) got.push_back(a.name);
  if (got != expected) {
    throw std::invalid_argument("WingedBodyAero: table \"" + t.name() + "\" (" + role + ") has axes " +
                                axes_text(got) + ", expected " + axes_text(expected) +
                                " (SI: angles in rad) or a constant");
  }
}

void check_longitudinal(const LongitudinalTables& t, const std::string& role,
                        const std::vector<std::string>& axes) {
  check_axes(t.CL, role + " CL", axes);
  check_axes(t.CD, role + " CD", axes);
  check_axes(t.Cm, role + " Cm", axes);
}

void check_lateral(const LateralTables& t, const std::string& role, const std::vector<std::string>& axes) {
  check_axes(t.CY, role + " CY", axes);
  check_axes(t.Cn, role + " Cn", axes);
  check_axes(t.Cl, role + " Cl", axes);
}

/// The sign rule C(beta) = sgn(beta) C(|beta|) is continuous only if the table
/// starts at beta = 0 with zero values there.
void check_beta_sign_rule(const Table& t, const std::string& role) {
  if (t.dimensions() == 0) {
    if (t.at() != 0.0) {
      throw std::invalid_argument("WingedBodyAero: " + role + " is a nonzero constant; the sign rule " +
                                  "C(beta) = sgn(beta) C(|beta|) needs C = 0 at beta = 0");
    }
    return;
  }
  const TableAxis& beta = t.axis(2);
  if (beta.breakpoints.front() != 0.0) {
    throw std::invalid_argument("WingedBodyAero: table \"" + t.name() + "\" (" + role +
                                "): the beta_rad axis must start at 0 (the model applies " +
                                "C(beta) = sgn(beta) C(|beta|)), got " + std::to_string(beta.breakpoints.front()));
  }
  const std::size_t n_beta = beta.breakpoints.size();
  const std::vector<double>& v = t.values();
  for (std::size_t i = 0; i < v.size(); i += n_beta) {
    if (v[i] != 0.0) {
      const std::size_t n_alpha = t.axis(1).breakpoints.size();
      const std::size_t cell = i / n_beta;
      throw std::invalid_argument("WingedBodyAero: table \"" + t.name() + "\" (" + role + ") is " +
                                  std::to_string(v[i]) + " at beta 0 (mach " +
                                  std::to_string(t.axis(0).breakpoints[cell / n_alpha]) + ", alpha_rad " +
                                  std::to_string(t.axis(1).breakpoints[cell % n_alpha]) +
                                  "); the sign rule needs 0 there");
    }
  }
}

void check_positive(double value, const std::string& name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument("WingedBodyAero: " + name + " must be a positive finite number, got " +
                                std::to_string(value));
  }
}

void check_unit_interval(double value, const std::string& name, bool allow_zero) {
  if (!(value <= 1.0) || !(allow_zero ? value >= 0.0 : value > 0.0)) {
    throw std::invalid_argument("WingedBodyAero: " + name + " must be in " + (allow_zero ? "[0, 1]" : "(0, 1]") +
                                ", got " + std::to_string(value));
  }
}

/// Intersection of the alpha ranges, and the smallest beta edge, of the tables.
WingedBodyAeroEnvelope attitude_envelope(const WingedBodyAeroParameters& p) {
  WingedBodyAeroEnvelope e;
  const auto take = [&e](const Table& t) {
    for (const TableAxis& a : t.axes()) {
      if (a.breakpoints.empty()) continue;
      if (a.name == "alpha_rad") {
        e.alpha_min_rad = std::max(e.alpha_min_rad, a.breakpoints.front());
        e.alpha_max_rad = std::min(e.alpha_max_rad, a.breakpoints.back());
      } else if (a.name == "beta_rad") {
        e.beta_max_rad = std::min(e.beta_max_rad, a.breakpoints.back());
      }
    }
  };
  for (const LongitudinalTables* l : {&p.basic, &p.elevon, &p.body_flap, &p.speed_brake}) {
    take(l->CL);
    take(l->CD);
    take(l->Cm);
  }
  for (const LateralTables* l : {&p.lateral_basic, &p.lateral_elevon_per_rad_beta,
                                 &p.lateral_speed_brake_per_rad_beta, &p.aileron_per_rad, &p.rudder_per_rad}) {
    take(l->CY);
    take(l->Cn);
    take(l->Cl);
  }
  for (const Table* t : {&p.Clp, &p.Clr, &p.Cnp, &p.Cnr, &p.Cmq}) take(*t);
  return e;
}

}  // namespace

WingedBodyAero::WingedBodyAero(WingedBodyAeroParameters parameters) : p_(std::move(parameters)) {
  check_positive(p_.reference_area_m2, "reference_area_m2");
  check_positive(p_.reference_span_m, "reference_span_m");
  check_positive(p_.reference_chord_m, "reference_chord_m");
  check_positive(p_.min_airspeed_m_s, "min_airspeed_m_s");
  if (!p_.mrc_body_m.allFinite()) throw std::invalid_argument("WingedBodyAero: mrc_body_m must be finite");
  check_unit_interval(p_.elevon_panel_share, "elevon_panel_share", false);
  check_unit_interval(p_.aileron_weight_outer, "aileron_weight_outer", true);
  check_unit_interval(p_.aileron_weight_inner, "aileron_weight_inner", true);
  check_unit_interval(p_.rudder_share, "rudder_share", false);
  for (const auto& [name, c] : {std::pair{"CL", p_.uncertainty.CL}, std::pair{"CD", p_.uncertainty.CD},
                                std::pair{"CS", p_.uncertainty.CS}, std::pair{"Cl", p_.uncertainty.Cl},
                                std::pair{"Cm", p_.uncertainty.Cm}, std::pair{"Cn", p_.uncertainty.Cn}}) {
    if (!std::isfinite(c.scale) || !std::isfinite(c.offset)) {
      throw std::invalid_argument(std::string("WingedBodyAero: uncertainty ") + name + " must be finite");
    }
  }

  check_longitudinal(p_.basic, "basic", {"mach", "alpha_rad"});
  check_longitudinal(p_.elevon, "elevon", {"mach", "alpha_rad", "elevon_rad"});
  check_longitudinal(p_.body_flap, "body flap", {"mach", "alpha_rad", "bodyflap_rad"});
  check_longitudinal(p_.speed_brake, "speed brake", {"mach", "alpha_rad", "speedbrake_rad"});
  check_lateral(p_.lateral_basic, "lateral basic", {"mach", "alpha_rad", "beta_rad"});
  check_lateral(p_.lateral_elevon_per_rad_beta, "lateral elevon", {"mach", "alpha_rad", "elevon_rad"});
  check_lateral(p_.lateral_speed_brake_per_rad_beta, "lateral speed brake", {"mach", "alpha_rad", "speedbrake_rad"});
  check_lateral(p_.aileron_per_rad, "aileron", {"mach", "alpha_rad", "elevon_rad"});
  check_lateral(p_.rudder_per_rad, "rudder", {"mach", "alpha_rad", "speedbrake_rad"});
  check_axes(p_.Clp, "damping Clp", {"mach"});
  check_axes(p_.Clr, "damping Clr", {"mach"});
  check_axes(p_.Cnp, "damping Cnp", {"mach"});
  check_axes(p_.Cnr, "damping Cnr", {"mach"});
  envelope_ = attitude_envelope(p_);
  check_axes(p_.Cmq, "damping Cmq", {"mach", "alpha_rad"});
  check_beta_sign_rule(p_.lateral_basic.CY, "lateral basic CY");
  check_beta_sign_rule(p_.lateral_basic.Cn, "lateral basic Cn");
  check_beta_sign_rule(p_.lateral_basic.Cl, "lateral basic Cl");
  plan_lookups();
}

std::array<const Table*, 3> WingedBodyAero::group_tables(Group g) const {
  const auto lon = [](const LongitudinalTables& t) { return std::array<const Table*, 3>{&t.CL, &t.CD, &t.Cm}; };
  const auto lat = [](const LateralTables& t) { return std::array<const Table*, 3>{&t.CY, &t.Cn, &t.Cl}; };
  switch (g) {
    case kBasic: return lon(p_.basic);
    case kElevon: return lon(p_.elevon);
    case kBodyFlap: return lon(p_.body_flap);
    case kSpeedBrake: return lon(p_.speed_brake);
    case kLateralBasic: return lat(p_.lateral_basic);
    case kLateralElevon: return lat(p_.lateral_elevon_per_rad_beta);
    case kLateralSpeedBrake: return lat(p_.lateral_speed_brake_per_rad_beta);
    case kAileron: return lat(p_.aileron_per_rad);
    case kRudder: return lat(p_.rudder_per_rad);
    case kPitchDamping: return {&p_.Cmq, nullptr, nullptr};
    default: return {nullptr, nullptr, nullptr};
  }
}

void WingedBodyAero::plan_lookups() {
  // A group's tables share its first table's locations when they have the
  // same axes; groups share (mach, alpha) locations when their first tables
  // have the same mach and alpha axes (most of the Shuttle files do).
  for (std::size_t g = 0; g < kGroupCount; ++g) {
    const auto tables = group_tables(static_cast<Group>(g));
    const Table& key = *tables[0];
    plan_.family[g] = g;
    plan_.located[g] = {false, false, false};
    if (key.dimensions() < 2) continue;  // a constant: nothing to locate
    for (std::size_t f = 0; f < g; ++f) {
      const Table& other = *group_tables(static_cast<Group>(f))[0];
      if (plan_.located[f][0] && plan_.family[f] == f && key.same_axis(0, other, 0) && key.same_axis(1, other, 1)) {
        plan_.family[g] = f;
        break;
      }
    }
    for (std::size_t c = 0; c < 3; ++c) {
      const Table* t = tables[c];
      if (t == nullptr || t->dimensions() != key.dimensions()) continue;
      bool same = true;
      for (std::size_t d = 0; d < key.dimensions(); ++d) same = same && t->same_axis(d, key, d);
      plan_.located[g][c] = same;
    }
    plan_zero_slices(static_cast<Group>(g));
  }
}

void WingedBodyAero::plan_zero_slices(Group g) {
  // The 3-D tables at deflection (or |beta|) 0: the trim moment, L/D and the
  // control derivatives are evaluated there every time.
  const auto tables = group_tables(g);
  plan_.all_at_zero[g] = false;
  if (tables[0]->dimensions() != 3) return;
  bool all = true;
  for (std::size_t c = 0; c < 3; ++c) {
    plan_.at_zero[g][c].reset();
    if (!plan_.located[g][c]) continue;
    const Table& t = *tables[c];
    const std::vector<double>& b = t.axis(2).breakpoints;
    const bool locatable = t.axis(2).edge != EdgePolicy::kError || (b.front() <= 0.0 && 0.0 <= b.back());
    if (t.all_linear() && locatable) {
      plan_.at_zero[g][c].emplace(t, 0.0);
    } else {
      all = false;
    }
  }
  plan_.all_at_zero[g] = all;
}

const std::array<AxisLocation, 2>& WingedBodyAero::mach_alpha(Condition& ma, Group g) const {
  const std::size_t f = plan_.family[g];
  if (!ma.found_[f]) {
    const Table& key = *group_tables(static_cast<Group>(f))[0];
    ma.where_[f] = {key.locate(0, ma.mach_), key.locate(1, ma.alpha_rad_)};
    ma.found_[f] = true;
  }
  return ma.where_[f];
}

void WingedBodyAero::adopt(Condition& ma) const {
  if (ma.model_ == this) return;
  ma.model_ = this;
  ma.found_.fill(false);
  for (Condition::Memo& m : ma.memo_) m.valid = false;
}

double WingedBodyAero::lookup_one(Group g, std::size_t c, Condition& ma, double x2) const {
  const Table& t = *group_tables(g)[c];
  if (!plan_.located[g][c]) return lookup(t, ma.mach_, ma.alpha_rad_, x2);
  const std::array<AxisLocation, 2>& m_a = mach_alpha(ma, g);
  if (plan_.at_zero[g][c] && is_plus_zero(x2)) return plan_.at_zero[g][c]->at(m_a);
  std::array<AxisLocation, 3> where{m_a[0], m_a[1], AxisLocation{}};
  if (t.dimensions() == 3) where[2] = t.locate(2, x2);
  return t.at(std::span<const AxisLocation>(where.data(), t.dimensions()));
}

std::array<double, 3> WingedBodyAero::lookup_group(Group g, Condition& ma, double x2) const {
  // The last look-up of this group at this condition, if at the same x2.
  Condition::Memo& memo = ma.memo_[g];
  const std::uint64_t x2_bits = std::bit_cast<std::uint64_t>(x2);
  if (memo.valid && memo.x2_bits == x2_bits) return memo.values;
  const auto tables = group_tables(g);
  // At x2 = +0 the (mach, alpha) tables of the slices at zero (same numbers).
  const bool at_zero = plan_.all_at_zero[g] && is_plus_zero(x2);
  std::array<double, 3> out{0.0, 0.0, 0.0};
  // The tables with the first one's axes: one location, one corner search.
  std::array<const Table*, 3> together{};
  std::array<std::size_t, 3> slot{};
  std::size_t n = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    if (tables[c] == nullptr) continue;
    if (plan_.located[g][c]) {
      together[n] = at_zero ? &plan_.at_zero[g][c]->values() : tables[c];
      slot[n++] = c;
    } else {
      out[c] = lookup(*tables[c], ma.mach_, ma.alpha_rad_, x2);
    }
  }
  if (n > 0) {
    const std::array<AxisLocation, 2>& m_a = mach_alpha(ma, g);
    const std::size_t dims = at_zero ? 2 : tables[0]->dimensions();
    std::array<AxisLocation, 3> where{m_a[0], m_a[1], AxisLocation{}};
    if (dims == 3) where[2] = tables[0]->locate(2, x2);
    std::array<double, 3> values{};
    Table::at_same_axes(std::span<const Table* const>(together.data(), n),
                        std::span<const AxisLocation>(where.data(), dims), std::span<double>(values.data(), n));
    for (std::size_t k = 0; k < n; ++k) out[slot[k]] = values[k];
  }
  memo = {x2_bits, true, out};
  return out;
}

double WingedBodyAero::slope_one(Group g, std::size_t c, Condition& ma, double x2, bool central) const {
  const Table& t = *group_tables(g)[c];
  if (t.dimensions() != 3) return 0.0;
  if (!plan_.located[g][c]) {
    const std::array<double, 3> x{ma.mach_, ma.alpha_rad_, x2};
    return central ? t.central_slope(x, 2) : t.right_slope(x, 2);
  }
  const std::array<AxisLocation, 2>& m_a = mach_alpha(ma, g);
  if (plan_.at_zero[g][c] && is_plus_zero(x2)) {
    const TableSlice& s = *plan_.at_zero[g][c];
    return central ? s.central_slope(m_a) : s.right_slope(m_a);
  }
  const std::array<AxisLocation, 3> where{m_a[0], m_a[1], t.locate(2, x2)};
  return central ? t.central_slope(std::span<const AxisLocation>(where), 2)
                 : t.right_slope(std::span<const AxisLocation>(where), 2);
}

WingedBodyLongitudinal WingedBodyAero::longitudinal(double M, double a, const SurfaceDeflections& d) const {
  Condition ma(M, a);
  return longitudinal(ma, d);
}

WingedBodyLongitudinal WingedBodyAero::longitudinal(Condition& ma, const SurfaceDeflections& d) const {
  adopt(ma);
  // Eq. 24, 25, 28: basic + four elevons + body flap + speed brake.
  const std::array<double, 4> elevons{d.inner_left_elevon_rad, d.inner_right_elevon_rad, d.outer_left_elevon_rad,
                                      d.outer_right_elevon_rad};
  const std::array<double, 3> basic = lookup_group(kBasic, ma, 0.0);
  WingedBodyLongitudinal c;
  c.CL = basic[0];
  c.CD = basic[1];
  c.Cm = basic[2];
  double elevon_CL = 0.0, elevon_CD = 0.0, elevon_Cm = 0.0;
  std::array<double, 3> panel{};
  for (std::size_t i = 0; i < elevons.size(); ++i) {
    // A panel at the deflection of the one before it (all four at zero, say) reuses its look-up.
    if (i == 0 || !(elevons[i] == elevons[i - 1])) panel = lookup_group(kElevon, ma, elevons[i]);
    elevon_CL += panel[0];
    elevon_CD += panel[1];
    elevon_Cm += panel[2];
  }
  const std::array<double, 3> flap = lookup_group(kBodyFlap, ma, d.body_flap_rad);
  const std::array<double, 3> brake = lookup_group(kSpeedBrake, ma, d.speed_brake_rad);
  c.CL += p_.elevon_panel_share * elevon_CL + flap[0] + brake[0];
  c.CD += p_.elevon_panel_share * elevon_CD + flap[1] + brake[1];
  c.Cm += p_.elevon_panel_share * elevon_Cm + flap[2] + brake[2];
  // Dispersion of the static build-up (file comment).
  const WingedBodyAeroUncertainty& u = p_.uncertainty;
  c.CL = u.CL.apply(c.CL);
  c.CD = u.CD.apply(c.CD);
  c.Cm = u.Cm.apply(c.Cm);
  return c;
}

WingedBodyLateral WingedBodyAero::lateral(double M, double a, double beta, const SurfaceDeflections& d) const {
  Condition ma(M, a);
  return lateral(ma, beta, d);
}

WingedBodyLateral WingedBodyAero::lateral(Condition& ma, double beta, const SurfaceDeflections& d) const {
  adopt(ma);
  // Eq. 26, 29, 30 without the rate terms.
  const double sb = d.speed_brake_rad;
  const double de_mean =
      0.25 * (d.inner_left_elevon_rad + d.inner_right_elevon_rad + d.outer_left_elevon_rad + d.outer_right_elevon_rad);
  const double da = p_.aileron_weight_outer * 0.5 * (d.outer_left_elevon_rad - d.outer_right_elevon_rad) +
                    p_.aileron_weight_inner * 0.5 * (d.inner_left_elevon_rad - d.inner_right_elevon_rad);
  const double dr = p_.rudder_share * (d.left_rudder_rad + d.right_rudder_rad);
  const double sign_beta = (beta > 0.0) - (beta < 0.0);
  const double abs_beta = std::abs(beta);
  const std::array<double, 3> basic = lookup_group(kLateralBasic, ma, abs_beta);
  const std::array<double, 3> per_beta_e = lookup_group(kLateralElevon, ma, de_mean);
  const std::array<double, 3> per_beta_sb = lookup_group(kLateralSpeedBrake, ma, sb);
  const std::array<double, 3> ail = lookup_group(kAileron, ma, de_mean);
  const std::array<double, 3> rud = lookup_group(kRudder, ma, sb);
  const auto term = [&](std::size_t k) {
    return sign_beta * basic[k] + (per_beta_e[k] + per_beta_sb[k]) * beta + ail[k] * da + rud[k] * dr;
  };
  WingedBodyLateral c;
  c.CS = term(0);
  c.Cn = term(1);
  c.Cl = term(2);
  const WingedBodyAeroUncertainty& u = p_.uncertainty;
  c.CS = u.CS.apply(c.CS);
  c.Cn = u.Cn.apply(c.Cn);
  c.Cl = u.Cl.apply(c.Cl);
  return c;
}

WingedBodyAeroCoefficients WingedBodyAero::build_up(Condition& ma, double beta, double p_hat, double q_hat,
                                                    double r_hat, const SurfaceDeflections& d) const {
  const double M = ma.mach_;
  const WingedBodyLongitudinal lon = longitudinal(ma, d);
  const WingedBodyLateral lat = lateral(ma, beta, d);
  WingedBodyAeroCoefficients c;
  c.CL = lon.CL;
  c.CD = lon.CD;
  c.Cm = lon.Cm;
  c.CS = lat.CS;
  c.Cn = lat.Cn;
  c.Cl = lat.Cl;
  // Rate damping (the p, q, r terms of eq. 28-30), scaled with the rest of
  // the coefficient: scale (static + rate) + offset.
  const WingedBodyAeroUncertainty& u = p_.uncertainty;
  c.Cl += u.Cl.scale * (lookup(p_.Clp, M) * p_hat + lookup(p_.Clr, M) * r_hat);
  c.Cn += u.Cn.scale * (lookup(p_.Cnp, M) * p_hat + lookup(p_.Cnr, M) * r_hat);
  c.Cm += u.Cm.scale * (lookup_one(kPitchDamping, 0, ma, 0.0) * q_hat);
  return c;
}

WingedBodyAeroCoefficients WingedBodyAero::coefficients(const AirData& air, const Eigen::Vector3d& omega_air_body_rad_s,
                                                        const SurfaceDeflections& deflections) const {
  Condition ma(air.mach, air.alpha_rad);
  return coefficients(ma, air, omega_air_body_rad_s, deflections);
}

WingedBodyAeroCoefficients WingedBodyAero::coefficients(Condition& ma, const AirData& air,
                                                        const Eigen::Vector3d& omega_air_body_rad_s,
                                                        const SurfaceDeflections& deflections) const {
  adopt(ma);
  const double V = std::max(air.airspeed_m_s, p_.min_airspeed_m_s);
  const double b_2V = p_.reference_span_m / (2.0 * V);
  const double c_2V = p_.reference_chord_m / (2.0 * V);
  return build_up(ma, air.beta_rad, omega_air_body_rad_s.x() * b_2V, omega_air_body_rad_s.y() * c_2V,
                  omega_air_body_rad_s.z() * b_2V, deflections);
}

WingedBodyAeroResult WingedBodyAero::evaluate(const AirData& air, const Eigen::Vector3d& omega_air_body_rad_s,
                                              const SurfaceDeflections& deflections,
                                              const Eigen::Vector3d& cm_body_m) const {
  Condition ma(air.mach, air.alpha_rad);
  return evaluate(ma, air, omega_air_body_rad_s, deflections, cm_body_m);
}

WingedBodyAeroResult WingedBodyAero::evaluate(Condition& ma, const AirData& air,
                                              const Eigen::Vector3d& omega_air_body_rad_s,
                                              const SurfaceDeflections& deflections,
                                              const Eigen::Vector3d& cm_body_m) const {
  WingedBodyAeroResult out;
  const WingedBodyAeroCoefficients& c = out.coefficients = coefficients(ma, air, omega_air_body_rad_s, deflections);
  const double qS = air.dynamic_pressure_Pa * p_.reference_area_m2;
  // Eq. 23: stability-axis force, then to body axes.
  const Eigen::Vector3d F_stability(-c.CD, c.CS, -c.CL);
  const Eigen::Matrix3d C_stability_to_body = C_body_to_stability(ma.alpha_rad_).transpose();
  out.loads.F_body_N = qS * (C_stability_to_body * F_stability);
  // Eq. 28-30 about the MRC, then transferred to the CM.
  const Eigen::Vector3d M_mrc_body(qS * p_.reference_span_m * c.Cl, qS * p_.reference_chord_m * c.Cm,
                                   qS * p_.reference_span_m * c.Cn);
  out.loads.M_cm_body_N_m = M_mrc_body + (p_.mrc_body_m - cm_body_m).cross(out.loads.F_body_N);
  return out;
}

double WingedBodyAero::cm_about_cm(double mach, double alpha_rad, const SurfaceDeflections& d,
                                   const Eigen::Vector3d& cm_body_m, double* CL, double* CD) const {
  Condition ma(mach, alpha_rad);
  adopt(ma);
  const WingedBodyAeroCoefficients c = build_up(ma, 0.0, 0.0, 0.0, 0.0, d);
  if (CL) *CL = c.CL;
  if (CD) *CD = c.CD;
  // Force coefficients in body axes (eq. 23 without q S) and their moment
  // about the CM: y component of (r_mrc - r_cm) x C_F, divided by c.
  const Eigen::Vector3d CF_body = C_body_to_stability(alpha_rad).transpose() * Eigen::Vector3d(-c.CD, c.CS, -c.CL);
  const Eigen::Vector3d arm_body_m = p_.mrc_body_m - cm_body_m;
  return c.Cm + arm_body_m.cross(CF_body).y() / p_.reference_chord_m;
}

WingedBodyLongitudinal WingedBodyAero::central_slopes(Group g, Condition& ma, double delta) const {
  // Along the deflection axis (2), times the coefficients' dispersion
  // scales; a 0-D (constant) table has none.
  const WingedBodyAeroUncertainty& u = p_.uncertainty;
  return {u.CL.scale * slope_one(g, 0, ma, delta, true), u.CD.scale * slope_one(g, 1, ma, delta, true),
          u.Cm.scale * slope_one(g, 2, ma, delta, true)};
}

double WingedBodyAero::pitch_moment_slope_about_cm(double alpha_rad, const WingedBodyLongitudinal& slope,
                                                   const Eigen::Vector3d& cm_body_m) const {
  // d/d(delta) of Cm + ((r_mrc - r_cm) x C_F).y / c, C_F = C_stability_to_body (-CD, CS, -CL):
  // the y component does not involve CS.
  const Eigen::Vector3d dCF_body = C_body_to_stability(alpha_rad).transpose() * Eigen::Vector3d(-slope.CD, 0.0, -slope.CL);
  const Eigen::Vector3d arm_body_m = p_.mrc_body_m - cm_body_m;
  return slope.Cm + arm_body_m.cross(dCF_body).y() / p_.reference_chord_m;
}

PitchControlDerivatives WingedBodyAero::pitch_control_slopes(double mach, double alpha_rad,
                                                             const SurfaceDeflections& d,
                                                             const Eigen::Vector3d& cm_body_m) const {
  Condition ma(mach, alpha_rad);
  return pitch_control_slopes(ma, d, cm_body_m);
}

PitchControlDerivatives WingedBodyAero::pitch_control_slopes(Condition& ma, const SurfaceDeflections& d,
                                                             const Eigen::Vector3d& cm_body_m) const {
  adopt(ma);
  PitchControlDerivatives out;
  // All four elevons together: k_e times the sum of each panel's slope (one
  // look-up set when they share a deflection, as at zero).
  const std::array<double, 4> elevons{d.inner_left_elevon_rad, d.inner_right_elevon_rad, d.outer_left_elevon_rad,
                                      d.outer_right_elevon_rad};
  WingedBodyLongitudinal e{0.0, 0.0, 0.0};
  const bool equal = elevons[1] == elevons[0] && elevons[2] == elevons[0] && elevons[3] == elevons[0];
  for (std::size_t i = 0; i < (equal ? 1U : 4U); ++i) {
    const WingedBodyLongitudinal s = central_slopes(kElevon, ma, elevons[i]);
    const double n = equal ? 4.0 : 1.0;
    e.CL += n * s.CL;
    e.CD += n * s.CD;
    e.Cm += n * s.Cm;
  }
  e.CL *= p_.elevon_panel_share;
  e.CD *= p_.elevon_panel_share;
  e.Cm *= p_.elevon_panel_share;
  out.dCm_d_elevon_per_rad = pitch_moment_slope_about_cm(ma.alpha_rad_, e, cm_body_m);
  out.dCm_d_body_flap_per_rad =
      pitch_moment_slope_about_cm(ma.alpha_rad_, central_slopes(kBodyFlap, ma, d.body_flap_rad), cm_body_m);
  return out;
}

PitchControlDerivatives WingedBodyAero::pitch_control(double mach, double alpha_rad,
                                                      const SurfaceDeflections& deflections,
                                                      const Eigen::Vector3d& cm_body_m) const {
  PitchControlDerivatives out = pitch_control_slopes(mach, alpha_rad, deflections, cm_body_m);
  out.Cm_cm = cm_about_cm(mach, alpha_rad, deflections, cm_body_m, &out.CL, &out.CD);
  return out;
}

SurfaceEffectiveness WingedBodyAero::surface_effectiveness(double mach, double alpha_rad) const {
  Condition ma(mach, alpha_rad);
  return surface_effectiveness(ma);
}

SurfaceEffectiveness WingedBodyAero::surface_effectiveness(Condition& ma) const {
  adopt(ma);
  SurfaceEffectiveness e;
  const WingedBodyAeroUncertainty& u = p_.uncertainty;
  e.dCl_d_aileron_per_rad = u.Cl.scale * lookup_one(kAileron, 2, ma, 0.0);
  e.dCn_d_rudder_per_rad = u.Cn.scale * lookup_one(kRudder, 1, ma, 0.0);
  e.dCm_d_speed_brake_per_rad = u.Cm.scale * slope_one(kSpeedBrake, 2, ma, 0.0, false);
  return e;
}

}  // namespace rlvsim
