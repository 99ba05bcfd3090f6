#pragma once
// The particles a fluid particle interacts with in one force evaluation:
// the fluid itself, then the wall's particles (ghost mirrors or boundary
// particles), gathered once per evaluation and then copied in cell order so
// that the pair loop reads contiguous memory.

#include "solver/TensileCorrection.hpp"
#include "solver/Types.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slosh::sph {

enum class SourceKind : std::uint8_t { Fluid = 0, Ghost = 1, Boundary = 2 };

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
  /// Keeps the first n sources.
  void truncate(std::size_t n) {
    for (auto* v : {&y, &z, &vy, &vz, &rho, &p, &p_over_rho2, &inv_rho, &tensile, &m}) v->resize(std::min(n, v->size()));
    kind.resize(std::min(n, kind.size()));
    index.resize(std::min(n, index.size()));
  }
  void reserve(std::size_t n) {
    for (auto* v : {&y, &z, &vy, &vz, &rho, &p, &p_over_rho2, &inv_rho, &tensile, &m}) v->reserve(n);
    kind.reserve(n);
    index.reserve(n);
  }
  /// Appends n fluid particles (fluid indices 0..n-1) as bulk copies: the
  /// per-element push() costs more than the pair loop can spare.
  void append_fluid(std::size_t n, const Real* y_, const Real* z_, const Real* vy_, const Real* vz_,
                    const Real* rho_, const Real* p_, Real m_) {
    y.insert(y.end(), y_, y_ + n);
    z.insert(z.end(), z_, z_ + n);
    vy.insert(vy.end(), vy_, vy_ + n);
    vz.insert(vz.end(), vz_, vz_ + n);
    rho.insert(rho.end(), rho_, rho_ + n);
    p.insert(p.end(), p_, p_ + n);
    m.insert(m.end(), n, m_);
    kind.insert(kind.end(), n, SourceKind::Fluid);
    const std::size_t first = index.size();
    index.resize(first + n);
    for (std::size_t i = 0; i < n; ++i) index[first + i] = static_cast<std::uint32_t>(i);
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
  /// this = other permuted by order (this[k] = other[order[k]]), with the
  /// pressure-derived fields p_over_rho2, inv_rho and tensile computed on the
  /// way (coefficient 0: no tensile correction). Parallel with a static split
  /// of k, so that each thread writes the contiguous part of the sorted
  /// arrays that its bands of the pair loop then read (ForceLoop.hpp).
  void gather(const SourceParticles& o, const std::vector<std::size_t>& order, TensileForm form,
              Real tensile_coefficient, int threads) {
    const std::size_t n = order.size();
    for (auto* v : {&y, &z, &vy, &vz, &rho, &p, &m, &p_over_rho2, &inv_rho, &tensile}) v->resize(n);
    kind.resize(n);
    index.resize(n);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = order[k];
      y[k] = o.y[i];
      z[k] = o.z[i];
      vy[k] = o.vy[i];
      vz[k] = o.vz[i];
      rho[k] = o.rho[i];
      p[k] = o.p[i];
      m[k] = o.m[i];
      kind[k] = o.kind[i];
      index[k] = o.index[i];
      inv_rho[k] = 1.0 / rho[k];
      const Real r2 = inv_rho[k] * inv_rho[k];
      p_over_rho2[k] = p[k] * r2;
      tensile[k] = tensile_particle_term(form, tensile_coefficient, p[k], r2);
    }
  }
};

}  // namespace slosh::sph
