#include "multimodal/ModalDamping.hpp"

namespace slosh::multimodal {

ModalDamping ModalDamping::none(int modes) { return ModalDamping(std::vector<double>(modes, 0.0)); }

ModalDamping ModalDamping::from_viscosity(const ModalCoefficients& c, double nu, double length) {
  std::vector<double> xi(c.modes);
  for (int n = 1; n <= c.modes; ++n) xi[n - 1] = c.viscous_damping_ratio(n, nu, length);
  return ModalDamping(std::move(xi));
}

ModalDamping ModalDamping::from_ratios(std::vector<double> ratios) { return ModalDamping(std::move(ratios)); }

}  // namespace slosh::multimodal
