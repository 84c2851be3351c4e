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
// with C of eq. state_bounds; and the residual bound of thm:detectability_local built on
// them (eq. res_threshold, eq. detectability_local_st2). Math only: docs/checks.md says
// how the checks and the detector's "theorem" threshold use them.
#include <Eigen/Core>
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

// ||Y(t)|| <= kappa_x e^{-lambda_x t} ||x(0)|| (eq. state_bounds with u_a = 0); Y holds
// the velocities, so this also bounds ||v(t)||.
struct StateBound {
  double kappa_x = 0, lambda_x = 0, x0 = 0;
  double at(double t) const;
};

// A valid pair for ||e^{F s}|| <= kappa e^{-lambda s}: kappa = cond(V) with F = V D V^-1,
// lambda = -max Re eig(F). kappa is +inf when the eigenvectors are singular (F defective)
// or the decomposition fails.
struct ExponentialBound {
  double kappa = 0, lambda = 0;
};
ExponentialBound modal_exponential_bound(const Eigen::MatrixXd& f);

// eps^{i,j}_sigma on [t_k, t_k+1) (eq. res_threshold; with sup_attack > 0, eq.
// detectability_local_st2):
//   eps(t) = start e^{-lambda_e (t - t_k)} + limit (1 - e^{-lambda_e (t - t_k)}),
//   start = kappa_e w_I,
//   limit = (kappa_r/lambda_e) ||x(0)|| e^{-lambda_x t_k} + ((1 + kappa_r)/lambda_e) sup ||u_a||,
//   kappa_r = alpha kappa_x kappa_e.
struct ResidualThreshold {
  double t_k = 0, start = 0, limit = 0, lambda_e = 1;
  double at(double t) const;
};
ResidualThreshold residual_threshold(double t_k, double w_I, const ExponentialBound& observer,
                                     double alpha, const StateBound& state, double sup_attack = 0);

}  // namespace rescue::core
