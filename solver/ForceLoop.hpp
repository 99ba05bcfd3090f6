#pragma once
// The pair loop of weakly compressible SPH (sph.md "Equations"), templated
// over the kernel and the viscosity so that both are inlined.
//
// Symmetric form: each pair is evaluated once and its terms are added to both
// particles. Determinism: the cell rows are cut into a fixed number of bands
// (set by the geometry, not the thread count), each swept by one thread in
// cell order; a band's pairs reach only into the first rows of the next band,
// whose sums go to a halo accumulator added afterwards in a fixed order. So
// results are bitwise independent of the number of threads.
//
// For target a and source b (r_ab = r_a - r_b, F = (1/r) dW/dr):
//   drho_a/dt += m_b v_ab . r_ab F                                   (continuity)
//              + delta h c_s (m_b/rho_b) 2 rho^T_ab r^2 F / (r^2 + 0.01 h^2)   (Fourtakas, fluid pairs)
//   dv_a/dt   -= m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab + R_ab) F r_ab
//   XSPH:      u_a -= eps m_b v_ab W_ab / rho_ab                     (fluid pairs)
// Pi_ab only between fluid particles (walls are free-slip); R_ab the
// tensile correction (TensileCorrection.hpp).

#include "solver/ForceModel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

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
    const std::size_t n = src.size();
    const Real supp2 = kernel_.support() * kernel_.support();
    const Real inv_wdx = 1.0 / kernel_.W(s.dx);
    const Real eta2 = 0.01 * s.h * s.h;
    const Real diff_k = 2.0 * s.delta * s.h * s.sound_speed;
    const bool diffusion = diff_k != 0.0;
    // rho^H_a - rho^H_b = (rho0 / c_s^2) g . r_ab: the hydrostatic density difference (linearised EOS).
    const Real hgy = s.rho0 / (s.sound_speed * s.sound_speed) * s.g.y;
    const Real hgz = s.rho0 / (s.sound_speed * s.sound_speed) * s.g.z;
    const bool need_w = s.xsph || s.tensile, xsph = s.xsph, tensile = s.tensile;
    const TensileForm tform = s.tensile_form;
    const Real xsph_k = 2.0 * s.xsph_eps;
    const Real* Y = src.y.data();
    const Real* Z = src.z.data();
    const Real* VY = src.vy.data();
    const Real* VZ = src.vz.data();
    const Real* RHO = src.rho.data();
    const Real* IRHO = src.inv_rho.data();
    const Real* POR = src.p_over_rho2.data();
    const Real* TEN = src.tensile.data();
    const Real* M = src.m.data();
    const SourceKind* KIND = src.kind.data();

    // A band's pairs reach at most `reach` rows into the next band: those
    // contributions go to the band's halo accumulator, added afterwards.
    const int nz = cells.cells_z(), ny = cells.cells_y(), reach = cells.reach();
    // Bands of about equal particle counts (the liquid may fill only the
    // lowest rows), each at least `reach` rows high; set by the particle
    // distribution alone, never by the thread count.
    int row_start[kBlocks + 1];
    int bands = 1;
    row_start[0] = 0;
    for (int row = 0; row < nz && bands < kBlocks; ++row) {
      const std::size_t end = cells.row_end(ny - 1, row);
      if (end * kBlocks >= n * static_cast<std::size_t>(bands) && row + 1 - row_start[bands - 1] >= reach &&
          nz - (row + 1) >= reach)
        row_start[bands++] = row + 1;
    }
    row_start[bands] = nz;
    // acc_ holds 2n entries per field: [0, n) every particle's own sums, [n, 2n)
    // the halo (written by the band below; the bands' halo ranges are disjoint).
    std::size_t band_begin[kBlocks + 1], halo_end[kBlocks];
    for (int blk = 0; blk <= bands; ++blk) band_begin[blk] = blk == bands ? n : cells.row_begin(0, row_start[blk]);
    acc_.resize(2 * n);
    acc_.zero(0, n);
    for (int blk = 0; blk < bands; ++blk) {
      const int last = std::min(nz - 1, row_start[blk + 1] + reach - 1);
      halo_end[blk] = blk + 1 < bands ? cells.row_end(ny - 1, last) : n;
      acc_.zero(n + band_begin[blk + 1], n + halo_end[blk]);
    }
    Real* const AY = acc_.ay.data();
    Real* const AZ = acc_.az.data();
    Real* const AD = acc_.drho.data();
    Real* const AXY = acc_.xy.data();
    Real* const AXZ = acc_.xz.data();
    // The Courant condition needs only the largest sigma over all pairs with a
    // fluid particle, so each band keeps its own maximum (a max is exact and
    // order-free: the same result for any band split or thread count).
    Real band_sigma[kBlocks] = {};
#pragma omp parallel for schedule(static, 1) num_threads(s.threads)
    for (int blk = 0; blk < bands; ++blk) {
      const std::size_t a0 = band_begin[blk], a1 = band_begin[blk + 1];
      Real sig = 0;
      std::uint32_t list[kChunk];
      for (std::size_t a = a0; a < a1; ++a) {
        const SourceKind ka = KIND[a];
        const bool fa = ka == SourceKind::Fluid;
        const Real ya = Y[a], za = Z[a], vya = VY[a], vza = VZ[a];
        const Real rhoa = RHO[a], pa = POR[a], ta = TEN[a], ma = M[a], irhoa = IRHO[a];
        int cy0, cy1, cz0, cz1;
        cells.stencil(ya, za, cy0, cy1, cz0, cz1);
        Real ay = 0, az = 0, drho = 0, xy = 0, xz = 0;
        int cnt = 0;
        // Pass 2: the pair terms of the collected partners b > a.
        auto pairs = [&]() __attribute__((always_inline)) {
          for (int k = 0; k < cnt; ++k) {
            const std::size_t b = list[k];
            const SourceKind kb = KIND[b];
            const bool fb = kb == SourceKind::Fluid;
            if (!fa && !fb) continue;  // wall-wall pairs do nothing
            const Real dy = ya - Y[b], dz = za - Z[b];
            const Real r2 = dy * dy + dz * dz;
            const Real r = std::sqrt(r2);
            const Real F = kernel_.F(r);
            const Real dvy = vya - VY[b], dvz = vza - VZ[b];
            const Real vr = dvy * dy + dvz * dz;
            const Real mb = M[b];
            const Real inv_r2e = 1.0 / (r2 + eta2);
            const Real cont = vr * F;  // continuity: drho_a += m_b cont, drho_b += m_a cont
            const Real sg = std::abs(vr) * inv_r2e;
            const std::size_t t = b < a1 ? b : b + n;  // the partner's slot: own band, or the halo
            if (!fa || !fb) {
              // Fluid with a ghost or a boundary particle: pressure and continuity
              // for the fluid particle; a boundary particle integrates its density.
              const bool boundary_partner = (fa ? kb : ka) == SourceKind::Boundary;
              Real pterm = pa + POR[b];
              if (tensile) pterm += tensile_pair_term(tform, ta, TEN[b], pa, POR[b], kernel_.W(r) * inv_wdx);
              const Real c = pterm * F;
              sig = sg > sig ? sg : sig;
              if (fa) {
                drho += mb * cont;
                ay -= mb * c * dy;
                az -= mb * c * dz;
                if (boundary_partner) AD[t] += ma * cont;
              } else {
                AD[t] += ma * cont;
                AY[t] += ma * c * dy;
                AZ[t] += ma * c * dz;
                if (boundary_partner) drho += mb * cont;
              }
              continue;
            }
            // Fluid-fluid pair.
            Real w = 0.0;
            if (need_w) w = kernel_.W(r);
            Real pterm = pa + POR[b] + visc_.Pi(vr, inv_r2e, rhoa, RHO[b]);
            if (tensile) pterm += tensile_pair_term(tform, ta, TEN[b], pa, POR[b], w * inv_wdx);
            const Real c = pterm * F;
            Real da = mb * cont, db = ma * cont;
            if (diffusion) {
              const Real rhoT = (rhoa - RHO[b]) - (hgy * dy + hgz * dz);
              const Real d = diff_k * rhoT * r2 * F * inv_r2e;
              da += d * mb * IRHO[b];
              db -= d * ma * irhoa;
            }
            drho += da;
            AD[t] += db;
            ay -= mb * c * dy;
            az -= mb * c * dz;
            AY[t] += ma * c * dy;
            AZ[t] += ma * c * dz;
            if (xsph) {
              const Real cx = xsph_k * w / (rhoa + RHO[b]);
              xy -= cx * mb * dvy;
              xz -= cx * mb * dvz;
              AXY[t] += cx * ma * dvy;
              AXZ[t] += cx * ma * dvz;
            }
            sig = sg > sig ? sg : sig;
          }
          cnt = 0;
        };
        // Pass 1: partners b > a within the support, in cell order (rows below
        // the particle's own hold only b < a).
        for (int row = std::max(cz0, cells.cell_z(za)); row <= cz1; ++row) {
          std::size_t b = cells.row_begin(cy0, row);
          if (b <= a) b = a + 1;
          for (const std::size_t e = cells.row_end(cy1, row); b < e; ++b) {
            const Real dy = ya - Y[b], dz = za - Z[b];
            list[cnt] = static_cast<std::uint32_t>(b);
            cnt += dy * dy + dz * dz < supp2;
            if (cnt == kChunk) pairs();
          }
        }
        pairs();
        AY[a] += ay;
        AZ[a] += az;
        AD[a] += drho;
        AXY[a] += xy;
        AXZ[a] += xz;
      }
      band_sigma[blk] = sig;
    }
    // Halos into the next band's first rows (disjoint ranges, fixed order: own sums, then halo).
    for (int blk = 0; blk + 1 < bands; ++blk)
      for (std::size_t a = band_begin[blk + 1]; a < halo_end[blk]; ++a) {
        AY[a] += AY[n + a], AZ[a] += AZ[n + a], AD[a] += AD[n + a];
        AXY[a] += AXY[n + a], AXZ[a] += AXZ[n + a];
      }
    rates.sigma_max = 0;
    for (int blk = 0; blk < bands; ++blk) rates.sigma_max = std::max(rates.sigma_max, band_sigma[blk]);
    // Fixed-order reduction of the bands into the rates.
#pragma omp parallel for schedule(static) num_threads(s.threads)
    for (long a = 0; a < static_cast<long>(n); ++a) {
      const SourceKind ka = KIND[a];
      if (ka == SourceKind::Ghost) continue;
      const Real ay = AY[a], az = AZ[a], drho = AD[a], xy = AXY[a], xz = AXZ[a];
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
      int cy0, cy1, cz0, cz1;
      cells.stencil(ya, za, cy0, cy1, cz0, cz1);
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
      int cy0, cy1, cz0, cz1;
      cells.stencil(ya, za, cy0, cy1, cz0, cz1);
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

  Real fluid_fraction_at(const SourceParticles& src, const CellList& cells, Vec2 pt) const override {
    const Real supp2 = kernel_.support() * kernel_.support();
    int cy0, cy1, cz0, cz1;
    cells.stencil(pt.y, pt.z, cy0, cy1, cz0, cz1);
    Real c = 0;
    for (int row = cz0; row <= cz1; ++row)
      for (std::size_t b = cells.row_begin(cy0, row), e = cells.row_end(cy1, row); b < e; ++b) {
        if (src.kind[b] != SourceKind::Fluid) continue;
        const Real dy = src.y[b] - pt.y, dz = src.z[b] - pt.z;
        const Real r2 = dy * dy + dz * dz;
        if (r2 < supp2) c += kernel_.W(std::sqrt(r2)) * src.m[b] * src.inv_rho[b];
      }
    return c;
  }

  bool pressure_at(const SourceParticles& src, const CellList& cells, Vec2 pt, Real& p_out) const override {
    const Real supp2 = kernel_.support() * kernel_.support();
    int cy0, cy1, cz0, cz1;
    cells.stencil(pt.y, pt.z, cy0, cy1, cz0, cz1);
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
  // Sums of the symmetric pair loop, by sorted source index.
  struct Accumulator {
    std::vector<Real> ay, az, drho, xy, xz;
    void resize(std::size_t n) {
      for (auto* v : {&ay, &az, &drho, &xy, &xz}) v->resize(n);
    }
    void zero(std::size_t a, std::size_t b) {
      for (auto* v : {&ay, &az, &drho, &xy, &xz})
        std::fill(v->begin() + static_cast<long>(a), v->begin() + static_cast<long>(std::max(a, b)), 0.0);
    }
  };
  static constexpr int kBlocks = 4;  // fixed: the sums must not depend on the thread count
  static constexpr int kChunk = 256;
  Kernel kernel_;
  Viscosity visc_;
  mutable Accumulator acc_;  // [0, n): own sums (a band writes its own rows), [n, 2n): halos
};

}  // namespace slosh::sph
