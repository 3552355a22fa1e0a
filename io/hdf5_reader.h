#pragma once
// Reads a trajectory file written by TrajectoryWriter (layout documented in
// io/hdf5_writer.h): signal names, units and shapes, the values of each signal,
// the events table and the root attributes.
//
// Opening: the constructor checks, and says in words, that the file exists,
// that it is an HDF5 file, and that it is an rlvsim trajectory file (root
// attribute "rlvsim_file_format" = "rlvsim trajectory v1" and a /trajectory
// group); otherwise it throws std::runtime_error naming the path. A file left
// by a killed writer is readable up to its last flush(). The file is opened
// read-only with HDF5's default file locking, so a file that a running writer
// holds cannot be opened (HDF5 locks it; the message says so) unless
// HDF5_USE_FILE_LOCKING=FALSE is set, and then shows the writer's last flush().
//
// Rows: rows() is the number of complete rows: the smallest row count of all
// signal datasets (they are equal in any file the writer flushed or closed).
// read() returns row-major values, rows() x columns(name).
//
// Errors: unknown signal names throw std::invalid_argument listing the signals
// in the file; HDF5 failures throw std::runtime_error naming file, object and
// operation. HDF5's own error printing is silenced (io/hdf5_handles.h); this
// header does not include HDF5's.
//
// Limits: whole signals are read into memory by read(); read_rows() reads a
// range of rows for files too large for that.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rlvsim {

/// Read access to one rlvsim trajectory file.
class TrajectoryReader {
 public:
  /// One row of /events.
  struct Event {
    std::string name;           ///< e.g. "burnout"
    double time = 0.0;          ///< [s]
    std::vector<double> state;  ///< state vector at the event, see event_state_names()
  };

  /// Opens path read-only; throws std::runtime_error if it is missing, not
  /// HDF5, or not an rlvsim trajectory file.
  explicit TrajectoryReader(const std::string& path);
  TrajectoryReader(TrajectoryReader&&) noexcept;
  TrajectoryReader& operator=(TrajectoryReader&&) noexcept;
  ~TrajectoryReader();

  /// Signal (dataset) names under /trajectory, in the writer's declaration order.
  std::vector<std::string> signal_names() const;
  /// Value of the "units" attribute of a signal ("" if absent).
  std::string units(const std::string& name) const;
  /// Value of the "description" attribute of a signal ("" if absent).
  std::string description(const std::string& name) const;
  /// [-] number of columns of a signal (1 for a 1-D dataset).
  std::size_t columns(const std::string& name) const;
  /// [rows] number of complete rows (see the header comment).
  std::size_t rows() const { return rows_; }
  /// All rows of a signal, row-major rows() x columns(name).
  std::vector<double> read(const std::string& name) const;
  /// Rows first_row .. first_row + row_count - 1 of a signal, row-major;
  /// throws std::out_of_range past rows().
  std::vector<double> read_rows(const std::string& name, std::size_t first_row, std::size_t row_count) const;

  /// A string root attribute, or nullopt if there is none of that key; throws
  /// std::invalid_argument if the attribute exists but is not a string.
  std::optional<std::string> root_attribute_string(const std::string& key) const;
  /// A numeric (floating or integer) root attribute as a double, or nullopt.
  std::optional<double> root_attribute_double(const std::string& key) const;
  /// An integer root attribute, or nullopt; throws if it is not an integer.
  std::optional<long> root_attribute_long(const std::string& key) const;

  /// Names of the state components stored with each event (attribute "state_names").
  std::vector<std::string> event_state_names() const;
  /// Units of the state components ("state_units"), empty if not written.
  std::vector<std::string> event_state_units() const;
  /// All events, in the order they were written.
  std::vector<Event> events() const;

  /// Path of the file, as given.
  const std::string& path() const { return path_; }

 private:
  struct Signal {
    std::string name;
    std::size_t columns = 1;  ///< [-]
    std::size_t rows = 0;     ///< [rows] extent of the dataset
  };
  const Signal& signal(const std::string& name) const;
  [[noreturn]] void fail(const std::string& operation, const std::string& object) const;

  struct File;  // the HDF5 handle, kept in the source file so includers do not see HDF5
  std::string path_;
  std::unique_ptr<File> file_;
  std::vector<Signal> signals_;
  std::size_t rows_ = 0;  ///< [rows]
};

}  // namespace rlvsim
