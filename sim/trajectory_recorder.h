#pragma once
// TrajectoryRecorder: the OutputSink that turns integrator output rows into
// HDF5 rows of named signals (SI units, radians) through the one
// TrajectoryWriter, and events into /events rows with the full state.
//
// The signals are the system's (RecordableSystem::signal_specs(); the core
// set is listed in sim/core_signals.h).
// Rows come on the uniform output grid plus one at every event (the state
// before the event's handler ran), strictly increasing in time: an output row
// at the time of the last row written is dropped, so the final row of a run
// stopped by an event (or interrupted right after one) is the event's row,
// the state at the event before its handler ran.
// The recorder flushes the file at every event and when flush_interval_s of
// wall-clock time have passed since the last flush (checked at every row), so
// a killed run keeps what it computed up to about a second before; the writer
// also flushes every full block (io/hdf5_writer.h). A wall-clock interval
// rather than one of simulated time: at 100 Hz output a flush every 10 s of
// flight cost 106 H5Fflush calls and partial-block writes a mission, 10 % of
// the instructions of the whole job (callgrind, README Performance).
// A failed write (disk full, file system gone) throws OutputError at once,
// which ends the run (the integrators let a sink's exception through).

#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/hdf5_writer.h"
#include "sim/recordable_system.h"
#include "solvers/ode_system.h"

namespace rlvsim {

/// The output file could not be written: the run stops, the file keeps its last flush.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what) : std::runtime_error(what) {}
};

class TrajectoryRecorder : public OutputSink {
 public:
  /// flush_interval_s [s] of wall-clock time (file comment).
  TrajectoryRecorder(const RecordableSystem& system, TrajectoryWriter& writer, double flush_interval_s = 1.0);

  void on_output(double t, std::span<const double> y) override;
  void on_event(const std::string& name, double t, std::span<const double> y) override;


  std::size_t events_recorded() const { return events_; }
  double last_time() const { return last_t_; }

 private:
  const RecordableSystem& system_;
  TrajectoryWriter& writer_;
  double flush_interval_s_;
  std::chrono::steady_clock::time_point last_flush_;
  double last_t_ = 0.0;
  std::size_t events_ = 0;
  std::vector<double> row_;
};

}  // namespace rlvsim
