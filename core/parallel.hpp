#pragma once
// body(i) for every i in [0, n): spread over `workers` threads (OpenMP, dynamic chunks
// of `chunk`) when workers > 1, else a plain loop -- an OpenMP region costs a team set-up
// per call even when it runs on one thread, which a per-sample loop cannot afford.
// Each iteration must write only its own results, so the outcome does not depend on
// the schedule.
namespace rescue::core {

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
