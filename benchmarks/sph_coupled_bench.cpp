// Cost against accuracy of a coupled SPH run (issue 5 section 5): one
// frequency of a ship scene with an SPH tank, run at several resolutions
// and/or settings; prints for each the wall and processor time, the steady
// roll amplitude by the sweep protocol (max |phi| over the last 3 periods)
// and its relative difference from the reference row (the finest
// resolution, or the row given by --reference). Each row is printed as soon
// as its run ends, so a benchmark cut short keeps its finished rows.
//
//   sph_coupled_bench SCENE.yaml --omega W [--particles N1,N2,..] [--threads N]
//                     [--periods P] [--set KEY=VALUE]... [--variant KEY=VALUE,KEY=VALUE]...
//                     [--reference ROW]
//
// --set changes tank.sph.KEY for every row; each --variant adds, for every
// particle count, a row with those tank.sph keys changed (e.g. courant=0.3).

#include "benchmarks/BenchOptions.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/SteadyState.hpp"
#include "solver/SphScene.hpp"

#include <yaml-cpp/yaml.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#ifndef SLOSH_BUILD_FLAGS
#define SLOSH_BUILD_FLAGS "unknown"
#endif

namespace {

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

using Changes = std::vector<std::pair<std::string, std::string>>;

Changes parse_changes(const std::string& s) {
  Changes c;
  for (const std::string& kv : split(s, ',')) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::runtime_error("expected KEY=VALUE, got '" + kv + "'");
    c.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  return c;
}

std::string describe(const Changes& c) {
  std::string s;
  for (const auto& [k, v] : c) s += (s.empty() ? "" : ",") + k + "=" + v;
  return s.empty() ? "scene" : s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: sph_coupled_bench SCENE.yaml --omega W [--particles N1,N2,..] [--threads N] [--periods P]\n"
                 "       [--set KEY=VALUE]... [--variant KEY=VALUE,..]... [--reference ROW]\n";
    return 2;
  }
  try {
    const std::string path = argv[1];
    double omega = 0;
    std::vector<int> particles;
    int threads = 0, periods = 0, reference = -1;
    Changes common;
    std::vector<Changes> variants = {{}};
    using slosh::bench::option_integer;
    for (int i = 2; i < argc; i += 2) {
      const std::string k = argv[i], v = slosh::bench::option_value(argc, argv, i);
      if (k == "--omega") omega = slosh::bench::option_number(k, v);
      else if (k == "--particles") for (const std::string& n : split(v, ',')) particles.push_back(option_integer(k, n));
      else if (k == "--threads") threads = option_integer(k, v);
      else if (k == "--periods") periods = option_integer(k, v);
      else if (k == "--set") for (auto& c : parse_changes(v)) common.push_back(c);
      else if (k == "--variant") variants.push_back(parse_changes(v));
      else if (k == "--reference") reference = option_integer(k, v);
      else throw std::runtime_error("unknown option " + k);
    }
    if (!(omega > 0)) throw std::runtime_error("give --omega");
    const YAML::Node base = YAML::LoadFile(path);
    if (particles.empty()) particles.push_back(base["tank"]["sph"]["particles"].as<int>());
    const slosh::TankRegistry registry = {{"none", slosh::no_tank_type()}, {"sph", slosh::sph_tank_type()}};

    std::printf("# sph_coupled_bench:");
    for (int i = 1; i < argc; ++i) std::printf(" %s", argv[i]);
    std::printf("\n# build flags: %s\n", SLOSH_BUILD_FLAGS);
    std::printf("# omega %.6g rad/s; amplitude: max |phi| over the last 3 periods; error against row %s\n", omega,
                reference >= 0 ? std::to_string(reference).c_str() : "of the most particles (first variant)");
    std::printf("%4s %9s %7s %-28s %8s %10s %10s %8s %12s %9s %s\n", "row", "particles", "threads", "settings",
                "periods", "wall_s", "cpu_s", "steps", "amplitude", "periodic", "stop");
    struct Row {
      int n;
      std::string settings;
      double amplitude;
    };
    std::vector<Row> rows;
    for (const Changes& var : variants)
      for (int n : particles) {
        YAML::Node root = YAML::Clone(base);
        YAML::Node sph = root["tank"]["sph"];
        sph.remove("spacing");
        sph["particles"] = n;
        if (threads > 0) sph["threads"] = threads;
        for (const auto& [k, v] : common) sph[k] = YAML::Load(v);
        for (const auto& [k, v] : var) sph[k] = YAML::Load(v);
        if (periods > 0) root["sweep"]["periods"] = periods;
        std::ostringstream text;
        text << root;
        const slosh::RollScene sc = slosh::load_scene_string(text.str(), path, registry);
        const double c0 = cpu_seconds();
        const auto t0 = std::chrono::steady_clock::now();
        const slosh::WaveRunResult r = slosh::run_wave(sc, omega);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cpu = cpu_seconds() - c0;
        const double amp = r.run.failure.empty() ? r.steady.amplitude * 180 / M_PI : NAN;
        rows.push_back({n, describe(var), amp});
        std::printf("%4zu %9d %7d %-28s %8d %10.1f %10.1f %8ld %12.5f %9d %s\n", rows.size() - 1, n,
                    sph["threads"] ? sph["threads"].as<int>() : 1, describe(var).c_str(), r.periods_run, wall, cpu,
                    static_cast<long>(r.run.history.rows() ? r.run.history.column("tank_sph_steps").back() : 0), amp,
                    r.steady.periodic ? 1 : 0, r.stop_reason.c_str());
        std::fflush(stdout);
      }
    // Errors against the reference row.
    std::size_t ref = 0;
    if (reference >= 0) ref = static_cast<std::size_t>(reference);
    else
      for (std::size_t i = 0; i < particles.size(); ++i)
        if (rows[i].n > rows[ref].n) ref = i;
    if (ref >= rows.size()) throw std::runtime_error("--reference beyond the rows");
    std::printf("# amplitude error against row %zu (%d particles, %s, %.5f deg)\n", ref, rows[ref].n,
                rows[ref].settings.c_str(), rows[ref].amplitude);
    std::printf("%4s %9s %-28s %12s %10s\n", "row", "particles", "settings", "amplitude", "error_%");
    for (std::size_t i = 0; i < rows.size(); ++i)
      std::printf("%4zu %9d %-28s %12.5f %10.3f\n", i, rows[i].n, rows[i].settings.c_str(), rows[i].amplitude,
                  100 * (rows[i].amplitude / rows[ref].amplitude - 1));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sph_coupled_bench: " << e.what() << "\n";
    return 1;
  }
}
