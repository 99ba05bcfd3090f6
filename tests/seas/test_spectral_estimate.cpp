// Welch spectra, record and seed statistics, and the linear spectral
// prediction with its statistical error (shipdynamics/SpectralEstimate.hpp,
// docs/irregular-seas.md sections 3 and 4).

#include "shipdynamics/SpectralEstimate.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace slosh;

namespace {

// Standard normal variates by Box-Muller from raw 64-bit draws (test data only).
std::vector<double> white_noise(std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 e(seed);
  auto u = [&] { return (static_cast<double>(e() >> 11) + 0.5) / 9007199254740992.0; };
  std::vector<double> x(n);
  for (auto& v : x) v = sigma * std::sqrt(-2.0 * std::log(u())) * std::cos(2.0 * M_PI * u());
  return x;
}

}  // namespace

TEST_CASE("The Welch density integrates to the windowed variance (Parseval)", "[seas][welch]") {
  // One segment: sum_k density_k d_omega = sum (w y)^2 / sum w^2 exactly, with y
  // the mean-free series and w the periodic Hann window; even and odd lengths.
  for (int L : {256, 255, 1000}) {
    const auto x = white_noise(L, 1.3, 5);
    double mean = 0.0;
    for (double v : x) mean += v / L;
    double num = 0.0, den = 0.0;
    for (int n = 0; n < L; ++n) {
      const double w = 0.5 * (1.0 - std::cos(2.0 * M_PI * n / L));
      num += std::pow(w * (x[n] - mean), 2);
      den += w * w;
    }
    const WelchSpectrum W = welch(x, 0.1, L);
    CHECK(W.segments == 1);
    double integral = 0.0;
    for (double d : W.density) integral += d * W.d_omega;
    CHECK(integral == Approx(num / den).epsilon(1e-12));
    CHECK(W.d_omega == Approx(2.0 * M_PI / (L * 0.1)).epsilon(1e-15));
  }
}

TEST_CASE("Welch finds a sinusoid's frequency and power and the level of white noise", "[seas][welch]") {
  const double dt = 0.05, A = 0.7;
  const int L = 512;
  const double w0 = 37 * 2.0 * M_PI / (L * dt);  // on bin 37
  std::vector<double> x(20 * L);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 + A * std::cos(w0 * i * dt + 0.4);
  const WelchSpectrum W = welch(x, dt, L);
  CHECK(W.segments == 39);  // (20 L - L) / (L/2) + 1
  std::size_t kmax = 0;
  double total = 0.0;
  for (std::size_t k = 0; k < W.density.size(); ++k) {
    total += W.density[k] * W.d_omega;
    if (W.density[k] > W.density[kmax]) kmax = k;
  }
  CHECK(W.omega[kmax] == Approx(w0).epsilon(1e-12));
  CHECK(total == Approx(A * A / 2.0).epsilon(1e-9));  // the mean 2.0 is removed
  // White noise of variance s^2 sampled at dt: one-sided level s^2 dt / pi over [0, pi/dt].
  const double s = 0.8;
  const auto noise = white_noise(1 << 19, s, 9);
  const WelchSpectrum N = welch(noise, dt, 256);
  double level = 0.0;
  for (std::size_t k = 1; k + 1 < N.density.size(); ++k) level += N.density[k] / (N.density.size() - 2);
  CHECK(level == Approx(s * s * dt / M_PI).epsilon(0.01));  // 4000 segments x 127 bins: std ~0.2 %
  CHECK_THROWS_AS(welch(noise, dt, 4), std::invalid_argument);
  CHECK_THROWS_AS(welch(x, dt, static_cast<int>(x.size()) + 1), std::invalid_argument);
  CHECK_THROWS_AS(welch(x, 0.0, L), std::invalid_argument);
}

TEST_CASE("Record statistics of a sinusoid and the Student t interval over seeds", "[seas][statistics]") {
  std::vector<double> x;
  for (int i = 0; i < 10000; ++i) x.push_back(1.5 * std::sin(2.0 * M_PI * i / 100.0));
  const RecordStatistics r = record_statistics(x);
  CHECK(r.mean == Approx(0.0).margin(1e-12));
  CHECK(r.std == Approx(1.5 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(r.significant == Approx(4.0 * 1.5 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(r.max_abs == Approx(1.5).epsilon(1e-12));
  // t_{0.975, 4} = 2.7764 (any t table).
  const SeedSpread s = seed_spread({1.0, 2.0, 3.0, 4.0, 5.0});
  CHECK(s.mean == 3.0);
  CHECK(s.std == Approx(std::sqrt(2.5)));
  CHECK(s.ci_high - s.mean == Approx(2.7764 * std::sqrt(2.5) / std::sqrt(5.0)).epsilon(1e-4));
  CHECK(s.mean - s.ci_low == Approx(s.ci_high - s.mean));
  CHECK(std::isnan(seed_spread({2.0}).ci_low));
  // The 95 % interval covers the true mean in about 95 % of 400 experiments of 6 normal values.
  int covered = 0;
  for (int e = 0; e < 400; ++e) {
    const auto v = white_noise(6, 1.0, 1000 + e);
    const SeedSpread p = seed_spread(v);
    if (p.ci_low <= 0.0 && 0.0 <= p.ci_high) ++covered;
  }
  CHECK(covered > 400 * 0.95 - 3.0 * std::sqrt(400 * 0.95 * 0.05));
  CHECK(covered < 400 * 0.95 + 3.0 * std::sqrt(400 * 0.95 * 0.05));
}

TEST_CASE("The spectral prediction integrates a narrow resonance", "[seas][statistics]") {
  const SeaSpectrum s(SpectrumKind::PiersonMoskowitz, 2.0, 8.0);
  const auto [lo, hi] = s.band(1e-3);
  // H = 1: the band's share of m0; PM's share is exp(-5/4 x_hi^-4) - exp(-5/4 x_lo^-4).
  const double wp = s.peak_frequency();
  const double share = std::exp(-1.25 * std::pow(hi / wp, -4)) - std::exp(-1.25 * std::pow(lo / wp, -4));
  CHECK(response_variance(s, {}, lo, hi) == Approx(s.moment(0) * share).epsilon(1e-10));
  // A lightly damped oscillator (zeta = 0.002) at the peak against a brute-force
  // midpoint sum on 2e6 points.
  const double w0 = wp, zeta = 0.002;
  const auto H = [&](double w) { return 1.0 / std::complex<double>(w0 * w0 - w * w, 2.0 * zeta * w0 * w); };
  double brute = 0.0;
  const int n = 2000000;
  for (int i = 0; i < n; ++i) {
    const double w = lo + (i + 0.5) * (hi - lo) / n;
    brute += std::norm(H(w)) * s.density(w) * (hi - lo) / n;
  }
  CHECK(response_variance(s, H, lo, hi) == Approx(brute).epsilon(1e-6));
  // Narrow-band limit: int_0^inf |H|^2 dw = pi / (4 zeta w0^3), so sigma^2 ~ S(w0) times that.
  CHECK(response_variance(s, H, lo, hi) == Approx(M_PI * s.density(w0) / (4.0 * zeta * w0 * w0 * w0)).epsilon(0.01));
}

TEST_CASE("The Gaussian sample-variance error matches an AR(1) process in closed form and over seeds", "[seas][statistics]") {
  // x_n = phi x_n-1 + e_n: R_k = R_0 phi^|k|, R_0 = s^2 / (1 - phi^2), so
  // var(sigma_hat^2) = (2/N) sum_k R_k^2 = (2/N) R_0^2 (1 + phi^2) / (1 - phi^2);
  // one-sided density (s^2 dt / pi) / (1 - 2 phi cos(w dt) + phi^2) on [0, pi/dt].
  const double phi = 0.9, sig = 1.0, dt = 0.1;
  const int N = 4000;
  const double R0 = sig * sig / (1.0 - phi * phi);
  const double closed = std::sqrt(2.0 / N * R0 * R0 * (1.0 + phi * phi) / (1.0 - phi * phi));
  const SpectralDensity S = [&](double w) { return sig * sig * dt / M_PI / (1.0 - 2.0 * phi * std::cos(w * dt) + phi * phi); };
  const double predicted = sample_variance_error(S, 0.0, M_PI / dt, N * dt);
  CHECK(predicted == Approx(closed).epsilon(1e-8));
  std::vector<double> variances;
  for (int r = 0; r < 300; ++r) {
    const auto e = white_noise(N + 200, sig, 500 + r);
    std::vector<double> x;
    double v = 0.0;
    for (int i = 0; i < N + 200; ++i) {
      v = phi * v + e[i];
      if (i >= 200) x.push_back(v);  // past the start-up
    }
    variances.push_back(std::pow(record_statistics(x).std, 2));
  }
  // The std over 300 records is itself uncertain by 1/sqrt(2 * 299) = 4 %.
  CHECK(seed_spread(variances).std == Approx(predicted).epsilon(0.15));
}

namespace {

// std over 300 seeds of the sample variance of x = H eta (H empty: eta) over T.
double scatter_over_seeds(const SeaSpectrum& s, const ExcitationRao& H, int components, double T, double dt,
                          double& mean) {
  IrregularWaveSettings set;
  set.components = components;
  const int n = static_cast<int>(T / dt);
  std::vector<double> variances;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    set.seed = seed;
    const IrregularWave wave(s, set, H ? H : ExcitationRao([](double) { return std::complex<double>(1.0); }));
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = wave.moment(i * dt);
    variances.push_back(std::pow(record_statistics(x).std, 2));
  }
  const SeedSpread spread = seed_spread(variances);
  mean = spread.mean;
  return spread.std;
}

}  // namespace

TEST_CASE("The synthesis variance error matches the scatter over many seeds", "[seas][statistics]") {
  // 300 seeds per case: the measured std is uncertain by 4 %; allow 15 %.
  const SeaSpectrum s(SpectrumKind::Jonswap, 2.0, 8.0, 3.3);
  const auto [lo, hi] = s.band(1e-3);
  // dt = 0.8 s: the Nyquist frequency 3.9 rad/s lies above the band (3.2 rad/s).
  const double dt = 0.8, T = 40.0 * s.tp();
  const double gaussian = sample_variance_error(s, {}, lo, hi, T);
  CHECK(gaussian > 0.0);
  double mean = 0.0;

  SECTION("record shorter than the repeat time 2 pi / dw: close to Gaussian but below") {
    const int N = 300;
    CHECK(2.0 * M_PI / ((hi - lo) / N) > T);
    const double measured = scatter_over_seeds(s, {}, N, T, dt, mean);
    CHECK(measured == Approx(synthesis_variance_error(s, {}, lo, hi, N, T)).epsilon(0.15));
    CHECK(measured < 0.9 * gaussian);
    CHECK(std::abs(mean - response_variance(s, {}, lo, hi)) < 4.0 * measured / std::sqrt(300.0));
  }
  SECTION("record longer than the repeat time: far below Gaussian") {
    const int N = 60;
    CHECK(2.0 * M_PI / ((hi - lo) / N) < T);
    const double measured = scatter_over_seeds(s, {}, N, T, dt, mean);
    CHECK(measured == Approx(synthesis_variance_error(s, {}, lo, hi, N, T)).epsilon(0.15));
    CHECK(measured < 0.6 * gaussian);
  }
  SECTION("a resonance about one bin wide: the stratified-sampling term") {
    const int N = 60;
    const double w0 = s.peak_frequency() * 1.2, zeta = 0.05;
    const ExcitationRao H = [&](double w) { return w0 * w0 / std::complex<double>(w0 * w0 - w * w, 2.0 * zeta * w0 * w); };
    const double measured = scatter_over_seeds(s, H, N, T, dt, mean);
    CHECK(measured == Approx(synthesis_variance_error(s, H, lo, hi, N, T)).epsilon(0.15));
    CHECK(std::abs(mean - response_variance(s, H, lo, hi)) < 4.0 * measured / std::sqrt(300.0));
  }
}
