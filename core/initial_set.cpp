#include "core/initial_set.hpp"

#include <algorithm>
#include <cmath>

namespace rescue::core {

std::vector<int> shadow_coordinates(int agents, bool positions_only) {
  std::vector<int> out;
  for (int k = 0; k < (positions_only ? agents : 2 * agents); ++k) out.push_back(k);
  return out;
}

SetGeometry::SetGeometry(const InitialSet& set, int agents, int dimension)
    : set_(set),
      agents_(agents),
      dimension_(dimension),
      coordinates_(shadow_coordinates(agents, set.positions_only)) {}

double SetGeometry::half_width(int column, int axis) const {
  const int c = coordinates_[column];
  return c < agents_ ? set_.position_half_width[axis * agents_ + c]
                     : set_.velocity_half_width[axis * agents_ + c - agents_];
}

void SetGeometry::spread(const double* linear, std::vector<double>& rho) const {
  rho.assign(dimension_, 0.0);
  for (int a = 0; a < dimension_; ++a)
    for (int k = 0; k < columns(); ++k) rho[a] += std::abs(linear[k]) * half_width(k, a);
}

namespace {

double norm(const double* x, int n) {
  return Eigen::Map<const Eigen::VectorXd>(x, n).norm();
}

}  // namespace

// Ball: value = nominal + (delta^T linear), and {delta^T linear : ||delta||_F <= R} is the
// ball of radius R ||linear|| in R^d (Cauchy-Schwarz per axis), so the extremes of the
// norm are ||nominal|| +- R ||linear|| along nominal. Box: each axis moves independently
// within +- rho_a, so the norm's square is extreme axis by axis.
double SetGeometry::max(const double* nominal, const double* linear) const {
  if (set_.kind == InitialSet::Kind::ball)
    return norm(nominal, dimension_) + set_.radius * norm(linear, columns());
  std::vector<double> rho;
  spread(linear, rho);
  double s = 0;
  for (int a = 0; a < dimension_; ++a) s += std::pow(std::abs(nominal[a]) + rho[a], 2);
  return std::sqrt(s);
}

double SetGeometry::min(const double* nominal, const double* linear) const {
  if (set_.kind == InitialSet::Kind::ball)
    return std::max(0.0, norm(nominal, dimension_) - set_.radius * norm(linear, columns()));
  std::vector<double> rho;
  spread(linear, rho);
  double s = 0;
  for (int a = 0; a < dimension_; ++a)
    s += std::pow(std::max(0.0, std::abs(nominal[a]) - rho[a]), 2);
  return std::sqrt(s);
}

Extreme SetGeometry::argmax(const double* nominal, const double* linear) const {
  Extreme e{max(nominal, linear), Eigen::MatrixXd::Zero(columns(), dimension_)};
  const Eigen::Map<const Eigen::VectorXd> h(linear, columns()), n(nominal, dimension_);
  if (set_.kind == InitialSet::Kind::ball) {
    const double hn = h.norm(), nn = n.norm();
    if (hn == 0) return e;
    Eigen::VectorXd u = Eigen::VectorXd::Unit(dimension_, 0);
    if (nn > 0) u = n / nn;
    e.delta = (set_.radius / hn) * h * u.transpose();
    return e;
  }
  for (int a = 0; a < dimension_; ++a)
    for (int k = 0; k < columns(); ++k)
      e.delta(k, a) = (n[a] < 0 ? -1.0 : 1.0) * (h[k] < 0 ? -1.0 : 1.0) * half_width(k, a);
  return e;
}

Extreme SetGeometry::argmin(const double* nominal, const double* linear) const {
  Extreme e{min(nominal, linear), Eigen::MatrixXd::Zero(columns(), dimension_)};
  const Eigen::Map<const Eigen::VectorXd> h(linear, columns()), n(nominal, dimension_);
  if (set_.kind == InitialSet::Kind::ball) {
    const double hn = h.norm(), nn = n.norm();
    if (hn == 0 || nn == 0) return e;
    const double reach = std::min(set_.radius, nn / hn);  // how far towards 0 it can go
    e.delta = -(reach / hn) * h * (n / nn).transpose();
    return e;
  }
  std::vector<double> rho;
  spread(linear, rho);
  for (int a = 0; a < dimension_; ++a) {
    if (rho[a] == 0) continue;
    const double scale = std::min(1.0, std::abs(n[a]) / rho[a]);
    for (int k = 0; k < columns(); ++k)
      e.delta(k, a) = -(n[a] < 0 ? -1.0 : 1.0) * (h[k] < 0 ? -1.0 : 1.0) * scale * half_width(k, a);
  }
  return e;
}

}  // namespace rescue::core
