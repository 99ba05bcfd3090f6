#pragma once
// Small ships and tanks written inline for the tests.

#include "shipdynamics/CoupledRoll.hpp"
#include "shipdynamics/Ship.hpp"
#include "shipdynamics/TankModel.hpp"

#include "shipdynamics/RollEquation.hpp"

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

namespace slosh::test {

inline std::string data(const std::string& rel) { return std::string(SLOSH_SOURCE_DIR) + "/data/" + rel; }

/// A fresh folder /tmp/slosh-NAME-XXXXXX for a test's files.
inline std::string temp_dir(const std::string& name) {
  std::string pattern = "/tmp/slosh-" + name + "-XXXXXX";
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create " + pattern);
  return pattern;
}

/// One coupled run from rest at phi0 (rad) with the given solver settings,
/// sampled every dt seconds.
inline RollRunResult simulate(const RollEquation& eq, TankModel& tank, double t_end, double phi0, double rtol = 1e-11,
                              double dt = 0.01, OdeMethod method = OdeMethod::CvodeAdams, double atol = -1.0) {
  CoupledSettings cs;
  cs.solver.method = method;
  cs.solver.rtol = rtol;
  cs.solver.atol = atol > 0 ? atol : rtol * 1e-3;
  cs.sample_interval = dt;
  CoupledRoll sim(eq, tank, cs);
  return sim.run(t_end, phi0, 0.0);
}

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
              GzCurve::table(heel, arm, "linear"), b.hydro, b.viscous_damping, b.A44_inf, b.roll_excitation};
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

/// The same one-mode tank as a sub-stepped tank: it integrates its mode
/// itself (RK4 substeps, phi'' interpolated linearly over the interval) and
/// hands the ship a split load, in one of two ways:
///   Split::Effective:  implicit inertia I - c^2/m, moment (c/m)(k q + d q');
///   Split::Frozen:     implicit inertia I (the frozen liquid, as the SPH tank
///                      gives it), moment = measured M_fl + I phi''_measured, so the
///                      lagged part carries the mode's inertia c^2/m phi''(t_k).
/// The staggered coupling must converge to OneModeTank's implicit result.
/// Its state (q, q', the last measurement) can be saved and restored.
class SubsteppedOneModeTank final : public TankModel {
 public:
  enum class Split { Effective, Frozen };
  SubsteppedOneModeTank(double I, double c, double m, double k, double d, double interval, int substeps,
                        Split split = Split::Effective)
      : I_(I), c_(c), m_(m), k_(k), d_(d), dt_(interval), n_(substeps), split_(split) {}
  std::string kind() const override { return "substepped_one_mode"; }
  double coupling_interval() const override { return dt_; }
  void load(const RollMotion&, const double*, const double*, TankLoad& out) const override {
    const double modal = (c_ / m_) * (k_ * s_.q + d_ * s_.v);
    if (split_ == Split::Effective) {
      out.inertia = I_ - c_ * c_ / m_;
      out.moment = modal;
    } else {
      out.inertia = I_;
      out.moment = modal + c_ * c_ / m_ * s_.phi_ddot;  // M_fl(t_k) + I phi''(t_k)
    }
  }
  struct State final : TankState {
    double q = 0.0, v = 0.0, phi_ddot = 0.0;
  };
  std::unique_ptr<TankState> save() const override { return std::make_unique<State>(s_); }
  void restore(const TankState& st) override { s_ = dynamic_cast<const State&>(st); }

 protected:
  void do_advance(const RollMotion& a, const RollMotion& b) override {
    const double h = (b.t - a.t) / n_;
    auto acc = [&](double t, double q, double v) {
      const double s = (t - a.t) / (b.t - a.t);
      const double phidd = (1 - s) * a.phi_ddot + s * b.phi_ddot;
      return (-k_ * q - d_ * v - c_ * phidd) / m_;
    };
    double& q_ = s_.q;
    double& v_ = s_.v;
    for (int i = 0; i < n_; ++i) {
      const double t = a.t + i * h;
      const double k1q = v_, k1v = acc(t, q_, v_);
      const double k2q = v_ + 0.5 * h * k1v, k2v = acc(t + 0.5 * h, q_ + 0.5 * h * k1q, v_ + 0.5 * h * k1v);
      const double k3q = v_ + 0.5 * h * k2v, k3v = acc(t + 0.5 * h, q_ + 0.5 * h * k2q, v_ + 0.5 * h * k2v);
      const double k4q = v_ + h * k3v, k4v = acc(t + h, q_ + h * k3q, v_ + h * k3v);
      q_ += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
      v_ += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    s_.phi_ddot = b.phi_ddot;
  }

 private:
  double I_, c_, m_, k_, d_, dt_;
  int n_;
  Split split_;
  State s_;
};

}  // namespace slosh::test
