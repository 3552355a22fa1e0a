// rlvsim command-line program. Thin: builds the CLI11 parser from the
// subcommands (app/commands.h, app/optimize_command.h, app/montecarlo_command.h)
// and dispatches to the one parsed; the work is in sim/ and io/.
//
//   rlvsim run [CONFIG] [-o OUT.h5] [--integrator bdf|adams|rk4|euler] [--rtol X]
//              [--step S] [--output-rate HZ] [--output-signals all|kinematic|NAME,...]
//              [--dynamics six_dof|point_mass] [--steering FILE]
//   rlvsim check CONFIG
//   rlvsim export RUN.h5 --csv FILE
//   rlvsim report RUN.h5 [--markdown FILE] [--json FILE]
//   rlvsim plot RUN.h5 [-d DIR]         (a campaign file: its figures; --run nominal|K: a kept run's)
//   rlvsim optimize [CONFIG] [-o STEERING.json] [--reference REF.h5] [--max-evaluations N]
//   rlvsim montecarlo [CONFIG] [-n N] [-j THREADS] [-o CAMPAIGN.h5] [--dispersion FILE] [--dynamics D]
//                     [--resume] [--keep N] [--limits FILE]   (under mpirun: over MPI ranks)
//   rlvsim compare RUN.h5 REFERENCE.h5 [--markdown FILE] [--json FILE] [--plot DIR]
//   rlvsim --help | --version
//
// Exit codes: 0 success, 1 run or output failure, 2 bad config or arguments
// (an unknown command, a missing input, an output that would overwrite an
// input: app/output_paths.h),
// 130 (143) run interrupted by SIGINT (SIGTERM): the file is complete up to then.

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/montecarlo_command.h"
#include "app/optimize_command.h"
#include "rlvsim/version.h"

int main(int argc, char** argv) {
  using namespace rlvsim::app;
  CLI::App app{"rlvsim: 6-DOF flight simulation of reusable launch vehicles, lift-off to touch down"};
  app.set_version_flag("--version", std::string("rlvsim ") + rlvsim::kVersion + " (" + rlvsim::kGitDescribe + ")");
  app.require_subcommand(1);

  RunCommandOptions run_options;
  std::string check_config;
  ExportCommandOptions export_options;
  ReportCommandOptions report_options;
  PlotCommandOptions plot_options;
  CompareCommandOptions compare_options;
  OptimizeOptions optimize_options;
  MonteCarloOptions montecarlo_options;
  // Declared in the order of `rlvsim --help`.
  auto* run = add_run_command(app, run_options);
  auto* check = add_check_command(app, check_config);
  auto* exp = add_export_command(app, export_options);
  auto* rep = add_report_command(app, report_options);
  auto* plot = add_plot_command(app, plot_options);
  auto* cmp = add_compare_command(app, compare_options);
  auto* opt = add_optimize_command(app, optimize_options);
  auto* mc = add_montecarlo_command(app, montecarlo_options);

  if (argc >= 2 && argv[1][0] != '-') {
    // CLI11 would say "A subcommand is required": name the word and the commands.
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->get_name() == argv[1];
    }
    if (!known) {
      std::cerr << "unknown command '" << argv[1] << "' (commands: " << names << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  if (*run) return run_run_command(run_options);
  if (*check) return run_check_command(check_config);
  if (*exp) return run_export_command(export_options);
  if (*rep) return run_report_command(report_options);
  if (*plot) return run_plot_command(plot_options);
  if (*opt) return run_optimize_command(optimize_options);
  if (*mc) return run_montecarlo_command(montecarlo_options);
  if (*cmp) return run_compare_command(compare_options);
  return 2;
}
