// Bad data files are reported before the run starts, naming the file and the line.
// Truth: issue 7 ("Reliability"), part 1: a table with non-monotonic
// breakpoints, a NaN, a missing column, a row of the wrong size, an empty
// file and a file that is not there each end the job with exit code 2 and one
// line "config error: <JSON path>: <file>[:<line>]: <what>", before any step
// and without an output file. Devices (/dev/zero would never end) are refused.
// The configs are the shipped NESC case 9 (wind profile file) and the WBRV
// mission (motor thrust table); only the data file changes.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/run/job.h"
#include "tests/test_temp_dir.h"

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path p = rlvsim::test::temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

struct Outcome {
  int exit_code;
  std::string log;
  bool output_written;
  long steps;
};

Outcome run(const nlohmann::json& config, const std::string& base_directory) {
  const std::filesystem::path out = rlvsim::test::temp_dir() / "bad_input.h5";
  std::filesystem::remove(out);
  rlvsim::JobOptions options;
  options.output_path = out.string();
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job(config, base_directory, options, log);
  return {r.exit_code, log.str(), std::filesystem::exists(out), r.run.stats.steps};
}

/// NESC case 9 with a wind profile read from `file`.
Outcome run_with_wind_file(const std::string& file) {
  auto c = read_json(std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_09.json");
  c["wind"] = {{"model", "profile"}, {"file", file}};
  return run(c, "");
}

void expect_rejected_before_run(const Outcome& o, const std::string& json_path, const std::string& where,
                                const std::string& what) {
  INFO(o.log);
  CHECK(o.exit_code == 2);
  CHECK_FALSE(o.output_written);
  CHECK(o.steps == 0);
  CHECK(std::count(o.log.begin(), o.log.end(), '\n') == 1);
  CHECK(o.log.rfind("config error: " + json_path + ": ", 0) == 0);
  CHECK(o.log.find(where) != std::string::npos);
  CHECK(o.log.find(what) != std::string::npos);
}

const std::string kHeader = "# wind profile for a test\naltitude_m,v_north_m_s,v_east_m_s\n";

}  // namespace

TEST_CASE("a wind table whose breakpoints go back names the file and both lines") {
  const std::string f = write_file("wind_backwards.csv", kHeader + "0,1,2\n1000,1,2\n500,1,2\n");
  expect_rejected_before_run(run_with_wind_file(f), "/wind/file", f + ":5:", "not strictly increasing");
}

TEST_CASE("a NaN in a wind table names the file, the line and the column") {
  const std::string f = write_file("wind_nan.csv", kHeader + "0,1,2\n1000,nan,2\n");
  expect_rejected_before_run(run_with_wind_file(f), "/wind/file", f + ":4:", "v_north_m_s");
}

TEST_CASE("a wind table without a needed column names the file, the header line and the columns there are") {
  const std::string f = write_file("wind_no_east.csv", "altitude_m,v_north_m_s\n0,1\n1000,1\n");
  expect_rejected_before_run(run_with_wind_file(f), "/wind/file", f + ":1:", "v_east_m_s");
}

TEST_CASE("a row of the wrong size names the file, the line and the missing column") {
  const std::string f = write_file("wind_short_row.csv", kHeader + "0,1,2\n1000,1\n");
  expect_rejected_before_run(run_with_wind_file(f), "/wind/file", f + ":4:", "missing column(s) v_east_m_s");
  const std::string g = write_file("wind_long_row.csv", kHeader + "0,1,2\n1000,1,2,3\n");
  expect_rejected_before_run(run_with_wind_file(g), "/wind/file", g + ":4:", "4 fields");
}

TEST_CASE("an empty wind file is named") {
  const std::string f = write_file("wind_empty.csv", "");
  expect_rejected_before_run(run_with_wind_file(f), "/wind/file", f + ": no header row", "empty");
}

TEST_CASE("a wind file that is not there is named") {
  const std::string f = (rlvsim::test::temp_dir() / "no_such_wind.csv").string();
  expect_rejected_before_run(run_with_wind_file(f), "/wind/file", f, "no such file");
}

TEST_CASE("a device given as a data file is refused instead of read forever") {
  expect_rejected_before_run(run_with_wind_file("/dev/zero"), "/wind/file", "/dev/zero", "not a regular file");
}

TEST_CASE("a NaN in the mission's thrust table names the JSON path, the file and the line") {
  const std::string dir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";
  std::ifstream in(dir + "/booster/hs9_motor.csv");
  std::string text, line;
  std::size_t number = 0, data_rows = 0, nan_line = 0;
  while (std::getline(in, line)) {
    ++number;
    const bool data = !line.empty() && line[0] != '#' && line.rfind("burn_time_s", 0) != 0;
    if (data && ++data_rows == 3) {
      line = line.substr(0, line.find(',')) + ",nan" + line.substr(line.find(',', line.find(',') + 1));
      nan_line = number;
    }
    text += line + "\n";
  }
  REQUIRE(nan_line > 0);
  const std::string f = write_file("motor_nan.csv", text);
  auto c = read_json(dir + "/mission_calm.json");
  c["mission"]["motor"]["file"] = f;
  expect_rejected_before_run(run(c, dir), "/mission/motor/file", f + ":" + std::to_string(nan_line) + ":",
                             "thrust_vac_N");
}
