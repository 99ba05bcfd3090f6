// Is a cluster-pair (or cell-range) pair loop worth building for slosh's 2-D SPH?
// A stand-alone microbenchmark (not part of the build), docs/sph.md "Since (9ac6766)".
//
// 3200 particles on a square lattice (dx = 1, jitter +-0.1 dx), h = 1.29 dx
// (the barge tank's), cubic spline, support 2h, sorted by cells of the
// support in rows (as solver/CellList). The pair terms are a subset of the
// solver's fluid pair (continuity, pressure, Monaghan viscosity, one division
// and one square root per pair; no XSPH, tensile term or diffusion).
//   list:        the shipped design (solver/ForceLoop.hpp): half partner lists,
//                chunks of 128 pairs with the target's values copied per pair,
//                the pair terms vectorised with the partners' values loaded
//                per lane, then a scalar scatter to the partners;
//   list, terms: the same without the scatter;
//   contiguous:  the same terms with partners b = j + 1000 (consecutive):
//                the arithmetic with no per-lane loads, the floor of any layout
//                that loads partners as whole vectors;
//   range:       no lists: each particle's candidates, the contiguous index
//                range of each stencil row, evaluated masked (r < 2h) with
//                vector read-modify-writes of the partners' sums (clusters of 1
//                by N, the simplest whole-vector layout);
//   single precision: list, terms only and contiguous with the pair's
//                differences taken in double and the rest in float (16 lanes).
// And how many pairs a cluster layout evaluates per real pair: clusters of 4 or
// 8 consecutive sorted particles, every pair of two clusters whose bounding
// boxes lie within the support.
//
// g++ -O3 -ffast-math -fno-finite-math-only -march=native -mprefer-vector-width=512 -fopenmp-simd -std=c++17 pair_layouts.cpp -o pair_layouts
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>
#include <cstring>

using Real = double;
namespace {

// 1/sqrt(x) for normal x > 0 without the divider: a bit-level first guess
// (relative error < 3.5 %) and four Newton steps (y <- y (3/2 - x/2 y^2)),
// each squaring the error: 3.5e-2, 1.8e-3, 5e-6, 4e-11, below rounding.
inline Real rsqrt_nr(Real x) {
  std::uint64_t i;
  std::memcpy(&i, &x, 8);
  i = 0x5FE6EB50C7B537A9ull - (i >> 1);
  Real y;
  std::memcpy(&y, &i, 8);
  const Real hx = 0.5 * x;
  y = y * (1.5 - hx * y * y);
  y = y * (1.5 - hx * y * y);
  y = y * (1.5 - hx * y * y);
  y = y * (1.5 - hx * y * y);
  return y;
}
inline Real rcp_nr(Real x) {
  std::uint64_t i;
  std::memcpy(&i, &x, 8);
  i = 0x7FDE623822FC16E6ull - i;
  Real y;
  std::memcpy(&y, &i, 8);
  for (int k = 0; k < 4; ++k) y = y * (2.0 - x * y);
  return y;
}
const int kNy = 80, kNz = 40;
const Real kH = 1.29, kSupp = 2 * kH, kEta2 = 0.01 * kH * kH, kVisc = -2 * 0.01 * 10 * kH, kMass = 1;
const Real kS = 10.0 / (7 * M_PI * kH * kH), kInvH = 1 / kH, kC = kS * kInvH * kInvH;

struct Particles {
  std::vector<Real> y, z, vy, vz, rho, por;
  std::vector<std::size_t> cell_begin;  // cell (cy, cz) at cz * ncy + cy
  int ncy = 0, ncz = 0;
  std::size_t n = 0;
};

Particles lattice(Real cell) {
  Particles p;
  std::mt19937 g(1);
  std::uniform_real_distribution<Real> u(-0.1, 0.1);
  p.ncy = int(kNy / cell) + 1, p.ncz = int(kNz / cell) + 1;
  struct Q { Real y, z; int c; };
  std::vector<Q> q;
  for (int i = 0; i < kNy; i++)
    for (int j = 0; j < kNz; j++) {
      const Real y = i + 0.5 + u(g), z = j + 0.5 + u(g);
      q.push_back({y, z, int(z / cell) * p.ncy + int(y / cell)});
    }
  std::stable_sort(q.begin(), q.end(), [](const Q& a, const Q& b) { return a.c < b.c; });
  p.n = q.size();
  p.cell_begin.assign(p.ncy * p.ncz + 1, 0);
  for (auto& e : q) p.cell_begin[e.c + 1]++;
  for (int c = 0; c < p.ncy * p.ncz; c++) p.cell_begin[c + 1] += p.cell_begin[c];
  for (auto& e : q) {
    const Real rho = 1000 * (1 + 0.01 * u(g));
    p.y.push_back(e.y), p.z.push_back(e.z), p.vy.push_back(u(g)), p.vz.push_back(u(g));
    p.rho.push_back(rho), p.por.push_back(100 * (rho - 1000) / (rho * rho) + 1e-3);
  }
  return p;
}

// The candidates of a in row `row`: [b0, b1), b > a.
inline void row_range(const Particles& p, std::size_t a, int row, std::size_t& b0, std::size_t& b1) {
  const int cy = int(p.y[a] / kSupp);
  b0 = std::max(p.cell_begin[row * p.ncy + std::max(cy - 1, 0)], a + 1);
  b1 = p.cell_begin[row * p.ncy + std::min(cy + 1, p.ncy - 1) + 1];
}

struct Lists { std::vector<std::uint32_t> b, begin; };
Lists half_lists(const Particles& p) {
  Lists L;
  L.begin.assign(p.n + 1, 0);
  for (std::size_t a = 0; a < p.n; a++) {
    L.begin[a] = L.b.size();
    const int cz = int(p.z[a] / kSupp);
    for (int row = cz; row <= std::min(cz + 1, p.ncz - 1); row++) {
      std::size_t b0, b1;
      row_range(p, a, row, b0, b1);
      for (std::size_t b = b0; b < b1; b++) {
        const Real dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
        if (dy * dy + dz * dz < kSupp * kSupp) L.b.push_back(b);
      }
    }
  }
  L.begin[p.n] = L.b.size();
  return L;
}

struct Sums { std::vector<Real> ay, az, drho; };

// The pair terms of (a, b): b's force per unit mass (a's is minus it) and the continuity term.
#define PAIR_TERMS(YA, ZA, VYA, VZA, RHOA, PORA, B)                                                    \
  const Real dy = (YA) - Y[B], dz = (ZA) - Z[B], r2 = dy * dy + dz * dz;                               \
  const Real dvy = (VYA) - VY[B], dvz = (VZA) - VZ[B], vr = dvy * dy + dvz * dz;                       \
  const Real r2c = std::max(r2, 1e-12), r = std::sqrt(r2c), r2e = r2 + kEta2, D = (RHOA) + RHO[B];   \
  const Real x = 1.0 / (r2c * r2e * D), inv_r2e_d = x * r2c, inv_r = r * (x * r2e * D);              \
  const Real q = r * kInvH, t = 2 - q;                                                                 \
  const Real F = q < 1 ? kC * (-3 + 2.25 * q) : (q < 2 ? -0.75 * kC * t * t * kH * inv_r : 0.0);      \
  const Real pi = kVisc * vr * inv_r2e_d, cm = kMass * ((PORA) + POR[B] + (vr < 0 ? pi : 0.0)) * F;    \
  const Real cont = kMass * vr * F

#define PAIR_TERMS_NR3(YA, ZA, VYA, VZA, RHOA, PORA, B)                                                    \
  const Real dy = (YA) - Y[B], dz = (ZA) - Z[B], r2 = dy * dy + dz * dz;                               \
  const Real dvy = (VYA) - VY[B], dvz = (VZA) - VZ[B], vr = dvy * dy + dvz * dz;                       \
  const Real r2c = std::max(r2, 1e-12), r = std::sqrt(r2c), r2e = r2 + kEta2, D = (RHOA) + RHO[B];   \
  const Real x = rcp_nr(r2c * r2e * D), inv_r2e_d = x * r2c, inv_r = r * (x * r2e * D);              \
  const Real q = r * kInvH, t = 2 - q;                                                                 \
  const Real F = q < 1 ? kC * (-3 + 2.25 * q) : (q < 2 ? -0.75 * kC * t * t * kH * inv_r : 0.0);      \
  const Real pi = kVisc * vr * inv_r2e_d, cm = kMass * ((PORA) + POR[B] + (vr < 0 ? pi : 0.0)) * F;    \
  const Real cont = kMass * vr * F

#define PAIR_TERMS_NR(YA, ZA, VYA, VZA, RHOA, PORA, B)                                                    \
  const Real dy = (YA) - Y[B], dz = (ZA) - Z[B], r2 = dy * dy + dz * dz;                               \
  const Real dvy = (VYA) - VY[B], dvz = (VZA) - VZ[B], vr = dvy * dy + dvz * dz;                       \
  const Real r2c = std::max(r2, 1e-12), yr = rsqrt_nr(r2c), r = r2c * yr, r2e = r2 + kEta2, D = (RHOA) + RHO[B];   \
  const Real wr = rsqrt_nr(r2e * D), x = (yr * wr) * (yr * wr), inv_r2e_d = x * r2c, inv_r = yr;              \
  const Real q = r * kInvH, t = 2 - q;                                                                 \
  const Real F = q < 1 ? kC * (-3 + 2.25 * q) : (q < 2 ? -0.75 * kC * t * t * kH * inv_r : 0.0);      \
  const Real pi = kVisc * vr * inv_r2e_d, cm = kMass * ((PORA) + POR[B] + (vr < 0 ? pi : 0.0)) * F;    \
  const Real cont = kMass * vr * F

#define PAIR_TERMS_NR1(YA, ZA, VYA, VZA, RHOA, PORA, B)                                                    \
  const Real dy = (YA) - Y[B], dz = (ZA) - Z[B], r2 = dy * dy + dz * dz;                               \
  const Real dvy = (VYA) - VY[B], dvz = (VZA) - VZ[B], vr = dvy * dy + dvz * dz;                       \
  const Real r2c = std::max(r2, 1e-12), yr = rsqrt_nr(r2c), r = r2c * yr, r2e = r2 + kEta2, D = (RHOA) + RHO[B];   \
  const Real x = yr * yr / (r2e * D), inv_r2e_d = x * r2c, inv_r = yr;              \
  const Real q = r * kInvH, t = 2 - q;                                                                 \
  const Real F = q < 1 ? kC * (-3 + 2.25 * q) : (q < 2 ? -0.75 * kC * t * t * kH * inv_r : 0.0);      \
  const Real pi = kVisc * vr * inv_r2e_d, cm = kMass * ((PORA) + POR[B] + (vr < 0 ? pi : 0.0)) * F;    \
  const Real cont = kMass * vr * F

#define PAIR_TERMS_NR2(YA, ZA, VYA, VZA, RHOA, PORA, B)                                                    \
  const Real dy = (YA) - Y[B], dz = (ZA) - Z[B], r2 = dy * dy + dz * dz;                               \
  const Real dvy = (VYA) - VY[B], dvz = (VZA) - VZ[B], vr = dvy * dy + dvz * dz;                       \
  const Real r2c = std::max(r2, 1e-12), yr = rsqrt_nr(r2c), r = r2c * yr, r2e = r2 + kEta2, D = (RHOA) + RHO[B];   \
  const Real x = yr * yr * rcp_nr(r2e * D), inv_r2e_d = x * r2c, inv_r = yr;              \
  const Real q = r * kInvH, t = 2 - q;                                                                 \
  const Real F = q < 1 ? kC * (-3 + 2.25 * q) : (q < 2 ? -0.75 * kC * t * t * kH * inv_r : 0.0);      \
  const Real pi = kVisc * vr * inv_r2e_d, cm = kMass * ((PORA) + POR[B] + (vr < 0 ? pi : 0.0)) * F;    \
  const Real cont = kMass * vr * F

enum class Mode { List, ListTerms, Contiguous, FloatTerms, FloatContiguous, NrTerms, Nr1Terms, Nr2Terms, NrList, Nr3Terms, Nr2List, Nr3List };
template <Mode kMode>
__attribute__((noinline)) void list_loop(const Particles& p, const Lists& L, Sums& s) {
  const Real *Y = p.y.data(), *Z = p.z.data(), *VY = p.vy.data(), *VZ = p.vz.data(), *RHO = p.rho.data(),
             *POR = p.por.data();
  Real *AY = s.ay.data(), *AZ = s.az.data(), *AD = s.drho.data();
  constexpr int K = 128;
  alignas(64) Real qy[K], qz[K], qvy[K], qvz[K], qr[K], qp[K], pay[K], paz[K], pd[K];
  struct Piece { std::uint32_t a, k0, k1; } piece[K];
  const std::size_t pairs = L.begin[p.n];
  for (std::size_t k = 0, a = 0; k < pairs;) {
    int count = 0, pieces = 0;
    const std::uint32_t* list = L.b.data() + k;
    while (count < K && k < pairs) {
      while (L.begin[a + 1] <= k) a++;
      const std::size_t stop = std::min<std::size_t>(L.begin[a + 1], k + (K - count));
      const int len = int(stop - k);
      for (int j = 0; j < len; j++)
        qy[count + j] = Y[a], qz[count + j] = Z[a], qvy[count + j] = VY[a], qvz[count + j] = VZ[a],
                   qr[count + j] = RHO[a], qp[count + j] = POR[a];
      piece[pieces++] = {std::uint32_t(a), std::uint32_t(count), std::uint32_t(count + len)};
      count += len, k = stop;
    }
    for (int j = 0; j < count; j++) {
      const std::size_t b = kMode == Mode::Contiguous || kMode == Mode::FloatContiguous ? j + 1000 : list[j];
      if constexpr (kMode == Mode::FloatTerms || kMode == Mode::FloatContiguous) {
        // The differences in double, the rest of the pair in single precision.
        using F32 = float;
        const F32 dy = F32(qy[j] - Y[b]), dz = F32(qz[j] - Z[b]), dvy = F32(qvy[j] - VY[b]), dvz = F32(qvz[j] - VZ[b]);
        const F32 D = F32(qr[j] + RHO[b]), P = F32(qp[j] + POR[b]);
        const F32 r2 = dy * dy + dz * dz, vr = dvy * dy + dvz * dz;
        const F32 r2c = std::max(r2, F32(1e-12)), r = std::sqrt(r2c), r2e = r2 + F32(kEta2);
        const F32 x = F32(1) / (r2c * r2e * D), inv_r2e_d = x * r2c, inv_r = r * (x * r2e * D);
        const F32 q = r * F32(kInvH), t = F32(2) - q;
        const F32 F = q < F32(1) ? F32(kC) * (F32(-3) + F32(2.25) * q)
                                 : (q < F32(2) ? F32(-0.75 * kC) * t * t * F32(kH) * inv_r : F32(0));
        const F32 pi = F32(kVisc) * vr * inv_r2e_d, cm = F32(kMass) * (P + (vr < 0 ? pi : F32(0))) * F;
        pd[j] = F32(kMass) * vr * F, pay[j] = cm * dy, paz[j] = cm * dz;
      } else if constexpr (kMode == Mode::NrTerms || kMode == Mode::NrList) {
        PAIR_TERMS_NR(qy[j], qz[j], qvy[j], qvz[j], qr[j], qp[j], b);
        pd[j] = cont, pay[j] = cm * dy, paz[j] = cm * dz;
      } else if constexpr (kMode == Mode::Nr1Terms) {
        PAIR_TERMS_NR1(qy[j], qz[j], qvy[j], qvz[j], qr[j], qp[j], b);
        pd[j] = cont, pay[j] = cm * dy, paz[j] = cm * dz;
      } else if constexpr (kMode == Mode::Nr3Terms || kMode == Mode::Nr3List) {
        PAIR_TERMS_NR3(qy[j], qz[j], qvy[j], qvz[j], qr[j], qp[j], b);
        pd[j] = cont, pay[j] = cm * dy, paz[j] = cm * dz;
      } else if constexpr (kMode == Mode::Nr2Terms || kMode == Mode::Nr2List) {
        PAIR_TERMS_NR2(qy[j], qz[j], qvy[j], qvz[j], qr[j], qp[j], b);
        pd[j] = cont, pay[j] = cm * dy, paz[j] = cm * dz;
      } else {
        PAIR_TERMS(qy[j], qz[j], qvy[j], qvz[j], qr[j], qp[j], b);
        pd[j] = cont, pay[j] = cm * dy, paz[j] = cm * dz;
      }
    }
    if (kMode != Mode::List && kMode != Mode::NrList && kMode != Mode::Nr2List && kMode != Mode::Nr3List) {  // keep the terms alive (a vectorised sum, not a chain)
      Real sy = 0, sz = 0, sd = 0;
#pragma omp simd reduction(+ : sy, sz, sd)
      for (int j = 0; j < count; j++) sy += pay[j], sz += paz[j], sd += pd[j];
      AY[0] += sy, AZ[0] += sz, AD[0] += sd;
      continue;
    }
    for (int q = 0; q < pieces; q++) {
      Real sy = 0, sz = 0, sd = 0;
      for (std::uint32_t j = piece[q].k0; j < piece[q].k1; j++) {
        const std::size_t b = list[j];
        AY[b] += pay[j], AZ[b] += paz[j], AD[b] += pd[j];
        sy -= pay[j], sz -= paz[j], sd += pd[j];
      }
      AY[piece[q].a] += sy, AZ[piece[q].a] += sz, AD[piece[q].a] += sd;
    }
  }
}

__attribute__((noinline)) void range_loop(const Particles& p, Sums& s) {
  const Real *__restrict Y = p.y.data(), *__restrict Z = p.z.data(), *__restrict VY = p.vy.data(),
                         *__restrict VZ = p.vz.data(), *__restrict RHO = p.rho.data(), *__restrict POR = p.por.data();
  Real *__restrict AY = s.ay.data(), *__restrict AZ = s.az.data(), *__restrict AD = s.drho.data();
  for (std::size_t a = 0; a < p.n; a++) {
    const Real ya = Y[a], za = Z[a], vya = VY[a], vza = VZ[a], ra = RHO[a], pa = POR[a];
    const int cz = int(za / kSupp);
    Real sy = 0, sz = 0, sd = 0;
    for (int row = cz; row <= std::min(cz + 1, p.ncz - 1); row++) {
      std::size_t b0, b1;
      row_range(p, a, row, b0, b1);
#pragma omp simd reduction(+ : sy, sz, sd)
      for (std::size_t b = b0; b < b1; b++) {
        PAIR_TERMS(ya, za, vya, vza, ra, pa, b);
        const Real keep = r2 < kSupp * kSupp ? 1.0 : 0.0;  // masked
        const Real ty = keep * cm * dy, tz = keep * cm * dz, td = keep * cont;
        AY[b] += ty, AZ[b] += tz, AD[b] += td;
        sy -= ty, sz -= tz, sd += td;
      }
    }
    AY[a] += sy, AZ[a] += sz, AD[a] += sd;
  }
}

// Pairs a cluster layout evaluates per real pair.
double cluster_ratio(int C, int sub) {
  const Particles p = lattice(kSupp / sub);
  const std::size_t nc = (p.n + C - 1) / C;
  std::vector<Real> y0(nc, 1e9), y1(nc, -1e9), z0(nc, 1e9), z1(nc, -1e9);
  for (std::size_t i = 0; i < p.n; i++) {
    const std::size_t c = i / C;
    y0[c] = std::min(y0[c], p.y[i]), y1[c] = std::max(y1[c], p.y[i]);
    z0[c] = std::min(z0[c], p.z[i]), z1[c] = std::max(z1[c], p.z[i]);
  }
  long candidates = 0, real = 0;
  for (std::size_t I = 0; I < nc; I++)
    for (std::size_t J = I; J < nc; J++) {
      const Real dy = std::max({0.0, y0[J] - y1[I], y0[I] - y1[J]}), dz = std::max({0.0, z0[J] - z1[I], z0[I] - z1[J]});
      if (dy * dy + dz * dz < kSupp * kSupp) candidates += I == J ? C * (C - 1) / 2 : C * C;
    }
  for (std::size_t a = 0; a < p.n; a++)
    for (std::size_t b = a + 1; b < p.n; b++) {
      const Real dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
      real += dy * dy + dz * dz < kSupp * kSupp;
    }
  return double(candidates) / real;
}
}  // namespace

int main() {
  const Particles p = lattice(kSupp);
  const Lists L = half_lists(p);
  const std::size_t pairs = L.begin[p.n];
  std::size_t candidates = 0;
  for (std::size_t a = 0; a < p.n; a++)
    for (int row = int(p.z[a] / kSupp); row <= std::min(int(p.z[a] / kSupp) + 1, p.ncz - 1); row++) {
      std::size_t b0, b1;
      row_range(p, a, row, b0, b1);
      candidates += b1 > b0 ? b1 - b0 : 0;
    }
  std::printf("%zu particles, %.2f pairs per particle (half lists), %.2f candidates per particle (cell rows)\n", p.n,
              double(pairs) / p.n, double(candidates) / p.n);
  const char* names[] = {"list (shipped design)", "list, terms only", "contiguous partners, terms only",
                         "range (masked cell rows)",
                         "list, terms only, single precision", "contiguous, terms only, single precision",
 "list, terms only, rsqrt NR x2", "list, terms only, rsqrt NR + div", "list, terms only, rsqrt NR + rcp NR", "list (shipped), rsqrt NR x2", "list, terms only, sqrt + rcp NR", "list (shipped), rsqrt NR + rcp NR", "list (shipped), sqrt + rcp NR"};
  Real check[3] = {0, 0, 0};
  for (int v = 0; v < 13; v++) {
    std::vector<double> t;
    Sums s{std::vector<Real>(p.n + 1024), std::vector<Real>(p.n + 1024), std::vector<Real>(p.n + 1024)};
    for (int rep = 0; rep < 9; rep++) {
      std::fill(s.ay.begin(), s.ay.end(), 0.0), std::fill(s.az.begin(), s.az.end(), 0.0),
          std::fill(s.drho.begin(), s.drho.end(), 0.0);
      const auto t0 = std::chrono::steady_clock::now();
      for (int it = 0; it < 200; it++) {
        if (v == 0) list_loop<Mode::List>(p, L, s);
        if (v == 1) list_loop<Mode::ListTerms>(p, L, s);
        if (v == 2) list_loop<Mode::Contiguous>(p, L, s);
        if (v == 3) range_loop(p, s);
        if (v == 4) list_loop<Mode::FloatTerms>(p, L, s);
        if (v == 5) list_loop<Mode::FloatContiguous>(p, L, s);
        if (v == 6) list_loop<Mode::NrTerms>(p, L, s);
        if (v == 7) list_loop<Mode::Nr1Terms>(p, L, s);
        if (v == 8) list_loop<Mode::Nr2Terms>(p, L, s);
        if (v == 9) list_loop<Mode::NrList>(p, L, s);
        if (v == 10) list_loop<Mode::Nr3Terms>(p, L, s);
        if (v == 11) list_loop<Mode::Nr2List>(p, L, s);
        if (v == 12) list_loop<Mode::Nr3List>(p, L, s);
      }
      t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 200);
    }
    std::sort(t.begin(), t.end());
    if (v == 0) check[0] = s.ay[100];
    if (v == 3) check[1] = s.ay[100];
    if (v == 12) check[2] = s.ay[100];
    std::printf("%-40s %8.1f us per sweep, %5.2f ns per real pair (median of 9)\n", names[v], t[4] * 1e6,
                t[4] * 1e9 / pairs);
  }
  std::printf("list and range agree: a_y of particle 100 %.12g and %.12g; list with rsqrt NR %.15g (shipped %.15g)\n", check[0] / 1800, check[1] / 1800, check[2] / 1800, check[0] / 1800);
  for (int sub = 1; sub <= 2; sub++)
    for (int C : {4, 8})
      std::printf("clusters of %d, cells of 2h/%d: %.2f pairs evaluated per real pair\n", C, sub, cluster_ratio(C, sub));
}
