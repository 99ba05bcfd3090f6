#include "solver/Walls.hpp"

#include "solver/Kernels.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slosh::sph {

// ---------------------------------------------------------------- ghosts
void GhostWalls::add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p,
                             const FrameState& frame, const TaitEquation& eos, SourceParticles& src) const {
  const Real rho0 = eos.rho0();
  const Real m = fluid.mass;
  auto push_ghost = [&](std::size_t i, Real yg, Real zg, Real vyg, Real vzg) {
    const Vec2 r{fluid.y[i], fluid.z[i]}, rg{yg, zg};
    const Vec2 wall = 0.5 * (r + rg);  // the wall (or corner) point between particle and image
    const Real p = fluid_p[i] + rho0 * dot(frame.field(wall), rg - r);
    src.push(yg, zg, vyg, vzg, eos.density(p), p, m, SourceKind::Ghost, static_cast<std::uint32_t>(i));
  };
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const Real y = fluid.y[i], z = fluid.z[i], vy = fluid.vy[i], vz = fluid.vz[i];
    // Mirror positions across the walls within reach (NaN when out of reach).
    Real ym[2], zm[2];
    int ny = 0, nz = 0;
    if (y - geo_.y_left < support_) ym[ny++] = 2.0 * geo_.y_left - y;
    if (geo_.y_right - y < support_) ym[ny++] = 2.0 * geo_.y_right - y;
    if (z - geo_.z_bottom < support_) zm[nz++] = 2.0 * geo_.z_bottom - z;
    if (geo_.z_roof - z < support_) zm[nz++] = 2.0 * geo_.z_roof - z;
    for (int a = 0; a < ny; ++a) push_ghost(i, ym[a], z, -vy, vz);
    for (int b = 0; b < nz; ++b) push_ghost(i, y, zm[b], vy, -vz);
    for (int a = 0; a < ny; ++a)
      for (int b = 0; b < nz; ++b) push_ghost(i, ym[a], zm[b], -vy, -vz);  // corner image
  }
}

void GhostWalls::constrain(ParticleArrays& f) const {
  const Real d = 0.25 * dx_;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.y[i] - geo_.y_left < d && f.vy[i] < 0.0) f.vy[i] = 0.0;
    if (geo_.y_right - f.y[i] < d && f.vy[i] > 0.0) f.vy[i] = 0.0;
    if (f.z[i] - geo_.z_bottom < d && f.vz[i] < 0.0) f.vz[i] = 0.0;
    if (geo_.z_roof - f.z[i] < d && f.vz[i] > 0.0) f.vz[i] = 0.0;
  }
}

// ---------------------------------------------------- dynamic boundary particles
DynamicBoundaryParticles::DynamicBoundaryParticles(TankGeometry g, Real dx, int layers, Real rho0, Real mass) {
  particles_.mass = mass;
  std::vector<Real> ys, zs;
  const int nb = std::max(1, static_cast<int>(std::lround(g.breadth() / dx)));
  const int nh = std::max(1, static_cast<int>(std::lround(g.height() / dx)));
  const Real sy = g.breadth() / nb, sz = g.height() / nh;
  for (int k = 0; k < layers; ++k) {
    const Real off = (k + 0.5) * dx;
    for (int j = 0; j < nb; ++j) {
      const Real y = g.y_left + (j + 0.5) * sy;
      ys.push_back(y), zs.push_back(g.z_bottom - off);
      ys.push_back(y), zs.push_back(g.z_roof + off);
    }
    for (int j = 0; j < nh; ++j) {
      const Real z = g.z_bottom + (j + 0.5) * sz;
      ys.push_back(g.y_left - off), zs.push_back(z);
      ys.push_back(g.y_right + off), zs.push_back(z);
    }
    for (int k2 = 0; k2 < layers; ++k2) {  // corner blocks
      const Real off2 = (k2 + 0.5) * dx;
      for (Real y : {g.y_left - off, g.y_right + off})
        for (Real z : {g.z_bottom - off2, g.z_roof + off2}) ys.push_back(y), zs.push_back(z);
    }
  }
  particles_.resize(ys.size());
  for (std::size_t i = 0; i < ys.size(); ++i) {
    particles_.y[i] = ys[i];
    particles_.z[i] = zs[i];
    particles_.vy[i] = particles_.vz[i] = 0.0;
    particles_.rho[i] = rho0;
  }
}

void DynamicBoundaryParticles::add_sources(const ParticleArrays&, const std::vector<Real>&, const FrameState&,
                                           const TaitEquation& eos, SourceParticles& src) const {
  const ParticleArrays& b = particles_;
  for (std::size_t i = 0; i < b.size(); ++i)
    src.push(b.y[i], b.z[i], 0.0, 0.0, b.rho[i], eos.pressure(b.rho[i]), b.mass, SourceKind::Boundary,
             static_cast<std::uint32_t>(i));
}

// The peer code keeps boundary densities at or above rho0 so that walls never attract the fluid.
void DynamicBoundaryParticles::constrain_boundary(const TaitEquation& eos) {
  for (Real& r : particles_.rho)
    if (r < eos.rho0()) r = eos.rho0();
}

// ------------------------------------------------- repulsive boundary particles
RepulsiveBoundaryParticles::RepulsiveBoundaryParticles(TankGeometry g, Real h, Real dx, Real c)
    : geo_(g), h_(h), f_(0.01 * c * c) {
  n_y_ = std::max(2, static_cast<int>(std::lround(g.breadth() / dx)) + 1);
  n_z_ = std::max(2, static_cast<int>(std::lround(g.height() / dx)) + 1);
  dp_y_ = g.breadth() / (n_y_ - 1);
  dp_z_ = g.height() / (n_z_ - 1);
}

namespace {
// Cleary's kernel-gradient profile BF(u) / f.
inline Real repulsion_profile(Real u) {
  if (u < 2.0 / 3.0) return 2.0 / 3.0;
  if (u < 1.0) return 2.0 * u - 1.5 * u * u;
  if (u < 2.0) return 0.5 * (2.0 - u) * (2.0 - u);
  return 0.0;
}
// Sum over the wall particles j * dp (j = 0..n-1) within dp of tangential coordinate s:
// the weights 0.5 (1 + cos(pi r_par/dp)).
inline Real tangential_weight(Real s, Real dp, int n) {
  const int j0 = static_cast<int>(std::floor(s / dp));
  Real w = 0.0;
  for (int j = j0; j <= j0 + 1; ++j) {
    if (j < 0 || j >= n) continue;
    const Real r = std::abs(s - j * dp);
    if (r < dp) w += 0.5 * (1.0 + std::cos(kPi * r / dp));
  }
  return w;
}
}  // namespace

void RepulsiveBoundaryParticles::add_wall_forces(const ParticleArrays& fl, ParticleRates& rates,
                                                 int threads) const {
  const long n = static_cast<long>(fl.size());
  const Real reach = 2.0 * h_, rmin = 1e-3 * h_;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const Real y = fl.y[i], z = fl.z[i];
    const Real sy = y - geo_.y_left, sz = z - geo_.z_bottom;
    // (BF(r/h) / r) P(r_par) from one wall at normal distance d, zero beyond reach.
    auto push = [&](Real d, Real along, Real dp, int rows) {
      if (!(d < reach)) return Real(0);
      const Real r = std::max(d, rmin);
      return f_ * repulsion_profile(r / h_) / r * tangential_weight(along, dp, rows);
    };
    Real ay = 0, az = 0;
    ay += push(sy, sz, dp_z_, n_z_);                 // left wall, normal +y
    ay -= push(geo_.y_right - y, sz, dp_z_, n_z_);   // right wall, normal -y
    az += push(sz, sy, dp_y_, n_y_);                 // bottom, normal +z
    az -= push(geo_.z_roof - z, sy, dp_y_, n_y_);    // roof, normal -z
    rates.fy[i] += ay;
    rates.fz[i] += az;
  }
}

// ------------------------------------------------------------ impermeability
void keep_inside(const TankGeometry& g, ParticleArrays& f, int threads) {
  const long n = static_cast<long>(f.size());
  // One coordinate between its two walls: mirrored back inside, the velocity into the wall dropped.
  auto reflect = [](Real& x, Real& v, Real lo, Real hi) {
    if (x <= lo) {
      x = 2.0 * lo - x;
      if (v < 0.0) v = 0.0;
    } else if (x >= hi) {
      x = 2.0 * hi - x;
      if (v > 0.0) v = 0.0;
    }
  };
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    reflect(f.y[i], f.vy[i], g.y_left, g.y_right);
    reflect(f.z[i], f.vz[i], g.z_bottom, g.z_roof);
  }
}

// ----------------------------------------------------------------- registry
std::vector<std::string> wall_names() { return {"ghost", "dynamic", "repulsive"}; }

std::unique_ptr<Walls> make_walls(const std::string& name, TankGeometry g, Real h, Real support, Real dx,
                                  Real sound_speed, Real rho0, Real mass, int layers) {
  if (name == "ghost") return std::make_unique<GhostWalls>(g, support, dx);
  if (name == "dynamic") return std::make_unique<DynamicBoundaryParticles>(g, dx, layers, rho0, mass);
  if (name == "repulsive") return std::make_unique<RepulsiveBoundaryParticles>(g, h, dx, sound_speed);
  throw std::invalid_argument("unknown SPH wall treatment '" + name + "'");
}

}  // namespace slosh::sph
