#pragma once
// `rescue reach`: one run for every initial state of a set at once (docs/reach.md).
//
// Between events the dynamics are linear and the events are exact, so for a fixed
// sequence of events every state, residual and distance is affine in x(0): x(t) =
// x̄(t) + Phi(t) (x(0) - x̄(0)). The run propagates the columns of Phi as shadow copies of
// the state (events::SimulationSpec::shadows), through every reset and attack, and at
// each residual test decides the test for the whole set: all flag, none flags, or
// undecided; a proximity network's links likewise at every instant (proximity_set.hpp).
// While every decision is certified the run's events are those of every x(0) in the set,
// so its envelopes are exact; at the first undecided one it stops, with two initial
// states of the set that decide it differently.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "core/initial_set.hpp"
#include "core/parallel.hpp"
#include "core/propagator.hpp"
#include "events/time.hpp"
#include "experiments/run/resolution.hpp"

namespace rescue::experiments::reach {

using core::Extreme;
using core::InitialSet;
using core::SetGeometry;
using core::shadow_coordinates;

// A box from a JSON file {"position": W, "velocity": W} of half-widths (>= 0) in the
// scenario's `agents` form (velocity absent with positions_only). Throws core::InputError.
InitialSet read_box(const std::string& path, int agents, int dimension, bool positions_only);
// The same from parsed JSON; `source` names it in errors.
InitialSet read_box(const nlohmann::json& j, const std::string& source, int agents, int dimension,
                    bool positions_only);

struct ReachOptions {
  InitialSet set;
  core::PropagationMethod propagation = core::PropagationMethod::automatic;
  core::ExecutionSettings execution;
  // The team's envelopes every sample_dt (0: kDefaultTeamSamples over the horizon).
  events::Time sample_dt = 0;
  bool keep_tests = false;  // every test's envelope in ReachResult::tests (for CSV)
};
inline constexpr int kDefaultTeamSamples = 500;

// An initial state in the scenario's layout (axis a of agent i at a * agents + i),
// absolute: what the scenario's `agents` take.
struct InitialState {
  std::vector<double> position, velocity;
};

struct Maximum {
  double value = 0;
  events::Time time = 0;
  InitialState x0;  // attains it
};

struct PairMaximum {
  int detector = 0, neighbour = 0;
  Maximum max;
};

struct Undecided {
  events::Time time = 0;
  int detector = 0, neighbour = 0;
  double threshold = 0, min = 0, max = 0;  // the residual's range over the set
  InitialState flags, passes;              // |r| > threshold, and not
};

// A link of a proximity network that some x(0) of the set keep and others lose.
struct UndecidedLink {
  events::Time time = 0;
  int i = 0, j = 0;                     // the pair, i < j
  double radius = 0, min = 0, max = 0;  // the pair's distance over the set
  InitialState linked, unlinked;        // distance < radius, and not
};

struct TestEnvelope {
  events::Time time = 0;
  int detector = 0, neighbour = 0;
  double nominal = 0, min = 0, max = 0, threshold = 0;
};

struct TeamEnvelope {
  events::Time time = 0;
  double spread = 0, spread_max = 0;  // max_ij ||p~_i - p~_j|| over cooperative agents
  double speed = 0, speed_max = 0;    // max_i ||v_i|| over cooperative agents
};

// A detection every x(0) of the set makes: the first test with min |r| > threshold.
struct GuaranteedDetection {
  events::Time time = 0;
  int detector = 0, neighbour = 0;
};

struct ReachResult {
  std::optional<Undecided> undecided;           // a residual test, or
  std::optional<UndecidedLink> undecided_link;  // a link (neither: every decision certified)
  bool certified() const { return !undecided && !undecided_link; }
  events::Time end = 0;            // the horizon, or the undecided test's instant
  int columns = 0;                 // shadow columns propagated
  std::string fingerprint;         // of the events applied: every x(0)'s while certified
  std::vector<PairMaximum> pairs;  // every tested pair, by (detector, neighbour)
  Maximum disagreement, speed;
  std::int64_t tests = 0, flagged = 0;          // residual tests decided, of which all flag
  std::vector<GuaranteedDetection> detections;  // the flagged ones, in time order
  std::vector<TestEnvelope> test_envelopes;     // with keep_tests
  std::vector<TeamEnvelope> team;
};

// Throws core::InputError (exit status 2) for a scenario reach cannot decide: a sampled
// or external control law, a threshold that depends on x(0) (kind theorem), an envelope
// without its center.
void refuse_undecidable(const ResolvedScenario& scenario);

// Refuses as refuse_undecidable does, before the run.
ReachResult reach(const ResolvedScenario& scenario, const ReachOptions& options);

// x̄(0) + delta, delta per shadow column and axis (initial_set.hpp).
InitialState perturbed(const events::SimulationSpec& spec, const SetGeometry& geometry,
                       const Eigen::MatrixXd& delta);

}  // namespace rescue::experiments::reach
