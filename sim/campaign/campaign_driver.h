#pragma once
// Runs a Monte Carlo campaign into its file (`rlvsim montecarlo`): creates the
// campaign file, or resumes it, does the runs on this process's threads and,
// through a CampaignTransport, on other processes (MPI ranks, app/campaign_mpi.h),
// writes each row as it finishes, and keeps the trajectories asked for.
//
// Several processes. Process (rank) 0 owns the file. It decides the runs to
// do (all, or the "not run" rows of a resumed file) and sends the list to
// every rank. The runs are then dealt on demand: rank r starts with the run
// at position r of the list, kept for it (so with at least K runs every one
// of the K ranks does one), and whenever one of its worker threads is idle its main
// thread asks rank 0 for as many runs as it has idle threads; rank 0 answers
// with up to that many from the front of what is left, or with none, which
// tells the rank to finish. Rank 0's own threads take their runs from the
// same list directly. A rank's threads run with run_campaign and
// CampaignOptions::next_run; each row goes to rank 0 as it finishes, and rank
// 0 writes every row, its own and the others', as it arrives. No rank idles
// while runs remain, except for the few milliseconds of a request (the main
// threads poll every 2 ms); at the end a rank idles at most the rest of one
// run. A row depends on (config, spec, run index) alone, so the file is
// bit-identical (apart from wall times) whatever K, the threads per rank and
// which rank did which run. CampaignJobResult::shares says which rank did how
// many runs in how much time (docs/performance.md has measured shares).
//
// Kept runs (--keep N): after the runs, rank 0 flies the nominal config and
// the runs of choose_kept_runs (sim/campaign/campaign.h) again with a recorder, on its
// threads, and writes them under /trajectories (sim/campaign/campaign_file.h). A kept
// run's row must equal its campaign row bit for bit (a check of
// reproducibility); a difference is reported in CampaignJobResult::warnings.
// On resume, runs already under /trajectories are not flown again.
//
// Steps (run_campaign_job): rank 0 plans (creates or resumes the file and
// lists the "not run" rows), every rank gets the plan (an exit code of its
// own and the run indices), the runs are dealt and their rows written as
// they come, then rank 0 keeps the trajectories, ends the session and tallies
// the rows by status.
//
// Interrupts: when *interrupt_signal becomes non-zero (Ctrl-C; mpirun
// forwards SIGINT/SIGTERM to every rank), no run starts, running ones stop
// between two steps as "not run" rows, nothing is kept, and the file is
// closed with campaign_status "interrupted": --resume goes on from there.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/campaign/campaign.h"

namespace rlvsim {

/// A message between rank 0 and another rank (CampaignTransport::poll).
struct CampaignMessage {
  enum class Kind {
    row,      ///< to rank 0: a finished row, `row` (pack_campaign_row)
    done,     ///< to rank 0: the sender sends no more messages
    request,  ///< to rank 0: the sender wants `count` more runs
    runs,     ///< from rank 0: run indices to do, `runs`; empty: none left, finish
  };
  Kind kind = Kind::row;
  int source = 0;  ///< the sending rank
  std::vector<char> row;
  std::vector<std::int64_t> runs;
  std::int64_t count = 0;
};

/// Message passing between the processes of a campaign; rank 0 deals the
/// runs and writes. Without one, the campaign runs in this process alone.
/// Only one thread of a process calls it. Sends do not wait for the receiver.
class CampaignTransport {
 public:
  virtual ~CampaignTransport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Collective: rank 0's values on every rank.
  virtual void broadcast(std::vector<std::int64_t>& values) = 0;
  /// Rank > 0: a finished row (pack_campaign_row) to rank 0.
  virtual void send_row(const std::vector<char>& bytes) = 0;
  /// Rank > 0: asks rank 0 for `count` more runs (answered by a `runs` message).
  virtual void request_runs(std::int64_t count) = 0;
  /// Rank 0: run indices for rank `to` (empty: none left).
  virtual void send_runs(int to, const std::vector<std::int64_t>& indices) = 0;
  /// Rank > 0: this rank sends no more messages.
  virtual void send_done() = 0;
  /// A message to this rank if one is waiting (never blocks).
  virtual bool poll(CampaignMessage& message) = 0;
  /// Collective end of the campaign; waits without spinning.
  virtual void finish() = 0;
};

/// What one rank did in this session, as rank 0 saw it.
struct CampaignRankShare {
  std::size_t runs = 0;     ///< rows finished ("complete" or "failed")
  double busy_s = 0.0;      ///< [s] the sum of their wall times
  double last_row_s = 0.0;  ///< [s] when its last row reached rank 0, since the session's start
};

struct CampaignJob {
  std::string output;                 ///< campaign HDF5 file
  bool resume = false;                ///< go on with the "not run" rows of output
  std::optional<std::size_t> keep;    ///< keep the nominal and this many runs' trajectories
  nlohmann::json limits = nullptr;    ///< limits attribute (io/campaign_report.h); null: none ("[]"), or the file's on resume
  long runs = 0;                      ///< 0: the spec's runs
  int threads = 0;                    ///< per rank; 0: every core
  /// Rank 0: after each row is written, with the counts of this session.
  std::function<void(const CampaignProgress&)> progress;
  const std::atomic<int>* interrupt_signal = nullptr;
};

struct CampaignJobResult {
  int exit_code = 0;  ///< 0 written, 1 output error or every run failed, 2 resume refused, 128 + signal interrupted
  std::string error;  ///< for exit codes 1 and 2 (rank 0)
  std::vector<CampaignRow> rows;  ///< rank 0: every row of the file at the end
  std::size_t done_now = 0;       ///< runs done in this session (all ranks)
  std::size_t complete = 0, failed = 0, not_run = 0;  ///< over every row
  bool interrupted = false;
  int threads = 1, ranks = 1;
  double wall_time_s = 0.0;       ///< [s] this session
  std::vector<std::string> kept;  ///< names under /trajectories written now
  std::vector<CampaignRankShare> shares;  ///< rank 0: one per rank, of the runs done now
  double runs_wall_time_s = 0.0;  ///< [s] rank 0: until every rank finished its runs (before --keep)
  std::vector<std::string> warnings;
};

/// Runs the job (see the file comment). Every rank calls it with the same campaign and job.
CampaignJobResult run_campaign_job(const Campaign& campaign, const CampaignJob& job,
                                   CampaignTransport* transport = nullptr);

}  // namespace rlvsim
