#pragma once
// DP-MSR baseline (Dibaji & Ishii 2015/2017): a sampled-data protocol with
// zero-order hold in which each agent, at each sample, ignores up to F neighbours
// strictly above its own position (the largest) and up to F strictly below (the
// smallest) — W-MSR's trimming — and holds u_i = -alpha sum_kept (p~_i - p~_j) - gamma v_i.
#include "detectors/defence.hpp"

namespace rescue::detectors {

class DpMsrDefence final : public Defence {
 public:
  explicit DpMsrDefence(const DetectorSpec& detector) : detector_(detector) {}
  void start(events::Context&) override;
  const std::vector<Detection>& detections() const override { return none_; }
  const std::vector<Isolation>& isolations() const override { return no_cuts_; }

 private:
  void control_sample(events::Context&);  // event: every agent's held input from trimmed neighbours
  DetectorSpec detector_;
  std::vector<Detection> none_;
  std::vector<Isolation> no_cuts_;
};

// The neighbours agent i keeps after trimming (W-MSR with parameter F), ascending.
std::vector<int> msr_kept(double own, const std::vector<int>& neighbours,
                          const std::vector<double>& value, int F);

}  // namespace rescue::detectors
