#pragma once
// Density treatments (sph.md "Density diffusion"), chosen by name:
//   none                       -- the continuity equation alone;
//   MlsDensityReinit ("mls")   -- rho = sum_b m_b W^MLS_ab every N steps;
//   FourtakasDensityDiffusion ("delta") -- the delta-SPH term in the
//                                 continuity equation (pair loop, fluid pairs).

#include "solver/Types.hpp"

#include <memory>
#include <string>
#include <vector>

namespace slosh::sph {

class SphSystem;

class DensityTreatment {
 public:
  virtual ~DensityTreatment() = default;
  virtual std::string name() const = 0;
  /// delta of the diffusion term in the pair loop (0: none).
  virtual Real diffusion_delta() const { return 0.0; }
  /// Called after every completed step (step = number of steps done).
  virtual void after_step(SphSystem& /*s*/, long /*step*/) {}
};

class NoDensityTreatment final : public DensityTreatment {
 public:
  std::string name() const override { return "none"; }
};

/// Colagrossi & Landrini (2003) first-order MLS re-initialisation every
/// `interval` steps, with Shepard and plain-kernel fall-backs (ForceLoop.hpp).
class MlsDensityReinit final : public DensityTreatment {
 public:
  explicit MlsDensityReinit(int interval) : interval_(interval) {}
  std::string name() const override { return "mls"; }
  void after_step(SphSystem& s, long step) override;

 private:
  int interval_;
  std::vector<Real> rho_;
};

/// Fourtakas et al. (2019) density diffusion, delta h c_s sum_b (m_b/rho_b) 2 rho^T_ab
/// (r_ab . grad_a W_ab) / (r^2 + 0.01 h^2), with the hydrostatic part removed.
class FourtakasDensityDiffusion final : public DensityTreatment {
 public:
  explicit FourtakasDensityDiffusion(Real delta) : delta_(delta) {}
  std::string name() const override { return "delta"; }
  Real diffusion_delta() const override { return delta_; }

 private:
  Real delta_;
};

std::vector<std::string> density_names();
std::unique_ptr<DensityTreatment> make_density_treatment(const std::string& name, int mls_interval, Real delta);

}  // namespace slosh::sph
