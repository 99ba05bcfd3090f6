#pragma once
// The pair interactions of one force evaluation, behind a small interface
// that is called once per evaluation (never per pair). The implementation
// (ForceLoop.hpp) is a template over the kernel and the viscosity; the
// registry make_force_model() (ForceRegistry.cpp) instantiates it for every
// registered kernel (KernelTypes) and viscosity (ViscosityTypes) and picks
// the combination the scene names. The pair loop's accumulators and partner
// lists are not kept in the loop: they are scratch of the system
// (PairLoopScratch), so the loop itself is immutable.

#include "solver/CellList.hpp"
#include "solver/ParticleArrays.hpp"
#include "solver/SourceParticles.hpp"
#include "solver/TensileCorrection.hpp"
#include "solver/Viscosity.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace slosh::sph {

/// Switches and constants of the pair terms that are not template parameters.
struct PairSettings {
  Real h = 0.0;                 ///< m
  Real dx = 0.0;                ///< m, initial spacing (tensile correction reference W(dx))
  Real rho0 = 1000.0;           ///< kg/m^3
  Real sound_speed = 0.0;       ///< m/s
  bool xsph = false;
  Real xsph_eps = 0.5;
  bool tensile = false;
  TensileForm tensile_form = TensileForm::Monaghan;
  Real delta = 0.0;             ///< Fourtakas density diffusion coefficient; 0 = off
  Vec2 g{0.0, -9.81};           ///< m/s^2, gravity in the tank frame (hydrostatic part of delta-SPH)
  Real search_radius = 0.0;     ///< m, radius of the partner lists: the kernel's support plus the Verlet skin (0: the support)
  int threads = 1;
};

/// Where the pair loop's partners come from in one evaluation (docs/sph.md
/// "Performance and determinism", Verlet lists). The lists hold every pair
/// within PairSettings::search_radius of the positions the sources had at
/// the last cell sort; while no source has moved by more than half the skin
/// since, they hold every pair within the kernel's support now, and the
/// pairs beyond it add exact zeros.
struct PartnerSearch {
  bool reuse = false;             ///< the scratch's lists are those of these sources: no search
  const Real* y = nullptr;        ///< m, where to search (sorted order): the sources at the last cell sort
  const Real* z = nullptr;
};

/// Per-boundary-particle rates (dynamic boundary particles integrate density).
struct BoundaryRates {
  std::vector<Real> drho;
};

/// What the pair loop writes besides the rates, kept from one evaluation to
/// the next so that nothing is allocated per evaluation and the partner
/// lists of an unmoved state can be reused.
struct PairLoopScratch {
  /// Most bands of the pair loop. The bands are set by the particles' cell
  /// lines alone (each at least the stencil's reach wide, of about equal
  /// particle counts, ForceLoop.hpp), never by the thread count, so the sums
  /// do not depend on it. 32: enough for 16 threads on a tank of a few
  /// thousand particles (predicted pair-loop speed-ups 12.7 and 14.2 on 16
  /// threads, peer case and barge tank), where 64 cost 4 % on one thread in
  /// per-band overhead (docs/sph.md "Measured: issue 15, bands of cell columns").
  static constexpr int kBlocks = 32;

  /// The threads' share of the bands: thread t of T sweeps bands
  /// [first, last), contiguous runs of about 1/T of the work each, where
  /// band k's work is cumulative[k + 1] - cumulative[k] (a band goes to the
  /// thread whose share holds its middle). Only which thread sums a band
  /// depends on T, never a sum.
  static void thread_bands(const std::size_t* cumulative, int bands, int t, int T, int& first, int& last) {
    const std::size_t total = cumulative[bands];
    auto owner = [&](int blk) {
      const std::size_t mid2 = cumulative[blk] + cumulative[blk + 1];  // twice the middle
      return total == 0 ? 0
                        : static_cast<int>(std::min<std::size_t>(T - 1, mid2 * static_cast<std::size_t>(T) / (2 * total)));
    };
    first = 0;
    while (first < bands && owner(first) < t) ++first;
    last = first;
    while (last < bands && owner(last) == t) ++last;
  }

  // Sums of one particle in the symmetric pair loop, interleaved so that the
  // update of a partner touches one cache line, not one per field.
  struct alignas(32) PairSums {
    Real ay, az, drho, unused;
  };
  // The sums by sorted source index; the XSPH sums apart, used only when on.
  // All zero between evaluations: the pair loop zeroes each entry as it
  // reads it (new entries of a resize are zero too), so that no separate
  // pass clears them before the next evaluation.
  struct Accumulator {
    std::vector<PairSums> sums;
    std::vector<Vec2> xsph;
    void resize(std::size_t n, bool with_xsph) {
      sums.resize(n);
      xsph.resize(with_xsph ? n : 0);
    }
  };
  // Partners of each source of a band, in the order the search met them:
  // fluid partners of source a0 + k in fluid[fluid_begin[k], fluid_begin[k + 1]),
  // wall partners likewise. The capacity is kept from call to call.
  struct alignas(64) PartnerLists {  // a cache line of its own: each band's thread appends to its lists
    std::vector<std::uint32_t> fluid, wall, fluid_begin, wall_begin;
    void clear(std::size_t sources) {
      fluid.clear();
      wall.clear();
      fluid_begin.resize(sources + 1);
      wall_begin.resize(sources + 1);
    }
  };

  Accumulator acc;  ///< [0, n): own sums (a band writes its own rows), [n, 2n): halos
  PartnerLists lists[kBlocks];
  std::size_t lists_n = 0;  ///< the source count the lists were made for (0: none)
  /// The bands of the last evaluation: band k holds the sorted sources
  /// [band_begin[k], band_begin[k + 1]) (for benchmarks: how the loop can scale).
  std::vector<std::size_t> band_begin;
};

class ForceModel {
 public:
  virtual ~ForceModel() = default;
  virtual std::string kernel_name() const = 0;
  virtual std::string viscosity_name() const = 0;
  virtual Real support() const = 0;
  virtual Real W(Real r) const = 0;  ///< the kernel, for set-up and probes (not in pair loops)
  /// The build of the pair loop that runs on this processor: "avx512", "avx2+fma" or "baseline".
  virtual std::string instruction_set() const = 0;

  /// Pair sums over the cell-sorted sources: for every fluid source fills
  /// fy, fz (pair forces per unit mass), drho, uy/uz (XSPH correction only:
  /// the caller adds v) of `rates`, indexed by fluid index, and rates.sigma_max
  /// (over the pairs within the support); for every boundary source fills
  /// brates.drho. `search`: search the partners anew (at search.y, z with
  /// `cells`, within s.search_radius), or reuse the scratch's lists.
  virtual void evaluate(const SourceParticles& sorted, const CellList& cells, const PairSettings& s,
                        ParticleRates& rates, BoundaryRates& brates, const PartnerSearch& search,
                        PairLoopScratch& scratch) const = 0;
};

/// The pair loop of a registered kernel (by name) and viscosity (by its parameters).
std::unique_ptr<ForceModel> make_force_model(const std::string& kernel, const ViscosityParams& viscosity,
                                             const PairConstants& c);

}  // namespace slosh::sph
