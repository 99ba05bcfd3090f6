# Case-1 SPH sweep for the three-way comparison (issue 5 section 3):
# data/scenes/barge_case1_sph.yaml at 400 fluid particles instead of 3200. At 5.76 rad/s
# 400 particles give the 3200-particle steady amplitude within 0.11 % and the
# 800-particle one within 0.03 % (benchmarks/results/README.md), at a fifteenth
# of the cost. Early stopping on (the last 3 periods within 0.5 %, never before 10).
ship: ../../data/ships/reference_barge.yaml
tank:
  model: sph
  breadth: 0.1665
  length: 1.0
  depth: 0.056
  height: 0.098
  sph:
    particles: 400
    h_over_dx: 1.29
    kernel: cubic
    walls: ghost
    sound_speed: 10
    viscosity: artificial
    alpha: 0.01
    xsph: true
    tensile_correction: true
    tensile_form: simplified  # the study's form (zeta = 0.01); Monaghan's eps_t = 0.2 blows up gentle sloshing (docs/sph.md)
    integrator: predictor-corrector
    courant: 0.15
    moment_method: kinematic
waves: {steepness: 7.35e-3, ramp_periods: 0}
sweep:
  omega: [4.61, 4.99, 5.37, 5.76, 6.14, 6.52, 6.91, 7.29, 7.68, 8.06, 8.44, 8.83, 9.21]
  periods: 30
  early_stop: true
  min_periods: 10
