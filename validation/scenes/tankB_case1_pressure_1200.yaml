# Validation of issue 4 section 5 (tank B case 1, wall-pressure statistics,
# cases 1A-1C, T/T1 = 1.1, 1.0, 0.9): data/scenes/tankB_lng_case1_sph.yaml with
# 1200 fluid particles instead of 9300 (dx = 8.4 mm instead of 3.0 mm: the
# study's resolution costs about 190 wall s per simulated s here, validation/README.md),
# the study's simplified tensile correction, a sensor of 2.5 spacings (21 mm)
# at the still-water level on the left wall, and 12 periods per case
# (1 ramp period; statistics over the 11 cycles after it).
environment: {density: 1000, gravity: 9.81}
tank:
  model: sph
  breadth: 0.9
  height: 0.508
  length: 0.062
  depth: 0.093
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
    kinematic_viscosity: 8.45e-05
    tensile_correction: true
    tensile_form: simplified
    xsph: false
    moment_method: kinematic
    sensor_length: 0.0209
    sensors_left: [0.093]
forced:
  amplitude_deg: 4
  period_ratios: [1.1, 1.0, 0.9]   # T/T1: cases 1A, 1B, 1C
  periods: 12
  ramp_periods: 1
