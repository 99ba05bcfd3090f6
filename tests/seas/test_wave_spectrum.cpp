// Wave spectra (shipdynamics/WaveSpectrum.hpp, docs/irregular-seas.md section 1)
// against closed forms written out here independently of the library.

#include "shipdynamics/WaveSpectrum.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using namespace slosh;

namespace {

// PM of DNV-RP-C205 (section 3.5) in its own words: S = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w/wp)^-4).
double pm_formula(double hs, double tp, double w) {
  const double wp = 2.0 * M_PI / tp;
  return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-1.25 * std::pow(w / wp, -4));
}
// JONSWAP of DNV-RP-C205 (section 3.5) with its A_gamma = 1 - 0.287 ln(gamma).
double jonswap_dnv(double hs, double tp, double gamma, double w) {
  const double wp = 2.0 * M_PI / tp;
  const double sigma = w <= wp ? 0.07 : 0.09;
  const double r = std::exp(-0.5 * std::pow((w - wp) / (sigma * wp), 2));
  return (1.0 - 0.287 * std::log(gamma)) * pm_formula(hs, tp, w) * std::pow(gamma, r);
}
// ITTC 1978: S = 173 Hs^2 T1^-4 w^-5 exp(-691 T1^-4 w^-4).
double ittc_formula(double hs, double t1, double w) {
  return 173.0 * hs * hs / std::pow(t1, 4) * std::pow(w, -5) * std::exp(-691.0 / (std::pow(t1, 4) * std::pow(w, 4)));
}

// int_0^inf S dw by the trapezoidal rule on 2e5 points of w in [0.2 wp, 400 wp]
// plus the w^-5 tail in closed form: independent of SeaSpectrum::moment.
double trapezoid_m0(const SeaSpectrum& s) {
  const double wp = s.peak_frequency(), a = 0.2 * wp, b = 400.0 * wp;
  const int n = 200000;
  // geometric grid: w = a (b/a)^u, dw = w ln(b/a) du
  const double L = std::log(b / a);
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = a * std::exp(L * i / n);
    sum += (i == 0 || i == n ? 0.5 : 1.0) * s.density(w) * w;
  }
  return sum * L / n + s.density(b) * b / 4.0;
}

}  // namespace

TEST_CASE("Every spectrum holds m0 = Hs^2 over 16 and Pierson-Moskowitz and JONSWAP exactly", "[seas][spectrum]") {
  const double hs = 2.5, tp = 9.0;
  for (double gamma : {1.0, 2.0, 3.3, 7.0}) {
    const SeaSpectrum j(SpectrumKind::Jonswap, hs, tp, gamma);
    CHECK(trapezoid_m0(j) == Approx(hs * hs / 16.0).epsilon(1e-6));
    CHECK(j.moment(0) == Approx(hs * hs / 16.0).epsilon(1e-10));
  }
  const SeaSpectrum pm(SpectrumKind::PiersonMoskowitz, hs, tp);
  CHECK(trapezoid_m0(pm) == Approx(hs * hs / 16.0).epsilon(1e-6));
  // ITTC's rounded constants: m0 = 173 Hs^2 / (4 691) = (692/691) Hs^2/16.
  const SeaSpectrum ittc(SpectrumKind::Ittc, hs, tp);
  CHECK(ittc.moment(0) == Approx(692.0 / 691.0 * hs * hs / 16.0).epsilon(1e-10));
  CHECK(trapezoid_m0(ittc) == Approx(692.0 / 691.0 * hs * hs / 16.0).epsilon(1e-6));
}

TEST_CASE("Pierson-Moskowitz moments equal their Gamma-function closed forms", "[seas][spectrum]") {
  // m_n = Hs^2 wp^n (5/64) (5/4)^((n-4)/4) Gamma(1 - n/4) (substitute u = 5/4 (wp/w)^4).
  const double hs = 1.5, tp = 7.0, wp = 2.0 * M_PI / tp;
  const SeaSpectrum pm(SpectrumKind::PiersonMoskowitz, hs, tp);
  for (int n = -1; n <= 3; ++n) {
    const double exact = hs * hs * std::pow(wp, n) * 5.0 / 64.0 * std::pow(1.25, (n - 4) / 4.0) * std::tgamma(1.0 - n / 4.0);
    CHECK(pm.moment(n) == Approx(exact).epsilon(1e-9));
  }
  CHECK_THROWS_AS(pm.moment(4), std::invalid_argument);  // the w^-5 tail: m4 diverges
  CHECK_THROWS_AS(pm.moment(-2), std::invalid_argument);
}

TEST_CASE("The spectra peak at 2 pi over Tp", "[seas][spectrum]") {
  const double tp = 6.0, wp = 2.0 * M_PI / tp;
  for (const SeaSpectrum& s : {SeaSpectrum(SpectrumKind::Jonswap, 2.0, tp, 3.3),
                               SeaSpectrum(SpectrumKind::Jonswap, 2.0, tp, 1.5),
                               SeaSpectrum(SpectrumKind::PiersonMoskowitz, 2.0, tp),
                               SeaSpectrum(SpectrumKind::Ittc, 2.0, tp)}) {
    CHECK(s.peak_frequency() == Approx(wp).epsilon(1e-15));
    // The ITTC constants put their peak within 1e-4 of wp; the others at wp exactly.
    CHECK(s.density(wp) > s.density(wp * (1.0 - 2e-4)));
    CHECK(s.density(wp) > s.density(wp * (1.0 + 2e-4)));
    CHECK(s.density(wp * 0.9) < s.density(wp));
    CHECK(s.density(wp * 1.1) < s.density(wp));
  }
}

TEST_CASE("JONSWAP with gamma 1 is Pierson-Moskowitz and has the DNV shape for every gamma", "[seas][spectrum]") {
  const double hs = 3.0, tp = 10.0, wp = 2.0 * M_PI / tp;
  const SeaSpectrum j1(SpectrumKind::Jonswap, hs, tp, 1.0);
  for (double x = 0.4; x < 6.0; x += 0.037) {
    CHECK(j1.density(x * wp) == Approx(pm_formula(hs, tp, x * wp)).epsilon(1e-12));
  }
  // For gamma > 1 our spectrum is DNV's times the constant C(gamma)/A_gamma
  // (both sigma sides), and A_gamma is within 2 % of the exact C for gamma <= 7.
  for (double gamma : {2.0, 3.3, 5.0, 7.0}) {
    const SeaSpectrum j(SpectrumKind::Jonswap, hs, tp, gamma);
    const double ratio = j.density(wp) / jonswap_dnv(hs, tp, gamma, wp);
    CHECK(std::abs(ratio - 1.0) < 0.02);
    for (double x : {0.7, 0.9, 0.95, 1.05, 1.1, 1.3, 2.0}) {
      CHECK(j.density(x * wp) / jonswap_dnv(hs, tp, gamma, x * wp) == Approx(ratio).epsilon(1e-12));
    }
  }
}

TEST_CASE("The ITTC spectrum takes T1 equal to 0.7718 Tp and its mean period is T1", "[seas][spectrum]") {
  const double hs = 2.0, tp = 8.0;
  const double t1 = ittc_mean_period(tp);
  CHECK(t1 / tp == Approx(0.7718).epsilon(1e-4));
  CHECK(ittc_peak_period(t1) == Approx(tp).epsilon(1e-14));
  const SeaSpectrum s(SpectrumKind::Ittc, hs, tp);
  for (double w : {0.4, 0.6, 0.785, 1.0, 1.7, 3.0}) CHECK(s.density(w) == Approx(ittc_formula(hs, t1, w)).epsilon(1e-12));
  // T1 = 2 pi m0 / m1 to the rounding of 691 (1e-4).
  CHECK(2.0 * M_PI * s.moment(0) / s.moment(1) == Approx(t1).epsilon(1e-4));
  // Same shape as PM of the same Hs and Tp up to the ITTC's rounding.
  const SeaSpectrum pm(SpectrumKind::PiersonMoskowitz, hs, tp);
  for (double w : {0.6, 0.785, 1.2}) CHECK(s.density(w) == Approx(pm.density(w)).epsilon(3e-3));
}

TEST_CASE("The default band ends where the spectrum falls to the fraction of its peak", "[seas][spectrum]") {
  for (const SeaSpectrum& s : {SeaSpectrum(SpectrumKind::Jonswap, 2.0, 8.0, 3.3),
                               SeaSpectrum(SpectrumKind::PiersonMoskowitz, 2.0, 8.0)}) {
    for (double fraction : {1e-2, 1e-3}) {
      const auto [lo, hi] = s.band(fraction);
      const double peak = s.density(s.peak_frequency());
      CHECK(s.density(lo) == Approx(fraction * peak).epsilon(1e-9));
      CHECK(s.density(hi) == Approx(fraction * peak).epsilon(1e-9));
      CHECK(lo < s.peak_frequency());
      CHECK(hi > s.peak_frequency());
    }
    // PM's energy above x = w/wp is 5/4 x^-4 of m0 for large x (tail c x^-5).
    const auto [lo, hi] = s.band(1e-3);
    CHECK(lo / s.peak_frequency() > 0.5);  // the band's ends in wp, for docs/irregular-seas.md
    CHECK(hi / s.peak_frequency() < 6.0);
    CHECK(s.band_fraction(lo, hi) > 0.995);
    CHECK(s.band_fraction(lo, hi) < 1.0);
  }
  const SeaSpectrum pm(SpectrumKind::PiersonMoskowitz, 2.0, 8.0);
  const double wp = pm.peak_frequency();
  CHECK(1.0 - pm.band_fraction(0.0, 10.0 * wp) == Approx(1.0 - std::exp(-1.25e-4)).epsilon(1e-6));
}

TEST_CASE("Spectra refuse impossible parameters by name", "[seas][spectrum]") {
  CHECK_THROWS_WITH(SeaSpectrum(SpectrumKind::Jonswap, 0.0, 8.0), Catch::Contains("hs"));
  CHECK_THROWS_WITH(SeaSpectrum(SpectrumKind::Jonswap, 2.0, -1.0), Catch::Contains("tp"));
  CHECK_THROWS_WITH(SeaSpectrum(SpectrumKind::Jonswap, 2.0, 8.0, 0.5), Catch::Contains("gamma"));
  CHECK_THROWS_WITH(SeaSpectrum(SpectrumKind::Jonswap, 2.0, 8.0, 11.0), Catch::Contains("gamma"));
  CHECK_THROWS_WITH(SeaSpectrum(SpectrumKind::Ittc, 2.0, std::nan("")), Catch::Contains("tp"));
  CHECK_NOTHROW(SeaSpectrum(SpectrumKind::PiersonMoskowitz, 2.0, 8.0, 0.5));  // gamma is JONSWAP's only
  CHECK_THROWS_AS(SeaSpectrum(SpectrumKind::Jonswap, 2.0, 8.0).band(1.5), std::invalid_argument);
  // Scaling: S is proportional to Hs^2 at fixed Tp.
  CHECK(SeaSpectrum(SpectrumKind::Jonswap, 4.0, 8.0).density(0.8) ==
        Approx(4.0 * SeaSpectrum(SpectrumKind::Jonswap, 2.0, 8.0).density(0.8)).epsilon(1e-12));
}
