#pragma once
// What one run simulates: the validated, immutable model (docs/model.md, docs/scenario.md)
// minus the detector, which lives in detectors/. Times are integer nanoseconds.
#include <cstdint>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include "core/graph_types.hpp"
#include "core/plant.hpp"
#include "core/signal.hpp"
#include "events/time.hpp"

namespace rescue::events {

// Tracking attack: u = feedforward(s) - kp (p_i - p_i(start) - position(s)) - kv (v_i -
// velocity(s)).
struct Feedback {
  double kp = 0, kv = 0;
  core::Signal position, velocity, feedforward;
};

using AttackLaw = std::variant<core::Signal, Feedback>;

struct AttackSpec {
  int agent = 0;
  core::AttackMode mode = core::AttackMode::additive;
  Time start = 0;
  // One law per axis (SimulationSpec::dimension of them), evaluated at s = t - start; or,
  // with a direction (a unit vector of R^d, d > 1), one law applied along it: one
  // exosystem whose state starts on axis a at u_a times its own. A feedback attack's
  // gains are the same on every axis (kp, kv enter the shared matrix).
  std::vector<AttackLaw> laws;
  std::vector<double> direction;
};

struct TopologySpec {
  enum class Kind { periodic, switches, proximity };
  Kind kind = Kind::periodic;
  std::vector<core::EdgeList> modes;
  std::vector<Time> dwell;                     // periodic: dwell[m] of mode m
  std::vector<std::pair<Time, int>> switches;  // explicit: ascending (time, mode); mode 0 before
  double radius = 0;                           // proximity: link iff |p_i - p_j| < radius
  // Proximity: an excursion across the radius no deeper than this fraction of it may be
  // missed; any deeper one is found (docs/model.md, "Switching").
  double crossing_tolerance = kDefaultCrossingTolerance;
  static constexpr double kDefaultCrossingTolerance = 1e-12;
};

struct DosWindow {
  Time start = 0, end = 0;  // [start, end)
  core::EdgeList links;     // empty: every link
};

struct DosSpec {
  std::vector<DosWindow> windows;
  struct Bernoulli {
    int trials = 0;
    double p = 0;
    core::EdgeList links;
  };
  std::optional<Bernoulli> bernoulli;
};

struct PacketLossSpec {
  enum class Kind { none, bernoulli, gilbert_elliott };
  Kind kind = Kind::none;
  double p = 0;                           // bernoulli
  double p_good_bad = 0, p_bad_good = 0;  // gilbert_elliott transitions per slot
  double loss_good = 0, loss_bad = 1;     // gilbert_elliott loss probabilities
  Time slot = 0;
};

struct SimulationSpec {
  Time horizon = 0;
  std::uint64_t seed = 0;
  // Agents move in R^dimension, each axis under the same protocol (docs/model.md,
  // "Agents in the plane and in space").
  int dimension = 1;
  // p(0), v(0), p*: dimension * agents values, axis by axis (axis a of agent i at
  // [a * agents + i]), so that with dimension 1 they are the scalar vectors.
  std::vector<double> position, velocity, formation;
  core::Protocol protocol;  // agents, alpha, gamma, sampled
  TopologySpec topology;
  DosSpec dos;
  PacketLossSpec packet_loss;
  std::vector<AttackSpec> attacks;
  // Columns of the state-transition map propagated alongside the run (`rescue reach`,
  // docs/reach.md): shadow k is the run's response, without forcing, to a unit change of
  // plant coordinate shadows[k] (p~ or v of one agent, the same on every axis). Empty for
  // an ordinary run.
  std::vector<int> shadows;

  int agents() const { return protocol.agents; }
  // Index of agent i's axis a in position, velocity and formation.
  int coordinate(int i, int axis) const { return axis * protocol.agents + i; }
  bool malicious(int i) const;
};

// The DoS windows a run applies: the explicit ones, or the Bernoulli trials drawn
// from the seed (slot k of `trials` equal slots down with probability p), with
// consecutive down slots merged. Sorted by start.
std::vector<DosWindow> dos_windows(const SimulationSpec& spec);

// Every link that the topology can ever offer (union of modes; empty for proximity).
core::EdgeList union_of_modes(const TopologySpec& topology);

}  // namespace rescue::events
