#include "solver/SphTank.hpp"

#include <cmath>
#include <cstdio>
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
  for (std::size_t k = 0; k < set_.sensors.size(); ++k) {
    sensor_filters_.emplace_back(set_.sensor_time_constant);
    sensor_filters_.back().reset(sensor_pressure(k));
    sensor_stats_.emplace_back(set_.sensor_wet_threshold * reference_pressure());
    sensor_stats_.back().start(sensor_pressure(k));
  }
  if (!set_.snapshot_base.empty()) {
    snapshots_ = std::make_unique<ParticleSnapshots>(set_.snapshot_base);
    snapshots_->write(sys_);
    next_snapshot_ = set_.snapshot_interval;
  }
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
    // The trapezoid's left end: the pressure in the frame the run starts in.
    for (std::size_t k = 0; k < sensor_stats_.size(); ++k) {
      sensor_filters_[k].reset(sensor_pressure(k));
      sensor_stats_[k].start(sensor_pressure(k));
    }
    started_ = true;
  }
  if (sampled_) {
    for (SensorAccumulator& acc : sensor_stats_) acc.begin_interval();
    sampled_ = false;
  }
  sys_.set_motion(a, b);
  ht_.clear();
  hv_.clear();
  ht_.push_back(a.t);
  hv_.push_back(last_h_);
  double t_prev = sys_.time();
  sys_.advance_to(b.t, [this, &t_prev](const SphSystem& s) {
    ht_.push_back(s.time());
    hv_.push_back(s.measure().angular_momentum);
    // Sensor peaks and impulses at every step (impacts last milliseconds).
    const double dt = s.time() - t_prev;
    for (std::size_t k = 0; k < sensor_stats_.size(); ++k)
      sensor_stats_[k].step(dt, sensor_filters_[k].step(dt, sensor_pressure(k)));
    t_prev = s.time();
  });
  measure_end(b, fitted_slope_at_end(ht_, hv_));
  if (snapshots_ && b.t >= next_snapshot_ - 1e-12) {
    snapshots_->write(sys_);
    while (next_snapshot_ <= b.t + 1e-12) next_snapshot_ += set_.snapshot_interval;
  }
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

namespace {
const char* wall_name(PressureSensor::Wall w) {
  switch (w) {
    case PressureSensor::Wall::Left: return "left";
    case PressureSensor::Wall::Right: return "right";
    case PressureSensor::Wall::Bottom: return "bottom";
    case PressureSensor::Wall::Roof: return "roof";
  }
  return "?";
}
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
}  // namespace

std::vector<slosh::Channel> SphTank::channels() const {
  std::vector<slosh::Channel> c = {{"sph_moment_force", "N m"},  {"sph_moment_kinematic", "N m"},
                                   {"sph_liquid_centre_y", "m"}, {"sph_liquid_centre_z", "m"},
                                   {"sph_kinetic_energy", "J"},  {"sph_max_speed", "m/s"},
                                   {"sph_steps", "1"},           {"sph_liquid_mass", "kg"}};
  const double p0 = reference_pressure(), wet = set_.sensor_wet_threshold * p0;
  for (const PressureSensor& p : set_.sensors) {
    const std::string n = std::string("sph_p_") + wall_name(p.wall) + "_" + num(p.at);
    c.push_back({n, "Pa", slosh::ChannelKind::Instant, p0});
    c.push_back({n + "_shepard", "Pa", slosh::ChannelKind::Instant, p0});
    c.push_back({n + "_peak", "Pa", slosh::ChannelKind::MaxSinceSample, p0});
    c.push_back({n + "_impulse", "Pa s", slosh::ChannelKind::IntegralSinceSample, p0, wet});
  }
  for (Real y : set_.probes_y) c.push_back({"sph_elevation_y" + num(y), "m"});
  return c;
}

double SphTank::sensor_pressure(std::size_t k) const {
  const PressureSensor& p = set_.sensors.at(k);
  const TankGeometry& g = sys_.geometry();
  const Real reach = sys_.force_model().support(), h = 0.5 * p.length;
  switch (p.wall) {
    case PressureSensor::Wall::Left: {
      const Real z = g.z_bottom + p.at;
      return sys_.wall_force(g.y_left, g.y_left + reach, z - h, z + h).y / p.length;
    }
    case PressureSensor::Wall::Right: {
      const Real z = g.z_bottom + p.at;
      return -sys_.wall_force(g.y_right - reach, g.y_right, z - h, z + h).y / p.length;
    }
    case PressureSensor::Wall::Bottom:
      return sys_.wall_force(p.at - h, p.at + h, g.z_bottom, g.z_bottom + reach).z / p.length;
    case PressureSensor::Wall::Roof:
      return -sys_.wall_force(p.at - h, p.at + h, g.z_roof - reach, g.z_roof).z / p.length;
  }
  return 0.0;
}

double SphTank::sensor_pressure_interpolated(std::size_t k) const {
  const PressureSensor& p = set_.sensors.at(k);
  const TankGeometry& g = sys_.geometry();
  double sum = 0;
  for (int j = 0; j < 5; ++j) {
    const Real s = p.length * ((j + 0.5) / 5.0 - 0.5);
    Vec2 pt;
    switch (p.wall) {
      case PressureSensor::Wall::Left: pt = {g.y_left, g.z_bottom + p.at + s}; break;
      case PressureSensor::Wall::Right: pt = {g.y_right, g.z_bottom + p.at + s}; break;
      case PressureSensor::Wall::Bottom: pt = {p.at + s, g.z_bottom}; break;
      case PressureSensor::Wall::Roof: pt = {p.at + s, g.z_roof}; break;
    }
    Real v = 0;
    if (sys_.pressure_at(pt, v)) sum += v;
  }
  return sum / 5.0;
}

double SphTank::probe_elevation(std::size_t k) const {
  const TankGeometry& g = sys_.geometry();
  return sys_.surface_height_at(set_.probes_y.at(k)) - (g.z_bottom + set_.sph.depth);
}

void SphTank::sample(const slosh::RollMotion&, const double*, const double*, const double*, double* v) const {
  v[0] = moment_force_;
  v[1] = moment_kinematic_;
  v[2] = last_.centre_y;
  v[3] = last_.centre_z;
  v[4] = set_.length * last_.kinetic_energy;
  v[5] = last_.max_speed;
  v[6] = static_cast<double>(sys_.steps());
  v[7] = set_.length * last_.mass;
  std::size_t j = 8;
  for (std::size_t k = 0; k < set_.sensors.size(); ++k) {
    const double p = sensor_pressure(k);
    v[j++] = p;
    v[j++] = sensor_pressure_interpolated(k);
    v[j++] = sensor_stats_[k].peak(p);
    v[j++] = sensor_stats_[k].integral();
  }
  sampled_ = true;
  for (std::size_t k = 0; k < set_.probes_y.size(); ++k) v[j++] = probe_elevation(k);
}

}  // namespace slosh::sph
