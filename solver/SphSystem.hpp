#pragma once
// The particle system of one SPH tank: state, the chosen pieces (kernel and
// viscosity through the force model, walls, density treatment, integrator)
// and the force evaluation that ties them together. Tank frame throughout
// (TankFrame.hpp; docs/sph.md says why). Quantities are per unit tank length.

#include "solver/CellList.hpp"
#include "solver/DensityTreatment.hpp"
#include "solver/EquationOfState.hpp"
#include "solver/ForceModel.hpp"
#include "solver/Integrators.hpp"
#include "solver/ParticleArrays.hpp"
#include "solver/SourceParticles.hpp"
#include "solver/SphSettings.hpp"
#include "solver/TankFrame.hpp"
#include "solver/Walls.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace slosh::sph {

/// Integral measures of the liquid at one instant (per unit tank length).
struct LiquidMeasures {
  Real moment_force = 0;      ///< N m/m, -sum m [r x f_pair]_x: the moment of the liquid on the walls
  Real angular_momentum = 0;  ///< kg m^2/s/m, inertial H = sum m [r x v]_x + phi' I
  Real weight_moment = 0;     ///< N m/m, sum m [r x g]_x
  Real inertia = 0;           ///< kg m^2/m, frozen-liquid inertia sum m |r|^2 about the roll axis
  Real centre_y = 0, centre_z = 0;  ///< m, centre of mass in the tank frame
  Real kinetic_energy = 0;    ///< J/m, relative to the tank
  Real max_speed = 0;         ///< m/s, relative to the tank
  Real mass = 0;              ///< kg/m, of the particles inside the tank (conservation check)
};

class SphSystem {
 public:
  explicit SphSystem(const SphSettings& s);

  const SphSettings& settings() const { return set_; }
  const TankGeometry& geometry() const { return geo_; }
  const TaitEquation& eos() const { return eos_; }
  Real h() const { return h_; }
  Real dx() const { return dx_; }
  Real sound_speed() const { return eos_.sound_speed(); }
  Real liquid_mass() const { return fluid_.mass * static_cast<Real>(fluid_.size()); }

  ParticleArrays& fluid() { return fluid_; }
  const ParticleArrays& fluid() const { return fluid_; }
  ParticleRates& rates() { return rates_; }
  const ParticleRates& rates() const { return rates_; }
  /// Dynamic boundary particles (density integrated), or nullptr.
  ParticleArrays* boundary() { return walls_->boundary(); }
  const ParticleArrays* boundary() const { return walls_->boundary(); }
  BoundaryRates& boundary_rates() { return brates_; }
  const std::vector<Real>& pressure() const { return p_; }

  Real time() const { return t_; }
  long steps() const { return steps_; }
  std::int64_t evaluations() const { return evaluations_; }
  /// Evaluations that searched for neighbours (the others reused the last search: particles unmoved).
  std::int64_t neighbour_searches() const { return searches_; }
  const FrameState& frame() const { return frame_; }
  const ForceModel& force_model() const { return *force_; }
  const Integrator& integrator() const { return *integrator_; }
  const Walls& walls() const { return *walls_; }
  const DensityTreatment& density_treatment() const { return *density_; }

  /// Starts from the current state at motion m (the time and the frame jump to m).
  void start_at(const RollMotion& m);
  /// The motion over the next interval; advance_to() interpolates inside it.
  void set_motion(const RollMotion& a, const RollMotion& b) { motion_.set(a, b); }
  /// Sub-steps to t_end (Courant steps, the last ones shortened to land on
  /// t_end). on_step(*this) is called after every step. Throws
  /// slosh::TankModelError on bad numbers, naming time, step and particle.
  template <class OnStep>
  void advance_to(Real t_end, OnStep&& on_step) {
    while (t_end - t_ > 1e-12 * (1.0 + std::abs(t_end))) {
      const Real remaining = t_end - t_;
      const Real dt_max = stable_dt();
      const Real n = std::ceil(remaining / dt_max);
      const Real dt = n <= 1.0 ? remaining : remaining / n;
      integrator_->step(*this, dt);
      t_ = n <= 1.0 ? t_end : t_ + dt;
      finish_step();
      on_step(*this);
    }
  }

  // Used by the integrators and the density treatments:
  /// Rates of the current state at time t (frame from the motion interval).
  void evaluate(Real t);
  /// The walls' kinematic conditions after a state update: impermeability (keep_inside), then the wall treatment's own.
  void constrain();
  /// Courant time step from the last evaluation (sph.md), also bounded by the force criterion.
  Real stable_dt() const;
  /// MLS densities of the fluid from the last evaluation's sources.
  void mls_density(std::vector<Real>& rho) const { force_->mls_density(sorted_, cells_, set_.threads, rho); }

  LiquidMeasures measure() const;
  /// Force of the walls on the fluid inside a box (N/m; ForceModel::wall_force), last evaluation.
  Vec2 wall_force(Real y0, Real y1, Real z0, Real z1) const {
    return force_->wall_force(sorted_, cells_, y0, y1, z0, z1);
  }
  /// Free-surface height (m, tank frame) on the vertical line at y: the highest
  /// point where the fluid fraction is 1/2, scanned upwards in steps of dx/4;
  /// the bottom's height if there is no liquid.
  Real surface_height_at(Real y) const;
  /// Shepard-interpolated pressure at a point (fluid and wall particles of the last evaluation).
  bool pressure_at(Vec2 point, Real& p) const { return force_->pressure_at(sorted_, cells_, point, p); }
  /// Throws slosh::TankModelError for a non-finite value, a particle outside
  /// the tank or a density outside the band.
  void check_state() const;

 private:
  void finish_step();
  void resort_by_cell();

  SphSettings set_;
  TankGeometry geo_;
  TaitEquation eos_;
  Real dx_ = 0, h_ = 0;
  std::unique_ptr<ForceModel> force_;
  std::unique_ptr<Walls> walls_;
  std::unique_ptr<DensityTreatment> density_;
  std::unique_ptr<Integrator> integrator_;
  PairSettings pair_;

  ParticleArrays fluid_;
  ParticleRates rates_;
  BoundaryRates brates_;
  std::vector<Real> p_;
  SourceParticles src_, sorted_;
  CellList cells_;
  CellList sort_cells_;  // for resort_by_cell (cells_ stays that of the last evaluation)
  std::vector<Real> eval_y_, eval_z_;  // fluid positions at the last neighbour search
  std::vector<std::size_t> perm_;
  std::vector<Real> scratch_;

  MotionInterval motion_;
  FrameState frame_;
  Real t_ = 0;
  long steps_ = 0;
  std::int64_t evaluations_ = 0, searches_ = 0;
};

}  // namespace slosh::sph
