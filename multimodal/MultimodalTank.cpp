#include "multimodal/MultimodalTank.hpp"

#include "multimodal/AsymptoticInertia.hpp"
#include "multimodal/ExactInertia.hpp"

namespace slosh::multimodal {

namespace {
std::unique_ptr<ModalInertia> make_inertia(Formulation f, const ModalCoefficients& c) {
  if (f == Formulation::exact) return std::make_unique<ExactInertia>(c);
  return std::make_unique<AsymptoticInertia>(c);
}
}  // namespace

MultimodalTank::MultimodalTank(const MultimodalTankParameters& p)
    : p_(p),
      coef_(p.section, p.modes),
      inertia_(make_inertia(p.formulation, coef_)),
      guard_(coef_, p.height - p.section.depth, p.limits),
      xi_(p.damping_ratios.empty() ? std::vector<double>(p.modes, 0.0) : p.damping_ratios) {
  if (static_cast<int>(xi_.size()) != p.modes)
    throw std::invalid_argument("MultimodalTank: one damping ratio per mode is needed");
  const double B = p.section.breadth, h = p.section.depth, rho = p.section.rho, L = p.length, l = p.axis_offset;
  c_.resize(p.modes);
  for (int n = 0; n < p.modes; ++n) c_[n] = L * rho * (coef_.W[n] - l * coef_.Y[n]);
  I_l_ = L * (coef_.J1_O - rho * B * h * h * l + rho * B * h * l * l);
  if (auto v = guard_.judge_tank()) {
    if (!p.force_invalid) throw TankModelError(v.message);
    add_warning("forced past the validity guard: " + v.message);
    warned_[static_cast<int>(v.limit)] = true;
  }
}

void MultimodalTank::load(const RollMotion& m, const double* q, const double* qd, TankLoad& out) const {
  const int N = coef_.modes;
  const double L = p_.length, rho = p_.section.rho, g = p_.section.g;
  const double B = p_.section.breadth, h = p_.section.depth, l = p_.axis_offset;
  // Intrinsic inertia per unit length (mass, velocity-quadratic terms).
  inertia_->evaluate(q, qd, out.mass, out.force);
  double free_surface = 0.0;
  for (int n = 0; n < N; ++n) {
    const double mu = coef_.mu[n], s = coef_.sigma[n];
    // Potential rho g (B/2) beta_n = mu_n sigma_n^2 beta_n, damping, and the
    // tilt of gravity in tank axes (the phi'' part of the forcing is coupling).
    out.force[n] = L * (out.force[n] - mu * s * s * q[n] - 2.0 * xi_[n] * s * mu * qd[n] - rho * g * coef_.Y[n] * m.phi);
    free_surface += coef_.Y[n] * q[n];
  }
  out.mass *= L;
  out.coupling = c_;
  out.inertia = I_l_;
  out.moment = -L * rho * g * free_surface + L * rho * B * h * g * (l - h / 2.0) * m.phi;
}

double MultimodalTank::lateral_force(const RollMotion& m, const double* q_ddot) const {
  const double rho = p_.section.rho, g = p_.section.g, B = p_.section.breadth, h = p_.section.depth;
  const double l = p_.axis_offset;
  double s = 0.0;
  for (int n = 0; n < coef_.modes; ++n) s += q_ddot[n] * coef_.Y[n];
  // F_y = -rho B h (eta2'' + g theta + (h/2) theta'') - rho sum beta'' Y, eta2 = -l theta.
  return p_.length * (-rho * B * h * ((h / 2.0 - l) * m.phi_ddot + g * m.phi) - rho * s);
}

void MultimodalTank::check(const RollMotion& m, const double* q, const double* qd) {
  const auto v = guard_.judge_state(m.t, q, qd, p_.formulation == Formulation::asymptotic);
  if (!v) return;
  if (!p_.force_invalid || v.limit == ValidityLimit::not_finite) throw TankModelError(v.message);
  auto& warned = warned_[static_cast<int>(v.limit)];
  if (warned) return;
  warned = true;
  add_warning("forced past the validity guard: " + v.message);
}

std::vector<Channel> MultimodalTank::channels() const {
  std::vector<Channel> ch;
  for (int n = 1; n <= coef_.modes; ++n) ch.push_back({"beta_" + std::to_string(n), "m"});
  // The modal velocities too: with the amplitudes they are the whole tank
  // state, so that energies can be computed from a history.
  for (int n = 1; n <= coef_.modes; ++n) ch.push_back({"beta_dot_" + std::to_string(n), "m/s"});
  // Elevation above the calm level, in tank axes, at the walls y = +B/2 (port) and -B/2.
  ch.push_back({"zeta_port_wall", "m"});
  ch.push_back({"zeta_starboard_wall", "m"});
  return ch;
}

void MultimodalTank::sample(const RollMotion&, const double* q, const double* q_dot, const double*,
                            double* values) const {
  double port = 0.0, starboard = 0.0;
  const int N = coef_.modes;
  for (int n = 0; n < N; ++n) {
    values[n] = q[n];
    values[N + n] = q_dot[n];
    port += ((n + 1) % 2 ? -1.0 : 1.0) * q[n];  // f_n(B/2) = cos(n pi) = (-1)^n
    starboard += q[n];                          // f_n(-B/2) = 1
  }
  values[2 * N] = port;
  values[2 * N + 1] = starboard;
}

}  // namespace slosh::multimodal
