#pragma once
// The constants of prop:convergence_PE_like exactly as the paper states them (eq.
// state_bounds and, in app_convergence_PE_like, eq. PD_aux), for the protocol gains
// alpha, gamma, N agents, a (mu, T)-PE connected network (eq. PE_cond):
//
//   eta        = -(1/(2T)) ln(1 - ((alpha/gamma) mu T) / (1 + (alpha/gamma)^2 N^2 T^2))
//   lambda_chi = eta exp(-2 eta T)
//   PD_aux     = [[1 - lx/lc,  -b], [-b,  beta (gamma - (alpha/gamma) N - lx)]] > 0,
//                b = (alpha/gamma)(beta + 1/lc) N/2   (lx = lambda_x, lc = lambda_chi)
//   kappa_x    = ||C|| sqrt(max(1/lc, beta) / min(gamma/(alpha N), beta)) ||C^-1||
//   kappa_u    = ||C|| max(1/lc, beta) / (lx min(gamma/(2 alpha N), beta/2))
//
// with C of eq. state_bounds. Math only: docs/checks.md says how the checks use them.
#include <limits>

namespace rescue::core {

// eta and lambda_chi of eq. state_bounds; both 0 when mu <= 0.
struct PeRate {
  double eta = 0, lambda_chi = 0;
};
PeRate pe_rate(double alpha, double gamma, int agents, double mu, double window);

// The spectral norms of C and C^-1 of eq. state_bounds. C acts on the span of Q' as
// the 2x2 block [[1/gamma, -1/gamma], [0, 1]] (each singular value N-1 times) and as the
// identity on the consensus direction of the velocities (singular value 1).
struct CNorms {
  double c = 1, c_inverse = 1;
};
CNorms c_norms(double gamma);

// The largest lambda_x that eq. PD_aux allows for this beta (PD for every lambda_x in
// (0, sup)); 0 when no lambda_x > 0 does.
double pd_aux_lambda_sup(double alpha, double gamma, int agents, double lambda_chi, double beta);

// Whether some beta > 0 and lambda_x in (0, lambda_chi) make PD_aux positive definite.
// Closed form: as lambda_x -> 0+ the best beta is 1/lambda_chi, and the condition is
// g > 0 and g > alpha^2 N^2 / (gamma^2 lambda_chi), g = gamma - alpha N / gamma.
bool pd_aux_feasible(double alpha, double gamma, int agents, double lambda_chi);

// The infimum of gamma for which PD_aux is feasible (lambda_chi recomputed with each
// gamma); +inf when none up to 1e12.
double gamma_min(double alpha, int agents, double mu, double window);

// Everything prop:convergence_PE_like needs, with (beta, lambda_x) chosen to make the
// bound kappa_x exp(-lambda_x t) smallest at t = `at` (the horizon of a run), lambda_x
// just inside its open interval. feasible = pd_aux_feasible; the pair and the kappas are
// meaningful only when it is.
struct ConvergenceConstants {
  double eta = 0, lambda_chi = 0, gamma_min = std::numeric_limits<double>::infinity();
  bool feasible = false;
  double beta = 0, lambda_x = 0, kappa_x = 0, kappa_u = 0;
  CNorms norms;
};
ConvergenceConstants convergence_constants(double alpha, double gamma, int agents, double mu,
                                           double window, double at);

// kappa_x and kappa_u of eq. state_bounds for a given pair.
double kappa_x_of(double alpha, double gamma, int agents, double lambda_chi, double beta);
double kappa_u_of(double alpha, double gamma, int agents, double lambda_chi, double beta,
                  double lambda_x);

}  // namespace rescue::core
