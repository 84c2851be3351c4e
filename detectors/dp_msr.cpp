#include "detectors/dp_msr.hpp"

#include <algorithm>

namespace rescue::detectors {

std::vector<int> msr_kept(double own, const std::vector<int>& neighbours,
                          const std::vector<double>& value, int F) {
  std::vector<int> above, below, kept;
  for (int j : neighbours) {
    if (value[j] > own)
      above.push_back(j);
    else if (value[j] < own)
      below.push_back(j);
    else
      kept.push_back(j);
  }
  // Drop the F largest above and the F smallest below (ties by id, which cannot
  // change the input: tied values contribute equally).
  std::sort(above.begin(), above.end(),
            [&](int a, int b) { return value[a] != value[b] ? value[a] > value[b] : a < b; });
  std::sort(below.begin(), below.end(),
            [&](int a, int b) { return value[a] != value[b] ? value[a] < value[b] : a < b; });
  for (std::size_t k = static_cast<std::size_t>(F); k < above.size(); ++k) kept.push_back(above[k]);
  for (std::size_t k = static_cast<std::size_t>(F); k < below.size(); ++k) kept.push_back(below[k]);
  std::sort(kept.begin(), kept.end());
  return kept;
}

void DpMsrDefence::start(events::Context& c) {
  c.schedule(0, events::Phase::sample, &DpMsrDefence::control_sample, this);
}

void DpMsrDefence::control_sample(events::Context& c) {
  const auto& spec = c.spec();
  const int n = spec.agents();
  std::vector<double> p(n);
  // In R^d each axis is trimmed on its own (the coordinate-wise MSR of LeBlanc et al. 2013,
  // "Resilient asymptotic consensus in robust networks", applied per axis).
  for (int a = 0; a < c.dimension(); ++a) {
    for (int i = 0; i < n; ++i) p[i] = c.position(i, a);
    for (int i = 0; i < n; ++i) {
      double u = -spec.protocol.gamma * c.velocity(i, a);
      for (int j : msr_kept(p[i], c.network().neighbours(i), p, detector_.F))
        u -= spec.protocol.alpha * (p[i] - p[j]);
      c.set_held(i, u, a);  // replace-mode attackers ignore it: their row has no held input
    }
  }
  c.record({.time = c.now(), .type = "control_sample"});
  c.schedule(c.now() + detector_.period, events::Phase::sample, &DpMsrDefence::control_sample,
             this);
}

}  // namespace rescue::detectors
