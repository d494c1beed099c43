#include "usvtrack/controllers/inertia_norm.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace usv {

double inverse_inertia_norm(const Mat3& inertia) {
  // 1 / sqrt(lambda_min(M^T M)): the smallest singular value of M
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(inertia.transpose() * inertia, Eigen::EigenvaluesOnly);
  return 1.0 / std::sqrt(eig.eigenvalues()[0]);
}

double InverseInertiaNorm::operator()(const Mat3& inertia) const {
  if (!(inertia == last_inertia_)) {  // NaN at first: never equal
    last_inertia_ = inertia;
    last_value_ = inverse_inertia_norm(inertia);
  }
  return last_value_;
}

}  // namespace usv
