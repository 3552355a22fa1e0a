// Validates MassProperties (paper section 3.6) and the shipped tables
// config/wbrv/mass/stack_mass_properties.csv and winged_body_mass_properties.csv.
//
// Truth:
//  1. The rows of the files themselves: at a breakpoint the interpolation must
//     return the stored values exactly (std::lerp is exact at t = 0 and 1), by
//     time and, for the stack, by mass.
//  2. Physics that any inertia tensor obeys: positive definite, principal
//     moments obeying the triangle inequality, at every time and mass (not
//     only at the rows), and I I^-1 = 1.
//  3. A hand calculation of what the stack loses between lift-off and burn-out:
//     the 9000 kg HTPB grain (a tube of outer radius 0.48 m, length 7.6 m,
//     centred 11.05 m behind the nose, density 1770 kg/m^3) and 45 kg of
//     consumables (a thin shell of radius 0.49 m on the same length), with the
//     textbook formulas of a thick tube and a thin shell and the parallel-axis
//     theorem about the nose tip (geometry: config/wbrv/mass/README.md).
//  4. A two-row table built here, whose blends and slopes are worked by hand.
//  5. evaluate() shares one location and one set of weights among its ten
//     look-ups; the truth is the ten look-ups done one by one on Tables built
//     as the constructor builds them, bit for bit (and the same exception).
// Tolerances are named below with their reasons.

#include "model/mass_properties.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "io/csv_table.h"
#include "tests/same_bits.h"

namespace rlvsim {
namespace {

const std::string kMassDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/mass/";
const std::string kStackFile = kMassDir + "stack_mass_properties.csv";
const std::string kWingedBodyFile = kMassDir + "winged_body_mass_properties.csv";

/// [-] relative; inverse of a 3x3 tensor with condition number < 100 (stack:
/// Iyy / Ixx ~ 65), checked as I I^-1 - 1: about 100 ulps.
constexpr double kInverseRoundoff = 1e-12;
/// [m] the files store CG stations to 1e-6 m (rounding 5e-7); a difference of
/// moments divided by the 9045 kg lost amplifies it by 12750/9045 per row.
constexpr double kStationRounding_m = 2e-6;
/// [-] relative; the files store inertias to 1e-3 kg m^2 and stations to 1e-6
/// m: the parallel-axis terms about the nose (m x^2 ~ 1.3e6 kg m^2) carry
/// 2 m |x| 5e-7 ~ 0.13 kg m^2 per row, 2e-7 of the 1.15e6 kg m^2 lost.
constexpr double kTransferRelative = 1e-6;
/// [kg m^2] roll inertia lost (~2.2e3 kg m^2): 1e-3 rounding per row plus the
/// m z^2 terms (z ~ 0.017 m), far below 0.01.
constexpr double kRollRounding_kg_m2 = 0.01;
/// [-] relative; one lerp of O(1) values in the hand-made table.
constexpr double kRoundoff = 1e-14;
/// [-] relative to the trace; the eigen-solver's rounding (~1e-15 of the
/// largest moment), so that a flat plate (equality) is not rejected.
constexpr double kTriangleSlack = 1e-12;

MassPropertiesParameters from_file(const std::string& path, MassPropertiesKey key) {
  const CsvTable csv = read_csv_table(path);
  MassPropertiesParameters p;
  MassPropertiesTable& t = p.table;
  t.source = path;
  t.line_numbers = csv.line_numbers;
  t.time_s = csv.column("time_s");
  t.mass_kg = csv.column("mass_kg");
  t.x_cg_m = csv.column("x_cg_m");
  t.y_cg_m = csv.column("y_cg_m");
  t.z_cg_m = csv.column("z_cg_m");
  t.Ixx_kg_m2 = csv.column("Ixx_kg_m2");
  t.Iyy_kg_m2 = csv.column("Iyy_kg_m2");
  t.Izz_kg_m2 = csv.column("Izz_kg_m2");
  t.Ixy_kg_m2 = csv.column("Ixy_kg_m2");
  t.Ixz_kg_m2 = csv.column("Ixz_kg_m2");
  t.Iyz_kg_m2 = csv.column("Iyz_kg_m2");
  p.key = key;
  return p;
}

/// Rows t = 0 and t = 10 s of a table worked by hand (test choices, physical:
/// 25 <= 10 + 20 and 12 <= 5 + 10).
MassPropertiesParameters two_rows() {
  MassPropertiesParameters p;
  MassPropertiesTable& t = p.table;
  t.source = "two-row test table";
  t.time_s = {0.0, 10.0};
  t.mass_kg = {100.0, 50.0};
  t.x_cg_m = {-1.0, -2.0};
  t.y_cg_m = {0.1, 0.0};
  t.z_cg_m = {0.2, 0.0};
  t.Ixx_kg_m2 = {10.0, 5.0};
  t.Iyy_kg_m2 = {20.0, 10.0};
  t.Izz_kg_m2 = {25.0, 12.0};
  t.Ixy_kg_m2 = {1.0, 0.0};
  t.Ixz_kg_m2 = {2.0, 1.0};
  t.Iyz_kg_m2 = {0.5, 0.0};
  return p;
}

/// Positive definite and triangle inequality, by the principal moments.
bool physical(const Eigen::Matrix3d& I) {
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  return ev[0] > 0.0 && ev[2] <= ev[0] + ev[1] + kTriangleSlack * ev.sum();
}

/// MassProperties::evaluate as ten separate look-ups (Truth 5): the tables
/// of the constructor (key column increasing, the same names and axis), each
/// asked on its own, in the order of the look-ups before they were shared.
class OneByOne {
 public:
  explicit OneByOne(const MassPropertiesParameters& p) : p_(p) {
    const MassPropertiesTable& t = p.table;
    const bool by_time = p.key == MassPropertiesKey::kTime;
    const std::vector<double>& key = by_time ? t.time_s : t.mass_kg;
    const bool reverse = key.size() > 1 && key[1] < key[0];
    auto ordered = [&](std::vector<double> v) {
      if (reverse) std::reverse(v.begin(), v.end());
      return v;
    };
    const char* key_name = by_time ? "time_s" : "mass_kg";
    const EdgePolicy edge = key.size() == 1 ? EdgePolicy::kClamp : p.edge;
    const std::array<std::pair<const char*, const std::vector<double>*>, 10> columns{{
        by_time ? std::pair{"mass_kg", &t.mass_kg} : std::pair{"time_s", &t.time_s},
        {"x_cg_m", &t.x_cg_m}, {"y_cg_m", &t.y_cg_m}, {"z_cg_m", &t.z_cg_m},
        {"Ixx_kg_m2", &t.Ixx_kg_m2}, {"Iyy_kg_m2", &t.Iyy_kg_m2}, {"Izz_kg_m2", &t.Izz_kg_m2},
        {"Ixy_kg_m2", &t.Ixy_kg_m2}, {"Ixz_kg_m2", &t.Ixz_kg_m2}, {"Iyz_kg_m2", &t.Iyz_kg_m2}}};
    for (const auto& [name, values] : columns) {
      tables_.emplace_back(std::string(name) + "(" + key_name + ") from " + t.source,
                           std::vector<TableAxis>{TableAxis{key_name, ordered(key), edge, p.interpolation}},
                           ordered(*values));
    }
  }

  MassPropertiesState evaluate(double time_s, double mass_kg) const {
    const bool by_time = p_.key == MassPropertiesKey::kTime;
    const double k = by_time ? p_.time_scale * time_s : mass_kg;
    MassPropertiesState s;
    s.mass_kg = by_time ? tables_[0].at(k) : mass_kg;
    s.cm_body_m = {tables_[1].at(k), tables_[2].at(k), tables_[3].at(k)};
    if (!p_.cg_offset_body_m.isZero(0.0)) s.cm_body_m += p_.cg_offset_body_m;
    s.inertia.inertia_kg_m2 = inertia_tensor(tables_[4].at(k), tables_[5].at(k), tables_[6].at(k),
                                             tables_[7].at(k), tables_[8].at(k), tables_[9].at(k));
    if (p_.inertia_scale != 1.0) s.inertia.inertia_kg_m2 *= p_.inertia_scale;
    s.inertia.inverse_inertia_1_kg_m2 = s.inertia.inertia_kg_m2.inverse();
    return s;
  }

 private:
  MassPropertiesParameters p_;
  std::vector<Table> tables_;
};

/// Every number of a and b has the same bits (a NaN query: both NaN).
bool same_bits(const MassPropertiesState& a, const MassPropertiesState& b) {
  bool same = test::same_bits_or_both_nan(a.mass_kg, b.mass_kg);
  for (int i = 0; i < 3; ++i) same = same && test::same_bits_or_both_nan(a.cm_body_m[i], b.cm_body_m[i]);
  for (int i = 0; i < 9; ++i) {
    same = same && test::same_bits_or_both_nan(a.inertia.inertia_kg_m2(i), b.inertia.inertia_kg_m2(i)) &&
           test::same_bits_or_both_nan(a.inertia.inverse_inertia_1_kg_m2(i), b.inertia.inverse_inertia_1_kg_m2(i));
  }
  return same;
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

TEST_CASE("the stack's mass properties reproduce every table row exactly, by time and by mass") {
  const MassPropertiesParameters p = from_file(kStackFile, MassPropertiesKey::kTime);
  const MassProperties by_time(p);
  const MassProperties by_mass(from_file(kStackFile, MassPropertiesKey::kMass));
  const MassPropertiesTable& t = p.table;
  REQUIRE(t.time_s.size() >= 20);  // "a few tens of points"
  for (std::size_t i = 0; i < t.time_s.size(); ++i) {
    const Eigen::Matrix3d I = inertia_tensor(t.Ixx_kg_m2[i], t.Iyy_kg_m2[i], t.Izz_kg_m2[i],
                                             t.Ixy_kg_m2[i], t.Ixz_kg_m2[i], t.Iyz_kg_m2[i]);
    const Eigen::Vector3d cm(t.x_cg_m[i], t.y_cg_m[i], t.z_cg_m[i]);
    const MassPropertiesState a = by_time.evaluate(t.time_s[i], 0.0);
    CHECK(a.mass_kg == t.mass_kg[i]);
    CHECK(a.cm_body_m == cm);
    CHECK(a.inertia.inertia_kg_m2 == I);
    const MassPropertiesState b = by_mass.evaluate(-1.0, t.mass_kg[i]);
    CHECK(b.mass_kg == t.mass_kg[i]);
    CHECK(b.cm_body_m == cm);
    CHECK(b.inertia.inertia_kg_m2 == I);
  }
}

TEST_CASE("the interpolated inertia is physical at every time and mass, and its inverse is exact") {
  const MassProperties by_time(from_file(kStackFile, MassPropertiesKey::kTime));
  const MassProperties by_mass(from_file(kStackFile, MassPropertiesKey::kMass));
  int checked = 0;
  for (double t = -1.0; t <= 92.0; t += 0.01) {  // also beyond both ends (clamped)
    const MassPropertiesState s = by_time.evaluate(t, 0.0);
    CHECK(physical(s.inertia.inertia_kg_m2));
    const Eigen::Matrix3d unit = s.inertia.inertia_kg_m2 * s.inertia.inverse_inertia_1_kg_m2;
    CHECK((unit - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < kInverseRoundoff);
    ++checked;
  }
  for (double m = 3700.0; m <= 12760.0; m += 1.0) {  // the table spans 3705-12750 kg
    CHECK(physical(by_mass.evaluate(0.0, m).inertia.inertia_kg_m2));
  }
  CHECK(checked > 9000);
  CHECK(physical(MassProperties(from_file(kWingedBodyFile, MassPropertiesKey::kTime))
                     .evaluate(0.0, 0.0)
                     .inertia.inertia_kg_m2));
}

TEST_CASE("the stack loses exactly the grain and the consumables between lift-off and burn-out") {
  const MassProperties stack(from_file(kStackFile, MassPropertiesKey::kTime));
  const MassPropertiesState a = stack.evaluate(0.0, 0.0);   // lift-off
  const MassPropertiesState b = stack.evaluate(91.0, 0.0);  // burn-out
  // Masses: config/wbrv/booster/hs9_motor.csv rows t = 0 and 91 s.
  const double m_grain = 9000.0, m_cons = 45.0;
  // The file stores 12750.000000 and 3705.000000, exact in binary.
  CHECK(a.mass_kg == 12750.0);  // hex01_public_facts: lift-off ~12.75 t
  CHECK(a.mass_kg - b.mass_kg == m_grain + m_cons);
  // Geometry of the grain and the insulation shell (README build-up).
  const double R_o = 0.48, L = 7.6, x_g = -(7.25 + 14.85) / 2.0, R_ins = 0.49, rho = 1770.0;
  const double r_port_sq = R_o * R_o - m_grain / (rho * std::numbers::pi * L);
  // First moments: both on the axis, centred at x_g.
  const double dm = a.mass_kg - b.mass_kg;
  CHECK(std::abs((a.mass_kg * a.cm_body_m.x() - b.mass_kg * b.cm_body_m.x()) / dm - x_g) <
        kStationRounding_m * a.mass_kg / dm);
  CHECK(std::abs(a.mass_kg * a.cm_body_m.z() - b.mass_kg * b.cm_body_m.z()) <
        kStationRounding_m * a.mass_kg);
  // Second moments about the nose tip: I_o = I_cm + m (distance^2) (parallel axis).
  auto about_nose = [](const MassPropertiesState& s, int axis) {
    const Eigen::Vector3d c = s.cm_body_m;
    const double d2 = c.squaredNorm() - c[axis] * c[axis];
    return s.inertia.inertia_kg_m2(axis, axis) + s.mass_kg * d2;
  };
  const double pitch_grain = m_grain * ((R_o * R_o + r_port_sq) / 4.0 + L * L / 12.0 + x_g * x_g);
  const double pitch_shell = m_cons * (R_ins * R_ins / 2.0 + L * L / 12.0 + x_g * x_g);
  CHECK(about_nose(a, 1) - about_nose(b, 1) ==
        doctest::Approx(pitch_grain + pitch_shell).epsilon(kTransferRelative));
  CHECK(about_nose(a, 2) - about_nose(b, 2) ==
        doctest::Approx(pitch_grain + pitch_shell).epsilon(kTransferRelative));
  const double roll = m_grain * (R_o * R_o + r_port_sq) / 2.0 + m_cons * R_ins * R_ins;
  CHECK(std::abs(about_nose(a, 0) - about_nose(b, 0) - roll) < kRollRounding_kg_m2);
}

TEST_CASE("the winged body alone is constant in time and mass") {
  const MassProperties wb(from_file(kWingedBodyFile, MassPropertiesKey::kTime));
  const MassPropertiesState a = wb.evaluate(0.0, 0.0);
  const MassPropertiesState b = wb.evaluate(700.0, 0.0);
  CHECK(wb.rows() == 1);
  CHECK(a.mass_kg == 1750.0);  // hex01_public_facts: winged body 1.75 t
  CHECK(b.mass_kg == a.mass_kg);
  CHECK(b.inertia.inertia_kg_m2 == a.inertia.inertia_kg_m2);
  CHECK(a.cm_body_m.x() < 0.0);                           // behind the nose tip
  CHECK(a.cm_body_m.x() > -6.5);                          // within the 6.5 m body
  CHECK(wb.rates(100.0, 0.0, 0.0).inertia_rate_kg_m2_s.norm() == 0.0);
}

TEST_CASE("a two-row table blends and differentiates as worked by hand") {
  const MassProperties by_time(two_rows());
  MassPropertiesParameters pm = two_rows();
  pm.key = MassPropertiesKey::kMass;
  const MassProperties by_mass(pm);
  // Midway (t = 5 s, m = 75 kg, mass linear in time): the average of the rows.
  for (const MassPropertiesState& s : {by_time.evaluate(5.0, 0.0), by_mass.evaluate(0.0, 75.0)}) {
    CHECK(s.mass_kg == doctest::Approx(75.0).epsilon(kRoundoff));
    CHECK(s.cm_body_m.x() == doctest::Approx(-1.5).epsilon(kRoundoff));
    CHECK(s.cm_body_m.z() == doctest::Approx(0.1).epsilon(kRoundoff));
    CHECK(s.inertia.inertia_kg_m2(0, 0) == doctest::Approx(7.5).epsilon(kRoundoff));
    CHECK(s.inertia.inertia_kg_m2(2, 2) == doctest::Approx(18.5).epsilon(kRoundoff));
    CHECK(s.inertia.inertia_kg_m2(0, 2) == doctest::Approx(-1.5).epsilon(kRoundoff));  // -Ixz
  }
  // Slopes: dIxx/dt = (5 - 10)/10 = -0.5 kg m^2/s, dIxz/dt = -0.1, dm/dt = -5 kg/s;
  // by mass, dIxx/dm = (5 - 10)/(50 - 100) = 0.1 m^2 times dm/dt = -5 kg/s.
  for (const MassPropertiesRates& r : {by_time.rates(5.0, 0.0, 0.0), by_mass.rates(0.0, 75.0, -5.0)}) {
    CHECK(r.mass_rate_kg_s == doctest::Approx(-5.0).epsilon(kRoundoff));
    CHECK(r.cm_rate_body_m_s.x() == doctest::Approx(-0.1).epsilon(kRoundoff));
    CHECK(r.inertia_rate_kg_m2_s(0, 0) == doctest::Approx(-0.5).epsilon(kRoundoff));
    CHECK(r.inertia_rate_kg_m2_s(0, 2) == doctest::Approx(0.1).epsilon(kRoundoff));  // -dIxz/dt
  }
  // Outside the table: clamped to the end row, no rate; or an error if asked.
  CHECK(by_time.evaluate(20.0, 0.0).mass_kg == 50.0);
  CHECK(by_time.rates(20.0, 0.0, 0.0).mass_rate_kg_s == 0.0);
  MassPropertiesParameters pe = two_rows();
  pe.edge = EdgePolicy::kError;
  const MassProperties strict(pe);
  CHECK_THROWS_AS(strict.evaluate(20.0, 0.0), std::out_of_range);
  CHECK_THROWS_AS(strict.rates(-1.0, 0.0, 0.0), std::out_of_range);
}

TEST_CASE("evaluate equals ten one-by-one table look-ups bit for bit, by time and by mass, linear and cubic") {
  int compared = 0, thrown = 0;
  for (const std::string& file : {kStackFile, kWingedBodyFile}) {
    for (const MassPropertiesKey key : {MassPropertiesKey::kTime, MassPropertiesKey::kMass}) {
      for (const TableInterpolation interpolation : {TableInterpolation::kLinear, TableInterpolation::kCubic}) {
        for (const EdgePolicy edge : {EdgePolicy::kClamp, EdgePolicy::kError}) {
          for (const bool dispersed : {false, true}) {
            MassPropertiesParameters p = from_file(file, key);
            p.interpolation = interpolation;
            p.edge = edge;
            if (dispersed) {
              p.cg_offset_body_m = {0.013, -0.002, 0.004};
              p.inertia_scale = 1.07;
              p.time_scale = 0.96;
            }
            const MassProperties shared(p);
            const OneByOne reference(p);
            // Inside, at every row, beyond both ends, and NaN.
            std::vector<double> times, masses;
            for (double t = -2.0; t <= 95.0; t += 0.37) times.push_back(t);
            for (double m = 1700.0; m <= 12900.0; m += 13.7) masses.push_back(m);
            times.insert(times.end(), p.table.time_s.begin(), p.table.time_s.end());
            masses.insert(masses.end(), p.table.mass_kg.begin(), p.table.mass_kg.end());
            times.push_back(std::nan(""));
            masses.push_back(std::nan(""));
            const std::vector<double>& queries = key == MassPropertiesKey::kTime ? times : masses;
            for (const double q : queries) {
              const double time_s = key == MassPropertiesKey::kTime ? q : 1.0;
              const double mass_kg = key == MassPropertiesKey::kMass ? q : 5000.0;
              const std::string expected_error = error_of([&] { reference.evaluate(time_s, mass_kg); });
              const std::string error = error_of([&] { shared.evaluate(time_s, mass_kg); });
              CHECK(error == expected_error);
              if (expected_error != "(no exception)") {
                ++thrown;
                continue;
              }
              INFO(file << " key " << (key == MassPropertiesKey::kTime ? "time" : "mass") << " query " << q);
              CHECK(same_bits(shared.evaluate(time_s, mass_kg), reference.evaluate(time_s, mass_kg)));
              ++compared;
            }
          }
        }
      }
    }
  }
  CHECK(compared > 5000);
  CHECK(thrown > 100);  // kError beyond the ends and at NaN: the same message, naming the same table
}

TEST_CASE("a non-physical or badly ordered table row is rejected, naming the file and line") {
  MassPropertiesParameters p = from_file(kStackFile, MassPropertiesKey::kTime);
  const std::string line7 = kStackFile + ":" + std::to_string(p.table.line_numbers[7]) + ":";
  SUBCASE("not positive definite") {
    p.table.Ixx_kg_m2[7] = -1.0;
    const std::string what = error_of([&] { MassProperties m(p); });
    CHECK(what.find(line7) == 0);
    CHECK(what.find("positive definite") != std::string::npos);
  }
  SUBCASE("triangle inequality broken") {
    p.table.Izz_kg_m2[7] = p.table.Ixx_kg_m2[7] + p.table.Iyy_kg_m2[7] + 1000.0;
    const std::string what = error_of([&] { MassProperties m(p); });
    CHECK(what.find(line7) == 0);
    CHECK(what.find("triangle inequality") != std::string::npos);
  }
  SUBCASE("mass key not monotonic") {
    p.key = MassPropertiesKey::kMass;
    p.table.mass_kg[7] = p.table.mass_kg[5];
    const std::string what = error_of([&] { MassProperties m(p); });
    CHECK(what.find(line7) == 0);
    CHECK(what.find("strictly decreasing") != std::string::npos);
  }
  SUBCASE("time not increasing") {
    p.table.time_s[7] = p.table.time_s[6];
    CHECK(error_of([&] { MassProperties m(p); }).find(line7) == 0);
  }
  SUBCASE("extrapolation") {
    p.edge = EdgePolicy::kExtrapolate;
    CHECK(error_of([&] { MassProperties m(p); }).find("extrapolate is not allowed") != std::string::npos);
  }
}

}  // namespace rlvsim
