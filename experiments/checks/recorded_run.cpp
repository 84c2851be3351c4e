// The recorded runs of the dynamic checks (experiments/checks/parts.hpp): the scenario
// with or without its attacks, with a recorder of the cooperative agents' state, the
// applied network signal, and each observer's resets and model changes.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core/convergence_bounds.hpp"
#include "core/initial_set.hpp"
#include "core/linalg.hpp"
#include "experiments/checks/parts.hpp"
#include "experiments/run/assembly.hpp"
#include "experiments/run/theorem_threshold.hpp"

namespace rescue::experiments::checks {
namespace {

class Recorder final : public events::Participant {
 public:
  Recorder(RecordedRun& out, detectors::ObserverDefence* observers, double hv, events::Time dt,
           const Capture* capture = nullptr, Eigen::VectorXd* worst = nullptr)
      : out_(out), observers_(observers), hv_(hv), dt_(dt), capture_(capture), worst_(worst) {}

  // for_all_run's |r|: the norm of the residual's linear map (one column per coordinate).
  void residual_for_all(const detectors::ResidualTest& test) {
    const Eigen::Map<const Eigen::VectorXd> h(test.columns.data(),
                                              static_cast<Eigen::Index>(test.columns.size()));
    const double t = events::to_seconds(test.time), r = h.norm();
    out_.residuals.push_back({t, test.detector, test.neighbour, r});
    if (captures(Capture::What::residual, t) && capture_->detector == test.detector &&
        capture_->neighbour == test.neighbour && r > 0)
      *worst_ = h / r;
  }

  // attacked_set_run's |r|: its maximum over the ball, decided for the whole ball.
  void residual_over_set(const detectors::ResidualTest& test) {
    const double t = events::to_seconds(test.time);
    const core::Extreme top = set_->argmax(test.axes.data(), test.columns.data());
    Eigen::MatrixXd x = centre_ + top.delta;  // shadows x axes: [p~; v] of the x(0) attaining it
    out_.residuals.push_back({t, test.detector, test.neighbour, top.value, x.norm()});
    if (captures(Capture::What::residual, t) && capture_->detector == test.detector &&
        capture_->neighbour == test.neighbour)
      *worst_ = Eigen::Map<const Eigen::VectorXd>(top.delta.data(), top.delta.size());
    const auto key = std::make_pair(test.detector, test.neighbour);
    if (detected_.count(key)) return;  // as rescue reach: a detected pair decides nothing more
    if (set_->min(test.axes.data(), test.columns.data()) > test.threshold) {
      detected_.insert(key);
      return;
    }
    if (top.value > test.threshold) {
      out_.undecided_at = t;
      throw SetUndecided();
    }
  }
  struct SetUndecided {};
  // The ball of attacked_set_run around x̄(0), and x̄(0) as [p~; v] per shadow and axis.
  void over_set(const core::SetGeometry* set, Eigen::MatrixXd centre) {
    set_ = set;
    centre_ = std::move(centre);
  }

  void start(events::Context& c) override {
    c.schedule(0, events::Phase::record, &Recorder::sample, this);
  }
  void finish(events::Context& c) override {
    sample_state(c);
    close_piece(c.spec().horizon);
  }
  void network_changed(events::Context& c) override {
    close_piece(c.now());
    edges_ = c.network().edges();
    piece_start_ = c.now();
    if (observers_) track_observers(c);
  }

 private:
  void sample(events::Context& c) {
    sample_state(c);
    if (c.now() + dt_ < c.spec().horizon)
      c.schedule(c.now() + dt_, events::Phase::record, &Recorder::sample, this);
  }
  bool captures(Capture::What what, double t) const {
    return capture_ && capture_->what == what && capture_->t == t;
  }
  // for_all_run's spread and speed: the largest norm over pairs (agents) of the difference
  // of their rows (their row) of the transition map.
  void sample_for_all(const events::Context& c, StateSample& s) {
    const auto& coop = out_.cooperative;
    const int n = static_cast<int>(coop.size()), d = c.dimension(), cols = c.state_axes() - d;
    p_.resize(n, cols);
    v_.resize(n, cols);
    for (int k = 0; k < cols; ++k)
      for (int q = 0; q < n; ++q)
        p_(q, k) = c.position(coop[q], d + k), v_(q, k) = c.velocity(coop[q], d + k);
    int fastest = 0;
    for (int q = 0; q < n; ++q)
      if (const double m = v_.row(q).norm(); m > s.speed) s.speed = m, fastest = q;
    // ||p_q - p_r||^2 = G_qq + G_rr - 2 G_qr with G = P P^T (one matrix product); the pairs
    // within rounding of the largest are measured again directly, and the largest kept.
    gram_.noalias() = p_ * p_.transpose();
    double top = 0;
    for (int q = 0; q < n; ++q)
      for (int r = q + 1; r < n; ++r)
        top = std::max(top, gram_(q, q) + gram_(r, r) - 2 * gram_(q, r));
    const double margin = 1e-6 * top + 1e-300;
    int far_q = 0, far_r = 0;
    for (int q = 0; q < n; ++q)
      for (int r = q + 1; r < n; ++r)
        if (gram_(q, q) + gram_(r, r) - 2 * gram_(q, r) >= top - margin)
          if (const double m = (p_.row(q) - p_.row(r)).norm(); m > s.spread)
            s.spread = m, far_q = q, far_r = r;
    if (captures(Capture::What::spread, s.t) && s.spread > 0)
      *worst_ = (p_.row(far_q) - p_.row(far_r)).transpose() / s.spread;
    if (captures(Capture::What::speed, s.t) && s.speed > 0)
      *worst_ = v_.row(fastest).transpose() / s.speed;
  }
  void sample_state(const events::Context& c) {
    const double t = events::to_seconds(c.now());
    if (!out_.states.empty() && out_.states.back().t == t) return;
    if (out_.for_all) {
      StateSample s;
      s.t = t;
      sample_for_all(c, s);
      out_.states.push_back(s);
      return;
    }
    const auto& coop = out_.cooperative;
    const int n = static_cast<int>(coop.size());
    StateSample s;
    s.t = t;
    // In R^d: the diameter of the positions, the fastest agent's speed, and the
    // disagreement over every axis (the Kronecker system's 2-norm); with one axis the
    // scalar values.
    Eigen::VectorXd p(n), v(n), speed2 = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd points(n, c.dimension());
    double disagreement2 = 0;
    for (int a = 0; a < c.dimension(); ++a) {
      for (int k = 0; k < n; ++k) p[k] = c.position(coop[k], a), v[k] = c.velocity(coop[k], a);
      if (c.dimension() == 1) s.spread = n ? p.maxCoeff() - p.minCoeff() : 0.0;
      points.col(a) = p;
      speed2.array() += v.array().square();
      p.array() -= p.mean();
      v.array() -= v.mean();
      disagreement2 += p.squaredNorm() + v.squaredNorm();
    }
    if (c.dimension() > 1) s.spread = core::diameter(points);
    s.speed = n ? std::sqrt(speed2.maxCoeff()) : 0.0;
    s.disagreement = std::sqrt(disagreement2);
    out_.states.push_back(s);
  }
  void close_piece(events::Time t) {
    if (t > piece_start_)
      out_.pieces.push_back({events::to_seconds(piece_start_), events::to_seconds(t), edges_});
  }
  void track_observers(const events::Context& c) {
    const double t = events::to_seconds(c.now());
    for (int i : out_.cooperative) {
      const auto& model = observers_->model(i);
      auto& list = out_.changes[i];
      const bool reset = observers_->last_reset(i) == c.now();
      if (!reset && !list.empty() && model == models_[i]) continue;
      ObserverChange ch;
      ch.t = t;
      ch.kind = reset || list.empty() ? ObserverChange::Kind::reset : ObserverChange::Kind::model;
      models_[i] = model;
      auto found = constants_.find(model);
      if (found == constants_.end()) {
        const auto block = detectors::observer_block(model, c.spec().protocol, hv_);
        found = constants_.emplace(model, core::modal_exponential_bound(Eigen::MatrixXd(block->F)))
                    .first;
      }
      ch.kappa = found->second.kappa;
      ch.lambda_e = found->second.lambda;
      list.push_back(ch);
    }
  }

  RecordedRun& out_;
  detectors::ObserverDefence* observers_;
  double hv_;
  events::Time dt_;
  const Capture* capture_;
  Eigen::VectorXd* worst_;
  Eigen::MatrixXd p_, v_, gram_;  // sample_for_all's scratch
  const core::SetGeometry* set_ = nullptr;
  Eigen::MatrixXd centre_;
  std::set<std::pair<int, int>> detected_;
  events::Time piece_start_ = 0;
  core::EdgeList edges_;
  std::map<int, detectors::LocalModel> models_;
  struct ModelLess {
    bool operator()(const detectors::LocalModel& a, const detectors::LocalModel& b) const {
      return std::tie(a.nodes, a.one_hop, a.edges) < std::tie(b.nodes, b.one_hop, b.edges);
    }
  };
  std::map<detectors::LocalModel, core::ExponentialBound, ModelLess> constants_;
};

}  // namespace

namespace {

// The scenario's run, or (for_all) its attack-free run for every x(0), or (set_radius > 0)
// its attacked run for every x(0) of that ball around x̄(0), observed.
RecordedRun record(const ResolvedScenario& given, double window, bool attacks, bool for_all,
                   const Capture* capture, Eigen::VectorXd* worst, double set_radius = 0) {
  ResolvedScenario resolved = given;
  AssemblyOptions options;
  options.attacks = attacks;
  if (set_radius > 0)
    for (int k = 0; k < 2 * resolved.spec().agents(); ++k) options.shadows.push_back(k);
  if (for_all) {
    if (resolved.detector.observers()) {
      auto quiet = std::make_shared<detectors::ObserverParameters>(
          resolved.detector.as<detectors::ObserverParameters>());
      quiet->isolate = false;
      resolved.detector = detectors::DetectorSpec(*resolved.detector.kind, std::move(quiet));
    }
    for (int k = 0; k < 2 * resolved.spec().agents(); ++k) options.shadows.push_back(k);
  }
  const Scenario& sc = resolved.source();
  Assembly a = assemble(resolved, options);
  const auto& spec = a.spec();
  RecordedRun out;
  out.for_all = for_all;
  for (int i = 0; i < spec.agents(); ++i)
    if (!spec.malicious(i)) out.cooperative.push_back(i);
  out.x0 = for_all ? 1.0 : initial_state_norm(spec);
  auto* observers = a.observers();
  out.observers = observers != nullptr;
  const auto* parameters =
      sc.detector.observers() ? &resolved.detector.as<detectors::ObserverParameters>() : nullptr;
  const events::Time dt =
      parameters ? parameters->sample_period : std::max<events::Time>(1, spec.horizon / 1000);
  Recorder recorder(out, observers, parameters ? parameters->hv : 0.0, dt, capture, worst);
  a.add(recorder);  // after the defence: sees each observer's new model and reset time
  core::InitialSet ball;
  ball.radius = set_radius;
  const core::SetGeometry set(ball, spec.agents(), spec.dimension);
  if (set_radius > 0) {
    Eigen::MatrixXd centre(set.columns(), spec.dimension);
    for (int k = 0; k < set.columns(); ++k)
      for (int a = 0; a < spec.dimension; ++a) {
        const int i = k % spec.agents(), at = spec.coordinate(i, a);
        centre(k, a) =
            k < spec.agents() ? spec.position[at] - spec.formation[at] : spec.velocity[at];
      }
    recorder.over_set(&set, std::move(centre));
    out.set_radius = set_radius;
    out.x0_min = std::max(0.0, out.x0 - set_radius);
  }
  if (observers && set_radius > 0)
    observers->set_residual_test_sink(
        [&recorder](const detectors::ResidualTest& t) { recorder.residual_over_set(t); });
  else if (observers && for_all)
    observers->set_residual_test_sink(
        [&recorder](const detectors::ResidualTest& t) { recorder.residual_for_all(t); });
  else if (observers)
    observers->set_residual_sink([&out](events::Time t, int i, int j, double r, double) {
      out.residuals.push_back({events::to_seconds(t), i, j, std::abs(r)});
    });
  try {
    a.run();
  } catch (const Recorder::SetUndecided&) {  // out.undecided_at: the run's events end there
  }
  if (a.defence()) {
    out.detections = a.defence()->detections();
    out.isolations = a.defence()->isolations();
  }
  const double horizon = events::to_seconds(spec.horizon);
  out.mu = graph::pe_mu(graph::SwitchingSignal(spec.agents(), out.pieces, horizon), window).mu;
  return out;
}

}  // namespace

RecordedRun recorded_run(const ResolvedScenario& resolved, double window, bool attacks) {
  return record(resolved, window, attacks, false, nullptr, nullptr);
}

RecordedRun for_all_run(const ResolvedScenario& resolved, double window) {
  return record(resolved, window, /*attacks=*/false, true, nullptr, nullptr);
}

RecordedRun attacked_set_run(const ResolvedScenario& resolved, double window, double radius) {
  return record(resolved, window, /*attacks=*/true, false, nullptr, nullptr, radius);
}

std::pair<std::vector<double>, std::vector<double>> worst_set_x0(const ResolvedScenario& resolved,
                                                                 double window, double radius,
                                                                 const Capture& at) {
  const auto& spec = resolved.spec();
  const int n = spec.agents();
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(2 * n * spec.dimension);
  record(resolved, window, /*attacks=*/true, false, &at, &delta, radius);
  std::pair<std::vector<double>, std::vector<double>> x{spec.position, spec.velocity};
  for (int k = 0; k < 2 * n; ++k)  // delta is shadows x axes, column-major
    for (int a = 0; a < spec.dimension; ++a) {
      const double d = delta[a * 2 * n + k];
      (k < n ? x.first : x.second)[spec.coordinate(k % n, a)] += d;
    }
  return x;
}

Eigen::VectorXd worst_unit_x0(const ResolvedScenario& resolved, double window, const Capture& at) {
  Eigen::VectorXd worst = Eigen::VectorXd::Zero(2 * resolved.spec().agents());
  record(resolved, window, /*attacks=*/false, true, &at, &worst);
  return worst;
}

}  // namespace rescue::experiments::checks
