#include "solver/Walls.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::sph {

// ----------------------------------------------------------------- registry
// Each treatment's file defines its entry; adding one is its file and a line here.
Variant<WallParams> ghost_walls_variant();
Variant<WallParams> dynamic_boundary_particles_variant();
Variant<WallParams> repulsive_boundary_particles_variant();
Variant<WallParams> modified_dynamic_boundary_variant();
Variant<WallParams> generalized_wall_boundary_variant();

const VariantRegistry<WallParams>& wall_registry() {
  static const VariantRegistry<WallParams> r("SPH wall treatment", {
                                                                       ghost_walls_variant(),
                                                                       dynamic_boundary_particles_variant(),
                                                                       repulsive_boundary_particles_variant(),
                                                                       modified_dynamic_boundary_variant(),
                                                                       generalized_wall_boundary_variant(),
                                                                   });
  return r;
}

// ------------------------------------------------------------ impermeability
void wall_lattice(const TankGeometry& g, Real dx, int layers, std::vector<Real>& ys, std::vector<Real>& zs) {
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
}

namespace {
struct LatticeWallParams final : WallParams {
  std::string kind;
  int rows = 0;  ///< 0: ceil(support / dx)
  std::function<std::unique_ptr<Walls>(const WallContext&, int)> build;
  std::string name() const override { return kind; }
  int layers(const WallContext& c) const override {
    return rows > 0 ? rows : std::max(1, static_cast<int>(std::ceil(c.support / c.dx - 1e-9)));
  }
  std::unique_ptr<Walls> make(const WallContext& c) const override { return build(c, layers(c)); }
};
}  // namespace

Variant<WallParams> lattice_walls_variant(const std::string& name, std::function<LatticeBuild(SceneSection&)> read) {
  return {name, [name, read](SceneSection& sph) -> std::shared_ptr<const WallParams> {
            auto p = std::make_shared<LatticeWallParams>();
            p->kind = name;
            p->build = read(sph);
            if (sph.has("boundary_layers")) p->rows = sph.integer("boundary_layers", Range::between(1, 8));
            return p;
          }};
}

void fluid_grid(const TankGeometry& g, Real support, const ParticleArrays& fluid, CellList& cells) {
  cells.configure(g.y_left - support, g.y_right + support, g.z_bottom - support, g.z_roof + support, support);
  cells.build(fluid.y.data(), fluid.z.data(), fluid.size());
}

bool keep_inside(const TankGeometry& g, ParticleArrays& f, int threads) {
  const long n = static_cast<long>(f.size());
  // One coordinate between its two walls: mirrored back inside, the velocity
  // into the wall dropped. Returns whether x changed.
  auto reflect = [](Real& x, Real& v, Real lo, Real hi) {
    const Real x0 = x;
    if (x <= lo) {
      x = 2.0 * lo - x;
      if (v < 0.0) v = 0.0;
    } else if (x >= hi) {
      x = 2.0 * hi - x;
      if (v > 0.0) v = 0.0;
    }
    return x != x0;
  };
  int moved = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(| : moved)
  for (long i = 0; i < n; ++i) {
    moved |= reflect(f.y[i], f.vy[i], g.y_left, g.y_right);
    moved |= reflect(f.z[i], f.vz[i], g.z_bottom, g.z_roof);
  }
  return moved != 0;
}

}  // namespace slosh::sph
