// Roll in irregular seas (README "Roll in irregular seas"): the Cummins
// roll equation in a synthesised JONSWAP sea against the linear spectral
// prediction, and the seastate command with tanks.
#include <catch2/catch.hpp>

#include "TestShips.hpp"
#include "shipdynamics/RollEquation.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/SeaState.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace slosh;

namespace {

RollScene ballast_scene(const Ship& ship) {
  TankRegistry none;
  none.emplace("none", no_tank_type());
  RollScene sc = load_scene_string("ship: " + test::data("ships/reference_barge.yaml") + "\n", "ballast.yaml", none);
  sc.ship = std::make_shared<const Ship>(ship);
  return sc;
}

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("BallastBargeInASmallJonswapSeaMatchesTheLinearSpectralPrediction", "[ship][seastate]") {
  // The linear barge (Bq = 0, linear GZ) in a JONSWAP sea peaked at the roll
  // resonance, Hs 2 mm (roll std about 0.45 deg: the 2 m model barge rolls
  // about 40 rad per metre of wave amplitude at its resonance). The oracle:
  // sigma^2 = int |H|^2 S dw with H = X44 / (C - (J + A(w)) w^2 + i w B(w))
  // from the fit's transfer function (SpectralEstimate's quadrature,
  // independent of the time integration). The error estimate: the std over
  // seeds of one record's sample variance for this synthesis (fixed
  // amplitudes, one random frequency per bin: synthesis_variance_error,
  // docs/irregular-seas.md section 4), over sqrt(N) for the mean of N seeds.
  // The mean variance must lie within 3 of those of the prediction.
  const Ship ship = test::linear_barge();
  const RollScene sc = ballast_scene(ship);
  const double T0 = 2 * M_PI / natural_roll_frequency(ship);
  SeaStateSettings s;
  s.hs = 0.002;
  s.tp = T0;
  s.gamma = 3.3;
  s.duration = 400.0;
  s.seeds = 4;
  s.jobs = 2;
  const SeaStateResult r = run_seastate(sc, s);
  REQUIRE(r.seeds.size() == 4u);
  double mean_var = 0.0;
  for (const auto& x : r.seeds) mean_var += x.roll_stats.std * x.roll_stats.std / r.seeds.size();
  const double predicted = r.predicted_roll_std * r.predicted_roll_std;
  const double var_error = r.roll_variance_error_synthesis / std::sqrt(4.0);
  std::printf("JONSWAP Hs %.3g m Tp %.4f s, %zu seeds x %.0f s: roll std %.5f deg, linear prediction %.5f deg; "
              "variance %.4e against %.4e rad^2, difference %.2f standard errors (%.2e, %.1f %%; a Gaussian sea's "
              "would be %.2e)\n",
              s.hs, s.tp, r.seeds.size(), s.duration, std::sqrt(mean_var) * 180 / M_PI, r.predicted_roll_std * 180 / M_PI,
              mean_var, predicted, (mean_var - predicted) / var_error, var_error, 100 * var_error / predicted,
              r.roll_variance_error_gaussian / std::sqrt(4.0));
  for (const auto& x : r.seeds)
    std::printf("  seed %llu: record variance %.4e, this realisation's own %.4e (%+.2f %%)\n",
                static_cast<unsigned long long>(x.seed), x.roll_stats.std * x.roll_stats.std, x.linear_roll_variance,
                100 * (x.roll_stats.std * x.roll_stats.std / x.linear_roll_variance - 1));
  CHECK(std::sqrt(mean_var) * 180 / M_PI < 1.0);
  CHECK(std::abs(mean_var - predicted) < 3 * var_error);
  // The error estimate is a real one, not a wide net: a few per cent of the variance.
  CHECK(var_error < 0.1 * predicted);
  // The sea itself: Hs / 4 within its own scatter (loose: 10 %).
  CHECK(r.wave_std.mean == Approx(s.hs / 4).epsilon(0.1));
}

TEST_CASE("SeaStateSeedsDoNotDependOnHowManyRunAtOnce", "[ship][seastate]") {
  const RollScene sc = ballast_scene(test::barge());
  SeaStateSettings s;
  s.hs = 0.002;
  s.tp = 1.0;
  s.duration = 20.0;
  s.seeds = 3;
  s.jobs = 1;
  const SeaStateResult one = run_seastate(sc, s);
  s.jobs = 3;
  const SeaStateResult three = run_seastate(sc, s);
  for (int i = 0; i < 3; ++i) {
    CHECK(one.seeds[i].seed == static_cast<std::uint64_t>(1 + i));
    CHECK(one.seeds[i].roll == three.seeds[i].roll);
  }
  CHECK(one.seeds[0].roll != one.seeds[1].roll);
}

TEST_CASE("SeaStateRefusesTheFrozenForm", "[ship][seastate][scene]") {
  TankRegistry none;
  none.emplace("none", no_tank_type());
  const RollScene sc = load_scene_string("ship: " + test::data("ships/reference_barge.yaml") +
                                             "\nhydro: {radiation: frozen}\n"
                                             "seastate: {hs: 0.01, tp: 1.0, duration: 10}\n",
                                         "frozen.yaml", none);
  REQUIRE(sc.seastate);
  CHECK_THROWS_WITH(run_seastate(sc, *sc.seastate), Catch::Contains("frozen.yaml:2") && Catch::Contains("Cummins"));
}

TEST_CASE("SeastateCompareReportsTheRmsReductionOfTheMultimodalAndShallowWaterTanks", "[ship][seastate][cli]") {
  // A short sea state (CI): the ballast barge, case 1 (multimodal) and case 2
  // (shallow water) in one JONSWAP sea near the roll resonance; the long
  // figures are in README "Roll in irregular seas".
  const std::string d = test::temp_dir("seastate");
  const std::string ship = test::data("ships/reference_barge.yaml");
  const std::string sea = "seastate: {spectrum: jonswap, hs: 0.004, tp: 1.0, gamma: 3.3, duration: 40, seeds: 2}\n";
  {
    std::ofstream(d + "/ballast.yaml") << "ship: " << ship << "\n" << sea;
    std::ofstream(d + "/case1.yaml")
        << "ship: " << ship << "\n"
        << "tank: {model: multimodal, breadth: 0.1665, length: 1.0, depth: 0.056, height: 0.098, modes: 11, "
           "damping: {viscosity: 4.0e-5}}\n";
    std::ofstream(d + "/case2.yaml") << "ship: " << ship << "\n"
                                     << "tank: {model: shallow_water, breadth: 0.333, length: 0.05, depth: 0.056, "
                                        "height: 0.098, shallow_water: {cells: 50, dispersion: effective_gravity}}\n";
  }
  const std::string cmd = std::string(SLOSH_EXE) + " compare " + d + "/ballast.yaml " + d + "/case1.yaml " + d +
                          "/case2.yaml --jobs 2 --out " + d + "/out >" + d + "/stdout 2>" + d + "/stderr";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string cmp = read(d + "/out/seastate_compare.csv");
  INFO(cmp);
  // Header, then the three scenes; the reduction of the first is 0.
  std::istringstream in(cmp);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("scene", 0) == 0) continue;
    std::vector<double> v;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) v.push_back(std::stod(cell));
    rows.push_back(v);
  }
  REQUIRE(rows.size() == 3u);
  CHECK(rows[0][4] == Approx(0.0).margin(1e-12));
  for (const auto& r : rows) CHECK(r[1] > 0.0);
  // Each scene's roll std consistent with its own table: the reduction from the two stds.
  for (int i = 1; i < 3; ++i) CHECK(rows[i][4] == Approx(1 - rows[i][1] / rows[0][1]).margin(1e-9));
  // Every scene's seastate.csv: two seeds and the row `all`.
  for (const char* l : {"ballast", "case1", "case2"}) {
    const std::string t = read(d + "/out/" + std::string(l) + "/seastate.csv");
    CHECK(t.find("seed,roll_std_deg,roll_significant_deg,roll_max_deg,wave_std_m") != std::string::npos);
    CHECK(t.find("\nall,") != std::string::npos);
    CHECK(std::ifstream(d + "/out/" + std::string(l) + "/seastate.h5").good());
  }
}

TEST_CASE("SeastateCommandWritesTheCsvAndTheH5", "[ship][seastate][cli]") {
  const std::string d = test::temp_dir("seastate1");
  const std::string cmd = std::string(SLOSH_EXE) + " seastate " + test::data("scenes/barge_ballast.yaml") +
                          " --hs 0.002 --tp 1.0 --duration 30 --seeds 2 --out " + d + "/out >" + d + "/stdout 2>" + d +
                          "/stderr";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string t = read(d + "/out/seastate.csv");
  CHECK(t.find("\n1,") != std::string::npos);
  CHECK(t.find("\n2,") != std::string::npos);
  CHECK(t.find("\nall,") != std::string::npos);
  std::ifstream h5(d + "/out/seastate.h5");
  CHECK(h5.good());
  // A missing height is a command-line error naming the option.
  const std::string bad = std::string(SLOSH_EXE) + " seastate " + test::data("scenes/barge_ballast.yaml") +
                          " --tp 1.0 --duration 30 --out " + d + "/bad >/dev/null 2>" + d + "/err";
  const int status = std::system(bad.c_str());
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(read(d + "/err").find("--hs") != std::string::npos);
}

TEST_CASE("SeastateSectionRefusesBadKeysByName", "[ship][seastate][scene]") {
  TankRegistry none;
  none.emplace("none", no_tank_type());
  const std::string ship = "ship: " + test::data("ships/reference_barge.yaml") + "\n";
  auto load = [&](const std::string& sea) { return load_scene_string(ship + sea, "sea.yaml", none); };
  // gamma belongs to the JONSWAP spectrum only: elsewhere it is an unknown key, not ignored.
  CHECK_THROWS_WITH(load("seastate: {spectrum: ittc, hs: 0.01, tp: 1.0, gamma: 2, duration: 10}\n"),
                    Catch::Contains("sea.yaml:2") && Catch::Contains("seastate.gamma"));
  CHECK_THROWS_WITH(load("seastate: {hs: -0.01, tp: 1.0, duration: 10}\n"), Catch::Contains("seastate.hs"));
  CHECK_THROWS_WITH(load("seastate: {hs: 0.01, duration: 10}\n"), Catch::Contains("seastate.tp"));
  CHECK_THROWS_WITH(load("seastate: {hs: 0.01, tp: 1.0, duration: 10, spectrum: bretschneider}\n"),
                    Catch::Contains("seastate.spectrum"));
  CHECK_THROWS_WITH(load("seastate: {hs: 0.01, tp: 1.0, duration: 10, heading_deg: 45}\n"),
                    Catch::Contains("seastate.heading_deg"));
  const RollScene ok = load("seastate: {spectrum: pierson_moskowitz, hs: 0.01, tp: 1.0, duration: 10, seeds: 3}\n");
  REQUIRE(ok.seastate);
  CHECK(ok.seastate->spectrum == SpectrumKind::PiersonMoskowitz);
  CHECK(ok.seastate->seeds == 3);
  CHECK(ok.seastate->ramp_duration == Approx(10.0));
}
