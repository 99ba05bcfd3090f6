// Ghost (mirror) walls, scene name `ghost`.

#include "solver/Walls.hpp"

#include <algorithm>
#include <stdexcept>

namespace slosh::sph {
namespace {

/// Mirror (ghost) particles with corner images (Randles & Libersky style, as
/// in the reference study). A ghost mirrors a fluid particle within the
/// kernel support of a wall (plus the Verlet skin, chosen at each cell sort): same tangential velocity, reversed normal velocity
/// (the walls are at rest in the tank frame), pressure continued
/// hydrostatically P' = P + rho0 g_eff . (r' - r) with g_eff the body-force
/// field at the wall point, density from the equation of state. Fluid within
/// 0.25 dx of a wall loses its normal velocity towards the wall.
class GhostWalls final : public Walls {
 public:
  // reach: how far from a wall a particle is mirrored (the support plus the Verlet skin).
  GhostWalls(TankGeometry g, Real reach, Real dx, int threads) : geo_(g), reach_(reach), dx_(dx), threads_(threads) {}
  std::string name() const override { return "ghost"; }
  void add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p, const ParticleArrays& boundary,
                   const FrameState& frame, const TaitEquation& eos, SourceParticles& src,
                   WallScratch& scratch, WallImages& images) const override;
  void constrain(ParticleArrays& fluid) const override;

 private:
  static constexpr unsigned kLeft = 1, kRight = 2, kBottom = 4, kRoof = 8;  // WallImages::chosen: i << 4 | walls
  TankGeometry geo_;
  Real reach_, dx_;
  int threads_;  // for the images' loop and constrain() (WallContext::threads)
};

/// No keys of its own.
struct GhostWallParams final : WallParams {
  std::string name() const override { return "ghost"; }
  std::unique_ptr<Walls> make(const WallContext& c) const override {
    return std::make_unique<GhostWalls>(c.geometry, std::max(c.support, c.search_radius), c.dx, c.threads);
  }
};

void GhostWalls::add_sources(const ParticleArrays& fluid, const std::vector<Real>& fluid_p, const ParticleArrays&,
                             const FrameState& frame, const TaitEquation& eos, SourceParticles& src,
                             WallScratch& scratch, WallImages& images) const {
  const Real rho0 = eos.rho0();
  const Real m = fluid.mass;
  // Image k of the ghosts, mirroring particle i to (yg, zg).
  auto set_ghost = [&](std::size_t k, std::size_t i, Real yg, Real zg, Real vyg, Real vzg) {
    const Vec2 r{fluid.y[i], fluid.z[i]}, rg{yg, zg};
    const Vec2 wall = 0.5 * (r + rg);  // the wall (or corner) point between particle and image
    const Real p = fluid_p[i] + rho0 * dot(frame.field(wall), rg - r);
    src.set(k, yg, zg, vyg, vzg, eos.density(p), p, m, SourceKind::Ghost, static_cast<std::uint32_t>(i));
  };
  // The images of particle i across the walls of `walls` (bits: left,
  // right, bottom, roof), from k on: the side images, then the corner images.
  auto mirror = [&](std::size_t k, std::size_t i, unsigned walls) {
    const Real y = fluid.y[i], z = fluid.z[i], vy = fluid.vy[i], vz = fluid.vz[i];
    Real ym[2], zm[2];
    int ny = 0, nz = 0;
    if (walls & kLeft) ym[ny++] = 2.0 * geo_.y_left - y;
    if (walls & kRight) ym[ny++] = 2.0 * geo_.y_right - y;
    if (walls & kBottom) zm[nz++] = 2.0 * geo_.z_bottom - z;
    if (walls & kRoof) zm[nz++] = 2.0 * geo_.z_roof - z;
    for (int a = 0; a < ny; ++a) set_ghost(k++, i, ym[a], z, -vy, vz);
    for (int b = 0; b < nz; ++b) set_ghost(k++, i, y, zm[b], vy, -vz);
    for (int a = 0; a < ny; ++a)
      for (int b = 0; b < nz; ++b) set_ghost(k++, i, ym[a], zm[b], -vy, -vz);  // corner image
  };
  std::vector<std::uint32_t>& chosen = images.chosen;
  if (images.choose) {
    // Every particle within reach of a wall (the support plus the Verlet
    // skin: a particle that comes within the support before the next sort
    // is mirrored already), in fluid order.
    chosen.clear();
    for (std::size_t i = 0; i < fluid.size(); ++i) {
      const Real y = fluid.y[i], z = fluid.z[i];
      const unsigned walls = (y - geo_.y_left < reach_ ? kLeft : 0u) | (geo_.y_right - y < reach_ ? kRight : 0u) |
                             (z - geo_.z_bottom < reach_ ? kBottom : 0u) | (geo_.z_roof - z < reach_ ? kRoof : 0u);
      if (walls) chosen.push_back(static_cast<std::uint32_t>(i) << 4 | walls);
    }
  }
  // Where each chosen particle's images start (in the chosen order), then
  // the images in parallel: each by itself, so the count of threads changes
  // nothing.
  std::vector<std::size_t>& start = scratch.offsets;
  start.resize(chosen.size() + 1);
  start[0] = src.size();
  for (std::size_t c = 0; c < chosen.size(); ++c) {
    if ((chosen[c] >> 4) >= fluid.size()) throw std::logic_error("ghost walls: an image of a particle that is not there");
    const unsigned w = chosen[c] & 0xfu;
    const int ny = ((w & kLeft) ? 1 : 0) + ((w & kRight) ? 1 : 0), nz = ((w & kBottom) ? 1 : 0) + ((w & kRoof) ? 1 : 0);
    start[c + 1] = start[c] + static_cast<std::size_t>(ny + nz + ny * nz);
  }
  src.grow(start[chosen.size()]);
  const long n = static_cast<long>(chosen.size());
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (long c = 0; c < n; ++c) mirror(start[c], chosen[c] >> 4, chosen[c] & 0xfu);
}

void GhostWalls::constrain(ParticleArrays& f) const {
  const Real d = 0.25 * dx_;
  const long n = static_cast<long>(f.size());
  // Each particle by itself: the same result for any thread count.
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (long i = 0; i < n; ++i) {
    if (f.y[i] - geo_.y_left < d && f.vy[i] < 0.0) f.vy[i] = 0.0;
    if (geo_.y_right - f.y[i] < d && f.vy[i] > 0.0) f.vy[i] = 0.0;
    if (f.z[i] - geo_.z_bottom < d && f.vz[i] < 0.0) f.vz[i] = 0.0;
    if (geo_.z_roof - f.z[i] < d && f.vz[i] > 0.0) f.vz[i] = 0.0;
  }
}

}  // namespace

Variant<WallParams> ghost_walls_variant() {
  return {"ghost", [](SceneSection&) -> std::shared_ptr<const WallParams> {
            return std::make_shared<GhostWallParams>();
          }};
}

}  // namespace slosh::sph
