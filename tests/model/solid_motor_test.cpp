// Validates SolidMotor (paper section 3.5, eq. 16-17) and its shipped HS9-class
// table config/wbrv/booster/hs9_motor.csv.
//
// Truth:
//  1. The source file ../shared/vehicle-data/booster/
//     hs9_representative_synthetic_thrust_time.csv: its header states
//     propellant_mass_kg=9000.0, burn_time_s=91.00, total_vac_impulse_Ns=2.3124e+07,
//     Ae_m2=0.2509; its rows give F_vac and the sea-level thrust of the same
//     constant-Ae model (thrust_SL_constAe_N). The shipped table, read through
//     the model, must reproduce them.
//  2. Hand calculations: F = F_vac - p A_e; the direction of a thrust rotated by
//     one angle (cos a, 0, -sin a) or (cos a, sin a, 0); r x F written out in
//     components; jet damping -mdot l^2 q for an on-axis nozzle, and the
//     identity omega . M_j = -mdot |r_t x omega|^2 <= 0 for any geometry.
//  3. Integrals of the model's own outputs (composite Simpson on a grid aligned
//     with the 0.5 s breakpoints, exact for the piecewise-linear table up to
//     rounding): total impulse and propellant burnt, independent of the
//     model's trapezoidal sums and of the mass column.
//  4. evaluate() looks its five columns up with one shared location and one
//     set of weights; the truth is each column's Table asked on its own, bit
//     for bit.
// Tolerances are named below with their reasons.

#include "model/solid_motor.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "io/csv_table.h"
#include "model/table.h"
#include "tests/same_bits.h"
#include "tests/shared_data.h"

namespace rlvsim {
namespace {

const std::string kShippedTable = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/booster/hs9_motor.csv";
const std::string kSourceTable = std::string(RLVSIM_SHARED_DIR) +
                                 "/vehicle-data/booster/hs9_representative_synthetic_thrust_time.csv";

// Values of the source file's header line 3 and 4 (see Truth 1).
constexpr double kSourceTotalImpulse_Ns = 2.3124e7;  // total_vac_impulse_Ns=2.3124e+07
constexpr double kSourcePropellant_kg = 9000.0;      // propellant_mass_kg=9000.0
constexpr double kSourceBurnTime_s = 91.00;          // burn_time_s=91.00
constexpr double kSourceExitArea_m2 = 0.2509;        // Ae_m2=0.2509
constexpr double kSeaLevelPressure_Pa = 101325.0;    // US 1976 / ICAO standard sea level

/// [-] the brief's acceptance: total impulse within 0.5 % of the source header.
constexpr double kImpulseAcceptance = 0.005;
/// [-] relative; Simpson on aligned cells integrates a linear function exactly;
/// 1460 cells of sums round to ~1e-13 relative.
constexpr double kQuadratureRoundoff = 1e-11;
/// [kg] the CSV stores masses to 1e-6 kg and flows to 1e-6 kg/s; over 182
/// cells of 0.5 s the flow rounding adds up to at most 182 * 0.5 * 5e-7 kg.
constexpr double kMassRounding_kg = 1e-4;
/// [N] the source header rounds Ae to 0.2509 (+-5e-5 m^2): p0 * 5e-5 = 5.07 N,
/// plus 0.05 N of rounding of each thrust column.
constexpr double kSourceAeRounding_N = kSeaLevelPressure_Pa * 5e-5 + 0.1;
/// [-] relative; a few operations on unit vectors and products of O(1e6).
constexpr double kRoundoff = 1e-12;
/// [-] relative; atan2(|a x b|, a . b) of a 0.03 rad angle between unit
/// vectors is good to ~1e-16 rad absolute, i.e. ~1e-14 relative.
constexpr double kAngleRelative = 1e-10;
/// [-] relative; omega . M_j against -mdot |r x omega|^2: two triple products
/// of O(10) numbers, rounding ~1e-15 relative, except near cancellation.
constexpr double kPowerRelative = 1e-10;

SolidMotorParameters shipped_parameters() {
  const CsvTable csv = read_csv_table(kShippedTable);
  SolidMotorParameters p;
  p.table.source = kShippedTable;
  p.table.line_numbers = csv.line_numbers;
  p.table.burn_time_s = csv.column("burn_time_s");
  p.table.thrust_vac_N = csv.column("thrust_vac_N");
  p.table.mdot_propellant_kg_s = csv.column("mdot_propellant_kg_s");
  p.table.mdot_consumable_kg_s = csv.column("mdot_consumable_kg_s");
  p.table.propellant_mass_kg = csv.column("propellant_mass_kg");
  p.table.consumable_mass_kg = csv.column("consumable_mass_kg");
  p.nozzle_exit_area_m2 = kSourceExitArea_m2;
  p.nozzle_exit_body_m = {-15.5, 0.0, 0.0};  // config/wbrv/mass/README.md: nozzle exit station
  return p;
}

SolidMotorInput burning_at(double t_b) {
  SolidMotorInput in;
  in.burn_time_s = t_b;
  in.mode = MotorMode::kBurning;
  return in;
}

/// Composite Simpson of f over [0, t_end] with cells of h (t_end / h integral).
template <class F>
double simpson(F&& f, double t_end, double h) {
  const int n = static_cast<int>(std::lround(t_end / h));
  double sum = f(0.0) + f(t_end);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(i * h);
  return sum * h / 3.0;
}

/// Angle between two vectors [rad].
double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST_CASE("the shipped table's total vacuum impulse equals the source header's within 0.5 %") {
  const SolidMotor motor(shipped_parameters());
  // Simpson with h = 0.125 s: 4 cells per 0.5 s table interval, so every
  // Simpson panel lies inside one linear piece.
  const double impulse = simpson(
      [&](double t) { return motor.evaluate(burning_at(t)).thrust_vac_N; }, motor.burn_time_s(), 0.125);
  CHECK(std::abs(impulse / kSourceTotalImpulse_Ns - 1.0) < kImpulseAcceptance);
  CHECK(impulse == doctest::Approx(motor.total_vacuum_impulse_Ns()).epsilon(kQuadratureRoundoff));
  // Measured by derive_booster.py: +8.3e-6, far inside the acceptance.
  CHECK(std::abs(impulse / kSourceTotalImpulse_Ns - 1.0) < 1e-4);
}

TEST_CASE("all 9000 kg of propellant are burnt at burn-out, in 91 s") {
  const SolidMotor motor(shipped_parameters());
  CHECK(motor.burn_time_s() == kSourceBurnTime_s);
  CHECK(motor.initial_propellant_mass_kg() == kSourcePropellant_kg);
  CHECK(motor.final_propellant_mass_kg() == 0.0);
  // The integral of the model's propellant flow (independent of the mass column).
  const double burnt = simpson(
      [&](double t) { return motor.evaluate(burning_at(t)).mdot_propellant_kg_s; }, motor.burn_time_s(),
      0.125);
  CHECK(std::abs(burnt - kSourcePropellant_kg) < kMassRounding_kg);
  // And at every 2.5 s the mass column equals the initial mass minus that integral,
  // so a mass state integrated with dm/dt = -mdot follows the table.
  for (double t = 2.5; t <= motor.burn_time_s(); t += 2.5) {
    const double used = simpson([&](double s) { return motor.evaluate(burning_at(s)).mdot_kg_s; }, t, 0.125);
    const SolidMotorOutput out = motor.evaluate(burning_at(t));
    const double expected = kSourcePropellant_kg + motor.initial_consumable_mass_kg() - used;
    CHECK(std::abs(out.propellant_mass_kg + out.consumable_mass_kg - expected) < kMassRounding_kg);
  }
}

TEST_CASE("the burn-out event function is positive while burning and has its root at 91 s") {
  const SolidMotor motor(shipped_parameters());
  CHECK(motor.g_burnout(0.0) == kSourceBurnTime_s);
  CHECK(motor.g_burnout(90.9) > 0.0);
  CHECK(motor.g_burnout(kSourceBurnTime_s) == 0.0);
  CHECK(motor.g_burnout(91.1) < 0.0);
}

TEST_CASE("the thrust at sea level is the vacuum thrust minus p A_e") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSourceTable);
  const SolidMotor motor(shipped_parameters());
  SolidMotorInput in = burning_at(0.0);
  in.ambient_pressure_Pa = kSeaLevelPressure_Pa;
  const SolidMotorOutput out = motor.evaluate(in);
  // Source row t = 0.00: thrust_vac_N = 214011.3; by hand 214011.3 - 101325 * 0.2509.
  const double by_hand = 214011.3 - 101325.0 * 0.2509;  // = 188588.8575 N
  CHECK(out.thrust_vac_N == 214011.3);
  CHECK(out.thrust_N == doctest::Approx(by_hand).epsilon(kRoundoff));
  CHECK(out.F_thrust_body_N.x() == doctest::Approx(by_hand).epsilon(kRoundoff));
  CHECK(out.F_thrust_body_N.y() == 0.0);
  CHECK(out.F_thrust_body_N.z() == 0.0);
  // In vacuum the full table thrust.
  in.ambient_pressure_Pa = 0.0;
  CHECK(motor.evaluate(in).thrust_N == 214011.3);

  // Against the source's own sea-level column (same constant-Ae model), every row.
  const CsvTable source = read_csv_table(kSourceTable);
  const auto& t = source.column("t_s");
  const auto& sl = source.column("thrust_SL_constAe_N");
  int compared = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {  // the last row is the step to zero
    in.burn_time_s = t[i];
    in.ambient_pressure_Pa = kSeaLevelPressure_Pa;
    CHECK(std::abs(motor.evaluate(in).thrust_N - sl[i]) < kSourceAeRounding_N);
    ++compared;
  }
  CHECK(compared == 183);  // 0 to 91 s every 0.5 s
}

TEST_CASE("each misalignment angle rotates the thrust by exactly that angle") {
  const double a = 0.01;  // [rad] test choice, a typical 0.57 deg misalignment
  SolidMotorParameters p = shipped_parameters();
  SUBCASE("mounting pitch tilts the thrust upward") {
    p.mounting_misalignment_rad = {a, 0.0};
    const Eigen::Vector3d d = SolidMotor(p).nominal_thrust_direction_body();
    CHECK(d.x() == doctest::Approx(std::cos(a)).epsilon(kRoundoff));
    CHECK(d.y() == 0.0);
    CHECK(d.z() == doctest::Approx(-std::sin(a)).epsilon(kRoundoff));
  }
  SUBCASE("thrust misalignment yaw tilts the thrust to starboard") {
    p.thrust_misalignment_rad = {0.0, a};
    const Eigen::Vector3d d = SolidMotor(p).nominal_thrust_direction_body();
    CHECK(d.x() == doctest::Approx(std::cos(a)).epsilon(kRoundoff));
    CHECK(d.y() == doctest::Approx(std::sin(a)).epsilon(kRoundoff));
    CHECK(d.z() == 0.0);
  }
  SUBCASE("mounting, cant and thrust misalignment in one plane add up") {
    p.mounting_misalignment_rad = {0.002, 0.0};  // [rad] test choices; by hand the
    p.cant_rad = 0.03;                           // rotations about one axis add:
    p.thrust_misalignment_rad = {-0.001, 0.0};   // 0.002 + 0.03 - 0.001 = 0.031
    const Eigen::Vector3d d = SolidMotor(p).nominal_thrust_direction_body();
    CHECK(angle_between(d, Eigen::Vector3d::UnitX()) == doctest::Approx(0.031).epsilon(kAngleRelative));
    CHECK(d.z() < 0.0);
  }
  SUBCASE("a SITVC deflection rotates the thrust and gives the side force F sin(delta)") {
    const SolidMotor motor(p);
    SolidMotorInput in = burning_at(30.0);
    in.sitvc_deflection_rad = {0.0, 0.05};  // [rad] test choice: a 2.9 deg yaw deflection
    const SolidMotorOutput out = motor.evaluate(in);
    CHECK(out.F_thrust_body_N.norm() == doctest::Approx(out.thrust_N).epsilon(kRoundoff));
    CHECK(out.F_thrust_body_N.y() == doctest::Approx(out.thrust_N * std::sin(0.05)).epsilon(kRoundoff));
    CHECK(angle_between(out.F_thrust_body_N, Eigen::Vector3d::UnitX()) ==
          doctest::Approx(0.05).epsilon(kAngleRelative));
  }
}

TEST_CASE("the thrust moment about the CM is r x F written out by hand") {
  SolidMotorParameters p = shipped_parameters();
  p.nozzle_exit_body_m = {-15.5, 0.02, -0.01};   // [m] test choice: small lateral offset
  p.mounting_misalignment_rad = {0.004, -0.003};  // [rad] test choice
  const SolidMotor motor(p);
  SolidMotorInput in = burning_at(10.0);
  in.cm_body_m = {-10.2, 0.0, 0.005};  // [m] near the stack's lift-off CM
  const SolidMotorOutput out = motor.evaluate(in);
  const double rx = -15.5 + 10.2, ry = 0.02, rz = -0.01 - 0.005;
  const double Fx = out.F_thrust_body_N.x(), Fy = out.F_thrust_body_N.y(), Fz = out.F_thrust_body_N.z();
  const double scale = out.thrust_N * 5.3;  // [N m] size of the moment terms
  CHECK(std::abs(out.M_thrust_cm_body_N_m.x() - (ry * Fz - rz * Fy)) < kRoundoff * scale);
  CHECK(std::abs(out.M_thrust_cm_body_N_m.y() - (rz * Fx - rx * Fz)) < kRoundoff * scale);
  CHECK(std::abs(out.M_thrust_cm_body_N_m.z() - (rx * Fy - ry * Fx)) < kRoundoff * scale);

  // Pitch-plane hand case: an upward tilt a at l behind the CM pitches the nose down,
  // M_y = -l F sin a.
  SolidMotorParameters q = shipped_parameters();
  q.thrust_misalignment_rad = {0.01, 0.0};
  const SolidMotorOutput o = SolidMotor(q).evaluate([] {
    SolidMotorInput i = burning_at(10.0);
    i.cm_body_m = {-10.5, 0.0, 0.0};  // l = 5 m
    return i;
  }());
  CHECK(o.M_thrust_cm_body_N_m.y() == doctest::Approx(-5.0 * o.thrust_N * std::sin(0.01)).epsilon(kRoundoff));
}

TEST_CASE("jet damping opposes the rotation with the magnitude mdot l^2 omega") {
  const SolidMotor motor(shipped_parameters());
  // Row t = 0.00 of hs9_motor.csv: mdot = 83.293795 + 0.41646897 kg/s.
  const double mdot = 83.293795 + 0.41646897;
  const double l = 5.0;  // [m] nozzle on the axis 5 m behind the CM
  SolidMotorInput in = burning_at(0.0);
  in.cm_body_m = {-15.5 + l, 0.0, 0.0};

  SUBCASE("pitch rate") {
    in.omega_body = {0.0, 0.1, 0.0};  // [rad/s] q = 0.1, test choice
    const SolidMotorOutput out = motor.evaluate(in);
    CHECK(out.mdot_kg_s == doctest::Approx(mdot).epsilon(kRoundoff));
    // By hand: omega x r_t = (0, 0, q l) (the nozzle swings down); F_j = -mdot (0, 0, q l).
    CHECK(out.F_jet_damping_body_N.z() == doctest::Approx(-mdot * 0.1 * l).epsilon(kRoundoff));
    CHECK(out.M_jet_damping_cm_body_N_m.y() == doctest::Approx(-mdot * l * l * 0.1).epsilon(kRoundoff));
    CHECK(out.M_jet_damping_cm_body_N_m.x() == 0.0);
    CHECK(out.M_jet_damping_cm_body_N_m.z() == 0.0);
  }
  SUBCASE("yaw rate") {
    in.omega_body = {0.0, 0.0, -0.2};  // [rad/s] test choice
    const SolidMotorOutput out = motor.evaluate(in);
    CHECK(out.M_jet_damping_cm_body_N_m.z() == doctest::Approx(mdot * l * l * 0.2).epsilon(kRoundoff));
  }
  SUBCASE("roll rate about the nozzle axis is not damped") {
    in.omega_body = {0.3, 0.0, 0.0};  // [rad/s] test choice
    CHECK(motor.evaluate(in).M_jet_damping_cm_body_N_m.norm() == 0.0);
  }
  SUBCASE("any rate and any nozzle offset: omega . M_j = -mdot |r_t x omega|^2 <= 0") {
    std::mt19937 rng(20160523);  // fixed seed (HEX-01 date) for a reproducible sample
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 100; ++k) {
      in.omega_body = {u(rng), u(rng), u(rng)};
      in.cm_body_m = {-10.0 + u(rng), 0.2 * u(rng), 0.2 * u(rng)};
      const SolidMotorOutput out = motor.evaluate(in);
      const Eigen::Vector3d& r = out.r_nozzle_from_cm_body_m;
      const double expected = -mdot * r.cross(in.omega_body).squaredNorm();
      const double power = in.omega_body.dot(out.M_jet_damping_cm_body_N_m);
      CHECK(power <= 0.0);
      CHECK(power == doctest::Approx(expected).epsilon(kPowerRelative));
    }
  }
}

TEST_CASE("the motor gives no thrust or mass flow before ignition and after burn-out") {
  const SolidMotor motor(shipped_parameters());
  SolidMotorInput in = burning_at(50.0);
  in.omega_body = {0.1, 0.1, 0.1};
  in.mode = MotorMode::kBurnedOut;
  SolidMotorOutput out = motor.evaluate(in);
  CHECK(out.thrust_N == 0.0);
  CHECK(out.mdot_kg_s == 0.0);
  CHECK(out.F_body_N.norm() == 0.0);
  CHECK(out.M_cm_body_N_m.norm() == 0.0);
  CHECK(out.propellant_mass_kg == 0.0);
  in.mode = MotorMode::kNotIgnited;
  out = motor.evaluate(in);
  CHECK(out.thrust_N == 0.0);
  CHECK(out.propellant_mass_kg == kSourcePropellant_kg);
  // Burning beyond the burn time holds the last breakpoint (source row t = 91.00:
  // 69394.1 N) until the mission switches the mode at the root of g_burnout.
  CHECK(motor.evaluate(burning_at(91.05)).thrust_vac_N == 69394.1);
  CHECK(error_of([&] { motor.evaluate(burning_at(-0.1)); }).find("before ignition") != std::string::npos);
}

TEST_CASE("the five columns equal their tables looked up one by one, bit for bit, linear and cubic") {
  int compared = 0;
  for (const TableInterpolation interpolation : {TableInterpolation::kLinear, TableInterpolation::kCubic}) {
    for (const double k : {1.0, 1.03}) {
      SolidMotorParameters p = shipped_parameters();
      p.interpolation = interpolation;
      p.burn_rate_scale = k;
      p.thrust_scale = 0.98;
      const SolidMotor motor(p);
      // The tables of the constructor, each asked on its own.
      auto column = [&](const std::vector<double>& values) {
        return Table("column", {TableAxis{"burn_time_s", p.table.burn_time_s, EdgePolicy::kClamp, interpolation}},
                     values);
      };
      const Table thrust = column(p.table.thrust_vac_N), mdot_p = column(p.table.mdot_propellant_kg_s),
                  mdot_c = column(p.table.mdot_consumable_kg_s), m_p = column(p.table.propellant_mass_kg),
                  m_c = column(p.table.consumable_mass_kg);
      std::vector<double> times(p.table.burn_time_s);  // every breakpoint
      for (double t = 0.0; t <= 95.0; t += 0.173) times.push_back(t);  // inside and beyond the end
      times.push_back(std::nan(""));
      for (const double t_b : times) {
        const SolidMotorOutput out = motor.evaluate(burning_at(t_b));
        const double t_table = k * t_b;
        INFO("t_b " << t_b);
        CHECK(test::same_bits_or_both_nan(out.thrust_vac_N, (p.thrust_scale * k) * thrust.at(t_table)));
        CHECK(test::same_bits_or_both_nan(out.mdot_propellant_kg_s, k * mdot_p.at(t_table)));
        CHECK(test::same_bits_or_both_nan(out.mdot_consumable_kg_s, k * mdot_c.at(t_table)));
        CHECK(test::same_bits_or_both_nan(out.propellant_mass_kg, m_p.at(t_table)));
        CHECK(test::same_bits_or_both_nan(out.consumable_mass_kg, m_c.at(t_table)));
        ++compared;
      }
    }
  }
  CHECK(compared > 2000);
}

TEST_CASE("a table whose mass column disagrees with its flow names the file and line") {
  SolidMotorParameters p = shipped_parameters();
  p.table.propellant_mass_kg[40] += 0.5;  // [kg] 50 x the 0.01 kg default tolerance
  const std::string what = error_of([&] { SolidMotor motor(p); });
  CHECK(what.find(kShippedTable + ":" + std::to_string(p.table.line_numbers[40]) + ":") == 0);
  CHECK(what.find("propellant_mass_kg") != std::string::npos);

  SolidMotorParameters q = shipped_parameters();
  q.table.thrust_vac_N[3] = -1.0;
  CHECK(error_of([&] { SolidMotor motor(q); }).find(":" + std::to_string(q.table.line_numbers[3]) + ":") !=
        std::string::npos);

  SolidMotorParameters r = shipped_parameters();
  r.table.burn_time_s[0] = 0.1;
  CHECK(error_of([&] { SolidMotor motor(r); }).find("must start at 0") != std::string::npos);
}

}  // namespace rlvsim
