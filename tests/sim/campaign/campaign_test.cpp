// The Monte Carlo campaign runner (sim/campaign/campaign.h) on the point-mass WBRV
// mission (config/wbrv/mission.json with "dynamics": "point_mass", about 0.5 s
// a run): the rows do not depend on the number of threads (bit-identical with
// 1 and 2 threads), run k alone gives row k again, a run whose dispersed
// config is impossible is a row with its error while the campaign completes,
// and the campaign HDF5 file holds one row per run with its attributes.
// Exact equality is the right tolerance: every run is a deterministic
// function of (config, base seed, run index).

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include <hdf5.h>

#include "io/config_reader.h"
#include "sim/campaign/campaign.h"
#include "sim/campaign/campaign_file.h"
#include "sim/config/sim_config.h"
#include "tests/test_temp_dir.h"

namespace rlvsim {
namespace {

const std::string kDataDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

Campaign point_mass_campaign(const char* dispersion_text) {
  nlohmann::json config = read_json_file(kDataDir + "/mission.json");
  config["dynamics"] = "point_mass";
  const nlohmann::json d = nlohmann::json::parse(dispersion_text);
  return make_campaign(config, kDataDir, parse_dispersion(ConfigNode(d.at("dispersion"), "/dispersion")));
}

constexpr const char* kDispersion = R"({"dispersion": {"runs": 4, "base_seed": 2026, "parameters": [
  {"path": "/mission/separation_dynamic_pressure_Pa", "distribution": "normal", "mean": 1.0, "sigma": 0.05, "mode": "scale"},
  {"path": "/mission/launch_azimuth_rad", "distribution": "truncated_normal", "mean": 0.0, "sigma": 0.005,
   "min": -0.01, "max": 0.01, "mode": "offset"},
  {"path": "/mission/booster/drag_coefficient", "distribution": "uniform", "min": 0.7, "max": 0.9}]}})";

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void check_identical(const CampaignRow& a, const CampaignRow& b) {
  CHECK(a.index == b.index);
  CHECK(a.seed == b.seed);
  CHECK(a.status == b.status);
  CHECK(a.error == b.error);
  REQUIRE(a.inputs.size() == b.inputs.size());
  for (std::size_t i = 0; i < a.inputs.size(); ++i) CHECK(same_bits(a.inputs[i], b.inputs[i]));
  REQUIRE(a.outputs.size() == b.outputs.size());
  for (std::size_t i = 0; i < a.outputs.size(); ++i) {
    INFO(campaign_output_specs()[i].name);
    CHECK(same_bits(a.outputs[i], b.outputs[i]));
  }
}

std::size_t output_index(const std::string& name) {
  const auto& s = campaign_output_specs();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i].name == name) return i;
  }
  FAIL("no output " << name);
  return 0;
}

std::vector<double> read_doubles(hid_t file, const char* name) {
  const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  return v;
}

}  // namespace

TEST_CASE("a campaign gives bit-identical rows with 1 and 2 threads, and run k alone reproduces row k") {
  const Campaign c = point_mass_campaign(kDispersion);
  CampaignOptions one;
  one.threads = 1;
  CampaignOptions two;
  two.threads = 2;
  std::size_t progress_calls = 0;
  two.progress = [&](const CampaignProgress& p) {
    ++progress_calls;
    CHECK(p.total == 4);
  };
  const CampaignResult a = run_campaign(c, one);
  const CampaignResult b = run_campaign(c, two);
  CHECK(b.threads == 2);
  CHECK(progress_calls == 4);
  REQUIRE(a.rows.size() == 4);
  REQUIRE(b.rows.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("run " << k << ": " << a.rows[k].error);
    CHECK(a.rows[k].status == CampaignRunStatus::kComplete);
    check_identical(a.rows[k], b.rows[k]);
  }
  check_identical(run_campaign_case(c, 2), a.rows[2]);

  // The dispersion changes the flight, and the outputs are physical.
  const std::size_t td = output_index("touchdown_downrange"), apogee = output_index("apogee_altitude"),
                    qa = output_index("max_q_alpha_ascent"), booster = output_index("booster_impact_downrange");
  CHECK(a.rows[0].outputs[td] != a.rows[1].outputs[td]);
  for (const CampaignRow& r : a.rows) {
    CHECK(r.outputs[apogee] > 40e3);
    CHECK(r.outputs[td] > 50e3);
    CHECK(r.outputs[qa] > 0.0);
    CHECK(std::isfinite(r.outputs[booster]));
    CHECK(r.outputs[output_index("max_dynamic_pressure")] > 1e4);
  }

  // The campaign file: one row per run, the dispersed inputs, the outputs.
  const std::string path = (test::temp_dir() / "campaign.h5").string();
  write_campaign_file(path, c, b);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(file >= 0);
  const std::vector<double> downrange = read_doubles(file, "/runs/touchdown_downrange");
  const std::vector<double> inputs = read_doubles(file, "/runs/inputs");
  const std::vector<double> index = read_doubles(file, "/runs/index");
  REQUIRE(downrange.size() == 4);
  REQUIRE(inputs.size() == 12);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(same_bits(downrange[k], b.rows[k].outputs[td]));
    CHECK(index[k] == double(k));
    for (std::size_t i = 0; i < 3; ++i) CHECK(same_bits(inputs[k * 3 + i], b.rows[k].inputs[i]));
  }
  for (const char* attribute : {"rlvsim_file_format", "campaign", "config", "base_seed", "rlvsim_version", "solver"}) {
    CHECK(H5Aexists(file, attribute) > 0);
  }
  std::uint64_t seed = 0;
  const hid_t a_seed = H5Aopen(file, "base_seed", H5P_DEFAULT);
  H5Aread(a_seed, H5T_NATIVE_UINT64, &seed);
  H5Aclose(a_seed);
  CHECK(seed == 2026);
  H5Fclose(file);
}

TEST_CASE("a run made impossible by its dispersion is a row with its error, and the campaign completes") {
  // A negative booster drag coefficient fails the config check of every run
  // whose sample is negative: about half of them here.
  const Campaign c = point_mass_campaign(R"({"dispersion": {"runs": 4, "base_seed": 5, "parameters": [
    {"path": "/mission/booster/drag_coefficient", "distribution": "uniform", "min": -0.9, "max": 0.9}]}})");
  CampaignOptions o;
  o.threads = 2;
  const CampaignResult r = run_campaign(c, o);
  REQUIRE(r.rows.size() == 4);
  std::size_t failed = 0;
  for (const CampaignRow& row : r.rows) {
    INFO(row.index << ": " << row.inputs[0] << " " << to_string(row.status) << " " << row.error);
    if (row.inputs[0] < 0.0) {
      CHECK(row.status == CampaignRunStatus::kFailed);
      CHECK(row.error.find("/mission/booster/drag_coefficient") != std::string::npos);
      CHECK(std::isnan(row.outputs[output_index("touchdown_downrange")]));
      ++failed;
    } else {
      CHECK(row.status == CampaignRunStatus::kComplete);
    }
  }
  CHECK(failed == r.failed);
  CHECK(failed > 0);
  CHECK(failed < 4);
  const std::string path = (test::temp_dir() / "campaign_failed.h5").string();
  CHECK_NOTHROW(write_campaign_file(path, c, r));
}

TEST_CASE("the spec's solver section is every run's /solver, the nominal's and the file's") {
  const Campaign c = point_mass_campaign(R"({"dispersion": {"solver": {"rtol": 1e-6}, "parameters": [
    {"path": "/mission/motor/thrust_scale", "distribution": "normal", "mean": 1.0, "sigma": 0.01}]}})");
  CHECK(c.config.at("solver").at("rtol") == 1e-6);
  const nlohmann::json nominal = read_json_file(kDataDir + "/mission.json");
  for (const auto& item : nominal.at("solver").items()) {  // the other settings are the mission's
    if (item.key() != "rtol") CHECK(c.config.at("solver").at(item.key()) == item.value());
  }
  CHECK(parse_config(c.config, kDataDir).solver.rtol == 1e-6);
  // A setting the solver does not take is refused before any run, naming its path.
  CHECK_THROWS_WITH_AS(point_mass_campaign(R"({"dispersion": {"solver": {"rtol": -1}, "parameters": [
    {"path": "/mission/motor/thrust_scale", "distribution": "normal", "mean": 1.0, "sigma": 0.01}]}})"),
                       doctest::Contains("/solver/rtol"), ConfigError);
  CHECK_THROWS_AS(point_mass_campaign(R"({"dispersion": {"solver": 1e-6, "parameters": []}})"), ConfigError);
}

TEST_CASE("a dispersion path that the mission config does not have fails before any run") {
  CHECK_THROWS_AS(point_mass_campaign(R"({"dispersion": {"parameters": [
    {"path": "/mission/no_such_key", "distribution": "normal", "mean": 0, "sigma": 1}]}})"),
                  ConfigError);
}

}  // namespace rlvsim

namespace rlvsim {

TEST_CASE("the shipped config/wbrv/dispersion.json disperses values the mission has, and its run 0 flies") {
  // Its gyro bias lies in navigation.json, a sub-section file: the run checks the inlining end to end.
  const nlohmann::json file = read_json_file(kDataDir + "/dispersion.json");
  nlohmann::json config = read_json_file(kDataDir + "/mission.json");
  config["dynamics"] = "point_mass";
  const Campaign c = make_campaign(config, kDataDir, parse_dispersion(ConfigNode(file.at("dispersion"), "/dispersion")));
  const CampaignRow row = run_campaign_case(c, 0);
  INFO(row.error);
  CHECK(row.status == CampaignRunStatus::kComplete);
  CHECK(std::isfinite(row.outputs[output_index("touchdown_latitude")]));
}

}  // namespace rlvsim

namespace rlvsim {

TEST_CASE("an interrupted campaign starts no more runs and keeps every row, marked not run") {
  const Campaign c = point_mass_campaign(kDispersion);
  const std::atomic<int> signal{2};
  CampaignOptions o;
  o.threads = 2;
  o.interrupt_signal = &signal;
  const CampaignResult r = run_campaign(c, o);
  CHECK(r.interrupted);
  REQUIRE(r.rows.size() == 4);
  for (const CampaignRow& row : r.rows) {
    CHECK(row.status == CampaignRunStatus::kNotRun);
    CHECK(row.seed == run_seed(2026, row.index));
    CHECK(std::isnan(row.outputs[output_index("apogee_altitude")]));
  }
}

}  // namespace rlvsim
