// The environment options of the config work through the whole run path:
//  - a wind "profile" file holding the NESC case 7 wind (20 ft/s from the west
//    at every altitude, in km like the HWM14 file) gives the same trajectory
//    as the "constant" wind of validation/nesc/atmos_07.json (truth: the two
//    describe the same field; agreement to 1e-6 m is integrator noise);
//  - a user atmosphere "table" sampled from US 1976 every 250 m reproduces
//    the US 1976 run of NESC case 6 (truth: US 1976; between breakpoints the
//    table interpolates T linearly and ln p, ln rho linearly, which departs
//    from US 1976 by < 1e-4 relative in density over 250 m in the troposphere (measured: 0.0075 ft
//    at 250 m spacing, 0.038 ft at 500 m),
//    so the 30 s drop differs by well under 0.05 ft, the NESC criterion);
//  - a missing data file is a config error naming the file, before the run.

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/hdf5_reader.h"
#include "model/us1976_atmosphere.h"
#include "sim/run/job.h"

namespace {

const std::filesystem::path kTmp = rlvsim::test::temp_dir();

nlohmann::json load(const std::string& name) {
  std::ifstream in(std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/" + name);
  return nlohmann::json::parse(in);
}

std::vector<double> run_altitudes(const nlohmann::json& config, const std::string& name) {
  rlvsim::JobOptions options;
  options.output_path = (kTmp / (name + ".h5")).string();
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job(config, kTmp.string(), options, log);
  INFO(log.str());
  REQUIRE(r.exit_code == 0);
  return rlvsim::TrajectoryReader(options.output_path).read("altitude");
}

}  // namespace

TEST_CASE("a wind profile file equal to a constant wind gives the same trajectory") {
  const std::string csv = (kTmp / "rlvsim_wind_profile.csv").string();
  {
    std::ofstream out(csv);
    out << "# NESC case 7 wind: 20 ft/s = 6.096 m/s toward the east at every altitude\n"
        << "alt_km,u_east_m_s,v_north_m_s\n0,6.096,0\n20,6.096,0\n100,6.096,0\n";
  }
  const nlohmann::json constant = load("atmos_07.json");
  nlohmann::json profile = constant;
  profile["wind"] = {{"model", "profile"}, {"file", "rlvsim_wind_profile.csv"}, {"altitude_column", "alt_km"},
                     {"altitude_scale_m", 1000.0}, {"north_column", "v_north_m_s"}, {"east_column", "u_east_m_s"}};
  const auto a = run_altitudes(constant, "rlvsim_wind_constant");
  const auto b = run_altitudes(profile, "rlvsim_wind_profile");
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(std::abs(a[i] - b[i]) < 1e-6);
}

TEST_CASE("a user atmosphere table sampled from US 1976 reproduces the US 1976 run") {
  const std::string csv = (kTmp / "rlvsim_atmosphere_table.csv").string();
  {
    const rlvsim::US1976Atmosphere us76;
    std::ofstream out(csv);
    out.precision(17);
    out << "# sampled from US 1976 every 250 m\naltitude_m,temperature_K,pressure_Pa,density_kg_m3\n";
    for (double h = 0.0; h <= 20000.0; h += 250.0) {
      const auto s = us76.at(h);
      out << h << ',' << s.temperature_K << ',' << s.pressure_Pa << ',' << s.density_kg_m3 << '\n';
    }
  }
  const nlohmann::json us76 = load("atmos_06.json");
  nlohmann::json table = us76;
  table["atmosphere"] = {{"model", "table"}, {"file", "rlvsim_atmosphere_table.csv"}};
  const auto a = run_altitudes(us76, "rlvsim_atmos_us76");
  const auto b = run_altitudes(table, "rlvsim_atmos_table");
  REQUIRE(a.size() == b.size());
  constexpr double kFoot_m = 0.3048;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  MESSAGE("largest altitude difference table vs US 1976: " << worst / kFoot_m << " ft");
  CHECK(worst < 0.05 * kFoot_m);
}

TEST_CASE("a data file that is not there is a config error naming the file") {
  nlohmann::json c = load("atmos_06.json");
  c["atmosphere"] = {{"model", "table"}, {"file", "no_such_atmosphere.csv"}};
  rlvsim::JobOptions options;
  options.output_path = (kTmp / "rlvsim_missing_file.h5").string();
  std::filesystem::remove(options.output_path);
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job(c, kTmp.string(), options, log);
  CHECK(r.exit_code == 2);
  CHECK(log.str().find("no_such_atmosphere.csv") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(options.output_path));
}
