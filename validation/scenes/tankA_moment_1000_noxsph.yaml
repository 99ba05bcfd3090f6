# As tankA_moment_1000.yaml but without XSPH: with XSPH and the tensile correction
# (the study's) the four lowest frequencies stopped on the density check (a bottom-row
# particle at -30 %), as in case 2 of the barge (benchmarks/results/README.md).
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
    xsph: false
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
