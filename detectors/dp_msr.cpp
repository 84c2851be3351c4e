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

// In R^d each axis is trimmed on its own (the coordinate-wise MSR of LeBlanc et al. 2013,
// "Resilient asymptotic consensus in robust networks", applied per axis).
void DpMsrDefence::control(const events::Context& c, int i, const std::vector<int>& neighbours,
                           double* u) {
  for (int a = 0; a < c.dimension(); ++a) {
    const std::vector<double>& p = positions(a);
    double ua = -protocol_.gamma * velocities(a)[i];
    for (int j : msr_kept(p[i], neighbours, p, F_)) ua -= protocol_.alpha * (p[i] - p[j]);
    u[a] = ua;
  }
}

void declare_trim_and_period(ParameterVisitor& v, int& F, events::Time& period,
                             const char* trim_doc) {
  v.integer("F", F,
            {.doc = trim_doc,
             .required = true,
             .lo = 0,
             .hi_bound = core::Bound::agents,
             .example = "1"});
  v.duration(
      "period", period,
      {.doc = "the control sample period", .unit = "s", .required = true, .example = "0.01"});
}

void DpMsrParameters::describe(ParameterVisitor& v) {
  declare_trim_and_period(v, F, period, "neighbours trimmed above and below");
}

DefenceKind dp_msr_kind() {
  return protocol_kind<DpMsrParameters, DpMsrDefence>(
      "dp_msr", "DP-MSR baseline",
      "the DP-MSR resilient consensus baseline: a sampled protocol that ignores the F largest "
      "and F smallest neighbour positions (no detection)",
      "Dibaji & Ishii 2015/2017");
}

}  // namespace rescue::detectors
