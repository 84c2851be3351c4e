#pragma once
// Helpers shared by the test suites: independent closed-form truths, scenario
// construction from inline JSON, running the CLI.
#include <Eigen/Dense>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/linalg.hpp"

namespace rescue::test_support {

inline std::string source_dir() {
  return RESCUE_SOURCE_DIR;
}
inline std::string paper(const std::string& name) {
  return source_dir() + "/experiments/paper/" + name;
}

// x'' + gamma x' + a x = 0 from (x0, v0), as (x(t), x'(t)), by the roots of s^2 + gamma s + a.
inline std::pair<double, double> damped_mode(double a, double gamma, double x0, double v0,
                                             double t) {
  using C = std::complex<double>;
  const C disc = std::sqrt(C(gamma * gamma - 4 * a, 0));
  const C r1 = (-gamma + disc) / 2.0, r2 = (-gamma - disc) / 2.0;
  if (std::abs(r1 - r2) < 1e-7) {  // repeated root r: x = (x0 + (v0 - r x0) t) e^{rt}
    const double r = -gamma / 2, e = std::exp(r * t), c = v0 - r * x0;
    return {(x0 + c * t) * e, (c + r * (x0 + c * t)) * e};
  }
  const C c1 = (v0 - r2 * x0) / (r1 - r2), c2 = (r1 * x0 - v0) / (r1 - r2);
  const C x = c1 * std::exp(r1 * t) + c2 * std::exp(r2 * t);
  const C v = c1 * r1 * std::exp(r1 * t) + c2 * r2 * std::exp(r2 * t);
  return {x.real(), v.real()};
}

// Consensus p'' = -alpha L p - gamma p' on a fixed graph, by the eigenvectors of L
// (an independent truth: no matrix exponential involved).
inline void modal_step(const Eigen::MatrixXd& laplacian, double alpha, double gamma, double t,
                       Eigen::VectorXd& p, Eigen::VectorXd& v) {
  const rescue::core::SymmetricEigen es = rescue::core::symmetric_eigen(laplacian, true);
  const Eigen::MatrixXd& u = es.vectors;
  Eigen::VectorXd q = u.transpose() * p, w = u.transpose() * v;
  for (int k = 0; k < q.size(); ++k) {
    auto [x, xv] = damped_mode(alpha * std::max(0.0, es.values[k]), gamma, q[k], w[k], t);
    q[k] = x;
    w[k] = xv;
  }
  p = u * q;
  v = u * w;
}

inline Eigen::MatrixXd laplacian(int n, const std::vector<std::pair<int, int>>& edges) {
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (auto [i, j] : edges) {
    l(i, i) += 1;
    l(j, j) += 1;
    l(i, j) -= 1;
    l(j, i) -= 1;
  }
  return l;
}

struct Command {
  int status;
  std::string out, err;
};

// Runs the rescue binary with `args` (a shell-quoted string), under `launcher` if given
// (such as "mpirun -np 2").
inline Command run_rescue(const std::string& args, const std::string& launcher = "") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("rescue_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  static int counter = 0;
  const std::string base = (dir / std::to_string(counter++)).string();
  const std::string cmd =
      launcher + " " + RESCUE_BINARY + " " + args + " >" + base + ".out 2>" + base + ".err";
  const int rc = std::system(cmd.c_str());
  auto slurp = [](const std::string& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  Command c{WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc), slurp(base + ".out"),
            slurp(base + ".err")};
  std::filesystem::remove(base + ".out");
  std::filesystem::remove(base + ".err");
  return c;
}

inline nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// A unique scratch directory per test.
inline std::filesystem::path scratch(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() /
           ("rescue_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace rescue::test_support
