#include "shipdynamics/SteadyState.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slosh {

namespace {

/// phi at time t from the recorded samples (exact where t is a sample time,
/// which period boundaries are; cubic Hermite on (phi, phi') otherwise).
double phi_at(const History& h, double t) {
  const auto& T = h.column("t");
  const auto& P = h.column("phi");
  const auto& V = h.column("phi_dot");
  auto it = std::lower_bound(T.begin(), T.end(), t);
  if (it == T.end()) return P.back();
  std::size_t i = static_cast<std::size_t>(it - T.begin());
  if (std::abs(T[i] - t) <= 1e-9 * std::max(1.0, t) || i == 0) return P[i];
  const std::size_t a = i - 1;
  const double dt = T[i] - T[a], s = (t - T[a]) / dt;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  return h00 * P[a] + h10 * dt * V[a] + h01 * P[i] + h11 * dt * V[i];
}

}  // namespace

SteadyAmplitude steady_amplitude(const RollRunResult& run, double period, int periods, double tolerance) {
  if (run.t_end < periods * period * (1 - 1e-12))
    throw std::invalid_argument("steady_amplitude: the run is shorter than the analysis window");
  SteadyAmplitude s;
  for (int j = periods; j >= 1; --j) {
    const double a = run.t_end - j * period, b = run.t_end - (j - 1) * period;
    double m = std::max(std::abs(phi_at(run.history, a)), std::abs(phi_at(run.history, b)));
    for (const RollExtremum& e : run.extrema)
      if (e.t >= a && e.t <= b) m = std::max(m, std::abs(e.phi));
    s.per_period.push_back(m);
  }
  const auto [lo, hi] = std::minmax_element(s.per_period.begin(), s.per_period.end());
  s.amplitude = *hi;
  s.spread = *hi > 0 ? (*hi - *lo) / *hi : 0.0;
  s.periodic = s.spread <= tolerance;
  return s;
}

}  // namespace slosh
