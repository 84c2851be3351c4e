#include "core/linalg.hpp"

#include <Eigen/SVD>

namespace rescue::core {

Eigen::VectorXd singular_values(const Eigen::MatrixXcd& m) {
  return Eigen::BDCSVD<Eigen::MatrixXcd>(m).singularValues();
}

Eigen::VectorXd jacobi_singular_values(const Eigen::MatrixXcd& m) {
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues();
}

}  // namespace rescue::core
