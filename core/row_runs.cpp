#include "core/row_runs.hpp"

#include <algorithm>
#include <vector>

namespace rescue::core {
namespace portable {
#include "core/row_kernel.inc"
}  // namespace portable
namespace avx2 {
void multiply_runs(const RowRun* runs, int count, const int* in, const double* v,
                   const double* base, double c, double* out, double* sum);
}  // namespace avx2

namespace {

bool has_avx2() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

bool g_vector = has_avx2();

}  // namespace

void set_vector_rows(bool on) {
  g_vector = on && has_avx2();
}
bool vector_rows() {
  return g_vector;
}

void interleave_run(RowRun run, int* inner, double* value) {
  const int length = run.length, group = kRowLanes * length;
  thread_local std::vector<int> in;    // one group, entry-major (reused: operators are
  thread_local std::vector<double> v;  // built at every network change)
  in.resize(group);
  v.resize(group);
  for (int first = 0; first + kRowLanes <= run.count; first += kRowLanes) {
    for (int l = 0; l < kRowLanes; ++l)
      for (int e = 0; e < length; ++e) {
        in[e * kRowLanes + l] = inner[l * length + e];
        v[e * kRowLanes + l] = value[l * length + e];
      }
    std::copy(in.begin(), in.end(), inner);
    std::copy(v.begin(), v.end(), value);
    inner += group;
    value += group;
  }
}

void multiply_runs(const RowRun* runs, int count, const int* in, const double* v,
                   const double* base, double c, double* out, double* sum) {
  if (g_vector)
    avx2::multiply_runs(runs, count, in, v, base, c, out, sum);
  else
    portable::multiply_runs(runs, count, in, v, base, c, out, sum);
}

}  // namespace rescue::core
