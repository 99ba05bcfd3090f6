#pragma once
// The settings of an irregular-sea run (scene section `seastate:`, options
// of `slosh seastate`; docs/irregular-seas.md and README "Roll in irregular
// seas"). The heading is the ship file's hydro.heading_deg (the excitation
// RAO is read at it).

#include "shipdynamics/WaveSpectrum.hpp"

#include <cstdint>

namespace slosh {

struct SeaStateSettings {
  SpectrumKind spectrum = SpectrumKind::Jonswap;
  double hs = 0.0;              ///< significant wave height, m
  double tp = 0.0;              ///< peak period, s
  double gamma = 3.3;           ///< JONSWAP peak enhancement
  double duration = 0.0;        ///< s, the record the statistics are taken over (after the ramp)
  double ramp_duration = 0.0;   ///< s, sin^2 ramp on the sea before the record; 0 = 10 Tp
  double sample_interval = 0.0; ///< s, spacing of the record; 0 = Tp / 32
  int seeds = 1;                ///< independent realisations
  std::uint64_t seed_base = 1;  ///< seed of the first realisation; the others follow
  int components = 300;         ///< regular components of each realisation
  int jobs = 0;                 ///< realisations run at once; 0 = one per core
};

}  // namespace slosh
