// The dispersion spec of a Monte Carlo campaign (sim/campaign/dispersion.h): parsing and
// its errors, the sampling of each distribution against its known mean and
// standard deviation, the correlation of a correlated pair, reproducibility
// from (base seed, run index) alone, and the application of a sample to a
// mission JSON (set, scale, offset, through a sub-section file).
//
// Statistical tolerances: N = 20000 draws, each check at 5 standard errors of
// the estimator (a false failure has probability about 6e-7 per check; the
// samples are deterministic anyway, so a pass stays a pass):
//   mean:                SE = sigma / sqrt(N)
//   standard deviation:  SE = sigma sqrt((kurtosis - 1) / (4 N)) (delta method
//                        on the sample variance); kurtosis 3 for a normal,
//                        1.8 for a uniform, < 3 for a truncated normal (3 used)
//   correlation:         SE = (1 - rho^2) / sqrt(N) (bivariate normal)

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/config_reader.h"
#include "sim/campaign/dispersion.h"
#include "tests/test_temp_dir.h"

namespace rlvsim {
namespace {

constexpr std::size_t kDraws = 20000;
constexpr double kSigmas = 5.0;

DispersionSpec spec_from(const char* text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  return parse_dispersion(ConfigNode(j.at("dispersion"), "/dispersion"));
}

struct Moments {
  double mean = 0, sd = 0, min = 1e300, max = -1e300;
};

Moments moments(const DispersionSpec& spec, std::size_t parameter) {
  Moments m;
  double sum = 0, sum2 = 0;
  for (std::size_t k = 0; k < kDraws; ++k) {
    const double x = sample_run(spec, k)[parameter];
    sum += x;
    sum2 += x * x;
    m.min = std::min(m.min, x);
    m.max = std::max(m.max, x);
  }
  m.mean = sum / kDraws;
  m.sd = std::sqrt((sum2 - kDraws * m.mean * m.mean) / (kDraws - 1));
  return m;
}

void check_moments(const Moments& m, double mean, double sd, double kurtosis) {
  const double se_mean = sd / std::sqrt(double(kDraws));
  const double se_sd = sd * std::sqrt((kurtosis - 1.0) / (4.0 * kDraws));
  CHECK(std::abs(m.mean - mean) < kSigmas * se_mean);
  CHECK(std::abs(m.sd - sd) < kSigmas * se_sd);
}

constexpr const char* kThree = R"({"dispersion": {"runs": 10, "base_seed": 42, "parameters": [
  {"path": "/a", "distribution": "normal", "mean": 3.0, "sigma": 2.0},
  {"path": "/b", "distribution": "uniform", "min": -1.0, "max": 5.0, "mode": "scale"},
  {"path": "/c", "distribution": "truncated_normal", "mean": 1.0, "sigma": 1.0, "min": 0.0, "max": 1.5, "mode": "offset"}
]}})";

}  // namespace

TEST_CASE("the normal quantile inverts the normal CDF to 1e-13 and matches a known value") {
  for (double p : {1e-12, 1e-6, 0.01, 0.2, 0.5, 0.7, 0.975, 0.999}) {
    CHECK(std::abs(normal_cdf(normal_quantile(p)) - p) <= 1e-13 * p);
  }
  CHECK(std::abs(normal_quantile(0.975) - 1.959963984540054) < 1e-14);
  CHECK(normal_quantile(0.5) == 0.0);
}

TEST_CASE("each distribution's samples have its mean and standard deviation within 5 standard errors") {
  const DispersionSpec spec = spec_from(kThree);
  check_moments(moments(spec, 0), 3.0, 2.0, 3.0);
  check_moments(moments(spec, 1), 2.0, 6.0 / std::sqrt(12.0), 1.8);
  // Truncated normal on [a, b] = [-1, 0.5] sigma around the mean 1:
  // mean = mu + sigma (phi(a) - phi(b)) / Z, var = sigma^2 [1 + (a phi(a) - b phi(b)) / Z - ((phi(a) - phi(b)) / Z)^2].
  const double a = -1.0, b = 0.5;
  const auto phi = [](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi); };
  const double Z = normal_cdf(b) - normal_cdf(a);
  const double d = (phi(a) - phi(b)) / Z;
  const Moments t = moments(spec, 2);
  check_moments(t, 1.0 + d, std::sqrt(1.0 + (a * phi(a) - b * phi(b)) / Z - d * d), 3.0);
  CHECK(t.min >= 0.0);
  CHECK(t.max <= 1.5);
  const Moments u = moments(spec, 1);
  CHECK(u.min >= -1.0);
  CHECK(u.max <= 5.0);
}

TEST_CASE("a correlated pair of normals has the given correlation within 5 standard errors") {
  const DispersionSpec spec = spec_from(R"({"dispersion": {"parameters": [
    {"path": "/a", "distribution": "normal", "mean": 0.0, "sigma": 1.0},
    {"path": "/b", "distribution": "normal", "mean": 10.0, "sigma": 3.0},
    {"path": "/c", "distribution": "normal", "mean": 0.0, "sigma": 1.0}],
    "correlations": [{"a": 0, "b": 1, "rho": 0.6}]}})");
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, sc = 0, scc = 0, sac = 0;
  for (std::size_t k = 0; k < kDraws; ++k) {
    const auto x = sample_run(spec, k);
    sa += x[0], sb += x[1], sc += x[2];
    saa += x[0] * x[0], sbb += x[1] * x[1], scc += x[2] * x[2];
    sab += x[0] * x[1], sac += x[0] * x[2];
  }
  const double n = kDraws;
  const auto corr = [n](double sx, double sy, double sxx, double syy, double sxy) {
    return (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
  };
  CHECK(std::abs(corr(sa, sb, saa, sbb, sab) - 0.6) < kSigmas * (1 - 0.36) / std::sqrt(n));
  CHECK(std::abs(corr(sa, sc, saa, scc, sac)) < kSigmas / std::sqrt(n));
  CHECK(std::abs(sb / n - 10.0) < kSigmas * 3.0 / std::sqrt(n));
}

TEST_CASE("the same base seed and run index give bit-identical samples; other indices and seeds differ") {
  const DispersionSpec spec = spec_from(kThree);
  const auto a = sample_run(spec, 7), b = sample_run(spec, 7);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(std::memcmp(&a[i], &b[i], sizeof(double)) == 0);
  const auto c = sample_run(spec, 8);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] != c[i]);
  DispersionSpec other = spec;
  other.base_seed = 43;
  CHECK(sample_run(other, 7)[0] != a[0]);
  CHECK(run_seed(42, 7) != run_seed(42, 8));
  CHECK(run_seed(42, 7) != run_seed(43, 7));
  // Streams do not depend on how many parameters follow: the first parameter's
  // sample is the same in a spec with fewer parameters (uncorrelated).
  DispersionSpec one = spec;
  one.parameters.resize(1);
  one.cholesky = Eigen::MatrixXd::Identity(1, 1);
  CHECK(sample_run(one, 7)[0] == a[0]);
}

TEST_CASE("set, scale and offset give the expected numbers, also through a sub-section file") {
  namespace fs = std::filesystem;
  const fs::path dir = test::temp_dir() / "dispersion_apply";
  fs::create_directories(dir / "sub" / "data");
  std::ofstream(dir / "sub" / "data" / "table.csv") << "x,y\n0,1\n";
  std::ofstream(dir / "sub" / "gnc.json") << R"({"gain": 2.0, "alpha_file": "data/table.csv", "note": "not a file"})";
  const nlohmann::json config = nlohmann::json::parse(R"({"mission": {"q_Pa": 2000, "gnc": "sub/gnc.json"},
    "initial": {"euler_ned_rad": [0.0, 1.5, 0.25]}})");
  const DispersionSpec spec = spec_from(R"({"dispersion": {"parameters": [
    {"path": "/mission/q_Pa", "distribution": "uniform", "min": 0, "max": 1, "mode": "scale"},
    {"path": "/initial/euler_ned_rad/1", "distribution": "uniform", "min": 0, "max": 1, "mode": "offset"},
    {"path": "/initial/euler_ned_rad/2", "distribution": "uniform", "min": 0, "max": 1, "mode": "set"},
    {"path": "/mission/gnc/gain", "distribution": "uniform", "min": 0, "max": 1, "mode": "scale"}]}})");
  const nlohmann::json out = apply_dispersion(config, dir.string(), spec, {1.1, -0.5, 0.125, 3.0});
  CHECK(out["mission"]["q_Pa"].get<double>() == doctest::Approx(2200.0).epsilon(1e-15));
  CHECK(out["initial"]["euler_ned_rad"][1].get<double>() == 1.0);
  CHECK(out["initial"]["euler_ned_rad"][2].get<double>() == 0.125);
  CHECK(out["initial"]["euler_ned_rad"][0].get<double>() == 0.0);
  REQUIRE(out["mission"]["gnc"].is_object());
  CHECK(out["mission"]["gnc"]["gain"].get<double>() == 6.0);
  // The data file named inside the inlined section now resolves from anywhere.
  const fs::path table(out["mission"]["gnc"]["alpha_file"].get<std::string>());
  CHECK(table.is_absolute());
  CHECK(fs::equivalent(table, dir / "sub" / "data" / "table.csv"));
  CHECK(out["mission"]["gnc"]["note"] == "not a file");
  // The input is untouched.
  CHECK(config["mission"]["gnc"] == "sub/gnc.json");
}

TEST_CASE("a path that does not exist or is not a number is a ConfigError naming the parameter's path") {
  const nlohmann::json config = nlohmann::json::parse(R"({"mission": {"name": "x", "v": [1, 2]}})");
  const auto error_of = [&](const char* path) -> std::string {
    const DispersionSpec spec = spec_from(
        (std::string(R"({"dispersion": {"parameters": [{"path": "/mission/v/0", "distribution": "normal", "mean": 0, "sigma": 1},
          {"path": ")") + path + R"(", "distribution": "normal", "mean": 0, "sigma": 1}]}})").c_str());
    try {
      check_dispersion_paths(config, ".", spec);
    } catch (const ConfigError& e) {
      return e.path();
    }
    return "no error";
  };
  CHECK(error_of("/mission/missing") == "/dispersion/parameters/1/path");
  CHECK(error_of("/mission/name") == "/dispersion/parameters/1/path");
  CHECK(error_of("/mission/v/2") == "/dispersion/parameters/1/path");
  CHECK(error_of("/mission/v/01") == "/dispersion/parameters/1/path");
  CHECK(error_of("mission") == "/dispersion/parameters/1/path");
  CHECK(error_of("/mission/v/1") == "no error");
}

TEST_CASE("bad specs are ConfigErrors naming the key") {
  const auto error_of = [](const char* text) -> std::string {
    try {
      spec_from(text);
    } catch (const ConfigError& e) {
      return e.path();
    }
    return "no error";
  };
  CHECK(error_of(R"({"dispersion": {"parameters": [
    {"path": "/a", "distribution": "normal", "mean": 0, "sigma": 1},
    {"path": "/b", "distribution": "normal", "mean": 0, "sigma": 1}],
    "correlations": [{"a": 0, "b": 1, "rho": 1.0}]}})") == "/dispersion/correlations");
  CHECK(error_of(R"({"dispersion": {"parameters": [
    {"path": "/a", "distribution": "normal", "mean": 0, "sigma": 1},
    {"path": "/b", "distribution": "normal", "mean": 0, "sigma": 1},
    {"path": "/c", "distribution": "normal", "mean": 0, "sigma": 1}],
    "correlations": [{"a": 0, "b": 1, "rho": 0.9}, {"a": 1, "b": 2, "rho": 0.9}, {"a": 0, "b": 2, "rho": -0.9}]}})") ==
        "/dispersion/correlations");
  CHECK(error_of(R"({"dispersion": {"parameters": [{"path": "/a", "distribution": "uniform", "min": 1, "max": 0}]}})") ==
        "/dispersion/parameters/0/max");
  CHECK(error_of(R"({"dispersion": {"parameters": [{"path": "/a", "distribution": "gamma"}]}})") ==
        "/dispersion/parameters/0/distribution");
  CHECK(error_of(R"({"dispersion": {"runs": 0, "parameters": [{"path": "/a", "distribution": "uniform", "min": 0, "max": 1}]}})") ==
        "/dispersion/runs");
  CHECK(error_of(R"({"dispersion": {"parameters": []}})") == "/dispersion/parameters");
  CHECK(error_of(R"({"dispersion": {"parameters": [{"path": "/a", "distribution": "normal", "mean": 0, "sigma": 1}], "seed": 3}})") ==
        "/dispersion/seed");
}

}  // namespace rlvsim
