#include "core/parallel.hpp"

#include <pthread.h>

#include <algorithm>  // first: a standard header defines __GLIBC__
#include <atomic>
#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace rescue::core {

namespace {
std::atomic<bool> forked_after_teams{false};
void mark_forked_child() {
  forked_after_teams.store(true, std::memory_order_relaxed);
}
}  // namespace

int usable_threads(int threads) {
  if (threads <= 1) return 1;
  // Registered before this process's first team: any fork from now on marks the child
  // (and its own children: the flag is copied). Serial if registering failed.
  static const bool registered = pthread_atfork(nullptr, nullptr, mark_forked_child) == 0;
  return registered && !forked_after_teams.load(std::memory_order_relaxed) ? threads : 1;
}

void keep_freed_memory() {
#ifdef __GLIBC__
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
#endif
}

}  // namespace rescue::core
