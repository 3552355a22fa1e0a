// Validates the motor and mass-properties dispersions: the thrust and
// burn-rate scales of SolidMotor (model/solid_motor.h) and the CG offset,
// inertia scale and time scale of MassProperties (model/mass_properties.h),
// with their config keys (sim/config/propulsion_config.h).
//
// Truth: a synthetic motor whose integrals are known by hand (a trapezoid of
// thrust: 0 -> 1000 N in 2 s, 1000 N to 8 s, -> 0 N at 10 s: I0 = 8000 N s;
// propellant flow 4 kg/s throughout: 40 kg), the definitions
// F(t) = s k F0(k t), mdot(t) = k mdot0(k t), t_burn = T0 / k, and a
// two-row mass table whose values at any key are the linear blend.
// Tolerances: kRoundoff, relative, a few operations on O(1e3) numbers.

#include <doctest/doctest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "model/mass_properties.h"
#include "model/solid_motor.h"
#include "sim/config/propulsion_config.h"

namespace rlvsim {
namespace {

constexpr double kRoundoff = 1e-12;

SolidMotorParameters trapezoid_motor(double thrust_scale, double burn_rate_scale) {
  SolidMotorParameters p;
  p.table.burn_time_s = {0.0, 2.0, 8.0, 10.0};
  p.table.thrust_vac_N = {0.0, 1000.0, 1000.0, 0.0};
  p.table.mdot_propellant_kg_s = {4.0, 4.0, 4.0, 4.0};
  p.table.mdot_consumable_kg_s = {0.0, 0.0, 0.0, 0.0};
  p.table.propellant_mass_kg = {40.0, 32.0, 8.0, 0.0};
  p.table.consumable_mass_kg = {0.0, 0.0, 0.0, 0.0};
  p.thrust_scale = thrust_scale;
  p.burn_rate_scale = burn_rate_scale;
  return p;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

SolidMotorOutput at(const SolidMotor& m, double t) {
  SolidMotorInput in;
  in.burn_time_s = t;
  return m.evaluate(in);
}

}  // namespace

TEST_CASE("The burn-rate scale shortens the burn and raises the thrust, keeping the total impulse") {
  const double s = 1.02, k = 1.25;
  const SolidMotor nominal(trapezoid_motor(1.0, 1.0));
  const SolidMotor m(trapezoid_motor(s, k));
  CHECK(rel(m.burn_time_s(), 10.0 / k) <= kRoundoff);
  CHECK(m.g_burnout(10.0 / k) == doctest::Approx(0.0).epsilon(1e-15).scale(1.0));
  CHECK(m.g_burnout(0.99 * 10.0 / k) > 0.0);
  CHECK(rel(m.total_vacuum_impulse_Ns(), s * 8000.0) <= kRoundoff);
  for (double t : {0.0, 0.7, 1.6, 3.3, 6.4, 7.9}) {
    INFO("t = " << t);
    CHECK(rel(at(m, t).thrust_vac_N, s * k * at(nominal, k * t).thrust_vac_N) <= kRoundoff);
    CHECK(rel(at(m, t).mdot_kg_s, k * 4.0) <= kRoundoff);
    CHECK(rel(at(m, t).propellant_mass_kg, 40.0 - 4.0 * k * t) <= kRoundoff);
  }
  // Integrals of the model's outputs (trapezoid on the scaled breakpoints, exact for
  // the piecewise-linear thrust): impulse s I0, propellant 40 kg whatever k.
  const std::vector<double> tb{0.0, 2.0 / k, 8.0 / k, 10.0 / k};
  double impulse = 0.0, burnt = 0.0;
  for (std::size_t i = 1; i < tb.size(); ++i) {
    const double dt = tb[i] - tb[i - 1];
    impulse += 0.5 * (at(m, tb[i - 1]).thrust_vac_N + at(m, tb[i]).thrust_vac_N) * dt;
    burnt += 0.5 * (at(m, tb[i - 1]).mdot_kg_s + at(m, tb[i]).mdot_kg_s) * dt;
  }
  CHECK(rel(impulse, s * 8000.0) <= kRoundoff);
  CHECK(rel(burnt, 40.0) <= kRoundoff);
  // A non-positive scale is refused.
  CHECK_THROWS_AS(SolidMotor(trapezoid_motor(1.0, 0.0)), std::invalid_argument);
  CHECK_THROWS_AS(SolidMotor(trapezoid_motor(-1.0, 1.0)), std::invalid_argument);
}

TEST_CASE("The motor's scale keys are parsed and range-checked with their JSON path") {
  const std::string dir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";
  nlohmann::json j = {{"file", "booster/hs9_motor.csv"},
                      {"nozzle_exit_area_m2", 0.251},
                      {"nozzle_exit_body_m", {-15.5, 0.0, 0.0}},
                      {"thrust_scale", 1.03},
                      {"burn_rate_scale", 0.97}};
  const SolidMotorParameters p = parse_solid_motor(ConfigNode(j, "/mission/motor"), dir);
  CHECK(p.thrust_scale == 1.03);
  CHECK(p.burn_rate_scale == 0.97);
  // The shipped table burns 91 s (its last row): 91 / 0.97 s here.
  CHECK(rel(SolidMotor(p).burn_time_s(), 91.0 / 0.97) <= kRoundoff);
  j["burn_rate_scale"] = 3.0;
  CHECK_THROWS_WITH_AS(parse_solid_motor(ConfigNode(j, "/mission/motor"), dir),
                       doctest::Contains("/mission/motor/burn_rate_scale"), ConfigError);
}

namespace {

MassPropertiesParameters two_rows() {
  MassPropertiesParameters p;
  MassPropertiesTable& t = p.table;
  t.time_s = {0.0, 10.0};
  t.mass_kg = {100.0, 60.0};
  t.x_cg_m = {-5.0, -4.0};
  t.y_cg_m = {0.0, 0.0};
  t.z_cg_m = {0.01, 0.02};
  t.Ixx_kg_m2 = {10.0, 6.0};
  t.Iyy_kg_m2 = {100.0, 60.0};
  t.Izz_kg_m2 = {100.0, 60.0};
  t.Ixy_kg_m2 = {0.0, 0.0};
  t.Ixz_kg_m2 = {1.0, 0.5};
  t.Iyz_kg_m2 = {0.0, 0.0};
  return p;
}

}  // namespace

TEST_CASE("The CG offset adds to the CM, the inertia scale multiplies the tensor, the time scale speeds the table") {
  const MassProperties nominal(two_rows());
  MassPropertiesParameters p = two_rows();
  p.cg_offset_body_m = {0.03, -0.01, 0.005};
  p.inertia_scale = 1.1;
  p.time_scale = 1.25;
  const MassProperties m(p);
  for (double t : {0.0, 2.0, 5.5, 7.9}) {
    const MassPropertiesState a = m.evaluate(t, 0.0);
    const MassPropertiesState b = nominal.evaluate(1.25 * t, 0.0);  // the same instant of the table
    INFO("t = " << t);
    CHECK(rel(a.mass_kg, 100.0 - 4.0 * 1.25 * t) <= kRoundoff);
    CHECK((a.cm_body_m - (b.cm_body_m + Eigen::Vector3d(0.03, -0.01, 0.005))).norm() <= kRoundoff);
    CHECK((a.inertia.inertia_kg_m2 - 1.1 * b.inertia.inertia_kg_m2).norm() <= kRoundoff * 100.0);
    CHECK((a.inertia.inverse_inertia_1_kg_m2 * a.inertia.inertia_kg_m2 - Eigen::Matrix3d::Identity()).norm() <= kRoundoff);
  }
  // Rates: dm/dt = -4 kg/s x 1.25, dIxx/dt = -0.4 kg m^2/s x 1.25 x 1.1.
  const MassPropertiesRates r = m.rates(3.0, 0.0, 0.0);
  CHECK(rel(r.mass_rate_kg_s, -4.0 * 1.25) <= kRoundoff);
  CHECK(rel(r.inertia_rate_kg_m2_s(0, 0), -0.4 * 1.25 * 1.1) <= kRoundoff);
}

TEST_CASE("The stack mass follows the motor's burn rate, and the mass keys are range-checked") {
  SolidMotorParameters motor = trapezoid_motor(1.0, 1.2);
  CHECK(stack_mass_on_burn_clock(two_rows(), motor).time_scale == 1.2);
  const std::string dir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";
  nlohmann::json j = {{"file", "mass/stack_mass_properties.csv"}, {"cg_offset_body_m", {0.0, 0.0, 2.0}}};
  CHECK_THROWS_WITH_AS(parse_mass_properties(ConfigNode(j, "/mission/stack_mass"), dir),
                       doctest::Contains("/mission/stack_mass/cg_offset_body_m/2"), ConfigError);
  j = {{"file", "mass/stack_mass_properties.csv"}, {"inertia_scale", 0.0}};
  CHECK_THROWS_WITH_AS(parse_mass_properties(ConfigNode(j, "/mission/stack_mass"), dir),
                       doctest::Contains("/mission/stack_mass/inertia_scale"), ConfigError);
  j = {{"file", "mass/stack_mass_properties.csv"}, {"cg_offset_body_m", {0.02, 0.0, 0.0}}, {"inertia_scale", 1.05}};
  const MassPropertiesParameters p = parse_mass_properties(ConfigNode(j, "/mission/stack_mass"), dir);
  CHECK(p.cg_offset_body_m.x() == 0.02);
  CHECK(p.inertia_scale == 1.05);
}

}  // namespace rlvsim
