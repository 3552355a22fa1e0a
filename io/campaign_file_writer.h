#pragma once
// CampaignFileWriter: the HDF5 calls of a Monte Carlo campaign file, whose
// layout, incremental writing and resume rules sim/campaign/campaign_file.h
// states. This class knows datasets and attributes, not campaigns: the
// caller gives the layout as plain data (CampaignFileLayout) and rows as
// CampaignFileRow, and checks that a file it resumes is its campaign's.
//
// create() writes every dataset at its full length with every row "not run"
// and flushes; write_row() overwrites one row of every dataset and flushes
// (H5Fflush), so a killed process leaves a file readable up to its last row.
// The datasets are contiguous, allocated at creation, and never change size.
//
// Errors: HDF5 failures throw std::runtime_error naming the file and object
// ("campaign file 'PATH': cannot OPERATION (OBJECT): REASON").

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/recorded_trajectory.h"

namespace rlvsim {

/// One output dataset /runs/<name> with its "units" and "description" attributes.
struct CampaignFileColumn {
  std::string name;
  std::string units;
  std::string description;
};

/// Everything create() writes: root attributes and the rows known before any run.
struct CampaignFileLayout {
  std::string campaign_json;      ///< root attribute "campaign": the dispersion section
  std::string config_json;        ///< root attribute "config": the nominal config
  std::string integrator;         ///< e.g. "bdf", "unknown" if the config does not parse
  std::string dynamics;           ///< "six_dof", "point_mass" or "unknown"
  std::string solver_json;        ///< the /solver section as given, "{}" if none
  std::string limits_json;        ///< "[]" when none
  std::uint64_t base_seed = 0;
  std::size_t runs = 0;                      ///< N
  std::vector<std::uint64_t> seeds;          ///< N run seeds
  std::vector<double> inputs;                ///< N x P samples, row-major
  std::vector<std::string> parameter_paths;  ///< P; attributes of /runs/inputs
  std::vector<std::string> parameter_modes;
  std::vector<std::string> parameter_distributions;
  std::vector<CampaignFileColumn> outputs;   ///< in dataset order
};

/// One row of /runs as stored.
struct CampaignFileRow {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::vector<double> inputs;
  std::string status = "not run";  ///< "complete", "failed" or "not run"
  std::string error;
  std::vector<double> outputs;     ///< CampaignFileLayout::outputs order
  double wall_time_s = 0.0;        ///< [s]
};

/// Root attributes of a kept run under /trajectories/<name> besides the trajectory's own.
struct KeptRunAttributes {
  std::string status;             ///< "complete", "failed: <error>", ...
  long campaign_index = -1;       ///< -1 for the nominal
  std::uint64_t seed = 0;
};

/// Attributes set when a session ends.
struct CampaignSessionEnd {
  std::string status;  ///< "complete" or "interrupted"
  int threads = 1;     ///< per rank
  int ranks = 1;
  double wall_time_s = 0.0;  ///< [s] of this session (added to the file's)
};

class CampaignFileWriter {
 public:
  /// Creates (truncates) path with every row "not run", and flushes it.
  static CampaignFileWriter create(const std::string& path, const CampaignFileLayout& layout);
  /// Opens an existing campaign file read-write to go on with it: marks a
  /// resume by another rlvsim version (rlvsim_version_resumed), replaces the
  /// limits when given, sets campaign_status "running", and flushes.
  static CampaignFileWriter resume(const std::string& path, std::vector<CampaignFileColumn> outputs,
                                   std::size_t parameters, std::size_t runs,
                                   const std::optional<std::string>& limits_json);

  CampaignFileWriter(CampaignFileWriter&&) noexcept;
  CampaignFileWriter& operator=(CampaignFileWriter&&) noexcept;
  ~CampaignFileWriter();  ///< flushes and closes, never throws

  /// Every row of the file (the "not run" ones with NaN outputs).
  std::vector<CampaignFileRow> read_rows() const;
  /// Row row.index of every dataset, then H5Fflush; std::invalid_argument past the last row.
  void write_row(const CampaignFileRow& row);
  /// True when /trajectories/<name> exists.
  bool has_trajectory(const std::string& name) const;
  /// Writes a kept run under /trajectories/<name> through TrajectoryWriter into
  /// a temporary file beside the campaign (<path>.keep-<name>.tmp.h5), copied in
  /// and removed; flushed.
  void write_trajectory(const std::string& name, const RecordedTrajectory& trajectory,
                        const KeptRunAttributes& attributes);
  /// Session attributes, status; flushes.
  void end_session(const CampaignSessionEnd& end);
  /// Closes; throws on failure.
  void close();

  const std::string& path() const { return path_; }

 private:
  struct File;  // the HDF5 handle, kept out of this header
  CampaignFileWriter(std::string path, std::vector<CampaignFileColumn> outputs, std::size_t parameters,
                     std::size_t runs);
  void write_root_attributes(const CampaignFileLayout& layout);
  void write_run_datasets(const CampaignFileLayout& layout);
  void flush();

  std::string path_;
  std::vector<CampaignFileColumn> outputs_;
  std::size_t parameters_ = 0;
  std::size_t runs_ = 0;
  std::unique_ptr<File> file_;
};

/// Copies /trajectories/<name> of a campaign file into a new trajectory file
/// (the layout of io/hdf5_writer.h at its root) that TrajectoryReader opens.
/// Throws std::runtime_error naming the files if there is no such run.
void extract_kept_trajectory(const std::string& campaign_path, const std::string& name, const std::string& out_path);

}  // namespace rlvsim
