#include "detectors/observers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "core/cascade_operator.hpp"
#include "core/parallel.hpp"
#include "core/roots.hpp"

namespace rescue::detectors {
namespace {

enum Tag : std::int64_t { kSample = 0, kIsolate = 1 };

}  // namespace

std::size_t ObserverDefence::ModelHash::operator()(const LocalModel& m) const {
  std::uint64_t h = 1469598103934665603ull ^ static_cast<std::uint64_t>(m.one_hop);
  auto mix = [&h](std::uint64_t x) { h = (h ^ x) * 1099511628211ull; };
  for (int v : m.nodes) mix(static_cast<std::uint64_t>(v));
  for (const auto& e : m.edges)
    mix((static_cast<std::uint64_t>(e.i) << 32) | static_cast<std::uint64_t>(e.j));
  return static_cast<std::size_t>(h);
}

ObserverDefence::ObserverDefence(const DetectorSpec& detector, const events::SimulationSpec& spec)
    : detector_(detector), protocol_(spec.protocol), seed_(spec.seed) {
  for (int i = 0; i < spec.agents(); ++i)
    if (!spec.malicious(i)) {
      index_[i] = observers_.size();
      observers_.push_back(Observer{i, 0, {}, false, 0});
    }
}

void ObserverDefence::start(events::Context& c) {
  for (auto& o : observers_) o.block = c.add_block();
  c.keep_segments_for(detector_.sample_period);  // crossing_time looks one period back
  c.schedule(0, events::Phase::sample, *this, kSample);
}

double ObserverDefence::threshold_at(const Observer& o, events::Time t) const {
  const double t0 =
      detector_.threshold.since == Threshold::Since::reset ? events::to_seconds(o.reset_time) : 0.0;
  return detector_.threshold.at(events::to_seconds(t), t0);
}

// Keyed by the local graph relabelled 0..n-1 (the matrix depends on nothing else)
// plus a sentinel edge carrying n, so recurring local graphs are checked once.
core::EdgeList ObserverDefence::hurwitz_key(const LocalModel& model) {
  core::EdgeList key;
  const auto& nodes = model.nodes;
  auto local = [&](int a) {
    return static_cast<int>(std::find(nodes.begin(), nodes.end(), a) - nodes.begin());
  };
  for (const auto& e : model.edges) key.emplace_back(local(e.i), local(e.j));
  core::normalize(key);
  key.emplace_back(-1, static_cast<int>(nodes.size()));
  return key;
}

[[noreturn]] void ObserverDefence::not_hurwitz(const core::DrivenBlock& block, int agent,
                                               events::Time t) {
  char msg[256];
  std::snprintf(
      msg, sizeof msg,
      "observer of agent %d at t = %.9g s: A^I - H C is not Hurwitz (spectral abscissa %.6g >= 0); "
      "the default gain is Hurwitz for hv > 0",
      agent, events::to_seconds(t), spectral_abscissa(Eigen::MatrixXd(block.F)));
  throw GainError(msg);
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
      if (detector_.kind != DetectorSpec::Kind::two_hop) continue;
      for (int k : adjacency[end]) hit[k] = 1;
      for (int k : adjacency_[end]) hit[k] = 1;
    }
  std::vector<int> out;
  for (std::size_t i = 0; i < hit.size(); ++i)
    if (hit[i]) out.push_back(static_cast<int>(i));
  return out;
}

// The same local model always gives the same block object, so a configuration that
// recurs (a DoS window ends, a mode returns) is recognised by the propagator's cache.
// Models, blocks and Hurwitz tests are pure functions of the graph, so they are
// computed in parallel; everything that touches the run is applied after, in agent
// order, so the result does not depend on the thread count.
std::vector<std::shared_ptr<const core::DrivenBlock>> ObserverDefence::blocks_for(
    const std::vector<const LocalModel*>& models, const std::vector<int>& agents, events::Time t) {
  const int n = static_cast<int>(models.size());
  std::vector<std::shared_ptr<const core::DrivenBlock>> out(n);
  std::vector<int> fresh;
  for (int k = 0; k < n; ++k) {
    auto it = blocks_.find(*models[k]);
    if (it != blocks_.end()) {
      out[k] = it->second;
    } else {
      fresh.push_back(k);
    }
  }
  const int m = static_cast<int>(fresh.size());
  std::vector<std::shared_ptr<core::DrivenBlock>> built(m);
  std::vector<core::EdgeList> keys(m);
  // The eigenvalue test only where the gains do not make F Hurwitz by construction.
  const bool certified = hurwitz_by_construction(protocol_, detector_.hv);
  const int workers = parallel_workers(m);
  core::parallel_for(m, workers, 8, [&](int q) {
    built[q] = observer_block(*models[fresh[q]], protocol_, detector_.hv);
    if (!certified) keys[q] = hurwitz_key(*models[fresh[q]]);
  });
  std::vector<int> untested;  // first index of each key not yet in hurwitz_
  std::map<core::EdgeList, int> first;
  for (int q = 0; q < m && !certified; ++q)
    if (!hurwitz_.count(keys[q]) && first.emplace(keys[q], q).second) untested.push_back(q);
  std::vector<char> stable(untested.size());
  const int testers = parallel_workers(static_cast<int>(untested.size()));
  core::parallel_for(static_cast<int>(untested.size()), testers, 1, [&](int u) {
    stable[u] = spectral_abscissa(Eigen::MatrixXd(built[untested[u]]->F)) < 0;
  });
  for (std::size_t u = 0; u < untested.size(); ++u)
    hurwitz_.emplace(keys[untested[u]], stable[u] != 0);
  for (int q = 0; q < m; ++q) {
    if (!certified && !hurwitz_.at(keys[q])) not_hurwitz(*built[q], agents[fresh[q]], t);
    if (blocks_.size() >= kMaxInternedBlocks) blocks_.clear();
    blocks_.emplace(*models[fresh[q]], built[q]);
    out[fresh[q]] = built[q];
  }
  return out;
}

int ObserverDefence::parallel_workers(int items) {
  // core::parallel_rows() = 0 (tests) splits every loop, however small.
  return items >= std::min(kParallelItems, core::parallel_rows()) ? core::block_threads() : 1;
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
  const std::uint64_t key = edges_hash(edges_);
  auto known = network_models_.find(key);
  if (known != network_models_.end() && known->second.edges != edges_)
    known = network_models_.end();
  const bool seen = known != network_models_.end();
  const int workers = seen ? 1 : parallel_workers(n);
  core::parallel_for(n, workers, 16, [&](int k) {
    if (seen) {
      models[k] = known->second.models[index_.at(candidates[k])];
    } else {
      models[k] = detector_.kind == DetectorSpec::Kind::two_hop
                      ? two_hop_model(candidates[k], adjacency)
                      : one_hop_model(candidates[k], adjacency);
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
  const auto blocks = blocks_for(changed_models, changed, c.now());
  std::vector<int> reset, replaced;
  for (std::size_t k = 0; k < changed.size(); ++k) {
    Observer& o = observers_[index_.at(changed[k])];
    LocalModel& m = models[which[k]];
    const bool new_nodes = !o.initialised || m.nodes != o.model.nodes;
    o.model = std::move(m);
    if (new_nodes) {
      // Re-initialise from the measurement: positions and own velocity, others 0.
      const int d = static_cast<int>(o.model.nodes.size());
      Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * d);
      for (int q = 0; q < d; ++q) x[q] = c.position(o.model.nodes[q]);
      x[d] = c.velocity(o.agent);
      c.set_block(o.block, blocks[k], std::move(x));
      o.initialised = true;
      o.reset_time = c.now();
      reset.push_back(o.agent);
    } else {
      c.set_block_model(o.block, blocks[k]);
      replaced.push_back(o.agent);
    }
  }
  if (!seen) {
    if (network_models_.size() >= kMaxNetworks) network_models_.clear();
    NetworkModels& entry = network_models_[key];
    entry.edges = edges_;
    entry.models.clear();
    for (const auto& o : observers_) entry.models.push_back(o.model);
  }
  if (!reset.empty()) c.record({c.now(), "observer_reset", reset, {}, {}, {}});
  if (!replaced.empty()) c.record({c.now(), "observer_model", replaced, {}, {}, {}});
}

std::uint64_t ObserverDefence::edges_hash(const core::EdgeList& edges) {
  std::uint64_t h = 1469598103934665603ull ^ edges.size();
  for (const auto& e : edges)
    h = (h ^ ((static_cast<std::uint64_t>(e.i) << 32) | static_cast<std::uint32_t>(e.j))) *
        1099511628211ull;
  return h;
}

double ObserverDefence::crossing_time(const events::Context& c, const Observer& o, int k,
                                      events::Time t) const {
  const int j = o.model.nodes[k];
  const events::Time previous = t - detector_.sample_period;
  for (const auto& seg : c.recent_segments()) {
    // Only segments since the last re-initialisation share the current node order.
    if (seg.end <= previous || seg.end > t || seg.start < o.reset_time) continue;
    const int np = seg.model->plant_dim();
    // g(tau) = |p~_j - p^_j| - eps on this segment's closed-form trajectory.
    const core::JointTrajectory trajectory(*seg.model, seg.state, o.block);
    auto g = [&](double tau) {
      const Eigen::VectorXd z = trajectory(tau);
      const double r = z[j] - z[np + k];
      return std::abs(r) - threshold_at(o, seg.start + events::from_seconds(tau));
    };
    const double a = events::to_seconds(std::max(seg.start, previous) - seg.start);
    const double b = events::to_seconds(seg.end - seg.start);
    const double ga = g(a);
    if (ga > 0) return events::to_seconds(seg.start) + a;
    if (auto root = core::first_sign_change(g, a, b, 4, 1e-12))
      return events::to_seconds(seg.start) + *root;
  }
  return events::to_seconds(t);  // only the noisy measurement crossed
}

void ObserverDefence::sample(events::Time t, events::Context& c) {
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
  const int workers = parallel_workers(first_residual_[n] / kResidualsPerItem);
  // Counted from the start, the threshold is one number for every observer.
  const bool shared = detector_.threshold.since != Threshold::Since::reset;
  const double common = shared && n > 0 ? threshold_at(observers_[0], t) : 0.0;
  core::parallel_for(n, workers, 64, [&](int q) {
    const Observer& o = observers_[q];
    const Eigen::VectorXd& x = c.block_state(o.block);
    thresholds_[q] = shared ? common : threshold_at(o, t);
    for (int k = 1; k <= o.model.one_hop; ++k) {
      const int j = o.model.nodes[k];
      double r = c.position(j) - x[k];
      if (detector_.noise_std > 0) {
        core::RandomStream rng(seed_,
                               {static_cast<std::uint64_t>(core::Stream::measurement_noise),
                                static_cast<std::uint64_t>(o.agent), static_cast<std::uint64_t>(j),
                                static_cast<std::uint64_t>(index)});
        r += detector_.noise_std * rng.normal();
      }
      residuals_[first_residual_[q] + k - 1] = r;
    }
  });
  std::vector<std::pair<int, int>> flagged;
  for (int q = 0; q < n; ++q) {
    const Observer& o = observers_[q];
    const double eps = thresholds_[q];
    for (int k = 1; k <= o.model.one_hop; ++k) {
      const int j = o.model.nodes[k];
      const double r = residuals_[first_residual_[q] + k - 1];
      if (sink_) sink_(t, o.agent, j, r, eps);
      if (!(std::abs(r) > eps)) continue;
      if (!detected_.insert({o.agent, j}).second) continue;
      detections_.push_back({t, crossing_time(c, o, k, t), o.agent, j});
      flagged.emplace_back(o.agent, j);
    }
  }
  c.record({t, "detector_sample", {}, {}, {}, {}});
  for (auto [i, j] : flagged) {
    c.record({t, "detection", {i, j}, {}, {}, {}});
    if (detector_.isolate) c.schedule(t, events::Phase::isolation, *this, kIsolate, i, j);
  }
  c.schedule(t + detector_.sample_period, events::Phase::sample, *this, kSample);
}

void ObserverDefence::handle(const events::Event& e, events::Context& c) {
  if (e.tag == kSample) {
    sample(e.time, c);
    return;
  }
  const core::Edge link(e.a, e.b);
  if (!cut_.insert(link).second) return;
  c.network().isolate(link);
  isolations_.push_back({e.time, link});
  c.record({e.time, "isolation", {e.a, e.b}, {link}, {}, {}});
}

}  // namespace rescue::detectors
