// Modified dynamic boundary conditions (mDBC), scene name `mdbc`.

#include "solver/Walls.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::sph {
namespace {

/// Modified dynamic boundary conditions (English, Dominguez, Vacondio,
/// Crespo, Stansby, Lind, Chiapponi & Gomez-Gesteira 2021, Comp. Part. Mech.
/// 9; docs/sph.md "Walls (option)"): rows of wall particles on the lattice
/// outside each wall, fixed in the tank frame, at least as deep as the
/// kernel support, the corners filled by the same lattice. At every
/// evaluation each wall particle w takes its density from a ghost node g
/// mirrored into the fluid across its wall (through the corner point for a
/// corner particle): a linear MLS fit of the fluid density around g gives
/// rho_g and its gradient, and rho_w = rho_g + (r_w - r_g) . grad rho_g
/// (Shepard rho_g where the fit is ill-conditioned), never below rho0, so a
/// wall never pulls the fluid. With `mdbc_gradient: hydrostatic` the
/// gradient is not the fit's but the hydrostatic one of the tank frame's
/// body force f at the wall point, grad p = rho f, so grad rho = rho0 f / c_s^2
/// (the linearised equation of state, as in delta-SPH's hydrostatic part):
/// the fitted gradient's noise, carried 2 d beyond the ghost node, makes the
/// still liquid ring (docs/sph.md "Walls (option)").
/// Wall particles enter the pair loop like ghost
/// particles (pressure and continuity for the fluid, velocity zero: the
/// walls are at rest in the tank frame; free slip, no viscosity) and carry no
/// state of their own.
class ModifiedDynamicBoundary final : public LatticeWalls {
 public:
  ModifiedDynamicBoundary(const WallContext& c, int layers, bool hydrostatic_gradient);
  std::string name() const override { return "mdbc"; }
  void add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p, const ParticleArrays& boundary,
                   const FrameState& frame, const TaitEquation& eos, SourceParticles& src,
                   WallScratch& scratch, WallImages& images) const override;

 private:
  std::vector<Real> gy_, gz_;  // the wall particles' ghost nodes
  bool hydrostatic_;           // the gradient from the body force, not the fit
};

ModifiedDynamicBoundary::ModifiedDynamicBoundary(const WallContext& c, int layers, bool hydrostatic_gradient)
    : LatticeWalls(c, layers), hydrostatic_(hydrostatic_gradient) {
  const TankGeometry& g = geo_;
  // Ghost nodes: each coordinate outside the tank mirrored across its wall
  // (both for a corner particle: a mirror through the corner point).
  for (std::size_t i = 0; i < y_.size(); ++i) {
    Real y = y_[i], z = z_[i];
    if (y < g.y_left) y = 2.0 * g.y_left - y;
    if (y > g.y_right) y = 2.0 * g.y_right - y;
    if (z < g.z_bottom) z = 2.0 * g.z_bottom - z;
    if (z > g.z_roof) z = 2.0 * g.z_roof - z;
    gy_.push_back(y), gz_.push_back(z);
  }
}

void ModifiedDynamicBoundary::add_sources(const ParticleArrays& fluid, const std::vector<Real>&, const ParticleArrays&,
                                          const FrameState& frame, const TaitEquation& eos, SourceParticles& src,
                                          WallScratch& scratch, WallImages&) const {
  // A neighbour grid of the fluid alone, for the fits at the ghost nodes.
  CellList& cells = scratch.cells;
  fluid_grid(geo_, support_, fluid, cells);
  const Real rho0 = eos.rho0();
  const Real k = rho0 / (eos.sound_speed() * eos.sound_speed());
  add_lattice(src, [&](std::size_t i, Real& rho, Real& p) {
    rho = rho0;
    Real rho_g = 0;
    Vec2 grad;
    if (kernel_->density_fit_at(fluid, cells, {gy_[i], gz_[i]}, rho_g, grad) > 0) {
      if (hydrostatic_) grad = k * frame.field({0.5 * (y_[i] + gy_[i]), 0.5 * (z_[i] + gz_[i])});
      rho = std::max(rho0, rho_g + grad.y * (y_[i] - gy_[i]) + grad.z * (z_[i] - gz_[i]));
    }
    p = eos.pressure(rho);
  });
}

}  // namespace

Variant<WallParams> modified_dynamic_boundary_variant() {
  return lattice_walls_variant("mdbc", [](SceneSection& sph) -> LatticeBuild {
    const bool hydrostatic = sph.choice("mdbc_gradient", {"fitted", "hydrostatic"}, "fitted") == "hydrostatic";
    return [hydrostatic](const WallContext& c, int layers) -> std::unique_ptr<Walls> {
      return std::make_unique<ModifiedDynamicBoundary>(c, layers, hydrostatic);
    };
  });
}

}  // namespace slosh::sph
