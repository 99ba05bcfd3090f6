#include <catch2/catch.hpp>

#include "apps/Commands.hpp"
#include "benchmarks/BenchOptions.hpp"
#include "ship/TestShips.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/SceneSection.hpp"

#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace slosh;

TEST_CASE("UnknownKeyIsAnErrorNamingFileLineAndKey", "[scene]") {
  auto s = SceneSection::load_string("depth: 0.5\nbreadht: 1.0\n", "tank.yaml");
  s.number("depth", Range::positive(), "m");
  try {
    s.finish();
    FAIL("finish() accepted a misspelled key");
  } catch (const SceneError& e) {
    const std::string m = e.what();
    CHECK(m.find("tank.yaml:2") != std::string::npos);
    CHECK(m.find("'breadht'") != std::string::npos);
  }
}

TEST_CASE("OutOfRangeAndWrongTypeNameTheExpectation", "[scene]") {
  auto s = SceneSection::load_string("sub:\n  depth: -1\n  name: [1, 2]\n", "x.yaml");
  auto sub = s.section("sub");
  CHECK_THROWS_WITH(sub.number("depth", Range::positive(), "m"),
                    Catch::Contains("x.yaml:2") && Catch::Contains("'sub.depth'") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(sub.text("name"), Catch::Contains("expected a text value"));
  CHECK_THROWS_WITH(sub.number("missing", Range::positive(), "m"), Catch::Contains("required"));
}

// Issue 12, findings 4 and 5: what yaml-cpp accepts silently is refused,
// with FILE:LINE: key, before any value is read.

namespace {
std::string load_error(const std::string& text) {
  try {
    SceneSection::load_string(text, "s.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("NullOrEmptyValuesAreErrorsNeverDefaults", "[scene][strict]") {
  CHECK_THAT(load_error("ship: x.yaml\ntank: ~\n"),
             Catch::Contains("s.yaml:2") && Catch::Contains("key 'tank'") && Catch::Contains("got nothing"));
  CHECK_THAT(load_error("waves:\n  steepness: 0.01\n  ramp_periods: ~\n"),
             Catch::Contains("s.yaml:3") && Catch::Contains("'waves.ramp_periods'"));
  CHECK_THAT(load_error("tank: {model: multimodal, modes: ~}\n"), Catch::Contains("'tank.modes'"));
  CHECK_THAT(load_error("tank:\n  sph:\n    xsph:\n    courant: 1\n"),
             Catch::Contains("s.yaml:3") && Catch::Contains("'tank.sph.xsph'"));
  CHECK_THAT(load_error("sweep: {omega: [5, ~]}\n"), Catch::Contains("'sweep.omega[2]'"));
  CHECK_THAT(load_error("a: null\n"), Catch::Contains("'a'"));
  // A getter given a null node (a section built by hand) refuses it too.
  YAML::Node m(YAML::NodeType::Map);
  m["ramp_periods"] = YAML::Node(YAML::NodeType::Null);
  SceneSection s(m, "h.yaml", "waves");
  CHECK_THROWS_WITH(s.integer("ramp_periods", 0, Range::between(0, 10)), Catch::Contains("'waves.ramp_periods'"));
  CHECK_THROWS_WITH(s.optional_section("ramp_periods"), Catch::Contains("got nothing"));
  // An explicit empty mapping or list is not null.
  CHECK(load_error("tank: {}\n").empty());
}

TEST_CASE("DuplicateKeysAtEveryLevelAreErrors", "[scene][strict]") {
  CHECK_THAT(load_error("tank: {model: none}\nwaves: {steepness: 0}\ntank: {model: multimodal}\n"),
             Catch::Contains("s.yaml:3") && Catch::Contains("key 'tank'") && Catch::Contains("given twice") &&
                 Catch::Contains("line 1"));
  CHECK_THAT(load_error("sweep:\n  omega: [5]\n  periods: 30\n  periods: 3\n"),
             Catch::Contains("s.yaml:4") && Catch::Contains("'sweep.periods'"));
  CHECK_THAT(load_error("tank: {sph: {xsph: true, xsph: false}}\n"), Catch::Contains("'tank.sph.xsph'"));
  CHECK_THAT(load_error("list:\n  - {a: 1}\n  - a: 1\n    a: 2\n"),
             Catch::Contains("s.yaml:4") && Catch::Contains("'list[2].a'"));
  // The same key in two different mappings is fine.
  CHECK(load_error("a: {x: 1}\nb: {x: 1}\nl: [{x: 1}, {x: 2}]\n").empty());
}

TEST_CASE("SecondDocumentsTagsAndComplexKeysAreErrors", "[scene][strict]") {
  CHECK_THAT(load_error("a: 1\n---\na: 2\n"), Catch::Contains("s.yaml:2") && Catch::Contains("second YAML document"));
  CHECK_THAT(load_error("a: !foo 1\n"), Catch::Contains("s.yaml:1") && Catch::Contains("'a'") && Catch::Contains("tag"));
  CHECK_THAT(load_error("a: !!str 1\n"), Catch::Contains("tag"));
  CHECK_THAT(load_error("a: !foo {b: 1}\n"), Catch::Contains("tag"));
  CHECK_THAT(load_error("? [1, 2]\n: 3\n"), Catch::Contains("plain text"));
  CHECK(load_error("a: 1\n...\n").empty());  // an explicit end of the one document
  CHECK(load_error("---\na: 1\n").empty());
}

TEST_CASE("NumbersParseCompletely", "[scene][strict]") {
  auto s = SceneSection::load_string(
      "a: 0.017xyz\nb: 0x10\nc: .inf\nd: 1e999\ne: 3.9\nf: 0x10\ng: 1e3\nh: yes\ni: -2.5e-3\nj: 42\nk: ''\n", "n.yaml");
  CHECK_THROWS_WITH(s.number("a", Range(), ""), Catch::Contains("n.yaml:1") && Catch::Contains("'0.017xyz'"));
  CHECK_THROWS_WITH(s.number("b", Range(), ""), Catch::Contains("'0x10'"));
  CHECK_THROWS_WITH(s.number("c", Range(), ""), Catch::Contains("'.inf'"));
  CHECK_THROWS_WITH(s.number("d", Range(), ""), Catch::Contains("'1e999'"));
  CHECK_THROWS_WITH(s.integer("e", Range()), Catch::Contains("integer") && Catch::Contains("'3.9'"));
  CHECK_THROWS_WITH(s.integer("f", Range()), Catch::Contains("'0x10'"));
  CHECK_THROWS_WITH(s.integer("g", Range()), Catch::Contains("'1e3'"));
  CHECK_THROWS_WITH(s.flag("h", false), Catch::Contains("true or false") && Catch::Contains("'yes'"));
  CHECK(s.number("i", Range(), "") == -2.5e-3);
  CHECK(s.integer("j", Range()) == 42);
  CHECK_THROWS_WITH(s.text("k"), Catch::Contains("non-empty"));

  double v = 0;
  long long k = 0;
  for (const char* good : {"1", "-1", "+1.5", ".5", "5.", "1e-3", "1E+3", "0.017"}) CHECK(parse_number(good, v));
  for (const char* bad : {"", " 1", "1 ", "1e", "e3", ".", "-", "0x1p3", "inf", "nan", "1,5", "1.2.3", "0.017xyz"})
    CHECK_FALSE(parse_number(bad, v));
  CHECK(parse_integer("-12", k));
  CHECK(k == -12);
  for (const char* bad : {"", "3.9", "1e3", "0x10", " 3", "3 ", "99999999999999999999", "+"})
    CHECK_FALSE(parse_integer(bad, k));
}

TEST_CASE("InputFilesMustBeRegularAndOfReasonableSize", "[scene][strict]") {
  CHECK_THROWS_WITH(SceneSection::load_file("/dev/zero"), Catch::Contains("/dev/zero") && Catch::Contains("not a regular file"));
  CHECK_THROWS_WITH(SceneSection::load_file("/tmp"), Catch::Contains("folder"));
  char dir[] = "/tmp/slosh-input-XXXXXX";
  REQUIRE(mkdtemp(dir));
  const std::string big = std::string(dir) + "/big.yaml";
  { std::ofstream(big) << "a: 1\n"; }
  REQUIRE(truncate(big.c_str(), kMaxInputFileBytes + 1) == 0);  // sparse: costs no disk
  CHECK_THROWS_WITH(SceneSection::load_file(big), Catch::Contains("bytes"));
  // A key may name a larger file (a BEM dataset its own reader streams); a
  // text table read from it is still held to 16 MiB.
  auto named = SceneSection::load_string("data: big.yaml\n", std::string(dir) + "/scene.yaml");
  CHECK(named.file_path("data") == big);
  CHECK_THROWS_WITH(read_number_table(big, {"a"}), Catch::Contains("bytes"));
  auto s = SceneSection::load_string("ship: /dev/zero\n", std::string(dir) + "/scene.yaml");
  CHECK_THROWS_WITH(s.file_path("ship"), Catch::Contains("scene.yaml:1") && Catch::Contains("'ship'") &&
                                             Catch::Contains("not a regular file"));
}

TEST_CASE("NumberTablesAreReadStrictly", "[scene][strict][csv]") {
  char dir[] = "/tmp/slosh-table-XXXXXX";
  REQUIRE(mkdtemp(dir));
  const std::string p = std::string(dir) + "/gz.csv";
  auto error = [&](const std::string& text) -> std::string {
    std::ofstream(p) << text;
    try {
      read_number_table(p, {"heel_deg", "arm"});
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  };
  CHECK(error("# comment\nheel_deg, arm\n0,0\n10, 0.017\r\n").empty());
  CHECK_THAT(error("heel_deg,armour\n0,0\n"), Catch::Contains("gz.csv:1") && Catch::Contains("'heel_deg,arm'"));
  CHECK_THAT(error("heel_deg,arm,x\n0,0\n"), Catch::Contains("header"));
  CHECK_THAT(error("heel_deg,arm\n0,0\n10,0.017xyz\n"),
             Catch::Contains("gz.csv:3") && Catch::Contains("column 'arm'") && Catch::Contains("'0.017xyz'"));
  CHECK_THAT(error("heel_deg,arm\n0x10,0\n"), Catch::Contains("column 'heel_deg'"));
  CHECK_THAT(error("heel_deg,arm\n0,0,0\n"), Catch::Contains("2 comma-separated"));
  CHECK_THAT(error("heel_deg,arm\n0\n"), Catch::Contains("2 comma-separated"));
  CHECK_THAT(error("heel_deg,arm\n0,1e999\n"), Catch::Contains("finite"));
  CHECK_THAT(error(""), Catch::Contains("empty table"));
}

// Issue 12: a property-style fuzz test of the scene loader. Every shipped
// scene (data/scenes) and the shipped ship file are mutated a few hundred
// times, seeded (reproducible): a value made null, empty, huge, tiny,
// negative, NaN, infinite, non-integer, hex, half a number, text, a list or a
// mapping; a key deleted, given twice, tagged or added; a second document.
// The loader, with the application's tank registry, must either refuse the
// scene with a SceneError or a TankModelError (exit 3) or load values that
// are all finite; any other exception type, or a crash, fails the test.


namespace {

std::vector<std::string> shipped_scenes() {
  std::vector<std::string> out;
  const std::string dir = test::data("scenes");
  DIR* d = opendir(dir.c_str());
  REQUIRE(d);
  while (const dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") out.push_back(dir + "/" + n);
  }
  closedir(d);
  std::sort(out.begin(), out.end());
  return out;
}

/// A place in the tree a mutation can change: parent[key] or parent[index].
struct Slot {
  YAML::Node parent;
  std::string key;  // for a mapping
  std::size_t index = 0;
  bool in_map = true;
  YAML::Node get() const {
    YAML::Node p = parent;  // a handle on the same node
    return in_map ? p[key] : p[index];
  }
  void set(const YAML::Node& v) const {
    YAML::Node p = parent;
    if (in_map) p[key] = v;
    else p[index] = v;
  }
  void remove() const {
    YAML::Node p = parent;
    p.remove(key);
  }
};

void collect(YAML::Node n, std::vector<Slot>& out) {
  if (n.IsMap()) {
    for (auto kv : n) {
      const std::string k = kv.first.Scalar();
      out.push_back({n, k, 0, true});
      collect(n[k], out);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.push_back({n, "", i, false});
      collect(n[i], out);
    }
  }
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

/// Relative file paths made absolute, so the mutated copy can live elsewhere.
void absolutize(YAML::Node root, const std::string& folder, const std::vector<std::string>& keys) {
  for (const auto& k : keys)
    if (root[k] && root[k].IsScalar() && root[k].Scalar()[0] != '/') root[k] = folder + "/" + root[k].Scalar();
}

/// One random mutation of the tree (or of its text), as YAML text.
std::string mutate(const YAML::Node& original, std::mt19937& rng) {
  YAML::Node root = YAML::Clone(original);
  std::vector<Slot> slots;
  collect(root, slots);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const Slot s = slots[pick(slots.size())];
  static const std::vector<std::string> values = {
      "1e300", "-1e300", "-1", "0", "1e-300", "-1e-300", ".nan", ".inf", "-.inf", "2147483648", "-2147483649",
      "3.9", "0x10", "0.017xyz", "1e999", "abc", "true", "12", "1e6", "5e-324"};
  const int kind = static_cast<int>(pick(10));
  if (kind <= 3) {  // a new scalar value
    s.set(YAML::Node(values[pick(values.size())]));
    return emit(root);
  }
  if (kind == 4) {  // null or an empty text
    s.set(pick(2) ? YAML::Node(YAML::NodeType::Null) : YAML::Node(std::string()));
    return emit(root);
  }
  if (kind == 5) {  // a list or a mapping where something else was
    YAML::Node v(pick(2) ? YAML::NodeType::Sequence : YAML::NodeType::Map);
    if (v.IsSequence()) v.push_back(1.0), v.push_back("x");
    else v["a"] = 1;
    s.set(v);
    return emit(root);
  }
  if (kind == 6) {  // a key deleted, or an unknown key added
    if (s.in_map && pick(2)) s.remove();
    else if (s.get().IsMap()) s.get()["unknown_key"] = 1;
    else s.set(YAML::Node("1e-200"));
    return emit(root);
  }
  // Text mutations: a line given twice (a duplicate key), a tag, a second document.
  std::string text = emit(root);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const std::size_t i = pick(lines.size());
  if (kind == 7 && lines[i].find(':') != std::string::npos) lines.insert(lines.begin() + i, lines[i]);
  else if (kind == 8 && lines[i].find(": ") != std::string::npos)
    lines[i].insert(lines[i].find(": ") + 2, "!foo ");
  else lines.push_back("---\nwaves: {steepness: 0}");
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

/// No "inf" or "nan" anywhere in the resolved scene.
void require_finite(const YAML::Node& n, const std::string& path, const std::string& text) {
  if (n.IsScalar()) {
    const std::string v = n.Scalar();
    if (v.find("inf") != std::string::npos || v.find("nan") != std::string::npos) {
      INFO(text);
      FAIL("the resolved scene holds a value that is not finite: " + path + " = " + v);
    }
  } else if (n.IsMap()) {
    for (auto kv : n) require_finite(kv.second, path + "." + kv.first.Scalar(), text);
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) require_finite(n[i], path + "[" + std::to_string(i) + "]", text);
  }
}

void require_finite(const RollScene& sc, const std::string& text) {
  INFO(text);
  std::vector<double> v = {sc.steepness, sc.decay_duration, sc.phi0, sc.phi_dot0, sc.solver.rtol, sc.solver.atol,
                           sc.solver.max_step, sc.coupling_interval};
  v.insert(v.end(), sc.sweep_omegas.begin(), sc.sweep_omegas.end());
  v.insert(v.end(), sc.forced_omegas.begin(), sc.forced_omegas.end());
  if (sc.run_omega) v.push_back(*sc.run_omega);
  if (sc.decay_omega) v.push_back(*sc.decay_omega);
  if (sc.ship) {
    const Ship& s = *sc.ship;
    v.insert(v.end(), {s.length, s.breadth, s.depth, s.draft, s.KG, s.GM, s.roll_inertia, s.quadratic_damping, s.rho,
                       s.g});
  }
  for (double x : v) CHECK(std::isfinite(x));
  for (double w : sc.sweep_omegas) CHECK(w > 0);
  for (double w : sc.forced_omegas) CHECK(w > 0);
  require_finite(sc.resolved, "", text);
}

struct Tally {
  int loaded = 0, refused = 0;
};

/// Loads one mutated file; only SceneError and TankModelError may come out.
void try_load(const std::string& path, const std::string& content, const std::string& text, Tally& tally) {
  std::ofstream(path) << content;
  try {
    const RollScene sc = load_scene(path, app::tank_registry());
    require_finite(sc, text);
    ++tally.loaded;
  } catch (const SceneError&) {
    ++tally.refused;
  } catch (const TankModelError&) {
    ++tally.refused;
  } catch (const std::exception& e) {
    INFO("mutated file:\n" << text);
    FAIL_CHECK(std::string("the loader threw something other than SceneError or TankModelError: ") + e.what());
  }
}

}  // namespace

TEST_CASE("MutatedShippedScenesAreRefusedOrLoadFinite", "[scene][fuzz]") {
  const auto t0 = std::chrono::steady_clock::now();
  // SLOSH_FUZZ_SEED and SLOSH_FUZZ_PER_SCENE widen the search by hand (CI
  // uses the defaults: 15 scenes x 20 + 100 ship mutations, a few seconds).
  const char* seed_env = std::getenv("SLOSH_FUZZ_SEED");
  const char* per_env = std::getenv("SLOSH_FUZZ_PER_SCENE");
  const unsigned seed = seed_env ? static_cast<unsigned>(std::strtoul(seed_env, nullptr, 10)) : 20261214u;
  std::mt19937 rng(seed);
  const std::string d = test::temp_dir("fuzz");
  Tally tally;
  const std::vector<std::string> scenes = shipped_scenes();
  REQUIRE(scenes.size() >= 10);
  const int per_scene = per_env ? std::atoi(per_env) : 20;
  for (const std::string& file : scenes) {
    YAML::Node root = YAML::LoadFile(file);
    absolutize(root, test::data("scenes"), {"ship"});
    for (int k = 0; k < per_scene; ++k) {
      const std::string text = mutate(root, rng);
      try_load(d + "/scene.yaml", text, "# " + file + ", mutated:\n" + text, tally);
    }
  }
  // The ship file, under the ballast scene.
  YAML::Node ship = YAML::LoadFile(test::data("ships/reference_barge.yaml"));
  absolutize(ship, test::data("ships"), {"hydro_table"});
  const std::string ballast =
      "ship: " + d + "/ship.yaml\nwaves: {steepness: 7.35e-3}\nsweep: {omega: [5.0, 6.0], periods: 30}\n";
  for (int k = 0; k < 5 * per_scene; ++k) {
    const std::string text = mutate(ship, rng);
    std::ofstream(d + "/ship.yaml") << text;
    try_load(d + "/ballast.yaml", ballast, "# the reference ship file, mutated:\n" + text, tally);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("fuzz (seed " << seed << "): " << tally.loaded << " loaded, " << tally.refused << " refused, " << wall << " s");
  CHECK(tally.refused > tally.loaded / 4);  // the mutations do reach the checks
  CHECK(wall < 120.0);
}

// The benchmark programs' options (benchmarks/BenchOptions.hpp): a value is
// taken whole or refused with the option named, never read as 0 or cut short.
TEST_CASE("BenchmarkOptionsTakeWholeNumbersOrNameTheOption", "[scene][strict]") {
  using slosh::bench::option_integer;
  using slosh::bench::option_number;
  CHECK(option_number("--duration", "0.3") == 0.3);
  CHECK(option_number("--skin", "-2.5e-1") == -0.25);
  CHECK(option_integer("--threads", "16") == 16);
  for (const char* bad : {"2x", "0,3", "", " 1", "1 ", "inf", "nan", "0x10", "1e400"})
    CHECK_THROWS_WITH(option_number("--duration", bad),
                      Catch::Contains("--duration") && Catch::Contains(std::string("'") + bad + "'"));
  for (const char* bad : {"2.0", "1e3", "3x", "", "99999999999"})
    CHECK_THROWS_WITH(option_integer("--threads", bad),
                      Catch::Contains("--threads") && Catch::Contains(std::string("'") + bad + "'"));
  char prog[] = "bench", opt[] = "--threads";
  char* argv[] = {prog, opt};
  CHECK_THROWS_WITH(slosh::bench::option_value(2, argv, 1), Catch::Contains("--threads") && Catch::Contains("value"));
}
