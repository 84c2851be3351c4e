// thm:detectability_local as an ORACLE check (experiments/checks/checks.hpp).
//
// Not the paper's eq. res_threshold: this is a bound derived here for the attack-free
// run. For detector i with local node set I_i (n nodes),
// the local truth x_I = [p~_I; v_I] obeys x_I' = A^I x_I + [0; -alpha M p~], where M
// holds the rows, for the nodes of I_i, of the plant's Laplacian less the model's
// (links a 2-hop node has outside the model). The observer error e = x_I - xhat obeys
//     e' = F e + [0; -alpha M p~],   F = A^I - H C  (the observer matrix),
// and r^{i,j} = C e picks one entry of e, so |r^{i,j}(t)| <= ||e(t)||. With
//   kappa_e = cond(V), F = V D V^-1 (Eigen::EigenSolver, complex V):
//             ||exp(F s)|| <= kappa_e exp(-lambda_e s), lambda_e = -spectral abscissa of F;
//   c(t)    = alpha sigma_max(M) (M 1 = 0, so ||M p~|| <= sigma_max ||chi||);
//   ||chi(t)|| <= kappa_x exp(-lambda_x t) ||chi(0)||: kappa_x = beta (--beta; default the
//             smallest value fitting the run's samples of ||chi||), lambda_x (--lambda-x;
//             default lambda_chi of prop:convergence_PE_like);
//   w_I     = ||[p~_I; v_I]|| at the observer's last reset (>= ||e|| then: the reset
//             copies every position and the own velocity, so e = [0; v_others]); with
//             tight_reset (--tight-reset) w_I = ||v_others|| = ||e(t_reset)|| exactly;
// the bound since the last change t_m of the observer's model is
//   bound(t) = kappa_e [ exp(-lambda_e (t - t_m)) E_m
//                        + kappa_x ||chi(0)|| int_{t_m}^t exp(-lambda_e (t - s)) c(s) exp(-lambda_x
//                        s) ds ]
// with E_m = w_I at a reset, and E_m = bound(t_m) from the previous model when only the
// links changed (the state is kept); c is piecewise constant (it changes with the
// network), so the integral is exact. holds iff every tested |r| <= bound (1 + 1e-9)
// + 1e-12 w_full (w_full = ||[p~_I; v_I]|| at the last reset: round-off of the
// simulated residual scales with the state); worst_ratio = max |r| / that. not_applicable: no
// observers (detector none or dp_msr), measurement noise, no PE connectivity (mu = 0), or an
// observer matrix that is not Hurwitz.
#include <algorithm>
#include <cmath>

#include "experiments/checks/parts.hpp"

namespace rescue::experiments::checks {
namespace {

// int_0^tau exp(-a (tau - u)) exp(-b u) du, stable for a close to b.
double psi(double a, double b, double tau) {
  const double d = a - b;
  if (std::abs(d * tau) < 1e-12) return tau * std::exp(-b * tau);
  return std::exp(-b * tau) * (-std::expm1(-d * tau)) / d;
}

struct Bound {
  double t_m = 0, e_m = 0, kappa = 1, lambda_e = 0;  // since the last model change
  double roundoff = 0;  // ||[p~_I; v_I]|| at the last reset: the size of round-off
  double t_g = 0, g = 0,
         c = 0;  // g = int_{t_m}^{t_g} exp(-lambda_e (t_g - s)) c(s) exp(-lambda_x s) ds
  bool started = false;

  double forcing(double t, double lambda_x) const {
    return std::exp(-lambda_e * (t - t_g)) * g +
           c * std::exp(-lambda_x * t_g) * psi(lambda_e, lambda_x, t - t_g);
  }
  double at(double t, double lambda_x, double scale) const {
    return kappa * (std::exp(-lambda_e * (t - t_m)) * e_m + scale * forcing(t, lambda_x));
  }
  void apply(const ObserverChange& ch, double lambda_x, double scale, bool tight) {
    using K = ObserverChange::Kind;
    if (ch.kind == K::coupling) {
      g = forcing(ch.t, lambda_x);
      t_g = ch.t;
      c = ch.coupling;
      return;
    }
    if (ch.kind == K::reset || !started) roundoff = ch.w;
    e_m = ch.kind == K::reset || !started ? (tight ? ch.w_error : ch.w) : at(ch.t, lambda_x, scale);
    t_m = t_g = ch.t;
    g = 0;
    c = ch.coupling;
    kappa = ch.kappa;
    lambda_e = ch.lambda_e;
    started = true;
  }
};

}  // namespace

CheckResult detectability_local(const Input& in, const AttackFreeRun& run,
                                const std::optional<double>& beta_opt, double lambda_x,
                                bool tight_reset) {
  CheckResult res;
  res.label = "thm:detectability_local";
  auto& num = res.numbers;
  num["oracle"] = true;
  if (!run.observers) {
    res.reason = "the detector runs no observers (kind none or dp_msr)";
    return res;
  }
  if (in.scenario.detector.noise_std > 0) {
    res.reason = "measurement noise: the bound is for noise-free residuals";
    return res;
  }
  if (!(run.mu > 1e-12)) {
    res.reason = "the attack-free signal is not (mu, T)-PE connected (mu = 0)";
    return res;
  }
  double min_lambda_e = INFINITY, max_kappa = 0;
  for (const auto& [i, list] : run.changes)
    for (const auto& ch : list) {
      min_lambda_e = std::min(min_lambda_e, ch.lambda_e);
      max_kappa = std::max(max_kappa, ch.kappa);
    }
  num["min_lambda_e"] = min_lambda_e;
  num["max_kappa_e"] = max_kappa;
  if (!(min_lambda_e > 0) || !std::isfinite(max_kappa)) {
    res.reason = "an observer matrix A^I - H C is not Hurwitz (or not diagonalizable)";
    return res;
  }
  const double x0 = run.chi.empty() ? 0 : run.chi.front().second;
  double beta = 1;
  for (const auto& [t, x] : run.chi)
    if (x0 > 0) beta = std::max(beta, x * std::exp(lambda_x * t) / x0);
  const bool fitted = !beta_opt;
  if (beta_opt) beta = *beta_opt;
  num["lambda_x"] = lambda_x;
  num["kappa_x"] = beta;
  num["kappa_x_fitted"] = fitted;
  num["chi0"] = x0;
  num["w_I"] = tight_reset ? "error" : "state";
  // Replay each detector's changes alongside its residuals (both in time order).
  std::map<int, Bound> bounds;
  std::map<int, std::size_t> next;
  const double scale = beta * x0;
  double worst = 0;
  ResidualSample at_worst;
  long long over = 0;
  for (const auto& s : run.residuals) {
    auto& b = bounds[s.detector];
    const auto& list = run.changes.at(s.detector);
    auto& k = next[s.detector];
    while (k < list.size() && list[k].t <= s.t) b.apply(list[k++], lambda_x, scale, tight_reset);
    const double bound = b.at(s.t, lambda_x, scale);
    const double allowed = bound * (1 + 1e-9) + 1e-12 * b.roundoff;  // round-off slack
    const double ratio = allowed > 0 ? s.r / allowed : (s.r > 0 ? INFINITY : 0.0);
    if (ratio > worst) worst = ratio, at_worst = s;
    over += s.r > allowed;
  }
  num["residuals_tested"] = run.residuals.size();
  num["above_bound"] = over;
  num["worst_ratio"] = worst;
  num["worst_at"] = {{"t", at_worst.t},
                     {"detector", at_worst.detector},
                     {"neighbour", at_worst.neighbour},
                     {"residual", at_worst.r}};
  if (run.residuals.empty()) {
    res.reason = "no residual was tested";
    return res;
  }
  res.status = over == 0 ? CheckStatus::holds : CheckStatus::violated;
  if (over) res.reason = "a residual exceeds the oracle bound";
  return res;
}

}  // namespace rescue::experiments::checks
