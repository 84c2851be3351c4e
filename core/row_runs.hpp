#pragma once
// The sparse product at the heart of the Taylor steps: rows stored by their number of
// entries, in runs of one length, and inside a run kRowLanes rows side by side (their
// e-th entries adjacent), so that one vector instruction advances kRowLanes rows' dot
// products at once (the SELL-C layout of Kreutzer et al. 2014, "A unified sparse matrix
// data format for efficient general sparse matrix-vector multiplication on modern
// processors with wide SIMD units"). Each row is still summed alone, from 0, in its own
// entries' order, so the result is bit-identical to a row-by-row product, with or
// without the vector unit.
#include <cstddef>

namespace rescue::core {

// `count` consecutive stored rows of `length` entries each.
struct RowRun {
  int length = 0, count = 0;
};

// Rows multiplied side by side (one AVX2 register of doubles).
inline constexpr int kRowLanes = 4;

// Lays out one run whose entries are stored row after row at `inner` and `value`: each
// full group of kRowLanes rows entry-major (row l's e-th entry at e * kRowLanes + l of
// its group), the last count % kRowLanes rows left row after row.
void interleave_run(RowRun run, int* inner, double* value);

// For every stored row r of the runs: t = c (row r . base), out[r] = t, sum[r] += t.
// `in` and `v` hold the runs' entries, one run after another, as interleave_run lays
// them out.
void multiply_runs(const RowRun* runs, int count, const int* in, const double* v,
                   const double* base, double c, double* out, double* sum);

// Whether multiply_runs uses the CPU's vector gathers (AVX2), on by default where the
// CPU has them. Tests turn it off to check that both give the same bits.
void set_vector_rows(bool on);
bool vector_rows();

}  // namespace rescue::core
