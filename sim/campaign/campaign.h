#pragma once
// A Monte Carlo dispersion campaign: N runs of one mission config, each with
// the inputs of its dispersion sample (sim/campaign/dispersion.h), on a pool of
// threads, and its HDF5 table of one row per run.
//
// Each run parses its own config, builds its own system (make_system) and
// integrator (make_integrator), and keeps no trajectory: a sink records only
// the extrema of the run on the config's output grid and at its events
// (CampaignExtremaSink); the runs kept with --keep are flown again with a
// recorder beside it (run_campaign_case_recorded). Runs share nothing mutable; each row is stored by its
// run index, so the rows do not depend on the number of threads or on which
// thread ran what, and run k alone (run_campaign_case) gives row k again.
// A run that fails (bad dispersed config, solver failure, NaN) is a row with
// status "failed" and its error; the campaign goes on.
//
// Outputs (NaN when the run does not reach them; campaign_output_specs() and
// Campaign::outputs): touch-down time, latitude, longitude, downrange,
// crossrange (event "touchdown"); apogee altitude and time (event "apogee";
// the highest grid row if there is none); max dynamic pressure; max |q alpha|
// in ascent (before apogee) and in descent; max heat flux (whole flight, in
// ascent, in descent); booster impact time, latitude, longitude, downrange
// (event "booster_impact"); end time; solver steps and RHS evaluations. Then,
// per control surface of the nominal system (Campaign::surfaces):
// max_deflection_<surface>, the max |deflection| (6-DOF: the actuator's
// achieved "deflection_<surface>"; point mass: the trim deflection
// "trim_<surface>"), and saturation_time_<surface>, the time the actuator is
// not linear (position or rate limited, "saturated_<surface>" > 0.5), summed
// over the intervals between consecutive grid and event rows from the state
// at each interval's start (resolution: the output interval); NaN for a
// surface without a saturation signal (every point-mass surface, the 6-DOF
// speed brake, which is the rudders' flare). Maxima are over the output grid
// and the event rows (as in `rlvsim report`, io/run_report.h), so they depend
// on /output/interval_s.
//
// The campaign HDF5 file, written row by row as runs finish (so a killed
// campaign can be resumed), and the kept trajectories: sim/campaign/campaign_file.h.
// Several processes (MPI): sim/campaign/campaign_driver.h.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/recorded_trajectory.h"
#include "sim/campaign/dispersion.h"

namespace rlvsim {

/// A campaign: the nominal mission config, its folder and the dispersion spec.
struct CampaignOutputSpec {
  std::string name;   ///< dataset name under /runs
  std::string units;
  std::string description;
};

/// A control surface of the nominal system whose deflection a row records.
struct CampaignSurface {
  std::string name;               ///< e.g. "fin_1", "body_flap"
  std::string deflection_signal;  ///< "deflection_<name>" (6-DOF) or "trim_<name>" (point mass)
  std::string saturation_signal;  ///< "saturated_<name>", or "" if the system has none
};

struct Campaign {
  nlohmann::json config;       ///< nominal config (a "dispersion" section in it is ignored)
  std::string base_directory;  ///< folder of the config: relative data files resolve from here
  DispersionSpec spec;
  std::vector<CampaignSurface> surfaces;     ///< from the nominal system's signals
  std::vector<CampaignOutputSpec> outputs;   ///< campaign_output_specs(), then 2 per surface
};

/// Checks the dispersion paths against the config (ConfigError naming
/// /dispersion/parameters/<i>/path), removes a "dispersion" section from the
/// config, and finds the surfaces from the nominal system (none if the
/// nominal config does not build: every run then fails with its reason).
Campaign make_campaign(nlohmann::json config, std::string base_directory, DispersionSpec spec);

/// The fixed outputs of a row, in order (the first entries of Campaign::outputs).
const std::vector<CampaignOutputSpec>& campaign_output_specs();

/// What became of a run; its text in /runs/status is to_string's.
enum class CampaignRunStatus { kNotRun, kComplete, kFailed };

/// "not run", "complete" or "failed".
const char* to_string(CampaignRunStatus status);
/// The status a /runs/status text names; std::runtime_error naming `where` and the text otherwise.
CampaignRunStatus parse_campaign_run_status(const std::string& text, const std::string& where);

struct CampaignRow {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::vector<double> inputs;   ///< the sample of every parameter
  CampaignRunStatus status = CampaignRunStatus::kNotRun;
  std::string error;            ///< for kFailed (and "interrupted at t = ..." for a stopped kNotRun)
  std::vector<double> outputs;  ///< Campaign::outputs order; NaN where not reached
  double wall_time_s = 0.0;     ///< [s] not reproducible, left out of comparisons
};

/// Runs case `index` of the campaign (its inputs from (base seed, index) alone).
/// Never throws for a failing run: the row says why.
CampaignRow run_campaign_case(const Campaign& campaign, std::size_t index,
                              const std::atomic<int>* interrupt_signal = nullptr);

/// Runs case `index` (or the nominal, undispersed config with index = nullopt:
/// its row has index 0, seed 0, no inputs) keeping its trajectory too. The row
/// is the one run_campaign_case gives (the extrema sink sees the same calls).
CampaignRow run_campaign_case_recorded(const Campaign& campaign, std::optional<std::size_t> index,
                                       RecordedTrajectory& trajectory,
                                       const std::atomic<int>* interrupt_signal = nullptr);

struct CampaignProgress {
  std::size_t done = 0, failed = 0, total = 0;
  double elapsed_s = 0.0;  ///< [s] wall time since the start
};

struct CampaignOptions {
  long runs = 0;     ///< 0: the spec's runs
  int threads = 0;   ///< 0: std::thread::hardware_concurrency()
  /// The run indices to do (each < runs); empty: all of them. The others are
  /// "not run" rows of the result (e.g. a resumed campaign).
  std::vector<std::size_t> indices;
  /// If set, the runs come from here instead of `indices`: each worker thread
  /// calls it for its next run index (each < runs; it may block until one is
  /// there) and stops at nullopt. Through it sim/campaign/campaign_driver.h deals runs
  /// to the threads of several processes on demand. Progress totals are then
  /// 0 (not known in advance).
  std::function<std::optional<std::size_t>()> next_run;
  /// Called with each finished row (from its worker thread, one call at a
  /// time, before the progress call): the campaign file is written from here.
  std::function<void(const CampaignRow&)> on_row;
  /// Called after each run (from the worker thread that finished it, one call at a time).
  std::function<void(const CampaignProgress&)> progress;  ///< total = the indices to do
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

/// Runs every case (or options.indices) on a pool of threads.
CampaignResult run_campaign(const Campaign& campaign, const CampaignOptions& options);

/// A row as bytes (to send it between MPI ranks) and back, bit-exact.
std::vector<char> pack_campaign_row(const CampaignRow& row);
/// Throws std::runtime_error on a truncated or malformed buffer.
CampaignRow unpack_campaign_row(const char* data, std::size_t size);

/// Which runs `--keep N` keeps (besides the nominal): the N complete runs whose
/// touch-down point (downrange, crossrange) lies farthest from the campaign's
/// mean touch-down point in the Mahalanobis sense, d^2 = x^T C^-1 x with C the
/// sample covariance of the complete runs' touch-down points, i.e. the edge of
/// the landing footprint in every direction, whose flights bound the
/// deflection envelopes. Ties go to the lower index. With fewer than 3
/// complete runs that touched down, or a singular C, the first N complete runs
/// by index. Returns the indices in increasing order.
std::vector<std::size_t> choose_kept_runs(const Campaign& campaign, const std::vector<CampaignRow>& rows,
                                          std::size_t n);

}  // namespace rlvsim
