#include "shipdynamics/RollEquation.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace slosh {

RollEquation::RollEquation(const Ship& ship, const HydroCoefficients& coeff, const RegularWave& wave)
    : ship_(ship),
      coeff_(coeff),
      wave_(wave),
      delta_(ship.displacement_weight()),
      wave_amplitude_(RegularWave::moment_amplitude(ship.displacement_weight() * ship.GM, coeff.alpha0,
                                                    wave.steepness)),
      inertia_(ship.roll_inertia + coeff.A44),
      linear_damping_(coeff.B44 + ship.viscous_damping) {
  if (wave.steepness != 0.0) excitation_ = std::make_shared<const RegularWaveMoment>(wave_amplitude_, wave);
}

RollEquation::RollEquation(const Ship& ship, std::shared_ptr<const CumminsRoll> radiation,
                           std::shared_ptr<const RollExcitation> excitation, const RegularWave& wave,
                           const HydroCoefficients& coeff)
    : ship_(ship),
      coeff_(coeff),
      wave_(wave),
      delta_(ship.displacement_weight()),
      linear_damping_(ship.viscous_damping),
      cummins_(std::move(radiation)),
      excitation_(std::move(excitation)) {
  if (!cummins_) throw std::invalid_argument("RollEquation: the Cummins form needs its radiation data");
  inertia_ = ship.roll_inertia + cummins_->A_inf;
  if (auto* r = dynamic_cast<const RegularWaveMoment*>(excitation_.get())) wave_amplitude_ = r->amplitude();
}

RollMoments RollEquation::moments(double t, double phi, double phi_dot, const double* memory) const {
  RollMoments m;
  m.restoring = -delta_ * ship_.gz(phi);
  if (cummins_) {
    const RadiationStateSpace& s = cummins_->memory;
    double mu = 0.0;
    for (int i = 0; i < s.order; ++i) mu += s.C[i] * memory[i];
    m.radiation_memory = -mu;
  }
  m.damping_linear = -linear_damping_ * phi_dot;
  m.damping_quadratic = -ship_.quadratic_damping * phi_dot * std::abs(phi_dot);
  if (excitation_) m.wave = excitation_->moment(t);
  return m;
}

void RollEquation::memory_rate(const double* x, double phi_dot, double* x_dot) const {
  if (!cummins_) return;
  const RadiationStateSpace& s = cummins_->memory;
  const int n = s.order;
  for (int i = 0; i < n; ++i) {
    double v = s.B[i] * phi_dot;
    for (int j = 0; j < n; ++j) v += s.A(i, j) * x[j];
    x_dot[i] = v;
  }
}

std::shared_ptr<const CumminsRoll> ship_radiation(const Ship& ship) {
  const HydroTable& t = ship.hydro;
  std::vector<double> A, B;
  for (double w : t.omegas()) {
    const HydroCoefficients c = t.at(w);
    A.push_back(c.A44);
    B.push_back(c.B44);
  }
  return std::make_shared<const CumminsRoll>(cummins_roll(t.omegas(), A, B, ship.A44_inf, {}, {}, t.source()));
}

double natural_roll_frequency(const Ship& ship) {
  struct P {
    const Ship* s;
  } p{&ship};
  auto f = [](double w, void* v) {
    const Ship& s = *static_cast<P*>(v)->s;
    return w * w * (s.roll_inertia + s.hydro.at(w).A44) - s.displacement_weight() * s.GM;
  };
  gsl_function F{f, &p};
  double lo = ship.hydro.omega_min(), hi = ship.hydro.omega_max();
  if (f(lo, &p) * f(hi, &p) > 0) {
    std::ostringstream m;
    m << ship.hydro.source() << ": the natural roll frequency sqrt(Delta GM / (J_S + A44(w0))) is outside the table ["
      << lo << ", " << hi << "] rad/s; name the frequency of the coefficients in the scene (hydro.omega)";
    throw std::runtime_error(m.str());
  }
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, lo, hi);
  double w = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(s);
    w = gsl_root_fsolver_root(s);
    lo = gsl_root_fsolver_x_lower(s);
    hi = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(lo, hi, 0.0, 1e-14) == GSL_SUCCESS) break;
  }
  gsl_root_fsolver_free(s);
  return w;
}

}  // namespace slosh
