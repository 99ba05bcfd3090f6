#pragma once
// The SPH tank of a rig scene (a tank without a ship), read as `slosh forced`
// reads it: the `environment` section (density, gravity) and `tank` with
// model sph. Shared by the SPH benchmarks that build a tank from a YAML tree
// they have edited from the command line. The scene stays open, so that the
// caller reads its own sections (e.g. `forced`) and calls finish() itself.

#include "shipdynamics/SceneSection.hpp"
#include "solver/SphScene.hpp"

#include <yaml-cpp/yaml.h>

#include <optional>
#include <sstream>
#include <string>

namespace slosh::bench {

struct RigSphScene {
  SceneSection scene;
  ShipSite site;  ///< the environment: density, gravity
  sph::SphTankSettings tank;
};

/// nullopt when the scene's tank is not an SPH tank.
inline std::optional<RigSphScene> read_rig_sph_scene(const YAML::Node& root, const std::string& path) {
  std::ostringstream text;
  text << root;
  SceneSection scene = SceneSection::load_string(text.str(), path);
  ShipSite site;
  site.on_ship = false;
  SceneSection env = scene.optional_section("environment");
  site.rho = env.number("density", 1000.0, Range::positive(), "kg/m^3");
  site.g = env.number("gravity", 9.81, Range::positive(), "m/s^2");
  env.finish();
  SceneSection tank = scene.section("tank");
  if (tank.choice("model", {"sph"}) != "sph") return std::nullopt;
  sph::SphTankSettings set = read_sph_tank_settings(tank, site);
  return RigSphScene{scene, site, std::move(set)};
}

}  // namespace slosh::bench
