#include "solver/SphSystem.hpp"

#include "solver/Kernels.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace slosh::sph {
namespace {

Real default_sound_speed(const SphSettings& s) { return 20.0 * std::sqrt(s.g * s.depth); }

}  // namespace

SphSystem::SphSystem(const SphSettings& s)
    : set_(s), eos_(s.rho0, s.sound_speed > 0.0 ? s.sound_speed : default_sound_speed(s)) {
  if (!(s.breadth > 0 && s.height > 0 && s.depth > 0 && s.depth < s.height))
    throw std::invalid_argument("SPH tank: need breadth > 0, height > 0 and 0 < depth < height");
  geo_.y_left = -0.5 * s.breadth;
  geo_.y_right = 0.5 * s.breadth;
  geo_.z_bottom = s.bottom_z;
  geo_.z_roof = s.bottom_z + s.height;

  // Square lattice filling B x d: nb columns, nd rows (spacing adjusted so the
  // lattice fills the liquid's rectangle exactly).
  int nb = 0, nd = 0;
  if (s.spacing > 0.0) {
    nb = std::max(1, static_cast<int>(std::lround(s.breadth / s.spacing)));
    nd = std::max(1, static_cast<int>(std::lround(s.depth / s.spacing)));
  } else {
    if (s.particles < 4) throw std::invalid_argument("SPH tank: give a spacing or at least 4 particles");
    const Real d0 = std::sqrt(s.breadth * s.depth / s.particles);
    nb = std::max(1, static_cast<int>(std::lround(s.breadth / d0)));
    nd = std::max(1, static_cast<int>(std::lround(static_cast<Real>(s.particles) / nb)));
  }
  const Real dxy = s.breadth / nb, dxz = s.depth / nd;
  dx_ = std::sqrt(dxy * dxz);
  h_ = s.h_over_dx * dx_;
  const std::size_t n = static_cast<std::size_t>(nb) * static_cast<std::size_t>(nd);
  fluid_.resize(n);
  fluid_.mass = s.rho0 * s.breadth * s.depth / static_cast<Real>(n);  // total liquid mass exact
  // Optional free standing wave of mode 1 (linear theory, multimodal.md section 0):
  // started at the instant its surface is flat, so the hydrostatic pressure is
  // exact and the velocity is grad of
  //   Phi = A cos(k1 (y + B/2)) cosh(k1 (z - z_b)) / cosh(k1 d),  A = a sigma1 / (k1 tanh(k1 d)),
  // surface elevation a sin(sigma1 t) cos(k1 (y + B/2)).
  const Real k1 = kPi / s.breadth, E1 = std::tanh(k1 * s.depth);
  const Real sigma1 = std::sqrt(s.g * k1 * E1);
  const Real A = s.initial_wave * sigma1 / (k1 * E1), ch = std::cosh(k1 * s.depth);
  for (int j = 0; j < nd; ++j)
    for (int i = 0; i < nb; ++i) {
      const std::size_t a = static_cast<std::size_t>(j) * nb + i;
      const Real y = geo_.y_left + (i + 0.5) * dxy;
      const Real z = geo_.z_bottom + (j + 0.5) * dxz;
      const Real ky = k1 * (y - geo_.y_left), kz = k1 * (z - geo_.z_bottom);
      fluid_.y[a] = y;
      fluid_.z[a] = z;
      fluid_.vy[a] = -A * k1 * std::sin(ky) * std::cosh(kz) / ch;
      fluid_.vz[a] = A * k1 * std::cos(ky) * std::sinh(kz) / ch;
      fluid_.rho[a] = eos_.density(s.rho0 * s.g * (geo_.z_bottom + s.depth - z));  // hydrostatic
    }

  force_ = make_force_model(s.kernel, s.viscosity,
                            h_, s.viscosity == "cleary" ? s.rho0 * s.kinematic_viscosity : s.alpha,
                            eos_.sound_speed());
  walls_ = make_walls(s.walls, geo_, h_, force_->support(), dx_, eos_.sound_speed(), s.rho0, fluid_.mass,
                      s.boundary_layers);
  density_ = make_density_treatment(s.density, s.mls_interval, s.delta);
  integrator_ = make_integrator(s.integrator);

  pair_.h = h_;
  pair_.dx = dx_;
  pair_.rho0 = s.rho0;
  pair_.sound_speed = eos_.sound_speed();
  pair_.xsph = s.xsph;
  pair_.xsph_eps = s.xsph_eps;
  pair_.tensile = s.tensile_correction;
  pair_.tensile_form = tensile_form_from_name(s.tensile_form);
  pair_.delta = density_->diffusion_delta();
  pair_.threads = std::max(1, s.threads);

  const Real margin = force_->support() + (s.boundary_layers + 1) * dx_;
  cells_.configure(geo_.y_left - margin, geo_.y_right + margin, geo_.z_bottom - margin, geo_.z_roof + margin,
                   force_->support());
  sort_cells_.configure(geo_.y_left - margin, geo_.y_right + margin, geo_.z_bottom - margin,
                        geo_.z_roof + margin, force_->support());
  rates_.resize(n);
  p_.resize(n);
  if (ParticleArrays* b = walls_->boundary()) brates_.drho.assign(b->size(), 0.0);
  src_.reserve(3 * n);
  sorted_.reserve(3 * n);
  resort_by_cell();  // cell order from the start (also reorders the rates, still zero)
  start_at(RollMotion{});
}

void SphSystem::start_at(const RollMotion& m) {
  motion_.set(m, m);
  t_ = m.t;
  constrain();
  evaluate(m.t);
}

void SphSystem::constrain() {
  keep_inside(geo_, fluid_, pair_.threads);
  walls_->constrain(fluid_);
  walls_->constrain_boundary(eos_);
}

void SphSystem::evaluate(Real t) {
  frame_ = motion_.at(t, set_.g);
  const long n = static_cast<long>(fluid_.size());
  const int threads = pair_.threads;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) p_[i] = eos_.pressure(fluid_.rho[i]);

  // Sources: the fluid, then the wall's particles; cell-sorted copy.
  src_.clear();
  src_.append_fluid(fluid_.size(), fluid_.y.data(), fluid_.z.data(), fluid_.vy.data(), fluid_.vz.data(),
                    fluid_.rho.data(), p_.data(), fluid_.mass);
  walls_->add_sources(fluid_, p_, frame_, eos_, src_);
  // Between the predictor and the corrector the particles do not move: keep
  // the cell order and let the force model reuse its neighbour lists.
  const bool same_positions = evaluations_ > 0 && src_.size() == cells_.order().size() &&
                              fluid_.y == eval_y_ && fluid_.z == eval_z_;
  if (!same_positions) {
    cells_.build(src_.y.data(), src_.z.data(), src_.size());
    eval_y_ = fluid_.y;
    eval_z_ = fluid_.z;
    ++searches_;
  }
  sorted_.gather(src_, cells_.order(), pair_.tensile_form,
                 !set_.tensile_correction                      ? 0.0
                 : pair_.tensile_form == TensileForm::Monaghan ? set_.tensile_eps
                                                               : set_.tensile_zeta,
                 threads);

  pair_.g = frame_.g;
  force_->evaluate(sorted_, cells_, pair_, rates_, brates_, same_positions);
  walls_->add_wall_forces(fluid_, rates_, threads);

  // Body forces of the tank frame; the moving velocity (v, or v plus the XSPH correction).
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const Vec2 f = frame_.body_force({fluid_.y[i], fluid_.z[i]}, {fluid_.vy[i], fluid_.vz[i]});
    rates_.ay[i] = rates_.fy[i] + f.y;
    rates_.az[i] = rates_.fz[i] + f.z;
    rates_.uy[i] += fluid_.vy[i];
    rates_.uz[i] += fluid_.vz[i];
  }
  ++evaluations_;
}

Real SphSystem::stable_dt() const {
  const Real sig = rates_.sigma_max;
  Real v2 = 0, a2 = 0;
  for (std::size_t i = 0; i < fluid_.size(); ++i) {
    v2 = std::max(v2, fluid_.vy[i] * fluid_.vy[i] + fluid_.vz[i] * fluid_.vz[i]);
    a2 = std::max(a2, rates_.ay[i] * rates_.ay[i] + rates_.az[i] * rates_.az[i]);
  }
  Real dt = h_ / (eos_.sound_speed() + h_ * sig + std::sqrt(v2));
  if (a2 > 0.0) dt = std::min(dt, std::sqrt(h_ / std::sqrt(a2)));
  return set_.courant * dt;
}

void SphSystem::finish_step() {
  ++steps_;
  density_->after_step(*this, steps_);
  if (set_.resort_interval > 0 && steps_ % set_.resort_interval == 0) resort_by_cell();
  check_state();
}

// Reorders the fluid (and its rates) by cell so that neighbours are close in memory.
void SphSystem::resort_by_cell() {
  const std::size_t n = fluid_.size();
  sort_cells_.build(fluid_.y.data(), fluid_.z.data(), n);
  perm_ = sort_cells_.order();
  scratch_.resize(n);
  auto apply = [&](std::vector<Real>& v) {
    for (std::size_t k = 0; k < n; ++k) scratch_[k] = v[perm_[k]];
    v.swap(scratch_);
  };
  for (auto* v : {&fluid_.y, &fluid_.z, &fluid_.vy, &fluid_.vz, &fluid_.rho, &p_, &rates_.ay, &rates_.az,
                  &rates_.fy, &rates_.fz, &rates_.drho, &rates_.uy, &rates_.uz})
    apply(*v);
}

LiquidMeasures SphSystem::measure() const {
  LiquidMeasures m;
  const Real mass = fluid_.mass;
  Real mf = 0, hr = 0, inert = 0, sy = 0, sz = 0, ke = 0, v2max = 0;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < fluid_.size(); ++i) {  // serial sums in index order: deterministic
    const Real y = fluid_.y[i], z = fluid_.z[i], vy = fluid_.vy[i], vz = fluid_.vz[i];
    mf += y * rates_.fz[i] - z * rates_.fy[i];
    hr += y * vz - z * vy;
    inert += y * y + z * z;
    sy += y;
    sz += z;
    const Real v2 = vy * vy + vz * vz;
    ke += v2;
    v2max = std::max(v2max, v2);
    inside += geo_.inside(y, z);
  }
  const Real n = static_cast<Real>(fluid_.size());
  m.moment_force = -mass * mf;
  m.inertia = mass * inert;
  m.angular_momentum = mass * hr + frame_.dphi * m.inertia;
  m.weight_moment = mass * (sy * frame_.g.z - sz * frame_.g.y);
  m.centre_y = sy / n;
  m.centre_z = sz / n;
  m.kinetic_energy = 0.5 * mass * ke;
  m.max_speed = std::sqrt(v2max);
  m.mass = mass * static_cast<Real>(inside);
  return m;
}

Real SphSystem::surface_height_at(Real y) const {
  const Real step = 0.25 * dx_;
  Real z_surface = geo_.z_bottom;
  Real prev_z = geo_.z_bottom, prev_c = force_->fluid_fraction_at(sorted_, cells_, {y, geo_.z_bottom});
  for (Real z = geo_.z_bottom + step; z <= geo_.z_roof + 1e-12; z += step) {
    const Real c = force_->fluid_fraction_at(sorted_, cells_, {y, z});
    if (prev_c >= 0.5 && c < 0.5) z_surface = prev_z + step * (prev_c - 0.5) / (prev_c - c);  // a downward crossing
    prev_z = z;
    prev_c = c;
  }
  if (prev_c >= 0.5) z_surface = geo_.z_roof;  // liquid against the roof
  return z_surface;
}

void SphSystem::check_state() const {
  const Real rho0 = eos_.rho0();
  for (std::size_t i = 0; i < fluid_.size(); ++i) {
    const char* what = nullptr;
    if (!std::isfinite(fluid_.y[i]) || !std::isfinite(fluid_.z[i]) || !std::isfinite(fluid_.vy[i]) ||
        !std::isfinite(fluid_.vz[i]) || !std::isfinite(fluid_.rho[i]))
      what = "a non-finite position, velocity or density";
    else if (!geo_.inside(fluid_.y[i], fluid_.z[i]))
      what = "a position outside the tank";
    else if (std::abs(fluid_.rho[i] / rho0 - 1.0) > set_.density_band)
      what = "a density outside the allowed band";
    if (what) {
      std::ostringstream os;
      os << "SPH tank: particle " << i << " has " << what << " at t = " << t_ << " s, step " << steps_
         << " (y = " << fluid_.y[i] << " m, z = " << fluid_.z[i] << " m, v = (" << fluid_.vy[i] << ", "
         << fluid_.vz[i] << ") m/s, rho = " << fluid_.rho[i] << " kg/m^3; tank y in [" << geo_.y_left << ", "
         << geo_.y_right << "], z in [" << geo_.z_bottom << ", " << geo_.z_roof << "], density band +-"
         << set_.density_band * 100 << " %";
      // How much liquid surrounds it (sum of fluid volumes times W; about 1
      // inside the liquid, near 0 for an isolated droplet): tells a blow-up
      // in the bulk from a stray particle.
      if (std::isfinite(fluid_.y[i]) && std::isfinite(fluid_.z[i]) && geo_.inside(fluid_.y[i], fluid_.z[i]))
        os << "; fluid fraction around it " << force_->fluid_fraction_at(sorted_, cells_, {fluid_.y[i], fluid_.z[i]});
      os << ")";
      throw TankModelError(os.str());
    }
  }
}

}  // namespace slosh::sph
