// Validates US1976Atmosphere (model/us1976_atmosphere.h) from -5 km to 1000 km.
//
// Truth:
// - ../shared/vehicle-data/atmosphere/ussa1976_validation_points.csv: published
//   US 1976 values (PDAS table of R. Carmichael, Table I values as quoted by the
//   rayference/ussa1976 and poliastro test suites), each row naming its source.
//   The file is read at run time; the test fails if it is missing.
// - NOAA-S/T 76-1562 ("the report") Table 4 layer base temperatures and
//   pressures, printed to 7 significant digits; Table 8 (M/M0, 80-86 km); the
//   sea-level values.
// - Physics: hydrostatic equilibrium dp/dZ = -rho g below 86 km, where US76 is
//   hydrostatic by construction; continuity in altitude.
//
// Tolerances:
// - kTableTolerance = 0.1 %: the project's acceptance criterion. The tables carry
//   4 to 5 significant digits (rounding up to 5e-4 relative), and the model's
//   own integration error above 86 km is below 1e-6.
// - kPrintedDigitsTolerance = 1e-6: Table 4 prints 7 significant digits
//   (rounding at most 5e-7 relative for a leading digit of 1).
// - kJumpTolerance = 1e-6: the brief's bound on a relative jump at a boundary.
//   The largest physical change across the 0.2 mm probe is 3e-8 (pressure scale
//   height >= 5.8 km), and the report's own T jump at 86 km is 5.1e-7.

#include "model/us1976_atmosphere.h"
#include "tests/shared_data.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rlvsim {
namespace {

constexpr double kTableTolerance = 1e-3;          // [-] project acceptance criterion
constexpr double kPrintedDigitsTolerance = 1e-6;  // [-] 7 printed significant digits
constexpr double kJumpTolerance = 1e-6;           // [-] allowed relative jump at a boundary
constexpr double kProbeHalfWidth_m = 1e-4;        // [m] probe either side of a boundary

// Report constants (Table 2) used to build independent expectations.
constexpr double kR0 = 6356766.0;   // [m] r0
constexpr double kG0 = 9.80665;     // [m/s^2] g0
constexpr double kRStar = 8314.32;  // [J/(kmol K)] R*
constexpr double kGamma = 1.4;      // [-]

double relative_error(double value, double reference) { return (value - reference) / reference; }

/// Geometric altitude [m] of a geopotential altitude [m'] (report section 1.2.1).
double geometric_from_geopotential(double h_m) { return kR0 * h_m / (kR0 - h_m); }

struct ValidationRow {
  std::string alt_type;  // "Z" geometric or "H" geopotential
  double alt_m = 0.0;
  // T [K], p [Pa], rho [kg/m^3], a [m/s], mu [Pa s]; NaN where the source gives none.
  std::array<double, 5> values{};
  std::string line;
};

const std::string kValidationPoints =
    std::string(RLVSIM_SHARED_DIR) + "/vehicle-data/atmosphere/ussa1976_validation_points.csv";

std::vector<ValidationRow> read_validation_points() {
  const std::string& path = kValidationPoints;
  std::ifstream in(path);
  if (!in) {
    FAIL("cannot open " << path
                        << ": ../shared is missing (the shared vehicle-data folder must sit "
                           "beside the repository)");
  }
  std::vector<ValidationRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("alt_type", 0) == 0) continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    // The 8th field (source) may itself contain commas: take the first 7 only.
    while (fields.size() < 7 && std::getline(ss, field, ',')) fields.push_back(field);
    REQUIRE_MESSAGE(fields.size() >= 2, "malformed row in " << path << ": " << line);
    fields.resize(7);
    ValidationRow row;
    row.alt_type = fields[0];
    row.alt_m = std::stod(fields[1]);
    for (int q = 0; q < 5; ++q) {
      row.values[q] =
          fields[2 + q].empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(fields[2 + q]);
    }
    row.line = line;
    REQUIRE_MESSAGE((row.alt_type == "Z" || row.alt_type == "H"), "unknown alt_type in: " << line);
    rows.push_back(row);
  }
  REQUIRE_MESSAGE(!rows.empty(), "no data rows in " << path);
  return rows;
}

std::array<double, 5> quantities(const AtmosphereState& s) {
  return {s.temperature_K, s.pressure_Pa, s.density_kg_m3, s.speed_of_sound_m_s, s.viscosity_Pa_s};
}

const std::array<std::string, 5> kNames = {"T", "p", "rho", "a", "mu"};

}  // namespace

TEST_CASE("US 1976 matches every published validation point within 0.1 percent") {
  RLVSIM_SKIP_WITHOUT_SHARED(kValidationPoints);
  const US1976Atmosphere atmosphere;
  const std::vector<ValidationRow> rows = read_validation_points();
  // Worst error per quantity, separately below and above 86 km geometric.
  struct Worst {
    double error = 0.0;
    std::string where;
    int count = 0;
  };
  std::array<std::array<Worst, 5>, 2> worst{};
  std::array<int, 5> count{};
  for (const ValidationRow& row : rows) {
    const double z_m = row.alt_type == "H" ? geometric_from_geopotential(row.alt_m) : row.alt_m;
    const auto model = quantities(atmosphere.at(z_m));
    const std::string where =
        row.alt_type + " = " + std::to_string(static_cast<long>(row.alt_m)) + " m";
    for (int q = 0; q < 5; ++q) {
      if (std::isnan(row.values[q])) continue;
      const double e = relative_error(model[q], row.values[q]);
      CHECK_MESSAGE(std::abs(e) <= kTableTolerance, kNames[q] << " at " << where << ": model "
                                                              << model[q] << ", table " << row.values[q]
                                                              << " (relative error " << e << ")");
      ++count[q];
      Worst& w = worst[z_m > 86000.0 ? 1 : 0][q];
      ++w.count;
      if (std::abs(e) >= w.error) {
        w.error = std::abs(e);
        w.where = where;
      }
    }
  }
  for (int region = 0; region < 2; ++region) {
    for (int q = 0; q < 5; ++q) {
      const Worst& w = worst[region][q];
      if (w.count == 0) continue;
      MESSAGE((region == 0 ? "Z <= 86 km" : "Z >  86 km")
              << ": largest relative error in " << kNames[q] << " over " << w.count
              << " points: " << w.error << " at " << w.where);
    }
  }
  // Every quantity the brief names must have been checked somewhere.
  CHECK(count[0] > 0);
  CHECK(count[1] > 0);
  CHECK(count[2] > 0);
}

TEST_CASE("sea level has the defining values of the standard") {
  const AtmosphereState s = US1976Atmosphere().at(0.0);
  // Report Table 2 / Table I sea-level values: T0 = 288.15 K, P0 = 101325 Pa
  // (defining, exact), rho0 = 1.2250 kg/m^3 and a0 = 340.294 m/s (printed to 5
  // and 6 digits: tolerance half a unit of the last digit).
  CHECK(s.temperature_K == doctest::Approx(288.15).epsilon(1e-12));
  CHECK(s.pressure_Pa == doctest::Approx(101325.0).epsilon(1e-12));
  CHECK(std::abs(s.density_kg_m3 - 1.2250) <= 0.5e-4);
  CHECK(std::abs(s.speed_of_sound_m_s - 340.294) <= 0.5e-3);
  // Report Table I: mu0 = 1.7894e-5 Pa s (5 digits).
  CHECK(std::abs(s.viscosity_Pa_s - 1.7894e-5) <= 0.5e-9);
}

TEST_CASE("layer base temperatures and pressures reproduce table 4 of the report") {
  const US1976Atmosphere atmosphere;
  struct Base {
    double h_m, t_K, p_Pa;
  };
  // NOAA-S/T 76-1562 Table 4: H_b [m'], T_M,b [K], P_b [Pa]; 84852 m' is the top
  // of the last layer (86 km geometric).
  const std::array<Base, 8> bases = {{{0.0, 288.15, 101325.0},
                                      {11000.0, 216.65, 22632.06},
                                      {20000.0, 216.65, 5474.889},
                                      {32000.0, 228.65, 868.0187},
                                      {47000.0, 270.65, 110.9063},
                                      {51000.0, 270.65, 66.93887},
                                      {71000.0, 214.65, 3.956420},
                                      {84852.0, 186.946, 0.3733836}}};
  for (const Base& b : bases) {
    const AtmosphereState s = atmosphere.at(geometric_from_geopotential(b.h_m));
    // a = sqrt(gamma R* T_M / M0) recovers the molecular-scale temperature.
    const double t_m = s.speed_of_sound_m_s * s.speed_of_sound_m_s * 28.9644 / (kGamma * kRStar);
    INFO("H_b = " << b.h_m << " m'");
    CHECK(std::abs(relative_error(t_m, b.t_K)) <= kPrintedDigitsTolerance);
    CHECK(std::abs(relative_error(s.pressure_Pa, b.p_Pa)) <= kPrintedDigitsTolerance);
  }
}

TEST_CASE("between 80 and 86 km the kinetic temperature is T_M times the table 8 weight ratio") {
  // Report Table 8: M/M0 at 80.0, 80.5, ..., 86.0 km geometric. The model uses
  // these nodes as data, so only floating-point rounding remains at the nodes;
  // between them the ratio must fall monotonically (the header's promise).
  constexpr double kNodeTolerance = 1e-9;
  const std::array<double, 13> ratio = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                        0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                        0.999694, 0.999641, 0.999579};
  const US1976Atmosphere atmosphere;
  // a = sqrt(gamma R* T_M / M0) recovers the molecular-scale temperature.
  auto weight_ratio = [&](double z) {
    const AtmosphereState s = atmosphere.at(z);
    const double t_m = s.speed_of_sound_m_s * s.speed_of_sound_m_s * 28.9644 / (kGamma * kRStar);
    return s.temperature_K / t_m;
  };
  for (int k = 0; k < 13; ++k) {
    const double z = 80000.0 + 500.0 * k;
    INFO("Z = " << z << " m");
    CHECK(std::abs(weight_ratio(z) - ratio[k]) <= kNodeTolerance);
  }
  double previous = weight_ratio(80000.0);
  bool monotone = true;
  for (double z = 80010.0; z <= 86000.0; z += 10.0) {
    const double r = weight_ratio(z);
    if (r > previous + 1e-15) monotone = false;
    previous = r;
  }
  CHECK(monotone);
  // Below 80 km the ratio is exactly 1 (T = T_M).
  CHECK(std::abs(weight_ratio(79000.0) - 1.0) <= kNodeTolerance);
}

TEST_CASE("every layer boundary and the 86 km junction are continuous") {
  const US1976Atmosphere atmosphere;
  std::vector<double> boundaries_m;
  // Lower layer boundaries, defined in geopotential altitude (report Table 4).
  for (double h : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
    boundaries_m.push_back(geometric_from_geopotential(h));
  }
  // 80 km: M/M0 starts to fall (Table 8). 86 km: the junction of the two
  // regions. 91/110/120 km: temperature segments. 100 km: N2 leaves mixing.
  // 115 km: eddy diffusion ends. 149/150 km: hydrogen. 500 km: H flux ends.
  for (double z : {80e3, 86e3, 91e3, 100e3, 110e3, 115e3, 120e3, 149e3, 150e3, 500e3}) {
    boundaries_m.push_back(z);
  }
  for (double z : boundaries_m) {
    const auto below = quantities(atmosphere.at(z - kProbeHalfWidth_m));
    const auto above = quantities(atmosphere.at(z + kProbeHalfWidth_m));
    for (int q = 0; q < 5; ++q) {
      const double jump = relative_error(above[q], below[q]);
      CHECK_MESSAGE(std::abs(jump) < kJumpTolerance,
                    kNames[q] << " jumps by " << jump << " (relative) at Z = " << z << " m");
    }
  }
}

TEST_CASE("the whole domain is finite, positive and free of jumps at a 1 m sweep") {
  const US1976Atmosphere atmosphere;
  double worst_jump = 0.0;
  double worst_z = 0.0;
  int bad = 0;
  for (double z = US1976Atmosphere::kMinAltitude_m; z <= US1976Atmosphere::kMaxAltitude_m; z += 1.0) {
    const auto below = quantities(atmosphere.at(z - 0.5e-3));
    const auto above = quantities(atmosphere.at(z + 0.5e-3));
    for (int q = 0; q < 5; ++q) {
      if (!(std::isfinite(below[q]) && below[q] > 0.0)) ++bad;
      const double jump = std::abs(relative_error(above[q], below[q]));
      if (jump > worst_jump) {
        worst_jump = jump;
        worst_z = z;
      }
    }
  }
  CHECK(bad == 0);
  // Over 1 mm the physical change is at most 1.7e-7 (scale height >= 5.8 km).
  CHECK_MESSAGE(worst_jump < kJumpTolerance,
                "largest relative change over 1 mm: " << worst_jump << " at Z = " << worst_z << " m");
}

TEST_CASE("below 86 km the pressure obeys hydrostatic equilibrium with r0 gravity") {
  // US76 below 86 km: dp/dZ = -rho g, g = g0 (r0 / (r0 + Z))^2 (report section
  // 1.2.1). A central difference over +/- 0.5 m has truncation error ~ (0.5 m /
  // 6 km)^2 / 6 ~ 1e-9; we allow 1e-7 for rounding of the p differences.
  constexpr double kHydrostaticTolerance = 1e-7;
  constexpr double kStep_m = 0.5;
  const US1976Atmosphere atmosphere;
  for (double z = -4000.0; z <= 85000.0; z += 1000.0) {
    const double dp_dz =
        (atmosphere.at(z + kStep_m).pressure_Pa - atmosphere.at(z - kStep_m).pressure_Pa) /
        (2.0 * kStep_m);
    const double g = kG0 * (kR0 / (kR0 + z)) * (kR0 / (kR0 + z));
    const double rho_g = atmosphere.at(z).density_kg_m3 * g;
    INFO("Z = " << z << " m");
    CHECK(std::abs(relative_error(-dp_dz, rho_g)) <= kHydrostaticTolerance);
  }
}

TEST_CASE("above 86 km speed of sound uses the kinetic temperature and the local molecular weight") {
  const US1976Atmosphere atmosphere;
  // Report Table I at 1000 km: T = 1000.0 K, p = 7.5138e-9 Pa, rho = 3.561e-15
  // kg/m^3, so M = rho R* T / p = 3.9405 kg/kmol and a = sqrt(gamma R* T / M).
  // Tolerance: rho's 4 digits (1.4e-4 relative) propagate as half into a.
  const double m_1000 = 3.561e-15 * kRStar * 1000.0 / 7.5138e-9;
  const double a_1000 = std::sqrt(kGamma * kRStar * 1000.0 / m_1000);
  const AtmosphereState s = atmosphere.at(1000e3);
  CHECK(std::abs(relative_error(s.speed_of_sound_m_s, a_1000)) <= 1e-4);
  // Sutherland's law (report eq. 51) at the kinetic temperature, extrapolated.
  const double t = s.temperature_K;
  CHECK(s.viscosity_Pa_s == doctest::Approx(1.458e-6 * t * std::sqrt(t) / (t + 110.4)).epsilon(1e-12));
}

TEST_CASE("outside the domain the model clamps by default and throws when built to") {
  const US1976Atmosphere clamping;
  const auto low_edge = quantities(clamping.at(US1976Atmosphere::kMinAltitude_m));
  const auto below = quantities(clamping.at(-6000.0));
  const auto high_edge = quantities(clamping.at(US1976Atmosphere::kMaxAltitude_m));
  const auto above = quantities(clamping.at(1.2e6));
  for (int q = 0; q < 5; ++q) {
    CHECK(below[q] == low_edge[q]);
    CHECK(above[q] == high_edge[q]);
  }

  US1976AtmosphereConfig config;
  config.out_of_domain = US1976AtmosphereConfig::OutOfDomain::kThrow;
  const US1976Atmosphere throwing(config);
  CHECK_NOTHROW(throwing.at(US1976Atmosphere::kMinAltitude_m));
  CHECK_NOTHROW(throwing.at(US1976Atmosphere::kMaxAltitude_m));
  CHECK_THROWS_AS(throwing.at(-5000.5), std::out_of_range);
  CHECK_THROWS_AS(throwing.at(1000000.5), std::out_of_range);
  try {
    throwing.at(-7250.0);
    FAIL("no exception below the domain");
  } catch (const std::out_of_range& e) {
    CHECK(std::string(e.what()).find("-7250") != std::string::npos);
  }

  CHECK_THROWS_AS(clamping.at(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST_CASE("geopotential and geometric altitude conversions are inverse and match r0") {
  // H = r0 Z / (r0 + Z): the report's top base H = 84852 m' (Table 4, rounded to
  // the metre) is 86 km geometric.
  CHECK(std::abs(US1976Atmosphere::geopotential_from_geometric_m(86000.0) - 84852.0) <= 0.5);
  for (double z : {-5000.0, 0.0, 11019.0, 86000.0, 1e6}) {
    const double h = US1976Atmosphere::geopotential_from_geometric_m(z);
    CHECK(US1976Atmosphere::geometric_from_geopotential_m(h) == doctest::Approx(z).epsilon(1e-12));
  }
}

}  // namespace rlvsim
