// The campaign file and its driver (sim/campaign/campaign_file.h, sim/campaign/campaign_driver.h)
// on the point-mass WBRV mission (a run about 0.5-1 s), and the new row
// outputs on one 6-DOF run. Truths:
//   - a campaign interrupted after some runs (simulated: a file created with
//     only rows 0 and 2 written, as a killed campaign leaves it) and resumed
//     equals the campaign run in one go, bit for bit (every row is a function
//     of config, spec and index alone), and the resume does only the missing runs;
//   - a resume with another seed, config or run count is refused and says which;
//   - a kept trajectory, copied out of the campaign file, opens with
//     TrajectoryReader, and its last row (touch down) holds the same downrange,
//     bit for bit, as the campaign row (two code paths: the recorder's rows
//     and the extrema sink); the kept runs are those choose_kept_runs names;
//   - choose_kept_runs on synthetic touch-down points picks the outliers;
//   - a row survives pack/unpack (the MPI message) bit for bit;
//   - the max deflection and time in saturation of each surface equal those
//     computed here from the run's own recorded trajectory (deflection_<s>,
//     saturated_<s>), and no surface exceeds its position limit
//     (config/wbrv/actuators.json).

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "io/campaign_reader.h"
#include "io/config_reader.h"
#include "io/hdf5_reader.h"
#include "sim/campaign/campaign.h"
#include "sim/campaign/campaign_driver.h"
#include "sim/campaign/campaign_file.h"
#include "tests/campaign_compare.h"
#include "tests/test_temp_dir.h"

namespace rlvsim {
namespace {

const std::string kDataDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

constexpr const char* kDispersion = R"({"dispersion": {"runs": 4, "base_seed": 77, "parameters": [
  {"path": "/mission/separation_dynamic_pressure_Pa", "distribution": "normal", "mean": 1.0, "sigma": 0.05, "mode": "scale"},
  {"path": "/mission/launch_azimuth_rad", "distribution": "normal", "mean": 0.0, "sigma": 0.003, "mode": "offset"}]}})";

Campaign campaign(const char* text, const std::string& dynamics = "point_mass") {
  nlohmann::json config = read_json_file(kDataDir + "/mission.json");
  config["dynamics"] = dynamics;
  const nlohmann::json d = nlohmann::json::parse(text);
  return make_campaign(config, kDataDir, parse_dispersion(ConfigNode(d.at("dispersion"), "/dispersion")));
}

using rlvsim::test::check_same_runs;
using rlvsim::test::same_bits;

std::size_t output_index(const Campaign& c, const std::string& name) {
  for (std::size_t i = 0; i < c.outputs.size(); ++i) {
    if (c.outputs[i].name == name) return i;
  }
  FAIL("no output " << name);
  return 0;
}

}  // namespace

TEST_CASE("an interrupted campaign resumed from its file equals the campaign run in one go") {
  const Campaign c = campaign(kDispersion);
  const std::string full = (test::temp_dir() / "full.h5").string();
  const std::string resumed = (test::temp_dir() / "resumed.h5").string();
  CampaignJob job;
  job.output = full;
  job.threads = 2;
  const CampaignJobResult a = run_campaign_job(c, job);
  REQUIRE(a.exit_code == 0);
  CHECK(a.complete == 4);
  CHECK(a.done_now == 4);
  CHECK(CampaignReader(full).attribute_string("campaign_status") == "complete");

  // What a killed campaign leaves: rows 0 and 2 written, the others "not run", status "running".
  {
    CampaignOptions o;
    o.threads = 1;
    o.indices = {0, 2};
    const CampaignResult part = run_campaign(c, o);
    CampaignFile f = CampaignFile::create(resumed, c, 4);
    f.write_row(part.rows[0]);
    f.write_row(part.rows[2]);
    f.close();
    const CampaignReader r(resumed);
    CHECK(r.strings("status") == std::vector<std::string>{"complete", "not run", "complete", "not run"});
    CHECK(r.attribute_string("campaign_status") == "running");
  }
  CampaignJob resume = job;
  resume.output = resumed;
  resume.resume = true;
  resume.threads = 1;
  const CampaignJobResult b = run_campaign_job(c, resume);
  REQUIRE(b.exit_code == 0);
  CHECK(b.done_now == 2);  // runs 1 and 3 only
  CHECK(b.complete == 4);
  check_same_runs(full, resumed);
  {
    const CampaignReader r(resumed);  // closed before the file is opened for writing again
    CHECK(r.attribute_string("campaign_status") == "complete");
    CHECK(r.attribute_double("sessions") == 1.0);  // the simulated first session never ended
  }

  // Resuming a finished campaign does nothing.
  const CampaignJobResult again = run_campaign_job(c, resume);
  INFO(again.error);
  CHECK(again.exit_code == 0);
  CHECK(again.done_now == 0);
  check_same_runs(full, resumed);
}

TEST_CASE("a resume with another seed, config or number of runs is refused and says what differs") {
  const Campaign c = campaign(kDispersion);
  const std::string path = (test::temp_dir() / "mismatch.h5").string();
  CampaignFile::create(path, c, 4).close();
  CampaignJob job;
  job.output = path;
  job.resume = true;

  nlohmann::json other_seed = nlohmann::json::parse(kDispersion);
  other_seed["dispersion"]["base_seed"] = 78;
  const CampaignJobResult seed = run_campaign_job(campaign(other_seed.dump().c_str()), job);
  CHECK(seed.exit_code == 2);
  CHECK(seed.error.find("dispersion spec differs") != std::string::npos);
  CHECK(seed.error.find("/base_seed") != std::string::npos);

  nlohmann::json config = read_json_file(kDataDir + "/mission.json");
  config["dynamics"] = "point_mass";
  config["mission"]["separation_dynamic_pressure_Pa"] = 2100.0;
  const nlohmann::json d = nlohmann::json::parse(kDispersion);
  const Campaign changed = make_campaign(config, kDataDir, parse_dispersion(ConfigNode(d.at("dispersion"), "/dispersion")));
  const CampaignJobResult cfg = run_campaign_job(changed, job);
  CHECK(cfg.exit_code == 2);
  CHECK(cfg.error.find("mission config differs") != std::string::npos);
  CHECK(cfg.error.find("/mission/separation_dynamic_pressure_Pa (file: 2000.0, now: 2100.0)") != std::string::npos);

  CampaignJob more = job;
  more.runs = 5;
  const CampaignJobResult runs = run_campaign_job(c, more);
  CHECK(runs.exit_code == 2);
  CHECK(runs.error.find("it has 4 runs, this campaign 5") != std::string::npos);

  CampaignJob missing = job;
  missing.output = (test::temp_dir() / "no_such_campaign.h5").string();
  CHECK(run_campaign_job(c, missing).error.find("no such file") != std::string::npos);
  // The refused resumes left the file as it was.
  CHECK(CampaignReader(path).strings("status") == std::vector<std::string>(4, "not run"));
}

TEST_CASE("kept trajectories are stored in the campaign file and read back as trajectory files") {
  const Campaign c = campaign(kDispersion);
  const std::string path = (test::temp_dir() / "kept.h5").string();
  CampaignJob job;
  job.output = path;
  job.threads = 2;
  job.keep = 1;
  const CampaignJobResult r = run_campaign_job(c, job);
  REQUIRE(r.exit_code == 0);
  CHECK(r.warnings.empty());
  const std::vector<std::size_t> chosen = choose_kept_runs(c, r.rows, 1);
  REQUIRE(chosen.size() == 1);
  const std::string name = std::to_string(chosen[0]);
  const CampaignReader reader(path);
  CHECK(reader.trajectories() == std::vector<std::string>{name, "nominal"});

  const std::string out = (test::temp_dir() / "kept_run.h5").string();
  extract_kept_trajectory(path, name, out);
  {
    const TrajectoryReader t(out);
    CHECK(t.root_attribute_string("status") == "complete");
    CHECK(t.root_attribute_long("campaign_index") == static_cast<long>(chosen[0]));
    const std::vector<double> downrange = t.read("downrange");
    REQUIRE(!downrange.empty());
    const auto events = t.events();
    REQUIRE(!events.empty());
    CHECK(events.back().name == "touchdown");
    CHECK(same_bits(downrange.back(), r.rows[chosen[0]].outputs[output_index(c, "touchdown_downrange")]));
  }
  CHECK_THROWS_WITH_AS(extract_kept_trajectory(path, "3000", out), doctest::Contains("keeps no trajectory '3000'"),
                       std::runtime_error);
  extract_kept_trajectory(path, "nominal", out);
  CHECK(TrajectoryReader(out).root_attribute_long("campaign_index") == -1L);
}

TEST_CASE("the kept runs are the outliers of the touch-down footprint") {
  const Campaign c = campaign(kDispersion);
  const std::size_t td = output_index(c, "touchdown_downrange"), cr = output_index(c, "touchdown_crossrange");
  std::vector<CampaignRow> rows(11);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].index = k;
    rows[k].status = CampaignRunStatus::kComplete;
    rows[k].outputs.assign(c.outputs.size(), 0.0);
    const double a = 2.0 * 3.14159265358979323846 * static_cast<double>(k) / 8.0;
    rows[k].outputs[td] = 6.0e5 + std::cos(a);  // 8 points on a unit circle
    rows[k].outputs[cr] = std::sin(a);
  }
  rows[8].outputs[td] = 6.0e5 + 6.0;  // symmetric outliers: equal Mahalanobis distance
  rows[8].outputs[cr] = 0.0;
  rows[9].outputs[td] = 6.0e5;
  rows[9].outputs[cr] = 6.0;
  rows[10].status = CampaignRunStatus::kFailed;  // never kept, however far
  rows[10].outputs[td] = 1e9;
  CHECK(choose_kept_runs(c, rows, 2) == std::vector<std::size_t>{8, 9});
  CHECK(choose_kept_runs(c, rows, 1) == std::vector<std::size_t>{8});  // a tie goes to the lower index
  CHECK(choose_kept_runs(c, rows, 0).empty());
  rows.resize(2);  // too few points for a covariance: the first N complete runs
  CHECK(choose_kept_runs(c, rows, 5) == std::vector<std::size_t>{0, 1});
}

TEST_CASE("a row survives the MPI message bit for bit") {
  CampaignRow row;
  row.index = 12345;
  row.seed = 0xfedcba9876543210ULL;
  row.status = CampaignRunStatus::kFailed;
  row.error = "t = 12.5 s, phase ascent: non-finite derivative of actuator_position[3]";
  row.inputs = {1.0, -0.0, 1e-300};
  row.outputs = {std::numeric_limits<double>::quiet_NaN(), 3.5, -std::numeric_limits<double>::infinity()};
  row.wall_time_s = 0.25;
  const std::vector<char> bytes = pack_campaign_row(row);
  const CampaignRow back = unpack_campaign_row(bytes.data(), bytes.size());
  CHECK(back.index == row.index);
  CHECK(back.seed == row.seed);
  CHECK(back.status == row.status);
  CHECK(back.error == row.error);
  REQUIRE(back.inputs.size() == 3);
  REQUIRE(back.outputs.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(same_bits(back.inputs[i], row.inputs[i]));
    CHECK(same_bits(back.outputs[i], row.outputs[i]));
  }
  CHECK_THROWS(unpack_campaign_row(bytes.data(), bytes.size() - 1));
}

TEST_CASE("a 6-DOF row's max deflection and time in saturation match its own trajectory") {
  const Campaign c = campaign(R"({"dispersion": {"runs": 1, "base_seed": 3, "parameters": [
    {"path": "/mission/launch_azimuth_rad", "distribution": "normal", "mean": 0.0, "sigma": 0.001, "mode": "offset"}]}})",
                              "six_dof");
  REQUIRE(c.surfaces.size() >= 13);  // 13 actuators (config/wbrv/actuators.json) and the speed brake
  RecordedTrajectory t;
  const CampaignRow row = run_campaign_case_recorded(c, 0, t);
  INFO(row.error);
  REQUIRE(row.status == CampaignRunStatus::kComplete);
  CHECK(same_bits(row.outputs[output_index(c, "touchdown_time")], run_campaign_case(c, 0).outputs[0]));
  std::size_t width = 0;
  std::vector<std::pair<std::string, std::size_t>> offsets;
  for (const auto& s : t.signals) {
    offsets.emplace_back(s.name, width);
    width += s.columns;
  }
  const auto column = [&](const std::string& name) {
    for (const auto& [n, o] : offsets) {
      if (n == name) return o;
    }
    FAIL("no signal " << name);
    return std::size_t{0};
  };
  const std::size_t time = column("time");
  const nlohmann::json actuators = read_json_file(kDataDir + "/actuators.json");
  std::size_t saturating_surfaces = 0;
  for (const CampaignSurface& s : c.surfaces) {
    INFO(s.name);
    const std::size_t d = column(s.deflection_signal);
    double max = 0.0, saturated = 0.0;
    for (std::size_t r = 0; r < t.row_count; ++r) {
      max = std::max(max, std::abs(t.rows[r * width + d]));
      if (!s.saturation_signal.empty() && r + 1 < t.row_count && t.rows[r * width + column(s.saturation_signal)] > 0.5) {
        saturated += t.rows[(r + 1) * width + time] - t.rows[r * width + time];
      }
    }
    CHECK(row.outputs[output_index(c, "max_deflection_" + s.name)] == doctest::Approx(max).epsilon(1e-15));
    const double sat = row.outputs[output_index(c, "saturation_time_" + s.name)];
    if (s.saturation_signal.empty()) {
      CHECK(std::isnan(sat));
    } else {
      CHECK(sat == doctest::Approx(saturated).epsilon(1e-9));
      if (sat > 0.0) ++saturating_surfaces;
    }
    for (const auto& a : actuators.at("actuators")) {
      if (a.at("name") == s.name && a.contains("position_limit_rad")) {
        CHECK(max <= a.at("position_limit_rad").get<double>() * (1.0 + 1e-9));
      }
    }
  }
  MESSAGE(saturating_surfaces << " surfaces saturate at some time");
}

}  // namespace rlvsim
