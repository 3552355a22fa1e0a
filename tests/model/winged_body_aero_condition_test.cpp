// Validates the look-up sharing of WingedBodyAero: a Condition shared by
// several calls, and the tables held at zero deflection (TableSlice) that
// the trim, L/D and control derivatives use. Both are faster routes to the
// same numbers, so the truth is exact (bit for bit, NaN == NaN):
// - calls on one shared Condition, in any order, against the same calls
//   each on a fresh condition (the (mach, alpha) overloads);
// - at zero deflections, the model against the plain Table look-ups in the
//   build-up's own order of operations (eq. 24, 25, 28; the effectiveness
//   of winged_body_aero.h), and its slopes against those at -0.0 deflection,
//   which take the full 3-D path (a slope's faces do not depend on the sign
//   of a zero; a value's may, by a signed zero only, so values at -0.0 are
//   compared with ==).
// The model is built from the shipped config/wbrv/aero data (in the repository).

#include "model/winged_body_aero.h"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>


#include "tests/same_bits.h"
#include "tests/shipped_winged_body.h"

namespace rlvsim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
using test::same_bits_or_both_nan;
using test::shipped_winged_body_aero;
using test::shipped_winged_body_config;

AirData air_at(double mach, double alpha_deg, double beta_deg) {
  AirData a;
  a.mach = mach;
  a.alpha_rad = alpha_deg * kRadPerDeg;
  a.beta_rad = beta_deg * kRadPerDeg;
  a.airspeed_m_s = 300.0 * mach;
  a.dynamic_pressure_Pa = 8000.0;
  return a;
}

void check_same(const AeroLoads& a, const AeroLoads& b) {
  for (int k = 0; k < 3; ++k) {
    CHECK(same_bits_or_both_nan(a.F_body_N[k], b.F_body_N[k]));
    CHECK(same_bits_or_both_nan(a.M_cm_body_N_m[k], b.M_cm_body_N_m[k]));
  }
}

/// Flight conditions between and on breakpoints (Mach 0.25 and alpha -10 deg
/// are grid ends, Mach 0.1 and 50 deg beyond them), one NaN Mach.
const std::array<std::array<double, 3>, 8> kConditions{{{0.1, -12.0, 0.0},
                                                         {0.25, -10.0, 1.5},
                                                         {0.9, 7.3, -2.0},
                                                         {1.2, 20.0, 0.4},
                                                         {2.3, 29.5, -0.7},
                                                         {5.0, 40.0, 3.0},
                                                         {7.7, 50.0, 0.0},
                                                         {std::nan(""), 10.0, 1.0}}};

SurfaceDeflections flown_deflections(double k) {
  SurfaceDeflections d;
  d.inner_left_elevon_rad = -3.1 * k * kRadPerDeg;
  d.inner_right_elevon_rad = 2.2 * k * kRadPerDeg;
  d.outer_left_elevon_rad = -5.0 * k * kRadPerDeg;  // a breakpoint
  d.outer_right_elevon_rad = 4.0 * k * kRadPerDeg;
  d.body_flap_rad = 6.5 * k * kRadPerDeg;
  d.left_rudder_rad = d.right_rudder_rad = 1.3 * k * kRadPerDeg;
  d.speed_brake_rad = 15.0 * k * kRadPerDeg;  // a breakpoint
  return d;
}

}  // namespace

TEST_CASE("calls on one shared Condition equal the same calls each at a fresh condition, bit for bit") {
  const WingedBodyAero model = shipped_winged_body_aero();
  const Eigen::Vector3d omega(0.02, -0.01, 0.03);
  const Eigen::Vector3d cm = model.parameters().mrc_body_m + Eigen::Vector3d(0.2, 0.0, 0.05);
  for (const auto& condition : kConditions) {
    // Plain names, not a structured binding: clang 14 cannot capture those in INFO's lambda.
    const double mach = condition[0], alpha_deg = condition[1], beta_deg = condition[2];
    const AirData air = air_at(mach, alpha_deg, beta_deg);
    for (double k : {0.0, 1.0, -2.0}) {
      const SurfaceDeflections d = flown_deflections(k);
      INFO("mach " << mach << " alpha " << alpha_deg << " deflections x" << k);
      WingedBodyAero::Condition at(air.mach, air.alpha_rad);
      CHECK(same_bits_or_both_nan(at.mach(), air.mach));
      // The descent's order: loads, trim at zero deflections, effectiveness; then the rest.
      check_same(model.evaluate(at, air, omega, d, cm).loads, model.evaluate(air, omega, d, cm).loads);
      check_same(model.evaluate(at, air, omega, SurfaceDeflections{}, cm).loads,
                 model.evaluate(air, omega, SurfaceDeflections{}, cm).loads);
      const SurfaceEffectiveness e = model.surface_effectiveness(at);
      const SurfaceEffectiveness e0 = model.surface_effectiveness(air.mach, air.alpha_rad);
      CHECK(same_bits_or_both_nan(e.dCl_d_aileron_per_rad, e0.dCl_d_aileron_per_rad));
      CHECK(same_bits_or_both_nan(e.dCn_d_rudder_per_rad, e0.dCn_d_rudder_per_rad));
      CHECK(same_bits_or_both_nan(e.dCm_d_speed_brake_per_rad, e0.dCm_d_speed_brake_per_rad));
      for (const SurfaceDeflections& s : {SurfaceDeflections{}, d}) {
        const PitchControlDerivatives p = model.pitch_control_slopes(at, s, cm);
        const PitchControlDerivatives p0 = model.pitch_control_slopes(air.mach, air.alpha_rad, s, cm);
        CHECK(same_bits_or_both_nan(p.dCm_d_elevon_per_rad, p0.dCm_d_elevon_per_rad));
        CHECK(same_bits_or_both_nan(p.dCm_d_body_flap_per_rad, p0.dCm_d_body_flap_per_rad));
        const WingedBodyLongitudinal lon = model.longitudinal(at, s);
        const WingedBodyLongitudinal lon0 = model.longitudinal(air.mach, air.alpha_rad, s);
        CHECK(same_bits_or_both_nan(lon.CL, lon0.CL));
        CHECK(same_bits_or_both_nan(lon.CD, lon0.CD));
        CHECK(same_bits_or_both_nan(lon.Cm, lon0.Cm));
        const WingedBodyLateral lat = model.lateral(at, air.beta_rad, s);
        const WingedBodyLateral lat0 = model.lateral(air.mach, air.alpha_rad, air.beta_rad, s);
        CHECK(same_bits_or_both_nan(lat.CS, lat0.CS));
        CHECK(same_bits_or_both_nan(lat.Cn, lat0.Cn));
        CHECK(same_bits_or_both_nan(lat.Cl, lat0.Cl));
      }
      // The same condition used with another model forgets the first model's look-ups.
      const WingedBodyAero no_brake = shipped_winged_body_aero(shipped_winged_body_config({{"speed_brake", "none"}}));
      const WingedBodyLongitudinal other = no_brake.longitudinal(at, d);
      const WingedBodyLongitudinal other0 = no_brake.longitudinal(air.mach, air.alpha_rad, d);
      CHECK(same_bits_or_both_nan(other.CL, other0.CL));
      CHECK(same_bits_or_both_nan(other.Cm, other0.Cm));
    }
  }
}

TEST_CASE("at zero deflections the build-up and the derivatives are the plain table look-ups, bit for bit") {
  const WingedBodyAero model = shipped_winged_body_aero();
  const WingedBodyAeroParameters& p = model.parameters();
  const WingedBodyAeroUncertainty& u = p.uncertainty;
  for (const auto& condition : kConditions) {
    const double mach = condition[0], alpha_deg = condition[1], beta_deg = condition[2];
    const double a = alpha_deg * kRadPerDeg;
    INFO("mach " << mach << " alpha " << alpha_deg);
    // Eq. 24, 25, 28 in the order of WingedBodyAero::longitudinal: four equal panels at 0.
    const auto expected = [&](const Table& basic, const Table& elevon, const Table& flap, const Table& brake) {
      double panels = 0.0;
      for (int i = 0; i < 4; ++i) panels += elevon.at(mach, a, 0.0);
      return basic.at(mach, a) + p.elevon_panel_share * panels + flap.at(mach, a, 0.0) + brake.at(mach, a, 0.0);
    };
    const WingedBodyLongitudinal lon = model.longitudinal(mach, a, SurfaceDeflections{});
    CHECK(same_bits_or_both_nan(lon.CL, u.CL.apply(expected(p.basic.CL, p.elevon.CL, p.body_flap.CL, p.speed_brake.CL))));
    CHECK(same_bits_or_both_nan(lon.CD, u.CD.apply(expected(p.basic.CD, p.elevon.CD, p.body_flap.CD, p.speed_brake.CD))));
    CHECK(same_bits_or_both_nan(lon.Cm, u.Cm.apply(expected(p.basic.Cm, p.elevon.Cm, p.body_flap.Cm, p.speed_brake.Cm))));

    const SurfaceEffectiveness e = model.surface_effectiveness(mach, a);
    const std::array<double, 3> x{mach, a, 0.0};
    CHECK(same_bits_or_both_nan(e.dCl_d_aileron_per_rad, u.Cl.scale * p.aileron_per_rad.Cl.at(mach, a, 0.0)));
    CHECK(same_bits_or_both_nan(e.dCn_d_rudder_per_rad, u.Cn.scale * p.rudder_per_rad.Cn.at(mach, a, 0.0)));
    CHECK(same_bits_or_both_nan(e.dCm_d_speed_brake_per_rad, u.Cm.scale * p.speed_brake.Cm.right_slope(x, 2)));

    // The slopes at +0 (slices) and at -0 (the full 3-D path) are the same numbers.
    SurfaceDeflections minus_zero;
    minus_zero.inner_left_elevon_rad = minus_zero.inner_right_elevon_rad = minus_zero.outer_left_elevon_rad =
        minus_zero.outer_right_elevon_rad = minus_zero.body_flap_rad = -0.0;
    const Eigen::Vector3d cm = p.mrc_body_m + Eigen::Vector3d(0.2, 0.0, 0.05);
    const PitchControlDerivatives plus = model.pitch_control_slopes(mach, a, SurfaceDeflections{}, cm);
    const PitchControlDerivatives minus = model.pitch_control_slopes(mach, a, minus_zero, cm);
    CHECK(same_bits_or_both_nan(plus.dCm_d_elevon_per_rad, minus.dCm_d_elevon_per_rad));
    CHECK(same_bits_or_both_nan(plus.dCm_d_body_flap_per_rad, minus.dCm_d_body_flap_per_rad));
    // Values at -0 differ from those at +0 by the sign of a zero at most.
    const WingedBodyLateral lat_plus = model.lateral(mach, a, beta_deg * kRadPerDeg, SurfaceDeflections{});
    minus_zero.speed_brake_rad = -0.0;
    const WingedBodyLateral lat_minus = model.lateral(mach, a, beta_deg * kRadPerDeg, minus_zero);
    if (!std::isnan(mach)) {
      CHECK(lat_plus.CS == lat_minus.CS);
      CHECK(lat_plus.Cn == lat_minus.Cn);
      CHECK(lat_plus.Cl == lat_minus.Cl);
    } else {
      CHECK(std::isnan(lat_plus.Cl));
      CHECK(std::isnan(lat_minus.Cl));
    }
  }
}

}  // namespace rlvsim
