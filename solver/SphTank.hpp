#pragma once
// SphTank: the 2-D SPH liquid behind the tank-moment interface. A sub-stepped
// tank (dof() = 0): advance() runs the particles with their own Courant steps
// from the ship's motion at one coupling time to the next; load() returns what
// was measured at the end of the last advance, with the frozen-liquid inertia
// as the implicit part (TankModel.hpp):
//   inertia = L sum m |r|^2,   moment = M_measured + inertia phi''_measured,
// so that liquid_moment(load, phi'') reproduces the measured moment at phi''.

#include "shipdynamics/TankModel.hpp"
#include "solver/ParticleSnapshots.hpp"
#include "solver/SensorAccumulator.hpp"
#include "solver/SensorFilter.hpp"
#include "solver/SphSystem.hpp"

#include <memory>
#include <string>

#include <vector>

namespace slosh::sph {

enum class MomentMethod {
  Force,      ///< -sum m [r x f_pair]_x at the end of the interval (docs/sph.md "What it measures", route 1)
  Kinematic,  ///< -dH/dt + sum m [r x g]_x, dH/dt from a quadratic fit of H over the interval (route 2)
};

/// A wall pressure sensor of the study's method (docs/sph.md "What it measures"): the force of the
/// wall particles on the fluid strip in front of it, over its length.
struct PressureSensor {
  enum class Wall { Left, Right, Bottom, Roof } wall = Wall::Left;
  Real at = 0.0;      ///< m: height above the bottom (side walls) or y (bottom, roof)
  Real length = 0.0;  ///< m, d_s
};

struct SphTankSettings {
  SphSettings sph;
  std::vector<PressureSensor> sensors;
  Real sensor_wet_threshold = 0.02;  ///< fraction of P0 = rho0 g depth above which a sensor counts as wetted
  Real sensor_time_constant = 0.0;   ///< s, first-order low-pass of the sensor signal before peaks and impulses (SensorFilter.hpp); 0: none
  std::vector<Real> probes_y;     ///< m, free-surface elevation probes at these y
  std::string snapshot_base;      ///< snapshots to <base>.h5 / <base>.xmf; empty: none
  Real snapshot_interval = 0.0;   ///< s, between snapshots (at the first coupling time past each multiple)
  Real length = 1.0;              ///< m, tank length along x (2-D results are multiplied by it)
  Real coupling_interval = 0.01;  ///< s, longest interval between advance() calls
  MomentMethod moment_method = MomentMethod::Kinematic;
  /// The damped settling phase before the first advance (SphSystem::settle;
  /// scene key `sph.settling`): seconds, 0 for none, and the damping time.
  Real settling_duration = 0.0, settling_damping_time = 0.0;
};

/// What the tank measured and accumulated besides the particles (part of its state).
struct SphTankRecord {
  bool started = false;
  std::vector<double> ht, hv;  ///< (t, H) samples over the current interval
  double last_h = 0.0;         ///< H at the end of the last interval (per unit length)
  double moment_force = 0.0, moment_kinematic = 0.0, inertia = 0.0, phi_ddot = 0.0;
  LiquidMeasures last;
  std::vector<SensorFilter> sensor_filters;    ///< one per sensor: the signal the statistics see
  std::vector<SensorAccumulator> sensor_stats;  ///< one per sensor: peak and wetted integral since the last sample
};

/// The whole evolving state of an SphTank (save() / restore()): the
/// particle system's state and the tank's record. The snapshot schedule is
/// not part of it (a snapshot written is not undone, nor written twice).
struct SphTankState final : slosh::TankState {
  SphState system;
  SphTankRecord record;
  bool sampled = false;  ///< sample() was called since the last advance
};

class SphTank final : public slosh::TankModel {
 public:
  explicit SphTank(const SphTankSettings& s);

  std::string kind() const override { return "sph"; }
  /// Linear first sloshing frequency sqrt(g k1 tanh(k1 d)), k1 = pi/B (docs/multimodal.md section 0).
  double natural_frequency() const override;
  void set_output_folder(const std::string& folder) override;
  void load(const slosh::RollMotion& m, const double* q, const double* q_dot, slosh::TankLoad& out) const override;
  double coupling_interval() const override { return set_.coupling_interval; }
  /// A copy of the state after the last advance (an SphTankState).
  std::unique_ptr<slosh::TankState> save() const override;
  /// Puts back a state save() returned: the tank then continues bit for bit
  /// as it did right after that save.
  void restore(const slosh::TankState& state) override;
  /// Per sensor: `sph_p_<wall>_<at>` (wall force, Instant), `..._shepard`
  /// (Instant), `..._peak` (MaxSinceSample of the wall-force pressure over the
  /// SPH steps) and `..._impulse` (IntegralSinceSample of its wetted part,
  /// trapezoid over the SPH steps; SensorAccumulator.hpp), with reference P0.
  std::vector<slosh::Channel> channels() const override;
  /// Reports the channels; the peak and impulse channels cover the SPH steps
  /// since the previous sample() call. Their reset happens at the start of
  /// the next advance (sample() only marks it due), so sample() stays
  /// observably const and calling it twice without an advance reports the
  /// same interval twice.
  void sample(const slosh::RollMotion& m, const double* q, const double* q_dot, const double* q_ddot,
              double* values) const override;
  /// P0 = rho0 g d (Pa), the hydrostatic pressure at the still-water depth:
  /// the scale of the sensors' dimensionless peaks and impulses.
  double reference_pressure() const { return set_.sph.rho0 * set_.sph.g * set_.sph.depth; }

  const SphSystem& system() const { return sys_; }
  /// Sensor pressure (Pa) at the end of the last advance: the wall-force method,
  /// and the Shepard interpolation at 5 points on the sensor, averaged.
  double sensor_pressure(std::size_t k) const;
  double sensor_pressure_interpolated(std::size_t k) const;
  /// Free-surface elevation above the still-water level (m) at probe k.
  double probe_elevation(std::size_t k) const;
  const SphTankSettings& settings() const { return set_; }
  /// Whole-tank moments (N m) at the end of the last advance, by each route.
  double moment_force() const { return rec_.moment_force; }
  double moment_kinematic() const { return rec_.moment_kinematic; }
  /// Whole-tank frozen-liquid inertia (kg m^2) at the end of the last advance.
  double frozen_inertia() const { return rec_.inertia; }
  double liquid_mass() const { return set_.length * sys_.liquid_mass(); }

 protected:
  void do_advance(const slosh::RollMotion& a, const slosh::RollMotion& b) override;

 private:
  void measure_end(const slosh::RollMotion& b, double dH_dt);

  SphTankSettings set_;
  SphSystem sys_;
  SphTankRecord rec_;
  mutable bool sampled_ = false;  // sample() was called: begin new intervals at the next advance
  bool warned_repair_ = false, warned_exclude_ = false;  // warnings are output, not state: never taken back
  std::unique_ptr<ParticleSnapshots> snapshots_;
  std::string output_folder_;  ///< set_output_folder(): the snapshots go there (created at the run's start)
  double next_snapshot_ = 0.0;
};

}  // namespace slosh::sph
