#include "shipdynamics/TankModel.hpp"

#include <chrono>

namespace slosh {

void TankModel::initial_state(double* q, double* q_dot) const {
  for (int i = 0; i < dof(); ++i) q[i] = q_dot[i] = 0.0;
}

void TankModel::advance(const RollMotion& a, const RollMotion& b) {
  const auto start = std::chrono::steady_clock::now();
  do_advance(a, b);
  ++advance_calls_;
  advance_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace slosh
