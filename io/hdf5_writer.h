#pragma once
// Writes one simulation run to an HDF5 file: the trajectory (one dataset per
// signal, one row per output time), the events table and run attributes.
//
// File layout (read back by TrajectoryReader, io/hdf5_reader.h):
//   /                      root attributes: "rlvsim_file_format" =
//                          "rlvsim trajectory v1" (written by the constructor)
//                          and whatever set_root_attribute() adds (config JSON
//                          text, version, status...): strings, doubles, longs.
//   /trajectory/<signal>   float64, shape (N) for a 1-column signal, (N, columns)
//                          otherwise; attribute "units" (string) and
//                          "description" (string, only when given). Chunked
//                          with chunk = (chunk_rows[, columns]), extendible
//                          along rows (max dims H5S_UNLIMITED), no filter (no
//                          compression). Datasets are listed in declaration
//                          order (link creation order is tracked and indexed).
//   /events/name           variable-length UTF-8 strings, shape (M)
//   /events/time           float64 [s], shape (M), attribute "units" = "s"
//   /events/state          float64, shape (M, n_state), attribute "state_names"
//                          (n_state strings) and, when given, "state_units".
//   An empty events table (M = 0) is valid: the three datasets always exist.
//
// Buffering: rows are kept in memory and written in blocks that end on block
// boundaries (row counts that are multiples of block_rows), each block a whole
// number of chunks, so every full chunk is written once, whole. flush() and
// close() also write the partial block; HDF5 writes a partially filled chunk
// whole, and again when it fills, so chunks (1024 rows by default) are shorter
// than blocks (8192): a flush rewrites at most one short chunk per dataset.
// Every full block is flushed (H5Fflush) as soon as it is written.
//
// Crash robustness: flush() writes the buffered rows and calls H5Fflush, after
// which the file on disk is complete and consistent up to that point; a process
// that is killed afterwards leaves a file that any HDF5 tool can read, holding
// every row flushed. The file is created with the library's default (earliest)
// format bounds ON PURPOSE: with H5F_LIBVER_LATEST, HDF5 1.10 writes superblock
// v3 with a "file open for writing" flag, and a file left by a killed process
// then refuses to open ("file is already open for write (may use <h5clear
// file> ...)") until h5clear -s is run. Rows appended after the last flush are
// lost in a crash; events are written to the file at once but, like rows, are
// only made durable by flush().
// Known gap: a process killed DURING a flush can leave a file whose chunk
// index points past the end of file its superblock records (HDF5 1.10 writes
// the superblock, with that end, after the other metadata): reading then
// fails with "addr overflow". It happens whatever the chunk cache
// (docs/performance.md, Crash robustness, has the kill counts). Fewer flushes
// narrow it (the recorder's events share flushes in bursts); HDF5's SWMR
// mode, or reserving file space ahead of each flush, would be the ways to
// close it.
//
// Full disk: before a block that starts new chunks (the only writes that grow
// the file by more than a little metadata) the writer checks the folder's free
// space and the process's file size limit (RLIMIT_FSIZE). If there is no room
// it throws, drops the buffered rows and writes nothing, so the file stays as
// of its last flush and can still be closed with its attributes. (When HDF5
// itself runs out of space mid-flush, the file can be left truncated and
// unreadable: the check is there to stop before that.)
//
// File locking: HDF5's default, untouched (a writer holds an exclusive lock on
// its file until close; HDF5_USE_FILE_LOCKING=FALSE or BEST_EFFORT in the
// environment changes that for every HDF5 program). Setting it per file would
// make any other opening of the same file in the same process fail ("file
// locking flag values don't match"). Lock failures get a hint in the message.
//
// Errors: every HDF5 failure throws std::runtime_error naming the file, the
// object (dataset, attribute) and the operation, plus HDF5's innermost reason;
// HDF5's own error printing is silenced (see io/hdf5_handles.h). Wrong row or
// state widths throw std::invalid_argument.
//
// Limits: serial HDF5, one thread per writer. Signal names must be non-empty and
// unique and contain neither '/' (HDF5 path separator) nor ',' (CSV export).
// Variable-length string attributes keep long config JSON text out of the
// 64 KiB object-header limit.

#include <cstddef>
#include <concepts>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "io/hdf5_handles.h"
#include "io/signal_spec.h"

namespace rlvsim {

/// The one HDF5 writer of rlvsim: trajectory rows, events and run attributes.
class TrajectoryWriter {
 public:
  /// Root attribute holding the file format; reserved, set by the constructor.
  static constexpr const char* kFormatAttribute = "rlvsim_file_format";
  /// Value of kFormatAttribute for this layout.
  static constexpr const char* kFormatValue = "rlvsim trajectory v1";
  /// [rows] chunk length of the events datasets (events are few).
  static constexpr std::size_t kEventChunkRows = 64;
  /// [bytes] HDF5 type-conversion buffer for writing one event name.
  static constexpr std::size_t kEventTransferBufferBytes = 4096;
  /// [bytes] room kept free beyond the next block: chunk index, events, attributes.
  static constexpr double kRoomMarginBytes = 1024.0 * 1024.0;
  /// [rows] default write block. HDF5's per-dataset work (set extent, select,
  /// write, flush) is paid once per block and dataset, so a long block makes it
  /// a small part of a 100 Hz run (docs/performance.md, Output). A block of the
  /// WBRV mission's 123-value rows is 8 MB of buffer.
  static constexpr std::size_t kDefaultBlockRows = 8192;
  /// [rows] default chunk length, used when it divides block_rows (otherwise
  /// the chunk is the block). Every flush between blocks (one per event and per
  /// second) writes each dataset's partial last chunk whole, so chunks as
  /// long as the block would rewrite most of a block at every event flush.
  static constexpr std::size_t kDefaultChunkRows = 1024;
  /// [bytes] each dataset's chunk cache, and its hash slots (a prime; HDF5's
  /// default is 1 MiB and 521): see create_extendible_dataset.
  static constexpr std::size_t kChunkCacheBytes = 64 * 1024;
  static constexpr std::size_t kChunkCacheSlots = 521;

  /// Creates (truncates) the file at path with every dataset empty, and flushes
  /// it. Throws std::runtime_error with the path and the reason (missing folder,
  /// permission denied...) if it cannot; std::invalid_argument for bad signals
  /// or block_rows == 0. block_rows [rows] is the write block; the chunk length
  /// is kDefaultChunkRows when that divides block_rows, block_rows otherwise.
  TrajectoryWriter(const std::string& path, std::vector<SignalSpec> signals, std::size_t block_rows = kDefaultBlockRows);
  /// Flushes and closes; never throws (a failure is reported on stderr: call
  /// close() first to get it as an exception).
  ~TrajectoryWriter();

  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  /// One row: values of every signal concatenated in declaration order
  /// (size = sum of columns). Throws std::invalid_argument on a wrong size.
  void append_row(std::span<const double> row);

  /// Names (and optionally units) of the state vector stored with each event.
  /// Must be called before the first append_event (throws otherwise).
  void set_event_state_layout(std::vector<std::string> state_component_names,
                              std::vector<std::string> state_component_units = {});
  /// One event: name (e.g. "burnout"), time t [s] and the state at the event
  /// (size = number of state names). Throws std::invalid_argument on a wrong size.
  void append_event(const std::string& name, double t, std::span<const double> state);

  /// Root attribute; setting a key again replaces its value (and type).
  void set_root_attribute(const std::string& key, const std::string& value);
  void set_root_attribute(const std::string& key, const char* value) { set_root_attribute(key, std::string(value)); }
  void set_root_attribute(const std::string& key, double value);
  void set_root_attribute(const std::string& key, long value);
  /// Any other integer type (int, std::size_t...), stored as long; throws if it does not fit.
  template <std::integral Integer>
    requires(!std::same_as<Integer, long> && !std::same_as<Integer, bool>)
  void set_root_attribute(const std::string& key, Integer value) {
    if (!std::in_range<long>(value)) {
      throw std::invalid_argument("TrajectoryWriter: root attribute '" + key + "' of file '" + path_ +
                                  "' does not fit in a long");
    }
    set_root_attribute(key, static_cast<long>(value));
  }

  /// Writes buffered rows and calls H5Fflush: a killed process leaves readable data.
  void flush();
  /// Flushes and closes the file, throwing std::runtime_error on failure. Any
  /// further call other than the destructor, rows_written() and path() throws.
  void close();

  /// [rows] chunk length of the trajectory datasets.
  std::size_t chunk_rows() const { return chunk_rows_; }
  /// [rows] rows appended so far (buffered rows included: all are in the file after flush()).
  std::size_t rows_written() const { return rows_on_disk_ + buffered_rows_; }
  /// Path of the file, as given.
  const std::string& path() const { return path_; }

 private:
  void write_block();
  /// Throws std::runtime_error, dropping the buffered rows, unless the folder's
  /// free space and the process's file size limit leave room for one more
  /// block (every signal's next chunk) plus kRoomMarginBytes.
  void require_room_for_block();
  void create_event_state_dataset();
  void write_string_attribute(hid_t object, const std::string& object_name, const std::string& key,
                              const std::string& value);
  void write_string_array_attribute(hid_t object, const std::string& object_name, const std::string& key,
                                    const std::vector<std::string>& values);
  void require_open(const char* operation) const;
  [[noreturn]] void fail(const std::string& operation, const std::string& object) const;

  std::string path_;
  std::vector<SignalSpec> signals_;
  std::vector<std::size_t> column_offsets_;  ///< [-] first column of each signal in a row
  std::size_t row_width_ = 0;                ///< [-] sum of columns
  std::size_t block_rows_ = 0;               ///< [rows] write block, a multiple of chunk_rows_
  std::size_t chunk_rows_ = 0;               ///< [rows] chunk length of the trajectory datasets

  FileHandle file_;  // declared first: closed last
  GroupHandle trajectory_group_;
  GroupHandle events_group_;
  std::vector<DatasetHandle> signal_datasets_;
  DatasetHandle event_name_dataset_;
  DatasetHandle event_time_dataset_;
  DatasetHandle event_state_dataset_;
  PropertyListHandle event_transfer_;  ///< dataset transfer properties with a small conversion buffer

  /// One block per signal, in declaration order: signal s's rows are the
  /// block_rows x columns values from block_rows * column_offsets_[s] on.
  std::unique_ptr<double[]> buffer_;
  std::vector<std::size_t> value_block_start_;  ///< [-] buffer index of row 0 of each row value
  std::vector<std::size_t> value_row_stride_;   ///< [-] buffer distance between rows of each row value
  std::size_t buffered_rows_ = 0;
  std::size_t rows_on_disk_ = 0;
  std::vector<std::string> event_state_names_;
  std::vector<std::string> event_state_units_;
  std::size_t events_written_ = 0;
  bool closed_ = false;
};

}  // namespace rlvsim
