#include "model/descent_guidance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/rotation.h"

namespace rlvsim {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("DescentGuidance: " + what);
}

double ramp01(double x) { return std::clamp(x, 0.0, 1.0); }

double haversine(double angle_rad) {
  const double s = std::sin(0.5 * angle_rad);
  return s * s;
}

}  // namespace

DescentGuidance::DescentGuidance(DescentGuidanceParameters parameters) : p_(std::move(parameters)) {
  constexpr double kHalfPi = std::numbers::pi / 2;
  require(p_.alpha_rad.dimensions() == 1, "alpha_rad (table \"" + p_.alpha_rad.name() +
                                              "\") must have 1 axis (Mach)");
  require(std::abs(p_.target_latitude_rad) <= kHalfPi, "target_latitude_rad must be within [-pi/2, pi/2]");
  require(std::isfinite(p_.target_longitude_rad), "target_longitude_rad must be finite");
  require(p_.earth_radius_m > 0.0, "earth_radius_m must be > 0");
  require(p_.gravity_m_s2 > 0.0, "gravity_m_s2 must be > 0");
  require(p_.max_bank_rad > 0.0 && p_.max_bank_rad < kHalfPi, "max_bank_rad must be in (0, pi/2)");
  require(p_.heading_gain >= 0.0, "heading_gain must be >= 0");
  require(p_.max_heading_bank_rad >= 0.0 && p_.max_heading_bank_rad <= p_.max_bank_rad,
          "max_heading_bank_rad must be in [0, max_bank_rad]");
  require(p_.reversal_deadband_rad > 0.0 && p_.reversal_deadband_rad < std::numbers::pi,
          "reversal_deadband_rad must be in (0, pi)");
  require(p_.min_reversal_interval_s >= 0.0 && std::isfinite(p_.min_reversal_interval_s),
          "min_reversal_interval_s must be finite and >= 0");
  require(p_.max_load_factor > 0.0, "max_load_factor must be > 0");
  require(p_.load_onset_fraction >= 0.0 && p_.load_onset_fraction < 1.0, "load_onset_fraction must be in [0, 1)");
  require(p_.max_heat_flux_W_m2 > 0.0, "max_heat_flux_W_m2 must be > 0");
  require(p_.heat_flux_onset_fraction >= 0.0 && p_.heat_flux_onset_fraction < 1.0,
          "heat_flux_onset_fraction must be in [0, 1)");
  require(p_.alpha_relief_rad >= 0.0, "alpha_relief_rad must be >= 0");
  require(p_.max_speed_ratio > 0.0 && p_.max_speed_ratio < 1.0, "max_speed_ratio must be in (0, 1)");
  sin_target_latitude_ = std::sin(p_.target_latitude_rad);
  cos_target_latitude_ = std::cos(p_.target_latitude_rad);
  cos_max_bank_ = std::cos(p_.max_bank_rad);
}

double DescentGuidance::range_to_go_m(double latitude_rad, double longitude_rad) const {
  return range_to_go_m(latitude_rad, longitude_rad, std::cos(latitude_rad));
}

double DescentGuidance::range_to_go_m(double latitude_rad, double longitude_rad, double cos_latitude) const {
  const double h = haversine(p_.target_latitude_rad - latitude_rad) +
                   cos_latitude * cos_target_latitude_ * haversine(p_.target_longitude_rad - longitude_rad);
  return 2.0 * p_.earth_radius_m * std::asin(std::sqrt(std::clamp(h, 0.0, 1.0)));
}

double DescentGuidance::bearing_to_target_rad(double latitude_rad, double longitude_rad) const {
  return bearing_to_target_rad(longitude_rad, std::sin(latitude_rad), std::cos(latitude_rad));
}

double DescentGuidance::bearing_to_target_rad(double longitude_rad, double sin_latitude, double cos_latitude) const {
  const double dl = p_.target_longitude_rad - longitude_rad;
  return std::atan2(std::sin(dl) * cos_target_latitude_,
                    cos_latitude * sin_target_latitude_ - sin_latitude * cos_target_latitude_ * std::cos(dl));
}

double DescentGuidance::heading_error_rad(double bearing_rad, const Eigen::Vector3d& v_ned_m_s) {
  const double heading_rad = std::atan2(v_ned_m_s.y(), v_ned_m_s.x());
  return wrap_angle_difference(bearing_rad, heading_rad);
}

double DescentGuidance::heading_error_rad(double latitude_rad, double longitude_rad,
                                          const Eigen::Vector3d& v_ned_m_s) const {
  return heading_error_rad(bearing_to_target_rad(latitude_rad, longitude_rad), v_ned_m_s);
}

double DescentGuidance::glide_range_m(double altitude_m, double speed_m_s, double lift_to_drag) const {
  const double r = p_.earth_radius_m + altitude_m;
  const double g = p_.gravity_m_s2 * (p_.earth_radius_m / r) * (p_.earth_radius_m / r);
  const double x = std::min(speed_m_s * speed_m_s / (g * r), p_.max_speed_ratio);
  return lift_to_drag * (altitude_m - 0.5 * r * std::log1p(-x));
}

DescentGuidance::Signals DescentGuidance::signals(const DescentGuidanceInputs& in) const {
  Signals s{};
  const double sin_latitude = std::sin(in.latitude_rad), cos_latitude = std::cos(in.latitude_rad);
  s.range_to_go_m = range_to_go_m(in.latitude_rad, in.longitude_rad, cos_latitude);
  s.glide_range_m = glide_range_m(in.altitude_m, in.v_ned_m_s.norm(), in.lift_to_drag);
  s.bearing_rad = bearing_to_target_rad(in.longitude_rad, sin_latitude, cos_latitude);
  s.heading_error_rad = heading_error_rad(s.bearing_rad, in.v_ned_m_s);
  const double n_on = p_.load_onset_fraction * p_.max_load_factor;
  s.load_ramp = ramp01((in.load_factor - n_on) / (p_.max_load_factor - n_on));
  const double q_on = p_.heat_flux_onset_fraction * p_.max_heat_flux_W_m2;
  s.heat_ramp = ramp01((in.heat_flux_W_m2 - q_on) / (p_.max_heat_flux_W_m2 - q_on));
  return s;
}

DescentGuidanceCommand DescentGuidance::command(const DescentGuidanceInputs& in, BankSide side) const {
  const Signals s = signals(in);
  // Energy bank: acos of the range ratio, zero while under-ranging.
  double mu_energy = 0.0;
  if (s.glide_range_m > 0.0) {
    const double ratio = std::clamp(s.range_to_go_m / s.glide_range_m, cos_max_bank_, 1.0);
    mu_energy = std::acos(ratio);
  }
  const double mu_heading =
      std::clamp(p_.heading_gain * s.heading_error_rad, -p_.max_heading_bank_rad, p_.max_heading_bank_rad);
  const double sign = side == BankSide::kRight ? 1.0 : -1.0;
  const double limit = 1.0 - std::max(s.load_ramp, s.heat_ramp);

  DescentGuidanceCommand c;
  c.bank_rad = limit * std::clamp(sign * mu_energy + mu_heading, -p_.max_bank_rad, p_.max_bank_rad);
  c.alpha_rad = p_.alpha_rad.at(in.mach) - s.load_ramp * p_.alpha_relief_rad;
  c.C_ned_to_body = C_ned_to_body(c.alpha_rad, c.bank_rad, in.v_air_ned_m_s);
  c.range_to_go_m = s.range_to_go_m;
  c.glide_range_m = s.glide_range_m;
  c.bearing_to_target_rad = s.bearing_rad;
  c.heading_error_rad = s.heading_error_rad;
  c.limit_factor = limit;
  return c;
}

double DescentGuidance::g_bank_reversal(double heading_error_rad, BankSide side) const {
  const double sign = side == BankSide::kRight ? 1.0 : -1.0;
  return p_.reversal_deadband_rad + sign * heading_error_rad;
}

double DescentGuidance::g_bank_reversal(const DescentGuidanceInputs& in, BankSide side) const {
  return g_bank_reversal(signals(in).heading_error_rad, side);
}

double DescentGuidance::g_bank_reversal(const DescentGuidanceCommand& command, BankSide side) const {
  return g_bank_reversal(command.heading_error_rad, side);
}

double DescentGuidance::g_bank_reversal(const DescentGuidanceCommand& command, BankSide side, double t_s,
                                        double last_reversal_s) const {
  const double g = g_bank_reversal(command.heading_error_rad, side);
  if (p_.min_reversal_interval_s <= 0.0) return g;
  return std::max(g, last_reversal_s + p_.min_reversal_interval_s - t_s);
}

DescentGuidanceSwitches DescentGuidance::switching_functions(const DescentGuidanceInputs& in,
                                                             BankSide side) const {
  const Signals s = signals(in);
  DescentGuidanceSwitches g;
  g.bank_reversal = g_bank_reversal(s.heading_error_rad, side);
  g.over_range = s.glide_range_m - s.range_to_go_m;
  g.bank_limit = s.range_to_go_m - s.glide_range_m * cos_max_bank_;
  g.load_onset = in.load_factor - p_.load_onset_fraction * p_.max_load_factor;
  g.load_limit = in.load_factor - p_.max_load_factor;
  g.heat_onset = in.heat_flux_W_m2 - p_.heat_flux_onset_fraction * p_.max_heat_flux_W_m2;
  g.heat_limit = in.heat_flux_W_m2 - p_.max_heat_flux_W_m2;
  return g;
}

BankSide DescentGuidance::bank_side_toward_target(const DescentGuidanceInputs& in) const {
  return g_bank_reversal(in, BankSide::kRight) >= p_.reversal_deadband_rad ? BankSide::kRight : BankSide::kLeft;
}

Eigen::Matrix3d DescentGuidance::C_ned_to_body(double alpha_rad, double bank_rad, const Eigen::Vector3d& v_ned_m_s) {
  const double gamma_rad = std::atan2(-v_ned_m_s.z(), std::hypot(v_ned_m_s.x(), v_ned_m_s.y()));
  const double chi_rad = std::atan2(v_ned_m_s.y(), v_ned_m_s.x());
  return frame_rotation(2, alpha_rad) * frame_rotation(1, bank_rad) * frame_rotation(2, gamma_rad) *
         frame_rotation(3, chi_rad);
}

}  // namespace rlvsim
