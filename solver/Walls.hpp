#pragma once
// Solid-wall treatments of the closed rectangular tank (docs/sph.md "Walls
// (option)"), chosen by name from wall_registry(). Each
// treatment is one file (GhostWalls.cpp, DynamicBoundaryParticles.cpp,
// RepulsiveBoundaryParticles.cpp, ModifiedDynamicBoundary.cpp,
// GeneralizedWallBoundary.cpp) with its parameter struct, its reader and
// the treatment itself, and one line in the registry (Walls.cpp). A
// treatment is immutable once built: what evolves (the density of dynamic
// boundary particles) is part of the system's state (SphState), passed in.
// Called once per force evaluation or state update, never per pair.

#include "solver/CellList.hpp"
#include "solver/EquationOfState.hpp"
#include "solver/KernelQueries.hpp"
#include "solver/ParticleArrays.hpp"
#include "solver/SourceParticles.hpp"
#include "solver/TankFrame.hpp"
#include "solver/VariantRegistry.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace slosh::sph {

/// What a wall treatment is built from, besides its own parameters.
struct WallContext {
  TankGeometry geometry;
  Real h = 0.0;              ///< m, smoothing length
  Real support = 0.0;        ///< m, kernel support radius
  Real dx = 0.0;             ///< m, particle spacing
  Real sound_speed = 0.0;    ///< m/s
  Real rho0 = 1000.0;        ///< kg/m^3
  Real particle_mass = 0.0;  ///< kg/m, of a fluid particle
  const KernelQueries* kernel = nullptr;  ///< the scene's kernel (owned by the system, outlives the walls)
  Real search_radius = 0.0;  ///< m, the support plus the Verlet skin: how far from a wall images are chosen (WallImages)
  /// kg/m^3, the density at rest at a point of the wall lattice: hydrostatic
  /// below the liquid's initial region, rho0 elsewhere (docs/sph.md
  /// "Equilibrium start"); the initial density of wall particles that carry one.
  std::function<Real(Real y, Real z)> rest_density;
  /// OpenMP threads for a treatment's loops over its own particles (each
  /// particle's values by itself: the results do not depend on the count).
  int threads = 1;
};

/// The wall images (ghost mirrors) chosen at the last cell sort, part of the
/// system's state (SphEvaluation): between sorts a treatment whose sources
/// follow the fluid mirrors the same particles across the same walls in the
/// same order, so that the sources keep their numbering and the partner
/// lists stay valid (docs/sph.md "Performance and determinism"); at a sort
/// it chooses every particle within WallContext::search_radius of a wall.
/// Unused by treatments whose particles are fixed in the tank frame.
struct WallImages {
  bool choose = true;  ///< choose afresh (a cell sort), or mirror `chosen` again
  std::vector<std::uint32_t> chosen;  ///< the treatment's own record of its choice
};

/// Buffers a wall treatment may use within one add_sources() call (scratch of the system).
struct WallScratch {
  CellList cells;          ///< e.g. a neighbour grid of the fluid
  std::vector<Real> rho;   ///< e.g. the wall particles' densities
  std::vector<std::size_t> offsets;  ///< e.g. where each mirrored particle's images start
};

class Walls {
 public:
  virtual ~Walls() = default;
  virtual std::string name() const = 0;
  /// The wall's particles that carry their own density equation (dynamic
  /// boundary particles) in their initial state; empty for none.
  virtual ParticleArrays initial_boundary() const { return {}; }
  /// Appends the wall's particles (ghosts, boundary particles) to `src`,
  /// after the fluid. `fluid_p` is the fluid pressure by fluid index;
  /// `images` the choice of mirrored particles (where the sources follow the fluid).
  virtual void add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p,
                           const ParticleArrays& boundary, const FrameState& frame, const TaitEquation& eos,
                           SourceParticles& src, WallScratch& scratch, WallImages& images) const = 0;
  /// Forces that are not pair terms (repulsive walls): adds to rates.fy/fz.
  virtual void add_wall_forces(const ParticleArrays& /*fluid*/, ParticleRates& /*rates*/, int /*threads*/) const {}
  /// Enforces the wall's kinematic condition on the fluid after a state
  /// update (velocities only: the positions are keep_inside's).
  virtual void constrain(ParticleArrays& /*fluid*/) const {}
  /// Keeps the boundary particles' density in range after an update.
  virtual void constrain_boundary(ParticleArrays& /*boundary*/, const TaitEquation& /*eos*/) const {}
};

/// Parameters of one wall treatment (each derives its own), and its factory.
struct WallParams {
  virtual ~WallParams() = default;
  virtual std::string name() const = 0;
  virtual std::unique_ptr<Walls> make(const WallContext& c) const = 0;
  /// Rows of particles outside each wall (the neighbour grid's margin); 1 where there are none.
  virtual int layers(const WallContext& /*c*/) const { return 1; }
  /// Whether the walls are particles of the pair loop, so that the wall-force
  /// method of the pressure sensors applies.
  virtual bool has_pair_particles() const { return true; }
};

/// The wall treatments by scene name (`sph.walls`).
const VariantRegistry<WallParams>& wall_registry();

/// Impermeability, common to every wall treatment: a fluid particle that a
/// state update carried onto or past a wall is reflected back inside (its
/// distance past the wall becomes its distance inside) and loses its velocity
/// component into that wall; the tangential velocity is kept. The ghost
/// force vanishes as a particle reaches its own mirror (grad W -> 0 as r -> 0)
/// and the position update adds dt^2/2 a, so without this a particle can creep
/// through a ghost wall; dynamic and repulsive walls can be passed by a fast
/// particle in one step. A particle still outside after the reflection (more
/// than a tank's width past) is left for SphSystem::check_state to report.
/// Returns whether any position changed.
bool keep_inside(const TankGeometry& g, ParticleArrays& fluid, int threads);

/// The lattice of wall particles outside a closed rectangular tank: `layers`
/// rows at spacing dx along the bottom and the roof, columns along the sides,
/// and the corner blocks that the lattice fills between them (docs/sph.md,
/// "Solid walls"). Appended to ys, zs in a fixed order (the order is part of
/// the results: it fixes the summation order).
void wall_lattice(const TankGeometry& g, Real dx, int layers, std::vector<Real>& ys, std::vector<Real>& zs);

/// Walls of fixed particles on the lattice outside every wall (wall_lattice),
/// as many rows as cover the kernel support unless `boundary_layers` says
/// otherwise, whose density and pressure come from the fluid at every
/// evaluation, so that they carry no state of their own (mdbc, adami). What
/// the treatments share: the lattice and what they are built from.
class LatticeWalls : public Walls {
 protected:
  LatticeWalls(const WallContext& c, int layers)
      : geo_(c.geometry), support_(c.support), mass_(c.particle_mass), kernel_(c.kernel), threads_(c.threads) {
    wall_lattice(geo_, c.dx, layers, y_, z_);
  }
  /// Appends the wall particles to src at rest, each with the density and
  /// pressure that rho_p(i, rho, p) gives wall particle i, in parallel on
  /// threads_ (each particle's values by itself; the order is the lattice's).
  template <class RhoP>
  void add_lattice(SourceParticles& src, RhoP&& rho_p) const {
    const std::size_t base = src.size(), nw = y_.size();
    src.grow(base + nw);
    const long n = static_cast<long>(nw);
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (long i = 0; i < n; ++i) {
      Real rho = 0, p = 0;
      rho_p(static_cast<std::size_t>(i), rho, p);
      src.set(base + i, y_[i], z_[i], 0.0, 0.0, rho, p, mass_, SourceKind::Ghost, static_cast<std::uint32_t>(i));
    }
  }
  TankGeometry geo_;
  Real support_, mass_;
  const KernelQueries* kernel_;
  int threads_;
  std::vector<Real> y_, z_;  ///< the wall particles
};

/// Makes a LatticeWalls treatment with `layers` rows.
using LatticeBuild = std::function<std::unique_ptr<Walls>(const WallContext&, int layers)>;

/// The registry entry of a LatticeWalls treatment: scene name `name`, key
/// `boundary_layers` (1-8; default ceil(support / dx)); read(sph) reads the
/// treatment's own keys and returns what builds it.
Variant<WallParams> lattice_walls_variant(const std::string& name, std::function<LatticeBuild(SceneSection&)> read);

/// A neighbour grid of the fluid particles alone (cells of the kernel
/// support over the tank and one support around it): the wall treatments
/// that take their values from the fluid near each wall particle (mdbc, adami).
void fluid_grid(const TankGeometry& g, Real support, const ParticleArrays& fluid, CellList& cells);

}  // namespace slosh::sph
