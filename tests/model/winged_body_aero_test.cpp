// Validates WingedBodyAero, the descent aerodynamics of eq. 23-30.
//
// Truth:
// - the Shuttle SSV tables themselves (../shared/vehicle-data/aero/shuttle_ssv/
//   ssv_aero_tidy_long.csv, read here by a reader of its own, independent of the
//   project's CSV reader and of derive_aero.py): the model built from the shipped
//   config/wbrv/aero data must return the source values at source breakpoints,
//   and the bilinear blend of the source corners between them;
// - the vehicle-data README's figure (Mach 5, alpha 30 deg: CL 0.72, CD 0.49);
// - the JSBSim extract's damping values (Clp -0.2094 at Mach 4.47);
// - hand calculations for the frame transform of eq. 23, the moment transfer
//   from the moment reference centre to the CM, the build-up shares (quarter
//   elevons, half rudders, aileron weights) and the signs of the damping terms.
//
// Tolerances: table lookups at breakpoints return stored values exactly and a
// blend inside a cell differs from the hand formula by a few ulps, so
// kRoundoff (1e-12 on coefficients of order 1) is pure rounding margin. The
// derivative of pitch_control() is a central difference inside a linear cell:
// rounding error ~ eps |Cm| / h = 1e-16 * 0.1 / 1e-4 ~ 1e-13, hence
// kFiniteDifference = 1e-9 [1/rad].

#include "model/winged_body_aero.h"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "sim/config/aero_config.h"
#include "tests/shared_data.h"
#include "tests/shipped_winged_body.h"

namespace rlvsim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
/// [-] rounding of a table lookup and of the hand formulas (coefficients ~1).
constexpr double kRoundoff = 1e-12;
/// [1/rad] central difference inside a linear cell (see the file comment).
constexpr double kFiniteDifference = 1e-9;

const std::string kSsvTidy =
    std::string(RLVSIM_SHARED_DIR) + "/vehicle-data/aero/shuttle_ssv/ssv_aero_tidy_long.csv";

/// The Shuttle source: {table: {(key1, alpha_deg, key3): (c1, c2, c3)}}.
using SsvKey = std::array<double, 3>;
using SsvValues = std::array<double, 3>;
using SsvTables = std::map<std::string, std::map<SsvKey, SsvValues>>;

const SsvTables& ssv() {
  static const SsvTables tables = [] {
    std::ifstream in(kSsvTidy);
    if (!in) throw std::runtime_error("cannot open " + kSsvTidy + " (is ../shared there?)");
    SsvTables t;
    std::string line;
    bool header_seen = false;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (!header_seen) {  // table,key1_name,key1,alpha_deg,key3_name,key3,c1_name,c1,c2_name,c2,c3_name,c3
        header_seen = true;
        continue;
      }
      std::vector<std::string> f;
      std::stringstream s(line);
      for (std::string field; std::getline(s, field, ',');) f.push_back(field);
      if (f.size() != 12) throw std::runtime_error("unexpected row in " + kSsvTidy + ": " + line);
      t[f[0]][{std::stod(f[2]), std::stod(f[3]), std::stod(f[5])}] = {std::stod(f[7]), std::stod(f[9]),
                                                                       std::stod(f[11])};
    }
    return t;
  }();
  return tables;
}

SsvValues source(const std::string& table, double key1, double alpha_deg, double key3) {
  const auto& rows = ssv().at(table);
  const auto it = rows.find({key1, alpha_deg, key3});
  if (it == rows.end()) {
    throw std::runtime_error(table + " has no point (" + std::to_string(key1) + ", " + std::to_string(alpha_deg) +
                             ", " + std::to_string(key3) + ")");
  }
  return it->second;
}

/// The shipped data, with some terms switched off ("none") where a test
/// isolates one term.
WingedBodyAero shipped_model(const std::map<std::string, std::string>& overrides = {}) {
  return test::shipped_winged_body_aero(test::shipped_winged_body_config(overrides));
}

/// Basic data only plus the surfaces a longitudinal test looks at (the speed
/// brake's increment is nonzero even when closed, so it is off here).
const WingedBodyAero& longitudinal_model() {
  static const WingedBodyAero m = shipped_model({{"speed_brake", "none"}});
  return m;
}

AirData air_at(double mach, double alpha_deg, double beta_deg = 0.0, double airspeed = 1000.0,
               double q_Pa = 5000.0) {
  AirData a;
  a.mach = mach;
  a.alpha_rad = alpha_deg * kRadPerDeg;
  a.beta_rad = beta_deg * kRadPerDeg;
  a.airspeed_m_s = airspeed;
  a.dynamic_pressure_Pa = q_Pa;
  return a;
}

const Eigen::Vector3d kNoRates = Eigen::Vector3d::Zero();

Table constant(double v, const std::string& name) { return Table::constant(v, name); }

}  // namespace

TEST_CASE("At Mach 5 and alpha 30 deg the basic coefficients are the Shuttle table's CL 0.72 and CD 0.49") {
  const WingedBodyAeroCoefficients c = longitudinal_model().coefficients(air_at(5.0, 30.0), kNoRates, {});
  // Source row SSV_Aero_Longitudinal_Basic, Mach 5, alpha 30: CL 0.72044, CD 0.49216, CM -0.027.
  CHECK(c.CL == doctest::Approx(0.72044).epsilon(kRoundoff));
  CHECK(c.CD == doctest::Approx(0.49216).epsilon(kRoundoff));
  CHECK(c.Cm == doctest::Approx(-0.027).epsilon(kRoundoff));
  // vehicle-data README: "CL 0.72, CD 0.49 (L/D ~1.46)", quoted to two decimals.
  CHECK(std::abs(c.CL - 0.72) < 0.005);
  CHECK(std::abs(c.CD - 0.49) < 0.005);
  CHECK(c.CL / c.CD == doctest::Approx(1.46).epsilon(0.005));
}

TEST_CASE("Every source breakpoint of the basic table is reproduced, and Mach below 0.25 takes the 0.25 data") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  const WingedBodyAero& model = longitudinal_model();
  int checked = 0;
  for (const auto& entry : ssv().at("SSV_Aero_Longitudinal_Basic")) {
    // Not a structured binding: INFO captures it in a lambda, which clang 14 refuses.
    const auto& key = entry.first;
    const auto& v = entry.second;
    if (key[0] == 0.0) continue;  // Mach 0 blocks are placeholders (shuttle_ssv/README.md)
    const WingedBodyAeroCoefficients c = model.coefficients(air_at(key[0], key[1]), kNoRates, {});
    INFO("Mach " << key[0] << " alpha " << key[1]);
    CHECK(c.CL == doctest::Approx(v[0]).epsilon(kRoundoff).scale(1.0));
    CHECK(c.CD == doctest::Approx(v[1]).epsilon(kRoundoff).scale(1.0));
    CHECK(c.Cm == doctest::Approx(v[2]).epsilon(kRoundoff).scale(1.0));
    ++checked;
  }
  CHECK(checked == 371 - 14);  // 371 rows in the source, 14 of them at Mach 0
  const SsvValues m025 = source("SSV_Aero_Longitudinal_Basic", 0.25, 10.0, 1.0);
  const WingedBodyAeroCoefficients low = model.coefficients(air_at(0.1, 10.0), kNoRates, {});
  CHECK(low.CL == doctest::Approx(m025[0]).epsilon(kRoundoff));
  CHECK(low.Cm == doctest::Approx(m025[2]).epsilon(kRoundoff));
}

TEST_CASE("Between breakpoints the coefficients are the bilinear blend of the four source corners") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  // Cell Mach 4..5, alpha 25..30 deg; point at t_M = 0.25, t_alpha = 0.75.
  const double mach = 4.25, alpha = 28.75;
  const double tM = 0.25, ta = 0.75;
  const SsvValues c00 = source("SSV_Aero_Longitudinal_Basic", 4.0, 25.0, 1.0);
  const SsvValues c01 = source("SSV_Aero_Longitudinal_Basic", 4.0, 30.0, 1.0);
  const SsvValues c10 = source("SSV_Aero_Longitudinal_Basic", 5.0, 25.0, 1.0);
  const SsvValues c11 = source("SSV_Aero_Longitudinal_Basic", 5.0, 30.0, 1.0);
  auto blend = [&](int i) {
    return (1 - tM) * ((1 - ta) * c00[i] + ta * c01[i]) + tM * ((1 - ta) * c10[i] + ta * c11[i]);
  };
  const WingedBodyAeroCoefficients c = longitudinal_model().coefficients(air_at(mach, alpha), kNoRates, {});
  CHECK(c.CL == doctest::Approx(blend(0)).epsilon(kRoundoff));
  CHECK(c.CD == doctest::Approx(blend(1)).epsilon(kRoundoff));
  CHECK(c.Cm == doctest::Approx(blend(2)).epsilon(kRoundoff));
}

TEST_CASE("Four elevons together give the Shuttle elevator increment, one elevon a quarter, none at zero") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  const WingedBodyAero& model = longitudinal_model();
  const AirData air = air_at(5.0, 30.0);
  const WingedBodyAeroCoefficients clean = model.coefficients(air, kNoRates, {});
  const SsvValues basic = source("SSV_Aero_Longitudinal_Basic", 5.0, 30.0, 1.0);
  // Source: the elevon increment is 0 at 0 deg, so the clean vehicle is the basic one.
  CHECK(clean.CL == basic[0]);
  CHECK(clean.Cm == basic[2]);

  const double de = -10.0 * kRadPerDeg;
  const SsvValues inc = source("SSV_Aero_Longitudinal_Elevator", 5.0, 30.0, -10.0);  // DCLE, DCDE, DCME
  SurfaceDeflections all;
  all.inner_left_elevon_rad = all.inner_right_elevon_rad = all.outer_left_elevon_rad = all.outer_right_elevon_rad = de;
  const WingedBodyAeroCoefficients c = model.coefficients(air, kNoRates, all);
  CHECK(c.CL - clean.CL == doctest::Approx(inc[0]).epsilon(kRoundoff).scale(1.0));
  CHECK(c.CD - clean.CD == doctest::Approx(inc[1]).epsilon(kRoundoff).scale(1.0));
  CHECK(c.Cm - clean.Cm == doctest::Approx(inc[2]).epsilon(kRoundoff).scale(1.0));

  SurfaceDeflections one;
  one.inner_right_elevon_rad = de;
  const WingedBodyAeroCoefficients q = model.coefficients(air, kNoRates, one);
  CHECK(q.Cm - clean.Cm == doctest::Approx(0.25 * inc[2]).epsilon(kRoundoff).scale(1.0));
}

TEST_CASE("The body flap adds the source increment, which is zero at zero deflection") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  const WingedBodyAero& model = longitudinal_model();
  const AirData air = air_at(8.0, 40.0);
  const WingedBodyAeroCoefficients clean = model.coefficients(air, kNoRates, {});
  CHECK(clean.Cm == source("SSV_Aero_Longitudinal_Basic", 8.0, 40.0, 1.0)[2]);
  SurfaceDeflections d;
  d.body_flap_rad = 10.0 * kRadPerDeg;
  const SsvValues inc = source("SSV_Aero_Longitudinal_Bodyflap", 8.0, 40.0, 10.0);
  const WingedBodyAeroCoefficients c = model.coefficients(air, kNoRates, d);
  CHECK(c.CL - clean.CL == doctest::Approx(inc[0]).epsilon(kRoundoff).scale(1.0));
  CHECK(c.CD - clean.CD == doctest::Approx(inc[1]).epsilon(kRoundoff).scale(1.0));
  CHECK(c.Cm - clean.Cm == doctest::Approx(inc[2]).epsilon(kRoundoff).scale(1.0));
  CHECK(inc[2] < 0.0);  // trailing edge down pitches nose down (shuttle_ssv/README.md)
}

TEST_CASE("The speed brake adds the source increment, which is not zero when closed") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  const WingedBodyAero model = shipped_model();
  const AirData air = air_at(0.25, 0.0);
  const SsvValues basic = source("SSV_Aero_Longitudinal_Basic", 0.25, 0.0, 1.0);
  // Source SSV_Aero_Longitudinal_Speedbrake, Mach 0.25, alpha 0: dCD -0.0087 at 0 deg
  // (the basic data are for a reference speed-brake setting), and its 25 deg row.
  const SsvValues closed = source("SSV_Aero_Longitudinal_Speedbrake", 0.25, 0.0, 0.0);
  const SsvValues open25 = source("SSV_Aero_Longitudinal_Speedbrake", 0.25, 0.0, 25.0);
  CHECK(closed[1] == doctest::Approx(-0.0087));
  const WingedBodyAeroCoefficients c0 = model.coefficients(air, kNoRates, {});
  CHECK(c0.CD == doctest::Approx(basic[1] + closed[1]).epsilon(kRoundoff));
  SurfaceDeflections d;
  d.speed_brake_rad = 25.0 * kRadPerDeg;
  const WingedBodyAeroCoefficients c25 = model.coefficients(air, kNoRates, d);
  CHECK(c25.CD == doctest::Approx(basic[1] + open25[1]).epsilon(kRoundoff));
  CHECK(c25.Cm == doctest::Approx(basic[2] + open25[2]).epsilon(kRoundoff));
}

TEST_CASE("Sideslip follows C(beta) = sign(beta) C(|beta|) plus the speed-brake sideslip derivative") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  const WingedBodyAero model = shipped_model();
  for (double beta_deg : {4.0, -4.0}) {
    const double sign = beta_deg > 0 ? 1.0 : -1.0;
    const SsvValues basic = source("SSV_Aero_Lateral_Basic", 5.0, 30.0, 4.0);        // CY, CLN, CLL at |beta| 4
    const SsvValues per_deg = source("SSV_Aero_Lateral_Speedbrake", 5.0, 30.0, 0.0);  // DCYBSB... at dSB 0
    const WingedBodyAeroCoefficients c = model.coefficients(air_at(5.0, 30.0, beta_deg), kNoRates, {});
    INFO("beta " << beta_deg);
    CHECK(c.CS == doctest::Approx(sign * basic[0] + per_deg[0] * beta_deg).epsilon(kRoundoff).scale(1.0));
    CHECK(c.Cn == doctest::Approx(sign * basic[1] + per_deg[1] * beta_deg).epsilon(kRoundoff).scale(1.0));
    CHECK(c.Cl == doctest::Approx(sign * basic[2] + per_deg[2] * beta_deg).epsilon(kRoundoff).scale(1.0));
  }
}

TEST_CASE("Differential outer elevons roll the vehicle with half the Shuttle aileron derivative") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  const WingedBodyAero model = shipped_model();
  const AirData air = air_at(5.0, 30.0);
  const SsvValues per_deg = source("SSV_Aero_Lateral_Aileron", 5.0, 30.0, 0.0);  // CYDA, CLNDA, CLLDA at dE 0
  SurfaceDeflections d;
  d.outer_left_elevon_rad = 5.0 * kRadPerDeg;
  d.outer_right_elevon_rad = -5.0 * kRadPerDeg;
  // da = w_outer (5 - (-5))/2 = 0.5 * 5 = 2.5 deg; the mean elevon stays 0.
  const WingedBodyAeroCoefficients c = model.coefficients(air, kNoRates, d);
  CHECK(c.Cl == doctest::Approx(2.5 * per_deg[2]).epsilon(kRoundoff).scale(1.0));
  CHECK(c.Cn == doctest::Approx(2.5 * per_deg[1]).epsilon(kRoundoff).scale(1.0));
  CHECK(c.Cl > 0.0);  // left trailing edge down rolls right
  // All four differential: the whole Shuttle aileron of 5 deg.
  d.inner_left_elevon_rad = 5.0 * kRadPerDeg;
  d.inner_right_elevon_rad = -5.0 * kRadPerDeg;
  CHECK(model.coefficients(air, kNoRates, d).Cl == doctest::Approx(5.0 * per_deg[2]).epsilon(kRoundoff).scale(1.0));
}

TEST_CASE("Each rudder carries half the Shuttle rudder derivative") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  const WingedBodyAero model = shipped_model();
  const AirData air = air_at(0.6, 10.0);
  const SsvValues per_deg = source("SSV_Aero_Lateral_Rudder", 0.6, 10.0, 0.0);  // CYDR, CLNDR, CLLDR at dSB 0
  SurfaceDeflections both;
  both.left_rudder_rad = both.right_rudder_rad = 5.0 * kRadPerDeg;
  const WingedBodyAeroCoefficients c = model.coefficients(air, kNoRates, both);
  CHECK(c.CS == doctest::Approx(5.0 * per_deg[0]).epsilon(kRoundoff).scale(1.0));
  CHECK(c.Cn == doctest::Approx(5.0 * per_deg[1]).epsilon(kRoundoff).scale(1.0));
  CHECK(c.Cn < 0.0);  // trailing edge left yaws the nose left
  SurfaceDeflections left;
  left.left_rudder_rad = 5.0 * kRadPerDeg;
  CHECK(model.coefficients(air, kNoRates, left).CS == doctest::Approx(2.5 * per_deg[0]).epsilon(kRoundoff).scale(1.0));
}

TEST_CASE("Rate damping opposes the rates with the tabulated derivatives") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  const WingedBodyAero model = shipped_model();
  const double V = 1500.0, b = 4.2, c = 2.1;
  const AirData air = air_at(4.47, 30.0, 0.0, V);
  const WingedBodyAeroCoefficients still = model.coefficients(air, kNoRates, {});
  // Roll rate: JSBSim extract, Clp = -0.2094 at Mach 4.47, per unit p b/2V.
  const double p = 0.2;
  const WingedBodyAeroCoefficients rolling = model.coefficients(air, Eigen::Vector3d(p, 0.0, 0.0), {});
  CHECK(rolling.Cl - still.Cl == doctest::Approx(-0.2094 * p * b / (2 * V)).epsilon(1e-9));
  CHECK(rolling.Cl - still.Cl < 0.0);
  // Pitch rate: the Cmq estimate, recomputed here from the source basic table by
  // the formula of derive_aero.py, Cmq = -2 (l/c)^2 I dCN/dalpha, at Mach 5
  // (alpha 30 deg, central difference over 25..35 deg).
  const double I = 2.0 * (0.25 - 2.0 * 0.65 / 3.0 + 0.65 * 0.65 / 2.0);
  auto cn = [](double alpha_deg) {
    const SsvValues v = source("SSV_Aero_Longitudinal_Basic", 5.0, alpha_deg, 1.0);
    return v[0] * std::cos(alpha_deg * kRadPerDeg) + v[1] * std::sin(alpha_deg * kRadPerDeg);
  };
  const double cmq = -2.0 * std::pow(6.5 / 2.1, 2) * I * (cn(35.0) - cn(25.0)) / (10.0 * kRadPerDeg);
  const AirData air5 = air_at(5.0, 30.0, 0.0, V);
  const double q = 0.1;
  const double dCm = model.coefficients(air5, Eigen::Vector3d(0.0, q, 0.0), {}).Cm -
                     model.coefficients(air5, kNoRates, {}).Cm;
  // The file holds Cmq to 6 significant digits.
  CHECK(dCm == doctest::Approx(cmq * q * c / (2 * V)).epsilon(1e-5));
  CHECK(dCm < 0.0);
  // Yaw rate damps yaw (Cnr < 0 over the JSBSim range).
  const double r = 0.1;
  CHECK(model.coefficients(air, Eigen::Vector3d(0.0, 0.0, r), {}).Cn - still.Cn < 0.0);
}

TEST_CASE("Eq. 23 at alpha 30 deg: the drag opposes the air velocity and the lift is normal to it") {
  WingedBodyAeroParameters p;
  p.basic.CL = constant(0.5, "CL");
  p.basic.CD = constant(0.2, "CD");
  const WingedBodyAero model(p);
  const double qS = 5000.0 * 7.6;
  const AirData air = air_at(3.0, 30.0);
  const Eigen::Vector3d F = model.evaluate(air, kNoRates, {}, p.mrc_body_m).loads.F_body_N;
  // Hand: F = qS [-CD cos a + CL sin a, 0, -CD sin a - CL cos a], cos 30 = 0.8660254038, sin 30 = 0.5.
  CHECK(F.x() == doctest::Approx(qS * (-0.2 * 0.8660254037844386 + 0.5 * 0.5)).epsilon(kRoundoff));
  CHECK(F.y() == doctest::Approx(0.0).scale(qS).epsilon(kRoundoff));
  CHECK(F.z() == doctest::Approx(qS * (-0.2 * 0.5 - 0.5 * 0.8660254037844386)).epsilon(kRoundoff));
  // The air velocity in body axes is V [cos a, 0, sin a] (air_data.h); the lift
  // direction is [sin a, 0, -cos a] (normal to it, "up").
  const Eigen::Vector3d v_hat(std::cos(air.alpha_rad), 0.0, std::sin(air.alpha_rad));
  const Eigen::Vector3d lift_hat(std::sin(air.alpha_rad), 0.0, -std::cos(air.alpha_rad));
  CHECK(F.dot(v_hat) == doctest::Approx(-0.2 * qS).epsilon(kRoundoff));
  CHECK(F.dot(lift_hat) == doctest::Approx(0.5 * qS).epsilon(kRoundoff));
}

TEST_CASE("Moments are transferred from the moment reference centre to the CM by the hand formula") {
  WingedBodyAeroParameters p;
  p.basic.CL = constant(0.6, "CL");
  p.basic.CD = constant(0.3, "CD");
  p.basic.Cm = constant(-0.02, "Cm");
  p.lateral_basic.CY = constant(0.0, "CY");
  p.rudder_per_rad.CY = constant(0.1, "CY_dr");   // a side force from the rudders
  p.rudder_per_rad.Cn = constant(-0.05, "Cn_dr");
  p.rudder_per_rad.Cl = constant(0.01, "Cl_dr");
  p.mrc_body_m = Eigen::Vector3d(-4.225, 0.0, 0.1);
  const WingedBodyAero model(p);
  SurfaceDeflections d;
  d.left_rudder_rad = d.right_rudder_rad = 0.2;  // dr = 0.5 (0.2 + 0.2) = 0.2 rad
  const Eigen::Vector3d cm(-3.9, 0.01, 0.03);
  const double q = 8000.0, S = 7.6, b = 4.2, c = 2.1, a = 20.0 * kRadPerDeg;
  const AirData air = air_at(2.0, 20.0, 0.0, 600.0, q);
  const AeroLoads L = model.evaluate(air, kNoRates, d, cm).loads;
  // Hand: CS = 0.1 * 0.2, Cn = -0.05 * 0.2, Cl = 0.01 * 0.2.
  const double CS = 0.02, Cn = -0.01, Cl = 0.002;
  const double Fx = q * S * (-0.3 * std::cos(a) + 0.6 * std::sin(a));
  const double Fy = q * S * CS;
  const double Fz = q * S * (-0.3 * std::sin(a) - 0.6 * std::cos(a));
  const double dx = -4.225 - (-3.9), dy = 0.0 - 0.01, dz = 0.1 - 0.03;  // r_mrc - r_cm
  CHECK(L.F_body_N.x() == doctest::Approx(Fx).epsilon(kRoundoff));
  CHECK(L.F_body_N.y() == doctest::Approx(Fy).epsilon(kRoundoff));
  CHECK(L.F_body_N.z() == doctest::Approx(Fz).epsilon(kRoundoff));
  CHECK(L.M_cm_body_N_m.x() == doctest::Approx(q * S * b * Cl + (dy * Fz - dz * Fy)).epsilon(kRoundoff));
  CHECK(L.M_cm_body_N_m.y() == doctest::Approx(q * S * c * -0.02 + (dz * Fx - dx * Fz)).epsilon(kRoundoff));
  CHECK(L.M_cm_body_N_m.z() == doctest::Approx(q * S * b * Cn + (dx * Fy - dy * Fx)).epsilon(kRoundoff));
}

TEST_CASE("pitch_control gives Cm about the CM and the table slopes of the elevons and the body flap") {
  RLVSIM_SKIP_WITHOUT_SHARED(kSsvTidy);
  const WingedBodyAero& model = longitudinal_model();
  SurfaceDeflections d;
  d.inner_left_elevon_rad = d.inner_right_elevon_rad = d.outer_left_elevon_rad = d.outer_right_elevon_rad =
      -7.5 * kRadPerDeg;  // mid-cell between the -10 and -5 deg breakpoints
  d.body_flap_rad = 7.5 * kRadPerDeg;  // mid-cell between 5 and 10 deg
  const Eigen::Vector3d mrc = model.parameters().mrc_body_m;
  const PitchControlDerivatives pc = model.pitch_control(5.0, 30.0 * kRadPerDeg, d, mrc);
  const double elevon_slope = (source("SSV_Aero_Longitudinal_Elevator", 5.0, 30.0, -5.0)[2] -
                               source("SSV_Aero_Longitudinal_Elevator", 5.0, 30.0, -10.0)[2]) /
                              (5.0 * kRadPerDeg);
  const double flap_slope = (source("SSV_Aero_Longitudinal_Bodyflap", 5.0, 30.0, 10.0)[2] -
                             source("SSV_Aero_Longitudinal_Bodyflap", 5.0, 30.0, 5.0)[2]) /
                            (5.0 * kRadPerDeg);
  CHECK(pc.dCm_d_elevon_per_rad == doctest::Approx(elevon_slope).epsilon(kFiniteDifference).scale(1.0));
  CHECK(pc.dCm_d_body_flap_per_rad == doctest::Approx(flap_slope).epsilon(kFiniteDifference).scale(1.0));
  const WingedBodyAeroCoefficients c = model.coefficients(air_at(5.0, 30.0), kNoRates, d);
  CHECK(pc.Cm_cm == doctest::Approx(c.Cm).epsilon(kRoundoff));  // CM at the MRC
  CHECK(pc.CL == c.CL);
  // CM 0.3 m ahead of the MRC: Cm_cm = Cm + (dz Fx - dx Fz)/c with d = r_mrc - r_cm = (-0.3, 0, 0).
  const double a = 30.0 * kRadPerDeg;
  const double CFz = -c.CD * std::sin(a) - c.CL * std::cos(a);
  const PitchControlDerivatives fwd = model.pitch_control(5.0, a, d, mrc + Eigen::Vector3d(0.3, 0.0, 0.0));
  CHECK(fwd.Cm_cm == doctest::Approx(c.Cm - (-0.3) * CFz / 2.1).epsilon(kRoundoff));
  CHECK(fwd.Cm_cm < c.Cm);  // a forward CM is more nose-down
}

TEST_CASE("A table in degrees or a side force at zero sideslip is refused with the table's name") {
  WingedBodyAeroParameters p;
  p.basic.CL = Table("CL(mach, alpha_deg) from test", {{"mach", {0.5, 2.0}}, {"alpha_deg", {0.0, 10.0}}},
                     {0.0, 0.4, 0.0, 0.3});
  CHECK_THROWS_WITH_AS(WingedBodyAero{p}, doctest::Contains("CL(mach, alpha_deg) from test"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(WingedBodyAero{p}, doctest::Contains("expected (mach, alpha_rad)"), std::invalid_argument);

  WingedBodyAeroParameters q;
  q.lateral_basic.CY = Table("CY(mach, alpha_rad, beta_rad) from test",
                             {{"mach", {0.5, 2.0}}, {"alpha_rad", {0.0, 0.2}}, {"beta_rad", {0.0, 0.1}}},
                             {0.0, -0.1, 0.0, -0.1, 0.01, -0.1, 0.0, -0.1});
  CHECK_THROWS_WITH_AS(WingedBodyAero{q}, doctest::Contains("at beta 0"), std::invalid_argument);

  WingedBodyAeroParameters r;
  r.reference_chord_m = 0.0;
  CHECK_THROWS_WITH_AS(WingedBodyAero{r}, doctest::Contains("reference_chord_m"), std::invalid_argument);
}

}  // namespace rlvsim

namespace rlvsim {
namespace {

// The analytic surface derivatives (table slopes) against central differences
// of the whole build-up at zero deflections, over flight conditions between
// and on breakpoints. The difference step 1e-4 rad lies inside every
// deflection cell (>= 5 deg), so a central difference is exact up to
// rounding, ~eps |C| / h ~ 1e-12 per coefficient: kFiniteDifference.
TEST_CASE("surface_effectiveness and pitch_control_slopes equal central differences of the build-up") {
  const WingedBodyAero model = shipped_model();
  const WingedBodyAeroParameters& p = model.parameters();
  const double h = 1e-4;
  const Eigen::Vector3d cm = p.mrc_body_m + Eigen::Vector3d(0.2, 0.0, 0.05);
  for (double mach : {0.4, 0.9, 1.2, 2.3, 5.0, 7.7}) {
    for (double alpha_deg : {-3.0, 0.0, 7.3, 20.0, 29.5, 40.0}) {
      const double a = alpha_deg * kRadPerDeg;
      const AirData air = air_at(mach, alpha_deg);
      const auto C = [&](const SurfaceDeflections& d) { return model.coefficients(air, kNoRates, d); };
      const SurfaceEffectiveness e = model.surface_effectiveness(mach, a);
      SurfaceDeflections plus, minus;
      // Differentially (left +h, right -h), as the allocation moves them: the mean deflection stays 0.
      plus.outer_left_elevon_rad = minus.outer_right_elevon_rad = h;
      minus.outer_left_elevon_rad = plus.outer_right_elevon_rad = -h;
      const double da = p.aileron_weight_outer * h;
      CHECK(e.dCl_d_aileron_per_rad ==
            doctest::Approx((C(plus).Cl - C(minus).Cl) / (2 * da)).epsilon(kFiniteDifference).scale(1.0));
      SurfaceDeflections rp, rm;
      rp.left_rudder_rad = h;
      rm.left_rudder_rad = -h;
      const double dr = p.rudder_share * h;
      CHECK(e.dCn_d_rudder_per_rad ==
            doctest::Approx((C(rp).Cn - C(rm).Cn) / (2 * dr)).epsilon(kFiniteDifference).scale(1.0));
      SurfaceDeflections sb;
      sb.speed_brake_rad = h;
      CHECK(e.dCm_d_speed_brake_per_rad ==
            doctest::Approx((C(sb).Cm - C(SurfaceDeflections{}).Cm) / h).epsilon(kFiniteDifference).scale(1.0));

      const PitchControlDerivatives pc = model.pitch_control_slopes(mach, a, SurfaceDeflections{}, cm);
      const auto cm_at = [&](double elevons, double flap) {
        SurfaceDeflections d;
        d.inner_left_elevon_rad = d.inner_right_elevon_rad = d.outer_left_elevon_rad = d.outer_right_elevon_rad =
            elevons;
        d.body_flap_rad = flap;
        return model.pitch_control(mach, a, d, cm).Cm_cm;
      };
      CHECK(pc.dCm_d_elevon_per_rad ==
            doctest::Approx((cm_at(h, 0) - cm_at(-h, 0)) / (2 * h)).epsilon(kFiniteDifference).scale(1.0));
      CHECK(pc.dCm_d_body_flap_per_rad ==
            doctest::Approx((cm_at(0, h) - cm_at(0, -h)) / (2 * h)).epsilon(kFiniteDifference).scale(1.0));
    }
  }
}

}  // namespace
}  // namespace rlvsim
