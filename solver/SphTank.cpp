#include "solver/SphTank.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace slosh::sph {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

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
  rec_.last = m;
  rec_.last_h = m.angular_momentum;
  rec_.moment_force = set_.length * m.moment_force;
  rec_.moment_kinematic = set_.length * m.weight_moment;
  rec_.inertia = set_.length * m.inertia;
  for (std::size_t k = 0; k < set_.sensors.size(); ++k) {
    rec_.sensor_filters.emplace_back(set_.sensor_time_constant);
    rec_.sensor_filters.back().reset(sensor_pressure(k));
    rec_.sensor_stats.emplace_back(set_.sensor_wet_threshold * reference_pressure());
    rec_.sensor_stats.back().start(sensor_pressure(k));
  }
}

void SphTank::set_output_folder(const std::string& folder) { output_folder_ = folder; }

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
  if (!snapshots_ && !set_.snapshot_base.empty()) {
    // Snapshots only once a run starts (never for a tank only built), in the
    // run's own folder when the application gave one.
    std::string base = set_.snapshot_base;
    if (!output_folder_.empty()) {
      std::filesystem::create_directories(output_folder_);
      base = output_folder_ + "/" + std::filesystem::path(base).filename().string();
    }
    snapshots_ = std::make_unique<ParticleSnapshots>(base);
    snapshots_->write(sys_);
    next_snapshot_ = set_.snapshot_interval;
  }
  if (!rec_.started) {
    // The equilibrium start's settling phase, at rest at the first motion's angle.
    if (set_.settling_duration > 0) sys_.settle(a, set_.settling_duration, set_.settling_damping_time);
    sys_.start_at(a);
    rec_.last_h = sys_.angular_momentum();
    // The trapezoid's left end: the pressure in the frame the run starts in.
    for (std::size_t k = 0; k < rec_.sensor_stats.size(); ++k) {
      rec_.sensor_filters[k].reset(sensor_pressure(k));
      rec_.sensor_stats[k].start(sensor_pressure(k));
    }
    rec_.started = true;
  }
  if (sampled_) {
    for (SensorAccumulator& acc : rec_.sensor_stats) acc.begin_interval();
    sampled_ = false;
  }
  sys_.set_motion(a, b);
  rec_.ht.clear();
  rec_.hv.clear();
  rec_.ht.push_back(a.t);
  rec_.hv.push_back(rec_.last_h);
  double t_prev = sys_.time();
  sys_.advance_to(b.t, [this, &t_prev](const SphSystem& s) {
    rec_.ht.push_back(s.time());
    rec_.hv.push_back(s.angular_momentum());
    // Sensor peaks and impulses at every step (impacts last milliseconds).
    const double dt = s.time() - t_prev;
    for (std::size_t k = 0; k < rec_.sensor_stats.size(); ++k)
      rec_.sensor_stats[k].step(dt, rec_.sensor_filters[k].step(dt, sensor_pressure(k)));
    t_prev = s.time();
  });
  measure_end(b, fitted_slope_at_end(rec_.ht, rec_.hv));
  // Never silent: the first repair and the first exclusion leave a warning on every output.
  if (sys_.repairs() > 0 && !warned_repair_) {
    add_warning("SPH tank: particle densities outside the band were repaired (sph.out_of_band: repair; first by t = " +
                num(b.t) + " s); the count is the channel sph_repairs");
    warned_repair_ = true;
  }
  if (sys_.excluded() > 0 && !warned_exclude_) {
    add_warning("SPH tank: particles with densities outside the band were removed from the liquid (sph.out_of_band: "
                "exclude; first by t = " + num(b.t) + " s); the count is the channel sph_excluded, the mass lost shows in sph_liquid_mass");
    warned_exclude_ = true;
  }
  if (snapshots_ && b.t >= next_snapshot_ - 1e-12) {
    snapshots_->write(sys_);
    while (next_snapshot_ <= b.t + 1e-12) next_snapshot_ += set_.snapshot_interval;
  }
}

void SphTank::measure_end(const slosh::RollMotion& b, double dH_dt) {
  rec_.last = sys_.measure();
  rec_.last_h = rec_.last.angular_momentum;
  rec_.moment_force = set_.length * rec_.last.moment_force;
  rec_.moment_kinematic = set_.length * (-dH_dt + rec_.last.weight_moment);
  rec_.inertia = set_.length * rec_.last.inertia;
  rec_.phi_ddot = b.phi_ddot;
}

std::unique_ptr<slosh::TankState> SphTank::save() const {
  auto s = std::make_unique<SphTankState>();
  s->system = sys_.state();
  s->record = rec_;
  s->sampled = sampled_;
  return s;
}

void SphTank::restore(const slosh::TankState& state) {
  const auto* s = dynamic_cast<const SphTankState*>(&state);
  if (!s) throw std::logic_error("SPH tank: restore() given the state of another tank model");
  sys_.set_state(s->system);
  rec_ = s->record;
  sampled_ = s->sampled;
}

void SphTank::load(const slosh::RollMotion&, const double*, const double*, slosh::TankLoad& out) const {
  const double m = set_.moment_method == MomentMethod::Force ? rec_.moment_force : rec_.moment_kinematic;
  out.inertia = rec_.inertia;
  out.moment = m + rec_.inertia * rec_.phi_ddot;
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
}  // namespace

std::vector<slosh::Channel> SphTank::channels() const {
  std::vector<slosh::Channel> c = {{"sph_moment_force", "N m"},  {"sph_moment_kinematic", "N m"},
                                   {"sph_liquid_centre_y", "m"}, {"sph_liquid_centre_z", "m"},
                                   {"sph_kinetic_energy", "J"},  {"sph_max_speed", "m/s"},
                                   {"sph_steps", "1"},           {"sph_liquid_mass", "kg"},
                                   {"sph_repairs", "1"},         {"sph_excluded", "1"}};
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
  v[0] = rec_.moment_force;
  v[1] = rec_.moment_kinematic;
  v[2] = rec_.last.centre_y;
  v[3] = rec_.last.centre_z;
  v[4] = set_.length * rec_.last.kinetic_energy;
  v[5] = rec_.last.max_speed;
  v[6] = static_cast<double>(sys_.steps());
  v[7] = set_.length * rec_.last.mass;
  v[8] = static_cast<double>(sys_.repairs());
  v[9] = static_cast<double>(sys_.excluded());
  std::size_t j = 10;
  for (std::size_t k = 0; k < set_.sensors.size(); ++k) {
    const double p = sensor_pressure(k);
    v[j++] = p;
    v[j++] = sensor_pressure_interpolated(k);
    v[j++] = rec_.sensor_stats[k].peak(p);
    v[j++] = rec_.sensor_stats[k].integral();
  }
  sampled_ = true;
  for (std::size_t k = 0; k < set_.probes_y.size(); ++k) v[j++] = probe_elevation(k);
}

}  // namespace slosh::sph
