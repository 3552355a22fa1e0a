// libFuzzer target: the config reader and validator, from JSON text to a
// system ready to run (data files read), as `rlvsim run` and `rlvsim check`
// do before the first step.
//
// Contract checked on every input (a violation aborts, which libFuzzer
// reports as a crash and saves the input):
//   - no crash, hang or sanitizer report (ASan, UBSan: the build aborts on
//     the first finding; hangs by libFuzzer's -timeout);
//   - an input is either accepted (parse_config and make_system return, the
//     system has a finite initial state of its size) or rejected with a
//     ConfigError whose message is one line that names where: a JSON path
//     ("/vehicle/mass_kg", "/" for the root) or, for JSON syntax errors, the
//     source name. Any other exception type escaping is a finding: run_job
//     would print it without a path.
//
// Relative data paths resolve from config/wbrv for a config with a "mission"
// section and from validation/nesc otherwise, so that the shipped configs
// (the seeds in fuzz/corpus/config) are valid inputs as they are.
//
// Build and run: scripts/run_fuzz.sh [SECONDS] (CMake option RLVSIM_FUZZ, clang).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "sim/run/job.h"
#include "sim/config/sim_config.h"

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "config_fuzzer: contract violated: %s\n", what.c_str());
  std::abort();
}

void check_rejection(const rlvsim::ConfigError& e) {
  const std::string what = e.what();
  if (what.find('\n') != std::string::npos) finding("error message of more than one line: " + what);
  if (what.rfind("config error: ", 0) != 0) finding("error without the \"config error: \" prefix: " + what);
  // "config error: <where>: <message>": where is "/" or a JSON pointer, or a
  // source name for a syntax error; never empty.
  const std::string rest = what.substr(14);
  if (rest.empty() || rest.rfind(": ", 0) == 0) finding("error that names no location: " + what);
  if (e.message().empty()) finding("error without a message: " + what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json j;
  try {
    j = rlvsim::parse_json_text(text, "fuzz-input.json");
  } catch (const rlvsim::ConfigError& e) {
    check_rejection(e);
    return 0;
  } catch (const std::exception& e) {
    finding(std::string("parse_json_text threw a non-ConfigError: ") + e.what());
  }
  const std::string base = std::string(RLVSIM_SOURCE_DIR) +
                           (j.is_object() && j.contains("mission") ? "/config/wbrv" : "/validation/nesc");
  try {
    const rlvsim::SimConfig config = rlvsim::parse_config(j, base);
    const auto system = rlvsim::make_system(config);
    const std::vector<double> y0 = system->initial_state();
    if (y0.size() != system->size()) finding("initial state of the wrong size");
    for (double v : y0) {
      if (!std::isfinite(v)) finding("accepted config with a non-finite initial state");
    }
    (void)system->signal_specs();
  } catch (const rlvsim::ConfigError& e) {
    check_rejection(e);
  } catch (const std::exception& e) {
    finding(std::string("rejected without a ConfigError (no JSON path): ") + e.what());
  }
  return 0;
}
