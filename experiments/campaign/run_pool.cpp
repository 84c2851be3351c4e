#include "experiments/campaign/run_pool.hpp"

#include <algorithm>

namespace rescue::experiments {

RunPool::RunPool(std::vector<std::size_t> runs, int jobs, Work work)
    : runs_(std::move(runs)), work_(std::move(work)) {
  const std::size_t threads = std::min<std::size_t>(std::max(jobs, 1), runs_.size());
  for (std::size_t k = 0; k < threads; ++k) threads_.emplace_back([this] { work_loop(); });
}

RunPool::~RunPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  for (auto& t : threads_) t.join();
}

void RunPool::work_loop() {
  while (true) {
    std::size_t run;
    {
      std::lock_guard lock(mutex_);
      if (stopping_ || next_ == runs_.size()) return;
      run = runs_[next_++];
    }
    try {
      RunRecord record = work_(run);
      std::lock_guard lock(mutex_);
      done_.push_back(std::move(record));
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      stopping_ = true;
    }
    finished_.notify_one();
  }
}

bool RunPool::collect(std::vector<RunRecord>& out, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (collected_ == runs_.size()) return false;
  finished_.wait_for(lock, timeout, [this] { return !done_.empty() || error_; });
  if (error_) std::rethrow_exception(error_);
  collected_ += done_.size();
  for (auto& r : done_) out.push_back(std::move(r));
  done_.clear();
  return true;
}

}  // namespace rescue::experiments
