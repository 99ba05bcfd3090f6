#include "solver/DensityTreatment.hpp"

#include "solver/SphSystem.hpp"

#include <stdexcept>

namespace slosh::sph {

void MlsDensityReinit::after_step(SphSystem& s, long step) {
  if (interval_ <= 0 || step % interval_ != 0) return;
  rho_.resize(s.fluid().size());
  s.mls_density(rho_);  // from the sources of the end-of-step evaluation
  s.fluid().rho.swap(rho_);
  s.evaluate(s.time());  // the next step starts from rates of the re-initialised state
}

std::vector<std::string> density_names() { return {"none", "mls", "delta"}; }

std::unique_ptr<DensityTreatment> make_density_treatment(const std::string& name, int mls_interval, Real delta) {
  if (name == "none") return std::make_unique<NoDensityTreatment>();
  if (name == "mls") return std::make_unique<MlsDensityReinit>(mls_interval);
  if (name == "delta") return std::make_unique<FourtakasDensityDiffusion>(delta);
  throw std::invalid_argument("unknown SPH density treatment '" + name + "'");
}

}  // namespace slosh::sph
