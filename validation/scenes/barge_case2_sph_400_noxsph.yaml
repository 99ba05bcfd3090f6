# Case-2 SPH sweep for the roll-reduction curves (issue 5 section 3):
# data/scenes/barge_case2_sph.yaml at 400 fluid particles instead of 3384 and WITHOUT XSPH.
# With the study's XSPH and tensile correction together the case-2 runs fail
# after the ramp (t = 17.9-22.6 s at 400 and 800 particles: a particle next to
# the bottom or a side wall reaches -30 % density; with the band widened to
# 60 % a particle is launched at 4.7 m/s; MLS re-initialisation and delta-SPH
# do not cure it). Without XSPH the runs go through (validation/README.md).
# Early stopping: the last 3 periods within 0.5 %, never before period 15 (the
# ramp takes 10).
ship: ../../data/ships/reference_barge.yaml
tank:
  model: sph
  breadth: 0.333
  length: 0.05
  depth: 0.056
  height: 0.098
  sph:
    particles: 400
    h_over_dx: 1.28
    kernel: cubic
    walls: ghost
    sound_speed: 10
    viscosity: artificial
    alpha: 0.01
    xsph: false
    tensile_correction: true
    tensile_form: simplified  # the study's form (zeta = 0.01); Monaghan's eps_t = 0.2 blows up gentle sloshing (docs/sph.md)
    integrator: predictor-corrector
    courant: 0.15
    moment_method: kinematic
waves: {steepness: 7.35e-3, ramp_periods: 10}
sweep:
  omega: [4.61, 4.99, 5.37, 5.76, 6.14, 6.52, 6.91, 7.29, 7.68, 8.06, 8.44, 8.83, 9.21]
  periods: 30
  early_stop: true
  min_periods: 15
