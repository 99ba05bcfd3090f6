#pragma once
// The pair loop of weakly compressible SPH (sph.md "Equations"), templated
// over the kernel and the viscosity so that both are inlined.
//
// Gather form: each target particle sums over its own neighbours and writes
// only its own results, so the loop runs in parallel without atomics and the
// sums are taken in the same (cell) order for any number of threads: results
// are bitwise independent of the thread count. The price is that each pair is
// evaluated from both sides.
//
// For target a and source b (r_ab = r_a - r_b, F = (1/r) dW/dr):
//   drho_a/dt += m_b v_ab . r_ab F                                   (continuity)
//              + delta h c_s (m_b/rho_b) 2 rho^T_ab r^2 F / (r^2 + 0.01 h^2)   (Fourtakas, fluid pairs)
//   dv_a/dt   -= m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab + R_ab) F r_ab
//   XSPH:      u_a -= eps m_b v_ab W_ab / rho_ab                     (fluid pairs)
// Pi_ab only between fluid particles (walls are free-slip); R_ab the
// tensile correction (R_a + R_b) (W_ab / W(dx))^4.

#include "solver/ForceModel.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::sph {

template <class Kernel, class Viscosity>
class ForceLoop final : public ForceModel {
 public:
  ForceLoop(Kernel k, Viscosity v) : kernel_(k), visc_(v) {}

  std::string kernel_name() const override { return Kernel::name; }
  std::string viscosity_name() const override { return Viscosity::name; }
  Real support() const override { return kernel_.support(); }
  Real W(Real r) const override { return kernel_.W(r); }

  void evaluate(const SourceParticles& src, const CellList& cells, const PairSettings& s,
                ParticleRates& rates, BoundaryRates& brates) const override {
    const long n = static_cast<long>(src.size());
    const Real supp2 = kernel_.support() * kernel_.support();
    const Real inv_wdx = 1.0 / kernel_.W(s.dx);
    const Real eta2 = 0.01 * s.h * s.h;
    const Real diff_k = 2.0 * s.delta * s.h * s.sound_speed;
    const Real hydro_k = s.rho0 / (s.sound_speed * s.sound_speed);  // rho^H_a - rho^H_b = hydro_k g . r_ab
    const bool need_w = s.xsph || s.tensile;
    const Real* Y = src.y.data();
    const Real* Z = src.z.data();
    const Real* VY = src.vy.data();
    const Real* VZ = src.vz.data();
    const Real* RHO = src.rho.data();
    const Real* POR = src.p_over_rho2.data();
    const Real* TEN = src.tensile.data();
    const Real* M = src.m.data();
    const SourceKind* KIND = src.kind.data();

#pragma omp parallel for schedule(static) num_threads(s.threads)
    for (long a = 0; a < n; ++a) {
      const SourceKind ka = KIND[a];
      if (ka == SourceKind::Ghost) continue;
      const Real ya = Y[a], za = Z[a], vya = VY[a], vza = VZ[a], rhoa = RHO[a];
      const Real pa = POR[a], ta = TEN[a];
      Real ay = 0, az = 0, drho = 0, xy = 0, xz = 0, sig = 0;
      const int cy = cells.cell_y(ya), cz = cells.cell_z(za);
      const int cy0 = std::max(cy - 1, 0), cy1 = std::min(cy + 1, cells.cells_y() - 1);
      const int cz0 = std::max(cz - 1, 0), cz1 = std::min(cz + 1, cells.cells_z() - 1);
      for (int row = cz0; row <= cz1; ++row) {
        const std::size_t e = cells.row_end(cy1, row);
        for (std::size_t b = cells.row_begin(cy0, row); b < e; ++b) {
          const Real dy = ya - Y[b], dz = za - Z[b];
          const Real r2 = dy * dy + dz * dz;
          if (r2 >= supp2 || static_cast<long>(b) == a) continue;
          const SourceKind kb = KIND[b];
          if (ka == SourceKind::Boundary && kb != SourceKind::Fluid) continue;
          const Real r = std::sqrt(r2);
          const Real F = kernel_.F(r);
          const Real dvy = vya - VY[b], dvz = vza - VZ[b];
          const Real vr = dvy * dy + dvz * dz;
          const Real mb = M[b];
          drho += mb * vr * F;
          if (ka == SourceKind::Boundary) continue;  // boundary particles: continuity only
          const bool fluid_pair = kb == SourceKind::Fluid;
          Real w = 0.0;
          if (need_w) w = kernel_.W(r);
          Real pterm = pa + POR[b];
          if (s.tensile) {
            const Real f = w * inv_wdx;
            const Real f2 = f * f;
            pterm += (ta + TEN[b]) * f2 * f2;
          }
          if (fluid_pair) {
            pterm += visc_.Pi(vr, r2, rhoa, RHO[b]);
            if (s.xsph) {
              const Real c = s.xsph_eps * mb * w / (0.5 * (rhoa + RHO[b]));
              xy -= c * dvy;
              xz -= c * dvz;
            }
            if (diff_k != 0.0) {
              const Real rhoT = (rhoa - RHO[b]) - hydro_k * (s.g.y * dy + s.g.z * dz);
              drho += diff_k * (mb / RHO[b]) * rhoT * r2 * F / (r2 + eta2);
            }
          }
          const Real c = mb * pterm * F;
          ay -= c * dy;
          az -= c * dz;
          const Real sg = std::abs(vr) / r2;
          sig = sg > sig ? sg : sig;
        }
      }
      const std::size_t i = src.index[static_cast<std::size_t>(a)];
      if (ka == SourceKind::Boundary) {
        brates.drho[i] = drho;
        continue;
      }
      rates.fy[i] = ay;
      rates.fz[i] = az;
      rates.drho[i] = drho;
      rates.uy[i] = xy;
      rates.uz[i] = xz;
      rates.sigma[i] = sig;
    }
  }

  void mls_density(const SourceParticles& src, const CellList& cells, int threads,
                   std::vector<Real>& rho_out) const override {
    const long n = static_cast<long>(src.size());
    const Real supp2 = kernel_.support() * kernel_.support();
    const Real w0 = kernel_.W(0.0);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long a = 0; a < n; ++a) {
      if (src.kind[static_cast<std::size_t>(a)] != SourceKind::Fluid) continue;
      const Real ya = src.y[a], za = src.z[a];
      // Moment matrix A = sum_b W V_b [1, dy, dz]^T [1, dy, dz] (dy = y_b - y_a), self included.
      const Real va = src.m[a] / src.rho[a];
      Real a00 = w0 * va, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0, sum_mw = w0 * src.m[a];
      const int cy = cells.cell_y(ya), cz = cells.cell_z(za);
      const int cy0 = std::max(cy - 1, 0), cy1 = std::min(cy + 1, cells.cells_y() - 1);
      const int cz0 = std::max(cz - 1, 0), cz1 = std::min(cz + 1, cells.cells_z() - 1);
      for (int row = cz0; row <= cz1; ++row)
        for (std::size_t b = cells.row_begin(cy0, row), e = cells.row_end(cy1, row); b < e; ++b) {
          const Real dy = src.y[b] - ya, dz = src.z[b] - za;
          const Real r2 = dy * dy + dz * dz;
          if (r2 >= supp2 || static_cast<long>(b) == a) continue;
          const Real w = kernel_.W(std::sqrt(r2));
          const Real wv = w * src.m[b] / src.rho[b];
          a00 += wv;
          a01 += wv * dy;
          a02 += wv * dz;
          a11 += wv * dy * dy;
          a12 += wv * dy * dz;
          a22 += wv * dz * dz;
          sum_mw += w * src.m[b];
        }
      // beta = A^-1 e_1: the first column of the inverse (cofactors / det).
      const Real c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
      const Real det = a00 * c00 + a01 * c01 + a02 * c02;
      const Real h2 = kernel_.h() * kernel_.h();
      Real rho;
      // Near-singular test on the scale-free determinant (A scaled by h^-2 in its moment rows).
      if (std::abs(det) > 1e-6 * a00 * a00 * a00 * h2 * h2) {
        const Real b0 = c00 / det, b1 = c01 / det, b2 = c02 / det;
        rho = src.m[a] * w0 * b0;
        for (int row = cz0; row <= cz1; ++row)
          for (std::size_t b = cells.row_begin(cy0, row), e = cells.row_end(cy1, row); b < e; ++b) {
            const Real dy = src.y[b] - ya, dz = src.z[b] - za;
            const Real r2 = dy * dy + dz * dz;
            if (r2 >= supp2 || static_cast<long>(b) == a) continue;
            rho += src.m[b] * kernel_.W(std::sqrt(r2)) * (b0 + b1 * dy + b2 * dz);
          }
      } else if (a00 > 0.0) {
        rho = sum_mw / a00;  // Shepard: sum m W / sum W V
      } else {
        rho = sum_mw;  // plain kernel sum
      }
      rho_out[src.index[static_cast<std::size_t>(a)]] = rho;
    }
  }

  Vec2 wall_force(const SourceParticles& src, const CellList& cells, Real y0, Real y1, Real z0,
                  Real z1) const override {
    const Real supp2 = kernel_.support() * kernel_.support();
    Vec2 f;
    for (std::size_t a = 0; a < src.size(); ++a) {  // serial, in cell order: deterministic
      if (src.kind[a] != SourceKind::Fluid) continue;
      const Real ya = src.y[a], za = src.z[a];
      if (ya < y0 || ya >= y1 || za < z0 || za >= z1) continue;
      const int cy = cells.cell_y(ya), cz = cells.cell_z(za);
      const int cy0 = std::max(cy - 1, 0), cy1 = std::min(cy + 1, cells.cells_y() - 1);
      const int cz0 = std::max(cz - 1, 0), cz1 = std::min(cz + 1, cells.cells_z() - 1);
      for (int row = cz0; row <= cz1; ++row)
        for (std::size_t b = cells.row_begin(cy0, row), e = cells.row_end(cy1, row); b < e; ++b) {
          if (src.kind[b] == SourceKind::Fluid) continue;
          const Real dy = ya - src.y[b], dz = za - src.z[b];
          const Real r2 = dy * dy + dz * dz;
          if (r2 >= supp2) continue;
          const Real c = src.m[a] * src.m[b] * (src.p_over_rho2[a] + src.p_over_rho2[b]) * kernel_.F(std::sqrt(r2));
          f.y -= c * dy;
          f.z -= c * dz;
        }
    }
    return f;
  }

  bool pressure_at(const SourceParticles& src, const CellList& cells, Vec2 pt, Real& p_out) const override {
    const Real supp2 = kernel_.support() * kernel_.support();
    const int cy = cells.cell_y(pt.y), cz = cells.cell_z(pt.z);
    const int cy0 = std::max(cy - 1, 0), cy1 = std::min(cy + 1, cells.cells_y() - 1);
    const int cz0 = std::max(cz - 1, 0), cz1 = std::min(cz + 1, cells.cells_z() - 1);
    Real sw = 0, swp = 0;
    for (int row = cz0; row <= cz1; ++row)
      for (std::size_t b = cells.row_begin(cy0, row), e = cells.row_end(cy1, row); b < e; ++b) {
        const Real dy = src.y[b] - pt.y, dz = src.z[b] - pt.z;
        const Real r2 = dy * dy + dz * dz;
        if (r2 >= supp2) continue;
        const Real wv = kernel_.W(std::sqrt(r2)) * src.m[b] / src.rho[b];
        sw += wv;
        swp += wv * src.p[b];
      }
    if (sw <= 0.0) return false;
    p_out = swp / sw;
    return true;
  }

 private:
  Kernel kernel_;
  Viscosity visc_;
};

}  // namespace slosh::sph
