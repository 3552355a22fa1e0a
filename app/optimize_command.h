#pragma once
// rlvsim optimize [CONFIG] [-o STEERING.json] [--reference REF.h5] [--max-evaluations N]
// The ascent steering for maximum burn-out Mach by point-mass trajectory
// optimisation (sim/reference/ascent_optimizer.h): writes STEERING.json (an
// ascent_guidance section with the optimisation record) and STEERING.csv
// (the table the 6-DOF mission reads), then flies the whole mission in point
// mass with it and writes that reference trajectory as HDF5.

#include <string>

#include <CLI/CLI.hpp>

namespace rlvsim::app {

struct OptimizeOptions {
  std::string config;                    ///< empty: the embedded default mission
  std::string output = "steering.json";  ///< the ascent_guidance JSON; the CSV beside it
  std::string reference;                 ///< empty: STEERING stem + ".reference.h5"
  int max_evaluations = 0;               ///< 0: the config's /optimize/max_evaluations
};

/// Declares the subcommand's arguments.
CLI::App* add_optimize_command(CLI::App& app, OptimizeOptions& options);
/// Runs it; exit code 0, 1 (run or output failure), 2 (bad config).
int run_optimize_command(const OptimizeOptions& options);

}  // namespace rlvsim::app
