#include "sim/campaign/campaign_driver.h"

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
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
  /// (rank 0 answers between its 2 ms sleeps and its row writes). Without the
  /// spare, rank 1 of `mpirun -n 2` sat idle 2.7 s of a 21.5 s campaign of
  /// 200 runs (bench_campaign). At the end a rank holds at most one run more
  /// than rank 0 has left.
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
            *index, kept_rows[i].status, rows[*index].status));
      }
      file.write_trajectory(name, trajectories[i], kept_rows[i]);
      result.kept.push_back(name);
    }
  }
}

}  // namespace

CampaignJobResult run_campaign_job(const Campaign& c, const CampaignJob& job, CampaignTransport* transport) {
  const auto start = Clock::now();
  CampaignJobResult result;
  const int rank = transport != nullptr ? transport->rank() : 0;
  const int ranks = transport != nullptr ? transport->size() : 1;
  result.ranks = ranks;
  result.threads = default_threads(job.threads);
  const std::size_t n = static_cast<std::size_t>(job.runs > 0 ? job.runs : c.spec.runs);

  // Rank 0 opens the file and decides the runs; message: {exit code, indices...}.
  std::optional<CampaignFile> file;
  std::vector<CampaignRow> rows;
  std::vector<std::int64_t> plan;
  if (rank == 0) {
    try {
      if (job.resume) {
        file.emplace(CampaignFile::open_for_resume(job.output, c, n, job.limits));
        rows = file->read_rows();
      } else {
        file.emplace(CampaignFile::create(job.output, c, n, job.limits.is_null() ? nlohmann::json::array() : job.limits));
        rows.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
          rows[k].index = k;
          rows[k].seed = run_seed(c.spec.base_seed, k);
          rows[k].inputs = sample_run(c.spec, k);
          rows[k].outputs.assign(c.outputs.size(), std::numeric_limits<double>::quiet_NaN());
        }
      }
      plan.push_back(0);
      for (const CampaignRow& r : rows) {
        if (r.status == "not run") plan.push_back(static_cast<std::int64_t>(r.index));
      }
    } catch (const CampaignMismatch& e) {
      result.error = e.what();
      plan = {2};
    } catch (const std::exception& e) {
      result.error = std::string("output error: ") + e.what();
      plan = {1};
    }
  }
  if (transport != nullptr) transport->broadcast(plan);
  if (plan.empty() || plan[0] != 0) {
    result.exit_code = plan.empty() ? 1 : static_cast<int>(plan[0]);
    if (transport != nullptr) transport->finish();
    return result;
  }
  const std::size_t todo = plan.size() - 1;

  // The first deal: rank r gets position r (rank 0's kept for its own threads); rank 0 deals the rest on demand.
  std::atomic<int> stop{0};
  const auto user_stop = [&] { return job.interrupt_signal != nullptr ? job.interrupt_signal->load() : 0; };
  RunQueue runs(stop);
  for (std::size_t i = 0; i < todo; ++i) {
    const bool first_of_another_rank = i > 0 && i < static_cast<std::size_t>(ranks);
    if (rank == 0 ? !first_of_another_rank : i == static_cast<std::size_t>(rank)) {
      runs.add(static_cast<std::size_t>(plan[i + 1]));
    }
  }
  if (rank == 0) {
    runs.reserve(1);
    runs.close();
  }

  // The runs go on in the background; this thread writes (rank 0) or sends the rows, and deals.
  RowQueue queue;
  std::atomic<bool> computing{todo > 0};
  std::thread worker;
  if (todo > 0) {
    worker = std::thread([&] {
      CampaignOptions o;
      o.runs = static_cast<long>(n);
      o.threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(result.threads), todo));
      o.next_run = [&] { return runs.next(); };
      o.interrupt_signal = &stop;
      o.on_row = [&](const CampaignRow& row) { queue.push(row); };
      run_campaign(c, o);
      computing = false;
    });
  }
  int ranks_done = 1;
  std::size_t done = 0, failed = 0;
  bool write_failed = false;
  if (rank == 0) result.shares.resize(static_cast<std::size_t>(ranks));
  const auto take = [&](CampaignRow row, int source) {
    if (row.status != "not run") {
      ++done;
      if (row.status == "failed") ++failed;
      CampaignRankShare& share = result.shares[static_cast<std::size_t>(source)];
      ++share.runs;
      share.busy_s += row.wall_time_s;
      share.last_row_s = seconds_since(start);
    }
    if (file && !write_failed) {
      try {
        file->write_row(row);
      } catch (const std::exception& e) {
        write_failed = true;
        result.error = std::string("output error: ") + e.what();
        stop = 1;
      }
    }
    if (row.index < rows.size()) rows[row.index] = std::move(row);
    if (job.progress) job.progress({done, failed, todo, seconds_since(start)});
  };
  bool asking = false;  // rank > 0: a request for runs waits for its answer
  CampaignMessage message;
  for (;;) {
    if (const int s = user_stop(); s != 0 && stop.load() == 0) stop = s;
    bool busy = false;
    CampaignRow row;
    // Read `computing` before draining: a row pushed before it turned false is then seen.
    const bool still_computing = computing.load();
    while (queue.pop(row)) {
      busy = true;
      if (rank == 0) {
        take(std::move(row), 0);
      } else {
        transport->send_row(pack_campaign_row(row));
      }
    }
    if (transport != nullptr) {
      while (transport->poll(message)) {
        busy = true;
        switch (message.kind) {
          case CampaignMessage::Kind::row:
            take(unpack_campaign_row(message.row.data(), message.row.size()), message.source);
            break;
          case CampaignMessage::Kind::done:
            ++ranks_done;
            break;
          case CampaignMessage::Kind::request:
            // Stopping (interrupt, write error): none left, so the rank finishes.
            transport->send_runs(message.source, stop.load() != 0 ? std::vector<std::int64_t>{}
                                                                  : runs.take(message.count));
            break;
          case CampaignMessage::Kind::runs:
            asking = false;
            for (const std::int64_t k : message.runs) runs.add(static_cast<std::size_t>(k));
            if (message.runs.empty()) runs.close();
            break;
        }
      }
      if (rank != 0 && !asking && still_computing && stop.load() == 0 && !runs.closed()) {
        if (const std::size_t hungry = runs.hungry(); hungry > 0) {
          transport->request_runs(static_cast<std::int64_t>(hungry));
          asking = true;
          busy = true;
        }
      }
    }
    if (!still_computing) {
      // A rank > 0 leaves once the answer to its last request is in (rank 0 answers until every rank is done).
      if (rank != 0 && !asking) {
        transport->send_done();
        break;
      }
      if (rank == 0 && ranks_done == ranks) break;
    }
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (worker.joinable()) worker.join();
  result.done_now = done;
  result.runs_wall_time_s = seconds_since(start);
  result.interrupted = user_stop() != 0;

  if (rank == 0) {
    if (!write_failed && !result.interrupted && job.keep) {
      try {
        keep_trajectories(c, *file, rows, *job.keep, result.threads, job.interrupt_signal, result);
      } catch (const std::exception& e) {
        write_failed = true;
        result.error = std::string("output error: ") + e.what();
      }
      result.interrupted = user_stop() != 0;
    }
    result.wall_time_s = seconds_since(start);
    if (!write_failed) {
      try {
        file->end_session({result.interrupted ? "interrupted" : "complete", result.threads, ranks, result.wall_time_s});
        file->close();
      } catch (const std::exception& e) {
        write_failed = true;
        result.error = std::string("output error: ") + e.what();
      }
    }
    for (const CampaignRow& r : rows) {
      if (r.status == "complete") ++result.complete;
      else if (r.status == "failed") ++result.failed;
      else ++result.not_run;
    }
    result.rows = std::move(rows);
    if (write_failed) {
      result.exit_code = 1;
    } else if (result.interrupted) {
      result.exit_code = 128 + user_stop();
    } else {
      result.exit_code = result.complete == 0 ? 1 : 0;
      if (result.complete == 0) result.error = "every run failed";
    }
  } else {
    result.wall_time_s = seconds_since(start);
    result.exit_code = result.interrupted ? 128 + user_stop() : 0;
  }
  if (transport != nullptr) transport->finish();
  return result;
}

}  // namespace rlvsim
