// Irregular sea synthesis (shipdynamics/IrregularWave.hpp, docs/irregular-seas.md
// section 2): statistics of long records against the spectrum, reproducibility,
// and the one-component sea against the regular wave of docs/roll-model.md.

#include "shipdynamics/Errors.hpp"
#include "shipdynamics/IrregularWave.hpp"
#include "shipdynamics/RegularWave.hpp"
#include "shipdynamics/SpectralEstimate.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace slosh;

namespace {

std::vector<double> sample(const IrregularWave& wave, double dt, int n, bool moment = false) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = moment ? wave.moment(i * dt) : wave.elevation(i * dt);
  return x;
}

}  // namespace

TEST_CASE("The same seed repeats the sea bit for bit and other seeds differ", "[seas][synthesis]") {
  const SeaSpectrum s(SpectrumKind::Jonswap, 2.0, 8.0);
  IrregularWaveSettings a;
  a.seed = 42;
  const IrregularWave w1(s, a), w2(s, a);
  IrregularWaveSettings b = a;
  b.seed = 43;
  const IrregularWave w3(s, b);
  int differ = 0;
  for (double t = 0.0; t < 100.0; t += 0.7) {
    CHECK(w1.elevation(t) == w2.elevation(t));  // exact, not approximate
    if (w1.elevation(t) != w3.elevation(t)) ++differ;
  }
  CHECK(differ > 100);
  // The documented draw: per component the frequency inside its bin, then the
  // phase, each (r >> 11) 2^-53 of one mt19937_64 output; computed here anew.
  std::mt19937_64 engine(42);
  const auto [lo, hi] = s.band(a.band_fraction);
  const double dw = (hi - lo) / a.components;
  for (int i = 0; i < a.components; ++i) {
    const double u = static_cast<double>(engine() >> 11) / 9007199254740992.0;
    const double v = static_cast<double>(engine() >> 11) / 9007199254740992.0;
    const WaveComponent& c = w1.components()[i];
    REQUIRE(c.omega == lo + (i + u) * dw);
    REQUIRE(c.phase == 2.0 * M_PI * v);
    REQUIRE(c.amplitude == std::sqrt(2.0 * s.density(c.omega) * dw));
    REQUIRE(c.omega > lo + i * dw * (1.0 - 1e-12));  // one frequency inside each bin
    REQUIRE(c.omega < lo + (i + 1) * dw * (1.0 + 1e-12));
  }
  CHECK(w1.bin_width() == dw);
}

TEST_CASE("A long record's sample variance equals m0 within its statistical error", "[seas][synthesis]") {
  const SeaSpectrum s(SpectrumKind::Jonswap, 2.0, 8.0, 3.3);
  IrregularWaveSettings set;
  set.components = 300;
  set.seed = 7;
  const IrregularWave wave(s, set);
  const auto [lo, hi] = s.band(set.band_fraction);
  const double dt = 0.8, T = 4000.0 * s.tp();
  const auto x = sample(wave, dt, static_cast<int>(T / dt));
  const double var = std::pow(record_statistics(x).std, 2);
  // The band holds 99.7 % of m0; the record's variance scatters about it by
  // at most the Gaussian sample-variance error (docs section 4).
  const double expected = s.moment(0) * s.band_fraction(lo, hi);
  const double error = sample_variance_error(s, {}, lo, hi, T);
  CHECK(std::abs(var - expected) < 3.0 * error);
  CHECK(error < 0.02 * expected);  // the check is tight: 3 error < 6 % of m0
  // And the realisation's own sum a_i^2 / 2 within the same error.
  CHECK(std::abs(wave.variance() - expected) < 3.0 * error);
  // 4 sigma: Hs within the band's share.
  CHECK(record_statistics(x).significant == Approx(s.hs()).epsilon(0.03));
}

TEST_CASE("The record's Welch spectrum matches the sea spectrum", "[seas][synthesis]") {
  const SeaSpectrum s(SpectrumKind::Jonswap, 2.0, 8.0, 3.3);
  IrregularWaveSettings set;
  set.components = 400;
  set.seed = 11;
  const IrregularWave wave(s, set);
  const double dt = 0.8;
  const auto x = sample(wave, dt, 100000);  // 10000 Tp
  const WelchSpectrum W = welch(x, dt, 512);
  REQUIRE(W.segments > 300);
  // Where S exceeds a tenth of its peak, each Welch bin (a Hann-smoothed
  // average of ~2.3 components) lies within 15 % of S, and on average within 3 %.
  const double peak = s.density(s.peak_frequency());
  double sum_ratio = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < W.omega.size(); ++k) {
    const double S = s.density(W.omega[k]);
    if (S < 0.1 * peak) continue;
    CHECK(W.density[k] == Approx(S).epsilon(0.15));
    sum_ratio += W.density[k] / S;
    ++n;
  }
  REQUIRE(n > 10);
  CHECK(sum_ratio / n == Approx(1.0).epsilon(0.03));
}

TEST_CASE("A one-component sea is the regular wave of the roll model", "[seas][synthesis]") {
  // Regular wave: M_w = Delta GM alpha0 pi s_w sin(w t) D(t) (docs/roll-model.md).
  // Sea: eta = a cos(w t), X = -i Delta GM alpha0 k, a = H/2, s_w = H k / (2 pi).
  const double delta_GM = 3.7e4, alpha0 = 0.43, w = 6.1, g = 9.81, k = w * w / g, H = 0.02;
  RegularWave regular;
  regular.omega = w;
  regular.steepness = H * k / (2.0 * M_PI);
  regular.ramp.duration = 10.0 * regular.period();
  const double amplitude = RegularWave::moment_amplitude(delta_GM, alpha0, regular.steepness);
  const IrregularWave sea({{w, H / 2.0, 0.0}},
                          [&](double) { return std::complex<double>(0.0, -delta_GM * alpha0 * k); },
                          regular.ramp.duration);
  for (double t = 0.0; t < 30.0 * regular.period(); t += 0.0137) {
    const double expected = amplitude * std::sin(w * t) * regular.ramp.value(t);
    CHECK(sea.moment(t) == Approx(expected).margin(1e-12 * amplitude));
    CHECK(sea.elevation(t) == Approx(H / 2.0 * std::cos(w * t) * regular.ramp.value(t)).margin(1e-14));
  }
}

TEST_CASE("The moment follows the RAO's amplitude and phase component by component", "[seas][synthesis]") {
  const SeaSpectrum s(SpectrumKind::PiersonMoskowitz, 1.0, 6.0);
  IrregularWaveSettings set;
  set.components = 50;
  const auto rao = [](double w) { return std::polar(1000.0 * w, 0.3 * w - 1.0); };
  const IrregularWave wave(s, set, rao);
  for (double t : {0.0, 3.3, 47.1, 1234.5}) {
    double expected = 0.0;
    for (const auto& c : wave.components()) {
      expected += c.amplitude * 1000.0 * c.omega * std::cos(c.omega * t + c.phase + 0.3 * c.omega - 1.0);
    }
    CHECK(wave.moment(t) == Approx(expected).epsilon(1e-11));
  }
  // Without an RAO there is no moment.
  const IrregularWave bare(s, set);
  CHECK(bare.moment(12.0) == 0.0);
  // Over seeds the realisation's response variance is an unbiased estimate of
  // int |H|^2 S dw (one uniform frequency per bin): 40 seeds within 4 std errors.
  const auto [lo, hi] = s.band(set.band_fraction);
  const auto H = [](double w) { return std::complex<double>(1.0 / (1.0 - w * w + 0.2 * std::complex<double>(0, w))); };
  const double exact = response_variance(s, H, lo, hi);
  std::vector<double> v;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    set.seed = seed;
    v.push_back(IrregularWave(s, set).response_variance(H));
  }
  const SeedSpread spread = seed_spread(v);
  CHECK(std::abs(spread.mean - exact) < 4.0 * spread.std / std::sqrt(40.0));
  CHECK(spread.std > 0.0);
}

TEST_CASE("A tabulated RAO interpolates amplitude and unwrapped phase and refuses its outside", "[seas][synthesis]") {
  const std::vector<double> w{1.0, 2.0, 3.0};
  const auto rao = tabulated_rao(w, {10.0, 20.0, 40.0}, {3.0, -3.0, -2.0});
  CHECK(std::abs(rao(2.0)) == Approx(20.0));
  CHECK(std::arg(rao(1.0)) == Approx(3.0));
  CHECK(std::abs(rao(1.5)) == Approx(15.0));
  // 3 -> -3 rad is a step of 2 pi - 6 through pi (unwrapped), not of -6 through
  // 0: half way the phase is exactly pi, so the value is -15, not +15.
  CHECK(rao(1.5).real() == Approx(-15.0).epsilon(1e-12));
  CHECK(rao(1.5).imag() == Approx(0.0).margin(1e-12));
  CHECK_THROWS_AS(rao(3.5), HydroRangeError);
  CHECK(std::abs(tabulated_rao(w, {10.0, 20.0, 40.0}, {0.0, 0.0, 0.0}, RaoTail::Zero)(0.5)) == 0.0);
  CHECK(std::abs(tabulated_rao(w, {10.0, 20.0, 40.0}, {0.0, 0.0, 0.0}, RaoTail::HoldEnds)(9.0)) == 40.0);
  // The same table from complex values.
  const auto from_complex = tabulated_rao(w, {std::polar(10.0, 3.0), std::polar(20.0, -3.0), std::polar(40.0, -2.0)});
  CHECK(std::abs(from_complex(2.5) - rao(2.5)) < 1e-12);
  // A sea whose band leaves the table fails when it is built, not during a run.
  const SeaSpectrum s(SpectrumKind::Jonswap, 1.0, 3.0);
  CHECK_THROWS_AS(IrregularWave(s, IrregularWaveSettings{}, rao), HydroRangeError);
  IrregularWaveSettings inside;
  inside.omega_min = 1.2;
  inside.omega_max = 2.8;
  const IrregularWave narrow(s, inside, rao);
  for (const auto& c : narrow.components()) CHECK((c.omega >= 1.2 && c.omega <= 2.8));
}

TEST_CASE("The ramp brings the sea in smoothly", "[seas][synthesis]") {
  const SeaSpectrum s(SpectrumKind::Jonswap, 2.0, 8.0);
  IrregularWaveSettings set;
  const IrregularWave plain(s, set);
  set.ramp_duration = 80.0;
  const IrregularWave ramped(s, set);
  CHECK(ramped.elevation(0.0) == 0.0);
  CHECK(ramped.elevation(20.0) == Approx(plain.elevation(20.0) * 0.5 * (1.0 - std::cos(M_PI * 20.0 / 80.0))));
  CHECK(ramped.elevation(90.0) == plain.elevation(90.0));
}

TEST_CASE("Irregular wave settings are checked", "[seas][synthesis]") {
  const SeaSpectrum s(SpectrumKind::Jonswap, 2.0, 8.0);
  IrregularWaveSettings bad;
  bad.components = 0;
  CHECK_THROWS_AS(IrregularWave(s, bad), std::invalid_argument);
  bad = {};
  bad.omega_min = 2.0;
  bad.omega_max = 1.0;
  CHECK_THROWS_AS(IrregularWave(s, bad), std::invalid_argument);
  bad = {};
  bad.ramp_duration = -1.0;
  CHECK_THROWS_AS(IrregularWave(s, bad), std::invalid_argument);
  CHECK_THROWS_AS(IrregularWave(std::vector<WaveComponent>{{-1.0, 1.0, 0.0}}), std::invalid_argument);
}
