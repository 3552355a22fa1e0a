#pragma once
// MPI for `rlvsim montecarlo` only: the CampaignTransport of
// sim/campaign/campaign_driver.h over MPI_COMM_WORLD (OpenMPI, libopenmpi-dev).
//
// When MPI is used. MPI is initialised only by the montecarlo command, and
// only when an MPI launcher started the process: mpirun/mpiexec (OpenMPI:
// OMPI_COMM_WORLD_SIZE; PMIx: PMIX_RANK; MPICH/Hydra, Slurm's PMI: PMI_SIZE)
// sets one of those variables. A plain `rlvsim montecarlo` (and every other
// command, and the test programs, which do not link MPI at all) never calls
// MPI, so it needs no MPI runtime, no network and no singleton start-up.
// Under a launcher with one rank the campaign runs as without it.
//
// Threads: MPI_THREAD_FUNNELED (only the main thread calls MPI; the runs go
// on in worker threads). Waiting is a poll with 2 ms sleeps and a
// non-blocking barrier at the end, so an idle rank does not spin on a core
// the other ranks' runs need.
//
// Messages (point to point, MPI_COMM_WORLD, one tag per CampaignMessage
// kind): rows and "done" to rank 0, requests for runs to rank 0, run indices
// from rank 0. Every send is non-blocking (MPI_Isend; the buffer is kept
// until it completes, checked at each poll and at finish), so two ranks
// sending to each other at once cannot deadlock whatever the message size.
//
// A build without MPI (CMake found none) refuses to run under a launcher,
// with a message, instead of letting every rank write the whole campaign.

#include <memory>

#include "sim/campaign/campaign_driver.h"

namespace rlvsim::app {

/// True when an MPI launcher started this process (see the file comment).
bool launched_by_mpi_launcher();

/// MPI_Init_thread / MPI_Finalize, and the transport over MPI_COMM_WORLD.
class MpiCampaignTransport : public CampaignTransport {
 public:
  /// Initialises MPI; throws std::runtime_error if rlvsim was built without MPI
  /// or MPI cannot give MPI_THREAD_FUNNELED.
  MpiCampaignTransport();
  ~MpiCampaignTransport() override;  ///< MPI_Finalize

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  /// Ranks on this node (MPI_COMM_TYPE_SHARED), to share its cores.
  int local_size() const { return local_size_; }
  void broadcast(std::vector<std::int64_t>& values) override;
  void send_row(const std::vector<char>& bytes) override;
  void request_runs(std::int64_t count) override;
  void send_runs(int to, const std::vector<std::int64_t>& indices) override;
  void send_done() override;
  bool poll(CampaignMessage& message) override;
  void finish() override;
  /// Collective: true on every rank when ok on every rank (a config that one rank cannot read stops all).
  bool all_agree(bool ok);

 private:
  class Outbox;  // the sends in flight (MPI types stay out of this header)
  int rank_ = 0, size_ = 1, local_size_ = 1;
  bool finished_ = false;
  std::unique_ptr<Outbox> outbox_;
};

}  // namespace rlvsim::app
