#pragma once
// Attack input signals and the finite exosystems that generate them.
//
// Between two events every input is the output of a linear exosystem
// w' = S w, u = c w, so plant plus inputs is one LTI system advanced exactly.
#include <Eigen/Dense>
#include <cstdint>
#include <variant>
#include <vector>

namespace rescue::core {

// w' = S w, u(s) = output * w(s), w(0) = initial.
struct Exosystem {
  Eigen::MatrixXd S;
  Eigen::RowVectorXd output;
  Eigen::VectorXd initial;
  int dim() const { return static_cast<int>(initial.size()); }
};

struct Signal;
struct Polynomial {  // c0 + c1 s + c2 s^2 + ...
  std::vector<double> coefficients;
};
struct Sinusoid {  // amplitude * sin(2 pi frequency s + phase)
  double amplitude = 0, frequency = 0, phase = 0;
};
struct Exponential {  // amplitude * exp(rate s)
  double amplitude = 0, rate = 0;
};
struct Sum {
  std::vector<Signal> terms;
};
struct Product {
  std::vector<Signal> factors;
};
struct Samples {  // piecewise linear through (times[k], values[k]); constant outside
  std::vector<double> times, values;
};

struct Signal {
  std::variant<Polynomial, Sinusoid, Exponential, Sum, Product, Samples> kind;
};

// u(s) by its defining formula (independent of the exosystem; used for checks).
double evaluate(const Signal& signal, double s);

// An upper bound of |u(s)| over s in [0, duration], from each kind's formula: the sum of
// |c_k| duration^k, |amplitude|, |amplitude| e^{max(rate, 0) duration}, sums and
// products of their parts' bounds, the largest |value| of samples.
double magnitude_bound(const Signal& signal, double duration);

// The exosystem whose output at sigma >= 0 is u(s0 + sigma), valid up to the
// next breakpoint of the signal after s0 (a Samples segment end).
Exosystem exosystem_at(const Signal& signal, double s0);

// The state dimension of exosystem_at(signal, s0), computed without building it;
// saturates at cap + 1 (a product of many factors must neither overflow nor allocate).
std::int64_t exosystem_dim(const Signal& signal, std::int64_t cap);

// Instants s > 0 where the signal's exosystem must be rebuilt (sample times).
std::vector<double> breakpoints(const Signal& signal);

// Block-diagonal stack of exosystems whose output is the sum of outputs, each scaled.
Exosystem weighted_sum(const std::vector<std::pair<double, Exosystem>>& terms);

}  // namespace rescue::core
