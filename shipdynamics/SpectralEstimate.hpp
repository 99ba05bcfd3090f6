#pragma once
// Spectra and statistics of records (docs/irregular-seas.md sections 3 and 4).
//
// welch(): Welch's (1967) averaged periodogram of a uniformly sampled series:
// segments of L samples overlapping by L/2, each with its mean removed and a
// periodic Hann window w_n = (1 - cos(2 pi n / L)) / 2, FFT by GSL. One-sided,
// in rad/s, normalised so that sum_k density_k * d_omega equals the mean over
// the segments of sum_n (w_n y_n)^2 / sum_n w_n^2 (Parseval), i.e. the
// variance of the series: units x^2 s/rad, comparable with SeaSpectrum::density.
//
// Linear prediction: a linear response x = H eta has the variance
// sigma_x^2 = int |H(w)|^2 S(w) dw. The sample variance of a record of
// duration T scatters about it (derivations in the doc, section 4):
//   a Gaussian sea (a real one):
//     var(sigma_hat^2) = (2 pi / T) int S_x^2 dw
//   the synthesised sea of IrregularWave (fixed amplitudes, one uniform
//   frequency per bin of width dw):
//     var(sigma_hat^2) = int S_x^2 dw (2 pi / T - dw I(dw T / 2))
//                        + sum_i dw^2 var_{w in bin i} S_x(w),
//     I(x) = 2 int_0^1 (1 - v) (sin(v x) / (v x))^2 dv,
//   which is below the Gaussian value (no amplitude fluctuation) and tends to
//   the second, stratified-sampling term for T >> 2 pi / dw.
// Both hold for T much longer than the correlation time of x.

#include "shipdynamics/IrregularWave.hpp"  // ExcitationRao
#include "shipdynamics/WaveSpectrum.hpp"

#include <functional>
#include <vector>

namespace slosh {

struct WelchSpectrum {
  std::vector<double> omega;    ///< rad/s, k * d_omega, k = 0 .. L/2
  std::vector<double> density;  ///< one-sided, x^2 s/rad
  double d_omega = 0.0;         ///< 2 pi / (L dt), rad/s
  int segments = 0;             ///< number of averaged segments
};

/// x: the series; dt: its sample interval (s, > 0); segment: L (>= 8 and
/// <= x.size()). Samples after the last whole segment are left out. Throws
/// std::invalid_argument for bad arguments.
WelchSpectrum welch(const std::vector<double>& x, double dt, int segment);

/// One record: std about its mean (1/n), significant value 4 std, max |x|.
struct RecordStatistics {
  double mean = 0.0;
  double std = 0.0;
  double significant = 0.0;  ///< 4 std (e.g. Hs, or significant roll)
  double max_abs = 0.0;      ///< max |x| (about zero, not about the mean)
};
RecordStatistics record_statistics(const std::vector<double>& x);

/// A quantity over seeds: sample mean, sample std (1/(n-1)) and the Student-t
/// confidence interval of the mean, mean -/+ t_{(1+c)/2, n-1} s / sqrt(n)
/// (gsl_cdf_tdist_Pinv). With one value the std and the interval are NaN.
struct SeedSpread {
  int count = 0;
  double mean = 0.0;
  double std = 0.0;
  double ci_low = 0.0, ci_high = 0.0;
  double confidence = 0.95;
};
SeedSpread seed_spread(const std::vector<double>& values, double confidence = 0.95);

/// sigma_x^2 = int_{w_lo}^{w_hi} |H(w)|^2 S(w) dw (x^2), adaptive Gauss-Kronrod
/// (GSL) on 64 equal sub-intervals so that a narrow resonance of H is found.
/// H empty: the elevation itself (H = 1).
double response_variance(const SeaSpectrum& spectrum, const ExcitationRao& H,
                         double w_lo, double w_hi);

/// A one-sided spectral density S_x(w) (x^2 s/rad).
using SpectralDensity = std::function<double(double)>;

/// std of the sample variance of a record of duration T (s) of a Gaussian
/// process of density S_x: sqrt((2 pi / T) int_{w_lo}^{w_hi} S_x^2 dw) (x^2).
double sample_variance_error(const SpectralDensity& Sx, double w_lo, double w_hi, double duration);
/// The same for x = H eta in the sea `spectrum` (S_x = |H|^2 S; H empty: eta).
double sample_variance_error(const SeaSpectrum& spectrum, const ExcitationRao& H,
                             double w_lo, double w_hi, double duration);
/// std over seeds of the sample variance of a record of duration T of
/// x = H eta in an IrregularWave of `components` bins over [w_lo, w_hi], about
/// response_variance(spectrum, H, w_lo, w_hi): the header's second formula.
double synthesis_variance_error(const SeaSpectrum& spectrum, const ExcitationRao& H,
                                double w_lo, double w_hi, int components, double duration);

}  // namespace slosh
