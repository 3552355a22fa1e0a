#pragma once
// TrajectoryRecorder: the OutputSink that turns integrator output rows into
// HDF5 rows of named signals (SI units, radians) through the one
// TrajectoryWriter, and events into /events rows with the full state.
//
// The signals are the system's (RecordableSystem::signal_specs(); the core
// set is listed in sim/core/core_signals.h).
// Rows come on the uniform output grid plus one at every event (the state
// before the event's handler ran), strictly increasing in time: an output row
// at the time of the last row written is dropped, so the final row of a run
// stopped by an event (or interrupted right after one) is the event's row,
// the state at the event before its handler ran.
//
// Output thread. When the system can give a snapshot of itself
// (RecordableSystem::snapshot(): a copy in its present discrete mode), the
// rows' signals are evaluated and written on a second thread while the
// integration goes on: the integrating thread only copies (t, y) into a
// queue. Evaluating a row is a whole model evaluation (about as costly as a
// right-hand side; at 100 Hz the rows outnumber the steps four to one), so
// this takes the output off the integration's critical path on a machine
// with a free core. A snapshot is taken at the first row after every event
// (the only place a handler can change the mode), so every row is evaluated
// in the mode the integrator was in at its time; the rows and events reach
// the file in the order they came. Results are the same numbers either way.
// The queue holds at most kQueueBatches batches of kBatchRows rows: a
// producer that gets ahead waits. The integration runs ahead of the rows in
// the glide (steps of up to 0.5 s, 50 rows at 100 Hz) and behind them in the
// boost (steps of 3 ms), so the queue is sized to hold the glide's backlog
// (512 batches: 1,310 s of flight at 100 Hz, 63 MB of 60-value states at
// most); a smaller one blocks the integration in the glide while the output
// thread idles in the boost. Without a snapshot (the NESC and point-mass
// systems) the rows are evaluated and written on the calling thread.
// finish() must be called after the integration (it writes what is queued
// and joins the thread) before the writer is used again; the destructor does
// it otherwise, without throwing.
//
// The recorder flushes the file at every event and when flush_interval_s of
// wall-clock time have passed since the last flush (checked at every row), so
// a killed run keeps what it computed up to about a second before; the writer
// also flushes every full block (io/hdf5_writer.h). Events that come faster
// than kEventFlushMinIntervalS of wall-clock time after the last flush share
// the next flush, due that long after it (at the next row, or at finish()): a
// 100 Hz mission's 36 events come in bursts (eight within 1 s of flight at
// the aerodynamic handover, a few milliseconds of wall time), and every flush
// rewrites each dataset's partial chunk and is a moment in which a SIGKILL
// can leave an unreadable file (io/hdf5_writer.h, Crash robustness). A wall-clock interval
// rather than one of simulated time: a flush per interval of flight at a high
// output rate costs a large share of the whole job (docs/performance.md).
// A failed write (disk full, file system gone) throws OutputError, which ends
// the run (the integrators let a sink's exception through): at once on the
// calling thread, or from the output thread at the next row or event, or from
// finish(). After a failure nothing more is written, so the file stays as of
// its last flush.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "io/hdf5_writer.h"
#include "sim/core/recordable_system.h"
#include "sim/run/signal_selection.h"
#include "solvers/ode_system.h"

namespace rlvsim {

/// The output file could not be written: the run stops, the file keeps its last flush.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what) : std::runtime_error(what) {}
};

class TrajectoryRecorder : public OutputSink {
 public:
  static constexpr std::size_t kBatchRows = 256;    ///< [rows] handed to the output thread at once
  static constexpr std::size_t kQueueBatches = 512;  ///< [batches] queued at most (file comment)
  /// [s] of wall-clock time: an event this soon after the last flush waits for
  /// the next one, due this long after the last (file comment).
  static constexpr double kEventFlushMinIntervalS = 0.1;

  /// flush_interval_s [s] of wall-clock time; threaded = false evaluates and
  /// writes every row on the calling thread (file comment).
  TrajectoryRecorder(const RecordableSystem& system, TrajectoryWriter& writer, double flush_interval_s = 1.0,
                     bool threaded = true);
  /// Writes the signals of `selection` (sim/run/signal_selection.h; the writer
  /// must have been opened with selection.specs).
  TrajectoryRecorder(const RecordableSystem& system, TrajectoryWriter& writer, SignalSelection selection,
                     double flush_interval_s = 1.0, bool threaded = true);
  ~TrajectoryRecorder() override;
  TrajectoryRecorder(const TrajectoryRecorder&) = delete;
  TrajectoryRecorder& operator=(const TrajectoryRecorder&) = delete;

  void on_output(double t, std::span<const double> y) override;
  void on_event(const std::string& name, double t, std::span<const double> y) override;

  /// Writes what is queued and ends the output thread; throws OutputError if
  /// a write failed and that was not reported yet. Later calls do nothing.
  void finish();

  std::size_t events_recorded() const { return events_; }
  double last_time() const { return last_t_; }
  /// Whether rows are evaluated on the output thread.
  bool threaded() const { return threaded_; }

 private:
  enum class ItemKind { kRow, kEvent, kFlush };
  struct Item {
    ItemKind kind = ItemKind::kRow;
    double t = 0.0;
    std::size_t offset = 0;  ///< of the state in Batch::states
    std::string name;        ///< event name
  };
  /// Rows and events in order, with the snapshot that evaluates the rows.
  struct Batch {
    std::shared_ptr<const RecordableSystem> system;
    std::vector<Item> items;
    std::vector<double> states;
    std::size_t rows = 0;
  };

  void add(ItemKind kind, double t, std::span<const double> y, const std::string& name = {});
  void submit();
  void work();
  void write(const Batch& batch);
  void rethrow_output_error();
  bool flush_due();
  /// At an event: whether to flush now, or else to mark the flush pending.
  bool event_flush_due();
  /// Returns `due`; when true the flush is taken now (the interval restarts,
  /// nothing is pending).
  bool take_flush(bool due);
  double seconds_since_flush() const;  ///< [s] of wall-clock time

  const RecordableSystem& system_;
  TrajectoryWriter& writer_;
  double flush_interval_s_;
  std::chrono::steady_clock::time_point last_flush_;
  bool flush_pending_ = false;  ///< an event's flush waits (kEventFlushMinIntervalS)
  double last_t_ = 0.0;
  std::size_t rows_ = 0;
  std::size_t events_ = 0;
  SignalSelection selection_;
  std::vector<double> row_;       ///< selected signal row (output thread, or calling thread when not threaded)
  std::vector<double> full_row_;  ///< the system's whole row, scratch of SignalSelection::evaluate

  // Output thread.
  std::shared_ptr<const RecordableSystem> snapshot_;  ///< the mode of the rows being added
  bool snapshot_stale_ = false;                       ///< an event came: the next row takes a new snapshot
  Batch batch_;                                       ///< being filled by the calling thread
  std::mutex mutex_;
  std::condition_variable queue_changed_;
  std::deque<Batch> queue_;
  std::vector<Batch> spare_;  ///< written batches, emptied, their storage kept for reuse (guarded by mutex_)
  bool closing_ = false;
  std::exception_ptr error_;   ///< the output thread's failure (guarded by mutex_)
  std::atomic<bool> failed_{false};  ///< a write failed (threaded: error_ is set)
  bool error_reported_ = false;
  bool finished_ = false;
  bool threaded_ = false;
  std::thread worker_;
};

}  // namespace rlvsim
