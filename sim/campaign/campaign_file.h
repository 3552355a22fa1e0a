#pragma once
// The campaign HDF5 file of a Monte Carlo campaign (sim/campaign/campaign.h), written
// by one process, row by row as the runs finish, so that a campaign that is
// interrupted or killed can be resumed (--resume) without redoing its
// finished runs; and the trajectories kept with --keep.
//
// Layout (read by io/campaign_reader.h):
//   /  attributes: rlvsim_file_format "rlvsim campaign v1", campaign (the
//      dispersion section, JSON), config (the nominal config as run, JSON),
//      base_seed (uint64), runs (long), rlvsim_version, integrator, dynamics,
//      solver (the /solver section as given, JSON), limits (JSON list, see
//      io/campaign_report.h; "[]" when none), campaign_status ("running"
//      while runs go on, then "complete" or "interrupted"; a killed campaign
//      stays "running"), threads (per rank), ranks, wall_time_s (summed over
//      sessions), sessions (1 + the number of resumes), and
//      rlvsim_version_resumed when a resume ran another version.
//   /runs/index  int64 (N)     /runs/seed  uint64 (N), the run seed (dispersion.h)
//   /runs/inputs float64 (N, P): each run's sample of every parameter (the
//                factor for "scale", the offset for "offset", the value for
//                "set"); attributes paths, modes, distributions (P strings)
//   /runs/status  strings (N): "complete", "failed" or "not run"
//   /runs/error   strings (N): the error of a failed run (or "interrupted at
//                 t = ..." for a run stopped by Ctrl-C), else ""
//   /runs/<output> float64 (N), attributes "units", "description"
//                 (Campaign::outputs); /runs/wall_time_s float64 (N)
//   /trajectories/nominal, /trajectories/<index>: a kept run, as a group with
//      the layout of a trajectory file (io/hdf5_writer.h, TrajectoryWriter):
//      its attributes (rlvsim_file_format "rlvsim trajectory v1", config,
//      status, ...; plus campaign_index, -1 for the nominal, and seed),
//      trajectory/<signal>, events/name, events/time, events/state.
//      extract_kept_trajectory() copies one out into a file that
//      TrajectoryReader and `rlvsim plot` read.
//
// Incremental writing: create() writes every dataset at its full length N
// with every row "not run" (index, seed and inputs filled in: they depend on
// (base seed, index) alone), and flushes. write_row() overwrites row k of
// every dataset and flushes, so a killed process leaves a file
// readable up to its last finished run (the datasets are contiguous and never
// change size; see io/hdf5_writer.h for why the earliest HDF5 format is kept).
//
// Resume: open_for_resume() checks that the file's config, dispersion spec,
// base seed, number of runs and outputs are the campaign's, and throws
// CampaignMismatch saying which differs (the first differing JSON path of a
// config or spec) if not. Rows whose status is "not run" are then the ones to
// do; "complete" and "failed" rows are kept (a failure is deterministic).
//
// The HDF5 calls are io/campaign_file_writer.h's; this class turns a
// Campaign and its rows into that writer's plain data.
//
// Errors: HDF5 failures throw std::runtime_error naming the file and object.

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/campaign_file_writer.h"
#include "sim/campaign/campaign.h"

namespace rlvsim {

/// The campaign file does not belong to this campaign (resume refused).
class CampaignMismatch : public std::runtime_error {
 public:
  explicit CampaignMismatch(const std::string& what) : std::runtime_error(what) {}
};

class CampaignFile {
 public:
  /// Creates (truncates) path with every row "not run", and flushes it.
  static CampaignFile create(const std::string& path, const Campaign& campaign, std::size_t runs,
                             const nlohmann::json& limits = nlohmann::json::array());
  /// Opens an existing campaign file to go on with it (see the file comment).
  /// limits replace the file's when not null.
  static CampaignFile open_for_resume(const std::string& path, const Campaign& campaign, std::size_t runs,
                                      const nlohmann::json& limits = nullptr);

  /// Every row of the file (the "not run" ones with NaN outputs).
  std::vector<CampaignRow> read_rows() const;
  /// Row row.index of every dataset, then flushes.
  void write_row(const CampaignRow& row);
  /// True when /trajectories/<name> exists.
  bool has_trajectory(const std::string& name) const { return writer_.has_trajectory(name); }
  /// Writes a kept run under /trajectories/<name> (name: "nominal" or the index);
  /// its root attributes say the row's status and seed.
  void write_trajectory(const std::string& name, const RecordedTrajectory& trajectory, const CampaignRow& row);
  /// Session attributes, status; flushes.
  void end_session(const CampaignSessionEnd& end) { writer_.end_session(end); }
  /// Closes; throws on failure.
  void close() { writer_.close(); }

  const std::string& path() const { return writer_.path(); }

 private:
  explicit CampaignFile(CampaignFileWriter writer) : writer_(std::move(writer)) {}
  CampaignFileWriter writer_;
};

/// Writes a whole campaign result at once (create + every row + end_session "complete"
/// or "interrupted").
void write_campaign_file(const std::string& path, const Campaign& campaign, const CampaignResult& result,
                         const nlohmann::json& limits = nlohmann::json::array());

}  // namespace rlvsim
