// Validates the Monte Carlo wind perturbation profile (model/wind_perturbation.h)
// with the shipped 1-sigma table config/wbrv/wind/earthgram2016_wind_sigma.csv,
// and its use by the wind model (model/wind.h) and the factory (make_wind).
//
// Truth:
//  1. Statistics of a linear combination of independent standard normals: with
//     a_m ~ N(0, 1), dv(h) is normal with variance sigma(h)^2 sum_m phi_m(h)^2,
//     and sum_m phi_m^2 = sum_j w_j (cos^2 + sin^2) = 1 (file comment). The
//     sample variance of N draws has a standard error of sigma^2 sqrt(2/(N-1)):
//     the check allows 5 standard errors (a false alarm once in ~1e6 per
//     altitude). The sigmas themselves are the EarthGRAM values of the source
//     file ../shared/vehicle-data/wind/earthgram2016_*_mean_profile.csv at its
//     rows (10 km: sd_v 13.01, sd_u 12.47 m/s).
//  2. The correlation of the basis, sum_m phi_m(h) phi_m(h'), against the
//     squared-exponential exp(-(h - h')^2 / (2 L^2)) it approximates, within
//     the truncation bound 2 (1 - retained fraction) plus the wrap-around term
//     2 exp(-8) of the 4 L margin.
//  3. Smoothness: at every knot of the sigma table (where a piecewise-linear
//     sigma would have a kink) the one-sided difference quotients from the
//     left and from the right agree to the second-derivative bound M h.
//  4. Zero amplitudes: the wind is the nominal profile bit for bit.

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "io/csv_table.h"
#include "model/wind.h"
#include "model/wind_perturbation.h"
#include "sim/core/environment_factory.h"
#include "sim/config/sim_config.h"

namespace rlvsim {
namespace {

const std::string kWindDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/wind";
const std::string kSigmaFile = kWindDir + "/earthgram2016_wind_sigma.csv";
constexpr double kL_m = 5000.0;     // [m] the shipped correlation length (mission.json)
constexpr std::size_t kModes = 37;  // the shipped amplitude count (mission.json)

WindPerturbationParameters shipped(std::vector<double> north, std::vector<double> east) {
  const CsvTable csv = read_csv_table(kSigmaFile);
  WindPerturbationParameters p;
  p.altitude_m = csv.column("altitude_m");
  p.sigma_north_m_s = csv.column("sigma_north_m_s");
  p.sigma_east_m_s = csv.column("sigma_east_m_s");
  p.correlation_length_m = kL_m;
  p.north_amplitudes = std::move(north);
  p.east_amplitudes = std::move(east);
  p.source = kSigmaFile;
  return p;
}

std::vector<double> normals(std::mt19937_64& rng, std::size_t n) {
  std::normal_distribution<double> z;
  std::vector<double> v(n);
  for (double& x : v) x = z(rng);
  return v;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("The shipped sigma table is EarthGRAM's at its rows") {
  const WindPerturbation w(shipped(std::vector<double>(kModes, 0.0), std::vector<double>(kModes, 0.0)));
  // Source rows (Truth 1): 10 km sd_v 13.01, sd_u 12.47; 70 km sd_v 15.20, sd_u 24.20 m/s.
  CHECK(w.sigma_north_m_s(10000.0) == doctest::Approx(13.01).epsilon(1e-12));
  CHECK(w.sigma_east_m_s(10000.0) == doctest::Approx(12.47).epsilon(1e-12));
  CHECK(w.sigma_north_m_s(70000.0) == doctest::Approx(15.20).epsilon(1e-12));
  CHECK(w.sigma_east_m_s(70000.0) == doctest::Approx(24.20).epsilon(1e-12));
  CHECK(w.retained_spectrum_fraction() >= WindPerturbation::kMinRetainedSpectrum);
}

TEST_CASE("The basis has unit variance at every altitude and the squared-exponential correlation") {
  const WindPerturbation w(shipped(std::vector<double>(kModes, 0.0), std::vector<double>(kModes, 0.0)));
  constexpr double kUnitSumRoundoff = 1e-12;  // [-] 37 squares of O(0.2) numbers
  const double bound = 2.0 * (1.0 - w.retained_spectrum_fraction()) + 2.0 * std::exp(-8.0) + 1e-12;
  double worst_unit = 0.0, worst_corr = 0.0;
  for (double h = -1000.0; h <= 151000.0; h += 1234.5) {
    double sum = 0.0;
    for (std::size_t m = 0; m < w.modes(); ++m) sum += w.basis(m, h) * w.basis(m, h);
    CHECK(std::abs(sum - 1.0) <= kUnitSumRoundoff);
    worst_unit = std::max(worst_unit, std::abs(sum - 1.0));
    for (double dh : {0.0, 1000.0, 2500.0, 5000.0, 10000.0, 20000.0}) {
      if (h + dh > 151000.0) continue;
      double corr = 0.0;
      for (std::size_t m = 0; m < w.modes(); ++m) corr += w.basis(m, h) * w.basis(m, h + dh);
      INFO("h = " << h << " m, dh = " << dh << " m");
      CHECK(std::abs(corr - std::exp(-dh * dh / (2.0 * kL_m * kL_m))) <= bound);
      worst_corr = std::max(worst_corr, std::abs(corr - std::exp(-dh * dh / (2.0 * kL_m * kL_m))));
    }
  }
  MESSAGE("retained spectrum " << w.retained_spectrum_fraction() << "; |sum phi^2 - 1| <= " << worst_unit
                               << "; correlation error <= " << worst_corr << " (bound " << bound << ")");
}

TEST_CASE("Over many amplitude draws the sample variance of the perturbation is sigma(h)^2") {
  constexpr std::size_t kDraws = 4000;
  const std::vector<double> altitudes{0.0, 3000.0, 10000.0, 12345.0, 30000.0, 50000.0, 70000.0};
  std::vector<double> sum_n(altitudes.size()), sum2_n(altitudes.size()), sum_e(altitudes.size()),
      sum2_e(altitudes.size());
  std::mt19937_64 rng(20261213);
  for (std::size_t k = 0; k < kDraws; ++k) {
    const WindPerturbation w(shipped(normals(rng, kModes), normals(rng, kModes)));
    for (std::size_t i = 0; i < altitudes.size(); ++i) {
      const Eigen::Vector2d v = w.evaluate(altitudes[i]);
      sum_n[i] += v.x();
      sum2_n[i] += v.x() * v.x();
      sum_e[i] += v.y();
      sum2_e[i] += v.y() * v.y();
    }
  }
  const WindPerturbation ref(shipped(std::vector<double>(kModes, 0.0), std::vector<double>(kModes, 0.0)));
  const double N = kDraws;
  double worst_ratio = 1.0;
  for (std::size_t i = 0; i < altitudes.size(); ++i) {
    const double h = altitudes[i];
    for (const auto& [sum_k, sum2_k, sigma_k] :
         {std::tuple{sum_n[i], sum2_n[i], ref.sigma_north_m_s(h)}, std::tuple{sum_e[i], sum2_e[i], ref.sigma_east_m_s(h)}}) {
      // Plain copies: doctest's INFO captures in a lambda, which clang 14 cannot do with structured bindings.
      const double sum = sum_k, sum2 = sum2_k, sigma = sigma_k;
      const double mean = sum / N;
      const double variance = (sum2 - N * mean * mean) / (N - 1.0);
      INFO("h = " << h << " m, sigma = " << sigma << " m/s, sample variance " << variance);
      CHECK(std::abs(mean) <= 5.0 * sigma / std::sqrt(N));
      CHECK(std::abs(variance - sigma * sigma) <= 5.0 * sigma * sigma * std::sqrt(2.0 / (N - 1.0)));
      if (std::abs(variance / (sigma * sigma) - 1.0) > std::abs(worst_ratio - 1.0)) worst_ratio = variance / (sigma * sigma);
    }
  }
  MESSAGE("sample variance / sigma^2 over " << kDraws << " draws, worst of 14: " << worst_ratio
                                            << " (5 standard errors: +-" << 5.0 * std::sqrt(2.0 / (N - 1.0)) << ")");
}

TEST_CASE("The perturbation has a continuous derivative, also at the knots of the sigma table") {
  std::mt19937_64 rng(7);
  const WindPerturbation w(shipped(normals(rng, kModes), normals(rng, kModes)));
  const CsvTable csv = read_csv_table(kSigmaFile);
  const std::vector<double>& knots = csv.column("altitude_m");
  const double h = 1e-2;  // [m]
  // Bound on |D+ - D-| for a C1 function: h max|f''|; sigma'' <= ~4 (m/s) / (500 m)^2
  // between the 500 m knots and f'' ~ 3 / L^2, so h |f''| ~ 1e-2 * 1e-4 m/s/m^2: 1e-5 is safe.
  // A kink of the piecewise-linear sigma (slope changes of ~1e-3 (m/s)/m at the
  // tropopause) times |f| ~ 1 would give ~1e-3.
  constexpr double kDerivativeJump = 1e-5;  // [(m/s)/m]
  double largest_secant_change = 0.0, largest_jump = 0.0;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const double x = knots[i];
    const Eigen::Vector2d right = (w.evaluate(x + h) - w.evaluate(x)) / h;
    const Eigen::Vector2d left = (w.evaluate(x) - w.evaluate(x - h)) / h;
    INFO("knot " << x << " m");
    CHECK((right - left).cwiseAbs().maxCoeff() <= kDerivativeJump);
    largest_jump = std::max(largest_jump, (right - left).cwiseAbs().maxCoeff());
    if (i > 0 && i + 1 < knots.size()) {
      const double s1 = (csv.column("sigma_east_m_s")[i] - csv.column("sigma_east_m_s")[i - 1]) / (x - knots[i - 1]);
      const double s2 = (csv.column("sigma_east_m_s")[i + 1] - csv.column("sigma_east_m_s")[i]) / (knots[i + 1] - x);
      largest_secant_change = std::max(largest_secant_change, std::abs(s2 - s1));
    }
  }
  MESSAGE("largest one-sided derivative difference at a knot " << largest_jump << " (m/s)/m; largest slope change of a "
                                                               << "linear sigma " << largest_secant_change << " (m/s)/m");
  // The test can fail: a linear sigma would jump by this much (times |f|) somewhere.
  CHECK(largest_secant_change > 100.0 * kDerivativeJump);
}

TEST_CASE("Zero amplitudes give exactly the nominal wind; nonzero ones change it") {
  const CsvTable csv = read_csv_table(kWindDir + "/hwm14_shar_typical_wind.csv");
  const Table north = table_from_csv(csv, "altitude_m", "v_north_m_s", EdgePolicy::kClamp);
  const Table east = table_from_csv(csv, "altitude_m", "v_east_m_s", EdgePolicy::kClamp);
  const WindModel nominal = WindModel::profile(north, east);
  const WindModel zero = nominal.with_perturbation(
      WindPerturbation(shipped(std::vector<double>(kModes, 0.0), std::vector<double>(kModes, 0.0))));
  std::vector<double> one(kModes, 0.0);
  one[3] = 1.0;
  const WindModel perturbed = nominal.with_perturbation(WindPerturbation(shipped(one, std::vector<double>(kModes, 0.0))));
  CHECK_FALSE(zero.perturbation().has_value());
  int changed = 0;
  for (double h = -500.0; h < 160000.0; h += 777.0) {
    const Eigen::Vector3d a = nominal.v_wind_ned(h), b = zero.v_wind_ned(h), c = perturbed.v_wind_ned(h);
    for (int k = 0; k < 3; ++k) CHECK(same_bits(a[k], b[k]));
    CHECK(c.y() == a.y());  // east untouched
    CHECK(c.z() == 0.0);
    changed += c.x() != a.x();
  }
  CHECK(changed > 150);
}

TEST_CASE("make_wind builds the perturbation of /wind/perturbation; too few modes is a config error with the count") {
  nlohmann::json j = {{"model", "profile"},
                      {"file", "hwm14_shar_typical_wind.csv"},
                      {"perturbation",
                       {{"file", "earthgram2016_wind_sigma.csv"},
                        {"correlation_length_m", kL_m},
                        {"north_amplitudes", std::vector<double>(kModes, 0.5)},
                        {"east_amplitudes", std::vector<double>(kModes, -0.5)}}}};
  SimConfig config;
  config.base_directory = kWindDir;
  config.wind = parse_config(nlohmann::json{{"wind", j},
                                            {"vehicle", {{"mass_kg", 1.0}, {"inertia_kg_m2", {{"Ixx", 1.0}, {"Iyy", 1.0}, {"Izz", 1.0}}}}},
                                            {"initial", {{"latitude_rad", 0.0}, {"longitude_rad", 0.0}, {"altitude_m", 0.0}}},
                                            {"stop", {{"time_s", 1.0}}}},
                                kWindDir)
                    .wind;
  const WindModel w = make_wind(config);
  REQUIRE(w.perturbation().has_value());
  const WindPerturbation direct(shipped(std::vector<double>(kModes, 0.5), std::vector<double>(kModes, -0.5)));
  CHECK(w.perturbation()->evaluate(12000.0) == direct.evaluate(12000.0));
  config.wind.perturbation->north_amplitudes.assign(5, 0.0);
  config.wind.perturbation->east_amplitudes.assign(5, 0.0);
  // 5 modes keep far less than 0.99 of the spectrum for L = 5 km over 152 km: the message gives the count.
  const std::string needed = "at least " + std::to_string(WindPerturbation::modes_needed(152000.0, kL_m));
  CHECK_THROWS_WITH_AS(make_wind(config), doctest::Contains(needed.c_str()), ConfigError);
  CHECK_THROWS_WITH_AS(make_wind(config), doctest::Contains("/wind/perturbation"), ConfigError);
}

}  // namespace rlvsim
