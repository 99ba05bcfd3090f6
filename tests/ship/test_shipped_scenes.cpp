// Every scene shipped in data/scenes loads with the application's tank
// registry (keys, types, ranges, files), except the one that must be refused.

#include <catch2/catch.hpp>

#include "TestShips.hpp"
#include "apps/Commands.hpp"

#include <dirent.h>

#include <string>
#include <vector>

using namespace slosh;

TEST_CASE("EveryShippedSceneLoads", "[scene]") {
  const std::string dir = test::data("scenes");
  DIR* d = opendir(dir.c_str());
  REQUIRE(d);
  std::vector<std::string> files;
  while (dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") files.push_back(n);
  }
  closedir(d);
  REQUIRE(files.size() >= 8);
  for (const auto& f : files) {
    INFO(f);
    if (f == "barge_case2_multimodal.yaml") {
      // Shallow tank: the multimodal validity guard refuses it and names the SPH model.
      CHECK_THROWS_WITH(app::load(dir + "/" + f), Catch::Contains("SPH"));
      continue;
    }
    if (f.find("_design.yaml") != std::string::npos) {
      // A design study: its `design:` section is for `slosh design` alone (test_sw_design.cpp runs it).
      CHECK_THROWS_WITH(app::load(dir + "/" + f), Catch::Contains("slosh design"));
      continue;
    }
    const RollScene sc = app::load(dir + "/" + f);
    CHECK((!sc.sweep_omegas.empty() || !sc.forced_omegas.empty() || sc.seastate));
  }
}
