#pragma once
// A pool of threads working through a list of campaign runs; the one caller thread
// collects the finished records (and alone writes them anywhere).
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "experiments/campaign/record.hpp"

namespace rescue::experiments {

class RunPool {
 public:
  using Work = std::function<RunRecord(std::size_t run)>;

  // Starts min(jobs, runs.size()) threads at once; `work` is called concurrently.
  RunPool(std::vector<std::size_t> runs, int jobs, Work work);
  ~RunPool();  // hands out no further run, waits for the running ones
  RunPool(const RunPool&) = delete;
  RunPool& operator=(const RunPool&) = delete;

  // Appends every finished record to `out`, waiting up to `timeout` for the first one.
  // Returns false once every run has been collected. Rethrows an exception of `work`.
  bool collect(std::vector<RunRecord>& out, std::chrono::milliseconds timeout);

 private:
  void work_loop();

  const std::vector<std::size_t> runs_;
  const Work work_;
  std::mutex mutex_;
  std::condition_variable finished_;
  std::size_t next_ = 0, collected_ = 0;
  bool stopping_ = false;
  std::vector<RunRecord> done_;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace rescue::experiments
