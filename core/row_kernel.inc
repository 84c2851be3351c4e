// multiply_runs's body, compiled once per instruction set: row_runs.cpp (portable) and
// row_runs_avx2.cpp (-mavx2) include it inside a namespace of their own, and it uses no
// inline function from elsewhere, so no code built for AVX2 can stand in for portable
// code at link time. Needs RowRun and kRowLanes (core/row_runs.hpp).

// A row length known at compile time: its loops unroll, with no exit to mispredict.
template <int L>
struct Fixed {
  constexpr operator int() const { return L; }
};

// One group of kRowLanes rows of `length` entries, laid out entry-major.
template <class Length>
inline void lanes_of(Length length, const int* in, const double* v, const double* base, double c,
                     double* out, double* sum) {
#ifdef __AVX2__
  static_assert(kRowLanes == 4, "one __m256d per group");
  // Four scalar loads, not a gather: AMD's gathers are slower than the loads they
  // replace (0.56 against 0.27 ns a product measured here).
  __m256d s = _mm256_setzero_pd();
  for (int e = 0; e < length; ++e) {
    const int* at = in + kRowLanes * e;
    const __m256d b = _mm256_set_pd(base[at[3]], base[at[2]], base[at[1]], base[at[0]]);
    s = _mm256_add_pd(s, _mm256_mul_pd(_mm256_loadu_pd(v + kRowLanes * e), b));
  }
  const __m256d t = _mm256_mul_pd(_mm256_set1_pd(c), s);
  _mm256_storeu_pd(out, t);
  _mm256_storeu_pd(sum, _mm256_add_pd(_mm256_loadu_pd(sum), t));
#else
  double s[kRowLanes] = {};
  for (int e = 0; e < length; ++e)
    for (int l = 0; l < kRowLanes; ++l) s[l] += v[kRowLanes * e + l] * base[in[kRowLanes * e + l]];
  for (int l = 0; l < kRowLanes; ++l) {
    const double t = c * s[l];
    out[l] = t;
    sum[l] += t;
  }
#endif
}

// `count` rows of `length` entries: the full groups side by side, then the rest one by
// one, each summed from 0 in its own entries' order.
template <class Length>
inline void rows_of(Length length, int count, const int* in, const double* v, const double* base,
                    double c, double* out, double* sum) {
  int q = 0;
  for (; q + kRowLanes <= count; q += kRowLanes) {
    lanes_of(length, in, v, base, c, out + q, sum + q);
    in += kRowLanes * length;
    v += kRowLanes * length;
  }
  for (; q < count; ++q, in += length, v += length) {
    double s = 0;
    for (int e = 0; e < length; ++e) s += v[e] * base[in[e]];
    const double t = c * s;
    out[q] = t;
    sum[q] += t;
  }
}

inline void run_of_rows(int length, int count, const int* in, const double* v, const double* base,
                        double c, double* out, double* sum) {
  switch (length) {
#define RESCUE_ROWS_OF(L) \
  case L:                 \
    return rows_of(Fixed<L>{}, count, in, v, base, c, out, sum);
    RESCUE_ROWS_OF(1)
    RESCUE_ROWS_OF(2)
    RESCUE_ROWS_OF(3)
    RESCUE_ROWS_OF(4)
    RESCUE_ROWS_OF(5)
    RESCUE_ROWS_OF(6)
    RESCUE_ROWS_OF(7)
    RESCUE_ROWS_OF(8)
    RESCUE_ROWS_OF(9)
    RESCUE_ROWS_OF(10)
    RESCUE_ROWS_OF(11)
    RESCUE_ROWS_OF(12)
    RESCUE_ROWS_OF(13)
    RESCUE_ROWS_OF(14)
    RESCUE_ROWS_OF(15)
    RESCUE_ROWS_OF(16)
#undef RESCUE_ROWS_OF
    default:
      return rows_of(length, count, in, v, base, c, out, sum);
  }
}

void multiply_runs(const RowRun* runs, int count, const int* in, const double* v,
                   const double* base, double c, double* out, double* sum) {
  for (int g = 0; g < count; ++g) {
    const int length = runs[g].length, rows = runs[g].count;
    run_of_rows(length, rows, in, v, base, c, out, sum);
    in += length * rows;
    v += length * rows;
    out += rows;
    sum += rows;
  }
}
