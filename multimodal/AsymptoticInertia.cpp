#include "multimodal/AsymptoticInertia.hpp"

#include <stdexcept>

namespace slosh::multimodal {

AsymptoticInertia::AsymptoticInertia(const ModalCoefficients& c) : c_(c) {
  if (c.modes < 3) throw std::invalid_argument("AsymptoticInertia: the asymptotic system needs at least 3 modes");
}

void AsymptoticInertia::evaluate(const double* b, const double* v, Eigen::Ref<Eigen::MatrixXd> mass,
                                 Eigen::Ref<Eigen::VectorXd> force) const {
  const auto& d = c_.d;
  const auto& mu = c_.mu;
  mass.setZero();
  force.setZero();
  for (int n = 0; n < c_.modes; ++n) mass(n, n) = mu[n];
  // b1'' (1 + d1 b2 + d2 b1^2) + d3 b1 b2''  + d1 b1' b2' + d2 b1'^2 b1
  mass(0, 0) += mu[0] * (d[0] * b[1] + d[1] * b[0] * b[0]);
  mass(0, 1) = mu[0] * d[2] * b[0];
  force[0] = -mu[0] * (d[0] * v[0] * v[1] + d[1] * v[0] * v[0] * b[0]);
  // b2'' + d4 b1'' b1 + d5 b1'^2
  mass(1, 0) = mu[1] * d[3] * b[0];
  force[1] = -mu[1] * d[4] * v[0] * v[0];
  // b3'' + d6 b1'' b1^2 + d7 b1'' b2 + d10 b2'' b1 + d8 b1'^2 b1 + d9 b1' b2'
  mass(2, 0) = mu[2] * (d[5] * b[0] * b[0] + d[6] * b[1]);
  mass(2, 1) = mu[2] * d[9] * b[0];
  force[2] = -mu[2] * (d[7] * v[0] * v[0] * b[0] + d[8] * v[0] * v[1]);
}

}  // namespace slosh::multimodal
