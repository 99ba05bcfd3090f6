# Issue 16's robust SPH settings (docs/sph.md "Robust defaults"): Adami-Hu-Adams wall
# particles, Wendland kernel, delta-SPH (delta = 0.1), out-of-band repair,
# symplectic integrator (C_f = 0.2), no XSPH, no tensile correction, and no
# particle shifting (it moves the resonant answers: docs/sph.md); the study's
# own settings, described below, are in barge_case2_sph_study.yaml.
# Case 2 of docs/roll-model.md section 3 ("small depth", h/B = 0.168, the typical
# anti-roll tank: 2 % of the displacement, first sloshing frequency about
# 6.69 rad/s, tuned to the roll resonance) with the embedded SPH tank; the
# multimodal model is invalid here (h/B below 0.28). Reference study's
# settings: 3384 fluid particles, initial smoothing length 3.0e-3 m
# (dx = sqrt(B h / 3384) = 2.347e-3 m, h/dx = 1.28), otherwise as case 1
# (cubic kernel, ghost walls, c_s = 10 m/s, alpha = 0.01, tensile correction,
# predictor-corrector, C_f = 0.15, kinematic moment) except XSPH: with XSPH and
# the tensile correction together every case-2 run tried (400 and 800
# particles, also with MLS re-initialisation or delta-SPH) blows up after the
# ramp, t = 17-23 s; without XSPH they run through (benchmarks/results/README.md).
# Waves of steepness 7.35e-3, ramped over the first 10 wave periods.
ship: ../ships/reference_barge.yaml
tank:
  model: sph
  breadth: 0.333
  length: 0.05
  depth: 0.056
  height: 0.098
  sph:
    particles: 3384
    h_over_dx: 1.28
    sound_speed: 10
    viscosity: artificial
    alpha: 0.01
    kernel: wendland
    walls: adami   # mdbc is available; with the fitted gradient it rings in still water after ~20 s, not with mdbc_gradient: hydrostatic (docs/sph.md "Robust defaults")
    density: delta
    delta: 0.1
    shifting: none   # lind is available; off by default: docs/sph.md "Robust defaults"
    out_of_band: repair
    integrator: symplectic
    courant: 0.2
    moment_method: kinematic
waves: {steepness: 7.35e-3, ramp_periods: 10}
sweep:
  omega: [4.61, 4.99, 5.37, 5.76, 6.14, 6.52, 6.91, 7.29, 7.68, 8.06, 8.44, 8.83, 9.21]
  periods: 30
