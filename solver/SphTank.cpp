#include "solver/SphTank.hpp"

#include <cmath>
#include <sstream>

namespace slosh::sph {
namespace {

bool finite(const slosh::RollMotion& m) {
  return std::isfinite(m.t) && std::isfinite(m.phi) && std::isfinite(m.phi_dot) && std::isfinite(m.phi_ddot);
}

// Slope at t_end of the least-squares quadratic through (t_k, H_k): the
// kinematic route's dH/dt, smoothed over the interval's sub-steps. Falls back
// to the difference quotient with fewer than 3 samples.
double fitted_slope_at_end(const std::vector<double>& t, const std::vector<double>& h) {
  const std::size_t n = t.size();
  const double t1 = t.back(), span = t.back() - t.front();
  if (n < 2 || span <= 0.0) return 0.0;
  if (n < 3) return (h.back() - h.front()) / span;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const double s = (t[k] - t1) / span, x = h[k] - h.back();
    const Eigen::Vector3d p(1.0, s, s * s);
    A += p * p.transpose();
    rhs += x * p;
  }
  const Eigen::Vector3d c = A.ldlt().solve(rhs);
  return c[1] / span;
}

}  // namespace

SphTank::SphTank(const SphTankSettings& s) : set_(s), sys_(s.sph) {
  // Before the first advance: the liquid at rest, level in the tank frame.
  const LiquidMeasures m = sys_.measure();
  last_ = m;
  last_h_ = m.angular_momentum;
  moment_force_ = set_.length * m.moment_force;
  moment_kinematic_ = set_.length * m.weight_moment;
  inertia_ = set_.length * m.inertia;
}

double SphTank::natural_frequency() const {
  const double k1 = std::acos(-1.0) / set_.sph.breadth;
  return std::sqrt(set_.sph.g * k1 * std::tanh(k1 * set_.sph.depth));
}

void SphTank::do_advance(const slosh::RollMotion& a, const slosh::RollMotion& b) {
  if (!finite(a) || !finite(b) || !(b.t > a.t)) {
    std::ostringstream os;
    os << "SPH tank: bad motion for advance from t = " << a.t << " (phi " << a.phi << ", phi' " << a.phi_dot
       << ", phi'' " << a.phi_ddot << ") to t = " << b.t << " (phi " << b.phi << ", phi' " << b.phi_dot
       << ", phi'' " << b.phi_ddot << ")";
    throw slosh::TankModelError(os.str());
  }
  if (!started_) {
    sys_.start_at(a);
    last_h_ = sys_.measure().angular_momentum;
    started_ = true;
  }
  sys_.set_motion(a, b);
  ht_.clear();
  hv_.clear();
  ht_.push_back(a.t);
  hv_.push_back(last_h_);
  sys_.advance_to(b.t, [this](const SphSystem& s) {
    ht_.push_back(s.time());
    hv_.push_back(s.measure().angular_momentum);
  });
  measure_end(b, fitted_slope_at_end(ht_, hv_));
}

void SphTank::measure_end(const slosh::RollMotion& b, double dH_dt) {
  last_ = sys_.measure();
  last_h_ = last_.angular_momentum;
  moment_force_ = set_.length * last_.moment_force;
  moment_kinematic_ = set_.length * (-dH_dt + last_.weight_moment);
  inertia_ = set_.length * last_.inertia;
  phi_ddot_ = b.phi_ddot;
}

void SphTank::load(const slosh::RollMotion&, const double*, const double*, slosh::TankLoad& out) const {
  const double m = set_.moment_method == MomentMethod::Force ? moment_force_ : moment_kinematic_;
  out.inertia = inertia_;
  out.moment = m + inertia_ * phi_ddot_;
}

std::vector<slosh::Channel> SphTank::channels() const {
  return {{"sph_moment_force", "N m"},      {"sph_moment_kinematic", "N m"}, {"sph_liquid_centre_y", "m"},
          {"sph_liquid_centre_z", "m"},     {"sph_kinetic_energy", "J"},     {"sph_max_speed", "m/s"},
          {"sph_steps", "1"}};
}

void SphTank::sample(const slosh::RollMotion&, const double*, const double*, const double*, double* v) const {
  v[0] = moment_force_;
  v[1] = moment_kinematic_;
  v[2] = last_.centre_y;
  v[3] = last_.centre_z;
  v[4] = set_.length * last_.kinetic_energy;
  v[5] = last_.max_speed;
  v[6] = static_cast<double>(sys_.steps());
}

}  // namespace slosh::sph
