// Generalized wall boundary condition of Adami, Hu & Adams (2012), scene name `adami`.

#include "solver/Walls.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::sph {
namespace {

/// Generalized wall boundary condition (Adami, Hu & Adams 2012, J. Comput.
/// Phys. 231, 7057-7075; docs/sph.md "Walls (option)"): rows of wall
/// particles on the lattice outside each wall, fixed in the tank frame, as
/// deep as the kernel support, the corners filled by the lattice (as mDBC).
/// At every evaluation each wall particle w takes the pressure of the fluid
/// around it continued to its own position with the body force there,
///   p_w = (sum_f p_f W_wf + f(r_w) . sum_f rho_f (r_w - r_f) W_wf) / sum_f W_wf
/// (their eq. 27, with g - a_w of a moving wall: in the tank frame the walls
/// are at rest and f = gravity turned into the frame plus the fictitious
/// accelerations at r_w, FrameState::field), never below 0 so that a wall
/// never pulls, and the density of that pressure by the equation of state.
/// A wall particle with no fluid near carries rho0 and p = 0. The wall
/// particles enter the pair loop like ghosts (pressure and continuity for
/// the fluid, at rest in the tank frame; free slip: the paper's no-slip
/// velocity is not used, as the pair loop has no viscosity against walls)
/// and carry no state of their own.
class GeneralizedWallBoundary final : public LatticeWalls {
 public:
  GeneralizedWallBoundary(const WallContext& c, int layers) : LatticeWalls(c, layers) {}
  std::string name() const override { return "adami"; }
  void add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p, const ParticleArrays& boundary,
                   const FrameState& frame, const TaitEquation& eos, SourceParticles& src,
                   WallScratch& scratch, WallImages& images) const override;
};

void GeneralizedWallBoundary::add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p,
                                          const ParticleArrays&, const FrameState& frame, const TaitEquation& eos,
                                          SourceParticles& src, WallScratch& scratch, WallImages&) const {
  CellList& cells = scratch.cells;
  fluid_grid(geo_, support_, fluid, cells);
  add_lattice(src, [&](std::size_t i, Real& rho, Real& p) {
    const Vec2 r{y_[i], z_[i]};
    p = 0.0;
    if (kernel_->wall_pressure_at(fluid, fluid_p, cells, r, frame.field(r), p)) p = std::max(0.0, p);
    rho = eos.density(p);
  });
}

}  // namespace

Variant<WallParams> generalized_wall_boundary_variant() {
  return lattice_walls_variant("adami", [](SceneSection&) -> LatticeBuild {
    return [](const WallContext& c, int layers) -> std::unique_ptr<Walls> {
      return std::make_unique<GeneralizedWallBoundary>(c, layers);
    };
  });
}

}  // namespace slosh::sph
