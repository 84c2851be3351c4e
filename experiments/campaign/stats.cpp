#include "experiments/campaign/stats.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

namespace rescue::experiments {

Interval wilson95(double successes, double trials) {
  constexpr double z = 1.959963984540054;  // the 0.975 quantile of the standard normal
  const double p = successes / trials, z2n = z * z / trials;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z / (1 + z2n) * std::sqrt(p * (1 - p) / trials + z2n / (4 * trials));
  // The bounds are exactly 0 and 1 at the extremes; rounding must not move them.
  return {successes <= 0 ? 0.0 : std::max(0.0, centre - half),
          successes >= trials ? 1.0 : std::min(1.0, centre + half)};
}

MeanEstimate student_t95(const std::vector<double>& x) {
  MeanEstimate e;
  e.n = x.size();
  double sum = 0;
  for (double v : x) sum += v;
  e.mean = sum / static_cast<double>(e.n);
  e.ci95 = {e.mean, e.mean};
  if (e.n < 2) return e;
  double ss = 0;
  for (double v : x) ss += (v - e.mean) * (v - e.mean);
  e.sd = std::sqrt(ss / static_cast<double>(e.n - 1));
  const boost::math::students_t t(static_cast<double>(e.n - 1));
  const double half = boost::math::quantile(t, 0.975) * e.sd / std::sqrt(static_cast<double>(e.n));
  e.ci95 = {e.mean - half, e.mean + half};
  return e;
}

Interval poisson95(double total, double runs) {
  const double lo =
      total > 0 ? boost::math::quantile(boost::math::chi_squared(2 * total), 0.025) / 2 : 0.0;
  const double hi = boost::math::quantile(boost::math::chi_squared(2 * total + 2), 0.975) / 2;
  return {lo / runs, hi / runs};
}

}  // namespace rescue::experiments
