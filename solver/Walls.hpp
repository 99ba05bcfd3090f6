#pragma once
// Solid-wall treatments of the closed rectangular tank (sph.md "Solid walls"),
// chosen by name (make_walls). Called once per force evaluation or state
// update, never per pair.

#include "solver/EquationOfState.hpp"
#include "solver/ParticleArrays.hpp"
#include "solver/SourceParticles.hpp"
#include "solver/TankFrame.hpp"

#include <memory>
#include <string>
#include <vector>

namespace slosh::sph {

class Walls {
 public:
  virtual ~Walls() = default;
  virtual std::string name() const = 0;
  /// Appends the wall's particles (ghosts, boundary particles) to `src`,
  /// after the fluid. `fluid_p` is the fluid pressure by fluid index.
  virtual void add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p,
                           const FrameState& frame, const TaitEquation& eos, SourceParticles& src) const = 0;
  /// Forces that are not pair terms (repulsive walls): adds to rates.fy/fz.
  virtual void add_wall_forces(const ParticleArrays& /*fluid*/, ParticleRates& /*rates*/, int /*threads*/) const {}
  /// Enforces the wall's kinematic condition on the fluid after a state update.
  virtual void constrain(ParticleArrays& /*fluid*/) const {}
  /// Particles with their own density equation (dynamic boundary particles), or nullptr.
  virtual ParticleArrays* boundary() { return nullptr; }
  const ParticleArrays* boundary() const { return const_cast<Walls*>(this)->boundary(); }
  /// Keeps the boundary particles' density in range after an update.
  virtual void constrain_boundary(const TaitEquation& /*eos*/) {}
};

/// Mirror (ghost) particles with corner images (Randles & Libersky style, as
/// in the reference study). A ghost mirrors a fluid particle within the
/// kernel support of a wall: same tangential velocity, reversed normal velocity
/// (the walls are at rest in the tank frame), pressure continued
/// hydrostatically P' = P + rho0 g_eff . (r' - r) with g_eff the body-force
/// field at the wall point, density from the equation of state. Fluid within
/// 0.25 dx of a wall loses its normal velocity towards the wall.
class GhostWalls final : public Walls {
 public:
  GhostWalls(TankGeometry g, Real support, Real dx) : geo_(g), support_(support), dx_(dx) {}
  std::string name() const override { return "ghost"; }
  void add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p, const FrameState& frame,
                   const TaitEquation& eos, SourceParticles& src) const override;
  void constrain(ParticleArrays& fluid) const override;

 private:
  TankGeometry geo_;
  Real support_, dx_;
};

/// Dynamic boundary particles (Crespo et al. 2007; DualSPHysics' default):
/// `layers` rows of particles on the lattice outside each wall, fixed in the
/// tank frame, that obey the continuity equation and the equation of state
/// (their density is kept >= rho0, as in the peer code) and repel the fluid
/// through the pressure term.
class DynamicBoundaryParticles final : public Walls {
 public:
  DynamicBoundaryParticles(TankGeometry g, Real dx, int layers, Real rho0, Real mass);
  std::string name() const override { return "dynamic"; }
  void add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p, const FrameState& frame,
                   const TaitEquation& eos, SourceParticles& src) const override;
  ParticleArrays* boundary() override { return &particles_; }
  void constrain_boundary(const TaitEquation& eos) override;

 private:
  ParticleArrays particles_;
};

/// Repulsive boundary particles (Monaghan & Kos 1999 with Cleary's
/// kernel-gradient profile, the reference study's walls for tank A): a row
/// of wall particles at spacing dp on each wall pushes a fluid particle at
/// normal distance r_perp and tangential offset r_par along the normal n:
///   a = BF(r_perp/h) / r_perp * 0.5 (1 + cos(pi r_par/dp)) n,  (|r_par| < dp)
///   BF(u) = f (2/3; 2u - 1.5u^2; 0.5 (2-u)^2; 0 for u < 2/3; < 1; < 2; else),  f = 0.01 c_s^2.
class RepulsiveBoundaryParticles final : public Walls {
 public:
  RepulsiveBoundaryParticles(TankGeometry g, Real h, Real dx, Real sound_speed);
  std::string name() const override { return "repulsive"; }
  void add_sources(const ParticleArrays&, const std::vector<Real>&, const FrameState&, const TaitEquation&,
                   SourceParticles&) const override {}
  void add_wall_forces(const ParticleArrays& fluid, ParticleRates& rates, int threads) const override;

 private:
  TankGeometry geo_;
  Real h_, f_;
  int n_y_, n_z_;   // wall particle counts along the bottom/roof and the sides
  Real dp_y_, dp_z_;
};

/// Impermeability, common to every wall treatment: a fluid particle that a
/// state update carried onto or past a wall is reflected back inside (its
/// distance past the wall becomes its distance inside) and loses its velocity
/// component into that wall; the tangential velocity is kept. The ghost
/// force vanishes as a particle reaches its own mirror (grad W -> 0 as r -> 0)
/// and the position update adds dt^2/2 a, so without this a particle can creep
/// through a ghost wall; dynamic and repulsive walls can be passed by a fast
/// particle in one step. A particle still outside after the reflection (more
/// than a tank's width past) is left for SphSystem::check_state to report.
void keep_inside(const TankGeometry& g, ParticleArrays& fluid, int threads);

std::vector<std::string> wall_names();
/// mass: fluid particle mass (kg/m), given to dynamic boundary particles.
std::unique_ptr<Walls> make_walls(const std::string& name, TankGeometry g, Real h, Real support, Real dx,
                                  Real sound_speed, Real rho0, Real mass, int layers);

}  // namespace slosh::sph
