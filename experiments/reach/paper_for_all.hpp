#pragma once
// The paper's two bounds for every x(0) (prop:convergence_PE_like and
// thm:detectability_local), as `rescue reach` reports them under "paper": the checks of
// `rescue check --for-all` (experiments/checks/checks.hpp), each as {"holds_for_all",
// "counterexample", "ratio"} or {"not_applicable": the premise's failures}.
#include <nlohmann/json.hpp>

#include "experiments/checks/checks.hpp"

namespace rescue::experiments::reach {

// The two checks' report for every x(0) (r-robustness searched for at most
// `time_limit` seconds: these checks need only the PE graph's connectivity).
CheckReport paper_checks(const Scenario& scenario, double time_limit = 1.0);
nlohmann::ordered_json paper_json(const CheckReport& report);

}  // namespace rescue::experiments::reach
