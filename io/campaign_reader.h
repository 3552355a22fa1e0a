#pragma once
// Reads a Monte Carlo campaign file (root attribute rlvsim_file_format =
// "rlvsim campaign v1"; layout in sim/campaign/campaign_file.h): its root attributes,
// the per-run datasets under /runs and the names of the kept trajectories
// under /trajectories. Used by `rlvsim report` (io/campaign_report.h) and by
// --resume (sim/campaign/campaign_file.h). The HDF5 handle stays in the source
// file, so includers do not see HDF5.
//
// Errors: a missing file, a file that is not HDF5 or not a campaign file
// throws std::runtime_error naming the path; a missing dataset or attribute
// names it. HDF5's own error printing is silenced (io/hdf5_handles.h).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rlvsim {

/// Value of the root attribute rlvsim_file_format of a campaign file.
inline constexpr const char* kCampaignFormatValue = "rlvsim campaign v1";

/// True when path is an HDF5 file whose rlvsim_file_format is kCampaignFormatValue (never throws).
bool is_campaign_file(const std::string& path);

class CampaignReader {
 public:
  /// Opens path read-only; throws std::runtime_error if it is not a campaign file.
  explicit CampaignReader(const std::string& path);
  CampaignReader(CampaignReader&&) noexcept;
  CampaignReader& operator=(CampaignReader&&) noexcept;
  ~CampaignReader();

  std::size_t runs() const { return runs_; }
  /// A string root attribute, or nullopt.
  std::optional<std::string> attribute_string(const std::string& key) const;
  /// A numeric root attribute as a double, or nullopt.
  std::optional<double> attribute_double(const std::string& key) const;
  /// An unsigned 64-bit root attribute (base_seed) exactly, or nullopt.
  std::optional<std::uint64_t> attribute_uint64(const std::string& key) const;
  /// Dataset names under /runs, in creation order.
  std::vector<std::string> run_datasets() const;
  /// /runs/<name> as doubles (N values; N x columns for /runs/inputs).
  std::vector<double> doubles(const std::string& name) const;
  /// /runs/<name> as strings (status, error).
  std::vector<std::string> strings(const std::string& name) const;
  /// A string attribute of /runs/<name> ("units", "description"), "" if absent.
  std::string dataset_attribute(const std::string& name, const std::string& key) const;
  /// A string-array attribute of /runs/<name> (e.g. "paths" of /runs/inputs).
  std::vector<std::string> dataset_attribute_strings(const std::string& name, const std::string& key) const;
  /// Group names under /trajectories ("nominal", "17", ...), empty if none.
  std::vector<std::string> trajectories() const;

  const std::string& path() const { return path_; }

 private:
  friend void extract_kept_trajectory(const std::string&, const std::string&, const std::string&);
  struct File;  // the HDF5 file handle (io/campaign_h5.h)
  std::string path_;
  std::unique_ptr<File> file_;
  std::size_t runs_ = 0;
};

}  // namespace rlvsim
