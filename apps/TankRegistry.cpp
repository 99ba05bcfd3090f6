#include "apps/Commands.hpp"
#include "multimodal/MultimodalScene.hpp"
#include "solver/SphScene.hpp"

namespace slosh::app {

const TankRegistry& tank_registry() {
  static const TankRegistry r = {
      {"none", make_no_tank},
      {"multimodal", make_multimodal_tank},
      {"sph", make_sph_tank},
  };
  return r;
}

}  // namespace slosh::app
