#include "app/campaign_mpi.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <list>
#include <stdexcept>
#include <thread>

#ifdef RLVSIM_HAVE_MPI
// The C API only: OpenMPI's and MPICH's deprecated C++ bindings need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace rlvsim::app {

bool launched_by_mpi_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

#ifdef RLVSIM_HAVE_MPI

namespace {
constexpr int kTagRow = 1;
constexpr int kTagDone = 2;
constexpr int kTagRequest = 3;  // payload: one int64, the runs wanted
constexpr int kTagRuns = 4;     // payload: int64 run indices

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw std::runtime_error(std::string("MPI: ") + what + " failed: " + std::string(text, static_cast<std::size_t>(length)));
  }
}

/// Waits for a non-blocking request, sleeping between tests.
void wait_sleeping(MPI_Request& request) {
  int flag = 0;
  for (;;) {
    MPI_Test(&request, &flag, MPI_STATUS_IGNORE);
    if (flag) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}
}  // namespace

/// Sends in flight: each buffer lives until its MPI_Isend has completed.
class MpiCampaignTransport::Outbox {
 public:
  void send(std::vector<char> bytes, int to, int tag) {
    Send& s = sends_.emplace_back();
    s.bytes = std::move(bytes);
    check(MPI_Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &s.request),
          "MPI_Isend");
  }
  /// Forgets the sends that have completed.
  void collect() {
    for (auto it = sends_.begin(); it != sends_.end();) {
      int flag = 0;
      check(MPI_Test(&it->request, &flag, MPI_STATUS_IGNORE), "MPI_Test");
      it = flag ? sends_.erase(it) : std::next(it);
    }
  }
  void wait_all() {
    for (Send& s : sends_) wait_sleeping(s.request);
    sends_.clear();
  }

 private:
  struct Send {
    std::vector<char> bytes;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  std::list<Send> sends_;  // a list: a send's buffer never moves
};

namespace {
std::vector<char> int64_bytes(const std::vector<std::int64_t>& values) {
  std::vector<char> bytes(values.size() * sizeof(std::int64_t));
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}
}  // namespace

MpiCampaignTransport::MpiCampaignTransport() : outbox_(std::make_unique<Outbox>()) {
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI: the library does not support MPI_THREAD_FUNNELED (needed: the runs use threads)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm local;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
  MPI_Comm_size(local, &local_size_);
  MPI_Comm_free(&local);
}

MpiCampaignTransport::~MpiCampaignTransport() {
  if (!finished_) finish();
  MPI_Finalize();
}

void MpiCampaignTransport::broadcast(std::vector<std::int64_t>& values) {
  std::int64_t count = static_cast<std::int64_t>(values.size());
  MPI_Request request;
  MPI_Ibcast(&count, 1, MPI_INT64_T, 0, MPI_COMM_WORLD, &request);
  wait_sleeping(request);
  values.resize(static_cast<std::size_t>(count));
  if (count == 0) return;
  MPI_Ibcast(values.data(), static_cast<int>(count), MPI_INT64_T, 0, MPI_COMM_WORLD, &request);
  wait_sleeping(request);
}

void MpiCampaignTransport::send_row(const std::vector<char>& bytes) { outbox_->send(bytes, 0, kTagRow); }

void MpiCampaignTransport::request_runs(std::int64_t count) { outbox_->send(int64_bytes({count}), 0, kTagRequest); }

void MpiCampaignTransport::send_runs(int to, const std::vector<std::int64_t>& indices) {
  outbox_->send(int64_bytes(indices), to, kTagRuns);
}

void MpiCampaignTransport::send_done() { outbox_->send({}, 0, kTagDone); }

bool MpiCampaignTransport::poll(CampaignMessage& message) {
  outbox_->collect();
  int flag = 0;
  MPI_Status status;
  check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<char> bytes(static_cast<std::size_t>(count));
  check(MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  message.source = status.MPI_SOURCE;
  message.row.clear();
  message.runs.clear();
  message.count = 0;
  const auto int64s = [&] {
    if (bytes.size() % sizeof(std::int64_t) != 0) {
      throw std::runtime_error("MPI: a campaign message of " + std::to_string(bytes.size()) + " bytes from rank " +
                               std::to_string(status.MPI_SOURCE) + " is not a list of 8-byte integers");
    }
    std::vector<std::int64_t> values(bytes.size() / sizeof(std::int64_t));
    if (!values.empty()) std::memcpy(values.data(), bytes.data(), bytes.size());
    return values;
  };
  switch (status.MPI_TAG) {
    case kTagRow:
      message.kind = CampaignMessage::Kind::row;
      message.row = std::move(bytes);
      break;
    case kTagDone:
      message.kind = CampaignMessage::Kind::done;
      break;
    case kTagRequest: {
      message.kind = CampaignMessage::Kind::request;
      const std::vector<std::int64_t> values = int64s();
      message.count = values.empty() ? 0 : values.front();
      break;
    }
    case kTagRuns:
      message.kind = CampaignMessage::Kind::runs;
      message.runs = int64s();
      break;
    default:
      throw std::runtime_error("MPI: a campaign message with unknown tag " + std::to_string(status.MPI_TAG) +
                               " from rank " + std::to_string(status.MPI_SOURCE));
  }
  return true;
}

bool MpiCampaignTransport::all_agree(bool ok) {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Request request;
  MPI_Iallreduce(&mine, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD, &request);
  wait_sleeping(request);
  return all != 0;
}

void MpiCampaignTransport::finish() {
  if (finished_) return;
  finished_ = true;
  outbox_->wait_all();
  MPI_Request request;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  wait_sleeping(request);
}

#else  // built without MPI

namespace {
[[noreturn]] void no_mpi() {
  throw std::runtime_error(
      "this rlvsim was built without MPI (CMake found no MPI: install libopenmpi-dev and rebuild), but an MPI "
      "launcher started it: run `rlvsim montecarlo` without mpirun, or rebuild");
}
}  // namespace

class MpiCampaignTransport::Outbox {};
MpiCampaignTransport::MpiCampaignTransport() { no_mpi(); }
MpiCampaignTransport::~MpiCampaignTransport() = default;
void MpiCampaignTransport::broadcast(std::vector<std::int64_t>&) { no_mpi(); }
void MpiCampaignTransport::send_row(const std::vector<char>&) { no_mpi(); }
void MpiCampaignTransport::request_runs(std::int64_t) { no_mpi(); }
void MpiCampaignTransport::send_runs(int, const std::vector<std::int64_t>&) { no_mpi(); }
void MpiCampaignTransport::send_done() { no_mpi(); }
bool MpiCampaignTransport::poll(CampaignMessage&) { no_mpi(); }
void MpiCampaignTransport::finish() { no_mpi(); }
bool MpiCampaignTransport::all_agree(bool) { no_mpi(); }

#endif

}  // namespace rlvsim::app
