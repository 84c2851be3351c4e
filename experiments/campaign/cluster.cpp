#include "experiments/campaign/cluster.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef RESCUE_HAVE_MPI
#include <dlfcn.h>
#endif

namespace rescue::experiments {
namespace {

class SingleProcess final : public Cluster {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  int ranks_on_this_node() const override { return 1; }
  int first_failure(bool failed) override { return failed ? 0 : 1; }
  void broadcast(std::string&) override {}
  void send_records(std::string) override {}
  void progress() override {}
  void send_done() override {}
  Message poll(std::string&) override { return Message::none; }
  void release() override {}
  void wait_for_release() override {}
  [[noreturn]] void abort(int status) override { std::_Exit(status); }
};

int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : 0;
}

// Set by Open MPI's mpirun, by MPICH/Hydra and Slurm's PMI-2, and by PMIx launchers.
bool started_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMI_RANK", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

#ifdef RESCUE_HAVE_MPI
std::unique_ptr<Cluster> join_mpi_cluster() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("RESCUE_MPI_MODULE")) candidates.emplace_back(env);
  candidates.emplace_back(RESCUE_MPI_MODULE);
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back((exe.parent_path() / "librescue_mpi.so").string());
  std::string tried;
  for (const auto& path : candidates) {
    // RTLD_GLOBAL: Open MPI's own plugins resolve libmpi's symbols through it.
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!module) {
      tried += std::string(tried.empty() ? "" : "; ") + dlerror();
      continue;
    }
    using Join = Cluster* (*)();
    auto join = reinterpret_cast<Join>(dlsym(module, "rescue_join_mpi_cluster"));
    if (!join) throw std::runtime_error(path + ": no rescue_join_mpi_cluster");
    return std::unique_ptr<Cluster>(join());  // the module stays loaded for the process
  }
  throw std::runtime_error("started by an MPI launcher, but the MPI module could not be loaded (" +
                           tried + "); set RESCUE_MPI_MODULE to librescue_mpi.so");
}
#endif

}  // namespace

std::unique_ptr<Cluster> Cluster::join() {
  if (started_by_mpi_launcher()) {
#ifdef RESCUE_HAVE_MPI
    return join_mpi_cluster();
#else
    if (env_int("OMPI_COMM_WORLD_SIZE") > 1 || env_int("PMI_SIZE") > 1)
      throw std::runtime_error(
          "started by an MPI launcher as several processes, but this rescue was built without "
          "MPI (install an MPI and configure with -DRESCUE_WITH_MPI=ON)");
#endif
  }
  if (env_int("SLURM_STEP_NUM_TASKS") > 1)
    throw std::runtime_error(
        "started by srun as one of " + std::to_string(env_int("SLURM_STEP_NUM_TASKS")) +
        " tasks without MPI: launch with `srun --mpi=pmix` (or --mpi=pmi2) so the tasks form one "
        "MPI job");
  return std::make_unique<SingleProcess>();
}

}  // namespace rescue::experiments
