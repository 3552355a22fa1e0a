// On-demand dealing of a campaign's runs to several processes
// (sim/campaign/campaign_driver.h), with the ranks as threads of this test: an
// in-process CampaignTransport (ThreadTransport) carries the messages MPI
// would (app/campaign_mpi.h carries the same ones between processes; its
// end-to-end test is tests/app/montecarlo_cli_test.cpp). Point-mass WBRV
// mission, a run about 0.5-1 s. Truths:
//   - 2 ranks x 1 thread and 3 ranks x 2 threads write the file one process
//     with 1 thread writes, bit for bit (every /runs dataset but wall times):
//     a row depends on (config, spec, run index) alone, not on who ran it;
//   - each rank does at least one run when there are at least as many runs
//     as ranks (rank r starts with run position r, kept for it), and the
//     shares add up to the runs;
//   - the dealing is on demand: while rank 1 gets no answer to its requests
//     (held back here until every row is written), rank 0 does every other
//     run itself, N - 1 of N (dealing by position would give it N / 2 and
//     never finish);
//   - fewer runs than ranks: the rank without a run finishes (rank 0 does
//     not give its own first run away), the file is complete;
//   - an interrupt on every rank (as mpirun forwards Ctrl-C) after the first
//     row ends with exit code 130 and status "interrupted", and --resume in
//     one process completes it to the uninterrupted file, bit for bit.

#include <doctest/doctest.h>

#include <atomic>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "io/campaign_reader.h"
#include "io/config_reader.h"
#include "sim/campaign/campaign.h"
#include "sim/campaign/campaign_driver.h"
#include "tests/campaign_compare.h"
#include "tests/test_temp_dir.h"

namespace rlvsim {
namespace {

const std::string kDataDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

Campaign point_mass_campaign(int runs) {
  nlohmann::json config = read_json_file(kDataDir + "/mission.json");
  config["dynamics"] = "point_mass";
  const nlohmann::json d = nlohmann::json::parse(R"({"runs": )" + std::to_string(runs) + R"(, "base_seed": 31,
    "parameters": [
      {"path": "/mission/separation_dynamic_pressure_Pa", "distribution": "normal", "mean": 1.0, "sigma": 0.05, "mode": "scale"},
      {"path": "/mission/launch_azimuth_rad", "distribution": "normal", "mean": 0.0, "sigma": 0.003, "mode": "offset"}]})");
  return make_campaign(config, kDataDir, parse_dispersion(ConfigNode(d, "/dispersion")));
}

using rlvsim::test::check_same_runs;
using rlvsim::test::same_bits;

/// The messages between K ranks that are threads of this process: an inbox
/// per rank, rank 0's broadcast values and a barrier. Requests from the rank
/// given to hold_requests_from wait, undelivered, until release().
class ThreadNetwork {
 public:
  explicit ThreadNetwork(int size) : size_(size), inboxes_(static_cast<std::size_t>(size)) {}
  int size() const { return size_; }

  void post(int to, CampaignMessage message) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (to == 0 && message.kind == CampaignMessage::Kind::request && message.source == held_source_) {
      held_.push_back(std::move(message));
    } else {
      inboxes_[static_cast<std::size_t>(to)].push_back(std::move(message));
    }
  }
  bool take(int rank, CampaignMessage& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& inbox = inboxes_[static_cast<std::size_t>(rank)];
    if (inbox.empty()) return false;
    message = std::move(inbox.front());
    inbox.pop_front();
    return true;
  }
  void hold_requests_from(int rank) {
    std::lock_guard<std::mutex> lock(mutex_);
    held_source_ = rank;
  }
  void release() {
    std::lock_guard<std::mutex> lock(mutex_);
    held_source_ = -1;
    for (CampaignMessage& m : held_) inboxes_[0].push_back(std::move(m));
    held_.clear();
  }
  std::size_t held() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return held_.size();
  }
  void broadcast(int rank, std::vector<std::int64_t>& values) {
    std::unique_lock<std::mutex> lock(mutex_);
    const int round = ++broadcasts_[rank];
    if (rank == 0) {
      published_[round] = values;
      changed_.notify_all();
    } else {
      changed_.wait(lock, [&] { return published_.count(round) != 0; });
      values = published_[round];
    }
  }
  void barrier() {
    std::unique_lock<std::mutex> lock(mutex_);
    const int generation = generation_;
    if (++arrived_ == size_) {
      arrived_ = 0;
      ++generation_;
      changed_.notify_all();
    } else {
      changed_.wait(lock, [&] { return generation_ != generation; });
    }
  }

 private:
  const int size_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::deque<CampaignMessage>> inboxes_;
  std::vector<CampaignMessage> held_;
  int held_source_ = -1;
  std::map<int, int> broadcasts_;
  std::map<int, std::vector<std::int64_t>> published_;
  int arrived_ = 0, generation_ = 0;
};

/// One rank's CampaignTransport over a ThreadNetwork.
class ThreadTransport : public CampaignTransport {
 public:
  ThreadTransport(ThreadNetwork& network, int rank) : network_(network), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return network_.size(); }
  void broadcast(std::vector<std::int64_t>& values) override { network_.broadcast(rank_, values); }
  void send_row(const std::vector<char>& bytes) override {
    CampaignMessage m = from_me(CampaignMessage::Kind::row);
    m.row = bytes;
    network_.post(0, std::move(m));
  }
  void request_runs(std::int64_t count) override {
    CampaignMessage m = from_me(CampaignMessage::Kind::request);
    m.count = count;
    network_.post(0, std::move(m));
  }
  void send_runs(int to, const std::vector<std::int64_t>& indices) override {
    CampaignMessage m = from_me(CampaignMessage::Kind::runs);
    m.runs = indices;
    network_.post(to, std::move(m));
  }
  void send_done() override { network_.post(0, from_me(CampaignMessage::Kind::done)); }
  bool poll(CampaignMessage& message) override { return network_.take(rank_, message); }
  void finish() override { network_.barrier(); }

 private:
  CampaignMessage from_me(CampaignMessage::Kind kind) const {
    CampaignMessage m;
    m.kind = kind;
    m.source = rank_;
    return m;
  }
  ThreadNetwork& network_;
  const int rank_;
};

/// Runs the job on `ranks` ranks (threads here); rank 0's result.
CampaignJobResult run_on_ranks(const Campaign& c, const CampaignJob& job, ThreadNetwork& network) {
  std::vector<CampaignJobResult> results(static_cast<std::size_t>(network.size()));
  std::vector<std::thread> ranks;
  for (int r = 0; r < network.size(); ++r) {
    ranks.emplace_back([&, r] {
      ThreadTransport transport(network, r);
      results[static_cast<std::size_t>(r)] = run_campaign_job(c, job, &transport);
    });
  }
  for (auto& t : ranks) t.join();
  for (int r = 1; r < network.size(); ++r) {
    INFO("rank " << r);
    CHECK(results[static_cast<std::size_t>(r)].exit_code == results[0].exit_code);
  }
  return results[0];
}

std::size_t total_runs(const CampaignJobResult& r) {
  std::size_t sum = 0;
  for (const CampaignRankShare& s : r.shares) sum += s.runs;
  return sum;
}

}  // namespace

TEST_CASE("runs dealt on demand to ranks and threads give the rows of one thread, bit for bit") {
  const Campaign c = point_mass_campaign(5);
  CampaignJob job;
  job.threads = 1;
  job.output = (test::temp_dir() / "dealt_serial.h5").string();
  const CampaignJobResult serial = run_campaign_job(c, job);
  REQUIRE(serial.exit_code == 0);
  REQUIRE(serial.complete == 5);
  REQUIRE(serial.shares.size() == 1);
  CHECK(serial.shares[0].runs == 5);

  SUBCASE("2 ranks x 1 thread") {
    ThreadNetwork network(2);
    job.output = (test::temp_dir() / "dealt_2x1.h5").string();
    const CampaignJobResult r = run_on_ranks(c, job, network);
    REQUIRE(r.exit_code == 0);
    CHECK(r.ranks == 2);
    CHECK(r.complete == 5);
    CHECK(r.done_now == 5);
    REQUIRE(r.shares.size() == 2);
    CHECK(r.shares[0].runs >= 1);
    CHECK(r.shares[1].runs >= 1);
    CHECK(total_runs(r) == 5);
    check_same_runs((test::temp_dir() / "dealt_serial.h5").string(), job.output);
    CHECK(CampaignReader(job.output).attribute_double("ranks") == 2.0);
  }
  SUBCASE("3 ranks x 2 threads") {
    ThreadNetwork network(3);
    job.threads = 2;
    job.output = (test::temp_dir() / "dealt_3x2.h5").string();
    const CampaignJobResult r = run_on_ranks(c, job, network);
    REQUIRE(r.exit_code == 0);
    CHECK(r.complete == 5);
    REQUIRE(r.shares.size() == 3);
    for (const CampaignRankShare& s : r.shares) CHECK(s.runs >= 1);
    CHECK(total_runs(r) == 5);
    check_same_runs((test::temp_dir() / "dealt_serial.h5").string(), job.output);
  }
}

TEST_CASE("a rank that gets no answer leaves the other runs to rank 0 (dealing on demand, not by position)") {
  const Campaign c = point_mass_campaign(4);
  ThreadNetwork network(2);
  network.hold_requests_from(1);
  CampaignJob job;
  job.threads = 1;
  job.output = (test::temp_dir() / "dealt_held.h5").string();
  // Rank 1's requests are delivered once every row is written, i.e. after rank 0 has done all the others.
  job.progress = [&](const CampaignProgress& p) {
    if (p.done == p.total) network.release();
  };
  const CampaignJobResult r = run_on_ranks(c, job, network);
  REQUIRE(r.exit_code == 0);
  CHECK(r.complete == 4);
  REQUIRE(r.shares.size() == 2);
  CHECK(r.shares[0].runs == 3);
  CHECK(r.shares[1].runs == 1);
  CHECK(network.held() == 0);

  CampaignJob serial = job;
  serial.progress = nullptr;
  serial.output = (test::temp_dir() / "dealt_held_serial.h5").string();
  REQUIRE(run_campaign_job(c, serial).exit_code == 0);
  check_same_runs(serial.output, job.output);
}

TEST_CASE("fewer runs than ranks: the rank without a run finishes and the file is complete") {
  const Campaign c = point_mass_campaign(2);
  ThreadNetwork network(3);
  CampaignJob job;
  job.threads = 1;
  job.output = (test::temp_dir() / "dealt_few.h5").string();
  const CampaignJobResult r = run_on_ranks(c, job, network);
  REQUIRE(r.exit_code == 0);
  CHECK(r.complete == 2);
  REQUIRE(r.shares.size() == 3);
  CHECK(r.shares[2].runs == 0);
  CHECK(total_runs(r) == 2);
  CHECK(CampaignReader(job.output).strings("status") == std::vector<std::string>(2, "complete"));
}

TEST_CASE("an interrupt on every rank stops the dealt campaign; --resume in one process completes it bit for bit") {
  const Campaign c = point_mass_campaign(6);
  std::atomic<int> interrupt{0};
  ThreadNetwork network(2);
  CampaignJob job;
  job.threads = 1;
  job.output = (test::temp_dir() / "dealt_interrupted.h5").string();
  job.interrupt_signal = &interrupt;
  job.progress = [&](const CampaignProgress& p) {
    if (p.done >= 1) interrupt = 2;  // SIGINT, on every rank at once
  };
  const CampaignJobResult r = run_on_ranks(c, job, network);
  CHECK(r.exit_code == 130);
  CHECK(r.interrupted);
  CHECK(r.done_now >= 1);
  CHECK(r.done_now < 6);
  CHECK(CampaignReader(job.output).attribute_string("campaign_status") == "interrupted");

  CampaignJob resume;
  resume.threads = 2;
  resume.resume = true;
  resume.output = job.output;
  const CampaignJobResult resumed = run_campaign_job(c, resume);
  REQUIRE(resumed.exit_code == 0);
  CHECK(resumed.done_now == 6 - r.done_now);
  CampaignJob whole;
  whole.threads = 1;
  whole.output = (test::temp_dir() / "dealt_whole.h5").string();
  REQUIRE(run_campaign_job(c, whole).exit_code == 0);
  check_same_runs(whole.output, job.output);
}

}  // namespace rlvsim
