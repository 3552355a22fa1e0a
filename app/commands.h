#pragma once
// The subcommands of rlvsim other than optimize and montecarlo (which have
// their own headers): each declares its arguments on the CLI11 parser
// (add_*_command) and runs from the values parsed (run_*_command), returning
// the exit code of app/main.cpp's contract. Each is thin: the work is in
// sim/ and io/, which the tests call without the program.

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim/run/job.h"

namespace rlvsim::app {

// rlvsim run [CONFIG] [-o OUT.h5] [overrides]: one job (sim/run/job.h).
struct RunCommandOptions {
  std::string config;  ///< empty: the embedded default job
  JobOptions job;      ///< output path; the overrides are filled from the strings below
  std::string integrator, output_signals, dynamics, steering;
  std::optional<double> rtol, step, rate;
};
CLI::App* add_run_command(CLI::App& app, RunCommandOptions& options);
int run_run_command(RunCommandOptions options);

// rlvsim check CONFIG: parses the config, builds the system (its data files
// read) and selects the output signals; 0 or 2.
CLI::App* add_check_command(CLI::App& app, std::string& config_path);
int run_check_command(const std::string& config_path);

// rlvsim export RUN.h5 --csv FILE: /trajectory as CSV (io/csv_export.h); 0, 1,
// or 2 if RUN.h5 is missing or FILE is empty or RUN.h5 itself.
struct ExportCommandOptions {
  std::string input, csv;
};
CLI::App* add_export_command(CLI::App& app, ExportCommandOptions& options);
int run_export_command(const ExportCommandOptions& options);

// rlvsim report RUN.h5 [--markdown FILE] [--json FILE]: a run's report
// (io/run_report.h) or a campaign's (io/campaign_report.h), on screen and in
// both files (app/report_files.h); 0, 2 if the input is missing or an output
// would overwrite it, 1 if reading it or writing a file fails.
struct ReportCommandOptions {
  std::string input;
  std::optional<std::string> markdown, json;  ///< unset: beside the input
};
CLI::App* add_report_command(CLI::App& app, ReportCommandOptions& options);
int run_report_command(const ReportCommandOptions& options);

// rlvsim plot RUN.h5 [-d DIR] [--run nominal|K]: the embedded plotting
// scripts; a campaign file's figures, or one kept run of it as a run.
struct PlotCommandOptions {
  std::string input, dir = "plots", kept_run;
};
CLI::App* add_plot_command(CLI::App& app, PlotCommandOptions& options);
int run_plot_command(const PlotCommandOptions& options);
/// Writes an embedded plotting script to a temporary file and runs it with
/// Debian's python3 (python3-matplotlib, python3-h5py) on args; 0 or 1.
int run_plot_script(const char* script_text, const std::vector<std::string>& args);

// rlvsim compare RUN.h5 REFERENCE.h5 [--markdown FILE] [--json FILE] [--plot DIR]:
// deviations of RUN from REFERENCE (sim/reference/trajectory_comparison.h);
// 0, 1 if a file cannot be written, 2 if the inputs are missing or cannot be
// compared, or an output would overwrite one of them (app/output_paths.h).
struct CompareCommandOptions {
  std::string run, reference;
  std::optional<std::string> markdown, json;  ///< unset: beside RUN
  std::string plot_dir;
};
CLI::App* add_compare_command(CLI::App& app, CompareCommandOptions& options);
int run_compare_command(const CompareCommandOptions& options);

}  // namespace rlvsim::app
