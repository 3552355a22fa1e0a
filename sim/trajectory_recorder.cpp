#include "sim/trajectory_recorder.h"

namespace rlvsim {

TrajectoryRecorder::TrajectoryRecorder(const RecordableSystem& system, TrajectoryWriter& writer,
                                       double flush_interval_s)
    : system_(system), writer_(writer), flush_interval_s_(flush_interval_s), last_flush_(std::chrono::steady_clock::now()) {
  std::size_t width = 0;
  for (const auto& spec : system.signal_specs()) width += spec.columns;
  row_.resize(width);
  std::vector<std::string> units;
  for (const auto& b : system.layout().blocks()) {
    for (std::size_t i = 0; i < b.size; ++i) units.push_back(b.units);
  }
  writer_.set_event_state_layout(system.layout().component_names(), units);
}

void TrajectoryRecorder::on_output(double t, std::span<const double> y) {
  if (writer_.rows_written() > 0 && !(t > last_t_)) return;  // the row at t is written (file comment)
  system_.signal_row(t, y, row_);
  try {
    writer_.append_row(row_);
    last_t_ = t;
    const auto now = std::chrono::steady_clock::now();
    if (writer_.rows_written() == 1 || std::chrono::duration<double>(now - last_flush_).count() >= flush_interval_s_) {
      writer_.flush();
      last_flush_ = now;
    }
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
}

void TrajectoryRecorder::on_event(const std::string& name, double t, std::span<const double> y) {
  // A trajectory row at every event (the state before the handler ran), so
  // that the event's altitude, Mach, ... are exact in /trajectory too.
  if (writer_.rows_written() == 0 || t > last_t_) on_output(t, y);
  try {
    writer_.append_event(name, t, y);
    ++events_;
    writer_.flush();
    last_flush_ = std::chrono::steady_clock::now();
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
}

}  // namespace rlvsim
