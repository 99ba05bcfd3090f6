#pragma once
// A long-crested irregular sea as a sum of N regular components
// (docs/irregular-seas.md section 2):
//
//   eta(t) = D(t) sum_i a_i cos(w_i t + eps_i)                         (m)
//   M(t)   = D(t) sum_i a_i |X(w_i)| cos(w_i t + eps_i + arg X(w_i))   (N m)
//
// eta is the incident elevation at the ship's origin, X(w) the complex roll
// excitation per unit wave amplitude (N m/m) in the BEM convention of
// shipdynamics/bem/BemData.hpp: a regular wave a cos(w t) at the origin gives
// the moment |X| a cos(w t + arg X). The heading enters only through X (take X
// at the sea's heading). With the CSV table's alpha0 the excitation is
// X(w) = -i Delta GM alpha0(w) k(w), k = w^2/g, which turns the one-component
// sea a = H/2, eps = 0 into RegularWave's Delta GM alpha0 pi s_w sin(w t)
// (docs/roll-model.md section 1). D(t) is the optional SinSquaredRamp.
//
// Synthesis from a spectrum: [w_min, w_max] is cut into N equal bins of width
// dw; component i takes one frequency w_i drawn uniformly inside bin i (so the
// record does not repeat after 2 pi / dw), amplitude a_i = sqrt(2 S(w_i) dw)
// and phase eps_i uniform in [0, 2 pi). The amplitudes are fixed, not random,
// so a record's variance scatters less over seeds than a Gaussian sea's
// (Tucker et al. 1984; synthesis_variance_error in SpectralEstimate.hpp says
// by how much). The random numbers come from std::mt19937_64(seed), mapped to
// [0, 1) as (r >> 11) * 2^-53 (no std:: distribution, whose output differs
// between standard libraries): per component first the frequency, then the
// phase. The same seed gives the same sea bit for bit on every platform.

#include "shipdynamics/Ramp.hpp"
#include "shipdynamics/WaveSpectrum.hpp"

#include <complex>
#include <cstdint>
#include <functional>
#include <vector>

namespace slosh {

/// Roll excitation per unit wave amplitude, N m/m, as a function of w (rad/s).
using ExcitationRao = std::function<std::complex<double>(double)>;

/// What a tabulated RAO gives outside its frequencies.
enum class RaoTail {
  Refuse,    ///< throws HydroRangeError (the default: no silent extrapolation)
  HoldEnds,  ///< the end values' amplitude and phase
  Zero,      ///< no excitation outside the table
};

/// An RAO interpolated linearly in amplitude (N m/m) and in unwrapped phase
/// (rad) between the table's frequencies (rad/s, strictly increasing, >= 2).
ExcitationRao tabulated_rao(std::vector<double> omega, std::vector<double> amplitude,
                            std::vector<double> phase_rad, RaoTail tail = RaoTail::Refuse);
/// The same from complex values (e.g. bem::DofCurve::X); the phase is unwrapped.
ExcitationRao tabulated_rao(const std::vector<double>& omega,
                            const std::vector<std::complex<double>>& X,
                            RaoTail tail = RaoTail::Refuse);

struct WaveComponent {
  double omega = 0.0;      ///< w_i, rad/s
  double amplitude = 0.0;  ///< a_i, m
  double phase = 0.0;      ///< eps_i, rad
};

struct IrregularWaveSettings {
  int components = 300;    ///< N >= 1
  double omega_min = 0.0;  ///< rad/s; 0 and 0: SeaSpectrum::band(band_fraction)
  double omega_max = 0.0;
  double band_fraction = 1e-3;  ///< for the default band
  std::uint64_t seed = 1;
  double ramp_duration = 0.0;   ///< s, the SinSquaredRamp on eta and M; 0 = none
};

class IrregularWave {
 public:
  /// Synthesises the sea of `spectrum` (throws std::invalid_argument for bad
  /// settings). Without an RAO the sea has an elevation only and moment() is 0.
  /// The RAO is evaluated once here, at every w_i (a tabulated RAO with
  /// RaoTail::Refuse throws HydroRangeError here, not during a run).
  IrregularWave(const SeaSpectrum& spectrum, const IrregularWaveSettings& settings,
                const ExcitationRao& rao = {});
  /// Given components (a regular wave is one of them).
  IrregularWave(std::vector<WaveComponent> components, const ExcitationRao& rao = {},
                double ramp_duration = 0.0);

  /// eta(t), m. O(N): one cosine per component.
  double elevation(double t) const;
  /// M(t), N m. O(N): one cosine per component.
  double moment(double t) const;

  const std::vector<WaveComponent>& components() const { return components_; }
  /// The bin width dw (rad/s); 0 for given components.
  double bin_width() const { return bin_width_; }
  /// sum a_i^2 / 2: the elevation variance of this sea over an infinitely long record (m^2).
  double variance() const;
  /// sum |H(w_i)|^2 a_i^2 / 2: the variance of the linear response x = H eta of
  /// this very realisation over an infinitely long record (its expectation over
  /// seeds is int_band |H|^2 S dw).
  double response_variance(const ExcitationRao& H) const;
  const SinSquaredRamp& ramp() const { return ramp_; }

 private:
  std::vector<WaveComponent> components_;
  // Precomputed for the right-hand side: w_i, a_i, eps_i, a_i |X_i|, eps_i + arg X_i.
  std::vector<double> omega_, amplitude_, phase_, moment_amplitude_, moment_phase_;
  double bin_width_ = 0.0;
  SinSquaredRamp ramp_;
  void precompute(const ExcitationRao& rao);
};

}  // namespace slosh
