#pragma once
// The ship's roll equation carrying a tank (docs/tank-interface.md): the
// ShipDriver of the glue (TankCoupling.hpp).
//
// State y = [phi, phi', q_1..q_n, q_1'..q_n', x_1..x_r] with n = tank.dof()
// and r the radiation memory states of the Cummins form (0 frozen). In each
// right-hand side the (n+1)x(n+1) system
//     [J_S + A44 + I_l   c^T ] [phi'']   [M_rest + M_damp + M_w + moment]
//     [c                 mass] [q''  ] = [force                         ]
// is solved (Eigen LU), so the liquid inertia is implicit: no added-mass
// instability however heavy the liquid. A sub-stepped tank (SPH) is advanced
// by the glue after every coupling interval with the ship's motion at both
// ends; its moment in between is the one measured at the interval's start,
// extrapolated by the load predictor (and corrected by iterations where the
// scene asks for them). Roll extrema are located by SUNDIALS root finding on
// phi' = 0 (dense output).

#include "shipdynamics/RollEquation.hpp"
#include "shipdynamics/TankCoupling.hpp"

#include <Eigen/Dense>

#include <vector>

namespace slosh {

/// The settings of a coupled run (the glue's).
using CoupledSettings = CouplingSettings;

class ShipDriver final : public MotionDriver {
 public:
  ShipDriver(const RollEquation& eq, const TankModel& tank, double phi0, double phi_dot0);

  /// t, phi, phi_dot, phi_ddot, M_add (= -A44 phi'', or -A44_inf phi''), M_rest,
  /// M_damp_linear, M_damp_quadratic, M_wave, M_fl; the Cummins form adds
  /// M_radiation_memory (= -mu).
  std::vector<Channel> channels() const override;
  int state_size() const override { return 2 + 2 * n_ + r_; }
  void initial_state(double* y) const override;
  bool feedback() const override { return true; }
  RollMotion motion(double t, const double* y, double* q_ddot) override;
  void rhs(double t, const double* y, double* ydot) override;
  const TankLoad& load() const override { return load_; }
  const double* q(const double* y) const override { return y + 2; }
  const double* q_dot(const double* y) const override { return y + 2 + n_; }
  void row(const RollMotion& m, const double* y, const double* q_ddot, std::vector<double>& out) const override;

 private:
  const RollEquation& eq_;
  const TankModel& tank_;
  int n_, r_;  // tank dof, memory states
  double phi0_, phi_dot0_;
  // Preallocated workspace of the right-hand side (no allocation inside it).
  TankLoad load_;
  Eigen::MatrixXd A_;
  Eigen::VectorXd b_, x_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

/// A ship and its tank, run from rest at (phi0, phi_dot0): the ShipDriver in the glue.
class CoupledRoll {
 public:
  CoupledRoll(const RollEquation& eq, TankModel& tank, const CoupledSettings& s);

  /// Integrates from t = 0 (phi0 rad, phi_dot0 rad/s, tank at its initial
  /// state) to t_end, stopping exactly at every sample and coupling time.
  RollRunResult run(double t_end, double phi0, double phi_dot0);

  /// The history channels a run writes, in order.
  std::vector<Channel> channels() const;

 private:
  const RollEquation& eq_;
  TankModel& tank_;
  CoupledSettings settings_;
};

}  // namespace slosh
