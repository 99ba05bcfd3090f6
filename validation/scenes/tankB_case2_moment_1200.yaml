# Validation of issue 4 section 5 (tank B moment table, case 2): data/scenes/tankB_lng_case2_sph.yaml with
# 1200 fluid particles instead of about 9300 (the study's resolution costs about
# 190 wall s per simulated s on this 2-core machine; see validation/README.md),
# the study's simplified tensile correction, no pressure sensors (not measured
# here), and T/T1 = 0.8..1.2, 10 periods (1 ramp period), last 3 analysed.
environment: {density: 1000, gravity: 9.81}
tank:
  model: sph
  breadth: 0.9
  height: 0.508
  length: 0.062
  depth: 0.222
  bottom_z: 0.0           # axis at the centre of the bottom
  sph:
    particles: 1200
    kernel: gaussian
    walls: ghost
    density: mls
    mls_interval: 20
    integrator: rk4
    courant: 2.0
    sound_speed: 15
    viscosity: cleary
    kinematic_viscosity: 0.0001216
    tensile_correction: true
    tensile_form: simplified
    xsph: false
    moment_method: kinematic
forced:
  amplitude_deg: 4
  period_ratios: [0.8, 0.9, 1.0, 1.1, 1.2]   # T/T1
  periods: 10
  ramp_periods: 1
