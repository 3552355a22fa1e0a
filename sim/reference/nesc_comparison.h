#pragma once
// Comparison of an rlvsim run with the NESC 6-DOF check-case reference data
// (NASA/TM-2015-218675; ../shared/validation/nesc). The reference is in US
// customary units (README there): rlvsim signals are converted to them with
// the exact factors, rows are matched by nearest time, angles are compared
// with wrap-around.

#include <map>
#include <string>
#include <vector>

namespace rlvsim {

/// One NESC reference file (one tool, one case): columns by name.
class NescReference {
 public:
  explicit NescReference(const std::string& csv_path);
  bool has(const std::string& column) const { return columns_.count(column) != 0; }
  /// Value of a column at the row nearest to t.
  double at(const std::string& column, double t) const;
  double last_time() const { return time_.empty() ? 0.0 : time_.back(); }
  const std::string& path() const { return path_; }

 private:
  std::size_t nearest_row(double t) const;
  std::string path_;
  std::vector<double> time_;
  std::map<std::string, std::vector<double>> columns_;
};

/// Difference of one signal against one reference.
struct NescSignalDiff {
  std::string column;           ///< NESC column name, e.g. altitudeMsl_ft
  double max_abs_diff = 0.0;    ///< over the common rows
  double max_abs_diff_time = 0.0;
  double final_abs_diff = 0.0;  ///< at the last common time
  bool angle = false;
};

/// The signals compared: NESC column, rlvsim dataset, column index, scale
/// from SI to US customary, whether it is an angle.
struct NescSignalMap {
  std::string column;
  std::string dataset;
  std::size_t index;
  double scale;
  bool angle;
};
const std::vector<NescSignalMap>& nesc_signal_map();

/// Compares the run in run_h5 with one reference file, at every reference
/// row up to the end of the run.
std::vector<NescSignalDiff> compare_with_nesc(const std::string& run_h5, const NescReference& reference);

}  // namespace rlvsim
