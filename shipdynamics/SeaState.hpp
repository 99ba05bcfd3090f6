#pragma once
// Roll in an irregular sea (README "Roll in irregular seas",
// docs/roll-model.md "The Cummins form"): per seed, one realisation of the
// sea (IrregularWave: random phases, one random frequency per bin), its roll
// moment through the ship's excitation RAO X44(w), and the Cummins roll
// equation with the scene's tank, run through the ramp and then over the
// record; roll and elevation statistics (SpectralEstimate.hpp) per seed and
// over the seeds. The seeds run at once on `jobs` threads, each with its own
// tank and integrator, and write only their own slot.
//
// The excitation is the table's X44 inside its frequencies and zero outside
// (RaoTail::Zero): the share of the wave variance outside the table is
// reported as a warning, never extrapolated. Welch segments: the largest
// power of two of samples within a quarter of the record.

#include "shipdynamics/IrregularWave.hpp"
#include "shipdynamics/RollExcitation.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/SeaStateSettings.hpp"
#include "shipdynamics/SpectralEstimate.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace slosh {

/// M_w(t) of one realisation of the sea (one virtual call per right-hand side).
class SeaStateMoment final : public RollExcitation {
 public:
  explicit SeaStateMoment(std::shared_ptr<const IrregularWave> sea) : sea_(std::move(sea)) {}
  double moment(double t) const override { return sea_->moment(t); }

 private:
  std::shared_ptr<const IrregularWave> sea_;
};

/// One realisation.
struct SeaStateSeed {
  std::uint64_t seed = 0;
  std::vector<double> time, roll, elevation;  ///< the record (after the ramp): s, rad, m
  RecordStatistics roll_stats;                ///< rad
  RecordStatistics wave_stats;                ///< m
  WelchSpectrum roll_spectrum;                ///< rad^2 s/rad
  WelchSpectrum wave_spectrum;                ///< m^2 s/rad
  /// The linear ballast ship's roll variance in this very realisation over an
  /// infinitely long record, sum |H(w_i)|^2 a_i^2 / 2 (rad^2; H as
  /// linear_roll_rao): what the record's variance scatters about.
  double linear_roll_variance = 0.0;
  SolverStats solver;
  double wall_s = 0.0;
  std::vector<std::string> warnings;
};

struct SeaStateResult {
  SeaStateSettings settings;
  std::vector<SeaStateSeed> seeds;
  SeedSpread roll_std, roll_significant, roll_max, wave_std;  ///< over the seeds: rad, rad, rad, m
  double band_low = 0.0, band_high = 0.0;  ///< rad/s, the synthesis band
  double table_share = 1.0;                ///< share of the wave variance inside the excitation table
  std::vector<double> spectrum_omega, spectrum_density;  ///< the target S(w) on the band (m^2 s/rad)
  /// The linear spectral prediction of the ballast ship (no tank, Bq = 0,
  /// linear restoring): sigma^2 = int |H|^2 S dw with H from the Cummins fit.
  double predicted_roll_std = 0.0;   ///< rad
  /// std of one record's sample roll variance about the prediction (rad^2):
  /// for this synthesis (fixed amplitudes, one frequency per bin), and for a
  /// Gaussian sea of the same spectrum (SpectralEstimate.hpp).
  double roll_variance_error_synthesis = 0.0;
  double roll_variance_error_gaussian = 0.0;
  std::vector<std::string> warnings;
};

/// Everything the sea needs from the scene: the Cummins radiation data (the
/// scene's, or fitted here when the scene did not ask for the form) and the RAO.
ExcitationRao roll_excitation_rao(const Ship& ship);
/// phi / eta of the linear ballast ship in the Cummins form (rad/m):
/// X44(w) / (Delta GM - (J_S + A(w)) w^2 + i w (B(w) + B_visc)),
/// A(w) = A44_inf + Im K_fit(iw) / w, B(w) = Re K_fit(iw).
ExcitationRao linear_roll_rao(const Ship& ship, const CumminsRoll& radiation);

/// What every seed of one sea state shares, prepared alike by every process
/// that runs some of its seeds (a shard, an MPI rank): the scene with its
/// radiation memory, the settings with their defaults resolved, the spectrum,
/// the excitation X44 and the linear ballast H, and the result's seed-free part.
struct SeaStatePlan {
  RollScene scene;
  SeaStateSettings settings;
  SeaSpectrum spectrum;
  ExcitationRao X, H;
  SeaStateResult head;  ///< everything but the seeds and the spreads over them
};

/// Checks the scene and settings (SceneError) and prepares the plan.
SeaStatePlan plan_seastate(const RollScene& scene, const SeaStateSettings& s);

/// Realisation i (seed settings.seed_base + i) with the scene's tank as it is;
/// throws SolverError when it fails. Independent of which seeds run beside it.
SeaStateSeed run_seastate_seed(const SeaStatePlan& plan, int i);

/// Realisations `which` at once on settings.jobs threads (0 = one per core;
/// the tank's own threads chosen so that the cores are not oversubscribed);
/// out[j] is realisation which[j]. progress(done, total) after each.
std::vector<SeaStateSeed> run_seastate_seeds(const SeaStatePlan& plan, const std::vector<int>& which,
                                             const std::function<void(int, int)>& progress = {});

/// The result from every realisation 0..seeds-1 in order: the spreads over the
/// seeds and the seeds' warnings.
SeaStateResult finish_seastate(const SeaStatePlan& plan, std::vector<SeaStateSeed> seeds);

/// Runs every seed; progress(done, total) after each. Throws SceneError for
/// bad settings and SimulationError when a seed fails (no partial result).
SeaStateResult run_seastate(const RollScene& scene, const SeaStateSettings& s,
                            const std::function<void(int, int)>& progress = {});

}  // namespace slosh
