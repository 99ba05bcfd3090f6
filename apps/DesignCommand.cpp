// slosh design: the anti-roll tank design study in one command. For each
// candidate tank (fill depth x breadth, same tank length and position, the
// liquid mass following the depth) the coupled sweep over the scene's
// frequencies and one run at the ship's roll natural frequency; picks the
// candidate with the least peak roll over the band; optionally confirms the
// best one with another tank model. README "Designing an anti-roll tank".

#include "apps/Commands.hpp"
#include "apps/ResultFiles.hpp"
#include "apps/Shard.hpp"
#include "apps/Signals.hpp"
#include "shipdynamics/SweepRecord.hpp"
#include "shipdynamics/RollEquation.hpp"
#include "shipdynamics/Sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

namespace slosh::app {

namespace {

const char* kHelp =
    "usage: slosh design SCENE [--fill-depths D1,D2,..] [--breadths B1,..] [--model shallow_water|sph|multimodal]\n"
    "                    [--confirm MODEL] [--omega W1,..] [--jobs J] [--out DIR]\n"
    "The anti-roll tank design study. Every candidate is the scene's tank with\n"
    "its liquid depth and breadth replaced (same length, same bottom position:\n"
    "bottom_z as the scene gives it, else -depth/2 of the scene's tank; the\n"
    "liquid mass follows the depth), modelled by --model (else design.model,\n"
    "else the scene's tank model). For each candidate: the coupled sweep over\n"
    "the scene's frequencies (--omega, else sweep.omega) and a run at the ship's\n"
    "roll natural frequency w_n. The candidate with the least peak roll over\n"
    "the band is the best; --confirm MODEL (or design.confirm) reruns it with\n"
    "another tank model (--confirm off: none). Candidates run on J threads (--jobs, else sweep.jobs,\n"
    "0 = one per core). A candidate that fails or that its model refuses is\n"
    "reported (failed = 1), not fatal.\n"
    "Scene section (optional; command-line options override it):\n"
    "  design: {fill_depths: [m, ..], breadths: [m, ..], model: NAME, confirm: NAME,\n"
    "           settings: {MODEL: {...}}}   # the model's tank sub-mapping, e.g. sph: {particles: 400}\n"
    "Writes DIR/design.csv (fill_depth [m], breadth [m], liquid_mass [kg],\n"
    "tank_frequency_ratio (first sloshing frequency / w_n), peak_roll_deg,\n"
    "roll_at_natural_deg, failed, best, peak_steady_method and natural_steady_method:\n"
    "the steady_method codes of sweep.csv behind those two figures), DIR/design.h5 (every candidate's\n"
    "sweep; the confirmation under confirm/), DIR/confirm.csv with --confirm.\n"
    "Plot: tools/plot_design.py DIR/design.png DIR/design.csv.\n"
    "--shard K/N runs only candidates i with i mod N = K-1 and writes DIR/design.shard\n"
    "alone, for `slosh merge` (which then runs the confirmation, if any); under mpirun\n"
    "or srun the candidates run as an MPI task farm and rank 0 writes the files (and\n"
    "runs the confirmation).\n";

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw SceneError(path + ": cannot open the scene file");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The text with the top-level mapping `key:` turned into comment lines, so
// that the rest loads with its own line numbers.
std::string blank_top_level(const std::string& text, const std::string& key) {
  std::stringstream in(text), out;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    const bool top = !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#';
    if (top) inside = line.rfind(key + ":", 0) == 0;
    out << (inside ? "#" + line : line) << "\n";
  }
  return out.str();
}

// Tank keys that belong to one model only (dropped when the model changes).
const std::vector<std::string> kModelKeys = {"shallow_water", "sph", "modes", "formulation", "damping"};

struct Candidate {
  double depth = 0, breadth = 0, liquid_mass = 0, ratio = std::numeric_limits<double>::quiet_NaN();
  double peak_deg = std::numeric_limits<double>::quiet_NaN(), natural_deg = std::numeric_limits<double>::quiet_NaN();
  bool failed = false;
  std::string failure;
  std::vector<double> omega, roll_deg, periodic;
  std::vector<double> method;  ///< each frequency's steady_method code (sweep.csv)
  double peak_method = std::numeric_limits<double>::quiet_NaN(), natural_method = std::numeric_limits<double>::quiet_NaN();
  double wall_s = 0;
};

struct Study {
  std::string path;
  YAML::Node tree;  // the scene without its design section
  std::map<std::string, YAML::Node> settings;
  double bottom_z = 0, length = 0, rho = 1000;
  std::vector<double> omegas;
  double wn = 0;
  int jobs = 1;

  // The scene of one candidate, as YAML text that loads with the scene's path.
  std::string candidate_text(const std::string& model, double depth, double breadth) const {
    YAML::Node t = YAML::Clone(tree);
    YAML::Node tank = t["tank"];
    const std::string old_model = tank["model"].as<std::string>();
    tank["model"] = model;
    tank["depth"] = depth;
    tank["breadth"] = breadth;
    tank["bottom_z"] = bottom_z;
    if (model != old_model)
      for (const std::string& k : kModelKeys) tank.remove(k);
    if (auto it = settings.find(model); it != settings.end() && !tank[model]) tank[model] = it->second;
    YAML::Emitter e;
    e << t;
    return e.c_str();
  }

  void run(Candidate& c, const std::string& model, int sweep_jobs = 1) const {
    const auto start = std::chrono::steady_clock::now();
    c.liquid_mass = rho * length * c.breadth * c.depth;
    try {
      const RollScene sc = load_scene_string(candidate_text(model, c.depth, c.breadth), path, tank_registry());
      c.ratio = sc.tank.params->natural_frequency() / wn;
      const std::vector<SweepPoint> pts = run_sweep(sc, omegas, sweep_jobs);
      c.peak_deg = 0;
      for (const SweepPoint& p : pts) {
        c.omega.push_back(p.result.omega);
        c.roll_deg.push_back(p.result.steady_state.amplitude * 180 / M_PI);  // sweep.csv's roll_amplitude_deg
        c.periodic.push_back(p.result.steady.periodic ? 1 : 0);
        c.method.push_back(static_cast<int>(p.result.steady_state.method));
        if (c.roll_deg.back() > c.peak_deg) c.peak_method = c.method.back();
        c.peak_deg = std::max(c.peak_deg, c.roll_deg.back());
        if (!p.result.run.failure.empty() && !c.failed) {
          c.failed = true;
          c.failure = "omega " + num(p.result.omega) + ": " + p.result.run.failure;
        }
      }
      const WaveRunResult r = run_wave(sc, wn, {}, WaveRunExtent::SteadyOnly);
      c.natural_deg = r.steady_state.amplitude * 180 / M_PI;
      c.natural_method = static_cast<int>(r.steady_state.method);
      if (!r.run.failure.empty() && !c.failed) {
        c.failed = true;
        c.failure = "omega_n: " + r.run.failure;
      }
    } catch (const std::exception& e) {  // refused by its model, or a bad candidate
      c.failed = true;
      c.failure = e.what();
    }
    c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

void write_candidate(H5Writer& h5, hid_t g, const Candidate& c, bool best) {
  h5.attribute(g, "fill_depth", c.depth);
  h5.attribute(g, "breadth", c.breadth);
  h5.attribute(g, "liquid_mass", c.liquid_mass);
  h5.attribute(g, "tank_frequency_ratio", c.ratio);
  h5.attribute(g, "peak_roll_deg", c.peak_deg);
  h5.attribute(g, "roll_at_natural_deg", c.natural_deg);
  h5.attribute(g, "failed", static_cast<long>(c.failed));
  h5.attribute(g, "failure", c.failure);
  h5.attribute(g, "best", static_cast<long>(best));
  h5.attribute(g, "wall_s", c.wall_s);
  h5.dataset(g, "omega", c.omega, "rad/s");
  h5.dataset(g, "roll_amplitude_deg", c.roll_deg, "deg");
  h5.dataset(g, "periodic", c.periodic, "1");
  h5.dataset(g, "steady_method", c.method, "code");
}

/// A candidate's result as exact bytes (the shards' and the MPI farm's task result).
std::string candidate_bytes(const Candidate& c) {
  ByteWriter w;
  for (double v : {c.depth, c.breadth, c.liquid_mass, c.ratio, c.peak_deg, c.natural_deg, c.wall_s, c.peak_method,
                   c.natural_method})
    w.f64(v);
  w.u64(c.failed);
  w.text(c.failure);
  w.doubles(c.omega);
  w.doubles(c.roll_deg);
  w.doubles(c.periodic);
  w.doubles(c.method);
  return w.bytes();
}

Candidate candidate_from_bytes(const std::string& b) {
  ByteReader r(b, "design task");
  Candidate c;
  for (double* v : {&c.depth, &c.breadth, &c.liquid_mass, &c.ratio, &c.peak_deg, &c.natural_deg, &c.wall_s,
                    &c.peak_method, &c.natural_method})
    *v = r.f64();
  c.failed = r.u64() != 0;
  c.failure = r.text();
  c.omega = r.doubles();
  c.roll_deg = r.doubles();
  c.periodic = r.doubles();
  c.method = r.doubles();
  if (!r.done()) r.fail("trailing bytes");
  return c;
}

std::vector<std::string> csv_row(const Candidate& c, bool best) {
  auto code = [](double m) { return std::isfinite(m) ? std::to_string(static_cast<int>(m)) : num(m); };
  return {num(c.depth),    num(c.breadth),     num(c.liquid_mass),   num(c.ratio),          num(c.peak_deg),
          num(c.natural_deg), c.failed ? "1" : "0", best ? "1" : "0", code(c.peak_method), code(c.natural_method)};
}

}  // namespace

int cmd_design(const Args& a) {
  if (a.help()) return std::fputs(kHelp, stdout), kOk;
  return guarded("design", [&] {
    a.allow({"fill-depths", "breadths", "model", "confirm", "omega", "jobs", "out", "shard"});
    if (const auto s = a.get("shard")) ShardSpec::parse(*s);  // a bad --shard is refused before anything is read
    Study st;
    st.path = a.scene();
    const std::string text = read_text(st.path);
    std::vector<double> depths, breadths;
    std::string model, confirm;
    std::string base_text = text;
    {
      SceneSection top = SceneSection::load_file(st.path);
      if (top.has("design")) {
        SceneSection d = top.section("design");
        if (d.has("fill_depths")) depths = d.numbers("fill_depths", Range::positive(), "m");
        if (d.has("breadths")) breadths = d.numbers("breadths", Range::positive(), "m");
        std::vector<std::string> names;
        for (const auto& kv : tank_registry()) names.push_back(kv.first);
        if (d.has("model")) model = d.choice("model", names);
        if (d.has("confirm")) confirm = d.choice("confirm", names);
        SceneSection s = d.optional_section("settings");
        for (const std::string& n : names)
          if (s.has(n)) {
            s.section(n);
            st.settings[n] = YAML::Clone(s.raw(n));
          }
        s.finish();
        d.finish();
        base_text = blank_top_level(text, "design");
      }
    }
    auto list = [&](const char* opt, std::vector<double>& v) {
      if (auto x = a.numbers(opt)) v = *x;
      for (double b : v)
        if (!(b > 0)) throw UsageError(std::string("--") + opt + ": every value must be > 0 m");
    };
    list("fill-depths", depths);
    list("breadths", breadths);
    if (auto m = a.get("model")) model = *m;
    if (auto m = a.get("confirm")) confirm = *m == "off" ? "" : *m;
    for (const std::string* m : {&model, &confirm})
      if (!m->empty() && !tank_registry().count(*m)) throw UsageError("unknown tank model '" + *m + "'");
    if (depths.empty()) throw UsageError("no candidates: give --fill-depths or design.fill_depths");

    // The base scene (its errors name its own lines).
    RollScene base;
    try {
      base = load_scene_string(base_text, st.path, tank_registry());
    } catch (const TankModelError& e) {
      throw SceneError(st.path + ": key 'tank': " + e.what());
    }
    if (!(base.steepness > 0)) throw SceneError(st.path + ": key 'waves.steepness': a design study needs waves");
    st.tree = YAML::Load(base_text);
    YAML::Node tank = st.tree["tank"];
    for (const char* k : {"breadth", "length", "depth", "height"})
      if (!tank[k]) throw SceneError(st.path + ": key 'tank." + k + "': the design study needs the scene's tank geometry");
    if (model.empty()) model = tank["model"].as<std::string>();
    if (model == "none") throw UsageError("--model: a tank model, not 'none'");
    const double depth0 = tank["depth"].as<double>();
    st.length = tank["length"].as<double>();
    st.bottom_z = tank["bottom_z"] ? tank["bottom_z"].as<double>() : -0.5 * depth0;
    st.rho = tank["liquid_density"] ? tank["liquid_density"].as<double>() : base.ship->rho;
    if (breadths.empty()) breadths = {tank["breadth"].as<double>()};
    st.omegas = a.numbers("omega").value_or(base.sweep_omegas);
    if (st.omegas.empty()) throw UsageError("no frequencies: give --omega or sweep.omega");
    check_frequencies(base, st.omegas, a.get("omega") ? "--omega" : st.path + ": sweep.omega");
    st.wn = natural_roll_frequency(*base.ship);
    check_frequencies(base, {st.wn}, st.path + ": the ship's roll natural frequency");
    int jobs = static_cast<int>(a.number("jobs", 0, 1024).value_or(base.jobs));
    if (jobs == 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

    std::vector<Candidate> cands;
    for (double b : breadths)
      for (double d : depths) {
        Candidate c;
        c.depth = d;
        c.breadth = b;
        cands.push_back(c);
      }
    // Tasks: the candidates, all here, a shard, the MPI farm or a merge (apps/Shard.hpp).
    TaskSplit split(a, "design", cands.size(), {"fill-depths", "breadths", "model", "confirm", "omega"});
    const std::vector<std::string> texts = {base_text};
    split.check_scenes(texts);
    const InterruptGuard guard("design");  // a signal: temporaries removed, exit 128 + signal
    const auto t0 = std::chrono::steady_clock::now();
    std::mutex io;
    std::size_t done = 0;
    auto report = [&](const Candidate& c) {
      std::lock_guard<std::mutex> lock(io);
      std::fprintf(stderr, "design %zu/%zu: depth %.4g m, breadth %.4g m: peak %.4g deg, at w_n %.4g deg%s (%.2f s)\n",
                   ++done, cands.size(), c.depth, c.breadth, c.peak_deg, c.natural_deg,
                   c.failed ? (", FAILED: " + c.failure).c_str() : "", c.wall_s);
    };
    if (split.mode() == TaskSplit::Mode::Here) {
      std::atomic<std::size_t> next{0};
      auto worker = [&] {
        for (std::size_t i; (i = next++) < cands.size();) {
          st.run(cands[i], model);
          report(cands[i]);
        }
      };
      std::vector<std::thread> pool;
      for (int j = 0; j < std::min<int>(jobs, static_cast<int>(cands.size())); ++j) pool.emplace_back(worker);
      for (auto& t : pool) t.join();
    } else {
      const std::vector<std::string> results = split.run(
          [&](std::size_t i) {
            Candidate c = cands[i];
            st.run(c, model);
            return candidate_bytes(c);
          },
          [&](std::size_t i, const std::string& b) {
            cands[i] = candidate_from_bytes(b);
            report(cands[i]);
          },
          [&](std::size_t i) { return "candidate depth " + num(cands[i].depth) + " m, breadth " + num(cands[i].breadth) + " m"; });
      if (split.mode() == TaskSplit::Mode::Shard) {
        make_directory(a.out_dir());
        split.write_record(a.out_dir(), texts, results);
        return kOk;
      }
      if (!split.writes_results()) return kOk;  // an MPI worker: rank 0 writes the files
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    int best = -1;
    for (std::size_t i = 0; i < cands.size(); ++i)
      if (!cands[i].failed && (best < 0 || cands[i].peak_deg < cands[best].peak_deg)) best = static_cast<int>(i);

    Candidate conf;
    const bool confirming = !confirm.empty() && best >= 0;
    if (confirming) {
      conf.depth = cands[best].depth;
      conf.breadth = cands[best].breadth;
      std::fprintf(stderr, "design: confirming the best candidate with the %s model\n", confirm.c_str());
      // The confirmation's frequencies on all threads: one sweep, jobs at once.
      st.run(conf, confirm, jobs);
    }

    const std::string dir = a.out_dir();
    make_directory(dir);
    CsvTable t;
    t.header = {"fill_depth", "breadth", "liquid_mass", "tank_frequency_ratio", "peak_roll_deg",
                "roll_at_natural_deg", "failed", "best", "peak_steady_method", "natural_steady_method"};
    for (std::size_t i = 0; i < cands.size(); ++i) t.add(csv_row(cands[i], static_cast<int>(i) == best));
    t.write(dir + "/design.csv");
    if (confirming) {
      CsvTable c;
      c.header = {"model", "fill_depth", "breadth", "liquid_mass", "tank_frequency_ratio", "peak_roll_deg",
                  "roll_at_natural_deg", "failed", "best", "peak_steady_method", "natural_steady_method"};
      std::vector<std::string> row = csv_row(conf, true);
      row.insert(row.begin(), confirm);
      c.add(row);
      row = csv_row(cands[best], true);
      row.insert(row.begin(), model);
      c.add(row);
      c.write(dir + "/confirm.csv");
    }
    {
      AtomicFile f(dir + "/design.h5");
      H5Writer h5(f.temp_path());
      h5.attribute(h5.root(), "scene", base_text);
      h5.attribute(h5.root(), "model", model);
      h5.attribute(h5.root(), "roll_natural_frequency", st.wn);
      h5.attribute(h5.root(), "best", static_cast<long>(best));
      h5.attribute(h5.root(), "wall_s", wall);
      for (std::size_t i = 0; i < cands.size(); ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "candidate_%02zu", i);
        write_candidate(h5, h5.group(h5.root(), name), cands[i], static_cast<int>(i) == best);
      }
      if (confirming) {
        const hid_t g = h5.group(h5.root(), "confirm");
        h5.attribute(g, "model", confirm);
        write_candidate(h5, g, conf, true);
      }
      h5.close();
      f.commit();
    }

    std::printf("Design study of %s: %zu candidates, %s model, w_n = %.4f rad/s, %zu frequencies %.3g-%.3g rad/s (%.1f s wall)\n\n",
                st.path.c_str(), cands.size(), model.c_str(), st.wn, st.omegas.size(), st.omegas.front(),
                st.omegas.back(), wall);
    std::printf("| fill depth [m] | breadth [m] | liquid mass [kg] | w_tank / w_n | peak roll [deg] | roll at w_n [deg] | |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (std::size_t i = 0; i < cands.size(); ++i) {
      const Candidate& c = cands[i];
      std::printf("| %.4g | %.4g | %.4g | %.3f | %.4f | %.4f | %s |\n", c.depth, c.breadth, c.liquid_mass, c.ratio,
                  c.peak_deg, c.natural_deg, c.failed ? "failed" : static_cast<int>(i) == best ? "**best**" : "");
    }
    if (best >= 0)
      std::printf("\nbest: fill depth %.4g m, breadth %.4g m: peak roll %.4f deg over the band\n", cands[best].depth,
                  cands[best].breadth, cands[best].peak_deg);
    if (confirming)
      std::printf("confirmed with %s: peak roll %.4f deg, at w_n %.4f deg%s (%.1f s)\n", confirm.c_str(), conf.peak_deg,
                  conf.natural_deg, conf.failed ? (" FAILED: " + conf.failure).c_str() : "", conf.wall_s);
    for (const Candidate& c : cands)
      if (c.failed) std::fprintf(stderr, "slosh design: depth %g m, breadth %g m: %s\n", c.depth, c.breadth, c.failure.c_str());
    std::printf("wrote %s/design.csv and %s/design.h5\n", dir.c_str(), dir.c_str());
    return best >= 0 ? kOk : kSimulationFailed;
  });
}

}  // namespace slosh::app
