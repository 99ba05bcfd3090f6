// Dynamic boundary particles, scene name `dynamic`.

#include "solver/Walls.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::sph {
namespace {

/// Dynamic boundary particles (Crespo et al. 2007; DualSPHysics' default):
/// `layers` rows of particles on the lattice outside each wall, fixed in the
/// tank frame, that obey the continuity equation and the equation of state
/// (their density is kept >= rho0, as in the peer code) and repel the fluid
/// through the pressure term. Their densities are part of the system's
/// state (the boundary arrays), integrated by its integrator.
class DynamicBoundaryParticles final : public Walls {
 public:
  DynamicBoundaryParticles(TankGeometry g, Real dx, int layers, Real mass, std::function<Real(Real, Real)> rest)
      : geo_(g), dx_(dx), layers_(layers), mass_(mass), rest_density_(std::move(rest)) {}
  std::string name() const override { return "dynamic"; }
  ParticleArrays initial_boundary() const override;
  void add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p, const ParticleArrays& boundary,
                   const FrameState& frame, const TaitEquation& eos, SourceParticles& src,
                   WallScratch& scratch, WallImages& images) const override;
  void constrain_boundary(ParticleArrays& boundary, const TaitEquation& eos) const override;

 private:
  TankGeometry geo_;
  Real dx_;
  int layers_;
  Real mass_;
  std::function<Real(Real, Real)> rest_density_;  // the hydrostatic start (WallContext::rest_density)
};

/// Key `boundary_layers` (default 1).
struct DynamicBoundaryParams final : WallParams {
  int rows = 1;
  std::string name() const override { return "dynamic"; }
  int layers(const WallContext&) const override { return rows; }
  std::unique_ptr<Walls> make(const WallContext& c) const override {
    return std::make_unique<DynamicBoundaryParticles>(c.geometry, c.dx, rows, c.particle_mass, c.rest_density);
  }
};

ParticleArrays DynamicBoundaryParticles::initial_boundary() const {
  const TankGeometry& g = geo_;
  const Real dx = dx_;
  const int layers = layers_;
  ParticleArrays particles;
  particles.mass = mass_;
  std::vector<Real> ys, zs;
  wall_lattice(g, dx, layers, ys, zs);
  particles.resize(ys.size());
  for (std::size_t i = 0; i < ys.size(); ++i) {
    particles.y[i] = ys[i];
    particles.z[i] = zs[i];
    particles.vy[i] = particles.vz[i] = 0.0;
    particles.rho[i] = rest_density_(ys[i], zs[i]);  // hydrostatic under the liquid, so the walls start in equilibrium
  }
  return particles;
}

void DynamicBoundaryParticles::add_sources(const ParticleArrays&, const std::vector<Real>&, const ParticleArrays& b,
                                           const FrameState&, const TaitEquation& eos, SourceParticles& src,
                                           WallScratch&, WallImages&) const {
  for (std::size_t i = 0; i < b.size(); ++i)
    src.push(b.y[i], b.z[i], 0.0, 0.0, b.rho[i], eos.pressure(b.rho[i]), b.mass, SourceKind::Boundary,
             static_cast<std::uint32_t>(i));
}

// The peer code keeps boundary densities at or above rho0 so that walls never attract the fluid.
void DynamicBoundaryParticles::constrain_boundary(ParticleArrays& b, const TaitEquation& eos) const {
  for (Real& r : b.rho)
    if (r < eos.rho0()) r = eos.rho0();
}

}  // namespace

Variant<WallParams> dynamic_boundary_particles_variant() {
  return {"dynamic", [](SceneSection& sph) -> std::shared_ptr<const WallParams> {
            auto p = std::make_shared<DynamicBoundaryParams>();
            p->rows = sph.integer("boundary_layers", 1, Range::between(1, 8));
            return p;
          }};
}

}  // namespace slosh::sph
