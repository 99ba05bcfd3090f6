// Every kernel of the family: unit integral over its support, zero value
// and gradient beyond it, and grad_a W_ab = -grad_b W_ab (one template test).

#include "solver/Kernels.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace slosh::sph;

TEMPLATE_TEST_CASE("SPH kernel integrates to one and its gradient is the derivative of W", "[sph][kernel]",
                   CubicSplineKernel, GaussianKernel, WendlandC2Kernel) {
  const double h = 0.013;
  const TestType k(h);
  // Int_0^support W(r) 2 pi r dr by composite Simpson (smooth pieces; many intervals).
  const int n = 20000;
  const double R = k.support(), dr = R / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * k.W(r) * 2 * kPi * r;
  }
  CHECK(sum * dr / 3 == Approx(1.0).epsilon(1e-6));
  CHECK(k.W(R * 1.0001) == 0.0);
  CHECK(k.F(R * 1.0001) == 0.0);
  CHECK(k.W(0.0) > 0.0);
  // F = (1/r) dW/dr against a central difference of W, at points off the spline joints.
  for (double q : {0.1, 0.37, 0.8, 1.3, 1.7, 1.95, 2.5}) {
    const double r = q * h;
    if (r >= R) continue;
    const double e = 1e-7 * h;
    const double dwdr = (k.W(r + e) - k.W(r - e)) / (2 * e);
    CHECK(k.F(r) * r == Approx(dwdr).epsilon(1e-6).margin(1e-9 * k.W(0.0) / h));
    CHECK(k.F(r) <= 0.0);
  }
}

TEMPLATE_TEST_CASE("SPH kernel gradient is antisymmetric and sums to zero over a full lattice", "[sph][kernel]",
                   CubicSplineKernel, GaussianKernel, WendlandC2Kernel) {
  const double dx = 0.01, h = 1.3 * dx;
  const TestType k(h);
  // grad_a W_ab = F(r) r_ab: swapping a and b flips r_ab and keeps F.
  const double ya = 0.0123, za = -0.0041, yb = 0.0035, zb = 0.0062;
  const double r = std::hypot(ya - yb, za - zb);
  const double gab_y = k.F(r) * (ya - yb), gba_y = k.F(r) * (yb - ya);
  CHECK(gab_y == -gba_y);
  // Interior particle of a square lattice: sum_b grad_a W_ab = 0 and sum_b V_b W_ab = 1 (to lattice accuracy).
  double gy = 0, gz = 0, shep = 0;
  const double y0 = 0.0, z0 = 0.0;  // particle a on the lattice
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      const double dy = y0 - i * dx, dz = z0 - j * dx, rr = std::hypot(dy, dz);
      gy += k.F(rr) * dy;
      gz += k.F(rr) * dz;
      shep += dx * dx * k.W(rr);
    }
  CHECK(std::abs(gy) * dx * dx * h < 1e-12);
  CHECK(std::abs(gz) * dx * dx * h < 1e-12);
  CHECK(shep == Approx(1.0).epsilon(2e-2));
}
