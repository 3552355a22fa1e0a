#pragma once
// A Monte Carlo dispersion campaign: N runs of one mission config, each with
// the inputs of its dispersion sample (sim/dispersion.h), on a pool of
// threads, and its HDF5 table of one row per run.
//
// Each run parses its own config, builds its own system (make_system) and
// integrator (make_integrator), and keeps no trajectory: a sink records only
// the extrema of the run on the config's output grid and at its events
// (CampaignExtremaSink). Runs share nothing mutable; each row is stored by its
// run index, so the rows do not depend on the number of threads or on which
// thread ran what, and run k alone (run_campaign_case) gives row k again.
// A run that fails (bad dispersed config, solver failure, NaN) is a row with
// status "failed" and its error; the campaign goes on.
//
// Outputs (NaN when the run does not reach them; campaign_output_specs()):
// touch-down time, latitude, longitude, downrange, crossrange (event
// "touchdown"); apogee altitude and time (event "apogee"; the highest grid row
// if there is none); max dynamic pressure; max |q alpha| in ascent (before
// apogee) and in descent; max heat flux; booster impact time, latitude,
// longitude, downrange (event "booster_impact"); end time; solver steps and
// RHS evaluations. Maxima are over the output grid and the event rows (as in
// `rlvsim report`, io/run_report.h), so they depend on /output/interval_s.
//
// Campaign HDF5 (write_campaign_file), written by one process:
//   /  attributes: rlvsim_file_format "rlvsim campaign v1", campaign (the
//      dispersion section, JSON), config (the nominal config, JSON), base_seed
//      (uint64), runs, rlvsim_version, integrator, dynamics, solver (the
//      /solver section as given, JSON), threads, wall_time_s
//   /runs/index  int64 (N)     /runs/seed  uint64 (N), the run seed (dispersion.h)
//   /runs/inputs float64 (N, P): each run's sample of every parameter (the
//                factor for "scale", the offset for "offset", the value for
//                "set"); attributes paths, modes, distributions (P strings)
//   /runs/status  strings (N): "complete", "failed" or "not run" (interrupted campaign)
//   /runs/error   strings (N): the error of a failed run, else ""
//   /runs/<output> float64 (N), attribute "units"; /runs/wall_time_s float64 (N)
//
// Limits: threads only (MPI, --resume and wind perturbation profiles are not
// done yet); no per-run trajectories are kept.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/dispersion.h"

namespace rlvsim {

/// A campaign: the nominal mission config, its folder and the dispersion spec.
struct Campaign {
  nlohmann::json config;       ///< nominal config (a "dispersion" section in it is ignored)
  std::string base_directory;  ///< folder of the config: relative data files resolve from here
  DispersionSpec spec;
};

/// Checks the dispersion paths against the config (ConfigError naming
/// /dispersion/parameters/<i>/path) and removes a "dispersion" section from the config.
Campaign make_campaign(nlohmann::json config, std::string base_directory, DispersionSpec spec);

struct CampaignOutputSpec {
  std::string name;   ///< dataset name under /runs
  std::string units;
  std::string description;
};
/// The outputs of a row, in order.
const std::vector<CampaignOutputSpec>& campaign_output_specs();

struct CampaignRow {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::vector<double> inputs;   ///< the sample of every parameter
  std::string status = "not run";  ///< "complete", "failed" or "not run"
  std::string error;            ///< for "failed"
  std::vector<double> outputs;  ///< campaign_output_specs() order; NaN where not reached
  double wall_time_s = 0.0;     ///< [s] not reproducible, left out of comparisons
};

/// Runs case `index` of the campaign (its inputs from (base seed, index) alone).
/// Never throws for a failing run: the row says why.
CampaignRow run_campaign_case(const Campaign& campaign, std::size_t index,
                              const std::atomic<int>* interrupt_signal = nullptr);

struct CampaignProgress {
  std::size_t done = 0, failed = 0, total = 0;
  double elapsed_s = 0.0;  ///< [s] wall time since the start
};

struct CampaignOptions {
  long runs = 0;     ///< 0: the spec's runs
  int threads = 0;   ///< 0: std::thread::hardware_concurrency()
  /// Called after each run (from the worker thread that finished it, one call at a time).
  std::function<void(const CampaignProgress&)> progress;
  /// Non-zero: no new runs are started, running ones stop between two steps.
  const std::atomic<int>* interrupt_signal = nullptr;
};

struct CampaignResult {
  std::vector<CampaignRow> rows;  ///< by run index
  std::size_t failed = 0;
  int threads = 1;
  double wall_time_s = 0.0;
  bool interrupted = false;
};

/// Runs every case on a pool of threads.
CampaignResult run_campaign(const Campaign& campaign, const CampaignOptions& options);

/// Writes the campaign HDF5 file (see the file comment). Throws std::runtime_error naming the file.
void write_campaign_file(const std::string& path, const Campaign& campaign, const CampaignResult& result);

}  // namespace rlvsim
