// The attack-free run shared by prop:convergence_PE_like and thm:detectability_local:
// the scenario without its attacks, with a recorder of the disagreement norm, the
// applied network signal, and each observer's resets, model changes and unmodelled
// coupling (experiments/checks/parts.hpp).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core/linalg.hpp"

#include "experiments/checks/parts.hpp"
#include "experiments/run/assembly.hpp"

namespace rescue::experiments::checks {
namespace {

// cond(V) of F = V D V^-1 and -spectral abscissa of F.
std::pair<double, double> modal_constants(const Eigen::MatrixXd& f) {
  const core::EigenDecomposition es = core::eigen_decomposition(f);
  if (!es.ok) return {INFINITY, -INFINITY};
  const Eigen::VectorXd s = core::jacobi_singular_values(es.vectors);
  const double cond = s[s.size() - 1] > 0 ? s[0] / s[s.size() - 1] : INFINITY;
  return {cond, -es.values.real().maxCoeff()};
}

class Recorder final : public events::Participant {
 public:
  Recorder(AttackFreeRun& out, detectors::ObserverDefence* observers, double hv, events::Time dt)
      : out_(out), observers_(observers), hv_(hv), dt_(dt) {}

  std::vector<graph::Piece> pieces;

  void start(events::Context& c) override {
    c.schedule(0, events::Phase::record, &Recorder::sample, this);
  }
  void finish(events::Context& c) override {
    sample_chi(c);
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
    sample_chi(c);
    if (c.now() + dt_ < c.spec().horizon)
      c.schedule(c.now() + dt_, events::Phase::record, &Recorder::sample, this);
  }
  void sample_chi(const events::Context& c) {
    const int n = c.spec().agents();
    Eigen::VectorXd p(n), v(n);
    for (int i = 0; i < n; ++i) p[i] = c.position(i), v[i] = c.velocity(i);
    p.array() -= p.mean();
    v.array() -= v.mean();
    const double t = events::to_seconds(c.now());
    const double norm = std::sqrt(p.squaredNorm() + v.squaredNorm());
    if (!out_.chi.empty() && out_.chi.back().first == t) return;
    out_.chi.emplace_back(t, norm);
  }
  void close_piece(events::Time t) {
    if (t > piece_start_)
      pieces.push_back({events::to_seconds(piece_start_), events::to_seconds(t), edges_});
  }
  // alpha * sigma_max of M = L[I, :] - [L_local 0]: rows of the plant's Laplacian for
  // the nodes of I_i, less the model's; M 1 = 0, so ||M p~|| <= sigma_max ||P p~||.
  double coupling(const events::Context& c, const detectors::LocalModel& m,
                  const std::vector<std::vector<int>>& adj) const {
    std::set<std::pair<int, int>> local;
    for (const auto& e : m.edges) local.emplace(std::min(e.i, e.j), std::max(e.i, e.j));
    const int n = static_cast<int>(m.nodes.size());
    std::vector<std::vector<int>> missing(n);  // other endpoints of missing links
    for (int k = 0; k < n; ++k)
      for (int j : adj[m.nodes[k]])
        if (!local.count({std::min(m.nodes[k], j), std::max(m.nodes[k], j)}))
          missing[k].push_back(j);
    std::vector<std::map<int, double>> rows(n);  // row k = sum over missing (a, j) of e_a - e_j
    bool any = false;
    for (int k = 0; k < n; ++k)
      for (int j : missing[k]) {
        rows[k][m.nodes[k]] += 1;
        rows[k][j] -= 1;
        any = true;
      }
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, n);  // M M'
    for (int k = 0; k < n; ++k)
      for (int l = 0; l < n; ++l)
        for (const auto& [col, val] : rows[k])
          if (auto f = rows[l].find(col); f != rows[l].end()) g(k, l) += val * f->second;
    if (!any) return 0;
    const core::SymmetricEigen es = core::symmetric_eigen(g, /*vectors=*/false);
    return c.spec().protocol.alpha * std::sqrt(std::max(0.0, es.values.maxCoeff()));
  }
  void track_observers(const events::Context& c) {
    const auto adj = core::adjacency(c.spec().agents(), c.network().edges());
    const double t = events::to_seconds(c.now());
    for (int i = 0; i < c.spec().agents(); ++i) {
      const auto& model = observers_->model(i);
      const double w = coupling(c, model, adj);
      auto& list = out_.changes[i];
      const bool reset = observers_->last_reset(i) == c.now();
      const bool changed = reset || list.empty() || !(model == models_[i]);
      if (!changed && w == list.back().coupling) continue;
      ObserverChange ch;
      ch.t = t;
      ch.coupling = w;
      if (!changed) {
        ch.kind = ObserverChange::Kind::coupling;
        ch.kappa = list.back().kappa;
        ch.lambda_e = list.back().lambda_e;
      } else {
        ch.kind = reset ? ObserverChange::Kind::reset : ObserverChange::Kind::model;
        models_[i] = model;
        auto found = constants_.find(model);
        if (found == constants_.end()) {
          const auto block = detectors::observer_block(model, c.spec().protocol, hv_);
          found = constants_.emplace(model, modal_constants(Eigen::MatrixXd(block->F))).first;
        }
        ch.kappa = found->second.first;
        ch.lambda_e = found->second.second;
        if (reset) {
          double s = 0;
          for (int k : model.nodes)
            s += c.position(k) * c.position(k) + c.velocity(k) * c.velocity(k);
          ch.w = std::sqrt(s);
          s = 0;
          for (std::size_t k = 1; k < model.nodes.size(); ++k)
            s += c.velocity(model.nodes[k]) * c.velocity(model.nodes[k]);
          ch.w_error = std::sqrt(s);
        }
      }
      list.push_back(ch);
    }
  }

  AttackFreeRun& out_;
  detectors::ObserverDefence* observers_;
  double hv_;
  events::Time dt_;
  events::Time piece_start_ = 0;
  core::EdgeList edges_;
  std::map<int, detectors::LocalModel> models_;
  struct ModelLess {
    bool operator()(const detectors::LocalModel& a, const detectors::LocalModel& b) const {
      return std::tie(a.nodes, a.one_hop, a.edges) < std::tie(b.nodes, b.one_hop, b.edges);
    }
  };
  std::map<detectors::LocalModel, std::pair<double, double>, ModelLess> constants_;
};

}  // namespace

AttackFreeRun attack_free_run(const Scenario& sc, double window) {
  AssemblyOptions options;
  options.attacks = false;
  Assembly a = assemble(sc, options);
  const auto& spec = a.spec();
  AttackFreeRun out;
  auto* observers = a.observers();
  out.observers = observers != nullptr;
  const events::Time dt = sc.detector.observers() ? sc.detector.sample_period
                                                  : std::max<events::Time>(1, spec.horizon / 1000);
  Recorder recorder(out, observers, sc.detector.hv, dt);
  a.add(recorder);  // after the defence: sees each observer's new model and reset time
  if (observers)
    observers->set_residual_sink([&out](events::Time t, int i, int j, double r, double) {
      out.residuals.push_back({events::to_seconds(t), i, j, std::abs(r)});
    });
  a.run();
  if (a.defence()) out.false_alarms = static_cast<int>(a.defence()->detections().size());
  const double horizon = events::to_seconds(spec.horizon);
  out.mu = graph::pe_mu(graph::SwitchingSignal(spec.agents(), recorder.pieces, horizon), window).mu;
  return out;
}

}  // namespace rescue::experiments::checks
