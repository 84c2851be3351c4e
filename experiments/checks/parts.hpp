#pragma once
// Internal to the theorem checks (experiments/checks/checks.hpp): what the checks share and
// one function per check. Not part of the library's interface.
#include <map>
#include <vector>

#include "experiments/checks/checks.hpp"
#include "graph/pe.hpp"

namespace rescue::experiments::checks {

// Options resolved against the scenario, and the network signal of the scenario as
// given (no isolations: the adversaries are removed explicitly for mu_bar).
struct Input {
  explicit Input(const Scenario& s) : scenario(s) {}
  const Scenario& scenario;
  double window = 0, delta = 0, horizon = 0, time_limit = 0;
  int F = 0;
  std::vector<int> adversaries;  // ascending
  std::vector<graph::Piece> pieces;
  graph::PeReport pe;  // pe_analysis of pieces with `adversaries`
};

// One observer's changes over the attack-free run, in time order.
struct ObserverChange {
  double t = 0;
  enum class Kind { reset, model, coupling } kind = Kind::reset;
  double w = 0;         // reset: ||[p~_I; v_I]|| at t
  double w_error = 0;   // reset: ||v_k, k in I_i \ {i}|| at t, = ||e|| just after the reset
  double kappa = 1;     // reset, model: cond(V), F = V D V^-1 (the observer matrix)
  double lambda_e = 0;  // reset, model: -spectral abscissa of F
  double coupling = 0;  // alpha * sigma_max(M): the plant's links missing from the model
};

struct ResidualSample {
  double t = 0;
  int detector = 0, neighbour = 0;
  double r = 0;  // |r^{i,j}(t)|
};

// The scenario run with its attacks removed (schedules, DoS, packet loss, detector kept).
struct AttackFreeRun {
  double mu = 0;           // inf_t mu(t) of the signal this run applied (isolations included)
  int false_alarms = 0;    // detections in the run (every agent is cooperative)
  bool observers = false;  // the detector runs observers, so residuals were recorded
  std::vector<std::pair<double, double>> chi;  // (t, ||chi(t)||) on the sample grid + horizon
  std::map<int, std::vector<ObserverChange>> changes;  // by detector agent
  std::vector<ResidualSample> residuals;               // in time order
};

AttackFreeRun attack_free_run(const Scenario& scenario, double window);

// eta and lambda_chi = eta exp(-2 eta T) (checks.hpp documents the choice of eta).
double eta_of(double alpha, double gamma, double mu);

CheckResult graph_bounds(const Input& in);
CheckResult robustness_to_disconnection(const Input& in);
CheckResult observability_local(const Input& in);
CheckResult net_level_obs(const Input& in);
// lambda_chi (the bound) is returned through `lambda_chi` when the check computed it.
CheckResult convergence_pe_like(const Input& in, const AttackFreeRun& run, double& lambda_chi);
CheckResult detectability_local(const Input& in, const AttackFreeRun& run,
                                const std::optional<double>& beta, double lambda_x,
                                bool tight_reset);

}  // namespace rescue::experiments::checks
