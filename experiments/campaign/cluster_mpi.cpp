// The MPI ranks of a campaign (built only with RESCUE_HAVE_MPI). Only the main thread
// calls MPI (MPI_THREAD_FUNNELED). Point-to-point traffic is non-blocking and completed by
// testing between short sleeps, and the other waits poll with sleeps too, because Open MPI
// spins a core inside blocking calls (a blocking send of a record above the eager limit
// spun until rank 0 received it) and the cores belong to the runs.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <list>
#include <stdexcept>
#include <thread>

#include "experiments/campaign/cluster.hpp"

namespace rescue::experiments {
namespace {

enum Tag : int { kRecords = 1, kDone = 2, kRelease = 3 };
constexpr auto kIdle = std::chrono::milliseconds(2);
constexpr auto kTransferPoll = std::chrono::microseconds(50);

class MpiCluster final : public Cluster {
 public:
  MpiCluster() {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      int provided = 0;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Init_thread failed");
      owns_mpi_ = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &node_size_);
    MPI_Comm_free(&node);
  }
  ~MpiCluster() override {
    if (owns_mpi_) MPI_Finalize();
  }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int ranks_on_this_node() const override { return node_size_; }

  int first_failure(bool failed) override {
    int mine = failed ? rank_ : size_, first = size_;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return first;
  }

  void broadcast(std::string& bytes) override {
    std::uint64_t n = bytes.size();
    MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    bytes.resize(n);
    for (std::uint64_t at = 0; at < n; at += kChunk)
      MPI_Bcast(bytes.data() + at, static_cast<int>(std::min<std::uint64_t>(kChunk, n - at)),
                MPI_CHAR, 0, MPI_COMM_WORLD);
  }

  void send_records(std::string lines) override {
    if (lines.size() > static_cast<std::size_t>(INT32_MAX))
      throw std::runtime_error("more than 2 GiB of run records in one message to rank 0");
    start_send(std::move(lines), kRecords);
  }

  void progress() override {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      it = done ? pending_.erase(it) : std::next(it);
    }
  }

  void send_done() override {
    start_send(std::string(), kDone);
    while (!pending_.empty()) {
      progress();
      if (!pending_.empty()) std::this_thread::sleep_for(kIdle);
    }
  }

  Message poll(std::string& lines) override {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) return Message::none;
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    lines.resize(static_cast<std::size_t>(count));
    MPI_Request request;
    MPI_Irecv(lines.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
              &request);
    wait(request);
    return status.MPI_TAG == kDone ? Message::done : Message::records;
  }

  void release() override {
    for (int r = 1; r < size_; ++r) MPI_Send(nullptr, 0, MPI_CHAR, r, kRelease, MPI_COMM_WORLD);
  }

  void wait_for_release() override {
    int arrived = 0;
    while (!arrived) {
      MPI_Iprobe(0, kRelease, MPI_COMM_WORLD, &arrived, MPI_STATUS_IGNORE);
      if (!arrived) std::this_thread::sleep_for(kIdle);
    }
    MPI_Recv(nullptr, 0, MPI_CHAR, 0, kRelease, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }

  [[noreturn]] void abort(int status) override {
    MPI_Abort(MPI_COMM_WORLD, status);
    std::_Exit(status);
  }

 private:
  struct PendingSend {
    std::string bytes;  // must outlive the send
    MPI_Request request;
  };

  void start_send(std::string bytes, int tag) {
    auto& p = pending_.emplace_back(PendingSend{std::move(bytes), MPI_REQUEST_NULL});
    MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD,
              &p.request);
  }

  // Completes a request, testing it between short sleeps.
  static void wait(MPI_Request& request) {
    for (int done = 0;;) {
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
      if (done) return;
      std::this_thread::sleep_for(kTransferPoll);
    }
  }

  static constexpr std::uint64_t kChunk = 1u << 30;
  std::list<PendingSend> pending_;
  int rank_ = 0, size_ = 1, node_size_ = 1;
  bool owns_mpi_ = false;
};

}  // namespace

}  // namespace rescue::experiments

// The entry point Cluster::join() looks up after loading this module.
extern "C" rescue::experiments::Cluster* rescue_join_mpi_cluster() {
  return new rescue::experiments::MpiCluster();
}
