#include "shipdynamics/RollEquation.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace slosh {

RollEquation::RollEquation(const Ship& ship, const HydroCoefficients& coeff, const RegularWave& wave)
    : ship_(ship),
      coeff_(coeff),
      wave_(wave),
      delta_(ship.displacement_weight()),
      wave_amplitude_(RegularWave::moment_amplitude(ship.displacement_weight() * ship.GM, coeff.alpha0,
                                                    wave.steepness)) {}

RollMoments RollEquation::moments(double t, double phi, double phi_dot) const {
  RollMoments m;
  m.restoring = -delta_ * ship_.gz(phi);
  m.damping_linear = -coeff_.B44 * phi_dot;
  m.damping_quadratic = -ship_.quadratic_damping * phi_dot * std::abs(phi_dot);
  if (wave_.steepness != 0.0) m.wave = wave_amplitude_ * std::sin(wave_.omega * t) * wave_.ramp.value(t);
  return m;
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
