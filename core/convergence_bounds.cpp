// prop:convergence_PE_like's constants (core/convergence_bounds.hpp).
#include "core/convergence_bounds.hpp"

#include "core/linalg.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>

namespace rescue::core {
namespace {

double gap(double alpha, double gamma, int agents) {
  return gamma - alpha * agents / gamma;
}

// g gamma^2 lambda_chi - alpha^2 N^2: positive exactly where PD_aux is feasible (g > 0).
double feasibility_margin(double alpha, double gamma, int agents, double mu, double window) {
  const double lc = pe_rate(alpha, gamma, agents, mu, window).lambda_chi;
  const double n = agents;
  return gap(alpha, gamma, agents) * gamma * gamma * lc - alpha * alpha * n * n;
}

}  // namespace

PeRate pe_rate(double alpha, double gamma, int agents, double mu, double window) {
  if (!(mu > 0) || !(window > 0)) return {};
  const double x = alpha / gamma, n = agents, t = window;
  const double a = x * mu * t / (1 + x * x * n * n * t * t);
  PeRate r;
  r.eta = -std::log1p(-a) / (2 * t);
  r.lambda_chi = r.eta * std::exp(-2 * r.eta * t);
  return r;
}

CNorms c_norms(double gamma) {
  Eigen::Matrix2d block;
  block << 1 / gamma, -1 / gamma, 0, 1;
  const Eigen::Vector2d s = Eigen::JacobiSVD<Eigen::Matrix2d>(block).singularValues();
  return {std::max(s[0], 1.0), std::max(1 / s[1], 1.0)};
}

double pd_aux_lambda_sup(double alpha, double gamma, int agents, double lambda_chi, double beta) {
  const double g = gap(alpha, gamma, agents), lc = lambda_chi;
  if (!(g > 0) || !(lc > 0) || !(beta > 0)) return 0;
  const double b = alpha / gamma * (beta + 1 / lc) * agents / 2;
  const double excess = g - b * b / beta;  // det at lambda_x = 0, divided by beta
  if (!(excess > 0)) return 0;
  // The smaller root of (1 - l/lc)(g - l) = b^2/beta, written without cancellation.
  const double d = lc - g;
  return 2 * lc * excess / ((lc + g) + std::sqrt(d * d + 4 * lc * b * b / beta));
}

bool pd_aux_feasible(double alpha, double gamma, int agents, double lambda_chi) {
  const double g = gap(alpha, gamma, agents), n = agents;
  return g > 0 && lambda_chi > 0 && g * gamma * gamma * lambda_chi > alpha * alpha * n * n;
}

double gamma_min(double alpha, int agents, double mu, double window) {
  if (!(mu > 0)) return std::numeric_limits<double>::infinity();
  const auto margin = [&](double g) { return feasibility_margin(alpha, g, agents, mu, window); };
  // g <= sqrt(alpha N) is never feasible; walk up a geometric grid to the first feasible
  // gamma, then solve the margin's sign change between it and the grid point before.
  double lo = std::sqrt(alpha * agents), hi = lo;
  const double step = 1.01;
  while (!(margin(hi) > 0)) {
    lo = hi;
    hi *= step;
    if (hi > 1e12) return std::numeric_limits<double>::infinity();
  }
  if (hi == lo) return lo;
  std::uintmax_t iterations = 200;
  const auto r = boost::math::tools::toms748_solve(
      margin, lo, hi, boost::math::tools::eps_tolerance<double>(50), iterations);
  return r.second;
}

double kappa_x_of(double alpha, double gamma, int agents, double lambda_chi, double beta) {
  const CNorms c = c_norms(gamma);
  const double num = std::max(1 / lambda_chi, beta);
  const double den = std::min(gamma / (alpha * agents), beta);
  return c.c * std::sqrt(num / den) * c.c_inverse;
}

double kappa_u_of(double alpha, double gamma, int agents, double lambda_chi, double beta,
                  double lambda_x) {
  const CNorms c = c_norms(gamma);
  return c.c * std::max(1 / lambda_chi, beta) /
         (lambda_x * std::min(gamma / (2 * alpha * agents), beta / 2));
}

ConvergenceConstants convergence_constants(double alpha, double gamma, int agents, double mu,
                                           double window, double at) {
  ConvergenceConstants k;
  const PeRate rate = pe_rate(alpha, gamma, agents, mu, window);
  k.eta = rate.eta;
  k.lambda_chi = rate.lambda_chi;
  k.gamma_min = gamma_min(alpha, agents, mu, window);
  k.norms = c_norms(gamma);
  k.feasible = pd_aux_feasible(alpha, gamma, agents, rate.lambda_chi);
  if (!k.feasible) return k;
  // The betas with a feasible lambda_x: beta g > q^2 (beta + c)^2, q = alpha N/(2 gamma),
  // c = 1/lambda_chi -- the open interval between the roots of that quadratic.
  const double g = gap(alpha, gamma, agents), q = alpha * agents / (2 * gamma),
               c = 1 / rate.lambda_chi;
  // The larger root directly, the smaller as c^2 / it (their product): no cancellation.
  const double mid = g - 2 * q * q * c;
  const double disc = std::sqrt(std::max(0.0, mid * mid - 4 * q * q * q * q * c * c));
  const double b_hi = (mid + disc) / (2 * q * q), b_lo = c * c / b_hi;
  const auto cost = [&](double log_beta) {
    const double beta = std::exp(log_beta);
    const double l = pd_aux_lambda_sup(alpha, gamma, agents, rate.lambda_chi, beta);
    if (!(l > 0)) return std::numeric_limits<double>::infinity();
    return std::log(kappa_x_of(alpha, gamma, agents, rate.lambda_chi, beta)) - l * at;
  };
  // A grid over log beta, then Brent's minimisation around its best point.
  const int points = 400;
  const double a = std::log(b_lo), b = std::log(b_hi), h = (b - a) / points;
  int best = 1;
  for (int s = 1; s < points; ++s)
    if (cost(a + s * h) < cost(a + best * h)) best = s;
  std::uintmax_t brent_iterations = 200;
  const auto m = boost::math::tools::brent_find_minima(cost, a + (best - 1) * h, a + (best + 1) * h,
                                                       40, brent_iterations);
  const double log_beta = m.second < cost(a + best * h) ? m.first : a + best * h;
  k.beta = std::exp(log_beta);
  k.lambda_x = pd_aux_lambda_sup(alpha, gamma, agents, rate.lambda_chi, k.beta) * (1 - 1e-9);
  k.kappa_x = kappa_x_of(alpha, gamma, agents, rate.lambda_chi, k.beta);
  k.kappa_u = kappa_u_of(alpha, gamma, agents, rate.lambda_chi, k.beta, k.lambda_x);
  return k;
}

double StateBound::at(double t) const {
  return kappa_x * std::exp(-lambda_x * t) * x0;
}

ExponentialBound modal_exponential_bound(const Eigen::MatrixXd& f) {
  const EigenDecomposition es = eigen_decomposition(f);
  if (!es.ok)
    return {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const Eigen::VectorXd s = jacobi_singular_values(es.vectors);
  const double cond =
      s[s.size() - 1] > 0 ? s[0] / s[s.size() - 1] : std::numeric_limits<double>::infinity();
  return {cond, -es.values.real().maxCoeff()};
}

double ResidualThreshold::at(double t) const {
  const double decay = std::exp(-lambda_e * (t - t_k));
  return start * decay + limit * (1 - decay);
}

ResidualThreshold residual_threshold(double t_k, double w_I, const ExponentialBound& observer,
                                     double alpha, const StateBound& state, double sup_attack) {
  const double kappa_r = alpha * state.kappa_x * observer.kappa;
  ResidualThreshold r;
  r.t_k = t_k;
  r.lambda_e = observer.lambda;
  r.start = observer.kappa * w_I;
  r.limit = kappa_r / observer.lambda * state.x0 * std::exp(-state.lambda_x * t_k) +
            (1 + kappa_r) / observer.lambda * sup_attack;
  return r;
}

}  // namespace rescue::core
