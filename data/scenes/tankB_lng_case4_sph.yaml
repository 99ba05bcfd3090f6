# Issue 16's robust SPH settings (docs/sph.md "Robust defaults"): Adami-Hu-Adams wall
# particles, Wendland kernel, delta-SPH (delta = 0.1), out-of-band repair,
# symplectic integrator (C_f = 0.2), no XSPH, no tensile correction, and no
# particle shifting (it moves the resonant answers: docs/sph.md); the study's
# own settings, described below, are in tankB_lng_case4_sph_study.yaml.
# Reference tank B (docs/forced-rig.md section 4), case 4: section of an LNG membrane tank,
# model scale 1/50, 900 x 508 mm, 62 mm long, water depth 483 mm, rolled 4 deg
# about the centre of its bottom (SPHERIC test 10). Settings of the reference
# study for wall pressure (docs/forced-rig.md section 6, tank B): about 9300 fluid particles,
# renormalised Gaussian kernel, ghost walls, MLS re-initialisation every 20
# steps, RK4 with C_f = 2, c_s = 15 m/s, Cleary viscosity at Re = U B / nu = 1e4
# with U = 2 B / T1 (T1 = 1.1112 s from linear theory: nu = 0.0001458 m^2/s),
# tensile correction, no XSPH.
# Sensors (wall-force method; length 2.5 particle spacings = 17.1 mm): the still-water
# level on the left wall and the roof 25 mm from the left wall.
environment: {density: 1000, gravity: 9.81}
tank:
  model: sph
  breadth: 0.9
  height: 0.508
  length: 0.062
  depth: 0.483
  bottom_z: 0.0           # axis at the centre of the bottom
  sph:
    particles: 9300
    sound_speed: 15
    viscosity: cleary
    kinematic_viscosity: 0.0001458
    kernel: wendland
    walls: adami   # mdbc is available; with the fitted gradient it rings in still water after ~20 s, not with mdbc_gradient: hydrostatic (docs/sph.md "Robust defaults")
    density: delta
    delta: 0.1
    shifting: none   # lind is available; off by default: docs/sph.md "Robust defaults"
    out_of_band: repair
    integrator: symplectic
    courant: 0.2
    moment_method: kinematic
    sensor_length: 0.0171
    sensors_left: [0.483]
    sensors_roof: [-0.425]
forced:
  amplitude_deg: 4
  period_ratios: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5]   # T/T1
  periods: 12
  ramp_periods: 1
