#include "solver/Integrators.hpp"

#include "solver/SphSystem.hpp"

#include <stdexcept>

namespace slosh::sph {
namespace {

void save(const SphSystem& s, StateCopy& c) {
  const ParticleArrays& f = s.fluid();
  c.y = f.y;
  c.z = f.z;
  c.vy = f.vy;
  c.vz = f.vz;
  c.rho = f.rho;
  if (const ParticleArrays* b = s.boundary()) c.brho = b->rho;
}

/// Reversible predictor-corrector (Monaghan 1989; sph.md), two evaluations a step.
class PredictorCorrector final : public Integrator {
 public:
  std::string name() const override { return "predictor-corrector"; }
  int evaluations_per_step() const override { return 2; }
  void step(SphSystem& s, Real dt) override {
    ParticleArrays& f = s.fluid();
    ParticleRates& r = s.rates();
    const std::size_t n = f.size();
    const Real t0 = s.time();
    ay0_ = r.ay;
    az0_ = r.az;
    drho0_ = r.drho;
    ParticleArrays* b = s.boundary();
    if (b) bdrho0_ = s.boundary_rates().drho;
    // Predictor: r* = r + dt u + dt^2/2 a, v* = v + dt a, rho* = rho + dt drho.
    const int nt = s.settings().threads;
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::size_t i = 0; i < n; ++i) {
      f.y[i] += dt * r.uy[i] + 0.5 * dt * dt * r.ay[i];
      f.z[i] += dt * r.uz[i] + 0.5 * dt * dt * r.az[i];
      f.vy[i] += dt * r.ay[i];
      f.vz[i] += dt * r.az[i];
      f.rho[i] += dt * r.drho[i];
    }
    if (b)
      for (std::size_t i = 0; i < b->size(); ++i) b->rho[i] += dt * bdrho0_[i];
    s.constrain();
    s.evaluate(t0 + dt);
    // Corrector: v = v* + dt/2 (a* - a^n), rho likewise, r = r*.
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::size_t i = 0; i < n; ++i) {
      f.vy[i] += 0.5 * dt * (r.ay[i] - ay0_[i]);
      f.vz[i] += 0.5 * dt * (r.az[i] - az0_[i]);
      f.rho[i] += 0.5 * dt * (r.drho[i] - drho0_[i]);
    }
    if (b) {
      const std::vector<Real>& d = s.boundary_rates().drho;
      for (std::size_t i = 0; i < b->size(); ++i) b->rho[i] += 0.5 * dt * (d[i] - bdrho0_[i]);
    }
    s.constrain();
    s.evaluate(t0 + dt);
  }

 private:
  std::vector<Real> ay0_, az0_, drho0_, bdrho0_;
};

/// Symplectic position-Verlet scheme of the peer code (sph.md), two evaluations a step.
class Symplectic final : public Integrator {
 public:
  std::string name() const override { return "symplectic"; }
  int evaluations_per_step() const override { return 2; }
  void step(SphSystem& s, Real dt) override {
    ParticleArrays& f = s.fluid();
    ParticleRates& r = s.rates();
    const std::size_t n = f.size();
    const Real t0 = s.time();
    save(s, c0_);
    ParticleArrays* b = s.boundary();
    // Half step with the rates at n.
    const int nt = s.settings().threads;
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::size_t i = 0; i < n; ++i) {
      f.y[i] += 0.5 * dt * r.uy[i];
      f.z[i] += 0.5 * dt * r.uz[i];
      f.vy[i] += 0.5 * dt * r.ay[i];
      f.vz[i] += 0.5 * dt * r.az[i];
      f.rho[i] += 0.5 * dt * r.drho[i];
    }
    if (b)
      for (std::size_t i = 0; i < b->size(); ++i) b->rho[i] += 0.5 * dt * s.boundary_rates().drho[i];
    s.constrain();
    s.evaluate(t0 + 0.5 * dt);
    // Corrector: v^{n+1} = v^n + dt a^{n+1/2}; r^{n+1} = r^n + dt (v^{n+1} + v^n)/2 (+ XSPH
    // correction of the half step); rho^{n+1} = rho^n (2 - eps)/(2 + eps), eps = -drho dt / rho.
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::size_t i = 0; i < n; ++i) {
      const Real cy = r.uy[i] - f.vy[i], cz = r.uz[i] - f.vz[i];
      const Real vy1 = c0_.vy[i] + dt * r.ay[i], vz1 = c0_.vz[i] + dt * r.az[i];
      f.y[i] = c0_.y[i] + dt * (0.5 * (vy1 + c0_.vy[i]) + cy);
      f.z[i] = c0_.z[i] + dt * (0.5 * (vz1 + c0_.vz[i]) + cz);
      f.vy[i] = vy1;
      f.vz[i] = vz1;
      const Real eps = -r.drho[i] * dt / f.rho[i];
      f.rho[i] = c0_.rho[i] * (2.0 - eps) / (2.0 + eps);
    }
    if (b) {
      const std::vector<Real>& d = s.boundary_rates().drho;
      for (std::size_t i = 0; i < b->size(); ++i) {
        const Real eps = -d[i] * dt / b->rho[i];
        b->rho[i] = c0_.brho[i] * (2.0 - eps) / (2.0 + eps);
      }
    }
    s.constrain();
    s.evaluate(t0 + dt);
  }

 private:
  StateCopy c0_;
};

/// Classical fourth-order Runge-Kutta, four evaluations a step.
class RungeKutta4 final : public Integrator {
 public:
  std::string name() const override { return "rk4"; }
  int evaluations_per_step() const override { return 4; }
  void step(SphSystem& s, Real dt) override {
    ParticleArrays& f = s.fluid();
    const std::size_t n = f.size();
    const Real t0 = s.time();
    save(s, c0_);
    ParticleArrays* b = s.boundary();
    const std::size_t nb = b ? b->size() : 0;
    acc_.y.assign(n, 0.0);
    acc_.z.assign(n, 0.0);
    acc_.vy.assign(n, 0.0);
    acc_.vz.assign(n, 0.0);
    acc_.rho.assign(n, 0.0);
    acc_.brho.assign(nb, 0.0);
    // Accumulates weight * k of the current rates; sets the state to y0 + c dt k.
    auto stage = [&](Real weight, Real c) {
      const ParticleRates& r = s.rates();
      const int nt = s.settings().threads;
#pragma omp parallel for schedule(static) num_threads(nt)
      for (std::size_t i = 0; i < n; ++i) {
        acc_.y[i] += weight * r.uy[i];
        acc_.z[i] += weight * r.uz[i];
        acc_.vy[i] += weight * r.ay[i];
        acc_.vz[i] += weight * r.az[i];
        acc_.rho[i] += weight * r.drho[i];
        f.y[i] = c0_.y[i] + c * dt * r.uy[i];
        f.z[i] = c0_.z[i] + c * dt * r.uz[i];
        f.vy[i] = c0_.vy[i] + c * dt * r.ay[i];
        f.vz[i] = c0_.vz[i] + c * dt * r.az[i];
        f.rho[i] = c0_.rho[i] + c * dt * r.drho[i];
      }
      for (std::size_t i = 0; i < nb; ++i) {
        acc_.brho[i] += weight * s.boundary_rates().drho[i];
        b->rho[i] = c0_.brho[i] + c * dt * s.boundary_rates().drho[i];
      }
      s.constrain();
    };
    stage(1.0, 0.5);
    s.evaluate(t0 + 0.5 * dt);
    stage(2.0, 0.5);
    s.evaluate(t0 + 0.5 * dt);
    stage(2.0, 1.0);
    s.evaluate(t0 + dt);
    const ParticleRates& r = s.rates();
    const Real w = dt / 6.0;
    const int nt = s.settings().threads;
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::size_t i = 0; i < n; ++i) {
      f.y[i] = c0_.y[i] + w * (acc_.y[i] + r.uy[i]);
      f.z[i] = c0_.z[i] + w * (acc_.z[i] + r.uz[i]);
      f.vy[i] = c0_.vy[i] + w * (acc_.vy[i] + r.ay[i]);
      f.vz[i] = c0_.vz[i] + w * (acc_.vz[i] + r.az[i]);
      f.rho[i] = c0_.rho[i] + w * (acc_.rho[i] + r.drho[i]);
    }
    for (std::size_t i = 0; i < nb; ++i)
      b->rho[i] = c0_.brho[i] + w * (acc_.brho[i] + s.boundary_rates().drho[i]);
    s.constrain();
    s.evaluate(t0 + dt);
  }

 private:
  StateCopy c0_, acc_;
};

}  // namespace

std::vector<std::string> integrator_names() { return {"predictor-corrector", "symplectic", "rk4"}; }

std::unique_ptr<Integrator> make_integrator(const std::string& name) {
  if (name == "predictor-corrector") return std::make_unique<PredictorCorrector>();
  if (name == "symplectic") return std::make_unique<Symplectic>();
  if (name == "rk4") return std::make_unique<RungeKutta4>();
  throw std::invalid_argument("unknown SPH integrator '" + name + "'");
}

}  // namespace slosh::sph
