// Validates TrajectoryRecorder's output thread (sim/run/trajectory_recorder.h).
//
// Truth: the same run recorded on the integrating thread. The output thread
// evaluates each row in a snapshot of the system taken after every event, so
// the two files must be identical bit for bit: every /trajectory dataset,
// every event (name, time, state), the row count. The WBRV mission (calm
// air) is the system whose mode changes most (phases, control sharing,
// actuator saturation modes: 30-odd events), and its rows depend on the mode
// (phase, saturation flags, which aero model), so a row evaluated in the
// wrong mode would show. Both output rates of the shipped configs are used:
// 10 Hz and 100 Hz (batches of 256 rows end between events and inside them).

#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/hdf5_reader.h"
#include "sim/run/job.h"
#include "tests/test_temp_dir.h"

namespace {

const std::string kWbrvDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

std::string run(bool output_thread, double rate_hz, const std::string& name) {
  std::ifstream in(kWbrvDir + "/mission_calm.json");
  const nlohmann::json config = nlohmann::json::parse(in);
  rlvsim::JobOptions options;
  options.output_path = (rlvsim::test::temp_dir() / name).string();
  options.output_thread = output_thread;
  options.overrides.output_rate_hz = rate_hz;
  std::ostringstream log;
  const rlvsim::JobResult r = rlvsim::run_job(config, kWbrvDir, options, log);
  INFO(log.str());
  REQUIRE(r.exit_code == 0);
  return options.output_path;
}

}  // namespace

TEST_CASE("rows evaluated on the output thread equal those of the integrating thread, bit for bit") {
  for (double rate : {10.0, 100.0}) {
    INFO("output rate " << rate << " Hz");
    const rlvsim::TrajectoryReader one(run(false, rate, "recorder_one_thread.h5"));
    const rlvsim::TrajectoryReader two(run(true, rate, "recorder_output_thread.h5"));
    REQUIRE(one.rows() == two.rows());
    CHECK(one.rows() > static_cast<std::size_t>(rate * 1000.0));  // the whole flight, > 1000 s
    REQUIRE(one.signal_names() == two.signal_names());
    for (const std::string& signal : one.signal_names()) {
      INFO("signal " << signal);
      CHECK(same_bits(one.read(signal), two.read(signal)));
    }
    const auto e1 = one.events(), e2 = two.events();
    REQUIRE(e1.size() == e2.size());
    CHECK(e1.size() > 20);
    for (std::size_t k = 0; k < e1.size(); ++k) {
      CHECK(e1[k].name == e2[k].name);
      CHECK(e1[k].time == e2[k].time);
      CHECK(same_bits(e1[k].state, e2[k].state));
    }
  }
}
