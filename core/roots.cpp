#include "core/roots.hpp"

#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>

namespace rescue::core {

double bracketed_root(const std::function<double(double)>& f, double a, double b, double fa,
                      double fb, double tolerance) {
  if (fa == 0) return a;
  if (fb == 0) return b;
  std::uintmax_t iterations = 100;
  auto close_enough = [tolerance](double lo, double hi) { return std::abs(hi - lo) <= tolerance; };
  auto [lo, hi] = boost::math::tools::toms748_solve(f, a, b, fa, fb, close_enough, iterations);
  // The crossing lies in [lo, hi]: report the upper end, the first instant past the root.
  return hi;
}

std::optional<double> first_sign_change(const std::function<double(double)>& f, double a, double b,
                                        int pieces, double tolerance) {
  double fa = f(a);
  const bool positive = fa > 0;
  double lo = a;
  for (int k = 1; k <= pieces; ++k) {
    const double hi = (k == pieces) ? b : a + (b - a) * k / pieces;
    const double fh = f(hi);
    if ((fh > 0) != positive || fh == 0) return bracketed_root(f, lo, hi, fa, fh, tolerance);
    lo = hi;
    fa = fh;
  }
  return std::nullopt;
}

}  // namespace rescue::core
