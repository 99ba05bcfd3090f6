#pragma once
// The particles a fluid particle interacts with in one force evaluation:
// the fluid itself, then the wall's particles (ghost mirrors or boundary
// particles), copied once per evaluation in cell order so that the pair loop
// reads contiguous memory (the fluid is read in place, FluidSources; the
// walls' particles are collected first, SourceParticles).

#include "solver/TensileCorrection.hpp"
#include "solver/Types.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slosh::sph {

enum class SourceKind : std::uint8_t { Fluid = 0, Ghost = 1, Boundary = 2 };

/// The fluid as the first block of the sources, read in place (fluid index i is source i).
struct FluidSources {
  const Real *y, *z, *vy, *vz, *rho, *p;
  Real m;         ///< kg/m, every fluid particle's
  std::size_t n;  ///< fluid particles
};

struct SourceParticles {
  std::vector<Real> y, z, vy, vz, rho, p;
  std::vector<Real> p_over_rho2;  ///< P / rho^2 (momentum equation)
  std::vector<Real> inv_rho;      ///< 1 / rho
  std::vector<Real> tensile;      ///< the particle's term T of the tensile correction (TensileCorrection.hpp)
  std::vector<Real> m;            ///< kg/m
  std::vector<SourceKind> kind;
  std::vector<std::uint32_t> index;  ///< fluid index (Fluid), boundary index (Boundary), fluid parent (Ghost mirror) or wall particle (mdbc)

  std::size_t size() const { return y.size(); }
  void clear() {
    for (auto* v : {&y, &z, &vy, &vz, &rho, &p, &p_over_rho2, &inv_rho, &tensile, &m}) v->clear();
    kind.clear();
    index.clear();
  }
  void reserve(std::size_t n) {
    for (auto* v : {&y, &z, &vy, &vz, &rho, &p, &p_over_rho2, &inv_rho, &tensile, &m}) v->reserve(n);
    kind.reserve(n);
    index.reserve(n);
  }
  /// Appends one particle; the pressure-derived fields are filled by gather().
  void push(Real y_, Real z_, Real vy_, Real vz_, Real rho_, Real p_, Real m_, SourceKind k, std::uint32_t idx) {
    y.push_back(y_);
    z.push_back(z_);
    vy.push_back(vy_);
    vz.push_back(vz_);
    rho.push_back(rho_);
    p.push_back(p_);
    m.push_back(m_);
    kind.push_back(k);
    index.push_back(idx);
  }
  /// Room for n particles (the new ones filled by set(), e.g. in parallel).
  void grow(std::size_t n) {
    for (auto* v : {&y, &z, &vy, &vz, &rho, &p, &m}) v->resize(n);
    kind.resize(n);
    index.resize(n);
  }
  /// Particle k (within size()): as push() does for a new one.
  void set(std::size_t k, Real y_, Real z_, Real vy_, Real vz_, Real rho_, Real p_, Real m_, SourceKind kd,
           std::uint32_t idx) {
    y[k] = y_, z[k] = z_, vy[k] = vy_, vz[k] = vz_, rho[k] = rho_, p[k] = p_, m[k] = m_, kind[k] = kd, index[k] = idx;
  }
  /// this = the sources permuted by order (this[k] = source order[k]): the
  /// sources are the fluid (indices 0 .. fluid.n - 1, read in place) and
  /// then `walls` (index fluid.n + j is walls[j]); the pressure-derived
  /// fields p_over_rho2, inv_rho and tensile are computed on the way
  /// (coefficient 0: no tensile correction). same_order: the order and the
  /// sources are those of the last gather, so kind, index and m are kept
  /// and only the values copied. Parallel with a static split of k, so that
  /// each thread writes the contiguous part of the sorted arrays that its
  /// bands of the pair loop then read (ForceLoop.hpp).
  void gather(const FluidSources& f, const SourceParticles& walls, const std::vector<std::size_t>& order,
              TensileForm form, Real tensile_coefficient, bool same_order, int threads) {
    const std::size_t n = order.size();
    if (!same_order || kind.size() != n) {
      for (auto* v : {&y, &z, &vy, &vz, &rho, &p, &m, &p_over_rho2, &inv_rho, &tensile}) v->resize(n);
      kind.resize(n);
      index.resize(n);
#pragma omp parallel for schedule(static) num_threads(threads)
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = order[k];
        const bool fluid = i < f.n;
        m[k] = fluid ? f.m : walls.m[i - f.n];
        kind[k] = fluid ? SourceKind::Fluid : walls.kind[i - f.n];
        index[k] = fluid ? static_cast<std::uint32_t>(i) : walls.index[i - f.n];
      }
    }
    // Plain pointers: through the vectors, every store made the compiler
    // reload their data pointers (they might alias).
    Real *const Y = y.data(), *const Z = z.data(), *const VY = vy.data(), *const VZ = vz.data(),
                *const RHO = rho.data(), *const P = p.data(), *const IRHO = inv_rho.data(),
                *const POR = p_over_rho2.data(), *const TEN = tensile.data();
    const Real *const WY = walls.y.data(), *const WZ = walls.z.data(), *const WVY = walls.vy.data(),
               *const WVZ = walls.vz.data(), *const WRHO = walls.rho.data(), *const WP = walls.p.data();
    const std::size_t* const ORDER = order.data();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = ORDER[k];
      Real rk, pk;
      if (i < f.n) {
        Y[k] = f.y[i], Z[k] = f.z[i], VY[k] = f.vy[i], VZ[k] = f.vz[i], rk = f.rho[i], pk = f.p[i];
      } else {
        const std::size_t j = i - f.n;
        Y[k] = WY[j], Z[k] = WZ[j], VY[k] = WVY[j], VZ[k] = WVZ[j], rk = WRHO[j], pk = WP[j];
      }
      RHO[k] = rk, P[k] = pk;
      const Real ir = 1.0 / rk, r2 = ir * ir;
      IRHO[k] = ir;
      POR[k] = pk * r2;
      TEN[k] = tensile_particle_term(form, tensile_coefficient, pk, r2);
    }
  }
};

}  // namespace slosh::sph
