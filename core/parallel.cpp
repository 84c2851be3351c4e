#include "core/parallel.hpp"

#include <algorithm>  // first: a standard header defines __GLIBC__
#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace rescue::core {
namespace {

int g_threads = 1;
int g_parallel_rows = kDefaultParallelRows;

}  // namespace

void keep_freed_memory() {
#ifdef __GLIBC__
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
#endif
}

void set_worker_threads(int threads) {
  g_threads = std::max(1, threads);
}
int worker_threads() {
  return g_threads;
}
void set_parallel_rows(int rows) {
  g_parallel_rows = std::max(0, rows);
}
int parallel_rows() {
  return g_parallel_rows;
}

int workers_for_items(int items) {
  return items >= std::min(kParallelItems, g_parallel_rows) ? g_threads : 1;
}

}  // namespace rescue::core
