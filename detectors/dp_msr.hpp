#pragma once
// DP-MSR baseline (Dibaji & Ishii 2015/2017): a sampled-data protocol with
// zero-order hold in which each agent, at each sample, ignores up to F neighbours
// strictly above its own position (the largest) and up to F strictly below (the
// smallest) -- W-MSR's trimming -- and holds u_i = -alpha sum_kept (p~_i - p~_j) - gamma v_i.
#include "detectors/kinds.hpp"
#include "detectors/sampled_protocol.hpp"

namespace rescue::detectors {

struct DpMsrParameters : Parameters<DpMsrParameters> {
  int F = 1;
  events::Time period = 10'000'000;
  void describe(ParameterVisitor& v) override;
  std::vector<events::Time> periods() const override { return {period}; }
};

class DpMsrDefence final : public SampledProtocol {
 public:
  DpMsrDefence(const DpMsrParameters& parameters, const events::SimulationSpec& spec)
      : SampledProtocol(parameters.period), F_(parameters.F), protocol_(spec.protocol) {}

 private:
  void control(const events::Context& c, int i, const std::vector<int>& neighbours,
               double* u) override;
  int F_;
  core::Protocol protocol_;
};

// Declares the keys every MSR law shares: F (values trimmed above and below, `trim_doc`)
// and the control sample period.
void declare_trim_and_period(ParameterVisitor& v, int& F, events::Time& period,
                             const char* trim_doc);

// The neighbours agent i keeps after trimming (W-MSR with parameter F), ascending.
std::vector<int> msr_kept(double own, const std::vector<int>& neighbours,
                          const std::vector<double>& value, int F);

}  // namespace rescue::detectors
