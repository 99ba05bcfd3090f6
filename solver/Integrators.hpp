#pragma once
// Time integrators of the particle state (sph.md "Time integration"), chosen
// by name. Each step() starts with the rates of the current state already
// evaluated and ends by evaluating the rates of the new state (the next
// step's start), so the number of evaluations per step is exact:
// predictor-corrector 2, symplectic 2, RK4 4.

#include "solver/Types.hpp"

#include <memory>
#include <string>
#include <vector>

namespace slosh::sph {

class SphSystem;

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  virtual int evaluations_per_step() const = 0;
  /// Advances the system's state from s.time() by dt.
  virtual void step(SphSystem& s, Real dt) = 0;
};

/// The state the integrators update: fluid position, velocity and density,
/// and the density of dynamic boundary particles. A flat copy for the stages.
struct StateCopy {
  std::vector<Real> y, z, vy, vz, rho, brho;
};

std::vector<std::string> integrator_names();
std::unique_ptr<Integrator> make_integrator(const std::string& name);

}  // namespace slosh::sph
