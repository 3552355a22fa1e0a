#pragma once
// A job: one run from a config to an HDF5 file. This is the layer the
// command-line program calls; a test can do everything the CLI does through it.
//
// Order: apply command-line overrides to the JSON -> validate (ConfigError:
// exit code 2, nothing written) -> build the models (data files read) ->
// create the output file (fails before the run spends its time) -> integrate
// -> write root attributes: config (JSON text exactly as run), rlvsim_version,
// solver statistics, status "complete", "failed: <reason>" or "interrupted".
//
// Interruption: when options.interrupt_signal points at a non-zero signal
// number (set by a SIGINT/SIGTERM handler; see app/main.cpp), the integrator
// stops between two steps, the file gets a final row at that time and status
// "interrupted", and the exit code is 128 + the signal (130 for Ctrl-C). The
// right-hand side never sees the flag.
//
// Output failures: the file is created and flushed before the run, and the
// folder's free space is checked against the largest size the run can write,
// so a read-only folder, a missing folder or a full disk is reported before
// any step. A write that fails during the run (the disk filled up) stops the
// run at once with "output error: ...", exit code 1; the file keeps every row
// of its last flush.

#include <atomic>
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/core/recordable_system.h"
#include "sim/config/sim_config.h"
#include "solvers/integrator.h"

namespace rlvsim {

/// Command-line overrides for studies (each replaces the config value).
struct JobOverrides {
  std::optional<std::string> dynamics;    ///< six_dof, point_mass
  /// An ascent_guidance JSON file (e.g. written by `rlvsim optimize`) that
  /// replaces /mission/gnc/ascent_guidance; recorded as the root attribute
  /// "ascent_steering_override".
  std::optional<std::string> ascent_steering_file;
  std::optional<std::string> integrator;  ///< bdf, adams, rk4, euler
  std::optional<double> rtol;
  std::optional<double> fixed_step_s;
  std::optional<double> output_rate_hz;
  /// /output/signals: "all", "kinematic" or comma-separated signal names.
  std::optional<std::string> output_signals;
};

struct JobOptions {
  std::string output_path = "rlvsim_out.h5";
  JobOverrides overrides;
  bool show_progress = false;  ///< progress line on stderr (set when stdout is a terminal)
  /// Signal number that asks the run to stop (0 = go on); polled between steps.
  const std::atomic<int>* interrupt_signal = nullptr;
  /// Evaluate and write the output rows on a second thread when the system
  /// allows it (sim/run/trajectory_recorder.h); false: on the integrating thread.
  bool output_thread = true;
};

struct JobResult {
  int exit_code = 0;  ///< 0 complete, 1 run or output failed, 2 config error, 128 + signal interrupted
  std::string status;  ///< "complete", "failed: ..." or "interrupted"
  RunResult run;
  double wall_time_s = 0.0;
  std::string summary;  ///< on success: what ran, how far, at what cost, and where the output is
};

/// Whether a config describes a vehicle assembled from DAVE-ML models (a
/// top-level "daveml_vehicle" section beside its "sim" section; sim/daveml):
/// run_job flies such a config with DavemlVehicleSystem.
bool is_daveml_vehicle_config(const nlohmann::json& config);

/// The system a config describes: the WBRV mission when it has a "mission"
/// section (6-DOF, or point mass with "dynamics": "point_mass"), otherwise a rigid vehicle with simple aerodynamics (NESC cases).
/// Reads the data files (errors name the file and line).
std::unique_ptr<RecordableSystem> make_system(const SimConfig& config);

/// Replaces the mission's ascent guidance by the ascent_guidance section in
/// a JSON file (its steering_file relative to that file). ConfigError naming
/// the file if it cannot be read or parsed, or if the config has no mission.
void override_ascent_steering(SimConfig& config, const std::string& ascent_guidance_file);

/// Applies the overrides to a JSON config (the result is the config as run).
nlohmann::json apply_overrides(nlohmann::json config, const JobOverrides& overrides);

/// Runs a job from JSON (base_directory resolves relative data paths).
/// Error messages go to `log`; the success summary is returned in JobResult::summary.
JobResult run_job(const nlohmann::json& config, const std::string& base_directory,
                  const JobOptions& options, std::ostream& log);

/// Runs a job from a config file.
JobResult run_job_file(const std::string& config_path, const JobOptions& options, std::ostream& log);

/// The embedded default job's config: the WBRV mission with the typical wind
/// (config/wbrv/mission.json).
nlohmann::json default_job_config();
/// Folder its data files are read from: $RLVSIM_DATA_DIR if set, else the
/// source tree's config/wbrv.
std::string default_job_data_directory();

}  // namespace rlvsim
