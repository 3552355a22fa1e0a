#include "sim/campaign/campaign_driver.h"

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <limits>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "sim/campaign/campaign_file.h"

namespace rlvsim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

int default_threads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

/// Bit for bit: a kept run flown again must give its campaign row.
bool same_row(const CampaignRow& a, const CampaignRow& b) {
  if (a.status != b.status || a.error != b.error || a.outputs.size() != b.outputs.size()) return false;
  return a.outputs.empty() || std::memcmp(a.outputs.data(), b.outputs.data(), a.outputs.size() * sizeof(double)) == 0;
}

/// Rows finished by this process's threads, waiting for the main thread.
class RowQueue {
 public:
  void push(const CampaignRow& row) {
    std::lock_guard<std::mutex> lock(mutex_);
    rows_.push_back(row);
  }
  bool pop(CampaignRow& row) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (rows_.empty()) return false;
    row = std::move(rows_.front());
    rows_.pop_front();
    return true;
  }

 private:
  std::mutex mutex_;
  std::deque<CampaignRow> rows_;
};

/// The runs this process may start. Its worker threads take them one at a
/// time (next); the main thread adds the runs dealt to it and closes the
/// queue when no more will come. Rank 0's holds, closed from the start, every
/// run not dealt yet, and its main thread takes runs from it for other ranks
/// (take), except the first `reserved` ones, kept for rank 0's own threads.
class RunQueue {
 public:
  explicit RunQueue(const std::atomic<int>& stop) : stop_(stop) {}

  void reserve(std::size_t count) {
    std::lock_guard<std::mutex> lock(mutex_);
    reserved_ = count;
  }

  void add(std::size_t run) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      runs_.push_back(run);
    }
    ready_.notify_one();
  }
  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }
  bool closed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return closed_;
  }
  /// Worker thread: the next run, waiting (asleep) for one; nullopt once the
  /// queue is closed and empty, or when stopping.
  std::optional<std::size_t> next() {
    std::unique_lock<std::mutex> lock(mutex_);
    ++waiting_;
    // The timeout only bounds the reaction to `stop`, which nobody notifies.
    while (runs_.empty() && !closed_ && stop_.load() == 0) ready_.wait_for(lock, std::chrono::milliseconds(50));
    --waiting_;
    if (stop_.load() != 0 || runs_.empty()) return std::nullopt;
    const std::size_t run = runs_.front();
    runs_.pop_front();
    if (reserved_ > 0) --reserved_;
    return run;
  }
  /// Main thread of rank 0: up to `count` runs, the first after the reserved
  /// ones, without waiting.
  std::vector<std::int64_t> take(std::int64_t count) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::int64_t> taken;
    while (count-- > 0 && runs_.size() > reserved_) {
      const auto first = runs_.begin() + static_cast<std::ptrdiff_t>(reserved_);
      taken.push_back(static_cast<std::int64_t>(*first));
      runs_.erase(first);
    }
    return taken;
  }
  /// Runs a rank > 0 asks for: one for each worker thread waiting with none
  /// queued for it, plus one spare, so that a thread that finishes a run
  /// finds the next one queued instead of waiting out a request's round trip
  /// (rank 0 answers between its 2 ms sleeps and its row writes). At the end
  /// a rank holds at most one run more than rank 0 has left.
  std::size_t hungry() const {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t wanted = waiting_ + 1;
    return wanted > runs_.size() ? wanted - runs_.size() : 0;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::size_t> runs_;
  std::size_t waiting_ = 0, reserved_ = 0;
  bool closed_ = false;
  const std::atomic<int>& stop_;
};

/// Flies the kept runs again with a recorder, `threads` at a time, and writes them.
void keep_trajectories(const Campaign& c, CampaignFile& file, const std::vector<CampaignRow>& rows,
                       std::size_t n, int threads, const std::atomic<int>* stop, CampaignJobResult& result) {
  std::vector<std::optional<std::size_t>> todo;
  if (!file.has_trajectory("nominal")) todo.push_back(std::nullopt);
  for (const std::size_t k : choose_kept_runs(c, rows, n)) {
    if (!file.has_trajectory(std::to_string(k))) todo.push_back(k);
  }
  for (std::size_t first = 0; first < todo.size(); first += static_cast<std::size_t>(threads)) {
    const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(threads), todo.size() - first);
    std::vector<RecordedTrajectory> trajectories(count);
    std::vector<CampaignRow> kept_rows(count);
    std::vector<std::thread> pool;
    for (std::size_t i = 0; i < count; ++i) {
      pool.emplace_back([&, i] { kept_rows[i] = run_campaign_case_recorded(c, todo[first + i], trajectories[i], stop); });
    }
    for (auto& t : pool) t.join();
    for (std::size_t i = 0; i < count; ++i) {
      if (stop != nullptr && stop->load() != 0) return;
      const std::optional<std::size_t>& index = todo[first + i];
      const std::string name = index ? std::to_string(*index) : "nominal";
      if (index && !same_row(kept_rows[i], rows[*index])) {
        result.warnings.push_back(fmt::format(
            "kept run {} flown again does not reproduce its campaign row bit for bit (status '{}' / '{}'): "
            "the trajectory is kept, but the campaign is not reproducible",
            *index, to_string(kept_rows[i].status), to_string(rows[*index].status)));
      }
      file.write_trajectory(name, trajectories[i], kept_rows[i]);
      result.kept.push_back(name);
    }
  }
}

/// What rank 0 decided before any run, as every rank gets it.
struct CampaignPlan {
  int exit_code = 0;              ///< non-zero: the job ends at once (1 output error, 2 resume refused)
  std::vector<std::size_t> runs;  ///< the run indices to do, in the order they are dealt
};

/// Gives every rank rank 0's plan. On the wire one list: {exit code, run indices...}.
void share_plan(CampaignTransport* transport, CampaignPlan& plan) {
  if (transport == nullptr) return;
  std::vector<std::int64_t> wire;
  if (transport->rank() == 0) {
    wire.push_back(plan.exit_code);
    for (const std::size_t k : plan.runs) wire.push_back(static_cast<std::int64_t>(k));
  }
  transport->broadcast(wire);
  plan.exit_code = wire.empty() ? 1 : static_cast<int>(wire[0]);
  plan.runs.clear();
  for (std::size_t i = 1; i < wire.size(); ++i) plan.runs.push_back(static_cast<std::size_t>(wire[i]));
}

/// One rank's session of a campaign job: planning (rank 0), dealing the runs,
/// writing (rank 0) or sending the rows, and tallying the result.
class CampaignSession {
 public:
  CampaignSession(const Campaign& c, const CampaignJob& job, CampaignTransport* transport)
      : c_(c),
        job_(job),
        transport_(transport),
        rank_(transport != nullptr ? transport->rank() : 0),
        ranks_(transport != nullptr ? transport->size() : 1),
        n_(static_cast<std::size_t>(job.runs > 0 ? job.runs : c.spec.runs)),
        runs_(stop_) {
    result_.ranks = ranks_;
    result_.threads = default_threads(job.threads);
  }

  CampaignJobResult run() {
    CampaignPlan plan;
    if (rank_ == 0) plan = open_file();
    share_plan(transport_, plan);
    if (plan.exit_code != 0) {
      result_.exit_code = plan.exit_code;
      if (transport_ != nullptr) transport_->finish();
      return std::move(result_);
    }
    deal_first(plan.runs);
    run_and_exchange(plan.runs.size());
    result_.done_now = done_;
    result_.runs_wall_time_s = seconds_since(start_);
    result_.interrupted = user_stop() != 0;
    if (rank_ == 0) {
      finish_file();
      tally();
    } else {
      result_.wall_time_s = seconds_since(start_);
      result_.exit_code = result_.interrupted ? 128 + user_stop() : 0;
    }
    if (transport_ != nullptr) transport_->finish();
    return std::move(result_);
  }

 private:
  int user_stop() const { return job_.interrupt_signal != nullptr ? job_.interrupt_signal->load() : 0; }

  /// Rank 0: creates or resumes the file and lists its rows; the runs to do are its "not run" rows.
  CampaignPlan open_file() {
    CampaignPlan plan;
    try {
      if (job_.resume) {
        file_.emplace(CampaignFile::open_for_resume(job_.output, c_, n_, job_.limits));
        rows_ = file_->read_rows();
      } else {
        file_.emplace(CampaignFile::create(job_.output, c_, n_,
                                           job_.limits.is_null() ? nlohmann::json::array() : job_.limits));
        rows_.resize(n_);
        for (std::size_t k = 0; k < n_; ++k) {
          rows_[k].index = k;
          rows_[k].seed = run_seed(c_.spec.base_seed, k);
          rows_[k].inputs = sample_run(c_.spec, k);
          rows_[k].outputs.assign(c_.outputs.size(), std::numeric_limits<double>::quiet_NaN());
        }
      }
      for (const CampaignRow& r : rows_) {
        if (r.status == CampaignRunStatus::kNotRun) plan.runs.push_back(r.index);
      }
    } catch (const CampaignMismatch& e) {
      result_.error = e.what();
      plan = {2, {}};
    } catch (const std::exception& e) {
      result_.error = std::string("output error: ") + e.what();
      plan = {1, {}};
    }
    return plan;
  }

  /// The first deal: rank r gets position r (rank 0's kept for its own threads);
  /// rank 0 holds the rest and deals it on demand.
  void deal_first(const std::vector<std::size_t>& plan) {
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const bool first_of_another_rank = i > 0 && i < static_cast<std::size_t>(ranks_);
      if (rank_ == 0 ? !first_of_another_rank : i == static_cast<std::size_t>(rank_)) runs_.add(plan[i]);
    }
    if (rank_ == 0) {
      runs_.reserve(1);
      runs_.close();
      result_.shares.resize(static_cast<std::size_t>(ranks_));
    }
  }

  /// Rank 0: a finished row (its own or another rank's) counted, written and stored.
  void take(CampaignRow row, int source) {
    if (row.status != CampaignRunStatus::kNotRun) {
      ++done_;
      if (row.status == CampaignRunStatus::kFailed) ++failed_;
      CampaignRankShare& share = result_.shares[static_cast<std::size_t>(source)];
      ++share.runs;
      share.busy_s += row.wall_time_s;
      share.last_row_s = seconds_since(start_);
    }
    if (file_ && !write_failed_) {
      try {
        file_->write_row(row);
      } catch (const std::exception& e) {
        fail_output(e);
        stop_ = 1;
      }
    }
    if (row.index < rows_.size()) rows_[row.index] = std::move(row);
    if (job_.progress) job_.progress({done_, failed_, todo_, seconds_since(start_)});
  }

  void fail_output(const std::exception& e) {
    write_failed_ = true;
    result_.error = std::string("output error: ") + e.what();
  }

  /// The runs go on in a background thread; this thread writes (rank 0) or
  /// sends the rows, and deals, until every rank is done.
  void run_and_exchange(std::size_t todo) {
    todo_ = todo;
    std::atomic<bool> computing{todo > 0};
    std::thread worker;
    if (todo > 0) {
      worker = std::thread([&] {
        CampaignOptions o;
        o.runs = static_cast<long>(n_);
        o.threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(result_.threads), todo));
        o.next_run = [&] { return runs_.next(); };
        o.interrupt_signal = &stop_;
        o.on_row = [&](const CampaignRow& row) { rows_done_.push(row); };
        run_campaign(c_, o);
        computing = false;
      });
    }
    for (;;) {
      if (const int s = user_stop(); s != 0 && stop_.load() == 0) stop_ = s;
      // Read `computing` before draining: a row pushed before it turned false is then seen.
      const bool still_computing = computing.load();
      bool busy = drain_own_rows();
      if (transport_ != nullptr) busy = exchange_messages(still_computing) || busy;
      if (!still_computing) {
        // A rank > 0 leaves once the answer to its last request is in (rank 0 answers until every rank is done).
        if (rank_ != 0 && !asking_) {
          transport_->send_done();
          break;
        }
        if (rank_ == 0 && ranks_done_ == ranks_) break;
      }
      if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (worker.joinable()) worker.join();
  }

  /// The rows this process's threads finished: taken (rank 0) or sent to rank 0.
  bool drain_own_rows() {
    bool busy = false;
    CampaignRow row;
    while (rows_done_.pop(row)) {
      busy = true;
      if (rank_ == 0) {
        take(std::move(row), 0);
      } else {
        transport_->send_row(pack_campaign_row(row));
      }
    }
    return busy;
  }

  /// Answers the messages waiting, and (rank > 0) asks for runs for idle threads.
  bool exchange_messages(bool still_computing) {
    bool busy = false;
    CampaignMessage message;
    while (transport_->poll(message)) {
      busy = true;
      switch (message.kind) {
        case CampaignMessage::Kind::row:
          take(unpack_campaign_row(message.row.data(), message.row.size()), message.source);
          break;
        case CampaignMessage::Kind::done:
          ++ranks_done_;
          break;
        case CampaignMessage::Kind::request:
          // Stopping (interrupt, write error): none left, so the rank finishes.
          transport_->send_runs(message.source,
                                stop_.load() != 0 ? std::vector<std::int64_t>{} : runs_.take(message.count));
          break;
        case CampaignMessage::Kind::runs:
          asking_ = false;
          for (const std::int64_t k : message.runs) runs_.add(static_cast<std::size_t>(k));
          if (message.runs.empty()) runs_.close();
          break;
      }
    }
    if (rank_ != 0 && !asking_ && still_computing && stop_.load() == 0 && !runs_.closed()) {
      if (const std::size_t hungry = runs_.hungry(); hungry > 0) {
        transport_->request_runs(static_cast<std::int64_t>(hungry));
        asking_ = true;
        busy = true;
      }
    }
    return busy;
  }

  /// Rank 0, after the runs: the kept trajectories, the session's attributes, closed.
  void finish_file() {
    if (!write_failed_ && !result_.interrupted && job_.keep) {
      try {
        keep_trajectories(c_, *file_, rows_, *job_.keep, result_.threads, job_.interrupt_signal, result_);
      } catch (const std::exception& e) {
        fail_output(e);
      }
      result_.interrupted = user_stop() != 0;
    }
    result_.wall_time_s = seconds_since(start_);
    if (write_failed_) return;
    try {
      file_->end_session({result_.interrupted ? "interrupted" : "complete", result_.threads, ranks_,
                          result_.wall_time_s});
      file_->close();
    } catch (const std::exception& e) {
      fail_output(e);
    }
  }

  /// Rank 0: the counts over every row of the file, and the exit code.
  void tally() {
    for (const CampaignRow& r : rows_) {
      switch (r.status) {
        case CampaignRunStatus::kComplete:
          ++result_.complete;
          break;
        case CampaignRunStatus::kFailed:
          ++result_.failed;
          break;
        case CampaignRunStatus::kNotRun:
          ++result_.not_run;
          break;
      }
    }
    result_.rows = std::move(rows_);
    if (write_failed_) {
      result_.exit_code = 1;
    } else if (result_.interrupted) {
      result_.exit_code = 128 + user_stop();
    } else {
      result_.exit_code = result_.complete == 0 ? 1 : 0;
      if (result_.complete == 0) result_.error = "every run failed";
    }
  }

  const Campaign& c_;
  const CampaignJob& job_;
  CampaignTransport* transport_;
  const int rank_, ranks_;
  const std::size_t n_;
  const Clock::time_point start_ = Clock::now();
  CampaignJobResult result_;
  std::optional<CampaignFile> file_;  ///< rank 0
  std::vector<CampaignRow> rows_;     ///< rank 0: every row of the file
  std::atomic<int> stop_{0};          ///< the runs' interrupt: the user's signal, or 1 after a write error
  RunQueue runs_;
  RowQueue rows_done_;
  std::size_t todo_ = 0, done_ = 0, failed_ = 0;
  int ranks_done_ = 1;
  bool asking_ = false;  ///< rank > 0: a request for runs waits for its answer
  bool write_failed_ = false;
};

}  // namespace

CampaignJobResult run_campaign_job(const Campaign& c, const CampaignJob& job, CampaignTransport* transport) {
  return CampaignSession(c, job, transport).run();
}

}  // namespace rlvsim
