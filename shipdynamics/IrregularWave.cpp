// Irregular long-crested sea by superposition (docs/irregular-seas.md section 2).
#include "shipdynamics/IrregularWave.hpp"

#include "shipdynamics/Errors.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace slosh {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

/// Uniform in [0, 1) from the top 53 bits of one 64-bit draw: the same on
/// every platform (std::uniform_real_distribution is implementation-defined).
double unit_uniform(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

}  // namespace

ExcitationRao tabulated_rao(std::vector<double> omega, std::vector<double> amplitude,
                            std::vector<double> phase_rad, RaoTail tail) {
  const std::size_t n = omega.size();
  if (n < 2 || amplitude.size() != n || phase_rad.size() != n) {
    throw std::invalid_argument("excitation RAO table: expected >= 2 frequencies and as many amplitudes and phases");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(omega[i]) || !std::isfinite(amplitude[i]) || !std::isfinite(phase_rad[i]) ||
        amplitude[i] < 0.0 || (i > 0 && !(omega[i] > omega[i - 1]))) {
      throw std::invalid_argument("excitation RAO table: expected finite values, amplitudes >= 0 and strictly increasing frequencies");
    }
  }
  // Unwrap the phase so that linear interpolation takes the short way round.
  for (std::size_t i = 1; i < n; ++i) {
    while (phase_rad[i] - phase_rad[i - 1] > M_PI) phase_rad[i] -= kTwoPi;
    while (phase_rad[i] - phase_rad[i - 1] < -M_PI) phase_rad[i] += kTwoPi;
  }
  return [omega = std::move(omega), amplitude = std::move(amplitude), phase = std::move(phase_rad),
          tail](double w) -> std::complex<double> {
    if (w < omega.front() || w > omega.back()) {
      if (tail == RaoTail::Zero) return {0.0, 0.0};
      if (tail == RaoTail::HoldEnds) {
        const std::size_t e = w < omega.front() ? 0 : omega.size() - 1;
        return std::polar(amplitude[e], phase[e]);
      }
      std::ostringstream s;
      s << "excitation RAO: w = " << w << " rad/s is outside the table [" << omega.front() << ", "
        << omega.back() << "] rad/s (narrow the wave band or choose a tail)";
      throw HydroRangeError(s.str());
    }
    const std::size_t hi = std::min<std::size_t>(
        omega.size() - 1, std::max<std::size_t>(1, std::upper_bound(omega.begin(), omega.end(), w) - omega.begin()));
    const std::size_t lo = hi - 1;
    const double f = (w - omega[lo]) / (omega[hi] - omega[lo]);
    return std::polar(amplitude[lo] + f * (amplitude[hi] - amplitude[lo]), phase[lo] + f * (phase[hi] - phase[lo]));
  };
}

ExcitationRao tabulated_rao(const std::vector<double>& omega, const std::vector<std::complex<double>>& X,
                            RaoTail tail) {
  std::vector<double> amplitude, phase;
  for (const auto& x : X) {
    amplitude.push_back(std::abs(x));
    phase.push_back(std::arg(x));
  }
  return tabulated_rao(omega, std::move(amplitude), std::move(phase), tail);
}

IrregularWave::IrregularWave(const SeaSpectrum& spectrum, const IrregularWaveSettings& settings,
                             const ExcitationRao& rao) {
  if (settings.components < 1) {
    throw std::invalid_argument("irregular wave: components = " + std::to_string(settings.components) +
                                ", expected >= 1");
  }
  double lo = settings.omega_min, hi = settings.omega_max;
  if (lo == 0.0 && hi == 0.0) {
    std::tie(lo, hi) = spectrum.band(settings.band_fraction);
  } else if (!(lo >= 0.0 && hi > lo && std::isfinite(hi))) {
    std::ostringstream s;
    s << "irregular wave: band [" << lo << ", " << hi << "] rad/s, expected 0 <= omega_min < omega_max";
    throw std::invalid_argument(s.str());
  }
  if (!(settings.ramp_duration >= 0.0) || !std::isfinite(settings.ramp_duration)) {
    throw std::invalid_argument("irregular wave: ramp_duration must be finite and >= 0 s");
  }
  ramp_.duration = settings.ramp_duration;
  const int n = settings.components;
  bin_width_ = (hi - lo) / n;

  // One frequency uniformly inside each bin, then its phase: two draws per
  // component, in this order (the header's reproducibility promise).
  std::mt19937_64 engine(settings.seed);
  components_.resize(n);
  for (int i = 0; i < n; ++i) {
    WaveComponent& c = components_[i];
    c.omega = lo + (i + unit_uniform(engine)) * bin_width_;
    c.phase = kTwoPi * unit_uniform(engine);
    c.amplitude = std::sqrt(2.0 * spectrum.density(c.omega) * bin_width_);
  }
  precompute(rao);
}

IrregularWave::IrregularWave(std::vector<WaveComponent> components, const ExcitationRao& rao,
                             double ramp_duration)
    : components_(std::move(components)) {
  for (const auto& c : components_) {
    if (!(c.omega > 0.0) || !std::isfinite(c.omega) || !(c.amplitude >= 0.0) || !std::isfinite(c.amplitude) ||
        !std::isfinite(c.phase)) {
      throw std::invalid_argument("irregular wave: a component needs omega > 0, amplitude >= 0 and a finite phase");
    }
  }
  if (!(ramp_duration >= 0.0) || !std::isfinite(ramp_duration)) {
    throw std::invalid_argument("irregular wave: ramp_duration must be finite and >= 0 s");
  }
  ramp_.duration = ramp_duration;
  precompute(rao);
}

void IrregularWave::precompute(const ExcitationRao& rao) {
  const std::size_t n = components_.size();
  omega_.resize(n);
  amplitude_.resize(n);
  phase_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    omega_[i] = components_[i].omega;
    amplitude_[i] = components_[i].amplitude;
    phase_[i] = components_[i].phase;
  }
  moment_amplitude_.clear();
  moment_phase_.clear();
  if (!rao) return;  // elevation only: moment() sums nothing
  moment_amplitude_.resize(n);
  moment_phase_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::complex<double> X = rao(omega_[i]);
    if (!std::isfinite(X.real()) || !std::isfinite(X.imag())) {
      std::ostringstream s;
      s << "irregular wave: excitation RAO is not finite at w = " << omega_[i] << " rad/s";
      throw std::invalid_argument(s.str());
    }
    moment_amplitude_[i] = amplitude_[i] * std::abs(X);
    moment_phase_[i] = phase_[i] + std::arg(X);
  }
}

double IrregularWave::elevation(double t) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < omega_.size(); ++i) sum += amplitude_[i] * std::cos(omega_[i] * t + phase_[i]);
  return ramp_.value(t) * sum;
}

double IrregularWave::moment(double t) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < moment_amplitude_.size(); ++i) {
    sum += moment_amplitude_[i] * std::cos(omega_[i] * t + moment_phase_[i]);
  }
  return ramp_.value(t) * sum;
}

double IrregularWave::variance() const {
  double sum = 0.0;
  for (double a : amplitude_) sum += 0.5 * a * a;
  return sum;
}

double IrregularWave::response_variance(const ExcitationRao& H) const {
  if (!H) return variance();
  double sum = 0.0;
  for (std::size_t i = 0; i < omega_.size(); ++i) sum += 0.5 * amplitude_[i] * amplitude_[i] * std::norm(H(omega_[i]));
  return sum;
}

}  // namespace slosh
