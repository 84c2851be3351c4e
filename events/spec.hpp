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

struct AttackSpec {
  int agent = 0;
  core::AttackMode mode = core::AttackMode::additive;
  Time start = 0;
  std::variant<core::Signal, Feedback> law;  // evaluated at s = t - start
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
  std::vector<double> position, velocity, formation;  // p(0), v(0), p*
  core::Protocol protocol;                            // agents, alpha, gamma, sampled
  TopologySpec topology;
  DosSpec dos;
  PacketLossSpec packet_loss;
  std::vector<AttackSpec> attacks;

  int agents() const { return protocol.agents; }
  bool malicious(int i) const;
};

// The DoS windows a run applies: the explicit ones, or the Bernoulli trials drawn
// from the seed (slot k of `trials` equal slots down with probability p), with
// consecutive down slots merged. Sorted by start.
std::vector<DosWindow> dos_windows(const SimulationSpec& spec);

// Every link that the topology can ever offer (union of modes; empty for proximity).
core::EdgeList union_of_modes(const TopologySpec& topology);

}  // namespace rescue::events
