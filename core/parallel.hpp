#pragma once
// How a run spreads its per-step work over threads: an ExecutionSettings value that the
// caller passes with the run (AssemblyOptions -> Simulator -> Propagator and the
// participants, through events::Context::execution()), never a program-wide switch, so two
// runs in one process (two Python threads, a campaign's pool) cannot change each other's.
// Below two sizes work stays on one thread, because waking a thread team for every step
// costs more than small work saves (the sizes were chosen by bench/scale; its README has
// the measurements).
//
// Results never depend on these settings: every parallel loop writes only its own
// iteration's results, and every sum keeps its order, so the bits are the same on one
// thread or many.
namespace rescue::core {

// Steps of systems with at most this many rows run on one thread.
inline constexpr int kDefaultParallelRows = 16384;
// Per-agent work (an agent's observer model, a batch of residual tests) goes parallel
// from this many independent items.
inline constexpr int kParallelItems = 512;

// The worker threads a loop may start in this process: `threads`, or 1 in a child
// forked (Python multiprocessing's "fork") after this process could have started an
// OpenMP team. GNU libgomp's thread pool does not survive fork(): a team in the child
// would wait forever for the parent's threads. One thread gives the same bits (above).
int usable_threads(int threads);

struct ExecutionSettings {
  int threads = 1;  // worker threads of one run (the command line's --threads)
  // Systems of more rows than this split their steps over the threads; 0 splits every
  // parallel loop of the run, however small (tests exercise the parallel paths this way).
  int parallel_rows = kDefaultParallelRows;

  // The threads a step over `rows` rows should use.
  int workers_for_rows(int rows) const {
    return rows > parallel_rows ? usable_threads(threads) : 1;
  }
  // The threads a loop over `items` independent per-agent items should use: `threads`
  // from kParallelItems items (or from any number when parallel_rows is 0), else 1.
  int workers_for_items(int items) const {
    return items >= (parallel_rows < kParallelItems ? parallel_rows : kParallelItems)
               ? usable_threads(threads)
               : 1;
  }
};

// Runs allocate and free the same megabytes again and again. By default glibc hands the
// top of the heap back to the kernel after each run and maps large blocks afresh, so
// every run page-faults its memory in again (a third of Example 1's campaign time), and
// in a process with several threads each unmapping costs every core a TLB shootdown
// (two Example 2 runs on two Python threads took 1.4 times one run; with this, 1.03).
// Keeps freed memory for the next run instead: a tuning of the allocator (no result and
// no setting of any run depends on it), for campaigns and the Python package.
void keep_freed_memory();

// body(i) for every i in [0, n): spread over `workers` threads (OpenMP, dynamic chunks
// of `chunk`) when workers > 1, else a plain loop -- an OpenMP region costs a team set-up
// per call even when it runs on one thread, which a per-sample loop cannot afford.
// Each iteration must write only its own results, so the outcome does not depend on
// the schedule.
template <class Body>
void parallel_for(int n, int workers, int chunk, Body&& body) {
  if (workers <= 1 || n <= 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for num_threads(workers) schedule(dynamic, chunk)
  for (int i = 0; i < n; ++i) body(i);
}

}  // namespace rescue::core
