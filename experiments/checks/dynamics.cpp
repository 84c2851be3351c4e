// prop:convergence_PE_like and prop:observability_local (experiments/checks/checks.hpp).
#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "core/linalg.hpp"

#include "detectors/local_model.hpp"
#include "experiments/checks/parts.hpp"

namespace rescue::experiments::checks {

double eta_of(double alpha, double gamma, double mu) {
  if (!(mu > 0)) return 0;
  const std::complex<double> disc = std::sqrt(std::complex<double>(gamma * gamma - 4 * alpha * mu));
  return (gamma - disc.real()) / 2;
}

CheckResult convergence_pe_like(const Input& in, const AttackFreeRun& run, double& lambda_chi) {
  CheckResult res;
  res.label = "prop:convergence_PE_like";
  const auto& protocol = in.scenario.simulation->protocol;
  auto& num = res.numbers;
  num["window"] = in.window;
  num["mu"] = run.mu;
  const double eta = eta_of(protocol.alpha, protocol.gamma, run.mu);
  lambda_chi = eta * std::exp(-2 * eta * in.window);
  num["eta"] = eta;
  num["lambda_chi"] = lambda_chi;
  num["false_alarms_attack_free"] = run.false_alarms;
  if (protocol.sampled) {
    res.reason = "sampled protocol (DP-MSR): the proposition is about the continuous protocol";
    return res;
  }
  if (!(run.mu > 1e-12)) {
    res.reason = "the attack-free signal is not (mu, T)-PE connected (mu = 0)";
    return res;
  }
  if (run.chi.size() < 3 || !(run.chi.front().second > 1e-12)) {
    res.reason = "no disagreement to measure at t = 0";
    return res;
  }
  // Least-squares slope of ln ||chi|| while it is above 1e-12 ||chi(0)|| (round-off floor).
  const double x0 = run.chi.front().second, floor = 1e-12 * x0;
  double st = 0, sy = 0, stt = 0, sty = 0;
  int m = 0;
  double t_last = 0, x_last = x0;
  for (const auto& [t, x] : run.chi) {
    if (!(x > floor)) break;
    const double y = std::log(x);
    st += t, sy += y, stt += t * t, sty += t * y, ++m;
    t_last = t, x_last = x;
  }
  const double slope = (m * sty - st * sy) / (m * stt - st * st);
  const double measured = -slope;
  const double endpoint = t_last > 0 ? -std::log(x_last / x0) / t_last : 0.0;
  num["chi0"] = x0;
  num["chi_end"] = x_last;
  num["t_end"] = t_last;
  num["samples"] = m;
  num["measured_rate"] = measured;
  num["endpoint_rate"] = endpoint;
  num["ratio"] = lambda_chi > 0 ? measured / lambda_chi : INFINITY;
  res.status = measured >= lambda_chi ? CheckStatus::holds : CheckStatus::violated;
  if (res.status == CheckStatus::violated) res.reason = "measured rate below lambda_chi";
  return res;
}

namespace {

// PBH: rank [lambda I - A; C] = 2n at every eigenvalue of A.
bool pbh_observable(const detectors::LocalModel& model, const core::Protocol& p, double& worst) {
  const int n = static_cast<int>(model.nodes.size());
  std::map<int, int> local;
  for (int k = 0; k < n; ++k) local[model.nodes[k]] = k;
  Eigen::MatrixXd lap = Eigen::MatrixXd::Zero(n, n);
  for (const auto& e : model.edges) {
    const int a = local.at(e.i), b = local.at(e.j);
    lap(a, a) += 1, lap(b, b) += 1, lap(a, b) -= 1, lap(b, a) -= 1;
  }
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -p.alpha * lap;
  a.bottomRightCorner(n, n) = -p.gamma * Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n + 1, 2 * n);
  c.topLeftCorner(n, n).setIdentity();
  c(n, n) = 1;  // own velocity
  const Eigen::VectorXcd eigenvalues = core::eigenvalues(a);
  bool ok = true;
  for (int k = 0; k < 2 * n; ++k) {
    const std::complex<double> lambda = eigenvalues[k];
    Eigen::MatrixXcd pencil(3 * n + 1, 2 * n);
    pencil.topRows(2 * n) =
        lambda * Eigen::MatrixXcd::Identity(2 * n, 2 * n) - a.cast<std::complex<double>>();
    pencil.bottomRows(n + 1) = c.cast<std::complex<double>>();
    const Eigen::VectorXd s = core::singular_values(pencil);
    const double tol = std::max(1e-12, 1e-9 * s[0]);
    int rank = 0;
    for (int q = 0; q < s.size(); ++q) rank += s[q] > tol;
    worst = std::min(worst, s[s.size() - 1] / s[0]);
    ok = ok && rank == 2 * n;
  }
  return ok;
}

}  // namespace

CheckResult observability_local(const Input& in) {
  CheckResult res;
  res.label = "prop:observability_local";
  const auto& spec = *in.scenario.simulation;
  const auto& modes = spec.topology.modes;
  const bool one_hop = in.scenario.detector.kind == detectors::DetectorSpec::Kind::one_hop;
  auto& num = res.numbers;
  num["local_model"] = one_hop ? "one_hop" : "two_hop";
  if (modes.empty()) {
    res.reason = "the topology has no mode graphs (proximity schedule)";
    return res;
  }
  int pairs = 0, observable = 0;
  double worst = 1;  // smallest sigma_min / sigma_max of a PBH pencil
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const auto adj = core::adjacency(spec.agents(), modes[m]);
    for (int i = 0; i < spec.agents(); ++i) {
      if (spec.malicious(i)) continue;
      const auto model =
          one_hop ? detectors::one_hop_model(i, adj) : detectors::two_hop_model(i, adj);
      ++pairs;
      if (pbh_observable(model, spec.protocol, worst))
        ++observable;
      else
        failures.push_back({{"mode", m}, {"agent", i}});
    }
  }
  num["pairs"] = pairs;
  num["observable"] = observable;
  num["min_relative_sigma"] = worst;
  num["unobservable"] = failures;
  res.status = observable == pairs ? CheckStatus::holds : CheckStatus::violated;
  if (observable != pairs) res.reason = "some local pair fails the PBH test";
  return res;
}

}  // namespace rescue::experiments::checks
