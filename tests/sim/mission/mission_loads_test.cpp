// Validates the look-up sharing of MissionLoads: winged_body_flight() (the
// loads, the zero-deflection loads of the trim feedforward and the control
// effectiveness at one WingedBodyAero::Condition) and the outer-elevon roll
// moment of stack() (two lateral build-ups at one condition). Both are
// faster routes to numbers the separate calls give, so the truth is those
// calls, bit for bit (NaN == NaN). The winged body is the shipped
// config/wbrv/aero data; the stack's aerodynamics are left at their
// defaults (zero), so the stack's roll moment is the elevons' alone.

#include "sim/mission/mission_loads.h"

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

LiftoffNodalAeroParameters one_node() {
  LiftoffNodalAeroParameters p;
  p.nodes.resize(1);
  return p;
}

void check_same(const AeroLoads& a, const AeroLoads& b) {
  for (int k = 0; k < 3; ++k) {
    CHECK(same_bits_or_both_nan(a.F_body_N[k], b.F_body_N[k]));
    CHECK(same_bits_or_both_nan(a.M_cm_body_N_m[k], b.M_cm_body_N_m[k]));
  }
}

void check_same(const ControlEffectiveness& a, const ControlEffectiveness& b) {
  CHECK(same_bits_or_both_nan(a.fin_pitch, b.fin_pitch));
  CHECK(same_bits_or_both_nan(a.fin_yaw, b.fin_yaw));
  CHECK(same_bits_or_both_nan(a.sitvc_pitch, b.sitvc_pitch));
  CHECK(same_bits_or_both_nan(a.sitvc_yaw, b.sitvc_yaw));
  CHECK(same_bits_or_both_nan(a.body_flap_pitch, b.body_flap_pitch));
  CHECK(same_bits_or_both_nan(a.speed_brake_pitch, b.speed_brake_pitch));
  CHECK(same_bits_or_both_nan(a.inner_elevon_pitch, b.inner_elevon_pitch));
  CHECK(same_bits_or_both_nan(a.outer_elevon_pitch, b.outer_elevon_pitch));
  CHECK(same_bits_or_both_nan(a.outer_elevon_roll, b.outer_elevon_roll));
  CHECK(same_bits_or_both_nan(a.rudder_yaw, b.rudder_yaw));
}

struct Fixture {
  MissionConfig mission;
  AscentAero small_alpha{AscentAeroParameters{}};
  LiftoffNodalAero liftoff{one_node()};
  WingedBodyAero winged_body = shipped_winged_body_aero();
  MissionLoads loads{mission, small_alpha, liftoff, winged_body};
};

AirData air_at(double mach, double alpha_deg, double beta_deg) {
  AirData a;
  a.mach = mach;
  a.alpha_rad = alpha_deg * kRadPerDeg;
  a.beta_rad = beta_deg * kRadPerDeg;
  a.airspeed_m_s = 300.0 * mach;
  a.dynamic_pressure_Pa = 8000.0;
  return a;
}

SurfaceCommands commands(double k) {
  SurfaceCommands d;
  d.inner_elevon_left_rad = -3.1 * k * kRadPerDeg;
  d.inner_elevon_right_rad = 2.2 * k * kRadPerDeg;
  d.outer_elevon_left_rad = -5.0 * k * kRadPerDeg;  // an elevon breakpoint
  d.outer_elevon_right_rad = 4.0 * k * kRadPerDeg;
  d.body_flap_rad = 6.5 * k * kRadPerDeg;
  d.rudder_left_rad = -2.0 * k * kRadPerDeg;
  d.rudder_right_rad = 5.5 * k * kRadPerDeg;  // flare 3.75 k deg: the speed brake open
  return d;
}

// Conditions between and on breakpoints, beyond the grid ends, and one NaN Mach.
const std::array<std::array<double, 3>, 6> kConditions{
    {{0.1, -12.0, 0.0}, {0.25, -10.0, 1.5}, {0.9, 7.3, -2.0}, {2.3, 29.5, -0.7}, {7.7, 50.0, 0.0}, {std::nan(""), 10.0, 1.0}}};

}  // namespace

TEST_CASE("winged_body_flight equals the loads, the zero-deflection loads and the effectiveness called apart") {
  const Fixture f;
  const Eigen::Vector3d omega(0.02, -0.01, 0.03);
  const Eigen::Vector3d cm = f.winged_body.parameters().mrc_body_m + Eigen::Vector3d(0.2, 0.0, 0.05);
  for (const auto& c : kConditions) {
    const AirData air = air_at(c[0], c[1], c[2]);
    for (double k : {0.0, 1.0, -2.0}) {
      INFO("mach " << c[0] << " alpha " << c[1] << " commands x" << k);
      const SurfaceCommands d = commands(k);
      const WingedBodyFlightLoads all = f.loads.winged_body_flight(air, omega, d, cm);
      check_same(all.loads, f.loads.winged_body(air, omega, d, cm));
      check_same(all.loads_at_zero_deflections, f.winged_body.evaluate(air, omega, SurfaceDeflections{}, cm).loads);
      check_same(all.effectiveness, f.loads.effectiveness(false, air, cm, 0.0, 0.0));
    }
  }
}

TEST_CASE("the stack's outer-elevon roll moment is the difference of the two lateral build-ups") {
  const Fixture f;
  const WingedBodyAeroParameters& wb = f.winged_body.parameters();
  const Eigen::Vector3d cm(-9.0, 0.0, 0.0);
  for (const auto& c : kConditions) {
    const AirData air = air_at(c[0], c[1], c[2]);
    for (double k : {0.0, 1.0, -2.0}) {
      INFO("mach " << c[0] << " alpha " << c[1] << " commands x" << k);
      SurfaceCommands d = commands(k);
      SurfaceDeflections roll_only;
      roll_only.outer_left_elevon_rad = d.outer_elevon_left_rad;
      roll_only.outer_right_elevon_rad = d.outer_elevon_right_rad;
      const double dCl = k == 0.0 ? 0.0
                                  : f.winged_body.lateral(air.mach, air.alpha_rad, air.beta_rad, roll_only).Cl -
                                        f.winged_body.lateral(air.mach, air.alpha_rad, air.beta_rad, SurfaceDeflections{}).Cl;
      const double RM = air.dynamic_pressure_Pa * wb.reference_area_m2 * wb.reference_span_m * dCl;
      const AeroLoads body =
          ascent_aero_loads(AscentAeroMode::kSmallAlpha, f.liftoff, f.small_alpha, air, cm, RM);
      const StackLoads stack = f.loads.stack(AscentAeroMode::kSmallAlpha, air, cm, d);
      // No fin deflection: the fins add zero forces and moments.
      CHECK(same_bits_or_both_nan(stack.total.M_cm_body_N_m.x(), body.M_cm_body_N_m.x() + stack.fins.M_cm_body_N_m.x()));
      CHECK(same_bits_or_both_nan(stack.total.M_cm_body_N_m.y(), body.M_cm_body_N_m.y() + stack.fins.M_cm_body_N_m.y()));
      CHECK(same_bits_or_both_nan(stack.total.F_body_N.z(), body.F_body_N.z() + stack.fins.F_body_N.z()));
    }
  }
}

}  // namespace rlvsim
