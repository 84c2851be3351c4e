#include <gtest/gtest.h>

#include <cmath>

#include "core/expm.hpp"
#include "core/signal.hpp"

using namespace rescue::core;

TEST(Expmv, MatchesDenseExpm) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(12, 12);
  Eigen::VectorXd b = Eigen::VectorXd::Random(12);
  Eigen::VectorXd dense = expm(a, 0.7) * b;
  Eigen::VectorXd sparse = expmv(a.sparseView(), 0.7, b);
  EXPECT_LT((dense - sparse).norm(), 1e-13 * dense.norm());
}
