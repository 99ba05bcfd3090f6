#pragma once
// First-order low-pass (a transducer's lag) for wall-pressure sensors:
//   tau dy/dt + y = p(t),
// advanced exactly for a pressure held constant over each SPH step,
//   y <- y + (1 - exp(-dt / tau)) (p - y).
// Why: the weakly compressible wall pressure carries acoustic spikes of order
// rho c_s v that last a few h / c_s; a real transducer and its sampling do not
// see them, and the wetted-part rule of the impulse (p above a threshold)
// keeps their positive half and drops the negative one, biasing the impulse
// upwards (validation/README.md). tau = 0 passes p through unchanged.

#include <cmath>

namespace slosh::sph {

class SensorFilter {
 public:
  explicit SensorFilter(double time_constant = 0.0) : tau_(time_constant) {}

  double time_constant() const { return tau_; }
  void reset(double p) { y_ = p; }
  /// One step of length dt (s) with pressure p (Pa); returns the filtered pressure.
  double step(double dt, double p) {
    y_ = tau_ > 0.0 ? y_ + (1.0 - std::exp(-dt / tau_)) * (p - y_) : p;
    return y_;
  }
  double value() const { return y_; }

 private:
  double tau_ = 0.0;
  double y_ = 0.0;
};

}  // namespace slosh::sph
