// Validates TableAtmosphere, the user-table atmosphere of paper section 3.4.
//
// Truth:
//  1. An analytic isothermal atmosphere p = p0 exp(-h/H), rho = p/(R T0):
//     ln p and ln rho are linear in h, so log interpolation must reproduce it
//     between breakpoints to rounding (linear interpolation of p would be off
//     by percents on the 5-20 km cells used), and "extrapolate" must continue
//     it beyond the table.
//  2. The US Standard Atmosphere 1976 table of PDAS (R. Carmichael, public
//     domain; vehicle-data/atmosphere/ussa1976_validation_points.csv, rows
//     "PDAS table -2..86 km"): speed of sound and Sutherland viscosity from the
//     tabulated T must match the tabulated a and mu to the table's rounding,
//     and across the isothermal 12-20 km layer log interpolation must predict
//     the tabulated 16 km p and rho to the rounding plus the small bend that
//     geometric (not geopotential) altitude gives ln p.
//  3. The EarthGRAM-2016 profile in vehicle-data/wind, read through the CSV
//     reader: every tabulated value comes back; a agrees with EarthGRAM's to
//     the accuracy of a constant-composition ideal gas.
// Tolerances are named below with their reasons.

#include "model/table_atmosphere.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/csv_table.h"
#include "tests/shared_data.h"

namespace rlvsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// [-] relative. ln p is at most ~25 in magnitude here; its interpolation
/// rounds to a few ulps of 25 (absolute in ln p, i.e. relative in p) and exp
/// adds one ulp: ~1e-14. The brief's 1e-12 leaves ample margin.
constexpr double kIsothermalTolerance = 1e-12;
/// [-] relative; exp(ln x) returns x to about |ln x| + 1 ulps (|ln x| <= 25).
constexpr double kRoundTrip = 64.0 * kEps;

// ---- 1. Analytic isothermal atmosphere (arbitrary but physical numbers) ----
constexpr double kT0_K = 250.0;            // [K] test choice
constexpr double kP0_Pa = 101325.0;        // [Pa] test choice (sea-level standard)
constexpr double kR_J_kgK = 287.05287;     // [J/(kg K)] ICAO Doc 7488
constexpr double kG0_m_s2 = 9.80665;       // [m/s^2] standard gravity
constexpr double kScaleHeight_m = kR_J_kgK * kT0_K / kG0_m_s2;  // H = R T / g0

double isothermal_p(double h) { return kP0_Pa * std::exp(-h / kScaleHeight_m); }
double isothermal_rho(double h) { return isothermal_p(h) / (kR_J_kgK * kT0_K); }

/// Non-uniform breakpoints, 0 to 100 km, cells 5 to 20 km.
const std::vector<double> kIsothermalAltitudes_m = {0.0,     5000.0,  15000.0, 30000.0,
                                                    40000.0, 60000.0, 80000.0, 100000.0};

AtmosphereTableData isothermal_data() {
  AtmosphereTableData d;
  for (double h : kIsothermalAltitudes_m) {
    d.altitude_m.push_back(h);
    d.temperature_K.push_back(kT0_K);
    d.pressure_Pa.push_back(isothermal_p(h));
    d.density_kg_m3.push_back(isothermal_rho(h));
  }
  return d;
}

// ---- 2. US76, PDAS table (ussa1976_validation_points.csv, geometric Z) ------
struct Us76Row {
  double h_m, T_K, p_Pa, rho_kg_m3, a_m_s, mu_Pa_s;
};
// Lines 4, 5, 10, 11, 15, 21, 30, 40, 48 of the file (the 16 km row, line 13,
// is held back to test interpolation).
const std::vector<Us76Row> kUs76 = {
    {-2000.0, 301.2, 1.278e5, 1.478e0, 347.9, 1.8510e-05},
    {0.0, 288.1, 1.013e5, 1.225e0, 340.3, 1.7890e-05},
    {10000.0, 223.3, 2.650e4, 4.135e-1, 299.5, 1.4580e-05},
    {12000.0, 216.6, 1.940e4, 3.119e-1, 295.1, 1.4220e-05},
    {20000.0, 216.6, 5.529e3, 8.891e-2, 295.1, 1.4220e-05},
    {32000.0, 228.5, 8.890e2, 1.355e-2, 303.0, 1.4860e-05},
    {50000.0, 270.6, 7.977e1, 1.027e-3, 329.8, 1.7040e-05},
    {70000.0, 219.6, 5.220e0, 8.281e-5, 297.1, 1.4380e-05},
    {86000.0, 186.9, 3.732e-1, 6.955e-6, 274.1, 1.2530e-05},
};
// Line 13: "Z,16000,216.6,1.035E+4,1.665E-1,295.1,1.4220e-05".
const Us76Row kUs76At16km = {16000.0, 216.6, 1.035e4, 1.665e-1, 295.1, 1.4220e-05};

/// [-] half a unit in the 0.1 K last digit of T, relative to the smallest T
/// (186.9 K).
constexpr double kUs76TemperatureRounding = 0.05 / 186.9;
/// [-] a is tabulated to 0.1 m/s (half unit over the smallest a, 274.1 m/s);
/// a ~ sqrt(T) adds half of T's rounding.
constexpr double kSpeedOfSoundTolerance = 0.05 / 274.1 + 0.5 * kUs76TemperatureRounding;
/// [-] mu is tabulated to 4 significant digits (half unit over the smallest
/// mantissa, 1.253); d ln mu / d ln T = 1.5 - T/(T+S) < 1.5 carries T's rounding.
constexpr double kViscosityTolerance = 0.5e-3 / 1.253 + 1.5 * kUs76TemperatureRounding;
/// [-] relative. Across 12-20 km (isothermal in US76), ln p is linear in
/// geopotential altitude Hg = r0 z / (r0 + z), not in z: the chord misses at
/// mid-cell by (1/8) |Hg''| L^2 / Hs = (1/8)(2/r0)(8000 m)^2 / 6341 m = 4.0e-4
/// (r0 = 6356766 m, Hs = R T / g0 = 6341 m). The tabulated p at 12, 16 and
/// 20 km are rounded to 4 digits: 5/19400, 5/10350 and 0.5/5529, of which the
/// ends enter with weight 1/2.
constexpr double kUs76PressureTolerance =
    4.0e-4 + 5.0 / 10350.0 + 0.5 * (5.0 / 19400.0 + 0.5 / 5529.0);
/// [-] relative; rho likewise: same bend, 4-digit rounding of 0.1665 (mid),
/// 0.3119 and 0.08891 (ends, weight 1/2).
constexpr double kUs76DensityTolerance =
    4.0e-4 + 0.00005 / 0.1665 + 0.5 * (0.00005 / 0.3119 + 0.000005 / 0.08891);

AtmosphereTableData us76_data() {
  AtmosphereTableData d;
  for (const Us76Row& row : kUs76) {
    d.altitude_m.push_back(row.h_m);
    d.temperature_K.push_back(row.T_K);
    d.pressure_Pa.push_back(row.p_Pa);
    d.density_kg_m3.push_back(row.rho_kg_m3);
  }
  return d;
}

// ---- 3. EarthGRAM-2016 profile -------------------------------------------------
const std::string kEarthGramFile =
    std::string(RLVSIM_SHARED_DIR) +
    "/vehicle-data/wind/earthgram2016_boulder_40N_105W_sep2021_mean_profile.csv";
/// [-] relative. EarthGRAM's a comes from its own composition model; a
/// constant gamma = 1.4, R = 287.05287 gas matches it to 0.09% between 10 and
/// 90 km (humidity changes R by 0.3% near the ground; above 90 km the mean
/// molecular mass falls), so 0.1% is the accuracy of the model, not of code.
constexpr double kEarthGramSpeedOfSoundTolerance = 1e-3;

std::string invalid_message(const AtmosphereTableData& d,
                            const TableAtmosphereParameters& p = {}) {
  try {
    TableAtmosphere atmosphere(d, p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("an isothermal atmosphere is reproduced exactly between breakpoints") {
  const TableAtmosphere atmosphere(isothermal_data());
  std::mt19937_64 rng(76);
  std::uniform_real_distribution<double> altitude(0.0, 100000.0);
  for (int k = 0; k < 1000; ++k) {
    const double h = altitude(rng);
    const AtmosphereState s = atmosphere.at(h);
    CHECK(s.temperature_K == kT0_K);
    CHECK(s.pressure_Pa == doctest::Approx(isothermal_p(h)).epsilon(kIsothermalTolerance));
    CHECK(s.density_kg_m3 == doctest::Approx(isothermal_rho(h)).epsilon(kIsothermalTolerance));
  }
  CHECK(atmosphere.min_altitude_m() == 0.0);
  CHECK(atmosphere.max_altitude_m() == 100000.0);
}

TEST_CASE("extrapolation continues the exponential pressure law and holds temperature") {
  TableAtmosphereParameters parameters;
  parameters.edge = EdgePolicy::kExtrapolate;
  const TableAtmosphere atmosphere(isothermal_data(), parameters);
  for (double h : {-2000.0, 120000.0, 150000.0}) {
    const AtmosphereState s = atmosphere.at(h);
    CHECK(s.temperature_K == kT0_K);
    CHECK(s.pressure_Pa == doctest::Approx(isothermal_p(h)).epsilon(kIsothermalTolerance));
    CHECK(s.density_kg_m3 == doctest::Approx(isothermal_rho(h)).epsilon(kIsothermalTolerance));
  }
}

TEST_CASE("clamping holds the end values and the error policy names the altitude") {
  const AtmosphereTableData data = us76_data();
  const TableAtmosphere clamped(data);
  const AtmosphereState top = clamped.at(200000.0);
  CHECK(top.temperature_K == data.temperature_K.back());
  CHECK(top.pressure_Pa == doctest::Approx(data.pressure_Pa.back()).epsilon(kRoundTrip));
  CHECK(clamped.at(-5000.0).density_kg_m3 ==
        doctest::Approx(data.density_kg_m3.front()).epsilon(kRoundTrip));

  TableAtmosphereParameters parameters;
  parameters.edge = EdgePolicy::kError;
  const TableAtmosphere strict(data, parameters);
  CHECK_NOTHROW(strict.at(86000.0));
  try {
    strict.at(86500.0);
    FAIL("expected std::out_of_range");
  } catch (const std::out_of_range& e) {
    CHECK(contains(e.what(), "altitude_m"));
    CHECK(contains(e.what(), "86500"));
  }
}

TEST_CASE("speed of sound and viscosity match the US76 table at its breakpoints") {
  const TableAtmosphere atmosphere(us76_data());
  for (const Us76Row& row : kUs76) {
    CAPTURE(row.h_m);
    const AtmosphereState s = atmosphere.at(row.h_m);
    CHECK(s.temperature_K == row.T_K);
    CHECK(s.pressure_Pa == doctest::Approx(row.p_Pa).epsilon(kRoundTrip));
    CHECK(s.density_kg_m3 == doctest::Approx(row.rho_kg_m3).epsilon(kRoundTrip));
    CHECK(s.speed_of_sound_m_s == doctest::Approx(row.a_m_s).epsilon(kSpeedOfSoundTolerance));
    CHECK(s.viscosity_Pa_s == doctest::Approx(row.mu_Pa_s).epsilon(kViscosityTolerance));
  }
}

TEST_CASE("log interpolation across the US76 isothermal layer predicts the 16 km row") {
  const TableAtmosphere atmosphere(us76_data());
  const AtmosphereState s = atmosphere.at(kUs76At16km.h_m);
  CHECK(s.temperature_K == kUs76At16km.T_K);
  CHECK(s.pressure_Pa == doctest::Approx(kUs76At16km.p_Pa).epsilon(kUs76PressureTolerance));
  CHECK(s.density_kg_m3 ==
        doctest::Approx(kUs76At16km.rho_kg_m3).epsilon(kUs76DensityTolerance));
  CHECK(s.speed_of_sound_m_s ==
        doctest::Approx(kUs76At16km.a_m_s).epsilon(kSpeedOfSoundTolerance));
}

TEST_CASE("the EarthGRAM profile read from its CSV file comes back at every row") {
  RLVSIM_SKIP_WITHOUT_SHARED(kEarthGramFile);
  CsvTable csv =
      read_csv_table(kEarthGramFile, {"alt_km", "temperature_K", "pressure_Pa", "density_kg_m3",
                                      "speed_of_sound_m_s"});
  csv.scale_column("alt_km", 1000.0, "alt_m");
  const TableAtmosphere atmosphere(AtmosphereTableData{
      csv.column("alt_m"), csv.column("temperature_K"), csv.column("pressure_Pa"),
      csv.column("density_kg_m3")});
  REQUIRE(csv.rows() > 300);  // 0 to 200 km every 0.5 km
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    const double h = csv.column("alt_m")[r];
    CAPTURE(h);
    const AtmosphereState s = atmosphere.at(h);
    CHECK(s.temperature_K == csv.column("temperature_K")[r]);
    CHECK(s.pressure_Pa == doctest::Approx(csv.column("pressure_Pa")[r]).epsilon(kRoundTrip));
    CHECK(s.density_kg_m3 ==
          doctest::Approx(csv.column("density_kg_m3")[r]).epsilon(kRoundTrip));
    if (h >= 10000.0 && h <= 90000.0) {
      CHECK(s.speed_of_sound_m_s == doctest::Approx(csv.column("speed_of_sound_m_s")[r])
                                        .epsilon(kEarthGramSpeedOfSoundTolerance));
    }
    // Between rows, p and rho lie between their neighbours (log-linear is
    // monotone within a cell).
    if (r + 1 < csv.rows()) {
      const double mid = 0.5 * (h + csv.column("alt_m")[r + 1]);
      const double p = atmosphere.at(mid).pressure_Pa;
      const double p_lo = std::min(csv.column("pressure_Pa")[r], csv.column("pressure_Pa")[r + 1]);
      const double p_hi = std::max(csv.column("pressure_Pa")[r], csv.column("pressure_Pa")[r + 1]);
      CHECK(p >= p_lo * (1.0 - kRoundTrip));
      CHECK(p <= p_hi * (1.0 + kRoundTrip));
    }
  }
}

TEST_CASE("non-positive values, mismatched columns and bad parameters are rejected") {
  AtmosphereTableData negative = isothermal_data();
  negative.pressure_Pa[3] = -1.0;
  CHECK(invalid_message(negative) ==
        "TableAtmosphere: pressure_Pa[3] (altitude 30000 m) must be positive and finite, got -1");

  AtmosphereTableData zero_density = isothermal_data();
  zero_density.density_kg_m3[0] = 0.0;
  CHECK(contains(invalid_message(zero_density), "density_kg_m3[0]"));

  AtmosphereTableData nan_temperature = isothermal_data();
  nan_temperature.temperature_K[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK(contains(invalid_message(nan_temperature), "temperature_K[1]"));

  AtmosphereTableData short_column = isothermal_data();
  short_column.temperature_K.pop_back();
  CHECK(invalid_message(short_column) ==
        "TableAtmosphere: 8 altitudes but 7 values of temperature_K");

  AtmosphereTableData one_row;
  one_row.altitude_m = {0.0};
  one_row.temperature_K = {288.15};
  one_row.pressure_Pa = {101325.0};
  one_row.density_kg_m3 = {1.225};
  CHECK(invalid_message(one_row) == "TableAtmosphere: needs at least 2 altitudes, got 1");

  AtmosphereTableData unordered = isothermal_data();
  std::swap(unordered.altitude_m[2], unordered.altitude_m[3]);
  const std::string order = invalid_message(unordered);
  CHECK(contains(order, "altitude_m"));
  CHECK(contains(order, "not strictly increasing at index 3"));

  TableAtmosphereParameters bad_gamma;
  bad_gamma.gamma = 0.0;
  CHECK(invalid_message(isothermal_data(), bad_gamma) ==
        "TableAtmosphere: gamma must be positive, got 0");
}

}  // namespace rlvsim
