#pragma once
// Small ships and tanks written inline for the tests.

#include "shipdynamics/Ship.hpp"
#include "shipdynamics/TankModel.hpp"

#include <string>

namespace slosh::test {

inline std::string data(const std::string& rel) { return std::string(SLOSH_SOURCE_DIR) + "/data/" + rel; }

/// The reference barge from data/ships, with its damping replaced.
inline Ship barge(double Bq = 0.473) {
  Ship s = load_ship(data("ships/reference_barge.yaml"));
  s.quadratic_damping = Bq;
  return s;
}

/// The barge with a linear restoring arm GZ = GM phi (a table, up to 40 deg).
inline Ship linear_barge() {
  const Ship b = barge(0.0);
  std::vector<double> heel, arm;
  for (int d = 0; d <= 40; d += 5) {
    heel.push_back(d);
    arm.push_back(b.GM * d * M_PI / 180.0);
  }
  return Ship{b.name, b.length, b.breadth, b.depth, b.draft, b.KG, b.GM, b.roll_inertia, 0.0, b.rho, b.g,
              GzCurve::table(heel, arm, "linear"), b.hydro};
}

/// A rigid (frozen) liquid of inertia I about G, as a sub-stepped tank: it
/// exercises the staggered coupling path with the inertia held implicit.
class FrozenLiquidTank final : public TankModel {
 public:
  FrozenLiquidTank(double inertia, double interval) : I_(inertia), dt_(interval) {}
  std::string kind() const override { return "frozen"; }
  double coupling_interval() const override { return dt_; }
  void load(const RollMotion&, const double*, const double*, TankLoad& out) const override {
    out.inertia = I_;
    out.moment = 0.0;
  }
 private:
  double I_, dt_;
};

/// A linear one-mode tank: a liquid mode of mass m, stiffness k and damping d
/// coupled to roll through c (the structure of the multimodal tank's linear part):
///   M_fl = -I phi'' - c q'' ,   c phi'' + m q'' = -k q - d q'.
class OneModeTank final : public TankModel {
 public:
  OneModeTank(double I, double c, double m, double k, double d) : I_(I), c_(c), m_(m), k_(k), d_(d) {}
  std::string kind() const override { return "one_mode"; }
  int dof() const override { return 1; }
  void load(const RollMotion&, const double* q, const double* q_dot, TankLoad& out) const override {
    out.inertia = I_;
    out.moment = 0.0;
    out.coupling[0] = c_;
    out.mass(0, 0) = m_;
    out.force[0] = -k_ * q[0] - d_ * q_dot[0];
  }
 private:
  double I_, c_, m_, k_, d_;
};

}  // namespace slosh::test
