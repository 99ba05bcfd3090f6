// Dam break (validation/README.md "Dam break"): the scene's SPH tank at rest
// with its liquid in a column (sph.initial_liquid) released at t = 0, the
// surge front along the bottom against the measurements of Koshizuka & Oka
// (1996) and the Ritter shallow-water front.
//
//   sph_dambreak SCENE.yaml [--walls NAME] [--spacing DX] [--data CSV] [--interval S] [--out DIR]
//
// Front: the largest distance from the left wall of a fluid particle within
// 2 dx of the bottom that has another fluid particle within 2 dx (a lone
// droplet ahead of the liquid does not count). Writes DIR/front.csv (t,
// front, Z/a, T = t sqrt(2 g / a)) and DIR/comparison.csv (at each measured
// time before the front reaches the far wall: the measured and computed
// fronts, their relative difference, the Ritter front a + 2 t sqrt(g H)),
// and prints a summary. a, H: the column's width and height.

#include "benchmarks/BenchOptions.hpp"
#include "benchmarks/RigSphScene.hpp"
#include "shipdynamics/SceneSection.hpp"
#include "solver/SphScene.hpp"
#include "solver/SphTank.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

double surge_front(const slosh::sph::SphSystem& s) {
  const slosh::sph::ParticleArrays& f = s.fluid();
  const slosh::sph::TankGeometry g = s.geometry();
  const double reach = 2.0 * s.dx();
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.z[i] - g.z_bottom < reach) near.push_back(i);
  std::sort(near.begin(), near.end(), [&](std::size_t a, std::size_t b) { return f.y[a] > f.y[b]; });
  for (std::size_t i : near) {
    for (std::size_t j = 0; j < f.size(); ++j)
      if (j != i && std::hypot(f.y[j] - f.y[i], f.z[j] - f.z[i]) < reach) return f.y[i] - g.y_left;
  }
  return 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: sph_dambreak SCENE.yaml [--walls NAME] [--spacing DX] [--data CSV] [--interval S] [--out DIR]\n";
    return 2;
  }
  try {
    const std::string path = argv[1];
    YAML::Node root = YAML::LoadFile(path);
    YAML::Node sph = root["tank"]["sph"];
    std::string data = "validation/data/dambreak_front_koshizuka_oka_1996.csv", out;
    double interval = 0.005;
    using slosh::bench::option_number;
    for (int i = 2; i < argc; i += 2) {
      const std::string k = argv[i], v = slosh::bench::option_value(argc, argv, i);
      if (k == "--walls") {
        sph["walls"] = v;
        if (v != "dynamic" && v != "mdbc" && v != "adami") sph.remove("boundary_layers");
      } else if (k == "--spacing") {
        sph.remove("particles");
        sph["spacing"] = option_number(k, v);
      } else if (k == "--data") data = v;
      else if (k == "--interval") interval = option_number(k, v);
      else if (k == "--out") out = v;
      else throw std::runtime_error("unknown option " + k);
    }
    std::optional<slosh::bench::RigSphScene> rig = slosh::bench::read_rig_sph_scene(root, path);
    if (!rig) return 2;
    slosh::SceneSection& scene = rig->scene;
    const slosh::sph::SphTankSettings& set = rig->tank;
    const slosh::ShipSite& site = rig->site;
    scene.finish();
    const slosh::sph::LiquidBox& box = set.sph.initial_liquid;
    if (!box.given()) throw std::runtime_error("the scene has no sph.initial_liquid box (the column)");
    const double a = box.y1 - box.y0, H = box.z1 - box.z0, length = set.sph.breadth;

    // The measurements: time_s, front_x_m.
    std::vector<double> te, xe;
    const slosh::NumberTable measured = slosh::read_number_table(data, {"time_s", "front_x_m"}, "--data");
    for (const std::vector<double>& row : measured.rows) te.push_back(row[0]), xe.push_back(row[1]);
    if (te.empty()) throw std::runtime_error(data + ": no measurements");
    const double t_end = te.back() + interval;

    slosh::sph::SphTank t(set);
    const slosh::sph::SphSystem& s = t.system();
    std::printf("# %s: walls %s, %zu fluid particles, dx %.4g m, column %g m x %g m, tank %g m, c_s %g m/s\n",
                path.c_str(), s.walls().name().c_str(), s.fluid().size(), s.dx(), a, H, length, s.sound_speed());
    std::vector<double> ts{0.0}, xs{surge_front(s)};
    const auto c0 = std::chrono::steady_clock::now();
    std::string failure;
    const int n = static_cast<int>(std::ceil(t_end / interval));
    for (int k = 0; k < n; ++k) {
      slosh::RollMotion m0, m1;
      m0.t = k * interval;
      m1.t = (k + 1) * interval;
      try {
        t.advance(m0, m1);
      } catch (const std::exception& e) {
        failure = e.what();
        break;
      }
      ts.push_back(m1.t);
      xs.push_back(surge_front(s));
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    const double tscale = std::sqrt(2.0 * site.g / a);
    std::ostringstream front, cmp;
    front << "t_s,front_m,Z_over_a,T\n";
    for (std::size_t k = 0; k < ts.size(); ++k)
      front << ts[k] << "," << xs[k] << "," << xs[k] / a << "," << ts[k] * tscale << "\n";
    cmp << "t_s,T,front_measured_m,front_sph_m,relative_difference,ritter_m\n";
    double worst = 0, sum = 0;
    int compared = 0;
    for (std::size_t k = 0; k < te.size(); ++k) {
      if (xe[k] >= length || te[k] > ts.back()) continue;  // beyond the far wall, or after a failure
      const std::size_t j = std::upper_bound(ts.begin(), ts.end(), te[k]) - ts.begin();
      const double w = (te[k] - ts[j - 1]) / (ts[j] - ts[j - 1]);
      const double x = (1 - w) * xs[j - 1] + w * xs[j];
      const double rel = x / xe[k] - 1.0;
      const double ritter = std::min(length, a + 2.0 * te[k] * std::sqrt(site.g * H));
      cmp << te[k] << "," << te[k] * tscale << "," << xe[k] << "," << x << "," << rel << "," << ritter << "\n";
      worst = std::max(worst, std::abs(rel));
      sum += rel;
      ++compared;
    }
    if (!out.empty()) {
      std::ofstream(out + "/front.csv") << front.str();
      std::ofstream(out + "/comparison.csv") << cmp.str();
    } else {
      std::cout << front.str() << cmp.str();
    }
    std::printf("# summary walls %s dx %.4g: %d measured points, front within %.2f %% of the measurement at "
                "worst, mean difference %+.2f %%; repairs %ld, excluded %ld, steps %ld, wall %.1f s%s%s\n",
                s.walls().name().c_str(), s.dx(), compared, 100 * worst, compared ? 100 * sum / compared : 0.0,
                s.repairs(), s.excluded(), s.steps(), wall, failure.empty() ? "" : "; FAILED: ", failure.c_str());
    return failure.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "sph_dambreak: " << e.what() << "\n";
    return 3;
  }
}
