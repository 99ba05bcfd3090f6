# Validation of issue 4 section 5 (tank A moment table): data/scenes/tankA_antiroll_sph.yaml
# with, instead of the study's settings: 1000 fluid particles (not 2541), ghost
# walls (the repulsive boundary particles launch the first fluid row at rest,
# docs/sph.md), the study's simplified tensile correction, 8 of the 31
# frequencies (n = 6, 9, 12, 15, 18, 21, 24, 28 times 0.265 rad/s, across 1.5-7.5 rad/s) and 6
# periods each (1 ramp period, the last 3 analysed), not 12.
environment: {density: 1000, gravity: 9.81}
tank:
  model: sph
  breadth: 0.64
  height: 0.14
  length: 0.252
  depth: 0.03
  bottom_z: 0.10          # the axis is 0.10 m below the bottom
  sph:
    particles: 1000
    kernel: cubic
    xsph: true
    tensile_correction: true
    tensile_form: simplified
    sound_speed: 25
    viscosity: artificial
    alpha: 0.02
    walls: ghost
    density: none
    integrator: predictor-corrector
    courant: 0.15
    moment_method: kinematic
forced:
  amplitude_deg: 6
  # 0.1 to 3.1 times the linear first sloshing frequency (2.65 rad/s), n * 0.265 rad/s
  omega: [1.590, 2.385, 3.180, 3.975, 4.770, 5.565, 6.360, 7.420]
  periods: 6
  ramp_periods: 1
