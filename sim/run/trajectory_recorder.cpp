#include "sim/run/trajectory_recorder.h"

#include <iostream>
#include <utility>

namespace rlvsim {

TrajectoryRecorder::TrajectoryRecorder(const RecordableSystem& system, TrajectoryWriter& writer,
                                       double flush_interval_s, bool threaded)
    : TrajectoryRecorder(system, writer, select_signals(system, {}), flush_interval_s, threaded) {}

TrajectoryRecorder::TrajectoryRecorder(const RecordableSystem& system, TrajectoryWriter& writer,
                                       SignalSelection selection, double flush_interval_s, bool threaded)
    : system_(system),
      writer_(writer),
      flush_interval_s_(flush_interval_s),
      last_flush_(std::chrono::steady_clock::now()),
      selection_(std::move(selection)) {
  row_.resize(selection_.width());
  full_row_.resize(selection_.full_width);
  std::vector<std::string> units;
  for (const auto& b : system.layout().blocks()) {
    for (std::size_t i = 0; i < b.size; ++i) units.push_back(b.units);
  }
  writer_.set_event_state_layout(system.layout().component_names(), units);
  if (threaded) {
    snapshot_ = system.snapshot();
    if (snapshot_) {
      threaded_ = true;
      worker_ = std::thread([this] { work(); });
    }
  }
}

TrajectoryRecorder::~TrajectoryRecorder() {
  try {
    finish();
  } catch (const std::exception& e) {
    std::cerr << "rlvsim: output error: " << e.what() << '\n';
  }
}

bool TrajectoryRecorder::take_flush(bool due) {
  if (due) {
    last_flush_ = std::chrono::steady_clock::now();
    flush_pending_ = false;
  }
  return due;
}

double TrajectoryRecorder::seconds_since_flush() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_flush_).count();
}

bool TrajectoryRecorder::flush_due() {
  const double since_s = seconds_since_flush();
  return take_flush(rows_ == 1 || since_s >= flush_interval_s_ || (flush_pending_ && since_s >= kEventFlushMinIntervalS));
}

bool TrajectoryRecorder::event_flush_due() {
  flush_pending_ = true;
  return take_flush(seconds_since_flush() >= kEventFlushMinIntervalS);
}

void TrajectoryRecorder::on_output(double t, std::span<const double> y) {
  rethrow_output_error();
  if (rows_ > 0 && !(t > last_t_)) return;  // the row at t is written (file comment)
  if (!threaded_) {
    selection_.evaluate(system_, t, y, full_row_, row_);
    try {
      writer_.append_row(row_);
      last_t_ = t;
      ++rows_;
      if (flush_due()) writer_.flush();
    } catch (const std::runtime_error& e) {
      failed_.store(true, std::memory_order_release);
      throw OutputError(e.what());
    }
    return;
  }
  if (snapshot_stale_) {
    // A handler may have changed the mode since the last event: rows from here
    // on are evaluated in a copy of the system as it is now.
    submit();
    snapshot_ = system_.snapshot();
    snapshot_stale_ = false;
  }
  add(ItemKind::kRow, t, y);
  last_t_ = t;
  ++rows_;
  if (flush_due()) add(ItemKind::kFlush, t, {});
  if (batch_.rows >= kBatchRows) submit();
}

void TrajectoryRecorder::on_event(const std::string& name, double t, std::span<const double> y) {
  rethrow_output_error();
  // A trajectory row at every event (the state before the handler ran), so
  // that the event's altitude, Mach, ... are exact in /trajectory too.
  if (rows_ == 0 || t > last_t_) on_output(t, y);
  if (!threaded_) {
    try {
      writer_.append_event(name, t, y);
      ++events_;
      if (event_flush_due()) writer_.flush();
    } catch (const std::runtime_error& e) {
      failed_.store(true, std::memory_order_release);
      throw OutputError(e.what());
    }
    return;
  }
  add(ItemKind::kEvent, t, y, name);
  if (event_flush_due()) add(ItemKind::kFlush, t, {});
  ++events_;
  submit();
  snapshot_stale_ = true;
}

void TrajectoryRecorder::add(ItemKind kind, double t, std::span<const double> y, const std::string& name) {
  if (!batch_.system) batch_.system = snapshot_;
  batch_.items.push_back(Item{kind, t, batch_.states.size(), name});
  batch_.states.insert(batch_.states.end(), y.begin(), y.end());
  if (kind == ItemKind::kRow) ++batch_.rows;
}

void TrajectoryRecorder::submit() {
  if (batch_.items.empty()) return;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    queue_changed_.wait(lock, [&] { return queue_.size() < kQueueBatches; });
    queue_.push_back(std::move(batch_));
    // The next batch reuses a written one's storage (no allocation, no page
    // faults: a batch of 256 states is 120 KiB, which malloc maps afresh).
    if (spare_.empty()) {
      batch_ = Batch{};
    } else {
      batch_ = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  queue_changed_.notify_all();
}

void TrajectoryRecorder::work() {
  for (;;) {
    Batch batch;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      queue_changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      batch = std::move(queue_.front());
      queue_.pop_front();
    }
    queue_changed_.notify_all();  // room for the producer
    if (failed_.load(std::memory_order_acquire)) continue;  // nothing more is written after a failure
    try {
      write(batch);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      failed_.store(true, std::memory_order_release);
    }
    batch.system.reset();
    batch.items.clear();
    batch.states.clear();
    batch.rows = 0;
    std::lock_guard<std::mutex> lock(mutex_);
    if (spare_.size() < kQueueBatches) spare_.push_back(std::move(batch));
  }
}

void TrajectoryRecorder::write(const Batch& batch) {
  const std::size_t n = system_.size();
  for (const Item& item : batch.items) {
    const std::span<const double> y(batch.states.data() + item.offset, item.kind == ItemKind::kFlush ? 0 : n);
    switch (item.kind) {
      case ItemKind::kRow:
        selection_.evaluate(*batch.system, item.t, y, full_row_, row_);
        writer_.append_row(row_);
        break;
      case ItemKind::kEvent:
        writer_.append_event(item.name, item.t, y);
        break;
      case ItemKind::kFlush:
        writer_.flush();
        break;
    }
  }
}

void TrajectoryRecorder::rethrow_output_error() {
  if (!threaded_ || !failed_.load(std::memory_order_acquire)) return;
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_reported_) return;
    error_reported_ = true;
    error = error_;
  }
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    throw OutputError(e.what());
  } catch (...) {
    throw OutputError("unknown error on the output thread");
  }
}

void TrajectoryRecorder::finish() {
  if (finished_) return;
  finished_ = true;
  // An event's flush still pending (kEventFlushMinIntervalS) is made now.
  const bool pending = take_flush(flush_pending_);
  if (!threaded_) {
    if (!pending || failed_.load(std::memory_order_acquire)) return;
    try {
      writer_.flush();
    } catch (const std::runtime_error& e) {
      failed_.store(true, std::memory_order_release);
      throw OutputError(e.what());
    }
    return;
  }
  if (pending) add(ItemKind::kFlush, last_t_, {});
  submit();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  queue_changed_.notify_all();
  worker_.join();
  rethrow_output_error();
}

}  // namespace rlvsim
