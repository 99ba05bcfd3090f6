#pragma once
// Time integration of the roll equation coupled to any tank through the
// tank-moment interface (docs/tank-interface.md).
//
// State y = [phi, phi', q_1..q_n, q_1'..q_n'] with n = tank.dof(). In each
// right-hand side the (n+1)x(n+1) system
//     [J_S + A44 + I_l   c^T ] [phi'']   [M_rest + M_damp + M_w + moment]
//     [c                 mass] [q''  ] = [force                         ]
// is solved (Eigen LU), so the liquid inertia is implicit: no added-mass
// instability however heavy the liquid. A sub-stepped tank (SPH) is advanced
// after every coupling interval with the ship's motion at both ends, and the
// integrator restarts there because the tank's load changes in a jump.
// Roll extrema are located by SUNDIALS root finding on phi' = 0 (dense output).

#include "shipdynamics/OdeSolver.hpp"
#include "shipdynamics/RollEquation.hpp"
#include "shipdynamics/TankModel.hpp"

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

namespace slosh {

/// Column-wise time histories with declared names and units.
struct History {
  std::vector<Channel> channels;
  std::vector<std::vector<double>> columns;  ///< columns[c][row]
  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  void declare(const std::vector<Channel>& ch) {
    channels = ch;
    columns.assign(ch.size(), {});
  }
  const std::vector<double>& column(const std::string& name) const;
};

struct RollExtremum {
  double t = 0.0;    ///< s
  double phi = 0.0;  ///< rad
};

struct RollRunResult;

/// How a sub-stepped tank's load is carried across a coupling interval
/// [t_k, t_k+1] (its inertia term is implicit either way).
enum class LoadPredictor {
  Constant,  ///< the moment measured at t_k (first order in the interval)
  Linear,    ///< extrapolated from the measurements at t_k-1 and t_k (second order)
};

struct CoupledSettings {
  SolverSettings solver;
  double coupling_interval = 0.0;  ///< s; 0 = the tank's own (sub-stepped tanks only)
  LoadPredictor predictor = LoadPredictor::Linear;
  double sample_interval = 0.0;    ///< s, spacing of the history rows (> 0)
  /// Early stop: every check_every samples (e.g. once per excitation period)
  /// the run so far is passed to stop(); returning true ends the run there.
  int check_every = 0;
  std::function<bool(const RollRunResult&)> stop;
  /// Called at every history sample with (t, t_end), e.g. for a progress line.
  std::function<void(double, double)> progress;
};

struct RollRunResult {
  History history;
  std::vector<RollExtremum> extrema;  ///< every root of phi' found, in time order
  SolverStats stats;
  double t_end = 0.0;
  bool stopped_early = false;  ///< stop() ended the run before t_end
  std::string failure;         ///< empty, or why the run ended before t_end (history kept up to there)
  long coupling_steps = 0;  ///< advance() calls of a sub-stepped tank
  double tank_seconds = 0.0;
  std::vector<std::string> warnings;
};

class CoupledRoll {
 public:
  CoupledRoll(const RollEquation& eq, TankModel& tank, const CoupledSettings& s);

  /// Integrates from t = 0 (phi0 rad, phi_dot0 rad/s, tank at its initial
  /// state) to t_end, stopping exactly at every sample and coupling time.
  RollRunResult run(double t_end, double phi0, double phi_dot0);

  /// The history channels a run writes, in order.
  std::vector<Channel> channels() const;

 private:
  const RollEquation& eq_;
  TankModel& tank_;
  CoupledSettings settings_;
  int n_;  // tank dof
  // Preallocated workspace of the right-hand side (no allocation inside it).
  TankLoad load_;
  Eigen::MatrixXd A_;
  Eigen::VectorXd b_, x_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  // Predictor of a sub-stepped tank's moment: moment(t) += slope (t - t_k).
  double t_k_ = 0.0, moment_slope_ = 0.0;

  /// Solves for phi'' and q'' at (t, y); leaves the tank load in load_.
  double accelerations(double t, const double* y, double* q_ddot);
  void rhs(double t, const double* y, double* ydot);
  void record(double t, const double* y, History& h);
};

}  // namespace slosh
