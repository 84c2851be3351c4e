#include "experiments/campaign/progress.hpp"

#include <unistd.h>

#include <string>

namespace rescue::experiments {
namespace {

constexpr auto kTerminalInterval = std::chrono::milliseconds(200);
constexpr auto kLogInterval = std::chrono::seconds(5);
constexpr int kBarWidth = 30;

std::string duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::size_t total, std::size_t already_done, std::FILE* out, bool enabled)
    : total_(total),
      already_done_(already_done),
      out_(out),
      enabled_(enabled),
      terminal_(enabled && ::isatty(::fileno(out))),
      start_(Clock::now()),
      last_print_(start_) {}

void Progress::advance(std::size_t finished, std::size_t failed) {
  done_ += finished;
  failed_ += failed;
  const auto now = Clock::now();
  if (now - last_print_ >= (terminal_ ? kTerminalInterval : kLogInterval)) print(false);
}

void Progress::finish() {
  print(true);
}

void Progress::print(bool last) {
  if (!enabled_) return;
  last_print_ = Clock::now();
  const double elapsed = std::chrono::duration<double>(last_print_ - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0;
  const std::size_t all_done = already_done_ + done_;
  const std::size_t left = total_ - all_done;
  const std::string eta = rate > 0 ? duration(static_cast<double>(left) / rate) : "?";
  const std::string failed = failed_ ? ", " + std::to_string(failed_) + " failed" : "";
  if (terminal_) {
    const int filled = total_ ? static_cast<int>(kBarWidth * all_done / total_) : kBarWidth;
    std::fprintf(out_, "\r[%s%s] %zu/%zu runs%s  %.1f runs/s  %s %s   ",
                 std::string(filled, '#').c_str(), std::string(kBarWidth - filled, '.').c_str(),
                 all_done, total_, failed.c_str(), rate, last ? "took" : "ETA",
                 last ? duration(elapsed).c_str() : eta.c_str());
    if (last) std::fputc('\n', out_);
  } else if (last) {
    std::fprintf(out_, "rescue campaign: %zu/%zu runs done%s, %zu in this session in %.1f s\n",
                 all_done, total_, failed.c_str(), done_, elapsed);
  } else {
    std::fprintf(out_, "rescue campaign: %zu/%zu runs%s, %.1f runs/s, ETA %s\n", all_done, total_,
                 failed.c_str(), rate, eta.c_str());
  }
  std::fflush(out_);
}

}  // namespace rescue::experiments
