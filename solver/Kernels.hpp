#pragma once
// 2-D smoothing kernels (docs/sph.md "Kernels (option), q = r/h"), one class each. q = r/h.
// W(r) is the kernel; F(r) = (1/r) dW/dr (<= 0; F(r, 1/r) the same, 1/r given), so that
// grad_a W_ab = F(r) r_ab. support() is the radius beyond which W = 0.
// The kernel is a template parameter of the force loop (ForceLoop.hpp), so
// the calls below are inlined: no virtual call per pair.

#include "solver/Types.hpp"

#include <cmath>

namespace slosh::sph {

constexpr Real kPi = 3.14159265358979323846;

/// Cubic B-spline (Monaghan & Lattanzio 1985), support 2h:
///   W = s (1 - 1.5 q^2 + 0.75 q^3)  for 0 <= q < 1,
///   W = s 0.25 (2 - q)^3            for 1 <= q < 2,   s = 10 / (7 pi h^2).
class CubicSplineKernel {
 public:
  static constexpr const char* name = "cubic";
  static constexpr Real support_factor = 2.0;
  explicit CubicSplineKernel(Real h) : h_(h), inv_h_(1.0 / h), s_(10.0 / (7.0 * kPi * h * h)) {}
  Real h() const { return h_; }
  Real support() const { return support_factor * h_; }
  // Both pieces are computed and one selected (no branches), so that the
  // pair loop vectorises; the piece not selected may be infinite, unused.
  Real W(Real r) const {
    const Real q = r * inv_h_;
    const Real t = 2.0 - q;
    const Real inner = s_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const Real outer = s_ * 0.25 * t * t * t;
    return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
  }
  // dW/dq = s (-3 q + 2.25 q^2) for q < 1, -0.75 s (2 - q)^2 for 1 <= q < 2;
  // F = dW/dq / (h^2 q). F(r, inv_r) takes 1/r from the pair loop, which
  // has it from its one division (ForceLoop.hpp), so F costs none.
  Real F(Real r, Real inv_r) const {
    const Real q = r * inv_h_;
    const Real c = s_ * inv_h_ * inv_h_;
    const Real t = 2.0 - q;
    const Real inner = c * (-3.0 + 2.25 * q);
    const Real outer = -0.75 * c * t * t * h_ * inv_r;  // 1/q = h/r
    return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
  }
  Real F(Real r) const { return F(r, 1.0 / r); }

 private:
  Real h_, inv_h_, s_;
};

/// Gaussian truncated at r = 3h and renormalised so that it integrates to 1
/// over its support (docs/sph.md "Kernels (option), q = r/h"):
///   W = (exp(-q^2) - exp(-9)) / (2 pi Int_0^{3h} s (exp(-(s/h)^2) - exp(-9)) ds)
///     = (exp(-q^2) - exp(-9)) / (pi h^2 (1 - 10 exp(-9)))   for q < 3,
/// since Int_0^{3h} s exp(-s^2/h^2) ds = h^2 (1 - e^-9) / 2 and Int_0^{3h} s ds = 9 h^2 / 2.
/// F = -2 exp(-q^2) / (pi h^4 (1 - 10 exp(-9))).
class GaussianKernel {
 public:
  static constexpr const char* name = "gaussian";
  static constexpr Real support_factor = 3.0;
  explicit GaussianKernel(Real h)
      : h_(h), inv_h2_(1.0 / (h * h)), s_(1.0 / (kPi * h * h * (1.0 - 10.0 * std::exp(-9.0)))),
        e9_(std::exp(-9.0)) {}
  Real h() const { return h_; }
  Real support() const { return support_factor * h_; }
  Real W(Real r) const {
    const Real q2 = r * r * inv_h2_;
    return q2 < 9.0 ? s_ * (std::exp(-q2) - e9_) : 0.0;
  }
  Real F(Real r) const {
    const Real q2 = r * r * inv_h2_;
    return q2 < 9.0 ? -2.0 * s_ * inv_h2_ * std::exp(-q2) : 0.0;
  }
  Real F(Real r, Real /*inv_r*/) const { return F(r); }

 private:
  Real h_, inv_h2_, s_, e9_;
};

/// Wendland C2 ("quintic", Wendland 1995; the peer code's default), support 2h:
///   W = s (1 - q/2)^4 (2 q + 1)  for q < 2,   s = 7 / (4 pi h^2);
///   dW/dq = -5 s q (1 - q/2)^3, so F = -5 s (1 - q/2)^3 / h^2.
class WendlandC2Kernel {
 public:
  static constexpr const char* name = "wendland";
  static constexpr Real support_factor = 2.0;
  explicit WendlandC2Kernel(Real h) : h_(h), inv_h_(1.0 / h), s_(7.0 / (4.0 * kPi * h * h)) {}
  Real h() const { return h_; }
  Real support() const { return support_factor * h_; }
  Real W(Real r) const {
    const Real q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const Real t = 1.0 - 0.5 * q;
    const Real t2 = t * t;
    return s_ * t2 * t2 * (2.0 * q + 1.0);
  }
  // Written as a select, not an early return, so that the pair loop vectorises.
  Real F(Real r) const {
    const Real q = r * inv_h_;
    const Real t = 1.0 - 0.5 * q;
    const Real f = -5.0 * s_ * inv_h_ * inv_h_ * t * t * t;
    return q < 2.0 ? f : 0.0;
  }
  Real F(Real r, Real /*inv_r*/) const { return F(r); }

 private:
  Real h_, inv_h_, s_;
};

/// The kernels by scene name (Kernel::name): each is instantiated in the pair
/// loop with every viscosity (ForceRegistry.cpp). A kernel has no keys of its own.
using KernelTypes = TypeList<CubicSplineKernel, GaussianKernel, WendlandC2Kernel>;

}  // namespace slosh::sph
