#include "detectors/observers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "core/crossings.hpp"
#include "core/parallel.hpp"
#include "events/crossing_search.hpp"

namespace rescue::detectors {

ObserverDefence::ObserverDefence(const ObserverParameters& detector, Measured measured,
                                 const events::SimulationSpec& spec)
    : detector_(detector),
      measured_(measured),
      protocol_(spec.protocol),
      seed_(spec.seed),
      cache_(spec.protocol, detector.hv) {
  if (detector.threshold.kind == Threshold::Kind::envelope && !detector.threshold.envelope)
    throw std::logic_error("an envelope threshold's table is filled by the resolution stage");
  for (int i = 0; i < spec.agents(); ++i)
    if (!spec.malicious(i)) {
      index_[i] = observers_.size();
      observers_.push_back(Observer{i, 0, {}, false, 0, {}});
    }
}

void ObserverDefence::start(events::Context& c) {
  for (auto& o : observers_) o.block = c.add_block();
  c.keep_segments_for(detector_.sample_period);  // crossing_time looks one period back
  c.schedule_look(0, &ObserverDefence::sample, this);
}

Threshold ObserverDefence::threshold_of(const Observer& o, double& t0) const {
  const Threshold& th = detector_.threshold;
  if (th.kind != Threshold::Kind::theorem) {
    t0 = th.since == Threshold::Since::reset ? events::to_seconds(o.reset_time) : 0.0;
    return th;
  }
  // start e^{-l (t - t_k)} + limit (1 - e^{-l (t - t_k)}) as an exponential from t_k.
  Threshold e;
  e.kind = Threshold::Kind::exponential;
  e.k = o.theorem.start - o.theorem.limit;
  e.rate = o.theorem.lambda_e;
  e.floor = o.theorem.limit;
  t0 = o.theorem.t_k;
  return e;
}

double ObserverDefence::threshold_at(const Observer& o, events::Time t) const {
  double t0 = 0;
  return threshold_of(o, t0).at(events::to_seconds(t), t0);
}

// w_I: at a reset the error is the unmeasured velocities, bounded by the state bound
// (eq. 2hop_obs_IC, eq. state_bounds); when only the links change the error is kept and
// the bound carries on from the interval before.
void ObserverDefence::restart_theorem_threshold(
    Observer& o, const std::shared_ptr<const core::DrivenBlock>& block, bool reset, double now) {
  auto found = modal_bounds_.find(block);
  if (found == modal_bounds_.end())
    found = modal_bounds_.emplace(block, core::modal_exponential_bound(Eigen::MatrixXd(block->F)))
                .first;
  const auto& bound = found->second;
  if (!(std::isfinite(bound.kappa) && bound.lambda > 0))
    throw events::NumericalError("the observer matrix of agent " + std::to_string(o.agent) +
                                 " at t = " + std::to_string(now) +
                                 " s has no finite kappa_e (defective or not Hurwitz): the "
                                 "theorem's threshold is not defined");
  const auto& state = detector_.threshold.state;
  const double w = reset ? state.at(now) : o.theorem.at(now);
  o.theorem = core::residual_threshold(now, w, bound, protocol_.alpha, state);
}

// Agents whose local model an edge change can alter: for the 2-hop model those
// within one hop of a changed link's ends (old or new graph), for the 1-hop model
// the ends themselves. A change elsewhere leaves their I_i and L'' as they were.
std::vector<int> ObserverDefence::affected_agents(
    const core::EdgeList& before, const core::EdgeList& after,
    const std::vector<std::vector<int>>& adjacency) const {
  core::EdgeList changed;
  std::set_symmetric_difference(before.begin(), before.end(), after.begin(), after.end(),
                                std::back_inserter(changed));
  std::vector<char> hit(adjacency.size(), 0);
  for (const auto& e : changed)
    for (int end : {e.i, e.j}) {
      hit[end] = 1;
      if (measured_ != Measured::two_hop) continue;
      for (int k : adjacency[end]) hit[k] = 1;
      for (int k : adjacency_[end]) hit[k] = 1;
    }
  std::vector<int> out;
  for (std::size_t i = 0; i < hit.size(); ++i)
    if (hit[i]) out.push_back(static_cast<int>(i));
  return out;
}

void ObserverDefence::network_changed(events::Context& c) {
  const auto& adjacency = c.network().adjacency();
  std::vector<int> candidates;
  if (configured_) {
    candidates = affected_agents(edges_, c.network().edges(), adjacency);
  } else {
    for (const auto& o : observers_) candidates.push_back(o.agent);
  }
  std::erase_if(candidates, [&](int agent) { return !index_.count(agent); });  // malicious
  configured_ = true;
  edges_ = c.network().edges();
  adjacency_ = adjacency;
  const int n = static_cast<int>(candidates.size());
  std::vector<LocalModel> models(n);
  // A network seen before (a mode that returns, the end of a DoS window) has its
  // models already; otherwise they are computed, in parallel.
  const std::vector<LocalModel>* known = cache_.on_network(edges_);
  const int workers = known ? 1 : c.execution().workers_for_items(n);
  core::parallel_for(n, workers, 16, [&](int k) {
    if (known) {
      models[k] = (*known)[index_.at(candidates[k])];
    } else {
      models[k] = local_model(measured_, candidates[k], adjacency);
    }
  });
  std::vector<int> changed, which;  // agents whose model changed, and their index in models
  std::vector<const LocalModel*> changed_models;
  for (int k = 0; k < n; ++k) {
    const Observer& o = observers_[index_.at(candidates[k])];
    if (o.initialised && models[k] == o.model) continue;
    changed.push_back(candidates[k]);
    which.push_back(k);
    changed_models.push_back(&models[k]);
  }
  const auto blocks = cache_.blocks_for(changed_models, changed, c.now(), c.execution());
  std::vector<int> reset, replaced;
  for (std::size_t k = 0; k < changed.size(); ++k) {
    Observer& o = observers_[index_.at(changed[k])];
    LocalModel& m = models[which[k]];
    const bool new_nodes = !o.initialised || m.nodes != o.model.nodes;
    o.model = std::move(m);
    if (new_nodes) {
      // Re-initialise from the measurement: positions and own velocity, others 0.
      const int d = static_cast<int>(o.model.nodes.size());
      std::vector<Eigen::VectorXd> axes(c.state_axes());
      for (int a = 0; a < c.state_axes(); ++a) {
        Eigen::VectorXd& x = axes[a] = Eigen::VectorXd::Zero(2 * d);
        for (int q = 0; q < d; ++q) x[q] = c.position(o.model.nodes[q], a);
        x[d] = c.velocity(o.agent, a);
      }
      c.set_block(o.block, blocks[k], std::move(axes));
      o.initialised = true;
      o.reset_time = c.now();
      reset.push_back(o.agent);
    } else {
      c.set_block_model(o.block, blocks[k]);
      replaced.push_back(o.agent);
    }
    if (detector_.threshold.kind == Threshold::Kind::theorem)
      restart_theorem_threshold(o, blocks[k], new_nodes, events::to_seconds(c.now()));
  }
  if (!known) {
    std::vector<LocalModel> all;
    for (const auto& o : observers_) all.push_back(o.model);
    cache_.remember(edges_, std::move(all));
  }
  if (!reset.empty())
    c.record({.time = c.now(), .type = events::EventType::observer_reset, .agents = reset});
  if (!replaced.empty())
    c.record({.time = c.now(), .type = events::EventType::observer_model, .agents = replaced});
}

// eps(T + s) for s in [0, h] as a Taylor model of `terms` terms (exact series of the
// exponential, with its Lagrange remainder).
core::TaylorModel ObserverDefence::threshold_model(const Observer& o, double at, double h,
                                                   int terms) const {
  double t0 = 0;
  const Threshold th = threshold_of(o, t0);
  core::TaylorModel f;
  f.terms = terms;
  if (th.kind == Threshold::Kind::constant) {
    f.coef[0] = th.value;
    return f;
  }
  double term = th.k * std::exp(-th.rate * (at - t0));  // A (-rate)^m / m!
  f.coef[0] = th.floor;
  for (int m = 0; m < terms; ++m) {
    f.coef[m] += term;
    term *= -th.rate / (m + 1);
  }
  f.error = std::abs(term) * std::pow(h, terms) * std::exp(std::max(0.0, -th.rate) * h) +
            core::kRoundingMargin * (std::abs(th.floor) + f.magnitude(h));
  return f;
}

// Only segments since the last re-initialisation share the current node order; the
// theorem's threshold holds its current form only since the last model change.
events::Time ObserverDefence::crossing_origin(const Observer& o) const {
  return detector_.threshold.kind == Threshold::Kind::theorem
             ? std::max(o.reset_time, events::from_seconds(o.theorem.t_k))
             : o.reset_time;
}

ObserverDefence::ResidualView ObserverDefence::residual_view(const events::Context& c,
                                                             const events::Segment& seg,
                                                             const Observer& o, int k) const {
  ResidualView v;
  v.m = core::joint_matrix(*seg.model, o.block);
  v.scaling = core::balanced_log_norm(v.m);
  v.residual = {{{c.layout().position(o.model.nodes[k]), 1.0}, {seg.model->plant_dim() + k, -1.0}}};
  v.widest_scale = std::max(v.scaling.d[v.residual[0].first], v.scaling.d[v.residual[1].first]);
  return v;
}

// crossing_time's witness on one step: |r| - eps on a line (each sign in turn), ||r||^2 -
// eps^2 in R^d, r the difference of two entries of the observer's joint state (the measured
// position and its estimate), eps the observer's threshold as a Taylor model of time.
class ObserverDefence::ResidualWitness final : public events::CrossingWitness {
 public:
  static constexpr double kGrid = 1e-9;
  ResidualWitness(const ObserverDefence& d, const Observer& o, const ResidualView& v,
                  events::Time end)
      : d_(d), o_(o), v_(v), end_(end) {}

  double target(events::Time at) const override {
    const double eps = std::min(d_.threshold_at(o_, at), d_.threshold_at(o_, end_));
    return 0.25 * kCrossingTolerance * std::max(eps, 1e-9) / v_.widest_scale;
  }
  double seconds(std::int64_t steps) const override { return static_cast<double>(steps) * kGrid; }
  std::string uncertifiable(events::Time at, double, double) const override {
    return "crossing_time cannot be certified on the 1 ns grid at t = " +
           std::to_string(events::to_seconds(at)) +
           " s (the residual's dynamics are too fast or badly scaled)";
  }
  std::optional<std::int64_t> first_zero(const std::vector<core::LinearTaylor>& axes,
                                         events::Time at, std::int64_t steps, double h) override {
    const double at_s = events::to_seconds(at);
    if (axes.size() == 1) {
      const core::TaylorModel r = axes[0].model(v_.residual, 0.0, h);
      const core::TaylorModel e = d_.threshold_model(o_, at_s, h, axes[0].order());
      std::optional<std::int64_t> hit;
      for (double sign : {1.0, -1.0}) {  // sign * r - eps reaches 0
        core::TaylorModel g = r;
        for (int q = 0; q < g.terms; ++q) g.coef[q] = sign * g.coef[q] - e.coef[q];
        g.error = r.error + e.error;
        if (auto n = core::first_reach(g, steps, kGrid, false); n && (!hit || *n < *hit)) hit = n;
      }
      return hit;
    }
    core::TaylorModel g;  // ||r||^2 - eps^2
    int order = 1;
    for (const auto& axis : axes) {
      const core::TaylorModel r = axis.model(v_.residual, 0.0, h);
      g = core::linear_combination(g, 1.0, core::product(r, r, h), 1.0, h);
      order = std::max(order, axis.order());
    }
    const core::TaylorModel e = d_.threshold_model(o_, at_s, h, order);
    g = core::linear_combination(g, 1.0, core::product(e, e, h), -1.0, h);
    return core::first_reach(g, steps, kGrid, false);
  }

 private:
  const ObserverDefence& d_;
  const Observer& o_;
  const ResidualView& v_;
  events::Time end_;
};

// The first instant in (t - period, t], after the last reset, at which the noise-free
// |r| (its Euclidean norm over the axes in R^d) reaches eps: certified on each segment of
// the period in turn by the crossing engine (events/crossing_search.hpp), however many
// segments there are.
double ObserverDefence::crossing_time(const events::Context& c, const Observer& o, int k,
                                      events::Time t) const {
  const events::Time previous = t - detector_.sample_period, origin = crossing_origin(o);
  for (const auto& seg : c.recent_segments()) {
    if (seg.end <= previous || seg.start < origin) continue;
    const ResidualView view = residual_view(c, seg, o, k);
    const auto& residual = view.residual;
    const events::Time from = std::max<events::Time>(seg.start, previous + 1);
    std::optional<core::ExpmAction> advance;
    std::vector<Eigen::VectorXd> z;
    double size = 0;  // |r| on a line, ||r||^2 in R^d, at `from`
    for (int a = 0; a < c.dimension(); ++a) {
      z.push_back(core::pack(*seg.model, seg.axes[a], o.block));
      if (from > seg.start) {
        if (!advance) advance.emplace(view.m);
        z.back() = (*advance)(events::to_seconds(from - seg.start), z.back());
      }
      const double ra = z.back()[residual[0].first] - z.back()[residual[1].first];
      size = c.dimension() == 1 ? std::abs(ra) : size + ra * ra;
    }
    if ((c.dimension() == 1 ? size : std::sqrt(size)) >= threshold_at(o, from))
      return events::to_seconds(from);
    ResidualWitness witness(*this, o, view, seg.end);
    if (const auto hit =
            events::first_crossing(view.m, view.scaling, std::move(z), from, seg.end, witness))
      return events::to_seconds(*hit);
  }
  return events::to_seconds(t);  // only the noisy measurement crossed
}

void ObserverDefence::sample(events::Context& c) {
  const events::Time t = c.now();
  const std::int64_t index = t / detector_.sample_period;
  // Every residual first (independent per observer, so in parallel), then the tests
  // in observer order.
  const int n = static_cast<int>(observers_.size());
  first_residual_.resize(n + 1);
  first_residual_[0] = 0;
  for (int q = 0; q < n; ++q)
    first_residual_[q + 1] = first_residual_[q] + observers_[q].model.one_hop;
  residuals_.resize(first_residual_[n]);
  thresholds_.resize(n);
  // A residual is a few flops: only very large teams repay a parallel region here.
  const int workers = c.execution().workers_for_items(first_residual_[n] / kResidualsPerItem);
  // Counted from the start, the threshold is one number for every observer.
  const detectors::EnvelopeTable* envelope = detector_.threshold.envelope.get();
  const bool shared = detector_.threshold.kind != Threshold::Kind::theorem &&
                      detector_.threshold.since != Threshold::Since::reset && !envelope;
  const double common = shared && n > 0 ? threshold_at(observers_[0], t) : 0.0;
  const int dims = c.dimension();
  // Axis a's measured residual; axis 0's noise stream is the one-dimensional one.
  auto axis_residual = [&](const Observer& o, int k, int a) {
    const int j = o.model.nodes[k];
    double r = c.position(j, a) - c.block_state(o.block, a)[k];
    if (detector_.noise_std > 0) {
      const auto stream = static_cast<std::uint64_t>(core::Stream::measurement_noise);
      const auto from = static_cast<std::uint64_t>(o.agent), to = static_cast<std::uint64_t>(j);
      const auto at = static_cast<std::uint64_t>(index);
      core::RandomStream rng =
          a == 0 ? core::RandomStream(seed_, {stream, from, to, at})
                 : core::RandomStream(seed_, {stream, from, to, at, static_cast<std::uint64_t>(a)});
      r += detector_.noise_std * rng.normal();
    }
    return r;
  };
  core::parallel_for(n, workers, 64, [&](int q) {
    const Observer& o = observers_[q];
    thresholds_[q] = shared ? common : threshold_at(o, t);
    for (int k = 1; k <= o.model.one_hop; ++k) {
      double r = axis_residual(o, k, 0);
      if (dims > 1) {  // the Euclidean norm of the per-axis residuals (docs/model.md)
        double s = r * r;
        for (int a = 1; a < dims; ++a) {
          const double ra = axis_residual(o, k, a);
          s += ra * ra;
        }
        r = std::sqrt(s);
      }
      residuals_[first_residual_[q] + k - 1] = r;
    }
  });
  std::vector<std::pair<int, int>> flagged;
  for (int q = 0; q < n; ++q) {
    const Observer& o = observers_[q];
    for (int k = 1; k <= o.model.one_hop; ++k) {
      const int j = o.model.nodes[k];
      const double r = residuals_[first_residual_[q] + k - 1];
      // The envelope threshold is the pair's own (a table of the test instants).
      const double eps = envelope ? envelope->at(o.agent, j, t) : thresholds_[q];
      if (test_sink_) {
        ResidualTest& test = test_;  // reused: its vectors keep their storage
        test.time = t, test.detector = o.agent, test.neighbour = j, test.residual = r;
        test.threshold = eps;
        test.axes.clear();
        test.columns.clear();
        for (int a = 0; a < dims; ++a) test.axes.push_back(axis_residual(o, k, a));
        for (int a = dims; a < c.state_axes(); ++a)
          test.columns.push_back(c.position(j, a) - c.block_state(o.block, a)[k]);
        test_sink_(test);
      }
      if (sink_) sink_(t, o.agent, j, r, eps);
      if (!(std::abs(r) > eps)) continue;
      if (!detected_.insert({o.agent, j}).second) continue;
      // The envelope is defined at the test instants only: the detection is at its test.
      detections_.push_back(
          {t, envelope ? events::to_seconds(t) : crossing_time(c, o, k, t), o.agent, j});
      flagged.emplace_back(o.agent, j);
    }
  }
  c.record({.time = t, .type = events::EventType::detector_sample});
  for (auto [i, j] : flagged) {
    c.record({.time = t, .type = events::EventType::detection, .agents = {i, j}});
    if (detector_.isolate)
      c.schedule(t, events::Phase::isolation, &ObserverDefence::isolate, this, i, j);
  }
  c.schedule_look(t + detector_.sample_period, &ObserverDefence::sample, this);
}

void ObserverDefence::isolate(events::Context& c, int detector, int suspect) {
  cuts_.cut(c, detector, suspect, isolations_);
}

long long observer_states(const DetectorSpec& detector, const events::SimulationSpec& spec,
                          const core::EdgeList& graph) {
  if (!detector.observers()) return 0;
  const auto adjacency = core::adjacency(spec.agents(), graph);
  long long states = 0;
  for (int i = 0; i < spec.agents(); ++i) {
    if (spec.malicious(i)) continue;
    const LocalModel m = local_model(detector.measured(), i, adjacency);
    states += 2 * static_cast<long long>(m.nodes.size());
  }
  return states;
}

}  // namespace rescue::detectors

namespace rescue::detectors {

void ObserverParameters::describe(ParameterVisitor& v) {
  v.threshold("threshold", threshold,
              {.doc = "the residual threshold eps(t) (below)",
               .unit = "length",
               .required = true,
               .example = R"({"kind": "constant", "value": 0.95})"});
  v.number("hv", hv,
           {.doc = "the observer gain; every hv > 0 gives a stable observer on every graph",
            .lo = 0,
            .hi = core::kMaxMagnitude,
            .lo_open = true,
            .why = "with hv <= 0 the observer of an agent without neighbours (A^I - H C) is not "
                   "Hurwitz, and every agent is alone under a DoS window"});
  v.duration(
      "sample_period", sample_period,
      {.doc = "seconds between residual tests: their instants are its multiples", .unit = "s"});
  v.boolean("isolate", isolate, {.doc = "a detection cuts the link for good"});
  v.noise("noise", noise_std,
          {.doc = "Gaussian noise added to each tested residual", .unit = "length"});
}

namespace {

DefenceKind observer_kind(Measured measured) {
  const bool two = measured == Measured::two_hop;
  DefenceKind k;
  k.name = two ? "two_hop" : "one_hop";
  k.title = two ? "Local observers, 2-hop" : "Local observers, 1-hop";
  k.summary = two ? "the RESCUE local observers on 2-hop information: each cooperative agent "
                    "tests its neighbours' residuals and cuts the links of those it flags"
                  : "the same observers on 1-hop information (the star Laplacian L')";
  k.role = DefenceRole::observers;
  k.measured = measured;
  k.defaults = [] { return std::make_unique<ObserverParameters>(); };
  k.make = [measured](const DefenceParameters& p, const events::SimulationSpec& spec) {
    return std::make_unique<ObserverDefence>(static_cast<const ObserverParameters&>(p), measured,
                                             spec);
  };
  k.check = [](const DefenceParameters& p,
               const events::SimulationSpec&) -> std::optional<ParameterError> {
    const auto& o = static_cast<const ObserverParameters&>(p);
    if (o.noise_std > 0 && o.threshold.kind == Threshold::Kind::theorem)
      return ParameterError{"noise.std",
                            "expected 0 with threshold kind \"theorem\": eq. res_threshold bounds "
                            "noise-free residuals"};
    return std::nullopt;
  };
  return k;
}

}  // namespace

DefenceKind two_hop_kind() {
  return observer_kind(Measured::two_hop);
}
DefenceKind one_hop_kind() {
  return observer_kind(Measured::one_hop);
}

}  // namespace rescue::detectors
