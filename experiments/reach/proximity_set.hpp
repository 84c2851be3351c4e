#pragma once
// A proximity network's link decisions for a whole set of initial states (docs/reach.md,
// "Certified decisions"). Pair (i, j) is linked while ||p_i - p_j|| < radius; over the set
// the distance ranges over [min, max], both closed forms of the pair's nominal difference
// and its shadow columns (core::SetGeometry). A link that is up is decided for the set
// while max < radius, one that is down while min >= radius. The first grid instant at which
// either fails is found on the closed-form trajectory of every axis, nominal and shadow (the
// crossing engine, events/crossing_search.hpp): a branch-and-bound over the step's Taylor
// models bounds max from above and min from below on each piece (both grow with |nominal|
// and |linear| component by component), so no instant where some x(0) of the set would
// change the link is passed over. There the run stops, with two witnesses.
#include <exception>
#include <optional>

#include "core/crossings.hpp"
#include "core/graph_types.hpp"
#include "core/initial_set.hpp"
#include "events/simulator.hpp"

namespace rescue::experiments::reach {

// The run's first decision that some x(0) of the set take one way and others the other
// (a residual test or a link): unwinds the run to `reach`, which reports it.
class DecisionUndecided : public std::exception {};

struct LinkStop {
  events::Time time = 0;
  core::Edge pair;
  double radius = 0, min = 0, max = 0;  // the pair's distance over the set at `time`
  // The x(0) of the set nearest and farthest at `time` (perturbations, core::Extreme): the
  // first keeps the pair linked, the second does not.
  Eigen::MatrixXd nearest, farthest;
};

class ProximitySetDecisions final : public events::Participant {
 public:
  ProximitySetDecisions(const core::SetGeometry& set, std::optional<LinkStop>& out)
      : set_(set), out_(out) {}
  void start(events::Context& c) override;  // a set undecided at t = 0 stops there
  void network_changed(events::Context& c) override;
  std::optional<Witness> witness(events::Context& c, events::Time t1) override;

 private:
  void stop(events::Context& c);  // the event at the first undecided instant
  // The pair whose links the set does not decide now, if any.
  std::optional<core::Edge> undecided_now(const events::Context& c) const;
  const core::SetGeometry& set_;
  std::optional<LinkStop>& out_;
  std::uint64_t revision_ = 0;
  bool memo_ = false;
  core::LogNormScaling scaling_;
};

}  // namespace rescue::experiments::reach
