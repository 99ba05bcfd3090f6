// Wave spectra (docs/irregular-seas.md section 1).
#include "shipdynamics/WaveSpectrum.hpp"

#include <gsl/gsl_integration.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace slosh {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

/// (4/5)^(1/4) / Gamma(3/4): T1 / Tp of a spectrum A w^-5 exp(-B w^-4).
/// Peak wp = (4B/5)^(1/4); m1/m0 = Gamma(3/4) B^(1/4).
double mean_to_peak_ratio() { return std::pow(0.8, 0.25) / std::tgamma(0.75); }

/// int_a^b f(x) dx by composite 16-point Gauss-Legendre on `pieces` geometric
/// sub-intervals (0 < a < b). Fixed rules, no GSL error handler involved.
template <class F>
double geometric_quadrature(F f, double a, double b, int pieces) {
  static const std::unique_ptr<gsl_integration_glfixed_table, decltype(&gsl_integration_glfixed_table_free)>
      table(gsl_integration_glfixed_table_alloc(16), gsl_integration_glfixed_table_free);
  const double ratio = std::pow(b / a, 1.0 / pieces);
  double sum = 0.0, lo = a;
  for (int p = 0; p < pieces; ++p) {
    const double hi = (p + 1 == pieces) ? b : lo * ratio;
    for (int q = 0; q < 16; ++q) {
      double x = 0.0, w = 0.0;
      gsl_integration_glfixed_point(lo, hi, q, &x, &w, table.get());
      sum += w * f(x);
    }
    lo = hi;
  }
  return sum;
}

// Dimensionless range of the quadratures: below x = 0.15 every shape is below
// exp(-1.25 / 0.15^4) ~ 1e-107 of its peak; above x = 2000 the w^-5 tail is
// added in closed form.
constexpr double kXLow = 0.15, kXHigh = 2000.0;
constexpr int kPieces = 600;

}  // namespace

const char* spectrum_kind_name(SpectrumKind kind) {
  switch (kind) {
    case SpectrumKind::Jonswap: return "jonswap";
    case SpectrumKind::PiersonMoskowitz: return "pierson_moskowitz";
    case SpectrumKind::Ittc: return "ittc";
  }
  return "?";
}

double ittc_mean_period(double tp) { return mean_to_peak_ratio() * tp; }
double ittc_peak_period(double t1) { return t1 / mean_to_peak_ratio(); }

SeaSpectrum::SeaSpectrum(SpectrumKind kind, double hs, double tp, double gamma)
    : kind_(kind), hs_(hs), tp_(tp), gamma_(gamma) {
  auto refuse = [](const char* name, double v, const char* expected) {
    std::ostringstream s;
    s << "wave spectrum: " << name << " = " << v << ", expected " << expected;
    throw std::invalid_argument(s.str());
  };
  if (!(hs > 0.0) || !std::isfinite(hs)) refuse("hs", hs, "a finite height > 0 m");
  if (!(tp > 0.0) || !std::isfinite(tp)) refuse("tp", tp, "a finite period > 0 s");
  if (kind == SpectrumKind::Jonswap) {
    if (!(gamma >= 1.0 && gamma <= 10.0)) refuse("gamma", gamma, "1 <= gamma <= 10");
    // C(gamma): int_0^inf shape dx must be 1/16 (m0 = Hs^2 / 16).
    scale_ = 1.0;
    const double integral = moment(0) / (hs_ * hs_);
    scale_ = (1.0 / 16.0) / integral;
  } else {
    gamma_ = 1.0;
  }
}

double SeaSpectrum::peak_frequency() const { return kTwoPi / tp_; }

double SeaSpectrum::shape(double x) const {
  if (!(x > 0.0)) return 0.0;
  const double x4 = x * x * x * x;
  switch (kind_) {
    case SpectrumKind::PiersonMoskowitz:
    case SpectrumKind::Jonswap: {
      const double e = -1.25 / x4;
      if (e < -700.0) return 0.0;  // exp underflows; x^-5 would overflow first
      double s = (5.0 / 16.0) / (x4 * x) * std::exp(e);
      if (kind_ == SpectrumKind::Jonswap) {
        const double sigma = x <= 1.0 ? 0.07 : 0.09;
        const double r = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
        s *= scale_ * std::pow(gamma_, r);
      }
      return s;
    }
    case SpectrumKind::Ittc: {
      // S = 173 Hs^2 T1^-4 w^-5 exp(-691 T1^-4 w^-4) with w = x wp:
      // = Hs^2 / wp * 173 q^-4 x^-5 exp(-691 q^-4 x^-4), q = wp T1.
      const double q = kTwoPi * mean_to_peak_ratio();
      const double q4 = q * q * q * q;
      const double e = -691.0 / (q4 * x4);
      if (e < -700.0) return 0.0;
      return 173.0 / q4 / (x4 * x) * std::exp(e);
    }
  }
  return 0.0;
}

double SeaSpectrum::density(double w) const {
  const double wp = peak_frequency();
  return hs_ * hs_ / wp * shape(w / wp);
}

double SeaSpectrum::moment(int n) const {
  if (n < -1 || n > 3) {
    throw std::invalid_argument("wave spectrum: moment(" + std::to_string(n) +
                                ") does not exist for a w^-5 tail (expected -1 <= n <= 3)");
  }
  // m_n = Hs^2 wp^n int x^n shape(x) dx; the tail above kXHigh, where shape
  // is c x^-5 to 1e-13, is int x^n c x^-5 = X^(n+1) shape(X) / (4 - n).
  auto integrand = [&](double x) { return std::pow(x, n) * shape(x); };
  double integral = geometric_quadrature(integrand, kXLow, kXHigh, kPieces);
  integral += std::pow(kXHigh, n + 1) * shape(kXHigh) / (4.0 - n);
  const double wp = peak_frequency();
  return hs_ * hs_ * std::pow(wp, n) * integral;
}

double SeaSpectrum::band_fraction(double w_lo, double w_hi) const {
  const double wp = peak_frequency();
  const double a = std::max(w_lo / wp, kXLow);
  const double b = w_hi / wp;
  if (!(b > a)) return 0.0;
  const double inside = geometric_quadrature([&](double x) { return shape(x); }, a, b, kPieces);
  return inside * hs_ * hs_ / moment(0);
}

std::pair<double, double> SeaSpectrum::band(double fraction) const {
  if (!(fraction > 0.0 && fraction < 1.0)) {
    std::ostringstream s;
    s << "wave spectrum: band fraction " << fraction << ", expected 0 < fraction < 1";
    throw std::invalid_argument(s.str());
  }
  // The peak: x = 1 for PM and JONSWAP (both factors peak there), (4B/5)^(1/4)
  // in x for the ITTC constants (1 within 1e-4).
  double x_peak = 1.0;
  if (kind_ == SpectrumKind::Ittc) {
    const double q = kTwoPi * mean_to_peak_ratio();
    x_peak = std::pow(4.0 * 691.0 / 5.0, 0.25) / q;
  }
  const double level = fraction * shape(x_peak);
  // Each shape rises monotonically below its peak and falls above it: bisect.
  auto bisect = [&](double lo, double hi, bool rising) {
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      const bool above = shape(mid) >= level;
      if (above == rising) hi = mid; else lo = mid;
    }
    return 0.5 * (lo + hi);
  };
  double upper = 2.0 * x_peak;
  while (shape(upper) >= level) upper *= 2.0;
  const double wp = peak_frequency();
  return {wp * bisect(kXLow, x_peak, true), wp * bisect(x_peak, upper, false)};
}

}  // namespace slosh
