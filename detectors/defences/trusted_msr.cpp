// Trusted-agent W-MSR: the resilient consensus with trusted nodes of Abbas, Laszka &
// Koutsoukos 2018, "Improving network connectivity and robustness using trusted nodes with
// application to resilient consensus" (IEEE TCNS): a few agents are trusted (hardened,
// never compromised); an agent with a trusted neighbour takes only its trusted neighbours'
// values, any other trims its neighbours' values as W-MSR does. Consensus then holds,
// whatever F, once the trusted agents form a connected dominating set. Here as a sampled
// double-integrator protocol with zero-order hold: at every sample agent i holds
// u_i = -alpha sum_{j in K_i} (p~_i - p~_j) - gamma v_i, K_i its trusted neighbours if it has
// any, else the neighbours W-MSR keeps (per axis, detectors/dp_msr).
#include <algorithm>

#include "detectors/dp_msr.hpp"

namespace rescue::detectors {
namespace {

struct TrustedMsrParameters : Parameters<TrustedMsrParameters> {
  int F = 1;
  events::Time period = 10'000'000;
  std::vector<int> trusted;
  void describe(ParameterVisitor& v) override {
    declare_trim_and_period(
        v, F, period, "values trimmed above and below by an agent without trusted neighbours");
    v.agent_ids("trusted", trusted,
                {.doc = "the trusted agents (none of them may attack)",
                 .required = true,
                 .example = "[0]"});
  }
  std::vector<events::Time> periods() const override { return {period}; }
};

class TrustedMsr final : public SampledProtocol {
 public:
  TrustedMsr(const TrustedMsrParameters& p, const events::SimulationSpec& spec)
      : SampledProtocol(p.period), F_(p.F), protocol_(spec.protocol), trusted_(spec.agents(), 0) {
    for (int j : p.trusted) trusted_[j] = 1;
  }

 private:
  void control(const events::Context& c, int i, const std::vector<int>& neighbours,
               double* u) override {
    kept_.clear();
    for (int j : neighbours)
      if (trusted_[j]) kept_.push_back(j);
    for (int a = 0; a < c.dimension(); ++a) {
      const std::vector<double>& p = positions(a);
      double ua = -protocol_.gamma * velocities(a)[i];
      for (int j : kept_.empty() ? msr_kept(p[i], neighbours, p, F_) : kept_)
        ua -= protocol_.alpha * (p[i] - p[j]);
      u[a] = ua;
    }
  }

  int F_;
  core::Protocol protocol_;
  std::vector<char> trusted_;
  std::vector<int> kept_;  // scratch: agent i's trusted neighbours, ascending
};

}  // namespace

DefenceKind trusted_msr_kind() {
  DefenceKind k = protocol_kind<TrustedMsrParameters, TrustedMsr>(
      "trusted_msr", "Trusted-agent W-MSR",
      "W-MSR with trusted agents: a sampled protocol in which an agent with trusted neighbours "
      "uses only theirs and any other trims the F largest and F smallest neighbour positions",
      "Abbas, Laszka & Koutsoukos 2018");
  k.check = [](const DefenceParameters& p,
               const events::SimulationSpec& spec) -> std::optional<ParameterError> {
    for (int j : static_cast<const TrustedMsrParameters&>(p).trusted)
      if (spec.malicious(j))
        return ParameterError{"trusted", "expected trusted agents that do not attack, but agent " +
                                             std::to_string(j) + " has an attack"};
    return std::nullopt;
  };
  return k;
}

}  // namespace rescue::detectors
