#include <unistd.h>

#include <iostream>

#include "app/commands.h"
#include "app/interrupt.h"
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

int run_run_command(RunCommandOptions o) {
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
