// slosh design end to end on the reference barge with the shallow-water tank:
// design.csv has exactly the specified columns, one row per candidate; the
// liquid mass follows the depth; a candidate the model refuses (too deep for
// the guard) is reported as failed, not fatal; the best row is the least peak
// roll of the others; a misspelt design key is a bad input (exit 3) naming
// file:line:key.

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <iterator>
#include <stdexcept>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

std::string temp_dir() {
  std::string t = "/tmp/slosh_sw_design_XXXXXX";
  if (!mkdtemp(&t[0])) throw std::runtime_error("mkdtemp");
  return t;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(f, line);) {
    std::vector<std::string> r;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) r.push_back(c);
    rows.push_back(r);
  }
  return rows;
}

int run(const std::string& cmd) {
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

}  // namespace

TEST_CASE("slosh design writes one row per candidate and picks the least peak roll - a refused candidate is reported",
          "[shallow-water][design][cli]") {
  const std::string d = temp_dir();
  std::ofstream(d + "/scene.yaml") << "ship: " << SLOSH_SOURCE_DIR << "/data/ships/reference_barge.yaml\n"
                                   << "tank: {model: shallow_water, breadth: 0.333, length: 0.05, depth: 0.056, "
                                      "height: 0.098, bottom_z: -0.028, shallow_water: {cells: 25}}\n"
                                   << "waves: {steepness: 7.35e-3, ramp_periods: 3}\n"
                                   << "sweep: {omega: [6.14, 6.52, 6.91], periods: 8}\n"
                                   << "design: {fill_depths: [0.03, 0.045, 0.12]}\n";
  // 0.12 m: h/B = 0.36, refused by the depth guard (and above the roof).
  const int rc = run(std::string(SLOSH_EXE) + " design " + d + "/scene.yaml --jobs 2 --out " + d + "/out > " + d +
                     "/log 2>&1");
  CHECK(rc == 0);
  const auto rows = read_csv(d + "/out/design.csv");
  REQUIRE(rows.size() == 4);
  CHECK(rows[0] == std::vector<std::string>{"fill_depth", "breadth", "liquid_mass", "tank_frequency_ratio",
                                            "peak_roll_deg", "roll_at_natural_deg", "failed", "best",
                                            "peak_steady_method", "natural_steady_method"});
  // A sub-stepped tank's figures: extrapolated (2) or the last periods (0), never shooting.
  for (int i : {1, 2}) {
    CHECK((rows[i][8] == "2" || rows[i][8] == "0"));
    CHECK((rows[i][9] == "2" || rows[i][9] == "0"));
  }
  CHECK(std::stod(rows[1][2]) == Approx(1000 * 0.333 * 0.03 * 0.05));
  CHECK(std::stod(rows[2][2]) == Approx(1000 * 0.333 * 0.045 * 0.05));
  CHECK(rows[1][6] == "0");
  CHECK(rows[2][6] == "0");
  CHECK(rows[3][6] == "1");
  CHECK(rows[3][7] == "0");
  const double p1 = std::stod(rows[1][4]), p2 = std::stod(rows[2][4]);
  CHECK(rows[1][7] == (p1 < p2 ? "1" : "0"));
  CHECK(rows[2][7] == (p2 <= p1 ? "1" : "0"));
  CHECK(std::stod(rows[2][3]) > std::stod(rows[1][3]));  // a deeper tank sloshes faster
  struct stat st;
  CHECK(stat((d + "/out/design.h5").c_str(), &st) == 0);

  std::ofstream(d + "/bad.yaml") << "ship: " << SLOSH_SOURCE_DIR << "/data/ships/reference_barge.yaml\n"
                                 << "tank: {model: shallow_water, breadth: 0.333, length: 0.05, depth: 0.056, height: 0.098}\n"
                                 << "waves: {steepness: 7.35e-3}\n"
                                 << "sweep: {omega: [6.52], periods: 4}\n"
                                 << "design:\n  fill_depth: [0.03]\n";
  CHECK(run(std::string(SLOSH_EXE) + " design " + d + "/bad.yaml --out " + d + "/out2 2> " + d + "/err") == 3);
  std::ifstream err(d + "/err");
  const std::string msg((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  CHECK_THAT(msg, Catch::Contains("bad.yaml:6") && Catch::Contains("fill_depth"));
}
