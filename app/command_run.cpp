#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/output_paths.h"
#include "io/config_reader.h"
#include "rlvsim/default_config.h"

namespace rlvsim::app {

CLI::App* add_run_command(CLI::App& app, RunCommandOptions& o) {
  auto* run = app.add_subcommand("run", "run a job (no CONFIG: the default job, " +
                                            std::string(kDefaultConfigName) + ")");
  run->add_option("config", o.config, "JSON config file");
  run->add_option("-o,--output", o.job.output_path, "HDF5 output file")->capture_default_str();
  run->add_option("--integrator", o.integrator, "override /solver/integrator")
      ->check(CLI::IsMember({"bdf", "adams", "rk4", "euler"}));
  run->add_option("--rtol", o.rtol, "override /solver/rtol (CVODE relative tolerance)");
  run->add_option("--step", o.step, "override /solver/fixed_step_s (RK4, Euler) [s]");
  run->add_option("--output-rate", o.rate, "override the output rate [Hz] (/output/interval_s = 1/rate)");
  run->add_option("--output-signals", o.output_signals,
                  "override /output/signals: all, kinematic (state, air data, deflections: cheap at high rates) "
                  "or comma-separated signal names");
  run->add_option("--dynamics", o.dynamics, "override /dynamics: six_dof or point_mass (3-DOF, trimmed)")
      ->check(CLI::IsMember({"six_dof", "point_mass"}));
  run->add_option("--steering", o.steering, "ascent_guidance JSON (e.g. from rlvsim optimize) replacing the mission's");
  return run;
}

namespace {

/// The integrator the run will use: --integrator, else /solver/integrator of the config (its section file
/// read if it names one), else CVODE BDF; "" if the config cannot be read (the run then says why).
std::string effective_integrator(const RunCommandOptions& o) {
  if (!o.integrator.empty()) return o.integrator;
  try {
    const nlohmann::json j = o.config.empty() ? default_job_config() : read_json_file(o.config);
    if (!j.is_object() || !j.contains("solver")) return "bdf";
    nlohmann::json solver = j["solver"];
    if (solver.is_string()) {
      const std::string base = o.config.empty() ? default_job_data_directory()
                                                : std::filesystem::absolute(o.config).parent_path().string();
      solver = read_json_file((std::filesystem::path(base) / solver.get<std::string>()).string());
    }
    if (!solver.is_object() || !solver.contains("integrator")) return "bdf";
    return solver["integrator"].is_string() ? solver["integrator"].get<std::string>() : "";
  } catch (const std::exception&) {
    return "";
  }
}

/// The checks before anything runs or is written (app/output_paths.h): true if the command is refused.
bool refuse_run_arguments(const RunCommandOptions& o) {
  if (refuse_empty_output("run", "-o/--output", o.job.output_path)) return true;
  if (o.step) {
    const std::string integrator = effective_integrator(o);
    if (integrator == "bdf" || integrator == "adams") {
      std::cerr << "run error: --step applies to rk4 and euler only (the integrator is " << integrator
                << ", which chooses its own steps)\n";
      return true;
    }
  }
  const auto inputs = o.config.empty() ? config_json_inputs(default_job_config(), default_job_data_directory())
                                       : config_inputs(o.config);
  auto all = inputs;
  if (!o.steering.empty()) all.push_back({o.steering, "the --steering file"});
  return refuse_output_over_input("run", o.job.output_path, all);
}

}  // namespace

int run_run_command(RunCommandOptions o) {
  if (refuse_run_arguments(o)) return 2;
  JobOptions& options = o.job;
  if (!o.integrator.empty()) options.overrides.integrator = o.integrator;
  if (!o.dynamics.empty()) options.overrides.dynamics = o.dynamics;
  if (!o.steering.empty()) options.overrides.ascent_steering_file = o.steering;
  options.overrides.rtol = o.rtol;
  options.overrides.fixed_step_s = o.step;
  options.overrides.output_rate_hz = o.rate;
  if (!o.output_signals.empty()) options.overrides.output_signals = o.output_signals;
  options.show_progress = isatty(STDOUT_FILENO) != 0;
  options.interrupt_signal = &install_interrupt_handlers();
  JobResult r;
  if (o.config.empty()) {
    std::cout << "default job: " << kDefaultConfigName << '\n';
    r = run_job(default_job_config(), default_job_data_directory(), options, std::cerr);
  } else {
    r = run_job_file(o.config, options, std::cerr);
  }
  std::cout << r.summary;
  return r.exit_code;
}

}  // namespace rlvsim::app
