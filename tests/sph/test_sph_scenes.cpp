// The shipped SPH scenes read cleanly and give the study's resolutions;
// bad values are errors that name the key.

#include "solver/SphScene.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace slosh::sph;

namespace {

SphTankSettings read_scene_tank(const std::string& file) {
  slosh::SceneSection scene = slosh::SceneSection::load_file(std::string(SLOSH_SOURCE_DIR) + "/data/scenes/" + file);
  slosh::SceneSection tank = scene.section("tank");
  REQUIRE(tank.choice("model", {"sph"}) == "sph");
  slosh::ShipSite site;
  site.on_ship = false;
  return slosh::read_sph_tank_settings(tank, site);
}

}  // namespace

TEST_CASE("Shipped SPH scenes give the reference study's particle counts", "[sph][scene]") {
  struct Case {
    const char* file;
    double particles;
  };
  for (const Case c : {Case{"tankA_antiroll_sph.yaml", 2541}, Case{"tankB_lng_case1_sph.yaml", 9300},
                       Case{"tankB_lng_case2_sph.yaml", 9300}, Case{"tankB_lng_case3_sph.yaml", 9300},
                       Case{"tankB_lng_case4_sph.yaml", 9300}, Case{"bench_tankB_dp5mm.yaml", 3114},
                       Case{"bench_barge_case1_tank.yaml", 3200}, Case{"tankB_lng_case1_sph_study.yaml", 9300},
                       Case{"tankB_lng_case2_sph_study.yaml", 9300}, Case{"tankB_lng_case3_sph_study.yaml", 9300},
                       Case{"tankB_lng_case4_sph_study.yaml", 9300}}) {
    const SphTankSettings s = read_scene_tank(c.file);
    const SphSystem sys(s.sph);
    INFO(c.file << ": " << sys.fluid().size() << " fluid particles");
    CHECK(std::abs(sys.fluid().size() / c.particles - 1.0) < 0.02);
  }
}

TEST_CASE("Shipped case-2 and tank-B scenes run the robust settings and their study twins the study's", "[sph][scene]") {
  // docs/sph.md "Robust defaults". The barge scenes' tank is read as on the rig (their ship is not loaded here).
  auto tank_of = [](const std::string& file) {
    slosh::SceneSection scene = slosh::SceneSection::load_file(std::string(SLOSH_SOURCE_DIR) + "/data/scenes/" + file);
    slosh::SceneSection tank = scene.section("tank");
    REQUIRE(tank.choice("model", {"sph"}) == "sph");
    slosh::ShipSite rig;
    rig.on_ship = false;
    return slosh::read_sph_tank_settings(tank, rig).sph;
  };
  for (const std::string base : {"barge_case2_sph", "barge_case2_sph_sw4.9e-3", "tankB_lng_case1_sph", "tankB_lng_case2_sph",
                                 "tankB_lng_case3_sph", "tankB_lng_case4_sph"}) {
    INFO(base);
    const SphSettings robust = tank_of(base + ".yaml"), study = tank_of(base + "_study.yaml");
    CHECK(robust.walls->name() == "adami");  // mdbc rings in still water (docs/sph.md "Robust defaults")
    CHECK(robust.kernel == "wendland");
    CHECK(robust.density->make()->diffusion_delta() == 0.1);
    CHECK(robust.shifting->name() == "none");  // shifting moves the resonant answers (docs/sph.md "Robust defaults")
    CHECK(robust.integrator->name() == "symplectic");
    CHECK(robust.out_of_band->action == OutOfBandAction::Repair);
    CHECK_FALSE(robust.xsph.on);
    CHECK_FALSE(robust.tensile.on);
    CHECK(study.walls->name() == "ghost");
    CHECK(study.shifting->name() == "none");
    CHECK(study.tensile.on);
    // The resolution and the physics of the liquid are the study's in both.
    CHECK(robust.particles == study.particles);
    CHECK(robust.sound_speed == study.sound_speed);
    CHECK(robust.viscosity->name() == study.viscosity->name());
  }
}

TEST_CASE("SPH scene errors name the key and what was expected", "[sph][scene]") {
  auto read = [](const std::string& sph) {
    slosh::SceneSection scene = slosh::SceneSection::load_string(
        "tank: {breadth: 0.4, length: 1, height: 0.3, depth: 0.1, sph: {" + sph + "}}\n", "bad.yaml");
    slosh::SceneSection tank = scene.section("tank");
    slosh::ShipSite site;
    return slosh::read_sph_tank_settings(tank, site);
  };
  CHECK_THROWS_WITH(read("kernel: quartic"), Catch::Contains("tank.sph.kernel"));
  CHECK_THROWS_WITH(read("viscosity: cleary, alpha: 0.02"), Catch::Contains("tank.sph.alpha"));
  CHECK_THROWS_WITH(read("particles: 100, spacing: 0.01"), Catch::Contains("tank.sph.spacing"));
  CHECK_THROWS_WITH(read("h_over_dx: 3"), Catch::Contains("tank.sph.h_over_dx"));
  CHECK_THROWS_WITH(read("tensile_correction: true, tensile_zeta: 0.01"), Catch::Contains("tank.sph.tensile_zeta"));
  CHECK_THROWS_WITH(read("tensile_correction: true, tensile_form: weak"), Catch::Contains("tank.sph.tensile_form"));
  CHECK_NOTHROW(read("kernel: cubic, walls: dynamic, boundary_layers: 2, integrator: rk4"));
  CHECK_NOTHROW(read("tensile_correction: true, tensile_form: simplified, tensile_zeta: 0.02"));
}

TEST_CASE("Absurd SPH tank values are refused naming the key", "[sph][scene]") {
  // Issue 12 finding 7: a spacing that implies one particle (or billions), a
  // tank 1.2e29 m long, a tank below the keel: refused when the scene is read.
  auto read = [](const std::string& yaml, const slosh::ShipSite& site) {
    slosh::SceneSection tank = slosh::SceneSection::load_string(yaml, "t.yaml");
    return slosh::read_sph_tank_settings(tank, site);
  };
  slosh::ShipSite rig;
  rig.on_ship = false;
  const std::string base = "{breadth: 1.0, length: 0.5, height: 0.5, depth: 0.1";
  CHECK_NOTHROW(read(base + ", sph: {particles: 400}}", rig));
  CHECK_THROWS_WITH(read(base + ", sph: {spacing: 1e-300}}", rig), Catch::Contains("spacing"));
  CHECK_THROWS_WITH(read(base + ", sph: {spacing: 0.09}}", rig), Catch::Contains("spacing"));
  CHECK_THROWS_WITH(read(base + ", sph: {particles: 10000000}}", rig), Catch::Contains("particles"));
  CHECK_THROWS_WITH(read("{breadth: 1.0, length: 1.2e29, height: 0.5, depth: 0.1}", rig), Catch::Contains("length"));
  slosh::ShipSite ship;  // keel 0.2 m below G, deck 0.3 m above
  ship.keel_z = -0.2;
  ship.deck_z = 0.3;
  CHECK_NOTHROW(read(base + ", bottom_z: -0.2, sph: {particles: 400}}", ship));
  CHECK_THROWS_WITH(read(base + ", bottom_z: -0.3, sph: {particles: 400}}", ship), Catch::Contains("bottom_z"));
  CHECK_THROWS_WITH(read(base + ", bottom_z: 0.0, sph: {particles: 400}}", ship), Catch::Contains("height"));
}
