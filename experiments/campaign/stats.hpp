#pragma once
// 95% intervals for campaign summaries: Wilson score intervals for proportions,
// Student t intervals for means.
#include <cstddef>
#include <vector>

namespace rescue::experiments {

struct Interval {
  double lo = 0, hi = 0;
};

// Wilson score interval of successes / trials (trials > 0).
Interval wilson95(double successes, double trials);

struct MeanEstimate {
  std::size_t n = 0;
  double mean = 0, sd = 0;  // sample standard deviation (n - 1); 0 when n < 2
  Interval ci95;            // mean +- t_{0.975, n-1} sd / sqrt(n); [mean, mean] when n < 2
};

MeanEstimate student_t95(const std::vector<double>& samples);  // samples non-empty

}  // namespace rescue::experiments
