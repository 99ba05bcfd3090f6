# Tank A (data/scenes/tankA_antiroll_sph.yaml) with delta-SPH (delta = 0.1) instead of no density
# treatment: the still-water check of mdbc walls (validation/README.md "Tank A at rest").
environment: {density: 1000, gravity: 9.81}
tank:
  model: sph
  breadth: 0.64
  height: 0.14
  length: 0.252
  depth: 0.03
  bottom_z: 0.10          # the axis is 0.10 m below the bottom
  sph:
    particles: 2541
    kernel: cubic
    xsph: false   # the study used XSPH; see above
    tensile_correction: true
    tensile_form: simplified  # the study's form (zeta = 0.01); Monaghan's eps_t = 0.2 runs away in gentle sloshing (docs/sph.md)
    sound_speed: 25
    viscosity: artificial
    alpha: 0.02
    walls: ghost   # the study: repulsive (see above)
    density: delta
    integrator: predictor-corrector
    courant: 0.15
    moment_method: kinematic
forced:
  amplitude_deg: 6
  # 0.1 to 3.1 times the linear first sloshing frequency (2.65 rad/s), n * 0.265 rad/s
  omega: [0.265, 0.530, 0.795, 1.060, 1.325, 1.590, 1.855, 2.120, 2.385, 2.650, 2.915,
          3.180, 3.445, 3.710, 3.975, 4.240, 4.505, 4.770, 5.035, 5.300, 5.565, 5.830,
          6.095, 6.360, 6.625, 6.890, 7.155, 7.420, 7.685, 7.950, 8.215]
  periods: 12
  ramp_periods: 1
