#include "experiments/reach/reach.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/input_error.hpp"
#include "detectors/observer_parameters.hpp"
#include "experiments/reach/proximity_set.hpp"
#include "experiments/run/assembly.hpp"

namespace rescue::experiments::reach {

void refuse_undecidable(const ResolvedScenario& resolved) {
  const Scenario& scenario = resolved.source();
  const detectors::DetectorSpec& d = resolved.detector;
  if (d.name() != "none" && (!d.observers() || d.sampled_protocol()))
    throw core::InputError(scenario.file, "detector.kind",
                           "\"none\" or an observer detector (two_hop, one_hop) for reach, not \"" +
                               d.name() +
                               "\": its decisions (trimming, held inputs) are not certified yet");
  if (d.observers() &&
      d.as<detectors::ObserverParameters>().threshold.kind ==
          detectors::Threshold::Kind::envelope &&
      d.as<detectors::ObserverParameters>().threshold.center_position.empty())
    throw core::InputError(scenario.file, "detector.threshold.center",
                           "the envelope's center for reach: without it the envelope moves with "
                           "the scenario's x(0), so a witness run alone would test another "
                           "threshold");
  if (d.observers() &&
      d.as<detectors::ObserverParameters>().threshold.kind == detectors::Threshold::Kind::theorem)
    throw core::InputError(scenario.file, "detector.threshold.kind",
                           "a threshold that does not depend on x(0) for reach (constant or "
                           "exponential): kind \"theorem\" scales with ||x(0)||");
}

namespace {

// The team's envelopes at regular instants, each a look (it moves no event).
class TeamLooks final : public events::Participant {
 public:
  TeamLooks(const SetGeometry& g, std::vector<int> cooperative, events::Time dt,
            std::vector<TeamEnvelope>& rows, Maximum& spread, Maximum& speed,
            const events::SimulationSpec& spec)
      : g_(g),
        coop_(std::move(cooperative)),
        dt_(dt),
        rows_(rows),
        spread_(spread),
        speed_(speed),
        spec_(spec) {}
  void start(events::Context& c) override { tick(c); }
  void finish(events::Context& c) override {
    if (rows_.empty() || rows_.back().time < c.now()) look(c);
  }

 private:
  void tick(events::Context& c) {
    look(c);
    schedule_next(c);
  }
  void schedule_next(events::Context& c) {
    const events::Time next = c.now() + dt_;
    if (next < c.spec().horizon) c.schedule_look(next, &TeamLooks::tick, this);
  }
  void look(events::Context& c);

  const SetGeometry& g_;
  std::vector<int> coop_;
  events::Time dt_;
  std::vector<TeamEnvelope>& rows_;
  Maximum &spread_, &speed_;
  const events::SimulationSpec& spec_;
  std::vector<double> nominal_, linear_;
};

void TeamLooks::look(events::Context& c) {
  const int d = c.dimension(), cols = g_.columns();
  nominal_.resize(d);
  linear_.resize(cols);
  TeamEnvelope row{.time = c.now()};
  // Value of (quantity on agent i) - (on agent j), or of agent i's alone when j < 0.
  auto extremes = [&](int i, int j, bool velocity, double& nominal, double& max, Maximum& best) {
    auto at = [&](int agent, int axis) {
      return velocity ? c.velocity(agent, axis) : c.position(agent, axis);
    };
    for (int a = 0; a < d; ++a) nominal_[a] = at(i, a) - (j >= 0 ? at(j, a) : 0.0);
    for (int k = 0; k < cols; ++k) linear_[k] = at(i, d + k) - (j >= 0 ? at(j, d + k) : 0.0);
    const double n = Eigen::Map<const Eigen::VectorXd>(nominal_.data(), d).norm();
    const double m = g_.max(nominal_.data(), linear_.data());
    nominal = std::max(nominal, n);
    max = std::max(max, m);
    if (m > best.value || best.x0.position.empty()) {
      best.value = m;
      best.time = c.now();
      best.x0 = perturbed(spec_, g_, g_.argmax(nominal_.data(), linear_.data()).delta);
    }
  };
  for (std::size_t p = 0; p < coop_.size(); ++p) {
    extremes(coop_[p], -1, true, row.speed, row.speed_max, speed_);
    for (std::size_t q = p + 1; q < coop_.size(); ++q)
      extremes(coop_[p], coop_[q], false, row.spread, row.spread_max, spread_);
  }
  rows_.push_back(row);
}

}  // namespace

InitialState perturbed(const events::SimulationSpec& spec, const SetGeometry& geometry,
                       const Eigen::MatrixXd& delta) {
  InitialState x{spec.position, spec.velocity};
  const int n = spec.agents();
  for (int k = 0; k < geometry.columns(); ++k) {
    const int coordinate = geometry.coordinates()[k];
    for (int a = 0; a < geometry.dimension(); ++a) {
      if (coordinate < n)
        x.position[spec.coordinate(coordinate, a)] += delta(k, a);
      else
        x.velocity[spec.coordinate(coordinate - n, a)] += delta(k, a);
    }
  }
  return x;
}

ReachResult reach(const ResolvedScenario& resolved, const ReachOptions& options) {
  refuse_undecidable(resolved);
  const events::SimulationSpec& spec = resolved.spec();
  const SetGeometry geometry(options.set, spec.agents(), spec.dimension);
  ReachResult result;
  result.columns = geometry.columns();

  AssemblyOptions assembly;
  assembly.propagation = options.propagation;
  assembly.execution = options.execution;
  assembly.shadows = geometry.coordinates();
  Assembly a = assemble(resolved, assembly);

  std::vector<int> cooperative;
  for (int i = 0; i < spec.agents(); ++i)
    if (!spec.malicious(i)) cooperative.push_back(i);
  const events::Time dt = options.sample_dt > 0
                              ? options.sample_dt
                              : std::max<events::Time>(1, spec.horizon / kDefaultTeamSamples);
  TeamLooks team(geometry, cooperative, dt, result.team, result.disagreement, result.speed, spec);
  a.add(team);

  std::map<std::pair<int, int>, std::size_t> pair_index;
  std::set<std::pair<int, int>> detected;  // certified: every x(0) flagged it
  if (detectors::ObserverDefence* observers = a.observers()) {
    observers->set_residual_test_sink([&](const detectors::ResidualTest& t) {
      const double max = geometry.max(t.axes.data(), t.columns.data());
      const double min = geometry.min(t.axes.data(), t.columns.data());
      ++result.tests;
      const auto key = std::make_pair(t.detector, t.neighbour);
      auto [it, fresh] = pair_index.try_emplace(key, result.pairs.size());
      if (fresh) result.pairs.push_back({t.detector, t.neighbour, {}});
      Maximum& best = result.pairs[it->second].max;
      if (fresh || max > best.value) {
        best.value = max;
        best.time = t.time;
        best.x0 = perturbed(spec, geometry, geometry.argmax(t.axes.data(), t.columns.data()).delta);
      }
      if (options.keep_tests)
        result.test_envelopes.push_back(
            {t.time, t.detector, t.neighbour, t.residual, min, max, t.threshold});
      // A pair once detected is not detected again: its later tests decide nothing.
      if (detected.count(key)) return;
      if (min > t.threshold) {
        detected.insert(key);
        ++result.flagged;
        result.detections.push_back({t.time, t.detector, t.neighbour});
        return;
      }
      if (!(max > t.threshold)) return;
      result.undecided = Undecided{
          t.time,
          t.detector,
          t.neighbour,
          t.threshold,
          min,
          max,
          perturbed(spec, geometry, geometry.argmax(t.axes.data(), t.columns.data()).delta),
          perturbed(spec, geometry, geometry.argmin(t.axes.data(), t.columns.data()).delta)};
      throw DecisionUndecided();
    });
  }
  std::optional<LinkStop> link;
  std::optional<ProximitySetDecisions> links;
  if (spec.topology.kind == events::TopologySpec::Kind::proximity)
    a.add(links.emplace(geometry, link));
  try {
    a.run();
    result.end = spec.horizon;
  } catch (const DecisionUndecided&) {
    if (link)
      result.undecided_link = UndecidedLink{link->time,
                                            link->pair.i,
                                            link->pair.j,
                                            link->radius,
                                            link->min,
                                            link->max,
                                            perturbed(spec, geometry, link->nearest),
                                            perturbed(spec, geometry, link->farthest)};
    result.end = link ? link->time : result.undecided->time;
  }
  result.fingerprint = a.context().fingerprint();
  std::sort(result.pairs.begin(), result.pairs.end(), [](const auto& x, const auto& y) {
    return std::tie(x.detector, x.neighbour) < std::tie(y.detector, y.neighbour);
  });
  return result;
}

}  // namespace rescue::experiments::reach
