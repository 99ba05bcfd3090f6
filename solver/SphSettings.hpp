#pragma once
// Parameters of one SPH tank, fixed at construction (read from the scene by
// SphScene.cpp; the keys and their meaning are in docs/sph.md).

#include "solver/Types.hpp"

#include <string>

namespace slosh::sph {

struct SphSettings {
  // Tank and liquid
  Real breadth = 1.0;       ///< m, B
  Real height = 1.0;        ///< m, wall height (the roof closes the tank)
  Real depth = 0.5;         ///< m, still-water depth
  Real bottom_z = -0.25;    ///< m, height of the bottom's centre above the roll axis
  Real rho0 = 1000.0;       ///< kg/m^3
  Real g = 9.81;            ///< m/s^2

  // Resolution
  int particles = 0;        ///< fluid particles (used when spacing == 0)
  Real spacing = 0.0;       ///< m, dx (used when > 0)
  Real h_over_dx = 1.3;

  // Method
  std::string kernel = "wendland";           ///< cubic | gaussian | wendland
  std::string viscosity = "artificial";      ///< artificial | cleary
  Real alpha = 0.02;                         ///< artificial viscosity coefficient
  Real kinematic_viscosity = 1e-6;           ///< m^2/s, Cleary viscosity nu (mu = rho0 nu)
  std::string walls = "ghost";               ///< ghost | dynamic | repulsive
  int boundary_layers = 1;                   ///< layers of dynamic boundary particles
  std::string density = "none";              ///< none | mls | delta
  int mls_interval = 20;                     ///< steps between MLS re-initialisations
  Real delta = 0.1;                          ///< Fourtakas delta-SPH coefficient
  std::string integrator = "predictor-corrector";  ///< predictor-corrector | symplectic | rk4
  bool xsph = false;
  Real xsph_eps = 0.5;
  bool tensile_correction = false;
  std::string tensile_form = "monaghan";     ///< monaghan | simplified (TensileCorrection.hpp)
  Real tensile_eps = 0.2;                    ///< eps_t of Monaghan's form
  Real tensile_zeta = 0.01;                  ///< zeta of the simplified form
  Real courant = 0.2;                        ///< C_f
  Real sound_speed = 0.0;                    ///< m/s; 0: 20 sqrt(g depth)

  // Run control
  int threads = 1;
  int resort_interval = 50;                  ///< steps between re-sorting the fluid arrays by cell
  Real density_band = 0.3;                   ///< |rho/rho0 - 1| beyond this is an error (the peer code drops particles outside 700-1300 kg/m^3)
  Real initial_wave = 0.0;                   ///< m, amplitude a of a free mode-1 standing wave, flat at t = 0
};

}  // namespace slosh::sph
