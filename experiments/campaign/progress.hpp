#pragma once
// Campaign progress on a stream (stderr): a redrawn bar with runs done/total, rate and
// ETA when it is a terminal; otherwise a plain line at most every few seconds.
#include <chrono>
#include <cstddef>
#include <cstdio>

namespace rescue::experiments {

class Progress {
 public:
  // `already_done` runs were finished by an earlier session (--resume).
  Progress(std::size_t total, std::size_t already_done, std::FILE* out, bool enabled);

  void advance(std::size_t finished, std::size_t failed);
  void finish();  // the last line

 private:
  using Clock = std::chrono::steady_clock;
  void print(bool last);

  const std::size_t total_, already_done_;
  std::FILE* out_;
  const bool enabled_, terminal_;
  const Clock::time_point start_;
  Clock::time_point last_print_;
  std::size_t done_ = 0, failed_ = 0;
};

}  // namespace rescue::experiments
