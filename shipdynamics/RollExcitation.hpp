#pragma once
// The wave moment of the roll equation as a function of time (docs/roll-model.md,
// "Wave moment" and "The Cummins form"). One virtual call per right-hand side:
//   - a regular beam wave: Delta GM alpha0(w) pi s_w sin(w t) D(t) (RegularWaveMoment);
//   - an irregular sea: the sum of its components through the excitation RAO
//     (shipdynamics/SeaStateMoment.hpp).

#include "shipdynamics/RegularWave.hpp"

namespace slosh {

class RollExcitation {
 public:
  virtual ~RollExcitation() = default;
  /// M_w(t), N m, positive in the sense of phi.
  virtual double moment(double t) const = 0;
};

/// M_w = M_a sin(w t) D(t), M_a = Delta GM alpha0 pi s_w (= |X44| zeta with
/// zeta = H/2 and |X44| = Delta GM alpha0 k, since pi s_w = k zeta).
class RegularWaveMoment final : public RollExcitation {
 public:
  RegularWaveMoment(double amplitude, const RegularWave& wave) : amplitude_(amplitude), wave_(wave) {}
  double moment(double t) const override {
    return amplitude_ * std::sin(wave_.omega * t) * wave_.ramp.value(t);
  }
  double amplitude() const { return amplitude_; }

 private:
  double amplitude_;
  RegularWave wave_;
};

}  // namespace slosh
