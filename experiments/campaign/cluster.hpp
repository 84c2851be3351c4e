#pragma once
// The processes that share one campaign: a single process, or the ranks of an MPI job
// (`mpirun -np K` or `srun -n K`). Rank 0 alone writes the results; the other ranks send
// it their finished runs. Only the calling (main) thread uses a Cluster.
#include <memory>
#include <string>

namespace rescue::experiments {

class Cluster {
 public:
  virtual ~Cluster() = default;

  // MPI when the process was started by an MPI launcher and MPI support was built
  // (RESCUE_WITH_MPI), else a single process. Throws std::runtime_error when launched as
  // several processes that cannot talk to each other (a build without MPI, srun without PMI).
  static std::unique_ptr<Cluster> join();

  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual int ranks_on_this_node() const = 0;

  // Collective: the lowest rank that passes failed = true, or size() if none does.
  virtual int first_failure(bool failed) = 0;
  // Collective: rank 0's bytes, on every rank.
  virtual void broadcast(std::string& bytes) = 0;

  // Ranks > 0: finished runs' records (one per line) for rank 0, sent without blocking;
  // progress() moves pending sends on; send_done(), once, ends their runs and returns
  // when everything sent has been received.
  virtual void send_records(std::string lines) = 0;
  virtual void progress() = 0;
  virtual void send_done() = 0;

  // Rank 0: the next message from another rank, if one has arrived.
  enum class Message { none, records, done };
  virtual Message poll(std::string& lines) = 0;

  // Rank 0 releases the other ranks once it has written the outputs; they wait for it
  // without spinning a core.
  // (No wait in this interface spins: Open MPI busy-polls inside blocking calls, which
  // would take a core from the runs.)
  virtual void release() = 0;
  virtual void wait_for_release() = 0;

  // Ends every rank at once (an unexpected failure in the middle of a distributed run).
  [[noreturn]] virtual void abort(int status) = 0;
};

// With MPI built, the MPI transport is the module librescue_mpi.so
// (campaign_cluster_mpi.cpp), loaded only when an MPI launcher started the process: a
// plain `rescue` run does not pay for loading Open MPI. It is looked for at
// $RESCUE_MPI_MODULE, then where the build put it, then beside the executable.

}  // namespace rescue::experiments
