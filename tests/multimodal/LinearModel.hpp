#pragma once
// Test helper: the linear part of a tank model, read off its load() by
// central differences (exact for the multimodal tank up to rounding: its
// potential is quadratic and its velocity terms are even), and its harmonic
// response to phi = Re(theta_a e^{i w t}) in the frequency domain.

#include "shipdynamics/TankModel.hpp"

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace slosh_test {

using cvec = Eigen::VectorXcd;

struct LinearModel {
  Eigen::MatrixXd M, K, C;  // mass, stiffness, damping of q
  Eigen::VectorXd f_phi;    // d force / d phi
  Eigen::VectorXd c;        // coupling
  double I = 0.0;           // inertia
  double m_phi = 0.0;       // d moment / d phi
  Eigen::VectorXd m_q;      // d moment / d q

  explicit LinearModel(const slosh::TankModel& tank) {
    const int n = tank.dof();
    slosh::TankLoad a, b;
    a.resize(n);
    b.resize(n);
    std::vector<double> q(n, 0.0), v(n, 0.0);
    slosh::RollMotion m;
    tank.load(m, q.data(), v.data(), a);
    M = a.mass;
    c = a.coupling;
    I = a.inertia;
    K.resize(n, n);
    C.resize(n, n);
    m_q.resize(n);
    const double d = 1e-6;
    for (int j = 0; j < n; ++j) {
      q[j] = d;
      tank.load(m, q.data(), v.data(), a);
      q[j] = -d;
      tank.load(m, q.data(), v.data(), b);
      q[j] = 0.0;
      K.col(j) = -(a.force - b.force) / (2 * d);
      m_q[j] = (a.moment - b.moment) / (2 * d);
      v[j] = d;
      tank.load(m, q.data(), v.data(), a);
      v[j] = -d;
      tank.load(m, q.data(), v.data(), b);
      v[j] = 0.0;
      C.col(j) = -(a.force - b.force) / (2 * d);
    }
    m.phi = d;
    tank.load(m, q.data(), v.data(), a);
    m.phi = -d;
    tank.load(m, q.data(), v.data(), b);
    f_phi = (a.force - b.force) / (2 * d);
    m_phi = (a.moment - b.moment) / (2 * d);
  }

  /// Complex modal amplitudes Q for phi = theta_a e^{i w t}.
  cvec response(double w, double theta_a) const {
    const std::complex<double> i(0.0, 1.0);
    Eigen::MatrixXcd D = K.cast<std::complex<double>>() + i * w * C.cast<std::complex<double>>() -
                         w * w * M.cast<std::complex<double>>();
    cvec rhs = ((f_phi + w * w * c) * theta_a).cast<std::complex<double>>();
    return D.partialPivLu().solve(rhs);
  }

  /// Complex amplitude of M_fl (the liquid moment about the roll axis).
  std::complex<double> moment(double w, double theta_a) const {
    const cvec Q = response(w, theta_a);
    return (m_phi + w * w * I) * theta_a + (m_q + w * w * c).cast<std::complex<double>>().dot(Q);
  }
};

}  // namespace slosh_test
