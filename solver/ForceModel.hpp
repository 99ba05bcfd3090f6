#pragma once
// The pair interactions of one force evaluation, behind a small interface
// that is called once per evaluation (never per pair). The implementation
// (ForceLoop.hpp) is a template over the kernel and the viscosity; the
// registry make_force_model() instantiates it for the names a scene gives.

#include "solver/CellList.hpp"
#include "solver/ParticleArrays.hpp"
#include "solver/SourceParticles.hpp"
#include "solver/TensileCorrection.hpp"

#include <memory>
#include <string>
#include <vector>

namespace slosh::sph {

/// Switches and constants of the pair terms that are not template parameters.
struct PairSettings {
  Real h = 0.0;                 ///< m
  Real dx = 0.0;                ///< m, initial spacing (tensile correction reference W(dx))
  Real rho0 = 1000.0;           ///< kg/m^3
  Real sound_speed = 0.0;       ///< m/s
  bool xsph = false;
  Real xsph_eps = 0.5;
  bool tensile = false;
  TensileForm tensile_form = TensileForm::Monaghan;
  Real delta = 0.0;             ///< Fourtakas density diffusion coefficient; 0 = off
  Vec2 g{0.0, -9.81};           ///< m/s^2, gravity in the tank frame (hydrostatic part of delta-SPH)
  int threads = 1;
};

/// Per-boundary-particle rates (dynamic boundary particles integrate density).
struct BoundaryRates {
  std::vector<Real> drho;
};

class ForceModel {
 public:
  virtual ~ForceModel() = default;
  virtual std::string kernel_name() const = 0;
  virtual std::string viscosity_name() const = 0;
  virtual Real support() const = 0;
  virtual Real W(Real r) const = 0;  ///< the kernel, for set-up and probes (not in pair loops)
  /// The build of the pair loop that runs on this processor: "avx2+fma" or "baseline".
  virtual std::string instruction_set() const = 0;

  /// Pair sums over the cell-sorted sources: for every fluid source fills
  /// fy, fz (pair forces per unit mass), drho, uy/uz (XSPH correction only:
  /// the caller adds v) of `rates`, indexed by fluid index, and rates.sigma_max;
  /// for every boundary source fills brates.drho. same_positions: the sources
  /// are, in the same order, where they were at the previous call (only their
  /// velocities, densities and pressures changed), so the neighbours found
  /// then may be reused.
  virtual void evaluate(const SourceParticles& sorted, const CellList& cells, const PairSettings& s,
                        ParticleRates& rates, BoundaryRates& brates, bool same_positions) const = 0;

  /// MLS density re-initialisation (sph.md, Colagrossi & Landrini 2003) of
  /// every fluid particle into rho_out (by fluid index); Shepard, then the
  /// plain kernel sum, where the MLS matrix is near singular.
  virtual void mls_density(const SourceParticles& sorted, const CellList& cells, int threads,
                           std::vector<Real>& rho_out) const = 0;

  /// Force per unit length (N/m) of the wall particles (ghosts or boundary
  /// particles) on the fluid particles inside the box [y0, y1] x [z0, z1]:
  ///   F_S = -sum_{a in box} sum_{b wall} m_a m_b (P_a/rho_a^2 + P_b/rho_b^2) grad_a W_ab
  /// (the wall-pressure method of sph.md; fluid-fluid pairs would cancel).
  virtual Vec2 wall_force(const SourceParticles& sorted, const CellList& cells, Real y0, Real y1, Real z0,
                          Real z1) const = 0;

  /// Kernel sum of the fluid volume at a point, sum_b V_b W (1 inside the
  /// liquid, about 0.5 on its surface, 0 outside): free-surface probes.
  virtual Real fluid_fraction_at(const SourceParticles& sorted, const CellList& cells, Vec2 point) const = 0;

  /// Shepard interpolation of the pressure at a point from the sorted
  /// sources (sensors, probes, tests). Returns false where no particle is near.
  virtual bool pressure_at(const SourceParticles& sorted, const CellList& cells, Vec2 point,
                           Real& p_out) const = 0;
};

/// Names accepted by make_force_model().
std::vector<std::string> kernel_names();
std::vector<std::string> viscosity_names();

/// Viscosity parameter: alpha (artificial) or dynamic viscosity mu in Pa s (cleary).
std::unique_ptr<ForceModel> make_force_model(const std::string& kernel, const std::string& viscosity,
                                             Real h, Real viscosity_parameter, Real sound_speed);

}  // namespace slosh::sph
