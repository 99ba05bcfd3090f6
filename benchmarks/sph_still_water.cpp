// Still water: a scene's SPH tank held at rest (no roll) for a while, with
// the equilibrium start of docs/sph.md, and what it does (issue 16 item 4).
// Prints one CSV row per sample interval:
//   t [s], p_mean_ratio (vertical force of the walls on the liquid per unit
//   breadth over rho0 g d: the mean bottom pressure), p_centre_ratio (the
//   Shepard pressure at the middle of the bottom over rho0 g d), max_speed
//   [m/s], rho_min_ratio, rho_max_ratio (fluid density over rho0), repairs,
//   excluded, steps,
// then a summary line "# summary ..." over the second half of the run.
//
//   sph_still_water SCENE.yaml [--walls NAME] [--particles N] [--duration S] [--interval S]
//                   [--settling S] [--damping-time S]
// --walls replaces the scene's wall kind (its own keys removed);
// --settling adds (or with 0 removes) the settling phase.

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
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: sph_still_water SCENE.yaml [--walls NAME] [--particles N] [--duration S] [--interval S]"
                 " [--settling S] [--damping-time S]\n";
    return 2;
  }
  try {
    const std::string path = argv[1];
    YAML::Node root = YAML::LoadFile(path);
    YAML::Node sph = root["tank"]["sph"];
    double duration = 20.0, interval = 0.05;
    using slosh::bench::option_number;
    for (int i = 2; i < argc; i += 2) {
      const std::string k = argv[i], v = slosh::bench::option_value(argc, argv, i);
      if (k == "--duration") duration = option_number(k, v);
      else if (k == "--interval") interval = option_number(k, v);
      else if (k == "--walls") {
        sph["walls"] = v;
        if (v != "dynamic" && v != "mdbc" && v != "adami") sph.remove("boundary_layers");
      } else if (k == "--particles") {
        sph.remove("spacing");
        sph["particles"] = slosh::bench::option_integer(k, v);
      } else if (k == "--settling") {
        if (option_number(k, v) > 0) sph["settling"]["duration"] = option_number(k, v);
        else sph.remove("settling");
      } else if (k == "--damping-time") sph["settling"]["damping_time"] = option_number(k, v);
      else throw std::runtime_error("unknown option " + k);
    }
    std::optional<slosh::bench::RigSphScene> rig = slosh::bench::read_rig_sph_scene(root, path);
    if (!rig) return 2;
    const slosh::sph::SphTankSettings& set = rig->tank;
    const slosh::ShipSite& site = rig->site;
    slosh::sph::SphTank t(set);
    const slosh::sph::SphSystem& s = t.system();
    const slosh::sph::TankGeometry g = s.geometry();
    const double p_ref = set.sph.rho0 * site.g * set.sph.depth;
    std::printf("# %s: walls %s, %zu fluid particles, dx %.4g m, depth %.4g m, rho0 g d %.6g Pa, settling %g s "
                "(damping time %g s), duration %g s\n",
                path.c_str(), s.walls().name().c_str(), s.fluid().size(), s.dx(), set.sph.depth, p_ref,
                set.settling_duration, set.settling_damping_time, duration);
    std::printf("t,p_mean_ratio,p_centre_ratio,max_speed,rho_min_ratio,rho_max_ratio,repairs,excluded,steps\n");
    const auto t0 = std::chrono::steady_clock::now();
    double sum_mean = 0, sum_centre = 0, worst_mean = 0, worst_centre = 0, vmax = 0;
    int n_half = 0;
    const int samples = static_cast<int>(std::lround(duration / interval));
    std::string failure;
    for (int k = 0; k < samples; ++k) {
      slosh::RollMotion a, b;
      a.t = k * interval;
      b.t = (k + 1) * interval;
      try {
        t.advance(a, b);
      } catch (const std::exception& e) {
        failure = e.what();
        break;
      }
      const slosh::sph::ParticleArrays& f = s.fluid();
      double fz = 0, rmin = 1e9, rmax = 0;
      for (std::size_t i = 0; i < f.size(); ++i) {
        fz += s.rates().fz[i];
        rmin = std::min(rmin, f.rho[i]);
        rmax = std::max(rmax, f.rho[i]);
      }
      const double p_mean = f.mass * fz / g.breadth() / p_ref;
      double pc = std::nan("");
      if (s.pressure_at({0.5 * (g.y_left + g.y_right), g.z_bottom}, pc)) pc /= p_ref;
      const double speed = s.measure().max_speed;
      std::printf("%.6g,%.6f,%.6f,%.6g,%.6f,%.6f,%ld,%ld,%ld\n", b.t, p_mean, pc, speed, rmin / set.sph.rho0,
                  rmax / set.sph.rho0, s.repairs(), s.excluded(), s.steps());
      if (b.t > 0.5 * duration + 1e-9) {
        sum_mean += p_mean;
        sum_centre += pc;
        worst_mean = std::max(worst_mean, std::abs(p_mean - 1));
        worst_centre = std::max(worst_centre, std::abs(pc - 1));
        vmax = std::max(vmax, speed);
        ++n_half;
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("# summary walls %s: second half mean p_mean/rho0gd %.5f (worst sample %+.2f %%), mean "
                "p_centre/rho0gd %.5f (worst %+.2f %%), max speed %.4g m/s (sqrt(g d) %.4g), repairs %ld, "
                "excluded %ld, steps %ld, wall %.1f s%s%s\n",
                s.walls().name().c_str(), n_half ? sum_mean / n_half : std::nan(""), 100 * worst_mean,
                n_half ? sum_centre / n_half : std::nan(""), 100 * worst_centre, vmax,
                std::sqrt(site.g * set.sph.depth), s.repairs(), s.excluded(), s.steps(), wall,
                failure.empty() ? "" : "; FAILED: ", failure.c_str());
    return failure.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "sph_still_water: " << e.what() << "\n";
    return 3;
  }
}
