// The registry of pair loops: kernel and viscosity chosen by name, each
// combination a separate instantiation of ForceLoop.

#include "solver/ForceLoop.hpp"
#include "solver/Kernels.hpp"
#include "solver/Viscosity.hpp"

#include <functional>
#include <stdexcept>
#include <utility>

namespace slosh::sph {
namespace {

template <class K>
std::unique_ptr<ForceModel> with_viscosity(const std::string& viscosity, Real h, Real param, Real c) {
  if (viscosity == MonaghanViscosity::name)
    return std::make_unique<ForceLoop<K, MonaghanViscosity>>(K(h), MonaghanViscosity(param, c, h));
  if (viscosity == ClearyViscosity::name)
    return std::make_unique<ForceLoop<K, ClearyViscosity>>(K(h), ClearyViscosity(param));
  throw std::invalid_argument("unknown SPH viscosity '" + viscosity + "'");
}

}  // namespace

std::vector<std::string> kernel_names() {
  return {CubicSplineKernel::name, GaussianKernel::name, WendlandC2Kernel::name};
}
std::vector<std::string> viscosity_names() { return {MonaghanViscosity::name, ClearyViscosity::name}; }

std::unique_ptr<ForceModel> make_force_model(const std::string& kernel, const std::string& viscosity,
                                             Real h, Real param, Real c) {
  if (kernel == CubicSplineKernel::name) return with_viscosity<CubicSplineKernel>(viscosity, h, param, c);
  if (kernel == GaussianKernel::name) return with_viscosity<GaussianKernel>(viscosity, h, param, c);
  if (kernel == WendlandC2Kernel::name) return with_viscosity<WendlandC2Kernel>(viscosity, h, param, c);
  throw std::invalid_argument("unknown SPH kernel '" + kernel + "'");
}

}  // namespace slosh::sph
