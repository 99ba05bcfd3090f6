#pragma once
// One-sided wave spectra S(w) of a long-crested sea (docs/irregular-seas.md
// section 1). S is a density in rad/s: units m^2 s/rad, and the variance of
// the surface elevation is m0 = int_0^inf S(w) dw = (Hs / 4)^2 for every kind.
//
//   PiersonMoskowitz  S = (5/16) Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4)
//                     (DNV-RP-C205 section 3.5; m0 = Hs^2/16 exactly)
//   Jonswap           S = C(gamma) S_PM(w) gamma^r,
//                     r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)),
//                     sigma = 0.07 (w <= wp), 0.09 (w > wp)
//                     (Hasselmann et al. 1973). C(gamma) is computed by
//                     quadrature so that m0 = Hs^2/16 holds exactly (to 1e-9);
//                     DNV-RP-C205's closed form A_gamma = 1 - 0.287 ln(gamma)
//                     is within 2 % of it for 1 <= gamma <= 7 and is not used.
//   Ittc              S = 173 Hs^2 T1^-4 w^-5 exp(-691 T1^-4 w^-4)
//                     (ITTC 1978 two-parameter spectrum), T1 = 2 pi m0/m1 the
//                     mean period. The struct is given Tp like the other two;
//                     T1 = ittc_mean_period(Tp) = (4/5)^(1/4) / Gamma(3/4) Tp
//                     = 0.7718 Tp. The ITTC constants are rounded: its m0 is
//                     Hs^2/15.98 (0.15 % above Hs^2/16) and its peak lies
//                     within 1e-4 of 2 pi / Tp.
//
// wp = 2 pi / Tp. All three have the w^-5 tail, so moment(n) exists for n <= 3.

#include <utility>

namespace slosh {

enum class SpectrumKind { Jonswap, PiersonMoskowitz, Ittc };

/// "jonswap", "pierson_moskowitz", "ittc" (the scene's spelling).
const char* spectrum_kind_name(SpectrumKind kind);

/// T1 = (4/5)^(1/4) / Gamma(3/4) Tp, the mean period of a w^-5 exp(-w^-4)
/// spectrum whose peak period is Tp (s).
double ittc_mean_period(double tp);
/// The inverse: Tp of an ITTC spectrum of mean period T1 (s).
double ittc_peak_period(double t1);

class SeaSpectrum {
 public:
  /// hs: significant wave height (m, > 0); tp: peak period (s, > 0);
  /// gamma: JONSWAP peak enhancement (1 <= gamma <= 10; ignored by the other
  /// kinds). Throws std::invalid_argument naming the bad parameter.
  SeaSpectrum(SpectrumKind kind, double hs, double tp, double gamma = 3.3);

  SpectrumKind kind() const { return kind_; }
  double hs() const { return hs_; }
  double tp() const { return tp_; }
  double gamma() const { return gamma_; }
  double peak_frequency() const;  ///< wp = 2 pi / Tp (rad/s)

  /// S(w), m^2 s/rad; 0 for w <= 0.
  double density(double w) const;
  /// m_n = int_0^inf w^n S(w) dw (m^2 (rad/s)^n), by quadrature; n in [-1, 3].
  double moment(int n) const;
  /// [w_lo, w_hi] (rad/s) outside which S(w) < fraction * S(wp): the default
  /// synthesis band. fraction in (0, 1).
  std::pair<double, double> band(double fraction = 1e-3) const;
  /// The share of m0 that lies inside [w_lo, w_hi].
  double band_fraction(double w_lo, double w_hi) const;

 private:
  SpectrumKind kind_;
  double hs_, tp_, gamma_;
  double scale_ = 1.0;  ///< C(gamma) for Jonswap, 1 otherwise
  /// S in the dimensionless frequency x = w / wp, without Hs^2 / wp.
  double shape(double x) const;
};

}  // namespace slosh
