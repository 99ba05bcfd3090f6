#include "apps/Commands.hpp"

namespace slosh::app {

const TankRegistry& tank_registry() {
  static const TankRegistry r = {
      {"none", make_no_tank},
  };
  return r;
}

}  // namespace slosh::app
