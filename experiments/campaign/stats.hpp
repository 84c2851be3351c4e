#pragma once
// 95% intervals for campaign summaries: Wilson score intervals for proportions,
// exact Poisson intervals for the mean of a count, Student t intervals for means.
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

// The mean count per run of `total` events over `runs` runs (runs > 0), with the exact
// (Garwood 1936) Poisson interval: [chi2(0.025; 2 total) / 2, chi2(0.975; 2 total + 2) / 2]
// / runs. Never below zero; its lower bound is 0 when total is 0.
Interval poisson95(double total, double runs);

}  // namespace rescue::experiments
