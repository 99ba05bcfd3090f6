#pragma once
// The pair loop of weakly compressible SPH (docs/sph.md "Equations (Monaghan 1992)"), templated
// over the kernel and the viscosity so that both are inlined.
//
// Symmetric form: each pair is evaluated once and its terms are added to both
// particles. Determinism: the cell lines (rows or columns, CellList.hpp) are
// cut into bands (up to PairLoopScratch::kBlocks, set by the particles'
// lines, never by the thread count), each swept by one thread in cell order;
// a band's pairs reach only into the first lines of the next band, whose
// sums go to a halo accumulator added afterwards in a fixed order. So
// results are bitwise independent of the number of threads, and any number
// of threads can share the bands (docs/sph.md "Performance and determinism").
//
// For target a and source b (r_ab = r_a - r_b, F = (1/r) dW/dr):
//   drho_a/dt += m_b v_ab . r_ab F                                   (continuity)
//              + delta h c_s (m_b/rho_b) 2 rho^T_ab r^2 F / (r^2 + 0.01 h^2)   (Fourtakas, fluid pairs)
//   dv_a/dt   -= m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab + R_ab) F r_ab
//   XSPH:      u_a -= eps m_b v_ab W_ab / rho_ab                     (fluid pairs)
// Pi_ab only between fluid particles (walls are free-slip); R_ab the
// tensile correction (TensileCorrection.hpp).

#include "shipdynamics/Errors.hpp"
#include "solver/ForceModel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

// x86-64 with GCC or Clang: the pair loop comes in a second, AVX2 build too.
#if defined(__x86_64__) && defined(__GNUC__)
#define SLOSH_SPH_AVX2 1
#include <immintrin.h>
#endif

namespace slosh::sph {

template <class Kernel, class Viscosity>
class ForceLoop final : public ForceModel {
  using PairSums = PairLoopScratch::PairSums;
  using PartnerLists = PairLoopScratch::PartnerLists;
  static constexpr int kBlocks = PairLoopScratch::kBlocks;
  // What a band of one evaluation needs (set up once per evaluation).
  struct Sweep {
    const SourceParticles& src;
    const CellList& cells;
    const PairSettings& s;
    std::size_t n;                  // sources
    bool reuse;                     // run over the kept partner lists
    const Real* search_y;           // where to search (the sources at the last cell sort)
    const Real* search_z;
    const std::size_t* band_begin;  // first source of each band, and n
    PairSums* acc;                  // [0, n) own sums, [n, 2n) halos
    Vec2* ax;                       // XSPH sums, or null
    PartnerLists* lists;            // one per band
  };
 public:
  ForceLoop(Kernel k, Viscosity v) : kernel_(k), visc_(v), isa_(pick_isa()) {}

  std::string kernel_name() const override { return Kernel::name; }
  std::string instruction_set() const override {
    return isa_ == Isa::Avx512 ? "avx512" : isa_ == Isa::Avx2 ? "avx2+fma" : "baseline";
  }
  std::string viscosity_name() const override { return Viscosity::name; }
  Real support() const override { return kernel_.support(); }
  Real W(Real r) const override { return kernel_.W(r); }

  void evaluate(const SourceParticles& src, const CellList& cells, const PairSettings& s,
                ParticleRates& rates, BoundaryRates& brates, const PartnerSearch& search,
                PairLoopScratch& scratch) const override {
    const std::size_t n = src.size();
    PairLoopScratch::Accumulator& acc = scratch.acc;
    // The partner lists of the last call still hold (the caller says so:
    // the sources unmoved, or within the Verlet skin): reuse them and skip
    // the neighbour search.
    const bool reuse = search.reuse && scratch.lists_n == n;
    const bool xsph = s.xsph;
    const SourceKind* KIND = src.kind.data();

    // A band's pairs reach at most `reach` lines (cell rows or columns,
    // CellList.hpp) into the next band: those contributions go to the band's
    // halo accumulator, added afterwards.
    const int nl = cells.lines(), nc = cells.line_cells(), reach = cells.reach();
    // Bands of about equal particle counts (the liquid may fill only the
    // lowest rows), each at least `reach` lines high; set by the particle
    // distribution alone, never by the thread count.
    int line_start[kBlocks + 1];
    int bands = 1;
    line_start[0] = 0;
    for (int line = 0; line < nl && bands < kBlocks; ++line) {
      const std::size_t end = cells.line_end(nc - 1, line);
      if (end * kBlocks >= n * static_cast<std::size_t>(bands) && line + 1 - line_start[bands - 1] >= reach &&
          nl - (line + 1) >= reach)
        line_start[bands++] = line + 1;
    }
    line_start[bands] = nl;
    // acc holds 2n entries: [0, n) every particle's own sums, [n, 2n) the
    // halo (written by the band before; the bands' halo ranges are disjoint).
    std::size_t band_begin[kBlocks + 1], halo_end[kBlocks];
    for (int blk = 0; blk <= bands; ++blk) band_begin[blk] = blk == bands ? n : cells.line_begin(0, line_start[blk]);
    for (int blk = 0; blk < bands; ++blk) {
      const int last = std::min(nl - 1, line_start[blk + 1] + reach - 1);
      halo_end[blk] = blk + 1 < bands ? cells.line_end(nc - 1, last) : n;
    }
    acc.resize(2 * n, xsph);
    PairSums* const ACC = acc.sums.data();
    Vec2* const AX = acc.xsph.data();  // empty unless XSPH is on
    // The Courant condition needs only the largest sigma over all pairs with a
    // fluid particle, so each band keeps its own maximum (a max is exact and
    // order-free: the same result for any band split or thread count).
    Real band_sigma[kBlocks] = {};
    const Sweep c{src, cells, s, n, reuse, search.y ? search.y : src.y.data(), search.z ? search.z : src.z.data(),
                  band_begin, ACC, AX, scratch.lists};
    // The threads' shares, by the work of each band: its sources and, where
    // the last evaluation had the same bands, its pairs then (the pairs
    // vary tenfold between a band of ghosts and one of liquid).
    const bool known = scratch.band_begin.size() == static_cast<std::size_t>(bands) + 1 && scratch.lists_n > 0;
    std::size_t work[kBlocks + 1];
    work[0] = 0;
    for (int blk = 0; blk < bands; ++blk)
      work[blk + 1] = work[blk] + (band_begin[blk + 1] - band_begin[blk]) +
                      (known ? scratch.lists[blk].fluid.size() + scratch.lists[blk].wall.size() : 0);
    scratch.band_begin.assign(band_begin, band_begin + bands + 1);
    // One parallel region, each thread with the same contiguous run of bands
    // in both loops (about n / threads sources, PairLoopScratch::thread_bands),
    // so that a band's sums stay in one core's cache from the sweep to the
    // rates (the band split, not the thread count, fixes every sum).
    const int threads = std::max(1, std::min(s.threads, bands));
    // The rates' arrays as plain pointers: through the vectors, every store
    // made the compiler reload their data pointers (they might alias).
    Real *const FY = rates.fy.data(), *const FZ = rates.fz.data(), *const DRHO = rates.drho.data(),
                *const UY = rates.uy.data(), *const UZ = rates.uz.data(), *const BDRHO = brates.drho.data();
    const std::uint32_t* const INDEX = src.index.data();
#pragma omp parallel num_threads(threads)
    {
      int first = 0, last = bands;
#ifdef _OPENMP
      PairLoopScratch::thread_bands(work, bands, omp_get_thread_num(), omp_get_num_threads(), first, last);
#endif
      for (int blk = first; blk < last; ++blk) {
        // (the band's sums and its halo start at zero: Accumulator)
#ifdef SLOSH_SPH_AVX2
        band_sigma[blk] = isa_ == Isa::Avx512 ? sweep_band_avx512(c, blk)
                          : isa_ == Isa::Avx2   ? sweep_band_avx2(c, blk)
                                                : sweep_band(c, blk);
#else
        band_sigma[blk] = sweep_band(c, blk);
#endif
      }
#pragma omp barrier
      // (every halo is complete)
      for (int blk = first; blk < last; ++blk) {
        // The halo from the band before into this band's first lines (fixed
        // order: own sums, then halo), then this band's rates.
        // Each sum is zeroed once read, for the next evaluation (Accumulator).
        if (blk > 0)
          for (std::size_t a = band_begin[blk]; a < halo_end[blk - 1]; ++a) {
            ACC[a].ay += ACC[n + a].ay, ACC[a].az += ACC[n + a].az, ACC[a].drho += ACC[n + a].drho;
            ACC[n + a] = PairSums{};
            if (xsph) AX[a].y += AX[n + a].y, AX[a].z += AX[n + a].z, AX[n + a] = Vec2{};
          }
        for (std::size_t a = band_begin[blk]; a < band_begin[blk + 1]; ++a) {
          const SourceKind ka = KIND[a];
          const PairSums sum = ACC[a];
          const Vec2 ax = xsph ? AX[a] : Vec2{};
          ACC[a] = PairSums{};
          if (xsph) AX[a] = Vec2{};
          if (ka == SourceKind::Ghost) continue;
          const std::size_t i = INDEX[a];
          if (ka == SourceKind::Boundary) {
            BDRHO[i] = sum.drho;
            continue;
          }
          FY[i] = sum.ay;
          FZ[i] = sum.az;
          DRHO[i] = sum.drho;
          UY[i] = ax.y;
          UZ[i] = ax.z;
        }
      }
    }
    scratch.lists_n = n;
    rates.sigma_max = 0;
    for (int blk = 0; blk < bands; ++blk) rates.sigma_max = std::max(rates.sigma_max, band_sigma[blk]);
  }

 private:
  // One band of the pair loop: the sources of lines [line_start[blk], line_start[blk + 1])
  // with their partners after them in cell order. Returns the band's largest sigma (Courant).
  // Its own function, rather than the body of the parallel loop, so that it
  // can be compiled three times: for the baseline instruction set, for AVX2
  // and for AVX-512.
  template <bool kAvx2>
  __attribute__((always_inline)) inline Real sweep_band_impl(const Sweep& c, int blk) const {
    const SourceParticles& src = c.src;
    const std::size_t n = c.n;
    const std::size_t* band_begin = c.band_begin;
    PairSums* const ACC = c.acc;
    Vec2* const AX = c.ax;
    const PairSettings& s = c.s;
    const Real inv_wdx = 1.0 / kernel_.W(s.dx);
    const Real eta2 = 0.01 * s.h * s.h;
    // Pairs of the lists beyond the support (within the Verlet skin) add
    // exact zeros (F = W = 0 there) but must not count for the Courant limit.
    const Real supp2 = kernel_.support() * kernel_.support();
    const Real r2_floor = 1e-12 * s.h * s.h;
    const Real diff_k = 2.0 * s.delta * s.h * s.sound_speed;
    // rho^H_a - rho^H_b = (rho0 / c_s^2) g . r_ab: the hydrostatic density difference (linearised EOS).
    const Real hgy = s.rho0 / (s.sound_speed * s.sound_speed) * s.g.y;
    const Real hgz = s.rho0 / (s.sound_speed * s.sound_speed) * s.g.z;
    const bool need_w = s.xsph || s.tensile, xsph = s.xsph, tensile = s.tensile, diffusion = diff_k != 0.0;
    const TensileWeights tw = tensile_weights(tensile, s.tensile_form);
    const Real xsph_k = s.xsph ? 2.0 * s.xsph_eps : 0.0;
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
    const std::size_t a0 = band_begin[blk], a1 = band_begin[blk + 1];
    PartnerLists& L = c.lists[blk];
    if (!c.reuse) search_band<kAvx2>(c, blk);
    Real sig = 0;
    // The partner's slot: its own band, or the halo.
    auto slot = [&](std::size_t b) { return b < a1 ? b : b + n; };

    // Fluid-fluid pairs, nearly all the work: the band's pairs in chunks of
    // up to kChunk (whole particles, a particle with more partners split),
    // each chunk's pair terms computed in one loop over its pairs without
    // branches or stores to shared memory, which the compiler vectorises
    // (long runs: no per-particle loop start, remainder or reduction), then
    // scattered, particle by particle, to the partners (scalar) and summed
    // for the particle. The chunks follow from the kept lists alone, so a
    // search and a reuse of its lists give the same sums bit for bit. Every
    // fluid particle has the same mass (FluidSources::m):
    // m_a = m_b, and a's terms are minus b's where they differ only by it.
    const std::uint32_t* FL = L.fluid.data();
    const std::uint32_t* FB = L.fluid_begin.data();
    const std::size_t pairs = FB[a1 - a0];
    const Real m = pairs ? M[FL[0]] : 0.0;
    // a's values per pair of the chunk (filled particle by particle), and the pair results.
    constexpr int kRoom = kChunk + 4;
    alignas(32) Real qy[kRoom], qz[kRoom], qvy[kRoom], qvz[kRoom], qrho[kRoom], qirho[kRoom], qpor[kRoom], qten[kRoom];
    alignas(32) Real pay[kChunk], paz[kChunk], pdrho[kChunk], odrho[kChunk], psig[kChunk], pxy[kChunk], pxz[kChunk];
    struct Piece {
      std::uint32_t la, k0, k1;  // particle a0 + la owns the chunk's pairs [k0, k1)
    };
    Piece piece[kChunk];
    // with_w: std::true_type where XSPH or the tensile correction need W
    // (scene options), so that the common case computes no W at all;
    // with_d likewise where the density diffusion is on (delta > 0), so that
    // a run without it neither gathers 1/rho_b nor computes its zeros.
    auto fluid_terms = [&](auto with_w, auto with_d, const std::uint32_t* list, int count)
                           __attribute__((always_inline)) {
      constexpr bool kW = decltype(with_w)::value, kD = decltype(with_d)::value;
      for (int k = 0; k < count; ++k) {
        const std::size_t b = list[k];
        const Real dy = qy[k] - Y[b], dz = qz[k] - Z[b];
        const Real r2 = dy * dy + dz * dz;
        const Real dvy = qvy[k] - VY[b], dvz = qvz[k] - VZ[b];
        const Real vr = dvy * dy + dvz * dz;
        const Real rhoa = qrho[k], rhob = RHO[b], pa = qpor[k], pb = POR[b];
        // One division per pair (the divider is the vectorised loop's
        // slowest unit): x = 1/(r^2 (r^2 + eta^2) D_ab) gives the viscosity's
        // 1/((r^2 + eta^2) D_ab), 1/(r^2 + eta^2) and 1/r = r / r^2. r^2 is
        // kept away from 0 there (coincident particles: r_ab = 0, no force).
        const Real r2c = std::max(r2, r2_floor);
        const Real r = std::sqrt(r2c);
        const Real r2e = r2 + eta2, D = Viscosity::density_factor(rhoa, rhob);
        const Real x = 1.0 / (r2c * r2e * D);
        const Real inv_r2e_d = x * r2c, inv_r2e = inv_r2e_d * D;
        const Real F = kernel_.F(r, r * (x * r2e * D));
        const Real cont = m * vr * F;  // continuity: drho_a += m_b v_ab.r_ab F, drho_b likewise
        psig[k] = r2 < supp2 ? std::abs(vr) * inv_r2e : 0.0;
        Real pterm = pa + pb + visc_.Pi(vr, inv_r2e_d);
        Real w = 0;
        if constexpr (kW) {
          w = kernel_.W(r);
          pterm += tensile_pair_term(tw, qten[k], TEN[b], pa, pb, w * inv_wdx);  // 0 when off
        }
        const Real cm = m * pterm * F;
        if constexpr (kD) {  // density diffusion
          const Real rhoT = (rhoa - rhob) - (hgy * dy + hgz * dz);
          const Real d = m * diff_k * rhoT * r2 * F * inv_r2e;
          odrho[k] = cont + d * IRHO[b];
          pdrho[k] = cont - d * qirho[k];
        } else {
          odrho[k] = cont;
          pdrho[k] = cont;
        }
        pay[k] = cm * dy;  // b's; a's is minus it
        paz[k] = cm * dz;
        if constexpr (kW) {
          const Real cx = m * xsph_k * w / (rhoa + rhob);  // xsph_k = 0 when XSPH is off
          pxy[k] = cx * dvy;
          pxz[k] = cx * dvz;
        }
      }
    };
    for (std::size_t k = 0, la = 0; k < pairs;) {
      // The chunk: pairs [k, k + count) of the band's list.
      const std::uint32_t* list = FL + k;
      int count = 0, pieces = 0;
      while (count < kChunk && k < pairs) {
        while (FB[la + 1] <= k) ++la;
        const std::size_t stop = std::min<std::size_t>(FB[la + 1], k + static_cast<std::size_t>(kChunk - count));
        const int len = static_cast<int>(stop - k);
        const std::size_t a = a0 + la;
        const Real ya = Y[a], za = Z[a], vya = VY[a], vza = VZ[a], rhoa = RHO[a], irhoa = IRHO[a], pa = POR[a],
                   ta = TEN[a];
        // In whole groups of 4 (one vector store each; the arrays have room
        // past kChunk, and the next piece overwrites the excess).
        for (int j = count; j < count + len; j += 4)
          for (int u = j; u < j + 4; ++u) {
            qy[u] = ya, qz[u] = za, qvy[u] = vya, qvz[u] = vza;
            qrho[u] = rhoa, qirho[u] = irhoa, qpor[u] = pa, qten[u] = ta;
          }
        piece[pieces++] = {static_cast<std::uint32_t>(la), static_cast<std::uint32_t>(count),
                           static_cast<std::uint32_t>(count + len)};
        count += len;
        k = stop;
      }
      if (need_w && diffusion)
        fluid_terms(std::true_type{}, std::true_type{}, list, count);
      else if (need_w)
        fluid_terms(std::true_type{}, std::false_type{}, list, count);
      else if (diffusion)
        fluid_terms(std::false_type{}, std::true_type{}, list, count);
      else
        fluid_terms(std::false_type{}, std::false_type{}, list, count);
      // with_xsph: std::true_type where XSPH is on (its sums in the same pass).
      auto scatter = [&](auto with_xsph) __attribute__((always_inline)) {
        constexpr bool kX = decltype(with_xsph)::value;
        for (int q = 0; q < pieces; ++q) {
          const Piece& pc = piece[q];
          // Pairs two at a time, the particle's own sums and the Courant
          // maximum in two partial results each (even and odd pairs), so
          // that each is two dependency chains of additions, not one
          // (3-6 % faster on the peer case, docs/sph.md "Measured: issue 15,
          // an AVX-512 build").
          struct Own {
            Real ay, az, drho, xy, xz, sig;
          };
          Own e{0, 0, 0, 0, 0, sig}, o{0, 0, 0, 0, 0, sig};  // even and odd pairs
          // Pair j to its partner's sums and to the particle's partial sums s.
          auto pair = [&](std::uint32_t j, Own& s) __attribute__((always_inline)) {
            const std::size_t to = slot(list[j]);
            PairSums& t = ACC[to];
            t.ay += pay[j];
            t.az += paz[j];
            t.drho += pdrho[j];
            s.ay -= pay[j];
            s.az -= paz[j];
            s.drho += odrho[j];
            // Scalar: with NaNs kept (no -ffinite-math-only) a max does not vectorise.
            s.sig = psig[j] > s.sig ? psig[j] : s.sig;
            if constexpr (kX) {
              AX[to].y += pxy[j];
              AX[to].z += pxz[j];
              s.xy -= pxy[j];
              s.xz -= pxz[j];
            }
          };
          std::uint32_t j = pc.k0;
          for (; j + 1 < pc.k1; j += 2) pair(j, e), pair(j + 1, o);
          e.ay += o.ay, e.az += o.az, e.drho += o.drho, e.xy += o.xy, e.xz += o.xz;
          e.sig = o.sig > e.sig ? o.sig : e.sig;
          if (j < pc.k1) pair(j, e);  // an odd last pair
          sig = e.sig;
          PairSums& own = ACC[a0 + pc.la];
          own.ay += e.ay;
          own.az += e.az;
          own.drho += e.drho;
          if constexpr (kX) {
            AX[a0 + pc.la].y += e.xy;
            AX[a0 + pc.la].z += e.xz;
          }
        }
      };
      if (xsph)
        scatter(std::true_type{});
      else
        scatter(std::false_type{});
    }

    // Fluid with a ghost or a boundary particle (either may be a): pressure
    // and continuity for the fluid particle; a boundary particle integrates
    // its density. No viscosity (free-slip walls), no diffusion, no XSPH.
    // Scalar, particle by particle (a tenth of the pairs or fewer).
    const std::uint32_t* WL = L.wall.data();
    const std::uint32_t* WB = L.wall_begin.data();
    for (std::size_t a = a0; a < a1; ++a) {
      const std::size_t la = a - a0;
      if (WB[la + 1] == WB[la]) continue;
      const SourceKind ka = KIND[a];
      const bool fa = ka == SourceKind::Fluid;
      const Real ya = Y[a], za = Z[a], vya = VY[a], vza = VZ[a];
      const Real pa = POR[a], ta = TEN[a], ma = M[a];
      Real ay = 0, az = 0, drho = 0;
      for (std::uint32_t k = WB[la]; k < WB[la + 1]; ++k) {
        const std::size_t b = WL[k];
        const SourceKind kb = KIND[b];
        const Real dy = ya - Y[b], dz = za - Z[b];
        const Real r2 = dy * dy + dz * dz;
        const Real r = std::sqrt(r2);
        const Real F = kernel_.F(r);
        const Real dvy = vya - VY[b], dvz = vza - VZ[b];
        const Real vr = dvy * dy + dvz * dz;
        const Real mb = M[b];
        const Real cont = vr * F;
        const Real sg = r2 < supp2 ? std::abs(vr) / (r2 + eta2) : 0.0;
        sig = sg > sig ? sg : sig;
        const bool boundary_partner = (fa ? kb : ka) == SourceKind::Boundary;
        Real pterm = pa + POR[b];
        if (tensile) pterm += tensile_pair_term(tw, ta, TEN[b], pa, POR[b], kernel_.W(r) * inv_wdx);
        const Real cc = pterm * F;
        PairSums& t = ACC[slot(b)];
        if (fa) {
          drho += mb * cont;
          ay -= mb * cc * dy;
          az -= mb * cc * dz;
          if (boundary_partner) t.drho += ma * cont;
        } else {
          t.drho += ma * cont;
          t.ay += ma * cc * dy;
          t.az += ma * cc * dz;
          if (boundary_partner) drho += mb * cont;
        }
      }
      ACC[a].ay += ay;
      ACC[a].az += az;
      ACC[a].drho += drho;
    }
    return sig;
  }

  // The neighbour search of one band: for each source a of the band, its
  // partners b > a within the search radius (the support plus the Verlet
  // skin) at the search positions, in cell order: fluid partners of a
  // fluid particle to L.fluid, the mixed fluid-wall pairs to L.wall
  // (wall-wall pairs do nothing and are dropped). Two lists so that the
  // fluid-fluid pass has no branch on the particle kinds.
  template <bool kAvx2>
  __attribute__((always_inline)) inline void search_band(const Sweep& c, int blk) const {
    const SourceParticles& src = c.src;
    const CellList& cells = c.cells;
    const Real radius = search_radius(c.s);
    const Real supp2 = radius * radius;
    const Real* Y = c.search_y;
    const Real* Z = c.search_z;
    const SourceKind* KIND = src.kind.data();
    const std::size_t a0 = c.band_begin[blk], a1 = c.band_begin[blk + 1];
    PartnerLists& L = c.lists[blk];
    L.clear(a1 - a0);
    std::uint32_t fluid_list[kChunk], wall_list[kChunk];
    for (std::size_t a = a0; a < a1; ++a) {
      const bool fa = KIND[a] == SourceKind::Fluid;
      const Real ya = Y[a], za = Z[a];
      int c0, c1, l0, l1;
      cells.stencil(ya, za, c0, c1, l0, l1);
      int nf = 0, nw = 0;
      auto keep = [&]() __attribute__((always_inline)) {
        L.fluid.insert(L.fluid.end(), fluid_list, fluid_list + nf);
        L.wall.insert(L.wall.end(), wall_list, wall_list + nw);
        nf = nw = 0;
      };
      L.fluid_begin[a - a0] = static_cast<std::uint32_t>(L.fluid.size());
      L.wall_begin[a - a0] = static_cast<std::uint32_t>(L.wall.size());
      // Lines before the particle's own hold only b < a; a line at a time, in
      // pieces that fit the lists.
      for (int line = std::max(l0, cells.line_of(ya, za)); line <= l1; ++line) {
        std::size_t b = std::max(cells.line_begin(c0, line), a + 1);
        const std::size_t e = cells.line_end(c1, line);
        while (b < e) {
          const std::size_t room = static_cast<std::size_t>(kChunk - std::max(nf, nw));
          if (room == 0) {
            keep();
            continue;
          }
          const std::size_t stop = std::min(e, b + room);
          if (fa) {
#ifdef SLOSH_SPH_AVX2
            if constexpr (kAvx2)
              collect_for_fluid_avx2(Y, Z, KIND, b, stop, ya, za, supp2, fluid_list, nf, wall_list, nw);
            else
#endif
              collect_for_fluid(Y, Z, KIND, b, stop, ya, za, supp2, fluid_list, nf, wall_list, nw);
          } else
            collect_for_wall(Y, Z, KIND, b, stop, ya, za, supp2, wall_list, nw);
          b = stop;
        }
      }
      keep();
    }
    L.fluid_begin[a1 - a0] = static_cast<std::uint32_t>(L.fluid.size());
    L.wall_begin[a1 - a0] = static_cast<std::uint32_t>(L.wall.size());
  }
  Real search_radius(const PairSettings& s) const { return std::max(s.search_radius, kernel_.support()); }
  Real sweep_band(const Sweep& c, int blk) const { return sweep_band_impl<false>(c, blk); }
#ifdef SLOSH_SPH_AVX2
  // The same band compiled for AVX2 and FMA (four pairs per instruction;
  // hardware gathers only with SLOSH_SPH_GATHERS, docs/sph.md "Performance
  // and determinism"), run where the processor has them (checked once, in the
  // constructor): the build stays portable to any x86-64. Its sums differ
  // from the baseline's in the last bits (other lane split, fused multiply-adds).
  __attribute__((target("avx2,fma"))) Real sweep_band_avx2(const Sweep& c, int blk) const {
    return sweep_band_impl<true>(c, blk);
  }
  // And for AVX-512 (eight pairs per instruction, and 32 vector registers,
  // so that the pair terms with W, the tensile term and XSPH no longer spill
  // to the stack), where the processor has AVX-512 F, VL and DQ. The
  // neighbour search stays the AVX2 one (four candidates suffice there).
#if defined(__clang__)
#define SLOSH_SPH_AVX512_TARGET "avx512f,avx512vl,avx512dq,avx2,fma"
#else
#define SLOSH_SPH_AVX512_TARGET "avx512f,avx512vl,avx512dq,avx2,fma,prefer-vector-width=512"
#endif
  __attribute__((target(SLOSH_SPH_AVX512_TARGET))) Real sweep_band_avx512(const Sweep& c, int blk) const {
    return sweep_band_impl<true>(c, blk);
  }
#undef SLOSH_SPH_AVX512_TARGET
#endif

 private:
  // Candidates b in [b, e) within the support of a at (ya, za), appended to
  // the lists branch-free (each candidate is written, the count advances only
  // for a hit). Small functions of their own, so that this innermost loop
  // keeps its pointers in registers.
  // A fluid particle: fluid partners to fl, wall partners to wl.
  static void collect_for_fluid(const Real* __restrict Y, const Real* __restrict Z, const SourceKind* KIND,
                                std::size_t b, std::size_t e, Real ya, Real za, Real supp2,
                                std::uint32_t* __restrict fl, int& nf_out, std::uint32_t* __restrict wl,
                                int& nw_out) {
    int nf = nf_out, nw = nw_out;
    for (; b < e; ++b) {
      const Real dy = ya - Y[b], dz = za - Z[b];
      const int near = dy * dy + dz * dz < supp2;
      const int fb = KIND[b] == SourceKind::Fluid;
      fl[nf] = static_cast<std::uint32_t>(b);
      wl[nw] = static_cast<std::uint32_t>(b);
      nf += near & fb;
      nw += near & (fb ^ 1);
    }
    nf_out = nf, nw_out = nw;
  }
#ifdef SLOSH_SPH_AVX2
  // collect_for_fluid with AVX2, four candidates at a time: the distance test
  // and the kinds give two 4-bit masks, and a byte shuffle per mask packs the
  // chosen candidates' indices to the front of the lists (a 16-byte store,
  // of which the count advances past the chosen ones only). The same
  // partners in the same order as the scalar loop.
  __attribute__((target("avx2,fma"))) static void collect_for_fluid_avx2(
      const Real* __restrict Y, const Real* __restrict Z, const SourceKind* KIND, std::size_t b, std::size_t e,
      Real ya, Real za, Real supp2, std::uint32_t* __restrict fl, int& nf_out, std::uint32_t* __restrict wl,
      int& nw_out) {
    static const CompressTable table;
    int nf = nf_out, nw = nw_out;
    const __m256d vya = _mm256_set1_pd(ya), vza = _mm256_set1_pd(za), vs = _mm256_set1_pd(supp2);
    const __m128i lanes = _mm_setr_epi32(0, 1, 2, 3), zero = _mm_setzero_si128();
    for (; b + 4 <= e; b += 4) {
      const __m256d dy = _mm256_sub_pd(vya, _mm256_loadu_pd(Y + b));
      const __m256d dz = _mm256_sub_pd(vza, _mm256_loadu_pd(Z + b));
      const __m256d d2 = _mm256_fmadd_pd(dz, dz, _mm256_mul_pd(dy, dy));
      const int near = _mm256_movemask_pd(_mm256_cmp_pd(d2, vs, _CMP_LT_OQ));
      std::int32_t k4;
      std::memcpy(&k4, KIND + b, 4);
      const int fluid = _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_cvtsi32_si128(k4), zero)) & 0xf;
      const int mf = near & fluid, mw = near & ~fluid & 0xf;
      const __m128i idx = _mm_add_epi32(_mm_set1_epi32(static_cast<int>(b)), lanes);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(fl + nf), _mm_shuffle_epi8(idx, table.mask[mf]));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(wl + nw), _mm_shuffle_epi8(idx, table.mask[mw]));
      nf += __builtin_popcount(static_cast<unsigned>(mf));
      nw += __builtin_popcount(static_cast<unsigned>(mw));
    }
    nf_out = nf, nw_out = nw;
    collect_for_fluid(Y, Z, KIND, b, e, ya, za, supp2, fl, nf_out, wl, nw_out);  // the last 0-3
  }
  // For each 4-bit mask, the byte shuffle that moves the chosen 32-bit lanes to the front.
  struct CompressTable {
    __m128i mask[16];
    CompressTable() {
      for (int m = 0; m < 16; ++m) {
        alignas(16) std::uint8_t bytes[16];
        int out = 0;
        for (int lane = 0; lane < 4; ++lane)
          if (m >> lane & 1)
            for (int k = 0; k < 4; ++k) bytes[out++] = static_cast<std::uint8_t>(4 * lane + k);
        while (out < 16) bytes[out++] = 0x80;  // zero (never counted)
        std::memcpy(&mask[m], bytes, 16);
      }
    }
  };
#endif
  // A wall particle: only its fluid partners, to wl (wall-wall pairs do nothing).
  static void collect_for_wall(const Real* __restrict Y, const Real* __restrict Z, const SourceKind* KIND,
                               std::size_t b, std::size_t e, Real ya, Real za, Real supp2,
                               std::uint32_t* __restrict wl, int& nw_out) {
    int nw = nw_out;
    for (; b < e; ++b) {
      const Real dy = ya - Y[b], dz = za - Z[b];
      wl[nw] = static_cast<std::uint32_t>(b);
      nw += (dy * dy + dz * dz < supp2) & (KIND[b] == SourceKind::Fluid);
    }
    nw_out = nw;
  }

  static constexpr int kChunk = 128;  // pairs per vectorised chunk (its arrays stay in L1)
  enum class Isa { Baseline, Avx2, Avx512 };
  // The best build this processor runs, unless the environment asks for a
  // lesser one (to compare results bit for bit with another machine):
  // SLOSH_SPH_ISA=baseline|avx2|avx512, or SLOSH_SPH_BASELINE=1 (baseline).
  static Isa pick_isa() {
#ifdef SLOSH_SPH_AVX2
    const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                        __builtin_cpu_supports("avx512dq");
    if (const char* e = std::getenv("SLOSH_SPH_BASELINE"); e && *e && std::string(e) != "0") return Isa::Baseline;
    if (const char* e = std::getenv("SLOSH_SPH_ISA"); e && *e) {
      const std::string want(e);
      if (want == "baseline") return Isa::Baseline;
      if (want != "avx2" && want != "avx512")
        throw SceneError("environment variable SLOSH_SPH_ISA: '" + want + "' is not one of baseline, avx2, avx512");
      if (!(want == "avx2" ? avx2 : avx512))
        throw SceneError("environment variable SLOSH_SPH_ISA: this processor cannot run the " + want + " build");
      return want == "avx2" ? Isa::Avx2 : Isa::Avx512;
    }
    return avx512 ? Isa::Avx512 : avx2 ? Isa::Avx2 : Isa::Baseline;
#else
    if (const char* e = std::getenv("SLOSH_SPH_ISA"); e && *e && std::string(e) != "baseline")
      throw SceneError("environment variable SLOSH_SPH_ISA: this build has only the baseline pair loop");
    return Isa::Baseline;
#endif
  }
  Kernel kernel_;
  Viscosity visc_;
  Isa isa_;  // the build of the pair loop that runs
};

}  // namespace slosh::sph
