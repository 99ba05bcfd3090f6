#include "shallowwater/Solver.hpp"

#include "shipdynamics/TankModel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace slosh::sw {
namespace {

double minmod(double a, double b) { return a * b <= 0.0 ? 0.0 : (a > 0.0 ? std::min(a, b) : std::max(a, b)); }

// Limited slope from the left and right differences a, b (TVD: |slope/2| <= min(|a|, |b|)).
double limited(Limiter l, double a, double b) {
  switch (l) {
    case Limiter::minmod: return minmod(a, b);
    case Limiter::van_leer: return a * b <= 0.0 ? 0.0 : 2.0 * a * b / (a + b);
    case Limiter::mc: return minmod(minmod(2.0 * a, 2.0 * b), 0.5 * (a + b));
  }
  return 0.0;
}

// HLL flux of the shallow-water system (h, h u) with gravity g between the
// states L and R. Toro's two-rarefaction wave-speed estimates, and the exact
// front speeds u -+ 2 sqrt(g h) against a dry state. In 1-D without a passive
// scalar the HLLC flux equals this one (the contact carries no jump).
// Returns the largest |S| used.
double hll(double hL, double uL, double hR, double uR, double g, double& Fh, double& Fq) {
  if (hL <= 0.0 && hR <= 0.0) {
    Fh = Fq = 0.0;
    return 0.0;
  }
  const double aL = std::sqrt(g * hL), aR = std::sqrt(g * hR);
  double SL, SR;
  if (hL <= 0.0) {
    uL = 0.0;
    SL = uR - 2.0 * aR;
    SR = uR + aR;
  } else if (hR <= 0.0) {
    uR = 0.0;
    SL = uL - aL;
    SR = uL + 2.0 * aL;
  } else {
    const double us = 0.5 * (uL + uR) + aL - aR;
    const double as = std::max(0.0, 0.5 * (aL + aR) + 0.25 * (uL - uR));
    SL = std::min(uL - aL, us - as);
    SR = std::max(uR + aR, us + as);
  }
  const double qL = hL * uL, qR = hR * uR;
  const double fhL = qL, fqL = qL * uL + 0.5 * g * hL * hL;
  const double fhR = qR, fqR = qR * uR + 0.5 * g * hR * hR;
  if (SL >= 0.0) {
    Fh = fhL;
    Fq = fqL;
  } else if (SR <= 0.0) {
    Fh = fhR;
    Fq = fqR;
  } else {
    const double d = 1.0 / (SR - SL);
    Fh = (SR * fhL - SL * fhR + SL * SR * (hR - hL)) * d;
    Fq = (SR * fqL - SL * fqR + SL * SR * (qR - qL)) * d;
  }
  return std::max(std::abs(SL), std::abs(SR));
}

}  // namespace

Limiter limiter_from_name(const std::string& n) {
  if (n == "minmod") return Limiter::minmod;
  if (n == "van_leer") return Limiter::van_leer;
  if (n == "mc") return Limiter::mc;
  throw std::invalid_argument("unknown limiter '" + n + "'");
}
std::vector<std::string> limiter_names() { return {"minmod", "van_leer", "mc"}; }

Solver::Solver(const SolverSettings& s) : set_(s), dy_(s.breadth / s.cells) {
  if (s.cells < 4) throw std::invalid_argument("shallow-water solver: at least 4 cells");
  if (!(s.rk_order >= 1 && s.rk_order <= 3)) throw std::invalid_argument("shallow-water solver: rk_order 1, 2 or 3");
  const std::size_t n = static_cast<std::size_t>(s.cells);
  st_.h.assign(n, 0.0);
  st_.q.assign(n, 0.0);
  for (auto* v : {&u_, &ge_, &b_, &hm_, &hp_, &um_, &up_, &bm_, &bp_, &h1_, &q1_, &dh_, &dq_}) v->assign(n, 0.0);
  fh_.assign(n + 1, 0.0);
  fq_l_.assign(n + 1, 0.0);
  fq_r_.assign(n + 1, 0.0);
}

void Solver::reconstruct(const std::vector<double>& h, const std::vector<double>& q, const sph::FrameState& f) const {
  const int n = set_.cells;
  const double zb = set_.bottom_z;
  // Velocities, effective gravity g_e and the pseudo-bottom b: b_y = -F_y / g_e,
  // so that h + b is level wherever the liquid is at rest in the frame.
  for (int i = 0; i < n; ++i) {
    const double yi = y(i), zm = zb + 0.5 * h[i];
    u_[i] = h[i] > set_.dry_depth ? q[i] / h[i] : 0.0;
    ge_[i] = -f.g.z + f.ddphi * yi - f.dphi * f.dphi * zm + 2.0 * f.dphi * u_[i];
    const double Fy = f.g.y + f.ddphi * zm + f.dphi * f.dphi * yi;
    b_[i] = Fy / std::max(ge_[i], 1e-12);  // slope, turned into b below
  }
  double prev = b_[0];
  b_[0] = 0.0;
  for (int i = 1; i < n; ++i) {
    const double s = b_[i];
    b_[i] = b_[i - 1] - 0.5 * dy_ * (prev + s);
    prev = s;
  }
  // MUSCL: limited slopes of h, eta = h + b and u; wall ghosts mirror eta
  // and u (u -> -u), continue b linearly (so a tilted surface at rest is
  // continued exactly). First order beside a dry cell and for rk_order 1.
  const bool second = set_.rk_order > 1;
  for (int i = 0; i < n; ++i) {
    double sh = 0.0, se = 0.0, su = 0.0;
    const bool dry_near = h[i] <= set_.dry_depth || (i > 0 && h[i - 1] <= set_.dry_depth) ||
                          (i + 1 < n && h[i + 1] <= set_.dry_depth);
    if (second && !dry_near) {
      const double ei = h[i] + b_[i];
      double hl, el, ul, hr, er, ur;
      if (i > 0) {
        hl = h[i - 1];
        el = h[i - 1] + b_[i - 1];
        ul = u_[i - 1];
      } else {
        const double bg = 2.0 * b_[0] - b_[1];
        el = ei;
        hl = std::max(0.0, el - bg);
        ul = -u_[0];
      }
      if (i + 1 < n) {
        hr = h[i + 1];
        er = h[i + 1] + b_[i + 1];
        ur = u_[i + 1];
      } else {
        const double bg = 2.0 * b_[n - 1] - b_[n - 2];
        er = ei;
        hr = std::max(0.0, er - bg);
        ur = -u_[n - 1];
      }
      sh = limited(set_.limiter, h[i] - hl, hr - h[i]);
      se = limited(set_.limiter, ei - el, er - ei);
      su = limited(set_.limiter, u_[i] - ul, ur - u_[i]);
    }
    hm_[i] = h[i] - 0.5 * sh;
    hp_[i] = h[i] + 0.5 * sh;
    const double ei = h[i] + b_[i];
    bm_[i] = (ei - 0.5 * se) - hm_[i];
    bp_[i] = (ei + 0.5 * se) - hp_[i];
    um_[i] = u_[i] - 0.5 * su;
    up_[i] = u_[i] + 0.5 * su;
  }
}

void Solver::rhs(const std::vector<double>& h, const std::vector<double>& q, const sph::FrameState& f,
                 std::vector<double>& dh, std::vector<double>& dq) {
  const int n = set_.cells;
  const double c = set_.wave_factor;
  reconstruct(h, q, f);
  for (int i = 0; i < n; ++i) {
    if (!(std::isfinite(h[i]) && std::isfinite(q[i]))) {
      std::ostringstream os;
      os << "shallow-water tank: the state is not finite at t = " << f.t << " s in cell " << i;
      throw TankModelError(os.str());
    }
    if (h[i] > set_.dry_depth && !(ge_[i] > 0.0)) {
      std::ostringstream os;
      os << "shallow-water tank: the effective gravity normal to the bottom is " << ge_[i] << " m/s^2 at y = " << y(i)
         << " m, t = " << f.t << " s (the liquid leaves the bottom: outside the long-wave model)";
      throw TankModelError(os.str());
    }
  }
  smax_ = 0.0;
  // Walls: mirror states, no mass through them.
  {
    double Fh;
    smax_ = std::max(smax_, hll(hm_[0], -um_[0], hm_[0], um_[0], c * ge_[0], Fh, fq_r_[0]));
    fh_[0] = 0.0;
    smax_ = std::max(smax_, hll(hp_[n - 1], up_[n - 1], hp_[n - 1], -up_[n - 1], c * ge_[n - 1], Fh, fq_l_[n]));
    fh_[n] = 0.0;
  }
  // Interior faces: hydrostatic reconstruction about b* = max(b+_L, b-_R).
  for (int j = 1; j < n; ++j) {
    const int L = j - 1, R = j;
    const double bs = std::max(bp_[L], bm_[R]);
    const double hL = std::max(0.0, hp_[L] + bp_[L] - bs), hR = std::max(0.0, hm_[R] + bm_[R] - bs);
    const double gL = c * ge_[L], gR = c * ge_[R];
    double Gq;
    smax_ = std::max(smax_, hll(hL, up_[L], hR, um_[R], 0.5 * (gL + gR), fh_[j], Gq));
    fq_l_[j] = Gq + 0.5 * gL * (hp_[L] * hp_[L] - hL * hL);
    fq_r_[j] = Gq + 0.5 * gR * (hm_[R] * hm_[R] - hR * hR);
  }
  const double inv = 1.0 / dy_;
  for (int i = 0; i < n; ++i) {
    dh[i] = -(fh_[i + 1] - fh_[i]) * inv;
    dq[i] = -(fq_l_[i + 1] - fq_r_[i]) * inv - 0.5 * c * ge_[i] * (hm_[i] + hp_[i]) * (bp_[i] - bm_[i]) * inv;
  }
}

double Solver::step(double t_end, const sph::MotionInterval& motion) {
  const int n = set_.cells;
  std::vector<double>& h = st_.h;
  std::vector<double>& q = st_.q;
  const double t0 = st_.t;
  // Stage 1 also gives the wave speeds, hence the step.
  rhs(h, q, motion.at(t0, set_.g), dh_, dq_);
  const double left = t_end - t0;
  double dt = smax_ > 0.0 ? set_.cfl * dy_ / smax_ : left;
  if (dt >= left) dt = left;
  else if (dt > 0.5 * left) dt = 0.5 * left;  // no sliver at the end of the interval
  auto dry_out = [this, n](std::vector<double>& hh, std::vector<double>& qq) {
    for (int i = 0; i < n; ++i)
      if (hh[i] <= set_.dry_depth) qq[i] = 0.0;
  };
  // The first stage of both SSP schemes: U1 = U + dt L(U), then L(U1) at t0 + dt.
  auto euler_stage = [&]() {
    for (int i = 0; i < n; ++i) {
      h1_[i] = h[i] + dt * dh_[i];
      q1_[i] = q[i] + dt * dq_[i];
    }
    dry_out(h1_, q1_);
    rhs(h1_, q1_, motion.at(t0 + dt, set_.g), dh_, dq_);
  };
  if (set_.rk_order == 1) {
    for (int i = 0; i < n; ++i) {
      h[i] += dt * dh_[i];
      q[i] += dt * dq_[i];
    }
    dry_out(h, q);
  } else if (set_.rk_order == 2) {
    // SSP-RK2 (Heun): U1 = U + dt L(U); U = (U + U1 + dt L(U1)) / 2.
    euler_stage();
    for (int i = 0; i < n; ++i) {
      h[i] = 0.5 * (h[i] + h1_[i] + dt * dh_[i]);
      q[i] = 0.5 * (q[i] + q1_[i] + dt * dq_[i]);
    }
    dry_out(h, q);
  } else {
    // SSP-RK3 (Shu & Osher 1988).
    euler_stage();
    for (int i = 0; i < n; ++i) {
      h1_[i] = 0.75 * h[i] + 0.25 * (h1_[i] + dt * dh_[i]);
      q1_[i] = 0.75 * q[i] + 0.25 * (q1_[i] + dt * dq_[i]);
    }
    dry_out(h1_, q1_);
    rhs(h1_, q1_, motion.at(t0 + 0.5 * dt, set_.g), dh_, dq_);
    for (int i = 0; i < n; ++i) {
      h[i] = (h[i] + 2.0 * (h1_[i] + dt * dh_[i])) / 3.0;
      q[i] = (q[i] + 2.0 * (q1_[i] + dt * dq_[i])) / 3.0;
    }
    dry_out(h, q);
  }
  st_.t = dt == left ? t_end : t0 + dt;
  ++st_.steps;
  return dt;
}

Measures Solver::measure(const sph::FrameState& f, double rho) const {
  const int n = set_.cells;
  const std::vector<double>& h = st_.h;
  const std::vector<double>& q = st_.q;
  reconstruct(h, q, f);
  const double zb = set_.bottom_z, d = dy_, d2 = d * d / 12.0;
  Measures m;
  m.h_min = h[0];
  m.g_e_min = 1e300;
  double bottom = 0.0, weight = 0.0, inertia = 0.0, hrel = 0.0;
  for (int i = 0; i < n; ++i) {
    const double yi = y(i), hi = h[i], s = hp_[i] - hm_[i], zm = zb + 0.5 * hi;
    // Bottom pressure rho g_e h, g_e and h linear over the cell: integral of y g_e h.
    const double ge_c = ge_[i];
    bottom += ge_c * (hi * yi * d + s * d2) + f.ddphi * d2 * (yi * s + hi * d);
    // Weight moment integral of (y g_z - z g_y) over the liquid.
    weight += f.g.z * (hi * yi * d + s * d2) - f.g.y * (zb * hi * d + 0.5 * (hi * hi * d + s * s * d / 12.0));
    inertia += d * ((yi * yi + d2) * hi + (std::pow(zb + hi, 3) - std::pow(zb, 3)) / 3.0) + 2.0 * yi * s * d2;
    // Relative angular momentum: v = (u, w), w = -(z - z_b) u_y (incompressible, u uniform in depth).
    const double ul = i > 0 ? u_[i - 1] : -u_[0], ur = i + 1 < n ? u_[i + 1] : -u_[n - 1];
    const double uy = (ur - ul) / (2.0 * d);
    hrel += d * (-yi * uy * 0.5 * hi * hi - q[i] * zm);
    m.mass += hi * d;
    m.h_max = std::max(m.h_max, hi);
    m.h_min = std::min(m.h_min, hi);
    if (hi > set_.dry_depth) m.g_e_min = std::min(m.g_e_min, ge_c);
    m.max_speed = std::max(m.max_speed, std::abs(u_[i]));
  }
  if (m.g_e_min == 1e300) m.g_e_min = 0.0;
  // Walls: hydrostatic pressure over the wall depth, u = 0 at the wall.
  const double yl = -0.5 * set_.breadth, yr = 0.5 * set_.breadth;
  m.h_left = hm_[0];
  m.h_right = hp_[n - 1];
  const double ge_l = -f.g.z + f.ddphi * yl - f.dphi * f.dphi * (zb + 0.5 * m.h_left);
  const double ge_r = -f.g.z + f.ddphi * yr - f.dphi * f.dphi * (zb + 0.5 * m.h_right);
  const double PL = 0.5 * ge_l * m.h_left * m.h_left, PR = 0.5 * ge_r * m.h_right * m.h_right;
  m.moment_pressure = rho * (-bottom - PR * (zb + m.h_right / 3.0) + PL * (zb + m.h_left / 3.0));
  m.weight_moment = rho * weight;
  m.inertia = rho * inertia;
  m.angular_momentum = rho * hrel + f.dphi * m.inertia;
  m.mass *= rho;
  return m;
}

}  // namespace slosh::sw
