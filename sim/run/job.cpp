#include "sim/run/job.h"

#include "sim/run/signal_selection.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "io/config_reader.h"
#include "io/hdf5_writer.h"
#include "rlvsim/version.h"
#include "rlvsim/default_config.h"
#include "sim/config/gnc_config.h"
#include "sim/config/mission_config.h"
#include "sim/daveml/daveml_vehicle_config.h"
#include "sim/daveml/daveml_vehicle_system.h"
#include "sim/mission/mission_system.h"
#include "sim/mission/point_mass_mission.h"
#include "sim/run/signal_selection.h"
#include "sim/generic/six_dof_system.h"
#include "sim/run/trajectory_recorder.h"

namespace rlvsim {

namespace {

/// Progress line on a terminal: simulated time and phase, at most 10 times a second.
class ProgressSink : public OutputSink {
 public:
  ProgressSink(OutputSink& inner, const OdeSystem& system, double t_final, bool enabled,
               const std::atomic<int>* interrupt_signal)
      : inner_(inner), system_(system), t_final_(t_final), enabled_(enabled), interrupt_signal_(interrupt_signal) {}
  void on_output(double t, std::span<const double> y) override {
    inner_.on_output(t, y);
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    std::fprintf(stderr, "\r  t = %9.3f s / %.3f s  phase %-12s", t, t_final_, system_.phase_name().c_str());
    std::fflush(stderr);
    printed_ = true;
  }
  void on_event(const std::string& name, double t, std::span<const double> y) override {
    inner_.on_event(name, t, y);
  }
  bool stop_requested() const override {
    return interrupt_signal_ != nullptr && interrupt_signal_->load(std::memory_order_relaxed) != 0;
  }
  ~ProgressSink() override {
    if (printed_) std::fprintf(stderr, "\r%60s\r", "");
  }

 private:
  OutputSink& inner_;
  const OdeSystem& system_;
  double t_final_;
  bool enabled_;
  const std::atomic<int>* interrupt_signal_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point last_{};
};

void write_stats(TrajectoryWriter& w, const SolverStats& s) {
  w.set_root_attribute("solver_steps", s.steps);
  w.set_root_attribute("solver_rhs_evaluations", s.rhs_evaluations);
  w.set_root_attribute("solver_jacobian_evaluations", s.jacobian_evaluations);
  w.set_root_attribute("solver_error_test_failures", s.error_test_failures);
  w.set_root_attribute("solver_nonlinear_iterations", s.nonlinear_iterations);
  w.set_root_attribute("solver_nonlinear_convergence_failures", s.nonlinear_convergence_failures);
  w.set_root_attribute("solver_restarts", s.restarts);
}

/// Throws std::runtime_error if the output folder has less free space than the
/// largest file the run can write: every grid row, plus a margin for events
/// and metadata. Checked before the run, so a full disk does not cost a run.
void check_free_space(const std::string& output_path, const SimConfig& config,
                      const std::vector<SignalSpec>& signals) {
  std::filesystem::path folder = std::filesystem::absolute(output_path).parent_path();
  std::error_code error;
  const std::filesystem::space_info space = std::filesystem::space(folder, error);
  if (error) return;  // the writer reports a folder it cannot use
  double row_bytes = 0.0;
  for (const SignalSpec& s : signals) row_bytes += 8.0 * static_cast<double>(s.columns);
  const double rows = std::ceil(config.stop.time_s / config.solver.output_interval) + 1.0;
  constexpr double kMarginBytes = 4.0 * 1024 * 1024;  // events, chunk index, attributes
  const double needed = rows * row_bytes + kMarginBytes;
  if (static_cast<double>(space.available) < needed) {
    throw std::runtime_error(fmt::format(
        "cannot write '{}': the run can write up to {:.1f} MB ({:.0f} rows up to /stop/time_s) and "
        "folder '{}' has {:.1f} MB free",
        output_path, needed / 1e6, rows, folder.string(), static_cast<double>(space.available) / 1e6));
  }
}

}  // namespace

bool is_daveml_vehicle_config(const nlohmann::json& config) {
  return config.is_object() && config.contains("daveml_vehicle");
}

std::unique_ptr<RecordableSystem> make_system(const SimConfig& config) {
  try {
    if (config.mission && config.dynamics == Dynamics::kPointMass) return std::make_unique<PointMassMissionSystem>(config);
    if (config.mission) return std::make_unique<MissionSystem>(config);
    return std::make_unique<SixDofSystem>(config);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    // A model's own check at construction (a bad table, say): a config error of the system's section.
    throw ConfigError(config.mission ? "/mission" : "/vehicle", e.what());
  }
}

void override_ascent_steering(SimConfig& config, const std::string& file) {
  if (!config.mission) throw ConfigError("--steering", "a steering override needs a mission config (/mission)");
  nlohmann::json j;
  try {
    j = read_json_file(file);
  } catch (const ConfigError& e) {
    throw ConfigError("--steering", e.message() + " (" + file + ")");
  }
  auto mission = std::make_shared<MissionConfig>(*config.mission);
  const std::string dir = std::filesystem::absolute(std::filesystem::path(file)).parent_path().string();
  try {
    mission->gnc.ascent_guidance = parse_ascent_guidance(ConfigNode(j, ""), dir);
  } catch (const ConfigError& e) {
    throw ConfigError("--steering (" + file + ")" + e.path(), e.message());
  }
  config.mission = mission;
}

nlohmann::json apply_overrides(nlohmann::json j, const JobOverrides& o) {
  if (!j.is_object()) return j;
  auto& solver = j["solver"];
  if (!solver.is_object()) solver = nlohmann::json::object();
  if (o.dynamics) j["dynamics"] = *o.dynamics;
  if (o.integrator) solver["integrator"] = *o.integrator;
  if (o.rtol) solver["rtol"] = *o.rtol;
  if (o.fixed_step_s) solver["fixed_step_s"] = *o.fixed_step_s;
  if (o.output_rate_hz) {
    if (!(*o.output_rate_hz > 0.0)) {
      throw ConfigError("--output-rate", "expected a positive rate in Hz, got " + std::to_string(*o.output_rate_hz));
    }
    auto& output = j["output"];
    if (!output.is_object()) output = nlohmann::json::object();
    output["interval_s"] = 1.0 / *o.output_rate_hz;
  }
  if (o.output_signals) {
    auto& output = j["output"];
    if (!output.is_object()) output = nlohmann::json::object();
    const std::string& v = *o.output_signals;
    if (v == "all" || v == "kinematic") {
      output["signals"] = v;
    } else {
      nlohmann::json names = nlohmann::json::array();
      std::size_t start = 0;
      while (start <= v.size()) {
        const std::size_t comma = std::min(v.find(',', start), v.size());
        names.push_back(v.substr(start, comma - start));
        start = comma + 1;
      }
      output["signals"] = names;
    }
  }
  return j;
}

namespace {

/// What a job runs: the config as run, its system and the signals it writes.
struct PreparedJob {
  SimConfig config;
  std::unique_ptr<RecordableSystem> system;
  SignalSelection selection;
};

/// A job that ends before its run: the message to the log, the exit code and status.
JobResult ended_early(std::ostream& log, const std::string& message, int exit_code, const std::string& reason) {
  log << message << '\n';
  JobResult result;
  result.exit_code = exit_code;
  result.status = "failed: " + reason;
  return result;
}

/// Overrides applied, config parsed, system built (data files read), signals
/// selected; nullopt after a config error (exit code 2 in `result`).
std::optional<PreparedJob> prepare_job(const nlohmann::json& config_in, const std::string& base_directory,
                                       const JobOptions& options, std::ostream& log, JobResult& result) {
  PreparedJob job;
  try {
    if (is_daveml_vehicle_config(config_in)) {
      // A vehicle assembled from DAVE-ML models (sim/daveml): the run options
      // live in its "sim" section, so the overrides apply there.
      nlohmann::json as_run = config_in;
      if (as_run.contains("sim")) as_run["sim"] = apply_overrides(as_run["sim"], options.overrides);
      const DavemlVehicleConfig vehicle = parse_daveml_vehicle(as_run, base_directory);
      job.config = vehicle.sim;
      job.config.source = as_run;
      if (options.overrides.ascent_steering_file) override_ascent_steering(job.config, *options.overrides.ascent_steering_file);
      job.system = std::make_unique<DavemlVehicleSystem>(vehicle);  // loads the models
    } else {
      const nlohmann::json as_run = apply_overrides(config_in, options.overrides);
      job.config = parse_config(as_run, base_directory);
      if (options.overrides.ascent_steering_file) override_ascent_steering(job.config, *options.overrides.ascent_steering_file);
      job.system = make_system(job.config);  // reads data files
    }
    job.selection = select_signals(*job.system, job.config.output_signals);
  } catch (const ConfigError& e) {
    result = ended_early(log, e.what(), 2, e.what());
    return std::nullopt;
  } catch (const std::exception& e) {
    const std::string what = e.what();
    result = ended_early(log, (what.rfind("config error: ", 0) == 0 ? "" : "config error: ") + what, 2, what);
    return std::nullopt;
  }
  return job;
}

/// The output file created, with the attributes known before the run, and
/// flushed; null after an output error (exit code 1 in `result`, the file removed).
std::unique_ptr<TrajectoryWriter> open_output(const PreparedJob& job, const JobOptions& options, std::ostream& log,
                                              JobResult& result) {
  std::unique_ptr<TrajectoryWriter> writer;
  try {
    check_free_space(options.output_path, job.config, job.selection.specs);
    writer = std::make_unique<TrajectoryWriter>(options.output_path, job.selection.specs);
    writer->set_root_attribute("config", job.config.source.dump(2));
    writer->set_root_attribute("rlvsim_version", std::string(kGitDescribe));
    writer->set_root_attribute("integrator", to_string(job.config.solver.kind));
    writer->set_root_attribute("dynamics", job.config.dynamics == Dynamics::kPointMass ? "point_mass" : "six_dof");
    if (options.overrides.ascent_steering_file) {
      writer->set_root_attribute("ascent_steering_override", *options.overrides.ascent_steering_file);
    }
    writer->set_root_attribute("status", "incomplete");
    writer->flush();
    return writer;
  } catch (const std::exception& e) {
    result = ended_early(log, std::string("output error: ") + e.what(), 1, e.what());
  }
  if (writer) {
    try {
      writer->close();
    } catch (const std::exception&) {
      // already reported: the file cannot be written
    }
    std::error_code ignored;
    if (std::filesystem::is_regular_file(options.output_path, ignored)) {
      std::filesystem::remove(options.output_path, ignored);  // nothing in it but the layout
    }
  }
  return nullptr;
}

/// Integrates to /stop/time_s into the recorder; true when an output write failed.
bool integrate(const PreparedJob& job, TrajectoryRecorder& recorder, const JobOptions& options, RunResult& run) {
  ProgressSink sink(recorder, *job.system, job.config.stop.time_s, options.show_progress, options.interrupt_signal);
  std::vector<double> y = job.system->initial_state();
  try {
    auto integrator = make_integrator(job.config.solver);
    run = integrator->integrate(*job.system, 0.0, y, job.config.stop.time_s, sink);
    recorder.finish();  // the rows still queued for the output thread
  } catch (const OutputError& e) {
    recorder.finish();  // nothing more is written after a failure: joins the output thread
    run.success = false;
    run.message = fmt::format("output error at t = {} s: {}", recorder.last_time(), e.what());
    return true;
  } catch (const std::exception& e) {
    run.success = false;
    run.message = std::string("t = ") + std::to_string(recorder.last_time()) + " s: " + e.what();
    try {
      recorder.finish();  // the rows up to the failure
    } catch (const OutputError& output) {
      run.message += "; output error: " + std::string(output.what());
      return true;
    }
  }
  return false;
}

/// Status and exit code from the run, written with the solver statistics; the file closed.
void close_output(TrajectoryWriter& writer, const JobOptions& options, bool output_failed, std::ostream& log,
                  JobResult& result) {
  const int signal = options.interrupt_signal != nullptr ? options.interrupt_signal->load() : 0;
  if (result.run.interrupted) {
    result.status = "interrupted";
    result.exit_code = 128 + (signal != 0 ? signal : 2);
  } else {
    result.status = result.run.success ? "complete" : "failed: " + result.run.message;
    result.exit_code = result.run.success ? 0 : 1;
  }
  try {
    write_stats(writer, result.run.stats);
    writer.set_root_attribute("wall_time_s", result.wall_time_s);
    writer.set_root_attribute("status", result.status);
    if (result.run.interrupted) writer.set_root_attribute("interrupted_at_s", result.run.t_end);
    writer.close();
  } catch (const std::exception& e) {
    if (!output_failed) log << "output error: " << e.what() << '\n';
    result.exit_code = 1;
  }
}

/// What the log says about a run that did not complete: why, and what the file holds.
void log_unfinished(std::ostream& log, const JobOptions& options, const TrajectoryWriter& writer, bool output_failed,
                    const RunResult& run) {
  if (output_failed) {
    log << "run stopped: " << run.message << '\n'
        << "the file " << options.output_path << " keeps the rows of its last flush (up to "
        << writer.rows_written() << " rows)\n";
  } else if (run.interrupted) {
    log << "run interrupted: " << run.message << '\n'
        << "output complete up to t = " << fmt::format("{:.3f}", run.t_end) << " s (" << writer.rows_written()
        << " rows) in " << options.output_path << ", marked interrupted\n";
  } else {
    log << "run failed: " << run.message << '\n'
        << "partial output (" << writer.rows_written() << " rows) in " << options.output_path
        << ", marked failed\n";
  }
}

}  // namespace

JobResult run_job(const nlohmann::json& config_in, const std::string& base_directory,
                  const JobOptions& options, std::ostream& log) {
  JobResult result;
  const auto wall_start = std::chrono::steady_clock::now();
  const std::optional<PreparedJob> job = prepare_job(config_in, base_directory, options, log, result);
  if (!job) return result;
  const std::unique_ptr<TrajectoryWriter> writer = open_output(*job, options, log, result);
  if (!writer) return result;
  std::unique_ptr<TrajectoryRecorder> recorder;
  try {
    recorder = std::make_unique<TrajectoryRecorder>(*job->system, *writer, job->selection, 1.0, options.output_thread);
  } catch (const std::exception& e) {
    return ended_early(log, std::string("output error: ") + e.what(), 1, e.what());
  }
  const bool output_failed = integrate(*job, *recorder, options, result.run);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  close_output(*writer, options, output_failed, log, result);
  if (output_failed || result.run.interrupted || !result.run.success) {
    log_unfinished(log, options, *writer, output_failed, result.run);
    return result;
  }
  result.summary = fmt::format(
      "{}: {} to t = {:.3f} s with {} ({} steps, {} RHS evaluations, {} events) in {:.3f} s wall\noutput: {}\n",
      job->config.name, result.run.stopped_by_event ? "stopped by event" : "complete", result.run.t_end,
      to_string(job->config.solver.kind), result.run.stats.steps, result.run.stats.rhs_evaluations,
      recorder->events_recorded(), result.wall_time_s, options.output_path);
  return result;
}

JobResult run_job_file(const std::string& config_path, const JobOptions& options, std::ostream& log) {
  nlohmann::json j;
  try {
    j = read_json_file(config_path);
  } catch (const std::exception& e) {
    return ended_early(log, e.what(), 2, e.what());
  }
  const std::string dir =
      std::filesystem::absolute(std::filesystem::path(config_path)).parent_path().string();
  return run_job(j, dir, options, log);
}

nlohmann::json default_job_config() { return nlohmann::json::parse(kDefaultConfigJson); }

std::string default_job_data_directory() {
  const char* env = std::getenv("RLVSIM_DATA_DIR");
  return (env != nullptr && *env != '\0') ? std::string(env) : std::string(kDefaultDataDir);
}

}  // namespace rlvsim
