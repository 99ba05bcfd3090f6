#pragma once
// Particle shifting (docs/sph.md "Particle shifting"), chosen by name from
// shifting_registry() (`sph.shifting`):
//   none -- the particles move with the flow alone;
//   lind -- the Fickian shifting of Lind, Xu, Stansby & Rogers (2012, J.
//           Comput. Phys. 231, 1499-1523): each bulk fluid particle is moved
//           down the gradient of the particle concentration C = sum_b V_b W_ab,
//             delta r_a = -D_a grad C_a,  D_a = A h |v_a| dt
//           (the diffusion coefficient of Skillen, Lind, Stansby & Rogers
//           2013, Comput. Methods Appl. Mech. Engrg. 265, so that the shift
//           per unit time does not depend on the time step; A = 2 as in
//           DualSPHysics), with the free surface detected by the divergence
//           of position, div r_a = -sum_b V_b r_ab . grad_a W_ab < 1.5
//           (2-D; Lind et al. 2012, Marrone et al. 2010): no shift at the
//           surface, and only the tangential part (I - n n) delta r within
//           the kernel support of a surface particle, n the surface normal
//           there. The velocity and the density are carried to the new
//           position by a first-order Taylor update, psi += delta r . grad psi.
// Applied once per step, before the step's last evaluation (SphSystem::step),
// from the sources of the evaluation before it, so that the next step starts
// from rates of the shifted state at no extra evaluation. Wall particles are
// never moved (they are not fluid particles); they count in C and div r, so a
// particle against a wall is not taken for a surface particle.

#include "solver/CellList.hpp"
#include "solver/ParticleArrays.hpp"
#include "solver/SourceParticles.hpp"
#include "solver/VariantRegistry.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace slosh::sph {

/// Buffers of one shift (scratch of the system), by sorted source index.
struct ShiftingScratch {
  std::vector<Real> gy, gz;          ///< 1/m, grad C
  std::vector<Real> divr;            ///< -, divergence of position
  std::vector<Real> rho_y, rho_z;    ///< kg/m^4, grad rho (fluid partners)
  std::vector<Real> vy_y, vy_z, vz_y, vz_z;  ///< 1/s, grad v (fluid partners)
  std::vector<std::uint8_t> surface; ///< 1: a free-surface fluid particle
};

/// What one shift did (for tests and diagnostics).
struct ShiftCounts {
  long bulk = 0;          ///< particles shifted freely
  long near_surface = 0;  ///< particles shifted tangentially only
  long surface = 0;       ///< free-surface particles, not shifted
};

class ParticleShifting {
 public:
  virtual ~ParticleShifting() = default;
  virtual std::string name() const = 0;
  /// Shifts the fluid particles (by fluid index) with the gradients of the
  /// cell-sorted sources `sorted` (fluid and wall particles of the last
  /// evaluation, the fluid at about the current positions) over a step dt.
  /// Returns whether any position changed.
  virtual bool shift(const SourceParticles& sorted, const CellList& cells, Real dt, int threads,
                     ParticleArrays& fluid, ShiftingScratch& scratch, ShiftCounts* counts = nullptr) const = 0;
};

/// Parameters of one shifting variant (each derives its own), and its factory.
struct ShiftingParams {
  virtual ~ShiftingParams() = default;
  virtual std::string name() const = 0;
  /// The variant for the scene's kernel (KernelTypes name) and smoothing length h (m).
  virtual std::unique_ptr<ParticleShifting> make(const std::string& kernel, Real h) const = 0;
};

/// The shifting variants by scene name (`sph.shifting`).
const VariantRegistry<ShiftingParams>& shifting_registry();

}  // namespace slosh::sph
