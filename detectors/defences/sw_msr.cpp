// SW-MSR: the sliding-window MSR of Saldaña, Prorok, Sundaram, Campos & Kumar 2017,
// "Resilient consensus for time-varying networks of dynamic agents" (ACC): over a network
// whose graph at any one instant may be too sparse, each agent trims the values it
// received within a sliding window instead of only those of its present neighbours.
// Here as a sampled double-integrator protocol with zero-order hold: at every sample each
// agent keeps, for every neighbour it was linked to at a sample within the last `window`
// seconds (this one included), the position that neighbour had at the latest such sample,
// trims those values per axis as W-MSR does (F above and F below its own, detectors/dp_msr),
// and holds u_i = -alpha sum_kept (p~_i - p^_j) - gamma v_i.
#include <map>

#include "detectors/dp_msr.hpp"

namespace rescue::detectors {
namespace {

struct SwMsrParameters : Parameters<SwMsrParameters> {
  int F = 1;
  events::Time period = 10'000'000;
  events::Time window = 0;
  void describe(ParameterVisitor& v) override {
    declare_trim_and_period(v, F, period, "values trimmed above and below");
    v.duration("window", window,
               {.doc = "how long a neighbour's last received value is kept (0: present "
                       "neighbours only, DP-MSR)",
                .unit = "s",
                .required = true,
                .lo = 0,
                .example = "0.1"});
  }
  std::vector<events::Time> periods() const override { return {period}; }
};

class SwMsr final : public SampledProtocol {
 public:
  SwMsr(const SwMsrParameters& p, const events::SimulationSpec& spec)
      : SampledProtocol(p.period), p_(p), protocol_(spec.protocol) {}

 private:
  struct Held {
    events::Time at;
    std::vector<double> position;  // per axis
  };
  void begin_sample(const events::Context& c) override {
    const int n = c.spec().agents();
    held_.resize(n);
    for (int i = 0; i < n; ++i) {
      auto& mine = held_[i];
      for (int j : c.network().neighbours(i)) {
        Held& h = mine[j];
        h.at = c.now();
        h.position.resize(c.dimension());
        for (int a = 0; a < c.dimension(); ++a) h.position[a] = positions(a)[j];
      }
      std::erase_if(mine, [&](const auto& entry) { return entry.second.at < c.now() - p_.window; });
    }
  }
  // The held values are indexed 0..m-1 in ascending neighbour id, so the kept ones are
  // summed in the order DP-MSR sums its neighbours: with window 0 the two are one law.
  void control(const events::Context& c, int i, const std::vector<int>&, double* u) override {
    const auto& mine = held_[i];
    local_.resize(mine.size());
    for (std::size_t k = 0; k < local_.size(); ++k) local_[k] = static_cast<int>(k);
    value_.resize(mine.size());
    for (int a = 0; a < c.dimension(); ++a) {
      std::size_t k = 0;
      for (const auto& entry : mine) value_[k++] = entry.second.position[a];
      const double own = positions(a)[i];
      double ua = -protocol_.gamma * velocities(a)[i];
      for (int q : msr_kept(own, local_, value_, p_.F)) ua -= protocol_.alpha * (own - value_[q]);
      u[a] = ua;
    }
  }

  SwMsrParameters p_;
  core::Protocol protocol_;
  std::vector<std::map<int, Held>> held_;  // per agent: neighbour -> its last value
  std::vector<int> local_;                 // scratch: 0..m-1
  std::vector<double> value_;              // scratch: the held values of one axis
};

}  // namespace

DefenceKind sw_msr_kind() {
  return protocol_kind<SwMsrParameters, SwMsr>(
      "sw_msr", "SW-MSR",
      "sliding-window MSR: a sampled protocol that trims the F largest and F smallest of the "
      "positions received from neighbours within the last `window` seconds",
      "Saldaña, Prorok, Sundaram, Campos & Kumar 2017");
}

}  // namespace rescue::detectors
