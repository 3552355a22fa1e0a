// Closed-loop descent guidance (paper section 3.10, model/descent_guidance.h).
// Truth:
//  - the alpha(Mach) table returns its breakpoints and the linear blend between
//    them (hand);
//  - great-circle range and bearing along the equator and along a meridian,
//    where they are R dlambda / R dphi and 90 / 0 deg (spherical geometry);
//  - the kinetic part of the glide range against a numerical quadrature of the
//    equilibrium-glide equation dV/ds = -(g - V^2/r) / ((L/D) V), independent of
//    the closed form in the code;
//  - the bank law's stated behaviour on constructed cases (under-range: zero;
//    over-range: acos(R_go / s_glide), growing as the target nears, limited to
//    mu_max; load and heat-flux ramps scale it by hand-computed factors);
//  - the commanded attitude recovered by model/air_data (alpha = atan2(w, u),
//    beta = asin(v / V)) and the right wing's down component sin(mu) cos(gamma).
// Tolerances: 1e-12 for round-off on O(1) angles and unit vectors; 1e-9
// relative on ranges of ~1e5..1e6 m (round-off of asin/atan near 0 and of the
// haversine); 1e-7 relative for the quadrature (Simpson, 20000 intervals, error
// ~h^4 f'''' far below that).

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/air_data.h"
#include "model/descent_guidance.h"

using namespace rlvsim;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTol = 1e-12;        // round-off on O(1) angles
constexpr double kRangeRel = 1e-9;    // relative, great-circle round-off
constexpr double kQuadRel = 1e-7;     // relative, Simpson quadrature error

DescentGuidanceParameters params() {
  DescentGuidanceParameters p;
  p.alpha_rad = Table("alpha", {TableAxis{"mach", {1.0, 5.0}, EdgePolicy::kClamp}}, {10.0 * kDeg, 29.0 * kDeg});
  p.target_latitude_rad = 0.0;
  p.target_longitude_rad = 4.0 * kDeg;  // on the equator, 4 deg east
  return p;  // other members: the documented defaults (60 deg, 5 g, 30 W/cm^2, ...)
}

/// On the equator at longitude lon, flying due east level at V.
DescentGuidanceInputs state(double lon_deg, double altitude_m, double V, double lift_to_drag) {
  DescentGuidanceInputs in;
  in.latitude_rad = 0.0;
  in.longitude_rad = lon_deg * kDeg;
  in.altitude_m = altitude_m;
  in.v_ned_m_s = Eigen::Vector3d(0.0, V, 0.0);
  in.v_air_ned_m_s = in.v_ned_m_s;
  in.mach = 3.0;
  in.lift_to_drag = lift_to_drag;
  return in;
}

}  // namespace

TEST_CASE("the alpha schedule returns its breakpoints and blends linearly in Mach") {
  const DescentGuidance g(params());
  CHECK(std::abs(g.scheduled_alpha_rad(1.0) - 10.0 * kDeg) < kTol);
  CHECK(std::abs(g.scheduled_alpha_rad(5.0) - 29.0 * kDeg) < kTol);
  CHECK(std::abs(g.scheduled_alpha_rad(3.0) - 19.5 * kDeg) < kTol);  // hand: mean of 10 and 29
  CHECK(std::abs(g.scheduled_alpha_rad(7.0) - 29.0 * kDeg) < kTol);  // clamped
}

TEST_CASE("range and bearing to the target are R dlambda due east on the equator and R dphi due north on a meridian") {
  DescentGuidanceParameters p = params();
  const DescentGuidance g(p);
  const double R = p.earth_radius_m;
  CHECK(std::abs(g.range_to_go_m(0.0, 1.0 * kDeg) - R * 3.0 * kDeg) < kRangeRel * R * 3.0 * kDeg);
  CHECK(std::abs(g.bearing_to_target_rad(0.0, 1.0 * kDeg) - 90.0 * kDeg) < kTol);
  p.target_latitude_rad = 5.0 * kDeg;
  p.target_longitude_rad = 0.0;
  const DescentGuidance north(p);
  CHECK(std::abs(north.range_to_go_m(1.0 * kDeg, 0.0) - R * 4.0 * kDeg) < kRangeRel * R * 4.0 * kDeg);
  CHECK(std::abs(north.bearing_to_target_rad(1.0 * kDeg, 0.0)) < kTol);
}

TEST_CASE("the glide range is L/D times the height plus the equilibrium-glide range of the kinetic energy") {
  const DescentGuidanceParameters p = params();
  const DescentGuidance g(p);
  const double h = 40000.0, V = 1800.0, LD = 1.5;
  const double r = p.earth_radius_m + h;
  const double grav = p.gravity_m_s2 * std::pow(p.earth_radius_m / r, 2);
  // Simpson quadrature of s_kin = (L/D) int_0^V v / (g - v^2 / r) dv.
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double v = V * i / n;
    const double f = v / (grav - v * v / r);
    sum += (i == 0 || i == n) ? f : (i % 2 ? 4.0 * f : 2.0 * f);
  }
  const double s_kinetic = LD * sum * (V / n) / 3.0;
  const double expected = LD * h + s_kinetic;
  CHECK(std::abs(g.glide_range_m(h, V, LD) - expected) < kQuadRel * expected);
  // Low speed: (L/D) V^2 / 2g, the exact value exceeding it by the relative x/2 = 8e-7
  // (x = V^2/(g r) = 1.6e-6), inside the 1e-6 tolerance.
  const double v_low = 10.0;
  CHECK(std::abs(g.glide_range_m(0.0, v_low, LD) - LD * v_low * v_low / (2.0 * p.gravity_m_s2)) <
        1e-6 * LD * v_low * v_low / (2.0 * p.gravity_m_s2));
}

TEST_CASE("under-ranging the bank is zero and over-ranging it is acos(range to go / glide range)") {
  const DescentGuidance g(params());
  // 30 km, 1000 m/s, L/D 1.5 glides ~1.2e5 m; the target is 4 deg (445 km) east: under-range.
  const DescentGuidanceInputs far = state(0.0, 30000.0, 1000.0, 1.5);
  const DescentGuidanceCommand c_far = g.command(far, BankSide::kRight);
  REQUIRE(c_far.range_to_go_m > c_far.glide_range_m);
  CHECK(c_far.bank_rad == 0.0);
  CHECK(std::abs(c_far.alpha_rad - 19.5 * kDeg) < kTol);  // Mach 3, no load relief
  // Closer: from 3.2 deg east the target is 0.8 deg (89 km) away, over-ranging (acos(0.72) = 44 deg).
  const DescentGuidanceInputs near = state(3.2, 30000.0, 1000.0, 1.5);
  const DescentGuidanceCommand c_near = g.command(near, BankSide::kRight);
  REQUIRE(c_near.range_to_go_m < c_near.glide_range_m);
  const double expected = std::acos(c_near.range_to_go_m / c_near.glide_range_m);
  CHECK(std::abs(c_near.bank_rad - expected) < kTol);
  CHECK(c_near.bank_rad > 0.0);
  // Nearer still: a larger bank, until the 60 deg limit.
  const DescentGuidanceCommand c_nearer = g.command(state(3.4, 30000.0, 1000.0, 1.5), BankSide::kRight);
  CHECK(c_nearer.bank_rad < 60.0 * kDeg);
  CHECK(c_nearer.bank_rad > c_near.bank_rad);
  const DescentGuidanceCommand c_over = g.command(state(3.99, 30000.0, 1000.0, 1.5), BankSide::kRight);
  CHECK(std::abs(c_over.bank_rad - 60.0 * kDeg) < kTol);
  // The left side mirrors it.
  CHECK(std::abs(g.command(near, BankSide::kLeft).bank_rad + expected) < kTol);
  // The g-functions of the kinks: over_range > 0 here, < 0 far away; bank_limit < 0 at the limit.
  CHECK(g.switching_functions(near, BankSide::kRight).over_range > 0.0);
  CHECK(g.switching_functions(far, BankSide::kRight).over_range < 0.0);
  CHECK(g.switching_functions(near, BankSide::kRight).bank_limit > 0.0);
  CHECK(g.switching_functions(state(3.99, 30000.0, 1000.0, 1.5), BankSide::kRight).bank_limit < 0.0);
}

TEST_CASE("approaching the load limit reduces the bank and the alpha, approaching the heat-flux limit only the bank") {
  const DescentGuidance g(params());
  DescentGuidanceInputs in = state(3.2, 30000.0, 1000.0, 1.5);
  const double bank0 = g.command(in, BankSide::kRight).bank_rad;
  const double alpha0 = g.command(in, BankSide::kRight).alpha_rad;
  // Onset 0.8 * 5 g = 4 g: no change yet.
  in.load_factor = 4.0;
  CHECK(std::abs(g.command(in, BankSide::kRight).bank_rad - bank0) < kTol);
  // Halfway from onset to limit (4.5 g): bank halved, alpha lowered by half the 5 deg relief.
  in.load_factor = 4.5;
  CHECK(std::abs(g.command(in, BankSide::kRight).bank_rad - 0.5 * bank0) < kTol);
  CHECK(std::abs(g.command(in, BankSide::kRight).alpha_rad - (alpha0 - 2.5 * kDeg)) < kTol);
  CHECK(g.switching_functions(in, BankSide::kRight).load_onset > 0.0);
  CHECK(g.switching_functions(in, BankSide::kRight).load_limit < 0.0);
  // At the limit: wings level.
  in.load_factor = 5.0;
  CHECK(g.command(in, BankSide::kRight).bank_rad == 0.0);
  // Heat flux at its limit (3e5 W/m^2): wings level, alpha as scheduled.
  in.load_factor = 0.0;
  in.heat_flux_W_m2 = 3.0e5;
  CHECK(g.command(in, BankSide::kRight).bank_rad == 0.0);
  CHECK(std::abs(g.command(in, BankSide::kRight).alpha_rad - alpha0) < kTol);
}

TEST_CASE("a heading error turns the vehicle towards the target and the bank reversal fires past the dead band") {
  const DescentGuidance g(params());
  // Under-range (no energy bank), heading 5 deg left of the target (target on the right).
  DescentGuidanceInputs in = state(0.0, 30000.0, 1000.0, 1.5);
  const double heading = 85.0 * kDeg;
  in.v_ned_m_s = 1000.0 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  in.v_air_ned_m_s = in.v_ned_m_s;
  const DescentGuidanceCommand c = g.command(in, BankSide::kLeft);
  // Hand: bearing 90 deg on the equator eastwards, error +5 deg, gain 1 -> +5 deg (right).
  CHECK(std::abs(c.heading_error_rad - 5.0 * kDeg) < 1e-9);
  CHECK(std::abs(c.bank_rad - 5.0 * kDeg) < 1e-9);
  CHECK(g.bank_side_toward_target(in) == BankSide::kRight);
  // Banked left with the target 5 deg right: g = 10 - 5 = 5 deg > 0; at 12 deg right: < 0.
  CHECK(std::abs(g.g_bank_reversal(in, BankSide::kLeft) - 5.0 * kDeg) < 1e-9);
  const double heading2 = 78.0 * kDeg;
  in.v_ned_m_s = 1000.0 * Eigen::Vector3d(std::cos(heading2), std::sin(heading2), 0.0);
  CHECK(g.g_bank_reversal(in, BankSide::kLeft) < 0.0);
  CHECK(g.g_bank_reversal(in, BankSide::kRight) > 0.0);
}

TEST_CASE("the reversal lockout defers a reversal to T_rev after the last one and never brings one forward") {
  DescentGuidanceParameters p = params();
  p.min_reversal_interval_s = 30.0;
  const DescentGuidance locked(p);
  const DescentGuidance free(params());  // T_rev = 0: no lockout
  // Banked left, heading 78 deg with the target at 90 deg: 12 deg past the 10 deg dead band.
  DescentGuidanceInputs in = state(0.0, 30000.0, 1000.0, 1.5);
  const double heading = 78.0 * kDeg;
  in.v_ned_m_s = 1000.0 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  in.v_air_ned_m_s = in.v_ned_m_s;
  const DescentGuidanceCommand c = locked.command(in, BankSide::kLeft);
  const double g_heading = locked.g_bank_reversal(c, BankSide::kLeft);  // = 10 - 12 = -2 deg
  CHECK(std::abs(g_heading + 2.0 * kDeg) < 1e-9);
  // Last reversal at t = 100 s: at 110 s the lock holds g at 100 + 30 - 110 = 20 > 0 ...
  CHECK(locked.g_bank_reversal(c, BankSide::kLeft, 110.0, 100.0) == 20.0);
  // ... it falls through zero at 130 s, where the deferred reversal fires ...
  CHECK(locked.g_bank_reversal(c, BankSide::kLeft, 130.0, 100.0) == 0.0);
  // ... and after the lock the heading term alone decides.
  CHECK(locked.g_bank_reversal(c, BankSide::kLeft, 140.0, 100.0) == g_heading);
  // No reversal yet (-infinity), or no lockout: the heading term, bit for bit.
  CHECK(locked.g_bank_reversal(c, BankSide::kLeft, 5.0, -std::numeric_limits<double>::infinity()) == g_heading);
  CHECK(free.g_bank_reversal(c, BankSide::kLeft, 110.0, 100.0) == g_heading);
  // A heading inside the dead band is never brought forward by the lock's end.
  const DescentGuidanceCommand c_ok = locked.command(state(0.0, 30000.0, 1000.0, 1.5), BankSide::kLeft);
  CHECK(locked.g_bank_reversal(c_ok, BankSide::kLeft, 140.0, 100.0) > 0.0);
  p.min_reversal_interval_s = -1.0;
  CHECK_THROWS_WITH_AS(DescentGuidance{p}, doctest::Contains("min_reversal_interval_s"), std::invalid_argument);
}

TEST_CASE("the commanded attitude has the commanded alpha, zero sideslip and the bank about the velocity") {
  const double alpha = 20.0 * kDeg, bank = 30.0 * kDeg;
  // Heading east, descending 10 deg.
  const double gamma = -10.0 * kDeg;
  const Eigen::Vector3d v_ned = 1500.0 * Eigen::Vector3d(0.0, std::cos(gamma), -std::sin(gamma));
  const Eigen::Matrix3d C = DescentGuidance::C_ned_to_body(alpha, bank, v_ned);
  const AirData d = air_data_from_body_velocity(C * v_ned, 0.01, 300.0);
  CHECK(std::abs(d.alpha_rad - alpha) < kTol);
  CHECK(std::abs(d.beta_rad) < kTol);
  // Right wing down by sin(mu) cos(gamma) (positive bank = right wing down).
  const Eigen::Vector3d y_body_ned = C.transpose() * Eigen::Vector3d::UnitY();
  CHECK(std::abs(y_body_ned.z() - std::sin(bank) * std::cos(gamma)) < kTol);
  // Level northbound flight with no bank: body x = (cos alpha, 0, -sin alpha).
  const Eigen::Matrix3d C0 = DescentGuidance::C_ned_to_body(alpha, 0.0, Eigen::Vector3d(100.0, 0.0, 0.0));
  CHECK((C0.transpose() * Eigen::Vector3d::UnitX() - Eigen::Vector3d(std::cos(alpha), 0.0, -std::sin(alpha))).norm() < kTol);
}

TEST_CASE("parameters out of range are rejected, naming the parameter") {
  DescentGuidanceParameters p = params();
  p.max_bank_rad = 2.0;
  CHECK_THROWS_WITH_AS(DescentGuidance{p}, doctest::Contains("max_bank_rad"), std::invalid_argument);
  p = params();
  p.load_onset_fraction = 1.0;
  CHECK_THROWS_WITH_AS(DescentGuidance{p}, doctest::Contains("load_onset_fraction"), std::invalid_argument);
}

TEST_CASE("range, bearing and the bank-reversal g are those of the formulas with a call at each use, bit for bit") {
  // The law takes the sines and cosines of the target latitude and the bank
  // limit once, and of the current latitude once for range and bearing; the
  // values must be those of the formulas as first written (the same functions
  // of the same arguments in the same order). A target off the equator so
  // that every term is non-trivial (the WBRV's, config/wbrv: 11.5 deg N, 85 deg E).
  DescentGuidanceParameters p = params();
  p.target_latitude_rad = 11.5 * kDeg;
  p.target_longitude_rad = 85.0 * kDeg;
  const DescentGuidance g(p);
  const double phi_t = p.target_latitude_rad, lambda_t = p.target_longitude_rad;
  const auto hav = [](double x) { return std::sin(0.5 * x) * std::sin(0.5 * x); };
  int compared = 0;
  for (double lat = 5.0; lat <= 20.0; lat += 0.83) {
    for (double lon = 78.0; lon <= 92.0; lon += 0.71) {
      const double phi = lat * kDeg, lambda = lon * kDeg;
      const double h = hav(phi_t - phi) + std::cos(phi) * std::cos(phi_t) * hav(lambda_t - lambda);
      const double range = 2.0 * p.earth_radius_m * std::asin(std::sqrt(std::clamp(h, 0.0, 1.0)));
      const double dl = lambda_t - lambda;
      const double bearing = std::atan2(std::sin(dl) * std::cos(phi_t),
                                        std::cos(phi) * std::sin(phi_t) - std::sin(phi) * std::cos(phi_t) * std::cos(dl));
      CHECK(g.range_to_go_m(phi, lambda) == range);
      CHECK(g.bearing_to_target_rad(phi, lambda) == bearing);
      DescentGuidanceInputs in = state(0.0, 40e3, 2000.0, 2.0);
      in.latitude_rad = phi;
      in.longitude_rad = lambda;
      in.v_ned_m_s = Eigen::Vector3d(-800.0, 1500.0, 100.0);  // heading ~118 deg, descending
      in.v_air_ned_m_s = in.v_ned_m_s;
      for (const BankSide side : {BankSide::kLeft, BankSide::kRight}) {
        const DescentGuidanceCommand c = g.command(in, side);
        CHECK(c.range_to_go_m == range);
        CHECK(c.bearing_to_target_rad == bearing);
        CHECK(g.heading_error_rad(phi, lambda, in.v_ned_m_s) == c.heading_error_rad);  // the root functions' path
        CHECK(g.g_bank_reversal(c, side) == g.g_bank_reversal(in, side));
        const DescentGuidanceSwitches sw = g.switching_functions(in, side);
        CHECK(sw.bank_limit == c.range_to_go_m - c.glide_range_m * std::cos(p.max_bank_rad));
      }
      ++compared;
    }
  }
  CHECK(compared > 300);
}
