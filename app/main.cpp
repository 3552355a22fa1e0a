// rlvsim command-line program. Thin: parses arguments and calls sim/ and io/.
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
// Exit codes: 0 success, 1 run or output failure, 2 bad config or arguments,
// 130 (143) run interrupted by SIGINT (SIGTERM): the file is complete up to then.

#include <signal.h>
#include <unistd.h>

#include <atomic>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/montecarlo_command.h"
#include "app/optimize_command.h"
#include "io/config_reader.h"
#include "io/csv_export.h"
#include "rlvsim/campaign_plot_script.h"
#include "rlvsim/compare_plot_script.h"
#include "rlvsim/plot_script.h"
#include "io/campaign_reader.h"
#include "io/campaign_report.h"
#include "sim/campaign/campaign_file.h"
#include "io/hdf5_reader.h"
#include "io/run_report.h"
#include "rlvsim/version.h"
#include "rlvsim/default_config.h"
#include "sim/run/job.h"
#include "sim/run/signal_selection.h"
#include "sim/config/sim_config.h"
#include "sim/generic/six_dof_system.h"
#include "sim/reference/trajectory_comparison.h"

namespace {

/// Set by the SIGINT/SIGTERM handler, polled by the integrator between steps.
std::atomic<int> g_interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_interrupt(int signal_number) { g_interrupt_signal.store(signal_number); }

/// Ctrl-C (or SIGTERM) ends the run cleanly; a second one kills at once (SA_RESETHAND).
void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int command_check(const std::string& config_path) {
  try {
    const rlvsim::SimConfig config = rlvsim::load_config_file(config_path);
    const auto system = rlvsim::make_system(config);  // reads and checks the data files too
    rlvsim::select_signals(*system, config.output_signals);  // /output/signals names
    std::cout << config_path << ": ok (" << config.name << ", " << system->size() << " states, "
              << rlvsim::to_string(config.solver.kind) << ")\n";
    return 0;
  } catch (const rlvsim::ConfigError& e) {
    std::cerr << e.what() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "config error: " << e.what() << '\n';
  }
  return 2;
}

/// Writes an embedded plotting script to a temporary file and runs it with
/// Debian's python3 (which has python3-matplotlib and python3-h5py) on args.
int command_plot(const char* script_text, const std::vector<std::string>& args) {
  const std::filesystem::path script =
      std::filesystem::temp_directory_path() / ("rlvsim_plot_" + std::to_string(getpid()) + ".py");
  std::ofstream(script) << script_text;
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += (c == '\'' ? std::string("'\\''") : std::string(1, c));
    return q + "'";
  };
  std::string command = python + " " + quote(script.string());
  for (const auto& a : args) command += " " + quote(a);
  const int status = std::system(command.c_str());
  std::filesystem::remove(script);
  if (status != 0) {
    std::cerr << "plot error: " << python << " failed (needs python3-matplotlib and python3-h5py)\n";
    return 1;
  }
  return 0;
}

/// rlvsim compare: deviations of RUN from REFERENCE (sim/reference/trajectory_comparison.h).
int command_compare(const std::string& run, const std::string& reference, std::string md, std::string json,
                    const std::string& plot_dir) {
  rlvsim::TrajectoryComparison c;
  try {
    c = rlvsim::compare_trajectories(rlvsim::TrajectoryReader(run), rlvsim::TrajectoryReader(reference));
  } catch (const std::exception& e) {
    std::cerr << "compare error: " << e.what() << '\n';
    return 2;
  }
  std::cout << rlvsim::format_comparison_text(c);
  if (md.empty()) md = std::filesystem::path(run).replace_extension(".compare.md").string();
  if (json.empty()) json = std::filesystem::path(run).replace_extension(".compare.json").string();
  std::ofstream md_out(md), json_out(json);
  md_out << rlvsim::format_comparison_markdown(c);
  json_out << rlvsim::comparison_to_json(c).dump(2) << '\n';
  if (!md_out.flush() || !json_out.flush()) {
    std::cerr << "compare error: could not write " << md << " or " << json << '\n';
    return 1;
  }
  std::cout << "\nwrote " << md << " and " << json << '\n';
  return plot_dir.empty() ? 0 : command_plot(rlvsim::kComparePlotScript, {run, reference, plot_dir});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rlvsim: 6-DOF flight simulation of reusable launch vehicles, lift-off to touch down"};
  app.set_version_flag("--version", std::string("rlvsim ") + rlvsim::kVersion + " (" + rlvsim::kGitDescribe + ")");
  app.require_subcommand(1);

  // run
  auto* run = app.add_subcommand("run", "run a job (no CONFIG: the default job, " +
                                            std::string(rlvsim::kDefaultConfigName) + ")");
  std::string run_config;
  rlvsim::JobOptions options;
  std::string integrator;
  std::optional<double> rtol, step, rate;
  run->add_option("config", run_config, "JSON config file");
  run->add_option("-o,--output", options.output_path, "HDF5 output file")->capture_default_str();
  run->add_option("--integrator", integrator, "override /solver/integrator")
      ->check(CLI::IsMember({"bdf", "adams", "rk4", "euler"}));
  run->add_option("--rtol", rtol, "override /solver/rtol (CVODE relative tolerance)");
  run->add_option("--step", step, "override /solver/fixed_step_s (RK4, Euler) [s]");
  run->add_option("--output-rate", rate, "override the output rate [Hz] (/output/interval_s = 1/rate)");
  std::string output_signals;
  run->add_option("--output-signals", output_signals,
                  "override /output/signals: all, kinematic (state, air data, deflections: cheap at high rates) "
                  "or comma-separated signal names");
  std::string dynamics, steering;
  run->add_option("--dynamics", dynamics, "override /dynamics: six_dof or point_mass (3-DOF, trimmed)")
      ->check(CLI::IsMember({"six_dof", "point_mass"}));
  run->add_option("--steering", steering, "ascent_guidance JSON (e.g. from rlvsim optimize) replacing the mission's");

  // check
  auto* check = app.add_subcommand("check", "validate a config and its data files without running");
  std::string check_config;
  check->add_option("config", check_config, "JSON config file")->required();

  // export
  auto* exp = app.add_subcommand("export", "export /trajectory of a run to CSV");
  std::string export_input, export_csv;
  exp->add_option("run", export_input, "HDF5 file written by rlvsim run")->required();
  exp->add_option("--csv", export_csv, "CSV file to write")->required();

  // report
  auto* rep = app.add_subcommand("report", "event timeline and extrema of a run, or statistics of a campaign (screen, Markdown, JSON)");
  std::string report_input, report_md, report_json;
  rep->add_option("run", report_input, "HDF5 file written by rlvsim run")->required();
  rep->add_option("--markdown", report_md, "Markdown file (default: RUN.report.md)");
  rep->add_option("--json", report_json, "JSON file (default: RUN.report.json)");

  // plot
  auto* plot = app.add_subcommand("plot", "PNG figures mirroring the paper's Figures 6-15 (python3-matplotlib)");
  std::string plot_input, plot_dir = "plots", plot_kept;
  plot->add_option("run", plot_input, "HDF5 file written by rlvsim run (or a campaign of rlvsim montecarlo)")
      ->required()
      ->check(CLI::ExistingFile);
  plot->add_option("-d,--dir", plot_dir, "output folder")->capture_default_str();
  plot->add_option("--run", plot_kept, "campaign file: plot the kept trajectory 'nominal' or INDEX as a run");

  // compare
  auto* cmp = app.add_subcommand("compare", "deviations of a run from a reference trajectory (screen, Markdown, JSON)");
  std::string cmp_run, cmp_ref, cmp_md, cmp_json, cmp_plot;
  cmp->add_option("run", cmp_run, "HDF5 file written by rlvsim run (e.g. the 6-DOF mission)")->required();
  cmp->add_option("reference", cmp_ref, "HDF5 reference trajectory (e.g. the point-mass run)")->required();
  cmp->add_option("--markdown", cmp_md, "Markdown file (default: RUN.compare.md)");
  cmp->add_option("--json", cmp_json, "JSON file (default: RUN.compare.json)");
  cmp->add_option("--plot", cmp_plot, "also draw PNGs (Figure 5 and others) into this folder");

  // optimize
  rlvsim::app::OptimizeOptions optimize_options;
  auto* opt = rlvsim::app::add_optimize_command(app, optimize_options);

  // montecarlo
  rlvsim::app::MonteCarloOptions montecarlo_options;
  auto* mc = rlvsim::app::add_montecarlo_command(app, montecarlo_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  if (*run) {
    if (!integrator.empty()) options.overrides.integrator = integrator;
    if (!dynamics.empty()) options.overrides.dynamics = dynamics;
    if (!steering.empty()) options.overrides.ascent_steering_file = steering;
    options.overrides.rtol = rtol;
    options.overrides.fixed_step_s = step;
    options.overrides.output_rate_hz = rate;
    if (!output_signals.empty()) options.overrides.output_signals = output_signals;
    options.show_progress = isatty(STDOUT_FILENO) != 0;
    options.interrupt_signal = &g_interrupt_signal;
    install_interrupt_handlers();
    rlvsim::JobResult r;
    if (run_config.empty()) {
      std::cout << "default job: " << rlvsim::kDefaultConfigName << '\n';
      r = rlvsim::run_job(rlvsim::default_job_config(), rlvsim::default_job_data_directory(), options, std::cerr);
    } else {
      r = rlvsim::run_job_file(run_config, options, std::cerr);
    }
    std::cout << r.summary;
    return r.exit_code;
  }
  if (*check) return command_check(check_config);
  if (*exp) {
    try {
      rlvsim::export_trajectory_csv(export_input, export_csv);
      std::cout << "wrote " << export_csv << '\n';
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "export error: " << e.what() << '\n';
      return 1;
    }
  }
  if (*rep && rlvsim::is_campaign_file(report_input)) {
    // A Monte Carlo campaign (rlvsim_file_format "rlvsim campaign v1"): io/campaign_report.h.
    try {
      const rlvsim::CampaignReport report = rlvsim::build_campaign_report(report_input);
      std::cout << rlvsim::format_campaign_report_text(report);
      const std::string stem = report_input.size() > 3 && report_input.ends_with(".h5")
                                   ? report_input.substr(0, report_input.size() - 3)
                                   : report_input;
      if (report_md.empty()) report_md = stem + ".report.md";
      if (report_json.empty()) report_json = stem + ".report.json";
      std::ofstream md(report_md), json(report_json);
      md << rlvsim::format_campaign_report_markdown(report);
      json << rlvsim::campaign_report_to_json(report).dump(2) << '\n';
      if (!md.flush() || !json.flush()) {
        std::cerr << "report error: could not write " << report_md << " or " << report_json << '\n';
        return 1;
      }
      std::cout << "\nwrote " << report_md << " and " << report_json << '\n';
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "report error: " << e.what() << '\n';
      return 1;
    }
  }
  if (*rep) {
    try {
      const rlvsim::RunReport report = rlvsim::build_run_report(report_input);
      std::cout << rlvsim::format_report_text(report);
      const std::string stem = report_input.size() > 3 && report_input.ends_with(".h5")
                                   ? report_input.substr(0, report_input.size() - 3)
                                   : report_input;
      if (report_md.empty()) report_md = stem + ".report.md";
      if (report_json.empty()) report_json = stem + ".report.json";
      std::ofstream(report_md) << rlvsim::format_report_markdown(report);
      std::ofstream(report_json) << rlvsim::report_to_json(report).dump(2) << '\n';
      std::cout << "\nwrote " << report_md << " and " << report_json << '\n';
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "report error: " << e.what() << '\n';
      return 1;
    }
  }
  if (*plot && rlvsim::is_campaign_file(plot_input)) {
    if (plot_kept.empty()) return command_plot(rlvsim::kCampaignPlotScript, {plot_input, plot_dir});
    // A kept trajectory of the campaign, copied out into a run file (sim/campaign/campaign_file.h).
    const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
                                      ("rlvsim_kept_" + std::to_string(getpid()) + "_" + plot_kept + ".h5");
    try {
      rlvsim::extract_kept_trajectory(plot_input, plot_kept, tmp.string());
    } catch (const std::exception& e) {
      std::cerr << "plot error: " << e.what() << '\n';
      return 1;
    }
    const int code = command_plot(rlvsim::kPlotScript, {tmp.string(), plot_dir});
    std::filesystem::remove(tmp);
    return code;
  }
  if (*plot && !plot_kept.empty()) {
    std::cerr << "plot error: --run needs a campaign file; " << plot_input << " is not one\n";
    return 2;
  }
  if (*plot) return command_plot(rlvsim::kPlotScript, {plot_input, plot_dir});
  if (*opt) return rlvsim::app::run_optimize_command(optimize_options);
  if (*mc) return rlvsim::app::run_montecarlo_command(montecarlo_options);
  if (*cmp) return command_compare(cmp_run, cmp_ref, cmp_md, cmp_json, cmp_plot);
  return 2;
}
