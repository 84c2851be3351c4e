// multiply_runs for CPUs with AVX2 (this file alone is compiled with -mavx2; row_runs.cpp
// calls it only where the CPU has AVX2). AVX2 brings no fused multiply-add, so every
// product and sum is rounded as in the portable build.
#include <immintrin.h>

#include "core/row_runs.hpp"

namespace rescue::core::avx2 {
#include "core/row_kernel.inc"
}  // namespace rescue::core::avx2
