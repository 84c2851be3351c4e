#include "experiments/reach/paper_for_all.hpp"

namespace rescue::experiments::reach {

CheckReport paper_checks(const Scenario& scenario, double time_limit) {
  CheckOptions o;
  o.for_all = true;
  o.time_limit = time_limit;
  o.only = {"prop:convergence_PE_like", "thm:detectability_local"};
  return run_checks(scenario, o);
}

nlohmann::ordered_json paper_json(const CheckReport& report) {
  nlohmann::ordered_json out;
  for (const CheckResult& c : report.checks) {
    const auto& n = c.numbers;
    if (!c.premise_met || c.conclusion == Conclusion::not_evaluated) {
      std::string why;
      for (const auto& f : c.premise_failed) why += (why.empty() ? "" : "; ") + f;
      out[c.label] = {{"not_applicable", why.empty() ? c.reason : why}};
      continue;
    }
    const auto& ratio = c.label == "prop:convergence_PE_like" ? n.at("conservatism").at("all")
                                                              : n.at("conservatism");
    out[c.label] = {{"holds_for_all", c.conclusion == Conclusion::holds},
                    {"counterexample", n.value("counterexample", nlohmann::ordered_json())},
                    {"ratio", ratio}};
  }
  return out;
}

}  // namespace rescue::experiments::reach
