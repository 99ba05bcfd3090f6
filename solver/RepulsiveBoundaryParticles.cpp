// Repulsive boundary particles, scene name `repulsive`.

#include "solver/Kernels.hpp"
#include "solver/Walls.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::sph {
namespace {

/// Repulsive boundary particles (Monaghan & Kos 1999 with Cleary's
/// kernel-gradient profile, the reference study's walls for tank A): a row
/// of wall particles at spacing dp on each wall pushes a fluid particle at
/// normal distance r_perp and tangential offset r_par along the normal n:
///   a = BF(r_perp/h) / r_perp * 0.5 (1 + cos(pi r_par/dp)) n,  (|r_par| < dp)
///   BF(u) = f (2/3; 2u - 1.5u^2; 0.5 (2-u)^2; 0 for u < 2/3; < 1; < 2; else),  f = 0.01 c_s^2.
class RepulsiveBoundaryParticles final : public Walls {
 public:
  RepulsiveBoundaryParticles(TankGeometry g, Real h, Real dx, Real sound_speed);
  std::string name() const override { return "repulsive"; }
  void add_sources(const ParticleArrays&, const std::vector<Real>&, const ParticleArrays&, const FrameState&,
                   const TaitEquation&, SourceParticles&, WallScratch&, WallImages&) const override {}
  void add_wall_forces(const ParticleArrays& fluid, ParticleRates& rates, int threads) const override;

 private:
  TankGeometry geo_;
  Real h_, f_;
  int n_y_, n_z_;   // wall particle counts along the bottom/roof and the sides
  Real dp_y_, dp_z_;
};

/// No keys of its own; no particles in the pair loop (no wall-force sensors).
struct RepulsiveBoundaryParams final : WallParams {
  std::string name() const override { return "repulsive"; }
  bool has_pair_particles() const override { return false; }
  std::unique_ptr<Walls> make(const WallContext& c) const override {
    return std::make_unique<RepulsiveBoundaryParticles>(c.geometry, c.h, c.dx, c.sound_speed);
  }
};

RepulsiveBoundaryParticles::RepulsiveBoundaryParticles(TankGeometry g, Real h, Real dx, Real c)
    : geo_(g), h_(h), f_(0.01 * c * c) {
  n_y_ = std::max(2, static_cast<int>(std::lround(g.breadth() / dx)) + 1);
  n_z_ = std::max(2, static_cast<int>(std::lround(g.height() / dx)) + 1);
  dp_y_ = g.breadth() / (n_y_ - 1);
  dp_z_ = g.height() / (n_z_ - 1);
}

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

}  // namespace

Variant<WallParams> repulsive_boundary_particles_variant() {
  return {"repulsive", [](SceneSection&) -> std::shared_ptr<const WallParams> {
            return std::make_shared<RepulsiveBoundaryParams>();
          }};
}

}  // namespace slosh::sph
