#include "multimodal/ExactInertia.hpp"

#include <gsl/gsl_integration.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace slosh::multimodal {

ExactInertia::ExactInertia(const ModalCoefficients& c, int nodes) : c_(c) {
  const int N = c.modes;
  const int M = nodes > 0 ? nodes : 6 * N + 16;
  const double B = c.tank.breadth;
  std::unique_ptr<gsl_integration_glfixed_table, decltype(&gsl_integration_glfixed_table_free)> table(
      gsl_integration_glfixed_table_alloc(M), gsl_integration_glfixed_table_free);
  if (!table) throw std::runtime_error("ExactInertia: cannot build the Gauss-Legendre table");
  y_.resize(M);
  w_.resize(M);
  for (int q = 0; q < M; ++q) gsl_integration_glfixed_point(-B / 2, B / 2, q, &y_[q], &w_[q], table.get());
  f_.resize(N, M);
  sn_.resize(N, M);
  inv_cosh2_.resize(N);
  for (int n = 0; n < N; ++n) {
    const double ch = std::cosh(c.k[n] * c.tank.depth);
    inv_cosh2_[n] = std::isfinite(ch) ? 1.0 / (ch * ch) : 0.0;
    for (int q = 0; q < M; ++q) {
      f_(n, q) = std::cos(c.k[n] * (y_[q] + B / 2));
      sn_(n, q) = std::sin(c.k[n] * (y_[q] + B / 2));
    }
  }
  Ch_.resize(N, M);
  Sh_.resize(N, M);
  A_.resize(N, N);
  G_.resize(N, N);
  X_.resize(N, N);
  zeta_.resize(M);
  zeta_t_.resize(M);
  Vy_.resize(M);
  Vz_.resize(M);
  r_.resize(N);
  tmp_.resize(N);
  L_.setZero(N, N);
}

void ExactInertia::assemble(const double* beta) const {
  const int N = c_.modes, M = nodes();
  const double rho = c_.tank.rho, h = c_.tank.depth;
  // Free surface at the nodes, then Ch_n, Sh_n there:
  // Ch_n(zeta) = cosh(k zeta) + E sinh(k zeta), Sh_n(zeta) = sinh(k zeta) + E cosh(k zeta).
  zeta_.setZero();
  for (int n = 0; n < N; ++n) zeta_ += beta[n] * f_.row(n).transpose();
  for (int n = 0; n < N; ++n) {
    for (int q = 0; q < M; ++q) {
      const double ep = std::exp(c_.k[n] * zeta_[q]), em = 1.0 / ep;
      const double ch = 0.5 * (ep + em), sh = 0.5 * (ep - em);
      Ch_(n, q) = ch + c_.E[n] * sh;
      Sh_(n, q) = sh + c_.E[n] * ch;
    }
  }
  for (int n = 0; n < N; ++n) {
    const double a = c_.k[n];
    for (int j = 0; j < N; ++j) {
      double s = 0.0;
      for (int q = 0; q < M; ++q) s += w_[q] * f_(n, q) * f_(j, q) * Ch_(n, q);
      G_(n, j) = rho * s;
    }
    for (int k = n; k < N; ++k) {
      const double b = c_.k[k];
      double s = 0.0;
      for (int q = 0; q < M; ++q) {
        // int_0^H cosh(a u) cosh(b u) du and the sinh one, divided by cosh(a h) cosh(b h).
        double Icc, Iss;
        if (k == n) {
          const double H = zeta_[q] + h, sc = Sh_(n, q) * Ch_(n, q) / (2 * a);
          Icc = sc + 0.5 * H * inv_cosh2_[n];
          Iss = sc - 0.5 * H * inv_cosh2_[n];
        } else {
          const double inv = 1.0 / (a * a - b * b);
          Icc = (a * Sh_(n, q) * Ch_(k, q) - b * Ch_(n, q) * Sh_(k, q)) * inv;
          Iss = (a * Ch_(n, q) * Sh_(k, q) - b * Sh_(n, q) * Ch_(k, q)) * inv;
        }
        s += w_[q] * (sn_(n, q) * sn_(k, q) * Icc + f_(n, q) * f_(k, q) * Iss);
      }
      A_(n, k) = A_(k, n) = rho * a * b * s;
    }
  }
  // X = A^-1 G by Cholesky (A is symmetric positive definite: a Gram matrix
  // of independent gradients). Written out so that nothing is allocated.
  const int nn = N;
  for (int j = 0; j < nn; ++j) {
    double d = A_(j, j);
    for (int p = 0; p < j; ++p) d -= L_(j, p) * L_(j, p);
    if (!(d > 0.0)) throw std::runtime_error("ExactInertia: the modal matrix A(beta) is not positive definite");
    L_(j, j) = std::sqrt(d);
    for (int i = j + 1; i < nn; ++i) {
      double s = A_(i, j);
      for (int p = 0; p < j; ++p) s -= L_(i, p) * L_(j, p);
      L_(i, j) = s / L_(j, j);
    }
  }
  for (int col = 0; col < nn; ++col) {
    for (int i = 0; i < nn; ++i) {  // L y = G(:, col)
      double s = G_(i, col);
      for (int p = 0; p < i; ++p) s -= L_(i, p) * X_(p, col);
      X_(i, col) = s / L_(i, i);
    }
    for (int i = nn - 1; i >= 0; --i) {  // L^T x = y
      double s = X_(i, col);
      for (int p = i + 1; p < nn; ++p) s -= L_(p, i) * X_(p, col);
      X_(i, col) = s / L_(i, i);
    }
  }
}

void ExactInertia::product_GtX(Eigen::Ref<Eigen::MatrixXd> m) const {
  const int N = c_.modes;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      double s = 0.0;
      for (int n = 0; n < N; ++n) s += G_(n, i) * X_(n, j);
      m(i, j) = s;
    }
}

void ExactInertia::inertia_matrix(const double* beta, Eigen::Ref<Eigen::MatrixXd> m) const {
  assemble(beta);
  product_GtX(m);
}

void ExactInertia::evaluate(const double* beta, const double* v, Eigen::Ref<Eigen::MatrixXd> mass,
                            Eigen::Ref<Eigen::VectorXd> force) const {
  const int N = c_.modes, M = nodes();
  const double rho = c_.tank.rho;
  assemble(beta);
  product_GtX(mass);
  // r = X beta' (the potential amplitudes R_n), zeta_t at the nodes.
  for (int n = 0; n < N; ++n) {
    double s = 0.0;
    for (int j = 0; j < N; ++j) s += X_(n, j) * v[j];
    r_[n] = s;
  }
  zeta_t_.setZero();
  for (int n = 0; n < N; ++n) zeta_t_ += v[n] * f_.row(n).transpose();
  // Velocity at the free surface: u_y = -sum r_n k_n sn_n Ch_n (sign irrelevant below), u_z = sum r_n k_n f_n Sh_n.
  Vy_.setZero();
  Vz_.setZero();
  for (int n = 0; n < N; ++n) {
    const double rk = r_[n] * c_.k[n];
    for (int q = 0; q < M; ++q) {
      Vy_[q] += rk * sn_(n, q) * Ch_(n, q);
      Vz_[q] += rk * f_(n, q) * Sh_(n, q);
    }
  }
  // tmp = DA r - DG beta', both along zeta_t:
  //   (DA r)_n   = rho k_n int zeta_t [sn_n Ch_n Vy + f_n Sh_n Vz] dy
  //   (DG b')_n  = rho k_n int zeta_t^2 f_n Sh_n dy
  for (int n = 0; n < N; ++n) {
    double s = 0.0;
    for (int q = 0; q < M; ++q)
      s += w_[q] * zeta_t_[q] * (sn_(n, q) * Ch_(n, q) * Vy_[q] + f_(n, q) * Sh_(n, q) * (Vz_[q] - zeta_t_[q]));
    tmp_[n] = rho * c_.k[n] * s;
  }
  for (int i = 0; i < N; ++i) {
    double s = 0.0;
    for (int n = 0; n < N; ++n) s += X_(n, i) * tmp_[n];
    double kin = 0.0;
    for (int q = 0; q < M; ++q) kin += w_[q] * f_(i, q) * (Vy_[q] * Vy_[q] + Vz_[q] * Vz_[q]);
    force[i] = s - 0.5 * rho * kin;
  }
}

}  // namespace slosh::multimodal
