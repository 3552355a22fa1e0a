// bench_daveml: cost of one evaluation of the NESC F-16 aerodynamic model
// (F16_aero.dml, read by io/daveml_reader.h, evaluated by DavemlModel). Not a test.
//
//   build/bench_daveml [--calls 2000000] [--repeat 5] [--file PATH]
//
// It draws 1024 input sets once (fixed seed, uniform over the tables' range
// and beyond: alpha -15..50 deg, beta -35..35 deg, surfaces past their
// limits, airspeed 100..900 ft/s, body rates -1..1 rad/s), then evaluates
// the model --calls times cycling through them, and prints the median of
// --repeat timings in ns per call, with a checksum of the six coefficients
// so the work cannot be optimised away.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/daveml_reader.h"

namespace {

struct InputRange {
  const char* var_id;
  double low, high;
};

/// Slightly beyond each table's breakpoints, so the held ends are timed too.
constexpr InputRange kRanges[] = {
    {"vt", 100.0, 900.0}, {"alpha", -15.0, 50.0}, {"beta", -35.0, 35.0},
    {"p", -1.0, 1.0},     {"q", -1.0, 1.0},       {"r", -1.0, 1.0},
    {"el", -30.0, 30.0},  {"ail", -25.0, 25.0},   {"rdr", -35.0, 35.0},
};
constexpr const char* kCoefficients[] = {"cx", "cy", "cz", "cl", "cm", "cn"};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Cost of one evaluation of the NESC F-16 DAVE-ML aero model"};
  long calls = 2'000'000;
  int repeat = 5;
  std::string path = std::string(RLVSIM_SOURCE_DIR_BENCH) +
                     "/../shared/validation/nesc/All_models/F16_package/F16_S119_source/F16_aero.dml";
  app.add_option("--calls", calls, "evaluations per timing")->check(CLI::PositiveNumber);
  app.add_option("--repeat", repeat, "timings; the median is printed")->check(CLI::PositiveNumber);
  app.add_option("--file", path, "the DAVE-ML file (F16_aero.dml or one with its inputs)");
  CLI11_PARSE(app, argc, argv);

  const rlvsim::DavemlFile file = rlvsim::read_daveml_file(path);
  const rlvsim::DavemlModel model(file.description);
  const auto index = [&](const char* id) {
    const auto i = model.find(id);
    if (!i) {
      std::fprintf(stderr, "%s: no variable '%s' (expected the F-16 aero model)\n", path.c_str(), id);
      std::exit(2);
    }
    return *i;
  };

  constexpr std::size_t kSets = 1024;
  std::mt19937_64 rng(20240521);
  std::vector<std::vector<double>> sets(kSets, model.initial_values());
  for (const InputRange& range : kRanges) {
    std::uniform_real_distribution<double> draw(range.low, range.high);
    const std::size_t i = index(range.var_id);
    for (std::vector<double>& set : sets) set[i] = draw(rng);
  }
  std::vector<std::size_t> outputs;
  for (const char* id : kCoefficients) outputs.push_back(index(id));

  std::vector<double> ns_per_call;
  double checksum = 0.0;
  for (int k = 0; k < repeat; ++k) {
    const auto start = std::chrono::steady_clock::now();
    for (long c = 0; c < calls; ++c) {
      std::vector<double>& values = sets[static_cast<std::size_t>(c) % kSets];
      model.evaluate(values);
      for (const std::size_t o : outputs) checksum += values[o];
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ns_per_call.push_back(1e9 * s / static_cast<double>(calls));
  }
  std::sort(ns_per_call.begin(), ns_per_call.end());
  std::printf("bench_daveml: %s\n", path.c_str());
  std::printf("  %zu variables, %zu inputs, %ld calls x %d repeats over %zu input sets\n", model.size(),
              model.inputs().size(), calls, repeat, kSets);
  std::printf("  evaluate: %.1f ns/call (median; min %.1f, max %.1f)   checksum %.6g\n",
              ns_per_call[ns_per_call.size() / 2], ns_per_call.front(), ns_per_call.back(), checksum);
  return 0;
}
