// Welch spectra, record statistics and the linear spectral prediction
// (docs/irregular-seas.md sections 3 and 4).
#include "shipdynamics/SpectralEstimate.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace slosh {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

/// int_a^b f by composite 10-point Gauss-Legendre on `pieces` equal
/// sub-intervals: fixed rules (no GSL error handler), fine enough for a
/// resonance a few thousandths of the band wide.
template <class F>
double composite_quadrature(F f, double a, double b, int pieces) {
  static const std::unique_ptr<gsl_integration_glfixed_table, decltype(&gsl_integration_glfixed_table_free)>
      table(gsl_integration_glfixed_table_alloc(10), gsl_integration_glfixed_table_free);
  const double h = (b - a) / pieces;
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const double lo = a + p * h, hi = (p + 1 == pieces) ? b : lo + h;
    for (int q = 0; q < 10; ++q) {
      double x = 0.0, w = 0.0;
      gsl_integration_glfixed_point(lo, hi, q, &x, &w, table.get());
      sum += w * f(x);
    }
  }
  return sum;
}

constexpr int kBandPieces = 4096;

void check_band(double w_lo, double w_hi) {
  if (!(w_lo >= 0.0 && w_hi > w_lo && std::isfinite(w_hi))) {
    std::ostringstream s;
    s << "spectral prediction: band [" << w_lo << ", " << w_hi << "] rad/s, expected 0 <= w_lo < w_hi";
    throw std::invalid_argument(s.str());
  }
}

}  // namespace

WelchSpectrum welch(const std::vector<double>& x, double dt, int segment) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("welch: dt must be finite and > 0 s");
  if (segment < 8 || static_cast<std::size_t>(segment) > x.size()) {
    std::ostringstream s;
    s << "welch: segment length " << segment << ", expected 8 <= L <= " << x.size() << " (the record length)";
    throw std::invalid_argument(s.str());
  }
  const std::size_t L = static_cast<std::size_t>(segment);
  const std::size_t hop = L / 2;  // 50 % overlap
  const std::size_t count = (x.size() - L) / hop + 1;

  // Periodic Hann window (sums to a constant at 50 % overlap) and its power.
  std::vector<double> window(L);
  double window_power = 0.0;
  for (std::size_t n = 0; n < L; ++n) {
    window[n] = 0.5 * (1.0 - std::cos(kTwoPi * static_cast<double>(n) / static_cast<double>(L)));
    window_power += window[n] * window[n];
  }

  std::unique_ptr<gsl_fft_real_wavetable, decltype(&gsl_fft_real_wavetable_free)> wavetable(
      gsl_fft_real_wavetable_alloc(L), gsl_fft_real_wavetable_free);
  std::unique_ptr<gsl_fft_real_workspace, decltype(&gsl_fft_real_workspace_free)> workspace(
      gsl_fft_real_workspace_alloc(L), gsl_fft_real_workspace_free);
  if (!wavetable || !workspace) throw std::runtime_error("welch: GSL could not allocate the FFT tables");

  const std::size_t bins = L / 2 + 1;
  std::vector<double> power(bins, 0.0), data(L), unpacked(2 * L);
  for (std::size_t s = 0; s < count; ++s) {
    // The segment without its mean, windowed.
    const double* seg = x.data() + s * hop;
    double mean = 0.0;
    for (std::size_t n = 0; n < L; ++n) mean += seg[n];
    mean /= static_cast<double>(L);
    for (std::size_t n = 0; n < L; ++n) data[n] = window[n] * (seg[n] - mean);
    if (gsl_fft_real_transform(data.data(), 1, L, wavetable.get(), workspace.get()) != 0 ||
        gsl_fft_halfcomplex_unpack(data.data(), unpacked.data(), 1, L) != 0) {
      throw std::runtime_error("welch: gsl_fft_real_transform failed");
    }
    for (std::size_t k = 0; k < bins; ++k) {
      power[k] += unpacked[2 * k] * unpacked[2 * k] + unpacked[2 * k + 1] * unpacked[2 * k + 1];
    }
  }

  // Two-sided density in Hz |Y_k|^2 dt / sum w^2; one-sided doubles every bin
  // but k = 0 and (L even) the Nyquist bin; in rad/s divide by 2 pi.
  WelchSpectrum out;
  out.segments = static_cast<int>(count);
  out.d_omega = kTwoPi / (static_cast<double>(L) * dt);
  out.omega.resize(bins);
  out.density.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    const bool single = (k == 0) || (L % 2 == 0 && k == L / 2);
    out.omega[k] = static_cast<double>(k) * out.d_omega;
    out.density[k] = (single ? 1.0 : 2.0) * power[k] / static_cast<double>(count) * dt / (window_power * kTwoPi);
  }
  return out;
}

RecordStatistics record_statistics(const std::vector<double>& x) {
  if (x.empty()) throw std::invalid_argument("record statistics: the record is empty");
  RecordStatistics r;
  for (double v : x) r.mean += v;
  r.mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) {
    ss += (v - r.mean) * (v - r.mean);
    r.max_abs = std::max(r.max_abs, std::abs(v));
  }
  r.std = std::sqrt(ss / static_cast<double>(x.size()));
  r.significant = 4.0 * r.std;
  return r;
}

SeedSpread seed_spread(const std::vector<double>& values, double confidence) {
  if (values.empty()) throw std::invalid_argument("seed spread: no values");
  if (!(confidence > 0.0 && confidence < 1.0)) throw std::invalid_argument("seed spread: confidence must lie in (0, 1)");
  SeedSpread s;
  s.count = static_cast<int>(values.size());
  s.confidence = confidence;
  for (double v : values) s.mean += v;
  s.mean /= s.count;
  if (s.count < 2) {
    s.std = s.ci_low = s.ci_high = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(ss / (s.count - 1));
  const double t = gsl_cdf_tdist_Pinv(0.5 * (1.0 + confidence), s.count - 1);
  const double half = t * s.std / std::sqrt(static_cast<double>(s.count));
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

double response_variance(const SeaSpectrum& spectrum, const ExcitationRao& H, double w_lo, double w_hi) {
  check_band(w_lo, w_hi);
  return composite_quadrature(
      [&](double w) { return (H ? std::norm(H(w)) : 1.0) * spectrum.density(w); }, w_lo, w_hi, kBandPieces);
}

double sample_variance_error(const SpectralDensity& Sx, double w_lo, double w_hi, double duration) {
  check_band(w_lo, w_hi);
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("sample variance error: duration must be finite and > 0 s");
  }
  const double integral = composite_quadrature(
      [&](double w) {
        const double s = Sx(w);
        return s * s;
      },
      w_lo, w_hi, kBandPieces);
  return std::sqrt(kTwoPi / duration * integral);
}

double sample_variance_error(const SeaSpectrum& spectrum, const ExcitationRao& H, double w_lo, double w_hi,
                             double duration) {
  return sample_variance_error([&](double w) { return (H ? std::norm(H(w)) : 1.0) * spectrum.density(w); },
                               w_lo, w_hi, duration);
}

double synthesis_variance_error(const SeaSpectrum& spectrum, const ExcitationRao& H, double w_lo, double w_hi,
                                int components, double duration) {
  check_band(w_lo, w_hi);
  if (components < 1) throw std::invalid_argument("synthesis variance error: components must be >= 1");
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("synthesis variance error: duration must be finite and > 0 s");
  }
  const auto Sx = [&](double w) { return (H ? std::norm(H(w)) : 1.0) * spectrum.density(w); };
  const double dw = (w_hi - w_lo) / components;

  // Per bin: the mean and mean square of S_x over the bin give int S_x^2 and
  // the stratified-sampling variance dw^2 (<S_x^2> - <S_x>^2) of sum S_x(w_i) dw.
  const int pieces = std::max(1, kBandPieces / components);
  double integral_sq = 0.0, stratified = 0.0;
  for (int i = 0; i < components; ++i) {
    const double a = w_lo + i * dw, b = (i + 1 == components) ? w_hi : a + dw;
    const double mean = composite_quadrature(Sx, a, b, pieces) / dw;
    const double mean_sq = composite_quadrature([&](double w) { const double s = Sx(w); return s * s; }, a, b, pieces) / dw;
    integral_sq += mean_sq * dw;
    stratified += dw * dw * std::max(0.0, mean_sq - mean * mean);
  }

  // Cross terms of pairs of components, the pair in one bin missing:
  // I(x) = 2 int_0^1 (1 - v) sinc^2(v x) dv, x = dw T / 2.
  const double x = 0.5 * dw * duration;
  const double I = 2.0 * composite_quadrature(
                             [&](double v) {
                               const double y = v * x;
                               const double sinc = y < 1e-8 ? 1.0 : std::sin(y) / y;
                               return (1.0 - v) * sinc * sinc;
                             },
                             0.0, 1.0, std::max(16, static_cast<int>(x)));
  const double cross = integral_sq * std::max(0.0, kTwoPi / duration - dw * I);
  return std::sqrt(cross + stratified);
}

}  // namespace slosh
