#pragma once
// Internal to the theorem checks (experiments/checks/checks.hpp): what the checks share,
// and for each check the evaluator of its conclusion on plain data, so that a test can
// feed it a constructed graph, trajectory or residual series. Not part of the library's
// interface.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <vector>

#include "core/convergence_bounds.hpp"
#include "detectors/defence.hpp"
#include "detectors/observer_parameters.hpp"
#include "experiments/checks/checks.hpp"
#include "graph/metrics.hpp"
#include "graph/pe.hpp"

namespace rescue::experiments::checks {

// Options resolved against the scenario, and the network signal of the scenario as
// given (no isolations: the adversaries are removed explicitly for mu_bar).
struct Input {
  explicit Input(const Scenario& s) : scenario(s) {}
  const Scenario& scenario;
  double window = 0, delta = 0, horizon = 0, time_limit = 0;
  std::optional<int> F;          // --F; default: A's own F-total |A| and F-local count
  std::vector<int> adversaries;  // ascending
  std::vector<graph::Piece> pieces;
  graph::PeReport pe;                    // pe_analysis of pieces with `adversaries`
  std::optional<double> beta, lambda_x;  // overrides of prop:convergence_PE_like's pair
  double mu_attack_free = 0;             // experiments/run/resolution.hpp attack_free_mu (dynamics)
  bool for_all = false;                  // the bounded checks for every x(0) (for_all_run)
  // With for_all: the attacked run's bound for every x(0) within this distance of the
  // scenario's (attacked_set_run).
  std::optional<double> for_all_radius;
};

// The F-total / F-local part of a premise (thm:robustness-to-disconection,
// lemma:net_level_obs, thm:detectability_local, alg:rescue): the adversary set is
// (kappa-1)-total or (r-1)-local for the PE graph's kappa and certified r. Adds the
// numbers to `c` and fails its premise when neither holds.
void require_adversary_bound(const Input& in, CheckResult& c);

// {min, median, max} of the ratios (null when there are none): a bound's conservatism.
nlohmann::ordered_json ratio_summary(std::vector<double> ratios);

// ---- prop:graph_bounds -------------------------------------------------------------------
// The chain on one graph (JSON entry); the failed inequalities go to `failed`.
nlohmann::ordered_json graph_bounds_of(const std::string& name, bool complete,
                                       const graph::Metrics& m, std::vector<std::string>& failed);
struct GraphEntry {
  std::string name;
  bool complete = false;
  graph::Metrics metrics;
};
// The chain on every graph; premise: each has at least 2 nodes. A consistency check.
void graph_bounds_list(const std::vector<GraphEntry>& graphs, CheckResult& c);

// ---- lemma:net_level_obs ------------------------------------------------------------------
// Whether some nonzero subspace stays in every ker C_m and can be held by the attack
// input B under every A_m (core/zero_dynamics.hpp); holds iff none.
void stealth_of(const std::vector<Eigen::MatrixXd>& A, const Eigen::MatrixXd& B,
                const std::vector<Eigen::MatrixXd>& C, CheckResult& c);

// ---- prop:observability_local ------------------------------------------------------------
struct LocalPair {
  int mode = 0, agent = 0;
  Eigen::MatrixXd a, c;  // the local pair (A^I, C)
  bool every_position_measured = true;
};
// PBH on every pair; a consistency check when every pair measures every position.
void observability_of(const std::vector<LocalPair>& pairs, CheckResult& c);

// ---- the recorded runs -------------------------------------------------------------------
// One observer's changes over a run, in time order.
struct ObserverChange {
  double t = 0;
  enum class Kind { reset, model } kind = Kind::reset;
  double kappa = 1;     // kappa_e = cond(V), F = V D V^-1 (the observer matrix)
  double lambda_e = 0;  // lambda_e = -spectral abscissa of F
};

struct ResidualSample {
  double t = 0;
  int detector = 0, neighbour = 0;
  double r = 0;   // |r^{i,j}(t)|
  double x0 = 0;  // attacked_set_run: ||x(0)|| of the x(0) of the set that attains r
};

// The cooperative agents' state at one sample.
struct StateSample {
  double t = 0;
  double spread = 0;        // max_ij |p~_i - p~_j| = |p_i - p_j - p*_ij| (Euclidean in R^d)
  double speed = 0;         // max_i |v_i| (Euclidean in R^d)
  double disagreement = 0;  // ||[p~ - mean; v - mean]||
};

// The scenario run with or without its attacks (schedules, DoS, packet loss, detector
// kept), observed on the detector's sample grid (or horizon/1000) and at the horizon.
struct RecordedRun {
  double mu = 0;                 // inf_t mu(t) of the signal this run applied (isolations included)
  double x0 = 0;                 // ||x(t0)|| = ||[p~(0); v(0)]||, every agent
  bool observers = false;        // the detector runs observers, so residuals were recorded
  std::vector<int> cooperative;  // ascending
  std::vector<StateSample> states;
  std::map<int, std::vector<ObserverChange>> changes;  // by detector agent
  std::vector<ResidualSample> residuals;               // in time order
  std::vector<detectors::Detection> detections;
  std::vector<detectors::Isolation> isolations;
  std::vector<graph::Piece> pieces;  // the applied network signal
  bool for_all = false;              // made by for_all_run: every value a max over x(0)
  // Made by attacked_set_run: the ball's radius, the smallest ||x(0)|| in it, and the first
  // test the ball does not decide (some x(0) flag, others not), where the run stopped.
  double set_radius = 0, x0_min = 0;
  std::optional<double> undecided_at;
};
RecordedRun recorded_run(const ResolvedScenario& scenario, double window, bool attacks);

// Every x(0) at once (`rescue check --for-all`, docs/checks.md). Attack-free, the run is
// linear in x(0), and the paper's bounds are proportional to ||x(0)||: the theorem for every
// x(0) is the theorem on the unit ball ||x(0)|| <= 1 centred at 0. The run carries the
// columns of the state-transition map (events::SimulationSpec::shadows), with observers
// that do not isolate (a false alarm would make the dynamics depend on x(0)); each
// spread, speed and |r| it records is the exact maximum over that ball (the norm of the
// columns' linear map), and x0 is 1. The unit x(0) that attains one recorded value is
// found by a second run that captures it.
struct Capture {
  double t = 0;
  enum class What { spread, speed, residual } what = What::spread;
  int detector = -1, neighbour = -1;  // residual
};
RecordedRun for_all_run(const ResolvedScenario& scenario, double window);
// The x(0) of norm 1, [p~(0); v(0)] on the first axis, that attains the captured value.
Eigen::VectorXd worst_unit_x0(const ResolvedScenario& scenario, double window, const Capture& at);

// The attacked run for every x(0) with ||x(0) - x̄(0)|| <= radius around the scenario's
// x̄(0) (`rescue check --for-all R`, docs/checks.md). The run carries the 2N columns and its
// detector acts as the scenario's; each test is decided for the whole ball (as `rescue
// reach` decides it), and the run stops at the first that is not. Each residual recorded
// is its maximum over the ball, with the ||x(0)|| of the x(0) that attains it; x0 is
// ||x̄(0)|| and x0_min = max(0, ||x̄(0)|| - radius). `at` captures the x(0) (p, then v,
// in the spec's layout) that attains one recorded residual.
RecordedRun attacked_set_run(const ResolvedScenario& scenario, double window, double radius);
std::pair<std::vector<double>, std::vector<double>> worst_set_x0(const ResolvedScenario& scenario,
                                                                 double window, double radius,
                                                                 const Capture& at);

// ---- prop:convergence_PE_like ------------------------------------------------------------
struct ConvergenceInput {
  double alpha = 1, gamma = 1;
  int agents = 0;
  bool sampled = false;
  double mu = 0, window = 0, horizon = 0;
  double dos_in_window = 0;  // experiments/run/theorem_threshold.hpp
  double x0 = 0;
  std::vector<StateSample> states;
  std::optional<double> beta, lambda_x;  // overrides
  bool for_all = false;                  // states from for_all_run: adds the bound's conservatism
};
// Fills premise, conclusion and numbers; returns the constants (the pair used).
core::ConvergenceConstants convergence_of(const ConvergenceInput& in, CheckResult& c);

// ---- thm:detectability_local -------------------------------------------------------------
struct ResidualBoundInput {
  double alpha = 1, kappa_x = 0, lambda_x = 0, x0 = 0;
  double sup_attack = 0;  // sup ||u_a|| over the horizon (0: eq. res_threshold)
  double kappa_u = 0;     // of eq. state_bounds: w_I at a reset adds kappa_u sup ||u_a||
  std::map<int, std::vector<ObserverChange>> changes;
  std::vector<ResidualSample> residuals;
  bool for_all = false;  // residuals from for_all_run: adds the bound's conservatism
};
// eps^{i,j}_sigma(t) of eq. res_threshold (eq. detectability_local_st2 with sup_attack)
// replayed along each observer's changes; checks every residual against it. Adds the
// Hurwitz part of the premise.
void residual_bound_of(const ResidualBoundInput& in, CheckResult& c);
// The bound of each residual sample, in order (the replay residual_bound_of checks against).
std::vector<double> residual_bounds(const ResidualBoundInput& in);
// eq. detectability_local_st2 for every x(0) of a ball (residuals from attacked_set_run,
// each with the ||x(0)|| that attains it; the bound grows with ||x(0)||, affinely). It
// holds for the whole ball when every maximum is within the bound at the ball's smallest
// ||x(0)||, `x0_min`; a maximum above the bound at its own x(0)'s norm is a counterexample;
// neither leaves it undecided. Fills c.numbers (holds_for_all, worst, counterexample_at).
void residual_bound_over_set(const ResidualBoundInput& in, double x0_min, CheckResult& c);

// ---- what the checks of one report share --------------------------------------------------
// The scenario's two recorded runs, made when a check first asks (never for the graph
// checks alone), the constants prop:convergence_PE_like found, and the results so far.
class Shared {
 public:
  Shared(const ResolvedScenario& scenario, const Input& in) : scenario_(scenario), in_(in) {}
  const RecordedRun& attack_free();
  const RecordedRun* attacked();  // null without adversaries
  const RecordedRun& attacked_or_free() { return attacked() ? *attacked() : attack_free(); }
  const RecordedRun& for_all();  // for_all_run
  // attacked_set_run over in.for_all_radius (null without adversaries or a radius).
  const RecordedRun* attacked_set();
  // for_all()'s premises and signal without its samples: what a check reports when its
  // constants say there is nothing to bound (so the run is not made).
  const RecordedRun& for_all_stub(const Input& in);
  // Adds to a bounded check made on for_all() its counterexample: the unit x(0) of its
  // worst sample when the conclusion is violated (else null), in the scenario's agents
  // form with p = p* + p~(0).
  void add_counterexample(CheckResult& c, const Capture& worst);
  // The same for the attacked run over the ball (numbers.attacked_run.counterexample).
  void add_set_counterexample(CheckResult& c);
  core::ConvergenceConstants constants;
  // The result of an earlier check of this report (std::logic_error if it has not run).
  const CheckResult& result(const std::string& label) const;
  std::vector<CheckResult> results;

 private:
  const ResolvedScenario& scenario_;
  const Input& in_;
  std::optional<RecordedRun> free_, attacked_, for_all_, stub_, attacked_set_;
};

// ---- the checks, in report order ---------------------------------------------------------
CheckResult graph_bounds(const Input& in);
CheckResult robustness_to_disconnection(const Input& in);
CheckResult net_level_obs(const Input& in);
CheckResult observability_local(const Input& in);
CheckResult convergence_pe_like(const Input& in, const RecordedRun& run,
                                core::ConvergenceConstants& constants);
// `attacked`: the scenario's own run (null without adversaries), judged by eq.
// detectability_local_st2 where an a-priori bound of sup ||u_a|| exists.
CheckResult detectability_local(const Input& in, const RecordedRun& run,
                                const RecordedRun* attacked, const CheckResult& convergence,
                                const core::ConvergenceConstants& constants);
// The premise also takes prop:convergence_PE_like's (thm:detectability_local rests on it).
CheckResult rescue_outcome(const Input& in, const CheckResult& net_level_obs,
                           const CheckResult& convergence, const RecordedRun& attacked);

}  // namespace rescue::experiments::checks
